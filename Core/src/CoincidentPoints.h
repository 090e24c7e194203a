// Points of one structured block that are meant to be one point but differ
// by rounding: shared by the structured builder and its tests.
#pragma once

#include "slv/Types.h"

#include <array>
#include <cstddef>
#include <vector>

namespace slv
{

/// A block's points that its generator meant to coincide, made bitwise
/// equal: the two sides of a cut or a periodic seam, a section folded to zero
/// thickness beyond a wing tip, a collapsed grid line. Computed twice (say
/// cos(2 pi - a) beside cos(a)) they differ in the last bits, and the two
/// copies of a face then cross each other at a random depth: a ray leaves
/// the grid after it has entered it again, a contradiction of 3.1.5's
/// inside/outside state. Equal, the copies tie exactly and the exit comes
/// first (SpanList's order).
///
/// Two kinds of pair are joined, each class then taking the coordinates of
/// its lowest-ID point:
/// - a grid edge at most kCollapsedEdge of the longest edge parallel to it
///   in the cells beside it (a collapsed line; a boundary layer's short
///   edges have parallel neighbours as short, so they are left alone);
/// - two points on the block's faces, not grid neighbours, closer than
///   kSeamGap of either one's longest incident edge (a cut or a seam).
/// Non-finite points are never moved. Returns how many points moved.
std::size_t weldCoincidentPoints(std::array<int, 3> dims, std::vector<Vec3>& points);

constexpr double kCollapsedEdge = 1e-4;
constexpr double kSeamGap = 1e-4;

} // namespace slv
