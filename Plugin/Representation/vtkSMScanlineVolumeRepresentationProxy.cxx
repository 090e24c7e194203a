#include "vtkSMScanlineVolumeRepresentationProxy.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPVXMLElement.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMDoubleVectorProperty.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMPropertyLink.h"

#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

vtkStandardNewMacro(vtkSMScanlineVolumeRepresentationProxy);

namespace
{
// The composite's groups that style its surface (ParaView 5.11 to 6.1 use
// these labels). Every property in them is for polygons and ParaView's own
// mappers, except those the volume's shading reads.
const char* const SurfaceGroups[] = { "Scalar Coloring", "Styling", "Lighting", "Texturing",
  "Surface Normals", "Edge Styling", "Backface Styling", "Ray Tracing" };
// Shading of the volume (vtkVolumeProperty), used when Shade is on.
const char* const ShadingControls[] = { "Ambient", "Diffuse", "Specular", "SpecularPower" };
// Controls of other groups that only the OpenGL polygon mappers use.
const char* const PolygonControls[] = { "CoordinateShiftScaleMethod", "Triangulate",
  "UseShaderReplacements", "ShaderReplacements", "NonlinearSubdivisionLevel",
  "MatchBoundariesIgnoringCellOrder", "BlockColorsDistinctValues" };

template<std::size_t N>
bool listed(const char* const (&list)[N], const char* name)
{
  return name && std::any_of(std::begin(list), std::end(list),
                   [name](const char* entry) { return std::strcmp(entry, name) == 0; });
}

bool hidesForScanline(vtkPVXMLElement* element)
{
  const char* value = element->GetAttribute("value");
  const char* inverse = element->GetAttribute("inverse");
  return value && inverse &&
         std::strcmp(value, vtkSMScanlineVolumeRepresentationProxy::TypeName()) == 0 &&
         std::strcmp(inverse, "1") == 0;
}
} // namespace

vtkSMScanlineVolumeRepresentationProxy::vtkSMScanlineVolumeRepresentationProxy() = default;

