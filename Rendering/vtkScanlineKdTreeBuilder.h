/**
 * @class   vtkScanlineKdTreeBuilder
 * @brief   Builds the k-d tree of a dataset's triangles (thesis 3.4.1) and
 *          attaches it to a data object for vtkScanlineVolumeMapper.
 *
 * The work behind vtkScanlineKdTreeFilter, kept beside the mapper so that
 * both number the triangles the same way. Attach() triangulates the cell
 * faces of every renderable block exactly as the mapper does, builds a
 * slv::KdTree over them (regions bisected in the fixed order x, y, z; each
 * triangle in the smallest node that wholly contains it and its two cells;
 * IDs in prefix order), fits per node a trilinear approximation of every
 * numeric point and cell array (values at the region's 8 corners, component
 * 0) with its error term, and stores it all as arrays named
 * "ScanlineKdTree.*" in the output's field data, with a signature of each
 * block's geometry. Field data survive the pipeline, shallow and deep
 * copies; the mapper uses the tree only when the signatures match the data
 * it renders, and warns otherwise.
 *
 * The tree depends on the geometry only: a camera change, a new transfer
 * function or another array (free of NaN/Inf) never needs a rebuild.
 */
#ifndef vtkScanlineKdTreeBuilder_h
#define vtkScanlineKdTreeBuilder_h

#include "ScanlineVolumeRenderingModule.h" // For export macro
#include "vtkObject.h"

class vtkDataObject;

class SCANLINEVOLUMERENDERING_EXPORT vtkScanlineKdTreeBuilder : public vtkObject
{
public:
  static vtkScanlineKdTreeBuilder* New();
  vtkTypeMacro(vtkScanlineKdTreeBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A node that receives fewer triangles than this is a leaf (3.4.1).
   * Default 256, range 1..10^7.
   */
  vtkSetClampMacro(LeafThreshold, int, 1, 10000000);
  vtkGetMacro(LeafThreshold, int);
  ///@}

  ///@{
  /**
   * Deepest level of the tree. Default 24, range 1..64.
   */
  vtkSetClampMacro(MaxDepth, int, 1, 64);
  vtkGetMacro(MaxDepth, int);
  ///@}

  ///@{
  /**
   * Triangles per quadrilateral face, as the mapper's QuadSplit: 2
   * (default) or 4 (below 3 means 2, above means 4). The mapper uses the
   * tree only with the same split.
   */
  void SetQuadSplit(int n);
  vtkGetMacro(QuadSplit, int);
  ///@}

  /**
   * Builds the tree for `input` and puts it into `output`'s field data
   * (the other field arrays of `input` are kept; the input is not
   * modified). Returns false, with an error or warning, when there is
   * nothing to index; then no tree is attached.
   */
  bool Attach(vtkDataObject* input, vtkDataObject* output);

  /**
   * True when `data` carries tree arrays.
   */
  static bool HasTree(vtkDataObject* data);

  ///@{
  /**
   * About the last Attach(): nodes, triangles indexed, deepest level,
   * approximated arrays, bytes of the attached arrays, seconds taken.
   */
  vtkGetMacro(NumberOfNodes, vtkIdType);
  vtkGetMacro(NumberOfTriangles, vtkIdType);
  vtkGetMacro(TreeDepth, int);
  vtkGetMacro(NumberOfFields, int);
  vtkGetMacro(AttachedBytes, vtkIdType);
  vtkGetMacro(BuildTime, double);
  ///@}

protected:
  vtkScanlineKdTreeBuilder() = default;
  ~vtkScanlineKdTreeBuilder() override = default;

  int LeafThreshold = 256;
  int MaxDepth = 24;
  int QuadSplit = 2;
  vtkIdType NumberOfNodes = 0;
  vtkIdType NumberOfTriangles = 0;
  int TreeDepth = 0;
  int NumberOfFields = 0;
  vtkIdType AttachedBytes = 0;
  double BuildTime = 0;

private:
  vtkScanlineKdTreeBuilder(const vtkScanlineKdTreeBuilder&) = delete;
  void operator=(const vtkScanlineKdTreeBuilder&) = delete;
};

#endif
