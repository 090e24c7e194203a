// Ranges and defaults of scanline-render's own settings (those of its demo
// scenes, readers and filters), in the form of slv::settings, which holds
// the mapper's. The option table and Options read both.
#ifndef scanline_render_ToolSettings_h
#define scanline_render_ToolSettings_h

#include <slv/Settings.h>

namespace scanline
{
namespace tool
{
// clang-format off
/// Points per grid edge of the overlap and single demos.
inline constexpr slv::Setting<int> demoResolution{ "--demo-resolution", 2, 257, 17 };
/// Factor on the shuttle demo's grid dimensions (1: the thesis's Table 4.1).
inline constexpr slv::Setting<double> demoScale{ "--demo-scale", 0.1, 4.0, 1.0 };
/// Image width and height in pixels.
inline constexpr slv::Setting<int> imageSize{ "--size", 1, 16384, 500 };
/// vtkMultiBlockPLOT3DReader's scalar function number (its default: density).
inline constexpr slv::Setting<int> plot3dFunction{ "--function", 100, 999, 100 };
/// vtkScanlineKdTreeFilter's LeafThreshold (its default).
inline constexpr slv::Setting<int> leafThreshold{ "--leaf-threshold", 1, 10000000, 256 };
// clang-format on
}
}

#endif
