// Reading the input of scanline-render and choosing the scalar array.
#ifndef scanline_render_DataLoading_h
#define scanline_render_DataLoading_h

#include "Options.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkDataObject;

namespace scanline
{
struct LoadedData
{
  vtkSmartPointer<vtkDataObject> data; ///< a vtkDataSet or a composite dataset
  std::string description;             ///< e.g. "demo overlap" or the file name
};

/// Reads the input named by the options (a file, PLOT3D files or a demo).
/// Throws UsageError if a file is missing or cannot be read, or if the
/// result holds no points.
LoadedData LoadData(const Options& options);

struct ScalarSelection
{
  std::string name;
  bool cell = false;
  int components = 1;
  std::array<double, 2> range = { 0.0, 1.0 }; ///< finite range of component 0 over all blocks
  bool rangeValid = false;
};

/// Picks the array to render (the requested one, else the active point
/// scalars, else the first numeric point array, else a cell array) and its
/// range over all blocks. Throws UsageError if there is no such array.
ScalarSelection SelectScalars(vtkDataObject* data, const Options& options);

/// Union of the bounds of all non-empty datasets.
bool ComputeBounds(vtkDataObject* data, double bounds[6]);

/// Number of non-empty datasets (leaves).
int CountDataSets(vtkDataObject* data);
}

#endif
