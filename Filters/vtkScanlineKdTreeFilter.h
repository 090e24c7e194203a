/**
 * @class   vtkScanlineKdTreeFilter
 * @brief   Attaches the scan-line k-d tree (thesis 3.4) to a dataset for
 *          vtkScanlineVolumeMapper: restrict-box and view culling, and fast
 *          approximate previews.
 *
 * The output is the input (shallow copy, same type: a vtkMultiBlockDataSet,
 * a vtkPartitionedDataSetCollection or a single grid) with the tree added to
 * its field data as "ScanlineKdTree.*" arrays (see vtkScanlineKdTreeBuilder,
 * which does the work). The tree is built once per dataset: it depends on
 * the geometry only, so a camera change, a transfer function edit or a new
 * array never re-executes this filter. Put it directly upstream of the
 * volume representation; a filter in between that changes the geometry
 * makes the mapper ignore the tree (with a warning), never draw wrongly.
 *
 * Settings: LeafThreshold (default 256, range 1..10^7): a node receiving
 * fewer triangles is a leaf; smaller leaves cull finer and preview deeper
 * at the cost of more nodes. MaxDepth (default 24, range 1..64).
 */
#ifndef vtkScanlineKdTreeFilter_h
#define vtkScanlineKdTreeFilter_h

#include "ScanlineVolumeFiltersModule.h" // For export macro
#include "vtkPassInputTypeAlgorithm.h"

class SCANLINEVOLUMEFILTERS_EXPORT vtkScanlineKdTreeFilter : public vtkPassInputTypeAlgorithm
{
public:
  static vtkScanlineKdTreeFilter* New();
  vtkTypeMacro(vtkScanlineKdTreeFilter, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A node receiving fewer triangles than this is a leaf. Default 256,
   * range 1..10^7.
   */
  vtkSetClampMacro(LeafThreshold, int, 1, 10000000);
  vtkGetMacro(LeafThreshold, int);
  ///@}

  ///@{
  /**
   * Deepest tree level. Default 24, range 1..64.
   */
  vtkSetClampMacro(MaxDepth, int, 1, 64);
  vtkGetMacro(MaxDepth, int);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral face: 2 (default) or 4; it must match the
   * mapper's QuadSplit for the tree to be used. Values below 3 mean 2,
   * above mean 4.
   */
  void SetQuadSplit(int n);
  vtkGetMacro(QuadSplit, int);
  ///@}

  ///@{
  /**
   * About the last execution: tree nodes, triangles indexed, deepest level,
   * approximated arrays and seconds taken.
   */
  vtkGetMacro(NumberOfNodes, vtkIdType);
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(TreeDepth, int);
  vtkGetMacro(NumberOfFields, int);
  vtkGetMacro(BuildTime, double);
  ///@}

protected:
  vtkScanlineKdTreeFilter() = default;
  ~vtkScanlineKdTreeFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int LeafThreshold = 256;
  int MaxDepth = 24;
  int QuadSplit = 2;
  vtkIdType NumberOfNodes = 0;
  vtkIdType NumberOfTriangles = 0;
  int TreeDepth = 0;
  int NumberOfFields = 0;
  double BuildTime = 0;

private:
  vtkScanlineKdTreeFilter(const vtkScanlineKdTreeFilter&) = delete;
  void operator=(const vtkScanlineKdTreeFilter&) = delete;
};

#endif
