#include "Options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace scanline
{
namespace
{
std::string Trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos)
  {
    return std::string();
  }
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep)
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true)
  {
    const auto pos = s.find(sep, start);
    parts.push_back(
      Trim(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
    if (pos == std::string::npos)
    {
      break;
    }
    start = pos + 1;
  }
  return parts;
}

double ParseDouble(const std::string& option, const std::string& text)
{
  const std::string t = Trim(text);
  if (t.empty())
  {
    throw UsageError(option + ": expected a number, got an empty value");
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
  {
    throw UsageError(option + ": '" + text + "' is not a number");
  }
  if (errno == ERANGE || !std::isfinite(v))
  {
    throw UsageError(option + ": '" + text + "' is out of range");
  }
  return v;
}

double ParseDoubleIn(const std::string& option, const std::string& text, double lo, double hi)
{
  const double v = ParseDouble(option, text);
  if (v < lo || v > hi)
  {
    std::ostringstream os;
    os << option << ": " << text << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(os.str());
  }
  return v;
}

double ParsePositive(const std::string& option, const std::string& text)
{
  const double v = ParseDouble(option, text);
  if (!(v > 0))
  {
    throw UsageError(option + ": expected a positive number, got '" + text + "'");
  }
  return v;
}

int ParseInt(const std::string& option, const std::string& text, long lo, long hi)
{
  const std::string t = Trim(text);
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || end == t.c_str() || *end != '\0')
  {
    throw UsageError(option + ": '" + text + "' is not an integer");
  }
  if (errno == ERANGE || v < lo || v > hi)
  {
    std::ostringstream os;
    os << option << ": " << text << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(os.str());
  }
  return static_cast<int>(v);
}

bool ParseBool(const std::string& option, const std::string& text)
{
  const std::string t = Trim(text);
  if (t == "1" || t == "true" || t == "on" || t == "yes")
  {
    return true;
  }
  if (t == "0" || t == "false" || t == "off" || t == "no")
  {
    return false;
  }
  throw UsageError(option + ": expected 0 or 1, got '" + text + "'");
}

Vec3 ParseVec3(const std::string& option, const std::string& text)
{
  const auto parts = Split(text, ',');
  if (parts.size() != 3)
  {
    throw UsageError(option + ": expected x,y,z, got '" + text + "'");
  }
  return { ParseDouble(option, parts[0]), ParseDouble(option, parts[1]),
    ParseDouble(option, parts[2]) };
}

std::string Choice(
  const std::string& option, const std::string& text, const std::vector<std::string>& choices)
{
  for (const auto& c : choices)
  {
    if (text == c)
    {
      return c;
    }
  }
  std::string all;
  for (const auto& c : choices)
  {
    all += (all.empty() ? "" : "|") + c;
  }
  throw UsageError(option + ": expected " + all + ", got '" + text + "'");
}

void ParseSize(const std::string& option, const std::string& text, int& w, int& h)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    throw UsageError(option + ": expected WxH (e.g. 500x500), got '" + text + "'");
  }
  w = ParseInt(option, text.substr(0, x), 1, 16384);
  h = ParseInt(option, text.substr(x + 1), 1, 16384);
}

// "s:o,s:o,..." or "s:r:g:b,..." with the values after the scalar in [0,1].
template<std::size_t N>
std::vector<std::array<double, N>> ParsePointList(
  const std::string& option, const std::string& text, const char* form)
{
  std::vector<std::array<double, N>> points;
  for (const auto& item : Split(text, ','))
  {
    const auto fields = Split(item, ':');
    if (fields.size() != N)
    {
      throw UsageError(option + ": expected " + form + ", got '" + item + "'");
    }
    std::array<double, N> p;
    p[0] = ParseDouble(option, fields[0]);
    for (std::size_t c = 1; c < N; ++c)
    {
      p[c] = ParseDoubleIn(option, fields[c], 0.0, 1.0);
    }
    points.push_back(p);
  }
  return points;
}
}

