// Ground-truth volume integrator for tests and reports.
//
// It integrates the emission-absorption model through the dataset's OWN
// interpolant, independently of the engine and of the brute-force reference
// (Testing/Reference, which interpolates linearly along faces and treats
// each segment between faces as homogeneous):
//  * the scalar at a point is what VTK's cell interpolation functions give in
//    the cell containing it: trilinear in hexahedra and voxels (so in
//    vtkStructuredGrid, vtkImageData and vtkRectilinearGrid cells), linear in
//    tetrahedra, and so on for every 3D cell type (vtkCell::EvaluatePosition,
//    refined by Newton's method to machine precision, then
//    InterpolateFunctions), in double precision;
//  * the transfer function is evaluated per sample, in double precision,
//    straight from the vtkVolumeProperty: colour from its
//    vtkColorTransferFunction (or gray function), opacity alpha from its
//    vtkPiecewiseFunction clamped to [0, 1 - 1e-7], and the extinction
//    sigma = -ln(1 - alpha) / u with u the ScalarOpacityUnitDistance;
//  * blocks that overlap are combined per sample exactly as the reference
//    does: Average (mean of the covering blocks' values), Priority (the block
//    whose containing cell has the smallest bounding-box diagonal, ties and
//    PriorityRule::BlockOrder by block order) or Sum (separate media:
//    extinctions add, colour is extinction-weighted);
//  * front-to-back compositing per step of length dt, with the sample at the
//    step's midpoint: a = 1 - exp(-sigma dt), C += (1 - A) c a, A += (1 - A) a.
//
// Quadrature. The ray's extent is its part inside the bounds of the present
// cells (and inside the clip box, in front of the eye and before the depth
// limit); it is divided into ceil(length / step) equal steps. This is a
// Riemann (midpoint) quadrature of the exact interpolant: it converges as
// O(step^2) where the integrand is smooth, and kinks (cell faces with point
// data, transfer-function control points) keep it O(step^2). Discontinuities
// (where a block's coverage starts or ends, and with cell data every cell
// face) converge only as O(step) in plain midpoint sampling
// (splitAtDiscontinuities = false). By default a step whose neighbouring
// samples see a different coverage (the set of covering blocks, with cell
// data also their cells) is split where the coverage changes, located by
// bisection to about 1e-13 of the bounds diagonal, and each part is sampled
// at its own midpoint: then those discontinuities converge to rounding and
// the whole image as O(step^2). A feature thinner than a step that no sample
// sees (a grid a ray only grazes) can still be missed.
//
// Conventions shared with the reference, so that images align with it and
// with vtkScanlineVolumeMapper::RenderToImage:
//  * pixel (i, j) is the ray through viewport point (i + 0.5, j + 0.5) in
//    pixel units, row 0 at the bottom; rays start at the eye (perspective)
//    or on the plane through the camera position normal to the view
//    direction (parallel), and only t >= 0 counts;
//  * a cell is absent when it is not 3D, is blanked (vtkGhostType
//    HIDDENCELL, vtkStructuredGrid/vtkUniformGrid IsCellVisible() == 0, a
//    point with HIDDENPOINT or with "IBlank" <= 0) or touches a point with a
//    non-finite coordinate or non-finite point scalar; with cell data a
//    non-finite cell scalar also makes it absent;
//  * a point on a face shared by two cells (within 1e-12 in parametric
//    coordinates) belongs to the cell with the lower id;
//  * a block lacking the requested array is skipped; blocks are numbered in
//    leaf order among those that have something to render.
//
// Slow (pixels x samples x cell searches): meant for small images.
#ifndef vtkScanlineGroundTruth_h
#define vtkScanlineGroundTruth_h

#include "OracleOptions.h"

#include <vector>

class vtkCamera;
class vtkPlaneCollection;
class vtkDataObject;
class vtkVolumeProperty;

namespace slvgt
{
using Overlap = slvoracle::Overlap;
using PriorityRule = slvoracle::PriorityRule;

struct Options : slvoracle::Options
{
  // Quadrature step in world units; <= 0 or non-finite: 1/200 of the
  // diagonal of the bounds of the present cells.
  double step = 0;
  // Split steps where the coverage changes (see above); false = plain
  // midpoint sampling, O(step) at discontinuities.
  bool splitAtDiscontinuities = true;
  // Optional clipping planes: only the parts of rays on the side each normal
  // points to are integrated (VTK's convention). nullptr = none.
  vtkPlaneCollection* clipPlanes = nullptr;
};

// Returns width*height*4 premultiplied RGBA doubles, row 0 at the bottom; pixel
// (i,j) is the ray through viewport point (i+0.5, j+0.5) in pixel units.
// Rays start at the camera's near clipping plane, which may cut the volume
// (the camera inside it), as the mapper and VTK's other mappers have it. An
// empty vector when width or height is not positive; all zeros when there is
// nothing to render (no input, no property or camera, no block with the
// array, no present cell).
std::vector<double> Render(vtkDataObject* input, vtkVolumeProperty* prop, vtkCamera* cam, int width,
  int height, const Options& opt);

// The step Render uses when opt.step is not positive: 1/200 of the diagonal
// of the present cells' bounds (0 when there is nothing to render).
double DefaultStep(vtkDataObject* input, const Options& opt);
}

#endif
