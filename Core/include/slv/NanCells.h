// The cells of a block whose values are NaN, as a grid of their own.
#pragma once

#include "slv/StructuredGridBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

namespace slv
{

/// The builders leave out cells touching a NaN value (a NaN cell scalar,
/// or a NaN at one of their points), since no value can be interpolated in
/// them. These functions build exactly those cells, from the same input,
/// as a second grid (Grid::nanCells): cell scalars, every one NaN, which
/// the transfer table maps to its NaN entry (the colour map's NaN colour
/// and opacity), as ParaView draws NaN on surfaces. A NaN cell is one the
/// builder would otherwise keep: visible, with finite coordinates. It
/// shares its faces with the finite cells next to it bit for bit (the same
/// quad split rule), so the two grids abut without a crack (thesis 3.1.3:
/// each crossing changes one grid's state).
///
/// report.nanPoints and report.nanCellScalars count the NaN values (the
/// builders count them among invalidPoints and invalidCellScalars);
/// report.nanCells the cells drawn. Without any NaN cell the grid has no
/// faces.
Grid buildNanCells(const StructuredInput& in, BuildReport& report);
Grid buildNanCells(const UnstructuredInput& in, BuildReport& report);

} // namespace slv
