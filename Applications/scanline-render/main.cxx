// scanline-render: command-line front end of vtkScanlineVolumeMapper.
//
//   scanline-render                      # demo scene -> scanline.png
//   scanline-render data.vtm --array T -o t.png --stats
//   scanline-render --xyz g.bin --q q.bin --function 110 -o p.png
//
// Options: OptionTable.cxx (parsed by Options.cxx, --help by Usage.cxx),
// input: DataLoading.cxx, transfer
// functions: TransferFunction.cxx; this file sets up the scene, the camera
// and the outputs.
#include "DataLoading.h"
#include "Diagnostics.h"
#include "EnumNames.h"
#include "Options.h"
#include "TransferFunction.h"

#include "vtkScanlineKdTreeFilter.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLImageDataWriter.h>

#include <vtksys/SystemTools.hxx>

#ifdef SCANLINE_HAVE_X11
#include <X11/Xlib.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <string>

namespace scanline
{
namespace
{
const char* const Program = "scanline-render";

//------------------------------------------------------------------------------
// Output files and the X display are checked before any work is done.
void CheckWritable(const std::string& file, const char* what)
{
  if (file.empty())
  {
    return;
  }
  std::string dir = vtksys::SystemTools::GetFilenamePath(file);
  if (dir.empty())
  {
    dir = ".";
  }
  if (!vtksys::SystemTools::FileIsDirectory(dir))
  {
    throw UsageError(std::string("cannot write ") + what + " '" + file + "': directory '" + dir +
                     "' does not exist");
  }
  if (vtksys::SystemTools::FileIsDirectory(file))
  {
    throw UsageError(std::string("cannot write ") + what + " '" + file + "': it is a directory");
  }
  if (!vtksys::SystemTools::TestFileAccess(dir, vtksys::TEST_FILE_WRITE))
  {
    throw UsageError(std::string("cannot write ") + what + " '" + file + "': directory '" + dir +
                     "' is not writable");
  }
}

// VTK's GLX render window aborts the process without an X server, so the
// display is opened here first. The connection stays open while VTK renders:
// closing the last client makes a plain Xvfb reset, and VTK's own connection
// attempt during that reset fails (and aborts).
class DisplayConnection
{
public:
  DisplayConnection()
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw UsageError("no X display (DISPLAY is not set): rendering needs an X server; "
                       "run under 'xvfb-run -a'");
    }
#ifdef SCANLINE_HAVE_X11
    this->Connection = XOpenDisplay(nullptr);
    if (!this->Connection)
    {
      throw UsageError(std::string("cannot open X display '") + display +
                       "': rendering needs an X server; run under 'xvfb-run -a'");
    }
#endif
  }
  ~DisplayConnection()
  {
#ifdef SCANLINE_HAVE_X11
    if (this->Connection)
    {
      XCloseDisplay(this->Connection);
    }
#endif
  }
  DisplayConnection(const DisplayConnection&) = delete;
  DisplayConnection& operator=(const DisplayConnection&) = delete;

private:
#ifdef SCANLINE_HAVE_X11
  Display* Connection = nullptr;
#endif
};

//------------------------------------------------------------------------------
// JSON helpers for --stats: keys are written as "key":value, no spaces.
std::string Number(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision)
  {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v)
    {
      break;
    }
  }
  return buf;
}

std::string String(const std::string& s)
{
  std::string out = "\"";
  for (unsigned char c : s)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        }
        else
        {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string Array3(const double v[3])
{
  return "[" + Number(v[0]) + "," + Number(v[1]) + "," + Number(v[2]) + "]";
}

//------------------------------------------------------------------------------
struct Scene
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  double bounds[6];
  double unitDistance = 1.0;
  TransferFunctionInfo tf;
};

std::array<double, 2> ChooseRange(const Options& options, const ScalarSelection& sel)
{
  if (options.scalarRange)
  {
    return *options.scalarRange;
  }
  std::array<double, 2> range = sel.rangeValid ? sel.range : std::array<double, 2>{ 0.0, 1.0 };
  if (!sel.rangeValid)
  {
    std::cerr << Program << ": warning: array '" << sel.name
              << "' has no finite values; using the range [0, 1]\n";
  }
  else if (!(range[0] < range[1]))
  {
    // Constant field: widen so the transfer functions stay well defined.
    const double pad = range[0] != 0 ? 0.5 * std::abs(range[0]) : 0.5;
    std::cerr << Program << ": warning: array '" << sel.name << "' is constant ("
              << Number(range[0]) << "); widening its range by " << Number(pad) << "\n";
    range = { range[0] - pad, range[1] + pad };
  }
  return range;
}

