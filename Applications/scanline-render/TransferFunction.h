// Transfer functions of scanline-render: ParaView preset files, explicit
// points and the defaults.
#ifndef scanline_render_TransferFunction_h
#define scanline_render_TransferFunction_h

#include "Options.h"

#include <array>
#include <string>
#include <vector>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;

namespace scanline
{
/// One colour-map preset as read from a ParaView preset JSON file.
struct Preset
{
  std::string name;
  std::string colorSpace;                     ///< "RGB", "HSV", "Lab", "Diverging", ... or empty
  std::vector<std::array<double, 4>> rgb;     ///< x, r, g, b
  std::vector<std::array<double, 4>> opacity; ///< x, o, midpoint, sharpness ("Points")
  std::array<double, 3> nanColor = { 1.0, 1.0, 0.0 };
  bool hasNanColor = false;
  bool useLogScale = false;
  bool absoluteRange = false; ///< "AbsoluteRange": true: keep the preset's own x values
};

/// Reads the preset called `name` (or the first one when empty) from a
/// ParaView colour-map preset file. Throws UsageError on any problem.
Preset ReadPreset(const std::string& file, const std::string& name);

/// What the transfer function was built from, for the --stats line.
struct TransferFunctionInfo
{
  std::array<double, 2> range = { 0.0, 1.0 };
  std::string colorSource;   ///< "default", "preset", "explicit"
  std::string opacitySource; ///< "default", "preset", "explicit"
};

/// Opacity at the top of the default linear opacity ramp (0 at the bottom).
constexpr double DefaultMaxOpacity = 0.2;

/// Fills the colour and opacity functions from the options over the scalar
/// range `range` (lo < hi).
TransferFunctionInfo BuildTransferFunction(const Options& options, std::array<double, 2> range,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);
}

#endif
