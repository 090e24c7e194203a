// The names scanline-render gives the values of the mapper's enumerated
// settings: one table per setting, read by the option parser, --help and
// --stats, so that the three always agree.
#ifndef scanline_render_EnumNames_h
#define scanline_render_EnumNames_h

#include <string>
#include <vector>

namespace scanline
{
struct EnumName
{
  const char* name;
  int value;
};

using EnumNames = std::vector<EnumName>;

/// vtkScanlineVolumeMapper::OverlapPolicies.
const EnumNames& OverlapNames();
/// vtkScanlineVolumeMapper::PriorityRules.
const EnumNames& PriorityNames();
/// vtkScanlineVolumeMapper::IntegrationMethods ("subdivided" takes ":N"
/// on the command line).
const EnumNames& IntegrationNames();
/// vtkVolumeMapper::BlendModes.
const EnumNames& BlendNames();

/// The name of value in the table, or its number when it has none.
std::string NameOf(const EnumNames& names, int value);

/// "a|b|c".
std::string Alternatives(const EnumNames& names);
}

#endif
