/**
 * @class   vtkScanlineShuttleSource
 * @brief   Thesis-size benchmark scene: nine intersecting (overset,
 *          Chimera-like) curvilinear grids around a space-shuttle-like
 *          vehicle, sampled from one analytic field
 *          (`scanline-render --demo shuttle`).
 *
 * vtkScanlineShuttleSource has no inputs. Its output is a
 * vtkMultiBlockDataSet of nine vtkStructuredGrid blocks named "grid 1" ..
 * "grid 9" (vtkCompositeDataSet::NAME()) whose dimensions at Scale 1 are
 * exactly those of the space shuttle grids of Tarantino's 1996 thesis,
 * Table 4.1 (941,159 points in all):
 *
 * | block  | dimensions | grid                                           |
 * |--------|------------|------------------------------------------------|
 * | grid 1 | 88x39x60   | fuselage O-grid (axial x radial x around)      |
 * | grid 2 | 92x57x28   | delta-wing H-grid, both wings (span x chord x normal) |
 * | grid 3 | 98x77x48   | flared, bent wake box (axial x span x height)  |
 * | grid 4 | 24x33x23   | nose cap over the ellipsoidal nose             |
 * | grid 5 | 33x33x22   | tail fin (chord x height x thickness)          |
 * | grid 6 | 25x40x21   | main-engine block at the base (span x axial x height) |
 * | grid 7 | 75x37x33   | cockpit sector over the upper forebody (axial x around x radial) |
 * | grid 8 | 14x25x30   | body flap below the base (height x span x axial) |
 * | grid 9 | 53x23x50   | OMS pods above the aft fuselage (axial x height x span) |
 *
 * The vehicle points along -x (nose at the low x end, wake towards +x),
 * z is up and y spanwise. Grid 1 is closed around the fuselage: its
 * circumferential index runs once around and its last k plane repeats the
 * first exactly (a periodic seam). All other grids are open. The grids
 * overlap one another and grid 1 the way overset grids do (nose cap,
 * cockpit sector, wing, fin, OMS, engine and flap grids overlap the
 * fuselage grid; the wake box overlaps the aft fuselage, wing, fin,
 * engine, flap and OMS grids), never sharing points. Some grids pass
 * through the solid parts of the vehicle (as overset grids do before hole
 * cutting); the field is 0 inside the fuselage and the OMS pods, so those
 * parts render as empty. Every map is continuous and piecewise smooth with
 * a positive Jacobian (right-handed i, j, k), so all cells have positive
 * volume. The scene spans [-1, 1] along x
 * (its largest axis), about [-0.57, 0.57] along y and [-0.38, 0.49] along
 * z. No random numbers: equal settings give identical output.
 *
 * Every block carries the float point array "Density" (also the active
 * point scalars): EvaluateField() at the block's (float) points. It is one
 * continuous analytic function of position (smooth except along the
 * vehicle's own edges, such as the rim of its base), so overlapping grids
 * agree where they overlap. Its values lie in [0, 1) (in fact below about
 * 0.82): a free stream of about 0.07, a bright paraboloidal bow-shock shell
 * ahead of the nose, dense layers along the fuselage, wings, fin, OMS pods
 * and body flap, a widening wake behind the base with three engine plumes,
 * and 0 inside the fuselage and the OMS pods.
 *
 * Scale (default 1.0, range 0.1..4.0) multiplies every grid dimension,
 * rounded to the nearest integer and at least 2; at 1.0 the dimensions are
 * exactly those above. The grids' shapes do not depend on Scale.
 */
#ifndef vtkScanlineShuttleSource_h
#define vtkScanlineShuttleSource_h

#include "ScanlineVolumeFiltersModule.h" // For export macro
#include "vtkScanlineBlockSource.h"

class vtkStructuredGrid;

class SCANLINEVOLUMEFILTERS_EXPORT vtkScanlineShuttleSource : public vtkScanlineBlockSource
{
public:
  static vtkScanlineShuttleSource* New();
  vtkTypeMacro(vtkScanlineShuttleSource, vtkScanlineBlockSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Number of blocks (always 9).
   */
  static constexpr int NumberOfGrids = 9;

  ///@{
  /**
   * Factor on every grid dimension (each rounded, at least 2). Default 1.0
   * (the thesis's dimensions), range 0.1..4.0.
   */
  vtkSetClampMacro(Scale, double, 0.1, 4.0);
  vtkGetMacro(Scale, double);
  ///@}

  /**
   * Dimensions of grid `grid` (0..8, block "grid <grid+1>") at scale 1:
   * the thesis's Table 4.1.
   */
  static void GetThesisDimensions(int grid, int dims[3]);

  /**
   * Dimensions of grid `grid` (0..8) at the current Scale.
   */
  void GetGridDimensions(int grid, int dims[3]) const;

  /**
   * The analytic field sampled into "Density", at point p (output
   * coordinates).
   */
  static double EvaluateField(const double p[3]);

protected:
  vtkScanlineShuttleSource();
  ~vtkScanlineShuttleSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Scale = 1.0;

private:
  vtkScanlineShuttleSource(const vtkScanlineShuttleSource&) = delete;
  void operator=(const vtkScanlineShuttleSource&) = delete;

  void BuildGrid(int grid, vtkStructuredGrid* out) const;
};

#endif
