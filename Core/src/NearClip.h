// The near plane: faces that cross it, and the eye inside a grid (beyond
// the thesis, whose 3.3 assumes every vertex in front of the eye).
#pragma once

#include "FrameData.h"

#include <cstdint>

namespace slv
{

/// Cuts the frame's faces at the near plane, as a VTK camera clips a volume:
/// - each face with vertices on both sides keeps the part beyond the plane,
///   as one or two triangles of its grid and cells (FrameData::clipped);
/// - each cell the plane cuts gets a cap: its cross-section with the plane,
///   a fan of triangles from the centre of the cut edges, entering the cell.
/// A ray starting inside a grid therefore meets that grid's cap first, with
/// the field interpolated on it, and the per-grid inside/outside walk of
/// 3.1.5 starts right: the "near-plane clip polygons" way to the initial
/// state. A cut point lies on an edge, so it is computed from the edge's two
/// vertices in index order: every face and cap sharing the edge gets the
/// bit-identical point, and the caps of neighbouring cells meet without a
/// crack. The field is linear on the cap, exactly so for tetrahedra; a
/// centre is the mean of the cut points, where a linear field takes the
/// mean of its values.
/// Runs only when some vertex is on the eye's side of the plane; returns the
/// number of faces cut. The clip pieces of a face the k-d tree culled are
/// not made; the caps always are, so a cap is never missing a side.
std::uint64_t clipAtNearPlane(const ScreenTransform& xf, int threads, FrameData& frame);

} // namespace slv