vtkSMScanlineVolumeRepresentationProxy::~vtkSMScanlineVolumeRepresentationProxy()
{
  if (this->ObservedRepresentation)
  {
    this->ObservedRepresentation->RemoveObserver(this->RepresentationObserver);
  }
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::CreateVTKObjects()
{
  if (this->ObjectsCreated)
  {
    return;
  }
  this->Superclass::CreateVTKObjects();
  // The composite representation (Surface, Volume, ..., Scan-line Volume)
  // owns the "Representation" property; watching it catches every way of
  // switching: the panel, SetRepresentationType and a plain property set.
  vtkSMProxy* parent = this->GetParentProxy();
  vtkSMProperty* type = parent ? parent->GetProperty("Representation") : nullptr;
  if (type && !this->ObservedRepresentation)
  {
    this->ObservedRepresentation = type;
    this->RepresentationObserver = type->AddObserver(vtkCommand::ModifiedEvent, this,
      &vtkSMScanlineVolumeRepresentationProxy::OnRepresentationModified);
  }
  this->LinkBlockProperties();
  this->HideInertControls();
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::HideInertControls()
{
  // The panel (pqProxyWidget) hides a property's widget when any decorator in
  // the property's hints says so. Each inert property gets its own copy of its
  // hints plus one decorator that is false only for Scan-line Volume, so
  // Surface, Volume and the rest show exactly what they show without the
  // plugin. This composite's properties are its own: nothing is shared with
  // other representations.
  vtkSMProxy* parent = this->GetParentProxy();
  if (!parent)
  {
    return;
  }
  for (size_t g = 0; g < parent->GetNumberOfPropertyGroups(); ++g)
  {
    vtkSMPropertyGroup* group = parent->GetPropertyGroup(g);
    const bool surfaceGroup = listed(SurfaceGroups, group->GetXMLLabel());
    for (unsigned int i = 0; i < group->GetNumberOfProperties(); ++i)
    {
      const char* name = group->GetPropertyName(i);
      if ((surfaceGroup && !listed(ShadingControls, name)) || listed(PolygonControls, name))
      {
        HideForScanline(group->GetProperty(i));
      }
    }
  }
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::HideForScanline(vtkSMProperty* property)
{
  if (!property)
  {
    return;
  }
  vtkNew<vtkPVXMLElement> hints;
  hints->SetName("Hints");
  if (vtkPVXMLElement* old = property->GetHints())
  {
    for (unsigned int i = 0; i < old->GetNumberOfNestedElements(); ++i)
    {
      if (hidesForScanline(old->GetNestedElement(i)))
      {
        return; // in two groups, or a second call
      }
    }
    old->CopyTo(hints);
  }
  vtkNew<vtkPVXMLElement> decorator;
  decorator->SetName("PropertyWidgetDecorator");
  decorator->AddAttribute("type", "GenericDecorator");
  decorator->AddAttribute("mode", "visibility");
  decorator->AddAttribute("property", "Representation");
  decorator->AddAttribute("value", TypeName());
  decorator->AddAttribute("inverse", "1");
  hints->AddNestedElement(decorator);
  property->SetHints(hints);
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::LinkBlockProperties()
{
  // The Multiblock Inspector edits the composite's exposed block properties,
  // which belong to its Surface subproxy in every representation (those
  // sharing Volume's properties too): each is linked one way to ours.
  vtkSMProxy* parent = this->GetParentProxy();
  if (!parent || !this->BlockLinks.empty())
  {
    return;
  }
  for (const char* name : { "BlockSelectors", "BlockColors", "BlockOpacities", "Assembly" })
  {
    vtkSMProperty* theirs = parent->GetProperty(name);
    vtkSMProperty* ours = this->GetProperty(name);
    if (!theirs || !ours || theirs == ours)
    {
      continue;
    }
    vtkNew<vtkSMPropertyLink> link;
    link->AddLinkedProperty(parent, name, vtkSMLink::INPUT);
    link->AddLinkedProperty(this, name, vtkSMLink::OUTPUT);
    ours->Copy(theirs);
    this->BlockLinks.emplace_back(link.GetPointer());
  }
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::OnRepresentationModified()
{
  const char* type = vtkSMPropertyHelper(this->ObservedRepresentation).GetAsString();
  if (type && std::strcmp(type, TypeName()) == 0)
  {
    PickColorArray(this->GetParentProxy());
  }
}

//----------------------------------------------------------------------------
bool vtkSMScanlineVolumeRepresentationProxy::PickColorArray(vtkSMProxy* parent)
{
  auto* rep = vtkSMPVRepresentationProxy::SafeDownCast(parent);
  vtkSMProperty* colorArray = rep ? rep->GetProperty("ColorArrayName") : nullptr;
  if (!colorArray)
  {
    return false;
  }
  vtkSMPropertyHelper current(colorArray);
  const char* name = current.GetInputArrayNameToProcess();
  const int association = current.GetInputArrayAssociation();
  if (name && name[0] &&
      (association == vtkDataObject::POINT || association == vtkDataObject::CELL))
  {
    return false; // already a volume can render
  }
  auto* arrays = colorArray->FindDomain<vtkSMArrayListDomain>();
  if (!arrays)
  {
    return false;
  }
  // A point array first: it interpolates across cells, as Volume prefers.
  for (int wanted :
    { static_cast<int>(vtkDataObject::POINT), static_cast<int>(vtkDataObject::CELL) })
  {
    for (unsigned int i = 0; i < arrays->GetNumberOfStrings(); ++i)
    {
      if (arrays->GetFieldAssociation(i) == wanted &&
          rep->SetScalarColoring(arrays->GetString(i), wanted))
      {
        rep->RescaleTransferFunctionToDataRange(true);
        return true;
      }
    }
  }
  return false;
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::SetPropertyModifiedFlag(const char* name, int flag)
{
  if (!this->Reverting && name && std::strcmp(name, "ScalarOpacityUnitDistance") == 0)
  {
    auto* p = vtkSMDoubleVectorProperty::SafeDownCast(this->GetProperty(name));
    const double v = p && p->GetNumberOfElements() > 0 ? p->GetElement(0) : 1.0;
    if (!(v > 0.0) || !std::isfinite(v))
    {
      // Before the objects exist the value comes from the bounds domain
      // without an input (0): put back quietly, the input's default follows.
      if (this->ObjectsCreated)
        vtkErrorMacro("Scan-line Volume: ScalarOpacityUnitDistance must be a positive number, not "
                      << v << "; kept " << this->AcceptedUnitDistance << ".");
      this->Reverting = true;
      p->SetElement(0, this->AcceptedUnitDistance);
      this->Reverting = false;
    }
    else
    {
      this->AcceptedUnitDistance = v;
    }
  }
  this->Superclass::SetPropertyModifiedFlag(name, flag);
}

//----------------------------------------------------------------------------
void vtkSMScanlineVolumeRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AcceptedUnitDistance: " << this->AcceptedUnitDistance << "\n";
}
