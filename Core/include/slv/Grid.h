// One grid (block) of the scene, in world space, ready for the renderer.
#pragma once

#include "slv/Box.h"
#include "slv/FaceSet.h"
#include "slv/Types.h"

#include <memory>
#include <string>
#include <vector>

namespace slv
{

/// How an embedded surface reflects light (vtkProperty's Phong terms; thesis
/// 3.1.7). Set per frame by the caller; the defaults are vtkProperty's.
struct SurfaceMaterial
{
  Rgba colour{ 1, 1, 1, 1 }; ///< for surfaces without per-point colours
  bool pointColours = true;  ///< use Surface::colours where there are any
  double opacity = 1;        ///< multiplies every point's alpha
  double ambient = 0, diffuse = 1, specular = 0, specularPower = 1;
  Vec3 specularColour{ 1, 1, 1 };
};

/// What makes a grid an embedded surface: its triangles bound no cells
/// (both sides -1), so they never change any grid's inside/outside state;
/// each is drawn as a lit, possibly translucent sheet where a ray crosses it.
struct Surface
{
  std::vector<Rgba> colours; ///< per point (straight RGBA); empty = material.colour
  std::vector<Vec3> normals; ///< per point, unit (zero: lit by the ambient term only)
  SurfaceMaterial material;
  double colourAlphaMax = 1; ///< the largest alpha in colours (1 when empty)
  /// Are the per-point colours used?
  bool pointColoured() const { return material.pointColours && !colours.empty(); }
  /// Can the surface show at all? A fully transparent one is left out of
  /// the frame, so that it changes nothing (Kernels.h).
  bool visible() const
  {
    const double a = pointColoured() ? colourAlphaMax : material.colour.a;
    return a * material.opacity > 0;
  }
};

/// Where a volume grid's colour comes from (vtkVolumeProperty's
/// IndependentComponents off: the "dependent" components of a 2- or
/// 4-component array). `scalars` always drive the opacity, the gradients and
/// the blend modes; the colour is
/// - Scalars: the transfer function's colour of `scalars` (the default);
/// - Component: the transfer function's colour of a second field, x of
///   Grid::colourField (component 0 of a 2-component array);
/// - Direct: Grid::colourField as straight RGB in [0, 1] (components 0..2
///   of a 4-component array, no lookup).
enum class ColourSource : int
{
  Scalars,
  Component,
  Direct
};

/// A grid as the renderer sees it: points, one scalar field, triangles (or
/// an embedded surface: points and triangles, no cells).
/// Built once per dataset and array by StructuredGridBuilder or
/// UnstructuredGridBuilder; a camera change never touches it.
struct Grid
{
  std::string name;           ///< used in messages, e.g. "block 2 (Zone1)"
  std::vector<Vec3> points;   ///< world coordinates
  std::vector<float> scalars; ///< per point, or per cell when cellScalars
  bool cellScalars = false;
  std::vector<float> cellSize; ///< per cell: bounding-box diagonal, for Priority
  std::unique_ptr<FaceSet> faces;
  /// Bounds of the points (the builders set them; empty = not known). They
  /// decide whether grids can overlap at all (Kernels.h).
  Box bounds;
  /// Per point: the scalar's gradient (pointGradients), for volume shading;
  /// empty unless shading asked for it.
  std::vector<Vec3> gradients;
  /// Non-null: an embedded surface, not a volume (SurfaceBuilder); its
  /// scalars are zeros and it has no cells.
  std::unique_ptr<Surface> surface;
  /// The colour's own field when colourSource is not Scalars: per point, or
  /// per cell when cellScalars, like `scalars`; interpolated the same way
  /// between a grid's crossings, so a linear colour in a cell stays linear
  /// along the ray.
  ColourSource colourSource = ColourSource::Scalars;
  std::vector<Vec3> colourField;
  /// The cells of a block whose values are NaN (buildNanCells): cell
  /// scalars, all NaN, drawn with TransferTable::nan, and left out of
  /// frames that cannot show them (Kernels.h).
  bool nanCells = false;

  /// Does the colour come from colourField?
  bool hasColourField() const { return colourSource != ColourSource::Scalars && !surface; }
  std::size_t numberOfCells() const { return cellSize.size(); }
};

/// Messages from the builders: the VTK layer turns them into
/// vtkWarningMacro/vtkErrorMacro naming the block.
struct BuildReport
{
  std::size_t invalidPoints = 0;    ///< NaN/Inf coordinates or point scalars
  std::size_t blankedCells = 0;     ///< blanked by IBLANK/ghost, or touching invalid points
  std::size_t degenerateCells = 0;  ///< zero volume: skipped
  std::size_t unsupportedCells = 0; ///< cell types without a face table: skipped
  std::size_t nonManifoldFaces = 0; ///< faces shared by more than two cells
  std::size_t invalidCellScalars = 0;
  std::size_t badConnectivityCells = 0; ///< a point id out of range: skipped
  /// Structured blocks: points moved onto the point their generator meant
  /// them to be (a cut, a seam, a collapsed line; CoincidentPoints.h).
  std::size_t weldedPoints = 0;
  /// buildNanCells: of invalidPoints, those with finite coordinates and a
  /// NaN scalar; of invalidCellScalars, the NaN ones; the cells it built.
  std::size_t nanPoints = 0, nanCellScalars = 0, nanCells = 0;
  std::string error; ///< non-empty: the input was inconsistent and the grid is empty
};

} // namespace slv
