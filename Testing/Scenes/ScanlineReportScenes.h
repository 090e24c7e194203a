// The scenes of the accuracy and anchor reports, shared by
// their tools and by the tests that check the same claims
// (Testing/Cxx/TestIntegrationAccuracy.cxx): the real datasets of
// ../shared/data read with the settings of its README, the overlapping demo
// grids, two transfer functions and one camera per scene.
#ifndef ScanlineReportScenes_h
#define ScanlineReportScenes_h

#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

class vtkCamera;
class vtkDataObject;
class vtkDataSet;
class vtkMultiBlockDataSet;
class vtkStructuredGrid;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

namespace slvscenes
{
/// The data folder: $SCANLINE_DATA_DIR, else the compiled-in default.
std::string dataDir();

/// The scene names, in report order.
const std::vector<std::string>& names();

/// One scene: its data (for this mapper and the ground truth), the array
/// shown and its range over all blocks, the bounds and the view.
struct Scene
{
  std::string name;
  std::string what; // one line for the report
  vtkSmartPointer<vtkDataObject> data;
  std::string array;
  bool cellData = false;
  double azimuth = 30, elevation = 30;
  double range[2] = { 0, 1 };
  double median = 0.5; // of the array's values over all blocks
  double bounds[6] = { 0, 1, 0, 1, 0, 1 };
  // VTK's unstructured mappers: present cells merged into one grid and
  // tetrahedralised (built once; its time is reported).
  vtkSmartPointer<vtkUnstructuredGrid> tets;
  double tetsSeconds = 0;
};

/// Loads a scene by name (names()); false when it is unknown or its data
/// cannot be read.
bool loadScene(const std::string& name, Scene& s);

/// "smooth": colour and opacity ramps over the scene's range, opacity 0 ->
/// 0.3 per diagonal/20. "sharp": a thin opaque band (4% of the range, centred
/// on the median value, so that it cuts through much of the volume) on a
/// faint background, with a colour change across it: what exposes the
/// homogeneous approximation (thesis 3.1.6) and the choice of diagonal
/// (thesis Figure 4.10).
vtkSmartPointer<vtkVolumeProperty> transferFunction(const Scene& s, const std::string& kind);

/// A 30-degree perspective camera that frames the scene from its azimuth
/// and elevation (the view of Testing/Cxx/TestRealData).
void frameScene(const Scene& s, vtkCamera* out);

/// Fills s.tets and s.tetsSeconds: the scene's present cells (the mapper's
/// rule: not blanked, no point with IBlank <= 0) of all blocks appended and
/// tetrahedralised, as VTK's unstructured-grid mappers need them.
void buildTets(Scene& s);

/// The structured grid with its i index reversed: the same cells, points and
/// field in another index order. The 2-split's diagonal follows the corners'
/// coordinates, so the image should not change (it did when the diagonal
/// went through the lowest-ID corner: thesis Figure 4.10).
vtkSmartPointer<vtkStructuredGrid> reverseI(vtkStructuredGrid* g);

/// vtkMultiBlockPLOT3DReader with the data README's settings for the
/// single-grid, C binary, big-endian float32 files (bluntfin, combustor,
/// LOX post), paths relative to dataDir(), scalar function 100 (density).
vtkSmartPointer<vtkMultiBlockDataSet> readPlot3D(
  const std::string& xyz, const std::string& q, bool iblanking);

/// A deep copy of ug with its points moved back by the displacement array
/// (points - DISPL: the undeformed can); nullptr without a 3-component array.
vtkSmartPointer<vtkUnstructuredGrid> undisplaced(vtkUnstructuredGrid* ug, const char* array);

/// Calls f on every vtkDataSet leaf of d (or d itself).
void forEachLeaf(vtkDataObject* d, const std::function<void(vtkDataSet*)>& f);

/// The diagonal of a bounding box.
double diagonal(const double b[6]);
}

#endif
