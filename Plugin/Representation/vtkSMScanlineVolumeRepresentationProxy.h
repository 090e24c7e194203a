/**
 * @class   vtkSMScanlineVolumeRepresentationProxy
 * @brief   Client-side proxy of "Scan-line Volume": keeps the properties a
 *          user sees equal to what the representation uses.
 *
 * What the server-side representation cannot do, because only the
 * proxy holds the values the panel and saved states show:
 *
 * - A ScalarOpacityUnitDistance that is not a positive finite number (0,
 *   negative, NaN, infinite) is refused with an error and the property goes
 *   back to the last accepted value (1 until one is accepted), so the panel,
 *   pvpython and saved states never show a value that is not in use.
 * - The block visibility, colour and opacity the Multiblock Inspector edits
 *   (the composite's BlockSelectors, BlockColors, BlockOpacities and
 *   Assembly, owned by its Surface subproxy) are linked one way to this
 *   proxy's, for the representations that share Volume's properties too.
 * - When the composite representation it belongs to switches to "Scan-line
 *   Volume" while it is not coloured by a point or cell array (solid colour,
 *   or a field array such as vtkBlockColors), it colours by the first point
 *   array, else the first cell array, and rescales the transfer functions,
 *   as ParaView's own "Volume" does (vtkSMPVRepresentationProxy).
 * - The composite's surface controls that do nothing to the volume (Scalar
 *   Coloring, Styling, Texturing, Surface Normals, Edge and Backface Styling,
 *   Ray Tracing, the lighting of polygons and the OpenGL-only options) get a
 *   panel decorator that hides them while "Scan-line Volume" is the chosen
 *   representation, as ParaView hides them for its own "Volume". Ambient,
 *   Diffuse, Specular and SpecularPower stay: the volume's shading uses them.
 */
#ifndef vtkSMScanlineVolumeRepresentationProxy_h
#define vtkSMScanlineVolumeRepresentationProxy_h

#include "ScanlineVolumeRepresentationModule.h" // For export macro
#include "vtkSMRepresentationProxy.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include <vector> // For std::vector

class vtkSMProperty;
class vtkSMPropertyLink;

class SCANLINEVOLUMEREPRESENTATION_EXPORT vtkSMScanlineVolumeRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMScanlineVolumeRepresentationProxy* New();
  vtkTypeMacro(vtkSMScanlineVolumeRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The representation type this proxy is offered as, in every extension.
  static const char* TypeName() { return "Scan-line Volume"; }

  /**
   * Colours the composite representation `parent` by its first point array,
   * else its first cell array, if it is not coloured by a point or cell
   * array now. Returns true when it picked one.
   */
  static bool PickColorArray(vtkSMProxy* parent);

protected:
  vtkSMScanlineVolumeRepresentationProxy();
  ~vtkSMScanlineVolumeRepresentationProxy() override;

  void CreateVTKObjects() override;
  void SetPropertyModifiedFlag(const char* name, int flag) override;

private:
  vtkSMScanlineVolumeRepresentationProxy(const vtkSMScanlineVolumeRepresentationProxy&) = delete;
  void operator=(const vtkSMScanlineVolumeRepresentationProxy&) = delete;

  void OnRepresentationModified();
  void LinkBlockProperties();
  void HideInertControls();
  static void HideForScanline(vtkSMProperty* property);

  double AcceptedUnitDistance = 1.0;
  bool Reverting = false;
  vtkWeakPointer<vtkSMProperty> ObservedRepresentation;
  unsigned long RepresentationObserver = 0;
  std::vector<vtkSmartPointer<vtkSMPropertyLink>> BlockLinks;
};

#endif