void SetupVolume(
  Scene& scene, const Options& options, const LoadedData& loaded, const ScalarSelection& sel)
{
  vtkScanlineVolumeMapper* mapper = scene.mapper;
  mapper->SetInputDataObject(0, loaded.data);
  mapper->SelectScalarArray(sel.name.c_str());
  if (sel.cell)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SetOverlapPolicy(options.overlapPolicy);
  mapper->SetPriorityRule(options.priorityRule);
  if (options.earlyTermination)
  {
    mapper->SetEarlyTerminationOpacity(*options.earlyTermination);
  }
  if (options.threads)
    mapper->SetNumberOfThreads(*options.threads);
  if (options.imageSampleDistance)
  {
    mapper->SetImageSampleDistance(*options.imageSampleDistance);
  }
  mapper->SetIntegrationMethod(options.integration);
  mapper->SetSubdivisions(options.subdivisions);
  mapper->SetQuadSplit(options.quadSplit);
  mapper->SetBlendMode(options.blend);
  mapper->SetVectorMode(options.vectorMode);
  mapper->SetVectorComponent(options.vectorComponent);
  for (const auto& p : options.clipPlanes)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(p[0], p[1], p[2]);
    plane->SetNormal(p[3], p[4], p[5]);
    mapper->AddClippingPlane(plane);
  }
  if (options.preIntegrationTableSize)
  {
    mapper->SetPreIntegrationTableSize(*options.preIntegrationTableSize);
  }
  if (options.crop)
  {
    mapper->CroppingOn();
    mapper->SetCroppingRegionFlagsToSubVolume();
    mapper->SetCroppingRegionPlanes(options.crop->data());
  }
  if (options.previewDepth)
  {
    mapper->SetPreviewDepth(*options.previewDepth);
  }
  if (options.previewTolerance)
  {
    mapper->SetPreviewTolerance(*options.previewTolerance);
  }

  scene.tf = BuildTransferFunction(options, ChooseRange(options, sel), scene.color, scene.opacity);

  const double* b = scene.bounds;
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  scene.unitDistance =
    options.unitDistance ? *options.unitDistance : (diagonal > 0 ? diagonal / 100.0 : 1.0);

  vtkVolumeProperty* property = scene.property;
  property->SetColor(scene.color);
  property->SetScalarOpacity(scene.opacity);
  property->SetScalarOpacityUnitDistance(scene.unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  if (!options.isoValues.empty())
  {
    property->GetIsoSurfaceValues()->SetNumberOfContours(int(options.isoValues.size()));
    for (std::size_t i = 0; i < options.isoValues.size(); ++i)
      property->GetIsoSurfaceValues()->SetValue(int(i), options.isoValues[i]);
  }
  if (options.blend == vtkVolumeMapper::SLICE_BLEND)
  {
    // The default plane: through the data's centre, facing +z.
    vtkNew<vtkPlane> plane;
    if (options.slicePlane)
    {
      const auto& p = *options.slicePlane;
      plane->SetOrigin(p[0], p[1], p[2]);
      plane->SetNormal(p[3], p[4], p[5]);
    }
    else
    {
      plane->SetOrigin(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    }
    property->SetSliceFunction(plane);
  }

  scene.volume->SetMapper(mapper);
  scene.volume->SetProperty(property);
  scene.renderer->AddVolume(scene.volume);
  scene.renderer->SetBackground(
    options.background[0], options.background[1], options.background[2]);
}

// Relative camera: ResetCamera to the bounds, then Azimuth, Elevation,
// OrthogonalizeViewUp, Zoom. Explicit values replace the reset ones.
void SetupCamera(Scene& scene, const Options& options)
{
  vtkRenderer* renderer = scene.renderer;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(options.parallelProjection ? 1 : 0);
  renderer->ResetCamera(scene.bounds);
  if (options.viewAngle)
  {
    // VTK 9.2's ResetCamera sets the view angle back to 30 degrees; keep the
    // data framed by scaling the distance as ResetCamera would have
    // (distance = radius / sin(angle / 2)).
    const double resetAngle = camera->GetViewAngle();
    camera->SetViewAngle(*options.viewAngle);
    const double ratio = std::sin(vtkMath::RadiansFromDegrees(0.5 * resetAngle)) /
                         std::sin(vtkMath::RadiansFromDegrees(0.5 * *options.viewAngle));
    camera->Dolly(1.0 / ratio);
  }

  if (options.focalPoint)
  {
    camera->SetFocalPoint(options.focalPoint->data());
  }
  if (options.cameraPosition)
  {
    camera->SetPosition(options.cameraPosition->data());
  }
  if (options.viewUp)
  {
    camera->SetViewUp(options.viewUp->data());
  }
  if (options.cameraPosition || options.focalPoint || options.viewUp)
  {
    double dop[3];
    camera->GetDirectionOfProjection(dop);
    double up[3];
    camera->GetViewUp(up);
    double cross[3] = { dop[1] * up[2] - dop[2] * up[1], dop[2] * up[0] - dop[0] * up[2],
      dop[0] * up[1] - dop[1] * up[0] };
    if (std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]) < 1e-9)
    {
      throw UsageError("the view-up vector is parallel to the viewing direction");
    }
  }
  if (options.parallelScale)
  {
    camera->SetParallelScale(*options.parallelScale);
  }

  if (options.azimuth)
  {
    camera->Azimuth(*options.azimuth);
  }
  if (options.elevation)
  {
    camera->Elevation(*options.elevation);
  }
  if (options.azimuth || options.elevation)
  {
    camera->OrthogonalizeViewUp();
  }
  if (options.zoom)
  {
    camera->Zoom(*options.zoom);
  }
  renderer->ResetCameraClippingRange(scene.bounds);
}

