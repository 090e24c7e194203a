// Per-point gradients of a grid's scalar field, for volume shading.
#pragma once

#include "slv/Grid.h"

#include <vector>

namespace slv
{

/// The gradient of g's point scalars at each point, from the grid's own
/// faces, computed once per dataset and array (the mapper caches it).
/// Each cell's gradient is Green-Gauss over its face triangles,
///   grad = (1 / V) sum over faces of mean(s) * area vector (outward),
///   V = (1 / 3) sum over faces of centroid . area vector,
/// which is exact for a field linear in the cell (the face triangles
/// interpolate it linearly, as the renderer does). A point takes the
/// volume-weighted mean of the gradients of the cells around it. Empty for
/// cell scalars, where the field is constant in each cell; zero at points of
/// no valid cell.
std::vector<Vec3> pointGradients(const Grid& g);

} // namespace slv
