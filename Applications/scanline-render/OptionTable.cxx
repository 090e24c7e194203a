#include "OptionTable.h"

#include "EnumNames.h"
#include "ToolSettings.h"
#include "ValueParsing.h"
#include "vtkScanlineVolumeMapper.h"

#include <slv/Settings.h>

#include <cmath>
#include <sstream>

namespace scanline
{
namespace
{
namespace S = slv::settings;

const std::vector<std::string> kDemos = { "overlap", "single", "shuttle" };

std::string Num(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string Num(int v)
{
  return std::to_string(v);
}

/// "lo..hi", the form of integer and factor ranges in the help.
template<typename T>
std::string Range(const slv::Setting<T>& s)
{
  return Num(s.lo) + ".." + Num(s.hi);
}

/// "[lo,hi]", as the help writes intervals of reals.
template<typename T>
std::string Interval(const slv::Setting<T>& s)
{
  return "[" + Num(s.lo) + "," + Num(s.hi) + "]";
}

std::string Default(const std::string& text)
{
  return " (default " + text + ")";
}

/// A PLOT3D reader setting: parsed, and remembered for the check that
/// --xyz/--q were given.
OptionSpec Plot3DSwitch(const char* name, std::optional<bool> Plot3DOptions::*member)
{
  return { { name }, "0|1", "",
    [member](ParseState& s, const std::string& option, const std::string& value)
    {
      s.opt.plot3d.*member = ParseBool(option, value);
      s.plot3dSettings.push_back(option);
    } };
}

Vec3 NonZero(const std::string& option, const std::string& value, const char* what)
{
  const Vec3 v = ParseVec3(option, value);
  if (v[0] == 0 && v[1] == 0 && v[2] == 0)
  {
    throw UsageError(option + ": " + what);
  }
  return v;
}

std::vector<OptionGroup> MakeTable()
{
  const Options defaults;
  std::vector<OptionGroup> table;

  table.push_back({ "Input (one of):",
    {
      { { "-i", "--input" }, "FILE",
        "read FILE, also given alone: .vtm .vtu .vts .vti .vtr .vtp (and the parallel .pvt*), "
        "legacy .vtk, Exodus .ex2 .exo .e (all element blocks and all point/cell variables "
        "enabled)",
        [](ParseState& s, const std::string&, const std::string& value)
        {
          if (!s.opt.inputFile.empty())
          {
            throw UsageError(
              "only one input file can be given ('" + s.opt.inputFile + "' and '" + value + "')");
          }
          s.opt.inputFile = value;
        } },
      { { "--xyz" }, "FILE", "PLOT3D grid (vtkMultiBlockPLOT3DReader), with --q",
        [](ParseState& s, const std::string&, const std::string& value)
        { s.opt.plot3d.xyzFile = value; } },
      { { "--q" }, "FILE", "PLOT3D solution, with --xyz",
        [](ParseState& s, const std::string&, const std::string& value)
        { s.opt.plot3d.qFile = value; } },
      { { "--demo" }, "overlap|single|shuttle",
        "built-in scene: 3 intersecting curvilinear grids, one grid over the same box [-1,1]^3, "
        "or the thesis-size benchmark of 9 overset grids (941,159 points) around a space "
        "shuttle, array Density (default: overlap)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.demo = Choice(option, value, kDemos);
          s.demoGiven = true;
        } },
      { { "--demo-resolution" }, "N",
        "points per grid edge of overlap|single, " + Range(tool::demoResolution) +
          Default(Num(tool::demoResolution.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.demoResolution =
            ParseInt(option, value, tool::demoResolution.lo, tool::demoResolution.hi);
        } },
      { { "--demo-surface" }, "",
        "add an embedded surface to overlap|single: a translucent lit sphere (thesis 3.1.7)",
        [](ParseState& s, const std::string&, const std::string&) { s.opt.demoSurface = true; } },
      { { "--demo-scale" }, "S",
        "factor on the shuttle's grid dimensions, " + Range(tool::demoScale) +
          Default(Num(tool::demoScale.byDefault) + ": the thesis's Table 4.1"),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.demoScale = ParseDoubleIn(option, value, tool::demoScale.lo, tool::demoScale.hi);
          s.demoScaleGiven = true;
        } },
    },
    "" });

  table.push_back({ "PLOT3D reader settings (default: the reader's own defaults, i.e. binary, "
                    "single grid, no byte count, no IBLANK, big endian, single precision, "
                    "density):",
    {
      Plot3DSwitch("--plot3d-binary", &Plot3DOptions::binary),
      Plot3DSwitch("--multigrid", &Plot3DOptions::multiGrid),
      Plot3DSwitch("--byte-count", &Plot3DOptions::byteCount),
      Plot3DSwitch("--iblanking", &Plot3DOptions::iBlanking),
      { { "--byte-order" }, "big|little", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.plot3d.littleEndian = Choice(option, value, { "big", "little" }) == "little";
          s.plot3dSettings.push_back(option);
        } },
      Plot3DSwitch("--double", &Plot3DOptions::doublePrecision),
      Plot3DSwitch("--auto-detect", &Plot3DOptions::autoDetect),
      { { "--function" }, "N",
        "scalar function number, " + Range(tool::plot3dFunction) +
          " (100 density, 110 "
          "pressure, 120 temperature, 153 velocity magnitude, ...)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.plot3d.function =
            ParseInt(option, value, tool::plot3dFunction.lo, tool::plot3dFunction.hi);
          s.plot3dSettings.push_back(option);
        } },
    },
    "" });

