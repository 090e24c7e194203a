#include "EnumNames.h"

#include "vtkScanlineVolumeMapper.h"

namespace scanline
{
const EnumNames& OverlapNames()
{
  static const EnumNames names = { { "average", vtkScanlineVolumeMapper::AVERAGE },
    { "priority", vtkScanlineVolumeMapper::PRIORITY }, { "sum", vtkScanlineVolumeMapper::SUM } };
  return names;
}

const EnumNames& PriorityNames()
{
  static const EnumNames names = { { "finest", vtkScanlineVolumeMapper::FINEST_CELL },
    { "order", vtkScanlineVolumeMapper::BLOCK_ORDER } };
  return names;
}

const EnumNames& IntegrationNames()
{
  static const EnumNames names = { { "homogeneous", vtkScanlineVolumeMapper::HOMOGENEOUS },
    { "preintegrated", vtkScanlineVolumeMapper::PRE_INTEGRATED },
    { "subdivided", vtkScanlineVolumeMapper::SUBDIVIDED } };
  return names;
}

const EnumNames& BlendNames()
{
  static const EnumNames names = { { "composite", vtkVolumeMapper::COMPOSITE_BLEND },
    { "max", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND },
    { "min", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND },
    { "average", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND },
    { "additive", vtkVolumeMapper::ADDITIVE_BLEND },
    { "isosurface", vtkVolumeMapper::ISOSURFACE_BLEND },
    { "slice", vtkVolumeMapper::SLICE_BLEND } };
  return names;
}

std::string NameOf(const EnumNames& names, int value)
{
  for (const EnumName& n : names)
  {
    if (n.value == value)
    {
      return n.name;
    }
  }
  return std::to_string(value);
}

std::string Alternatives(const EnumNames& names)
{
  std::string all;
  for (const EnumName& n : names)
  {
    all += (all.empty() ? "" : "|") + std::string(n.name);
  }
  return all;
}
}