void WritePng(vtkRenderWindow* window, const std::string& file)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the frame is already rendered: do not render it twice
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw UsageError("cannot write PNG '" + file + "'");
  }
}

void WriteFloatImage(vtkScanlineVolumeMapper* mapper, const std::string& file)
{
  vtkNew<vtkImageData> image;
  if (!mapper->GetLastImage(image))
  {
    throw std::runtime_error("the mapper has no image to write to '" + file + "'");
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(image);
  if (writer->Write() != 1)
  {
    throw UsageError("cannot write float image '" + file + "'");
  }
}

void PrintStats(const Scene& scene, const Options& options, const LoadedData& loaded,
  const ScalarSelection& sel, double renderSeconds, vtkScanlineKdTreeFilter* kdTree)
{
  vtkScanlineVolumeMapper* mapper = scene.mapper;
  vtkCamera* camera = scene.renderer->GetActiveCamera();
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  int* size = scene.window->GetSize();

  std::ostringstream os;
  os << "{"
     << "\"triangles\":" << mapper->GetLastTriangleCount()
     << ",\"activeTriangles\":" << mapper->GetLastActiveTriangleCount()
     << ",\"fragments\":" << mapper->GetLastFragmentCount()
     << ",\"nearClipped\":" << mapper->GetLastNearClippedCount()
     << ",\"stateErrors\":" << mapper->GetLastStateErrors()
     << ",\"transformSeconds\":" << Number(mapper->GetLastTransformTime())
     << ",\"bucketSeconds\":" << Number(mapper->GetLastBucketTime())
     << ",\"scanSeconds\":" << Number(mapper->GetLastScanTime())
     << ",\"renderSeconds\":" << Number(renderSeconds)
     << ",\"grids\":" << mapper->GetNumberOfGrids()
     << ",\"surfaces\":" << mapper->GetNumberOfSurfaces()
     << ",\"sceneBuilds\":" << mapper->GetSceneBuildCount() << ",\"width\":" << size[0]
     << ",\"height\":" << size[1]
     << ",\"imageSampleDistance\":" << Number(mapper->GetImageSampleDistance())
     << ",\"threads\":" << mapper->GetNumberOfThreads()
     << ",\"integration\":" << String(NameOf(IntegrationNames(), options.integration))
     << ",\"subdivisions\":" << mapper->GetSubdivisions()
     << ",\"quadSplit\":" << mapper->GetQuadSplit() << ",\"blendMode\":" << mapper->GetBlendMode()
     << ",\"vectorMode\":" << mapper->GetVectorMode()
     << ",\"vectorComponent\":" << mapper->GetVectorComponent()
     << ",\"clipPlanes\":" << options.clipPlanes.size()
     << ",\"kernel\":" << String(mapper->GetLastKernel())
     << ",\"preIntegrationSeconds\":" << Number(mapper->GetLastPreIntegrationBuildTime())
     << ",\"kdTree\":" << (options.kdTree ? "true" : "false")
     << ",\"kdTreeInUse\":" << (mapper->GetKdTreeInUse() ? "true" : "false")
     << ",\"kdTreeNodes\":" << (options.kdTree ? kdTree->GetNumberOfNodes() : 0)
     << ",\"kdTreeBuildSeconds\":" << Number(options.kdTree ? kdTree->GetBuildTime() : 0.0)
     << ",\"culledTriangles\":" << mapper->GetLastCulledTriangleCount()
     << ",\"cullSeconds\":" << Number(mapper->GetLastCullTime())
     << ",\"previewBoxes\":" << mapper->GetLastPreviewBoxCount()
     << ",\"previewError\":" << Number(mapper->GetLastPreviewError())
     << ",\"input\":" << String(loaded.description) << ",\"array\":" << String(sel.name)
     << ",\"association\":" << String(sel.cell ? "cell" : "point") << ",\"scalarRange\":["
     << Number(scene.tf.range[0]) << "," << Number(scene.tf.range[1]) << "]"
     << ",\"unitDistance\":" << Number(scene.unitDistance)
     << ",\"colorSource\":" << String(scene.tf.colorSource)
     << ",\"opacitySource\":" << String(scene.tf.opacitySource)
     << ",\"overlap\":" << String(NameOf(OverlapNames(), options.overlapPolicy)) << ",\"camera\":{"
     << "\"position\":" << Array3(position) << ",\"focalPoint\":" << Array3(focal)
     << ",\"viewUp\":" << Array3(up) << ",\"viewAngle\":" << Number(camera->GetViewAngle())
     << ",\"parallel\":" << (camera->GetParallelProjection() ? "true" : "false")
     << ",\"parallelScale\":" << Number(camera->GetParallelScale()) << "}}";
  std::cout << os.str() << std::endl;
}

//------------------------------------------------------------------------------
int Run(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);
  if (options.help)
  {
    PrintUsage(std::cout, Program);
    return 0;
  }
  CheckWritable(options.output, "PNG");
  CheckWritable(options.outputFloat, "float image");

  LoadedData loaded = LoadData(options);
  vtkNew<vtkScanlineKdTreeFilter> kdTree;
  if (options.kdTree)
  {
    // Built once on the loaded data, as in a pipeline: the tree travels in
    // the output's field data to the mapper.
    kdTree->SetInputData(loaded.data);
    kdTree->SetQuadSplit(options.quadSplit); // the mapper's, or the tree is not used
    if (options.leafThreshold)
    {
      kdTree->SetLeafThreshold(*options.leafThreshold);
    }
    kdTree->Update();
    loaded.data = kdTree->GetOutputDataObject(0);
  }
  const ScalarSelection sel = SelectScalars(loaded.data, options);

  std::unique_ptr<DisplayConnection> display;
  Scene scene; // after `display`: the window goes first
  if (!ComputeBounds(loaded.data, scene.bounds))
  {
    throw UsageError("'" + loaded.description + "' has no finite bounds");
  }
  SetupVolume(scene, options, loaded, sel);

  display.reset(new DisplayConnection());
  scene.window->SetOffScreenRendering(1);
  scene.window->SetSize(options.width, options.height);
  scene.window->SetMultiSamples(0);
  scene.window->AddRenderer(scene.renderer);
  SetupCamera(scene, options);

  TakeVtkErrors();
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  scene.window->Render();
  timer->StopTimer();
  const auto renderErrors = TakeVtkErrors();

  if (!options.output.empty())
  {
    WritePng(scene.window, options.output);
  }
  if (!options.outputFloat.empty())
  {
    WriteFloatImage(scene.mapper, options.outputFloat);
  }
  if (options.stats)
  {
    PrintStats(scene, options, loaded, sel, timer->GetElapsedTime(), kdTree);
  }
  if (!renderErrors.empty())
  {
    std::cerr << Program << ": error: rendering reported " << renderErrors.size()
              << " VTK error(s); the first: " << renderErrors.front() << "\n";
    return 1;
  }
  return 0;
}
}
}

int main(int argc, char* argv[])
{
  scanline::InstallOutputWindow();
  try
  {
    return scanline::Run(argc, argv);
  }
  catch (const scanline::UsageError& e)
  {
    std::cerr << scanline::Program << ": error: " << e.what() << "\n";
    return 2;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << scanline::Program << ": error: out of memory\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << scanline::Program << ": error: " << e.what() << "\n";
    return 1;
  }
}