//------------------------------------------------------------------------------
void PrintUsage(std::ostream& os, const char* program)
{
  os << "Usage: " << program << " [options] [FILE]\n"
     << "Scan-line volume rendering of (intersecting) curvilinear and unstructured grids.\n"
     << "With no arguments at all, renders the demo scene '--demo overlap' to scanline.png.\n"
     << "\n"
     << "Input (one of):\n"
     << "  FILE, -i/--input FILE   .vtm .vtu .vts .vti .vtr .vtp (and the parallel .pvt*),\n"
     << "                          legacy .vtk, Exodus .ex2 .exo .e (all element blocks and\n"
     << "                          all point/cell variables enabled)\n"
     << "  --xyz FILE --q FILE     PLOT3D grid and solution (vtkMultiBlockPLOT3DReader)\n"
     << "  --demo overlap|single|shuttle\n"
     << "                          built-in scene: 3 intersecting curvilinear grids, one\n"
     << "                          grid over the same box [-1,1]^3, or the thesis-size\n"
     << "                          benchmark of 9 overset grids (941,159 points) around a\n"
     << "                          space shuttle, array Density (default: overlap)\n"
     << "  --demo-resolution N     points per grid edge of overlap|single, 2..257\n"
     << "                          (default 17)\n"
     << "  --demo-surface          add an embedded surface to overlap|single: a\n"
     << "                          translucent lit sphere (thesis 3.1.7)\n"
     << "  --demo-scale S          factor on the shuttle's grid dimensions, 0.1..4\n"
     << "                          (default 1: the thesis's Table 4.1)\n"
     << "PLOT3D reader settings (default: the reader's own defaults, i.e. binary, single\n"
     << "grid, no byte count, no IBLANK, big endian, single precision, density):\n"
     << "  --plot3d-binary 0|1  --multigrid 0|1  --byte-count 0|1  --iblanking 0|1\n"
     << "  --byte-order big|little  --double 0|1  --auto-detect 0|1\n"
     << "  --function N            scalar function number (100 density, 110 pressure,\n"
     << "                          120 temperature, 153 velocity magnitude, ...)\n"
     << "\n"
     << "Scalars:\n"
     << "  --array NAME            point array to render (default: the active point\n"
     << "                          scalars, else a 1-component point array, else the\n"
     << "                          cell scalars or a 1-component cell array, else any\n"
     << "                          array; vectors render component 0)\n"
     << "  --cell-array NAME       cell array to render\n"
     << "\n"
     << "Output:\n"
     << "  -o, --output FILE.png   PNG image (default scanline.png unless only\n"
     << "                          --output-float is given)\n"
     << "  --output-float FILE.vti the mapper's float32 premultiplied RGBA image\n"
     << "  --stats                 print one JSON line of render statistics to stdout\n"
     << "  --size WxH              image size in pixels (default 500x500)\n"
     << "  --background r,g,b      background colour, components in [0,1] (default 0,0,0)\n"
     << "\n"
     << "Mapper:\n"
     << "  --overlap average|priority|sum   overlap policy (default average)\n"
     << "  --priority finest|order          priority rule (default finest)\n"
     << "  --early-termination X            opacity in [0,1] (default 0.99)\n"
     << "  --image-sample-distance X        in [1,32] (default 1)\n"
     << "  --threads N                      scan-line threads, 0 = all (default 0)\n"
     << "  --integration homogeneous|preintegrated|subdivided:N\n"
     << "                                   per-interval integration (default preintegrated;\n"
     << "                                   N sub-steps, 1..1024)\n"
     << "  --preintegration-table N         pre-integration table side, 16..1024 (default 256)\n"
     << "  --quad-split 2|4                 triangles per quadrilateral face (default 2; 4 adds\n"
     << "                                   a centre point, independent of the diagonal)\n"
     << "  --blend composite|max|min|average|additive\n"
     << "                                   blend mode (default composite)\n"
     << "  --clip-plane ox,oy,oz,nx,ny,nz   keep the side the normal points to (repeatable)\n"
     << "\n"
     << "k-d tree (thesis 3.4; vtkScanlineKdTreeFilter, built once on the loaded data):\n"
     << "  --kdtree                         attach the tree: culls subtrees outside the\n"
     << "                                   view and the restrict box (same image)\n"
     << "  --leaf-threshold N               tree leaf threshold, 1..10000000 (default 256)\n"
     << "  --crop x0,x1,y0,y1,z0,z1         restrict box: composite only inside it (works\n"
     << "                                   with or without --kdtree)\n"
     << "  --preview-depth D                draw the tree's approximation down to depth D,\n"
     << "                                   0..64, instead of the cells (implies --kdtree)\n"
     << "  --preview-tolerance T            with --preview-depth: stop refining nodes whose\n"
     << "                                   error is at most T (>= 0, default 0)\n"
     << "\n"
     << "Camera (relative to renderer->ResetCamera() on the data bounds, applied in\n"
     << "this order: Azimuth, Elevation, OrthogonalizeViewUp, Zoom):\n"
     << "  --azimuth DEG  --elevation DEG  --zoom FACTOR\n"
     << "Explicit camera (replaces the reset camera's values that are given):\n"
     << "  --camera-position x,y,z  --focal-point x,y,z  --view-up x,y,z\n"
     << "  --view-angle DEG        perspective view angle in (0,180) (default 30)\n"
     << "  --parallel-projection   orthographic projection\n"
     << "  --parallel-scale S      parallel scale (implies --parallel-projection)\n"
     << "--demo shuttle given none of these (--zoom and --parallel-* aside) views the\n"
     << "shuttle with --view-up 0,0,1 --camera-position 0,-4.75,0.05 --azimuth -35\n"
     << "--elevation 25, and --zoom 1.15 unless --zoom is given.\n"
     << "\n"
     << "Transfer function (default: 'Cool to Warm' colours and a linear opacity ramp\n"
     << "from 0 to 0.2 over the scalar range):\n"
     << "  --preset FILE.json      ParaView colour-map preset file (JSON array of objects\n"
     << "                          with Name, RGBPoints, optional Points, ColorSpace);\n"
     << "                          rescaled to the scalar range unless the preset has\n"
     << "                          \"AbsoluteRange\": true\n"
     << "  --preset-name NAME      which preset of the file (default: the first one\n"
     << "                          with RGBPoints)\n"
     << "  --color s:r:g:b,...     colour points (scalar values in data units, r,g,b in\n"
     << "                          [0,1]); overrides the preset's colours\n"
     << "  --opacity s:o,...       opacity points (data units, o in [0,1]); overrides the\n"
     << "                          preset's opacities\n"
     << "  --scalar-range lo,hi    range the preset or default ramps cover (default: the\n"
     << "                          array's range over all blocks, component 0)\n"
     << "  --unit-distance D       scalar opacity unit distance (default: bounds\n"
     << "                          diagonal / 100)\n"
     << "\n"
     << "  -h, --help              this text\n"
     << "\n"
     << "Exit status: 0 success, 1 rendering failed, 2 bad usage or unreadable input.\n";
}

