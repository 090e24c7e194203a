/**
 * @class   vtkScanlineOverlapSource
 * @brief   Demo scene of intersecting curvilinear grids sampled from one
 *          smooth analytic field (`scanline-render --demo overlap`).
 *
 * vtkScanlineOverlapSource has no inputs. Its output is a
 * vtkMultiBlockDataSet of vtkStructuredGrid blocks (named "grid 0",
 * "grid 1", ... through vtkCompositeDataSet::NAME()) that together cover
 * exactly the box [-1,1]^3. Every block carries the float point array
 * "Field" (also the active point scalars), the analytic field of
 * EvaluateField() sampled at the block's points, and the float cell array
 * "CellField", the field at the mean of each cell's eight corners.
 *
 * Modes (SetMode, default OVERLAP):
 * - OVERLAP (0): three grids that intersect without sharing faces.
 *   "grid 0" is the parameter block x in [-1, 0.35] and "grid 1" the block
 *   x in [-0.35, 1] (both y, z in [-1, 1]), each mapped through its own
 *   smooth warp that fixes the box surface pointwise, so the two overlap
 *   in a slab of width about 0.7 whose bounding surfaces are curved.
 *   "grid 2" is the cube [-0.5, 0.5]^3 rotated about two axes and warped
 *   by a third warp; it lies strictly inside the box and overlaps both.
 * - SINGLE (1): "grid 0" alone, the full box [-1,1]^3 mapped through the
 *   warp of grid 0: the same box and the same field, without overlaps.
 *
 * Each warp is p + A b(p) g(p), with the bubble b = (1-x^2)(1-y^2)(1-z^2),
 * amplitude A = 0.1 and g a product of sines and cosines bounded by 1. It
 * vanishes exactly on the box faces, so the faces of grids 0 and 1 that lie
 * on the box surface are exactly planar on it, and its Lipschitz constant
 * stays below 1, so every warp is one-to-one and all cells are valid.
 *
 * EmbeddedSurface (default off) adds a last block "surface": a vtkPolyData
 * sphere of radius 0.3 around the field's main peak c1 with point normals
 * and unsigned char RGBA colour scalars (a translucent gold, alpha 128),
 * which vtkScanlineVolumeMapper draws as an embedded surface.
 * Resolution is the number of points along each edge of every grid
 * (default 17, range 2..257); a grid has Resolution^3 points.
 *
 * The field is
 *   f(p) = exp(-3 |p - c1|^2) + 0.8 exp(-5 |p - c2|^2)
 *          + 0.1 sin(2x + y) cos(1.5 z),
 * with c1 = (-0.35, -0.2, 0.1) and c2 = (0.4, 0.3, -0.25); it stays in
 * about [-0.1, 1.2] on the box.
 */
#ifndef vtkScanlineOverlapSource_h
#define vtkScanlineOverlapSource_h

#include "ScanlineVolumeFiltersModule.h" // For export macro
#include "vtkScanlineBlockSource.h"

class vtkStructuredGrid;

class SCANLINEVOLUMEFILTERS_EXPORT vtkScanlineOverlapSource : public vtkScanlineBlockSource
{
public:
  static vtkScanlineOverlapSource* New();
  vtkTypeMacro(vtkScanlineOverlapSource, vtkScanlineBlockSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    OVERLAP = 0,
    SINGLE = 1
  };

  ///@{
  /**
   * OVERLAP (0, default): three intersecting grids. SINGLE (1): one grid
   * covering the same box with the same field. Range 0..1.
   */
  vtkSetClampMacro(Mode, int, OVERLAP, SINGLE);
  vtkGetMacro(Mode, int);
  void SetModeToOverlap() { this->SetMode(OVERLAP); }
  void SetModeToSingle() { this->SetMode(SINGLE); }
  ///@}

  ///@{
  /**
   * Points along each edge of every grid. Default 17, range 2..257.
   */
  vtkSetClampMacro(Resolution, int, 2, 257);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Add the "surface" block (a translucent sphere, vtkPolyData) after the
   * grids. Default off.
   */
  vtkSetClampMacro(EmbeddedSurface, vtkTypeBool, 0, 1);
  vtkGetMacro(EmbeddedSurface, vtkTypeBool);
  vtkBooleanMacro(EmbeddedSurface, vtkTypeBool);
  ///@}

  /**
   * The analytic field sampled into the "Field" arrays, at point p.
   */
  static double EvaluateField(const double p[3]);

  /**
   * Number of blocks the current Mode produces (3 for OVERLAP, 1 for SINGLE).
   */
  int GetNumberOfGrids() const;

  /**
   * Maps the parameter point q of grid `grid` (0..2) to world space. The
   * parameter domains are: grid 0 [-1, 0.35] x [-1, 1]^2 (in SINGLE mode
   * [-1, 1]^3), grid 1 [-0.35, 1] x [-1, 1]^2, grid 2 [-0.5, 0.5]^3.
   */
  static void MapGridPoint(int grid, const double q[3], double p[3]);

protected:
  vtkScanlineOverlapSource();
  ~vtkScanlineOverlapSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = OVERLAP;
  int Resolution = 17;
  vtkTypeBool EmbeddedSurface = 0;

private:
  vtkScanlineOverlapSource(const vtkScanlineOverlapSource&) = delete;
  void operator=(const vtkScanlineOverlapSource&) = delete;

  void BuildGrid(int grid, const double lo[3], const double hi[3], vtkStructuredGrid* out) const;
};

#endif
