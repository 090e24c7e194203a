// Command-line options of scanline-render: the parsed form and the parser.
#ifndef scanline_render_Options_h
#define scanline_render_Options_h

#include "ToolSettings.h"

#include <slv/Settings.h>

#include <array>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scanline
{
/// A user error (bad option, bad number, missing or unreadable file): the
/// message goes to stderr and the program exits with status 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;

/// PLOT3D reader settings; an unset value keeps the reader's default.
struct Plot3DOptions
{
  std::string xyzFile;
  std::string qFile;
  std::optional<bool> binary;
  std::optional<bool> multiGrid;
  std::optional<bool> byteCount;
  std::optional<bool> iBlanking;
  std::optional<bool> doublePrecision;
  std::optional<bool> autoDetect;
  std::optional<bool> littleEndian;
  std::optional<int> function;
};

struct Options
{
  bool help = false;

  // Input: a file, PLOT3D (plot3d.xyzFile not empty) or a demo scene.
  std::string inputFile;
  std::string demo; ///< "overlap", "single" or "shuttle"; empty when reading data
  int demoResolution = tool::demoResolution.byDefault; ///< overlap and single only
  bool demoSurface = false; ///< --demo-surface: the overlap demo's embedded sphere
  double demoScale = tool::demoScale.byDefault; ///< shuttle only: factor on the grid dimensions
  Plot3DOptions plot3d;

  // Scalars.
  std::string arrayName; ///< empty: the default choice of SelectScalars()
  bool cellArray = false;

  // Output.
  std::string output;      ///< PNG file
  std::string outputFloat; ///< float RGBA .vti file
  bool stats = false;
  int width = tool::imageSize.byDefault;
  int height = tool::imageSize.byDefault;
  Vec3 background = { 0.0, 0.0, 0.0 };

  // Mapper settings (values of vtkScanlineVolumeMapper's enums); unset
  // optionals keep the mapper's defaults.
  int overlapPolicy = slv::settings::overlapPolicy.byDefault;
  int priorityRule = slv::settings::priorityRule.byDefault;
  std::optional<double> earlyTermination;
  std::optional<double> imageSampleDistance;
  std::optional<int> threads;
  int integration = slv::settings::integrationMethod.byDefault; ///< IntegrationMethods
  int subdivisions = slv::settings::subdivisions.byDefault;     ///< with --integration subdivided:N
  std::optional<int> preIntegrationTableSize;
  int quadSplit = slv::settings::quadSplit.byDefault;   ///< triangles per quadrilateral face
  int blend = slv::settings::blendMode.byDefault;       ///< vtkVolumeMapper::BlendModes
  std::vector<std::array<double, 6>> clipPlanes;        ///< origin, normal
  std::vector<double> isoValues;                        ///< --iso-values, with --blend isosurface
  std::optional<std::array<double, 6>> slicePlane;      ///< --slice-plane, with --blend slice
  int vectorMode = slv::settings::vectorMode.byDefault; ///< VectorModeType
  int vectorComponent = slv::settings::vectorComponent.byDefault; ///< with component:N

  // k-d tree (vtkScanlineKdTreeFilter) and what the mapper does with it.
  bool kdTree = false;                       ///< --kdtree, or implied by --preview-depth
  std::optional<int> leafThreshold;          ///< filter's LeafThreshold
  std::optional<std::array<double, 6>> crop; ///< restrict box xmin,xmax,ymin,ymax,zmin,zmax
  std::optional<int> previewDepth;           ///< mapper's PreviewDepth
  std::optional<double> previewTolerance;

  // Camera.
  std::optional<double> azimuth;
  std::optional<double> elevation;
  std::optional<double> zoom;
  std::optional<Vec3> cameraPosition;
  std::optional<Vec3> focalPoint;
  std::optional<Vec3> viewUp;
  std::optional<double> viewAngle;
  bool parallelProjection = false;
  std::optional<double> parallelScale;

  // Transfer function.
  std::string presetFile;
  std::string presetName;
  std::vector<std::array<double, 2>> opacityPoints; ///< scalar, opacity
  std::vector<std::array<double, 4>> colorPoints;   ///< scalar, r, g, b
  std::optional<std::array<double, 2>> scalarRange;
  std::optional<double> unitDistance;
};

/// Parses argv. Throws UsageError on any problem. With no arguments at all
/// the result renders the default demo scene to scanline.png.
Options ParseOptions(int argc, char* argv[]);

/// Writes the usage text, from the option table (OptionTable.h).
void PrintUsage(std::ostream& os, const char* program);
}

#endif
