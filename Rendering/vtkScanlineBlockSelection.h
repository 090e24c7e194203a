/**
 * @class   vtkScanlineBlockSelection
 * @brief   The Multiblock Inspector's block visibility, colour and opacity
 *          (selectors on the data's hierarchy or assembly) applied to the
 *          blocks Scan-line Volume renders.
 *
 * ParaView names blocks by selectors (paths such as "/Root/Background") on
 * an assembly: "Hierarchy" (the tree itself, the default) or, for a
 * vtkPartitionedDataSetCollection, its "Assembly". A block is visible when
 * it or a node above it is selected; the default selector "/" shows all,
 * no selector hides all. Colour and opacity are inherited down the tree the
 * same way, the deepest selected node winning.
 *
 * Hidden blocks, and blocks of opacity 0, are removed from the data the
 * mapper gets: they are not drawn and take no part in overlaps. Colour and
 * any other opacity apply to embedded surface (polydata) blocks, through
 * vtkCompositeDataDisplayAttributes; a volume block's colour comes from the
 * transfer function, as with ParaView's own Volume.
 */
#ifndef vtkScanlineBlockSelection_h
#define vtkScanlineBlockSelection_h

#include "ScanlineVolumeRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <array>  // For std::array
#include <map>    // For std::map
#include <string> // For std::string
#include <vector> // For std::vector

class vtkCompositeDataDisplayAttributes;
class vtkDataObject;

class SCANLINEVOLUMERENDERING_EXPORT vtkScanlineBlockSelection : public vtkObject
{
public:
  static vtkScanlineBlockSelection* New();
  vtkTypeMacro(vtkScanlineBlockSelection, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Selectors of the visible blocks. Default: "/" (all). */
  void AddSelector(const char* selector);
  void RemoveAllSelectors();
  ///@}

  ///@{
  /** A colour (RGB in [0, 1]) or an opacity (in [0, 1]) for the selected blocks. */
  void SetColor(const char* selector, double r, double g, double b);
  void RemoveAllColors();
  void SetOpacity(const char* selector, double opacity);
  void RemoveAllOpacities();
  ///@}

  /** The assembly the selectors refer to. Default "Hierarchy". */
  void SetAssembly(const char* name);

  /**
   * Removes the hidden blocks from `tree`, a copy the caller owns (a
   * shallow copy of the input: its leaves are set to null, so flat indices
   * stay), and remembers each leaf's colour and opacity for
   * FillAttributes. Anything but a tree is left as it is.
   */
  void Apply(vtkDataObject* tree);

  /** Number of non-empty leaves the last Apply removed. */
  int GetNumberOfHiddenBlocks() const { return this->Hidden; }

  /**
   * Sets the colours and opacities of `tree`'s leaves (a tree of the
   * structure Apply returned, e.g. as delivered by the view) in `attrs`.
   */
  void FillAttributes(vtkDataObject* tree, vtkCompositeDataDisplayAttributes* attrs) const;

protected:
  vtkScanlineBlockSelection();
  ~vtkScanlineBlockSelection() override;

private:
  vtkScanlineBlockSelection(const vtkScanlineBlockSelection&) = delete;
  void operator=(const vtkScanlineBlockSelection&) = delete;

  std::vector<std::string> Selectors{ "/" };
  std::map<std::string, std::array<double, 3>> Colors;
  std::map<std::string, double> Opacities;
  std::string Assembly = "Hierarchy";
  // Per leaf flat index, from the last Apply.
  std::map<unsigned int, std::array<double, 3>> LeafColors;
  std::map<unsigned int, double> LeafOpacities;
  int Hidden = 0;
};

#endif