  table.push_back({ "Scalars:",
    {
      { { "--array" }, "NAME",
        "point array to render (default: the active point scalars, else a 1-component point "
        "array, else the cell scalars or a 1-component cell array, else any array)",
        [](ParseState& s, const std::string&, const std::string& value)
        {
          s.opt.arrayName = value;
          if (s.opt.cellArray)
          {
            throw UsageError("--array and --cell-array cannot be used together");
          }
        } },
      { { "--cell-array" }, "NAME", "cell array to render",
        [](ParseState& s, const std::string&, const std::string& value)
        {
          if (!s.opt.arrayName.empty() && !s.opt.cellArray)
          {
            throw UsageError("--array and --cell-array cannot be used together");
          }
          s.opt.arrayName = value;
          s.opt.cellArray = true;
        } },
      { { "--vector-mode" }, "component0|magnitude|component:N",
        "what a multi-component array renders: component 0 (default), the magnitude, or "
        "component N in " +
          Range(S::vectorComponent) + " (the mapper's VectorMode)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const std::string prefix = "component:";
          if (value == "component0")
            s.opt.vectorMode = vtkScanlineVolumeMapper::DISABLED;
          else if (value == "magnitude")
            s.opt.vectorMode = vtkScanlineVolumeMapper::MAGNITUDE;
          else if (value.compare(0, prefix.size(), prefix) == 0)
          {
            s.opt.vectorMode = vtkScanlineVolumeMapper::COMPONENT;
            s.opt.vectorComponent = ParseInt(
              option, value.substr(prefix.size()), S::vectorComponent.lo, S::vectorComponent.hi);
          }
          else
            throw UsageError(
              option + " takes component0, magnitude or component:N, not '" + value + "'");
        } },
    },
    "" });

  table.push_back({ "Output:",
    {
      { { "-o", "--output" }, "FILE.png",
        "PNG image (default scanline.png unless only --output-float is given)",
        [](ParseState& s, const std::string&, const std::string& value)
        {
          s.opt.output = value;
          s.outputGiven = true;
        } },
      { { "--output-float" }, "FILE.vti", "the mapper's float32 premultiplied RGBA image",
        [](ParseState& s, const std::string&, const std::string& value)
        { s.opt.outputFloat = value; } },
      { { "--stats" }, "", "print one JSON line of render statistics to stdout",
        [](ParseState& s, const std::string&, const std::string&) { s.opt.stats = true; } },
      { { "--size" }, "WxH",
        "image size in pixels, each " + Range(tool::imageSize) +
          Default(Num(defaults.width) + "x" + Num(defaults.height)),
        [](ParseState& s, const std::string& option, const std::string& value)
        { ParseSize(option, value, s.opt.width, s.opt.height); } },
      { { "--background" }, "r,g,b",
        "background colour, components in [0,1]" +
          Default(Num(defaults.background[0]) + "," + Num(defaults.background[1]) + "," +
                  Num(defaults.background[2])),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const Vec3 c = ParseVec3(option, value);
          for (double v : c)
          {
            if (v < 0 || v > 1)
            {
              throw UsageError(option + ": colour components must be in [0,1]");
            }
          }
          s.opt.background = c;
        } },
    },
    "" });

  table.push_back({ "Mapper:",
    {
      { { "--overlap" }, Alternatives(OverlapNames()),
        "overlap policy" + Default(NameOf(OverlapNames(), S::overlapPolicy.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.overlapPolicy = ParseEnum(option, value, OverlapNames()); } },
      { { "--priority" }, Alternatives(PriorityNames()),
        "priority rule" + Default(NameOf(PriorityNames(), S::priorityRule.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.priorityRule = ParseEnum(option, value, PriorityNames()); } },
      { { "--early-termination" }, "X",
        "opacity in " + Interval(S::earlyTerminationOpacity) +
          Default(Num(S::earlyTerminationOpacity.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.earlyTermination = ParseDoubleIn(
            option, value, S::earlyTerminationOpacity.lo, S::earlyTerminationOpacity.hi);
        } },
      { { "--image-sample-distance" }, "X",
        "pixels per ray along each axis, in " + Interval(S::imageSampleDistance) +
          Default(Num(S::imageSampleDistance.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.imageSampleDistance =
            ParseDoubleIn(option, value, S::imageSampleDistance.lo, S::imageSampleDistance.hi);
        } },
      { { "--threads" }, "N",
        "scan-line threads, " + Range(S::numberOfThreads) + ", 0 = all" +
          Default(Num(S::numberOfThreads.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value) {
          s.opt.threads = ParseInt(option, value, S::numberOfThreads.lo, S::numberOfThreads.hi);
        } },
      { { "--integration" }, "homogeneous|preintegrated|subdivided:N",
        "per-interval integration" +
          Default(NameOf(IntegrationNames(), S::integrationMethod.byDefault)) +
          "; subdivided: N homogeneous sub-steps, " + Range(S::subdivisions) +
          Default(Num(S::subdivisions.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const std::string subdivided =
            NameOf(IntegrationNames(), vtkScanlineVolumeMapper::SUBDIVIDED) + ":";
          if (value.rfind(subdivided, 0) == 0)
          {
            s.opt.integration = vtkScanlineVolumeMapper::SUBDIVIDED;
            s.opt.subdivisions = ParseInt(
              option, value.substr(subdivided.size()), S::subdivisions.lo, S::subdivisions.hi);
            return;
          }
          // Subdivided alone is no choice: it needs its N.
          EnumNames plain;
          for (const EnumName& n : IntegrationNames())
          {
            if (n.value != vtkScanlineVolumeMapper::SUBDIVIDED)
            {
              plain.push_back(n);
            }
          }
          s.opt.integration = ParseEnum(option, value, plain);
        } },
      { { "--preintegration-table" }, "N",
        "pre-integration table side, " + Range(S::preIntegrationTableSize) +
          Default(Num(S::preIntegrationTableSize.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.preIntegrationTableSize =
            ParseInt(option, value, S::preIntegrationTableSize.lo, S::preIntegrationTableSize.hi);
        } },
      { { "--quad-split" }, Num(S::quadSplit.lo) + "|" + Num(S::quadSplit.hi),
        "triangles per quadrilateral face" + Default(Num(S::quadSplit.byDefault)) + "; " +
          Num(S::quadSplit.hi) + " adds a centre point, independent of the diagonal",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          // The two values the mapper tells apart (below 3 means 2).
          const std::string lo = Num(S::quadSplit.lo), hi = Num(S::quadSplit.hi);
          s.opt.quadSplit =
            Choice(option, value, { lo, hi }) == lo ? S::quadSplit.lo : S::quadSplit.hi;
        } },
      { { "--blend" }, Alternatives(BlendNames()),
        "blend mode" + Default(NameOf(BlendNames(), S::blendMode.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.blend = ParseEnum(option, value, BlendNames()); } },
      { { "--iso-values" }, "v[,v...]",
        "with --blend isosurface: the scalar values of the surfaces (data units; default 0, "
        "as vtkVolumeProperty)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.isoValues.clear();
          for (const std::string& part : Split(value, ','))
          {
            const double v = ParseDouble(option, part);
            if (!std::isfinite(v))
              throw UsageError(option + ": '" + part + "' is not a finite number");
            s.opt.isoValues.push_back(v);
          }
        } },
      { { "--slice-plane" }, "ox,oy,oz,nx,ny,nz",
        "with --blend slice: the plane sampled (world coordinates; default through the data's "
        "centre, normal +z)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const std::vector<double> v = ParseNumbers(option, value, 6, "ox,oy,oz,nx,ny,nz");
          if (v[3] == 0 && v[4] == 0 && v[5] == 0)
          {
            throw UsageError(option + ": the normal must not be zero, got '" + value + "'");
          }
          s.opt.slicePlane = std::array<double, 6>{ v[0], v[1], v[2], v[3], v[4], v[5] };
        } },
      { { "--clip-plane" }, "ox,oy,oz,nx,ny,nz", "keep the side the normal points to (repeatable)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const std::vector<double> v = ParseNumbers(option, value, 6, "ox,oy,oz,nx,ny,nz");
          if (v[3] == 0 && v[4] == 0 && v[5] == 0)
          {
            throw UsageError(option + ": the normal must not be zero, got '" + value + "'");
          }
          s.opt.clipPlanes.push_back({ v[0], v[1], v[2], v[3], v[4], v[5] });
        } },
    },
    "" });

  table.push_back({ "k-d tree (thesis 3.4; vtkScanlineKdTreeFilter, built once on the loaded "
                    "data):",
    {
      { { "--kdtree" }, "",
        "attach the tree: culls subtrees outside the view and the restrict box (same image)",
        [](ParseState& s, const std::string&, const std::string&) { s.opt.kdTree = true; } },
      { { "--leaf-threshold" }, "N",
        "tree leaf threshold, " + Range(tool::leafThreshold) +
          Default(Num(tool::leafThreshold.byDefault)),
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.leafThreshold =
            ParseInt(option, value, tool::leafThreshold.lo, tool::leafThreshold.hi);
        } },
      { { "--crop" }, "x0,x1,y0,y1,z0,z1",
        "restrict box: composite only inside it (works with or without --kdtree)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const std::vector<double> v = ParseNumbers(option, value, 6, "x0,x1,y0,y1,z0,z1");
          for (int a = 0; a < 3; ++a)
          {
            if (!(v[2 * a] <= v[2 * a + 1]))
            {
              throw UsageError(
                option + ": each minimum must not exceed its maximum, got '" + value + "'");
            }
          }
          s.opt.crop = std::array<double, 6>{ v[0], v[1], v[2], v[3], v[4], v[5] };
        } },
      { { "--preview-depth" }, "D",
        "draw the tree's approximation down to depth D, 0.." + Num(S::previewDepth.hi) +
          ", instead of the cells (implies --kdtree)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          // The setting's -1 (render the cells) is this option left out.
          s.opt.previewDepth = ParseInt(option, value, 0, S::previewDepth.hi);
          s.opt.kdTree = true;
        } },
      { { "--preview-tolerance" }, "T",
        "with --preview-depth: stop refining nodes whose error is at most T (>= " +
          Num(S::previewTolerance.lo) + ", default " + Num(S::previewTolerance.byDefault) + ")",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.previewTolerance =
            ParseDoubleIn(option, value, S::previewTolerance.lo, S::previewTolerance.hi);
        } },
    },
    "" });

  table.push_back({ "Camera (relative to renderer->ResetCamera() on the data bounds, applied in "
                    "this order: Azimuth, Elevation, OrthogonalizeViewUp, Zoom):",
    {
      { { "--azimuth" }, "DEG", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.azimuth = ParseDouble(option, value); } },
      { { "--elevation" }, "DEG", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.elevation = ParseDouble(option, value); } },
      { { "--zoom" }, "FACTOR", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.zoom = ParsePositive(option, value); } },
    },
    "" });

  table.push_back({ "Explicit camera (replaces the reset camera's values that are given):",
    {
      { { "--camera-position" }, "x,y,z", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.cameraPosition = ParseVec3(option, value); } },
      { { "--focal-point" }, "x,y,z", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.focalPoint = ParseVec3(option, value); } },
      { { "--view-up" }, "x,y,z", "",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.viewUp = NonZero(option, value, "the view-up vector must not be zero"); } },
      { { "--view-angle" }, "DEG", "perspective view angle in (0,180) (default 30)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const double a = ParseDouble(option, value);
          if (!(a > 0 && a < 180))
          {
            throw UsageError(option + ": the view angle must be in (0, 180) degrees");
          }
          s.opt.viewAngle = a;
        } },
      { { "--parallel-projection" }, "", "orthographic projection",
        [](ParseState& s, const std::string&, const std::string&)
        { s.opt.parallelProjection = true; } },
      { { "--parallel-scale" }, "S", "parallel scale (implies --parallel-projection)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          s.opt.parallelScale = ParsePositive(option, value);
          s.opt.parallelProjection = true;
        } },
    },
    "--demo shuttle given none of these (--zoom and --parallel-* aside) views the shuttle "
    "with --view-up 0,0,1 --camera-position 0,-4.75,0.05 --azimuth -35 --elevation 25, and "
    "--zoom 1.15 unless --zoom is given." });

  table.push_back({ "Transfer function (default: 'Cool to Warm' colours and a linear opacity "
                    "ramp from 0 to 0.2 over the scalar range):",
    {
      { { "--preset" }, "FILE.json",
        "ParaView colour-map preset file (JSON array of objects with Name, RGBPoints, "
        "optional Points, ColorSpace); rescaled to the scalar range unless the preset has "
        "\"AbsoluteRange\": true",
        [](ParseState& s, const std::string&, const std::string& value)
        { s.opt.presetFile = value; } },
      { { "--preset-name" }, "NAME",
        "which preset of the file (default: the first one with RGBPoints)",
        [](ParseState& s, const std::string&, const std::string& value)
        {
          s.opt.presetName = value;
          s.presetNameGiven = true;
        } },
      { { "--color", "--colour" }, "s:r:g:b,...",
        "colour points (scalar values in data units, r,g,b in [0,1]); overrides the preset's "
        "colours",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.colorPoints = ParseColorPoints(option, value); } },
      { { "--opacity" }, "s:o,...",
        "opacity points (data units, o in [0,1]); overrides the preset's opacities",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.opacityPoints = ParseOpacityPoints(option, value); } },
      { { "--scalar-range" }, "lo,hi",
        "range the preset or default ramps cover (default: the array's range over all "
        "blocks, component 0)",
        [](ParseState& s, const std::string& option, const std::string& value)
        {
          const auto parts = Split(value, ',');
          if (parts.size() != 2)
          {
            throw UsageError(option + ": expected lo,hi");
          }
          const double lo = ParseDouble(option, parts[0]);
          const double hi = ParseDouble(option, parts[1]);
          if (!(lo < hi))
          {
            throw UsageError(option + ": lo must be less than hi");
          }
          s.opt.scalarRange = std::array<double, 2>{ lo, hi };
        } },
      { { "--unit-distance" }, "D", "scalar opacity unit distance (default: bounds diagonal / 100)",
        [](ParseState& s, const std::string& option, const std::string& value)
        { s.opt.unitDistance = ParsePositive(option, value); } },
    },
    "" });

  table.push_back({ "",
    {
      { { "-h", "--help" }, "", "this text",
        [](ParseState& s, const std::string&, const std::string&) { s.opt.help = true; } },
    },
    "" });
  return table;
}
}

const std::vector<OptionGroup>& OptionTable()
{
  static const std::vector<OptionGroup> table = MakeTable();
  return table;
}

const OptionSpec* FindOption(const std::string& name)
{
  for (const OptionGroup& group : OptionTable())
  {
    for (const OptionSpec& spec : group.options)
    {
      for (const std::string& n : spec.names)
      {
        if (n == name)
        {
          return &spec;
        }
      }
    }
  }
  return nullptr;
}
}