//------------------------------------------------------------------------------
Options ParseOptions(int argc, char* argv[])
{
  Options opt;
  bool outputGiven = false;
  bool demoGiven = false;
  bool demoScaleGiven = false;
  std::vector<std::string> plot3dSettings; // given without --xyz is an error
  std::string presetNameOption;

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
    auto value = [&]() -> std::string
    {
      if (inlineValue)
      {
        return *inlineValue;
      }
      if (i + 1 >= argc)
      {
        throw UsageError("option " + arg + " needs a value");
      }
      return argv[++i];
    };
    auto flag = [&]()
    {
      if (inlineValue)
      {
        throw UsageError("option " + arg + " takes no value");
      }
    };

    if (arg == "-h" || arg == "--help")
    {
      flag();
      opt.help = true;
    }
    else if (arg == "-i" || arg == "--input")
    {
      const std::string v = value();
      if (!opt.inputFile.empty())
      {
        throw UsageError(
          "only one input file can be given ('" + opt.inputFile + "' and '" + v + "')");
      }
      opt.inputFile = v;
    }
    else if (arg == "--demo")
    {
      opt.demo = Choice(arg, value(), { "overlap", "single", "shuttle" });
      demoGiven = true;
    }
    else if (arg == "--demo-scale")
    {
      opt.demoScale = ParseDoubleIn(arg, value(), 0.1, 4.0);
      demoScaleGiven = true;
    }
    else if (arg == "--demo-resolution")
    {
      opt.demoResolution = ParseInt(arg, value(), 2, 257);
    }
    else if (arg == "--demo-surface")
    {
      flag();
      opt.demoSurface = true;
    }
    else if (arg == "--xyz")
    {
      opt.plot3d.xyzFile = value();
    }
    else if (arg == "--q")
    {
      opt.plot3d.qFile = value();
    }
    else if (arg == "--plot3d-binary")
    {
      opt.plot3d.binary = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--multigrid")
    {
      opt.plot3d.multiGrid = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--byte-count")
    {
      opt.plot3d.byteCount = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--iblanking")
    {
      opt.plot3d.iBlanking = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--double")
    {
      opt.plot3d.doublePrecision = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--auto-detect")
    {
      opt.plot3d.autoDetect = ParseBool(arg, value());
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--byte-order")
    {
      opt.plot3d.littleEndian = Choice(arg, value(), { "big", "little" }) == "little";
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--function")
    {
      opt.plot3d.function = ParseInt(arg, value(), 100, 999);
      plot3dSettings.push_back(arg);
    }
    else if (arg == "--array")
    {
      opt.arrayName = value();
      if (opt.cellArray)
      {
        throw UsageError("--array and --cell-array cannot be used together");
      }
    }
    else if (arg == "--cell-array")
    {
      if (!opt.arrayName.empty() && !opt.cellArray)
      {
        throw UsageError("--array and --cell-array cannot be used together");
      }
      opt.arrayName = value();
      opt.cellArray = true;
    }
    else if (arg == "-o" || arg == "--output")
    {
      opt.output = value();
      outputGiven = true;
    }
    else if (arg == "--output-float")
    {
      opt.outputFloat = value();
    }
    else if (arg == "--stats")
    {
      flag();
      opt.stats = true;
    }
    else if (arg == "--size")
    {
      ParseSize(arg, value(), opt.width, opt.height);
    }
    else if (arg == "--background")
    {
      const Vec3 c = ParseVec3(arg, value());
      for (double v : c)
      {
        if (v < 0 || v > 1)
        {
          throw UsageError(arg + ": colour components must be in [0,1]");
        }
      }
      opt.background = c;
    }
    else if (arg == "--overlap")
    {
      const std::string v = Choice(arg, value(), { "average", "priority", "sum" });
      opt.overlapPolicy = v == "average" ? 0 : (v == "priority" ? 1 : 2);
    }
    else if (arg == "--priority")
    {
      opt.priorityRule = Choice(arg, value(), { "finest", "order" }) == "finest" ? 0 : 1;
    }
    else if (arg == "--early-termination")
    {
      opt.earlyTermination = ParseDoubleIn(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--image-sample-distance")
    {
      opt.imageSampleDistance = ParseDoubleIn(arg, value(), 1.0, 32.0);
    }
    else if (arg == "--threads")
    {
      opt.threads = ParseInt(arg, value(), 0, 1024);
    }
    else if (arg == "--integration")
    {
      const std::string text = value();
      if (text.rfind("subdivided:", 0) == 0)
      {
        opt.integration = 2;
        opt.subdivisions = ParseInt(arg, text.substr(11), 1, 1024);
      }
      else
      {
        opt.integration =
          Choice(arg, text, { "homogeneous", "preintegrated" }) == "homogeneous" ? 0 : 1;
      }
    }
    else if (arg == "--blend")
    {
      const std::string v =
        Choice(arg, value(), { "composite", "max", "min", "average", "additive" });
      opt.blend = v == "composite" ? 0 : v == "max" ? 1 : v == "min" ? 2 : v == "average" ? 3 : 4;
    }
    else if (arg == "--clip-plane")
    {
      const std::string text = value();
      const auto parts = Split(text, ',');
      if (parts.size() != 6)
      {
        throw UsageError(arg + ": expected ox,oy,oz,nx,ny,nz, got '" + text + "'");
      }
      std::array<double, 6> plane;
      for (int k = 0; k < 6; ++k)
      {
        plane[k] = ParseDouble(arg, parts[k]);
      }
      if (plane[3] == 0 && plane[4] == 0 && plane[5] == 0)
      {
        throw UsageError(arg + ": the normal must not be zero, got '" + text + "'");
      }
      opt.clipPlanes.push_back(plane);
    }
    else if (arg == "--quad-split")
    {
      opt.quadSplit = Choice(arg, value(), { "2", "4" }) == "2" ? 2 : 4;
    }
    else if (arg == "--preintegration-table")
    {
      opt.preIntegrationTableSize = ParseInt(arg, value(), 16, 1024);
    }
    else if (arg == "--kdtree")
    {
      opt.kdTree = true;
    }
    else if (arg == "--leaf-threshold")
    {
      opt.leafThreshold = ParseInt(arg, value(), 1, 10000000);
    }
    else if (arg == "--crop")
    {
      const std::string text = value();
      const auto parts = Split(text, ',');
      if (parts.size() != 6)
      {
        throw UsageError(arg + ": expected x0,x1,y0,y1,z0,z1, got '" + text + "'");
      }
      std::array<double, 6> box;
      for (int k = 0; k < 6; ++k)
      {
        box[k] = ParseDouble(arg, parts[k]);
      }
      for (int a = 0; a < 3; ++a)
      {
        if (!(box[2 * a] <= box[2 * a + 1]))
        {
          throw UsageError(arg + ": each minimum must not exceed its maximum, got '" + text + "'");
        }
      }
      opt.crop = box;
    }
    else if (arg == "--preview-depth")
    {
      opt.previewDepth = ParseInt(arg, value(), 0, 64);
      opt.kdTree = true;
    }
    else if (arg == "--preview-tolerance")
    {
      opt.previewTolerance = ParseDoubleIn(arg, value(), 0.0, 1e30);
    }
    else if (arg == "--azimuth")
    {
      opt.azimuth = ParseDouble(arg, value());
    }
    else if (arg == "--elevation")
    {
      opt.elevation = ParseDouble(arg, value());
    }
    else if (arg == "--zoom")
    {
      opt.zoom = ParsePositive(arg, value());
    }
    else if (arg == "--camera-position")
    {
      opt.cameraPosition = ParseVec3(arg, value());
    }
    else if (arg == "--focal-point")
    {
      opt.focalPoint = ParseVec3(arg, value());
    }
    else if (arg == "--view-up")
    {
      opt.viewUp = ParseVec3(arg, value());
      const Vec3& u = *opt.viewUp;
      if (u[0] == 0 && u[1] == 0 && u[2] == 0)
      {
        throw UsageError(arg + ": the view-up vector must not be zero");
      }
    }
    else if (arg == "--view-angle")
    {
      const double a = ParseDouble(arg, value());
      if (!(a > 0 && a < 180))
      {
        throw UsageError(arg + ": the view angle must be in (0, 180) degrees");
      }
      opt.viewAngle = a;
    }
    else if (arg == "--parallel-projection")
    {
      flag();
      opt.parallelProjection = true;
    }
    else if (arg == "--parallel-scale")
    {
      opt.parallelScale = ParsePositive(arg, value());
      opt.parallelProjection = true;
    }
    else if (arg == "--preset")
    {
      opt.presetFile = value();
    }
    else if (arg == "--preset-name")
    {
      opt.presetName = value();
      presetNameOption = arg;
    }
    else if (arg == "--opacity")
    {
      opt.opacityPoints = ParsePointList<2>(arg, value(), "s:o");
    }
    else if (arg == "--color" || arg == "--colour")
    {
      opt.colorPoints = ParsePointList<4>(arg, value(), "s:r:g:b");
    }
    else if (arg == "--scalar-range")
    {
      const auto parts = Split(value(), ',');
      if (parts.size() != 2)
      {
        throw UsageError(arg + ": expected lo,hi");
      }
      const double lo = ParseDouble(arg, parts[0]);
      const double hi = ParseDouble(arg, parts[1]);
      if (!(lo < hi))
      {
        throw UsageError(arg + ": lo must be less than hi");
      }
      opt.scalarRange = std::array<double, 2>{ lo, hi };
    }
    else if (arg == "--unit-distance")
    {
      opt.unitDistance = ParsePositive(arg, value());
    }
    else if (!arg.empty() && arg[0] == '-' && arg != "-")
    {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
    else
    {
      if (!opt.inputFile.empty())
      {
        throw UsageError(
          "only one input file can be given ('" + opt.inputFile + "' and '" + arg + "')");
      }
      opt.inputFile = arg;
    }
  }

  if (opt.help)
  {
    return opt;
  }

  // Input: exactly one source; the demo is the default.
  const bool havePlot3D = !opt.plot3d.xyzFile.empty();
  const int sources = (opt.inputFile.empty() ? 0 : 1) + (havePlot3D ? 1 : 0) + (demoGiven ? 1 : 0);
  if (sources > 1)
  {
    throw UsageError("give only one input: a FILE, --xyz/--q or --demo");
  }
  if (!opt.plot3d.qFile.empty() && !havePlot3D)
  {
    throw UsageError("--q needs --xyz (the PLOT3D grid file)");
  }
  if (havePlot3D && opt.plot3d.qFile.empty())
  {
    throw UsageError("--xyz needs --q (the PLOT3D solution file)");
  }
  if (!plot3dSettings.empty() && !havePlot3D)
  {
    throw UsageError(plot3dSettings.front() + " is a PLOT3D reader setting and needs --xyz/--q");
  }
  if (sources == 0)
  {
    opt.demo = "overlap";
  }
  if (opt.leafThreshold && !opt.kdTree)
  {
    throw UsageError("--leaf-threshold applies with --kdtree or --preview-depth only");
  }
  if (opt.previewTolerance && !opt.previewDepth)
  {
    throw UsageError("--preview-tolerance applies with --preview-depth only");
  }
  if (demoScaleGiven && opt.demo != "shuttle")
  {
    throw UsageError("--demo-scale applies to --demo shuttle only");
  }
  if (opt.demoSurface && (opt.demo.empty() || opt.demo == "shuttle"))
  {
    throw UsageError("--demo-surface applies to --demo overlap|single only");
  }
  if (opt.demo == "shuttle" && !opt.azimuth && !opt.elevation && !opt.cameraPosition &&
      !opt.focalPoint && !opt.viewUp && !opt.viewAngle)
  {
    // The shuttle's default view: from the side, turned towards the nose
    // and raised, z up (the reset camera looks down on the wings).
    opt.viewUp = Vec3{ 0.0, 0.0, 1.0 };
    opt.cameraPosition = Vec3{ 0.0, -4.75, 0.05 };
    opt.azimuth = -35.0;
    opt.elevation = 25.0;
    if (!opt.zoom)
    {
      opt.zoom = 1.15;
    }
  }
  if (!presetNameOption.empty() && opt.presetFile.empty())
  {
    throw UsageError("--preset-name needs --preset FILE");
  }
  if (opt.cameraPosition && opt.focalPoint && *opt.cameraPosition == *opt.focalPoint)
  {
    throw UsageError("--camera-position and --focal-point must differ");
  }

  // Output: PNG by default, unless only the float image was asked for.
  if (!outputGiven && opt.outputFloat.empty())
  {
    opt.output = "scanline.png";
  }
  if (outputGiven && opt.output.empty())
  {
    throw UsageError("--output needs a file name");
  }
  return opt;
}
}
