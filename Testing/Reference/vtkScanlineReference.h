// Brute-force reference integrator for testing the scan-line volume renderer.
//
// It shares no code with the engine on purpose: it intersects every pixel ray
// with every triangulated cell face in double precision and decides coverage by
// an independent point-in-cell test, so that agreement with the renderer means
// something. It is slow (pixels x triangles) and meant for small images.
//
// Conventions this oracle fixes (the renderer is specified to match them):
//  * Rays start at the eye (perspective) or on the plane through the camera
//    position normal to the view direction (parallel); only hits with t >= 0
//    count, and integration starts at the first face hit (a camera inside the
//    volume is not supported).
//  * Triangle hits are edge-inclusive; hits of one block whose t agree within
//    1e-12 relative are merged into one (the first in t order is kept), so a
//    ray through a shared edge or vertex counts one crossing.
//  * A cell is absent (covers nothing, contributes no faces) when its type is
//    not tetra/voxel/hexahedron/wedge/pyramid, when it is blanked (vtkGhostType
//    HIDDENCELL, a point with HIDDENPOINT, vtkStructuredGrid/vtkUniformGrid
//    IsCellVisible()==0, a point with "IBlank"==0) or when it touches a point
//    with a non-finite coordinate or non-finite point scalar; with cell data, a
//    non-finite cell scalar also makes the cell absent.
//  * Point-in-cell: the cell is split into tetrahedra joining its centroid to
//    each face triangle (same quad split as the faces), so coverage agrees with
//    the triangulated boundary. Among several containing cells of one block
//    (only possible within the 1e-10 barycentric tolerance) the lowest cell id wins.
//  * A block that lacks the requested array is skipped.
#ifndef vtkScanlineReference_h
#define vtkScanlineReference_h

#include "OracleOptions.h"

#include <vector>

class vtkCamera;
class vtkDataObject;
class vtkVolumeProperty;

namespace slvref
{
using Overlap = slvoracle::Overlap;
using PriorityRule = slvoracle::PriorityRule;
using Options = slvoracle::Options;

// Returns width*height*4 premultiplied RGBA doubles, row 0 at the bottom; pixel
// (i,j) is the ray through viewport point (i+0.5, j+0.5) in pixel units.
std::vector<double> Render(vtkDataObject* input, vtkVolumeProperty* prop, vtkCamera* cam, int width,
  int height, const Options& opt);
}

#endif
