// The k-d tree as arrays in a data object's field data (private to the
// ScanlineVolume modules). Field data travel with the data object through
// the pipeline, shallow and deep copies, and ParaView's data delivery; a
// side table keyed by pointer would not.
#ifndef vtkScanlineKdTreeArrays_h
#define vtkScanlineKdTreeArrays_h

#include "slv/KdApproximation.h"
#include "slv/KdTree.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

class vtkFieldData;

namespace vtkScanlineKdTreeArrays
{
/// Everything the filter attaches and the mapper reads back.
struct Contents
{
  slv::KdTree tree;
  /// Per grid, in render order: slv::gridSignature of the grid it indexes.
  std::vector<std::uint64_t> signatures;
  int leafThreshold = 0;
  /// Approximations by array name, for point and for cell arrays.
  std::map<std::string, slv::KdApproximation> pointFields, cellFields;
};

/// Replaces any tree arrays in `fd` with these.
void Write(const Contents& c, vtkFieldData* fd);
/// True when `fd` holds tree arrays (valid or not).
bool Present(vtkFieldData* fd);
/// Reads and checks the arrays: false with the reason when they are
/// malformed (wrong types, sizes, indices or values).
bool Read(vtkFieldData* fd, Contents& c, std::string& why);
/// Removes the tree arrays.
void Remove(vtkFieldData* fd);
}

#endif
