#include "vtkSMScanlineVolumeRepresentationProxy.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMDoubleVectorProperty.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMPropertyLink.h"

#include "vtkNew.h"

#include <cmath>
#include <cstring>
#include <string>

vtkStandardNewMacro(vtkSMScanlineVolumeRepresentationProxy);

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
