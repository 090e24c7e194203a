#include "Options.h"

#include "OptionTable.h"

#include <vtkVolumeMapper.h>

namespace scanline
{
//------------------------------------------------------------------------------
Options ParseOptions(int argc, char* argv[])
{
  ParseState s;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    std::optional<std::string> inlineValue;
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0)
    {
      const auto eq = arg.find('=');
      if (eq != std::string::npos)
      {
        inlineValue = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
      }
    }
    const OptionSpec* spec = FindOption(arg);
    if (!spec)
    {
      if (!arg.empty() && arg[0] == '-' && arg != "-")
      {
        throw UsageError("unknown option '" + arg + "' (see --help)");
      }
      // The input file, given alone: as -i FILE.
      spec = FindOption("--input");
      inlineValue = arg;
    }
    std::string value;
    if (spec->argument.empty())
    {
      if (inlineValue)
      {
        throw UsageError("option " + arg + " takes no value");
      }
    }
    else if (inlineValue)
    {
      value = *inlineValue;
    }
    else if (i + 1 < argc)
    {
      value = argv[++i];
    }
    else
    {
      throw UsageError("option " + arg + " needs a value");
    }
    spec->action(s, arg, value);
  }

  if (s.opt.help)
  {
    return s.opt;
  }

  // Input: exactly one source; the demo is the default.
  const bool havePlot3D = !s.opt.plot3d.xyzFile.empty();
  const int sources =
    (s.opt.inputFile.empty() ? 0 : 1) + (havePlot3D ? 1 : 0) + (s.demoGiven ? 1 : 0);
  if (sources > 1)
  {
    throw UsageError("give only one input: a FILE, --xyz/--q or --demo");
  }
  if (!s.opt.plot3d.qFile.empty() && !havePlot3D)
  {
    throw UsageError("--q needs --xyz (the PLOT3D grid file)");
  }
  if (havePlot3D && s.opt.plot3d.qFile.empty())
  {
    throw UsageError("--xyz needs --q (the PLOT3D solution file)");
  }
  if (!s.plot3dSettings.empty() && !havePlot3D)
  {
    throw UsageError(s.plot3dSettings.front() + " is a PLOT3D reader setting and needs --xyz/--q");
  }
  if (sources == 0)
  {
    s.opt.demo = "overlap";
  }
  if (s.opt.leafThreshold && !s.opt.kdTree)
  {
    throw UsageError("--leaf-threshold applies with --kdtree or --preview-depth only");
  }
  if (s.opt.previewTolerance && !s.opt.previewDepth)
  {
    throw UsageError("--preview-tolerance applies with --preview-depth only");
  }
  if (s.demoScaleGiven && s.opt.demo != "shuttle")
  {
    throw UsageError("--demo-scale applies to --demo shuttle only");
  }
  if (s.opt.demoSurface && (s.opt.demo.empty() || s.opt.demo == "shuttle"))
  {
    throw UsageError("--demo-surface applies to --demo overlap|single only");
  }
  if (s.opt.demo == "shuttle" && !s.opt.azimuth && !s.opt.elevation && !s.opt.cameraPosition &&
      !s.opt.focalPoint && !s.opt.viewUp && !s.opt.viewAngle)
  {
    // The shuttle's default view: from the side, turned towards the nose
    // and raised, z up (the reset camera looks down on the wings).
    s.opt.viewUp = Vec3{ 0.0, 0.0, 1.0 };
    s.opt.cameraPosition = Vec3{ 0.0, -4.75, 0.05 };
    s.opt.azimuth = -35.0;
    s.opt.elevation = 25.0;
    if (!s.opt.zoom)
    {
      s.opt.zoom = 1.15;
    }
  }
  if (!s.opt.isoValues.empty() && s.opt.blend != vtkVolumeMapper::ISOSURFACE_BLEND)
  {
    throw UsageError("--iso-values applies with --blend isosurface only");
  }
  if (s.opt.slicePlane && s.opt.blend != vtkVolumeMapper::SLICE_BLEND)
  {
    throw UsageError("--slice-plane applies with --blend slice only");
  }
  if (s.presetNameGiven && s.opt.presetFile.empty())
  {
    throw UsageError("--preset-name needs --preset FILE");
  }
  if (s.opt.cameraPosition && s.opt.focalPoint && *s.opt.cameraPosition == *s.opt.focalPoint)
  {
    throw UsageError("--camera-position and --focal-point must differ");
  }

  // Output: PNG by default, unless only the float image was asked for.
  if (!s.outputGiven && s.opt.outputFloat.empty())
  {
    s.opt.output = "scanline.png";
  }
  if (s.outputGiven && s.opt.output.empty())
  {
    throw UsageError("--output needs a file name");
  }
  return s.opt;
}
}
