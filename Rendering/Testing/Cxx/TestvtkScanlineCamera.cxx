// vtkScanlineVolumeMapper under vtkCamera's whole camera model: the window
// centre of tiled screenshots, off-axis screens, explicit projection
// matrices, the horizontal view angle, stereo eyes and the model transform,
// each against the plain camera it is equivalent to; and a projection the
// scan-line renderer cannot draw refused with an error.
#include "ScanlineTestUtil.h"

#include "vtkScanlineOverlapSource.h"

#include <vtkAutoInit.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>

#include <gtest/gtest.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

using namespace slvt;

namespace
{
constexpr double kPi = 3.14159265358979323846;

/// The demo's three intersecting curvilinear grids, coloured by a ramp.
struct Scene
{
  vtkNew<vtkScanlineOverlapSource> source;
  vtkSmartPointer<vtkVolumeProperty> prop = rampProperty(-1, 1, 0.9, 0.4);
  Scene()
  {
    source->SetResolution(9);
    source->Update();
  }
  vtkDataObject* data() { return source->GetOutputDataObject(0); }
};

void lookAt(vtkCamera* cam, const double pos[3], const double focal[3])
{
  cam->SetPosition(pos[0], pos[1], pos[2]);
  cam->SetFocalPoint(focal[0], focal[1], focal[2]);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  cam->SetClippingRange(0.5, 20);
}

void plainCamera(vtkCamera* cam)
{
  const double pos[3] = { 2.2, 1.6, 3.4 }, focal[3] = { 0.05, -0.1, 0 };
  lookAt(cam, pos, focal);
}

/// How two premultiplied RGBA images (floats in [0, 1]) differ, in levels of 255.
struct Difference
{
  double maxLevels = 0;
  double fraction = 0; ///< of the pixels that differ by more than 1/1000 of a level
};

Difference compare(const std::vector<float>& a, const std::vector<float>& b)
{
  Difference d;
  if (a.size() != b.size() || a.empty())
  {
    d.maxLevels = 1e30;
    return d;
  }
  std::size_t differing = 0;
  for (std::size_t p = 0; p < a.size() / 4; ++p)
  {
    double m = 0;
    for (int c = 0; c < 4; ++c)
      m = std::max(m, 255.0 * std::abs(a[4 * p + c] - b[4 * p + c]));
    d.maxLevels = std::max(d.maxLevels, m);
    differing += m > 1e-3;
  }
  d.fraction = double(differing) / double(a.size() / 4);
  return d;
}

double sum(const std::vector<float>& im)
{
  double s = 0;
  for (float v : im)
    s += v;
  return s;
}

/// The tolerance between two ways of projecting the same rays: rounding in
/// the vertex positions, never a visible difference.
void expectSameImage(const std::vector<float>& a, const std::vector<float>& b, const char* what)
{
  const Difference d = compare(a, b);
  EXPECT_LE(d.maxLevels, 1.0) << what;
  EXPECT_LE(d.fraction, 0.002) << what;
  EXPECT_GT(sum(a), 100.0) << what << ": the volume is in view";
}

std::vector<float> crop(const std::vector<float>& big, int bigW, int x0, int y0, int w, int h)
{
  std::vector<float> out;
  for (int j = 0; j < h; ++j)
  {
    const float* row = big.data() + 4 * (static_cast<std::size_t>(y0 + j) * bigW + x0);
    out.insert(out.end(), row, row + 4 * w);
  }
  return out;
}
} // namespace

// vtkRenderLargeImage's tiles: the view angle narrowed to one tile and the
// window centre moved to each tile in turn; each must be its crop of the
// image rendered whole at the large size.
TEST(vtkScanlineCamera, WindowCentreTilesAreCropsOfTheLargeImage)
{
  Scene scene;
  const int W = 40, H = 30, mag = 3;
  Render big;
  plainCamera(big.renderer->GetActiveCamera());
  const std::vector<float> whole = big.run(scene.data(), scene.prop, mag * W, mag * H);
  ASSERT_FALSE(whole.empty());
  double worst = 0, worstFraction = 0;
  std::vector<double> tileSums;
  for (int y = 0; y < mag; ++y)
    for (int x = 0; x < mag; ++x)
    {
      Render tile;
      vtkCamera* cam = tile.renderer->GetActiveCamera();
      plainCamera(cam);
      const double angle = cam->GetViewAngle();
      cam->SetViewAngle(2.0 * std::atan(std::tan(0.5 * angle * kPi / 180.0) / mag) * 180.0 / kPi);
      cam->SetWindowCenter(x * 2 - mag + 1, y * 2 - mag + 1);
      const std::vector<float> part = tile.run(scene.data(), scene.prop, W, H);
      const Difference d = compare(part, crop(whole, mag * W, x * W, y * H, W, H));
      EXPECT_LE(d.maxLevels, 1.0) << "tile " << x << ", " << y;
      EXPECT_LE(d.fraction, 0.002) << "tile " << x << ", " << y;
      worst = std::max(worst, d.maxLevels);
      worstFraction = std::max(worstFraction, d.fraction);
      tileSums.push_back(sum(part));
    }
  std::cout << "tiles against the large image: at most " << worst << " levels of 255, on at most "
            << 100 * worstFraction << "% of a tile's pixels\n";
  // Not the whole volume shrunk into every tile: the tiles differ.
  std::sort(tileSums.begin(), tileSums.end());
  EXPECT_GT(tileSums.back() - tileSums.front(), 0.1 * tileSums.back());
}

// The same tiles in parallel projection: the parallel scale narrowed.
TEST(vtkScanlineCamera, ParallelWindowCentreTilesAreCropsOfTheLargeImage)
{
  Scene scene;
  const int W = 36, H = 28, mag = 3;
  Render big;
  plainCamera(big.renderer->GetActiveCamera());
  big.renderer->GetActiveCamera()->SetParallelProjection(1);
  big.renderer->GetActiveCamera()->SetParallelScale(1.3);
  const std::vector<float> whole = big.run(scene.data(), scene.prop, mag * W, mag * H);
  for (int y = 0; y < mag; ++y)
    for (int x = 0; x < mag; ++x)
    {
      Render tile;
      vtkCamera* cam = tile.renderer->GetActiveCamera();
      plainCamera(cam);
      cam->SetParallelProjection(1);
      cam->SetParallelScale(1.3 / mag);
      cam->SetWindowCenter(x * 2 - mag + 1, y * 2 - mag + 1);
      const Difference d =
        compare(tile.run(scene.data(), scene.prop, W, H), crop(whole, mag * W, x * W, y * H, W, H));
      EXPECT_LE(d.maxLevels, 1.0) << "tile " << x << ", " << y;
      EXPECT_LE(d.fraction, 0.002) << "tile " << x << ", " << y;
    }
}

// An explicit projection matrix is drawn as the camera that made it: bit
// for bit for the same matrix, and as the plain camera it equals.
TEST(vtkScanlineCamera, ExplicitProjectionMatrixIsTheCameraThatMadeIt)
{
  Scene scene;
  const int W = 48, H = 36;
  Render shifted;
  vtkCamera* cam = shifted.renderer->GetActiveCamera();
  plainCamera(cam);
  cam->SetWindowCenter(0.3, -0.2);
  const std::vector<float> reference = shifted.run(scene.data(), scene.prop, W, H);

  Render explicitly;
  vtkCamera* e = explicitly.renderer->GetActiveCamera();
  plainCamera(e);
  vtkNew<vtkMatrix4x4> m;
  m->DeepCopy(cam->GetProjectionTransformMatrix(double(W) / H, -1, 1));
  e->SetExplicitProjectionTransformMatrix(m);
  e->SetUseExplicitProjectionTransformMatrix(true);
  const std::vector<float> image = explicitly.run(scene.data(), scene.prop, W, H);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(compare(image, reference).maxLevels, 0.0) << "the same matrices";

  Render plain;
  plainCamera(plain.renderer->GetActiveCamera());
  const std::vector<float> plainImage = plain.run(scene.data(), scene.prop, W, H);
  m->DeepCopy(
    plain.renderer->GetActiveCamera()->GetProjectionTransformMatrix(double(W) / H, -1, 1));
  e->SetExplicitProjectionTransformMatrix(m);
  expectSameImage(explicitly.run(scene.data(), scene.prop, W, H), plainImage,
    "explicit matrix of the plain camera");
  EXPECT_GT(compare(reference, plainImage).maxLevels, 10.0) << "the window centre moves the image";
}

// An off-axis screen straight ahead of the eye, centred on it, is the plain
// camera that looks at the screen's centre with the screen's height as its
// view angle. The camera's own position is the origin so that the screen
// corners are world coordinates in every VTK version.
TEST(vtkScanlineCamera, OffAxisScreenIsTheEquivalentPlainCamera)
{
  Scene scene;
  const int W = 40, H = 40;
  const double eye[3] = { 0.3, 0.2, 4.0 }, screenZ = 0.5, half = 0.9;
  Render offAxis;
  vtkCamera* cam = offAxis.renderer->GetActiveCamera();
  const double origin[3] = { 0, 0, 0 }, ahead[3] = { 0, 0, -1 };
  lookAt(cam, origin, ahead);
  cam->SetUseOffAxisProjection(true);
  cam->SetEyeSeparation(0);
  double bl[3] = { eye[0] - half, eye[1] - half, screenZ };
  double br[3] = { eye[0] + half, eye[1] - half, screenZ };
  double tr[3] = { eye[0] + half, eye[1] + half, screenZ };
  cam->SetScreenBottomLeft(bl);
  cam->SetScreenBottomRight(br);
  cam->SetScreenTopRight(tr);
  double e[3] = { eye[0], eye[1], eye[2] };
  cam->SetEyePosition(e);
  const std::vector<float> image = offAxis.run(scene.data(), scene.prop, W, H);
  ASSERT_FALSE(image.empty());

  Render plain;
  vtkCamera* p = plain.renderer->GetActiveCamera();
  const double focal[3] = { eye[0], eye[1], screenZ };
  lookAt(p, eye, focal);
  p->SetViewAngle(2 * std::atan(half / (eye[2] - screenZ)) * 180 / kPi);
  expectSameImage(image, plain.run(scene.data(), scene.prop, W, H), "off-axis screen");
}

// UseHorizontalViewAngle: the angle spans the width; the vertical angle of
// the same frustum gives the same image.
TEST(vtkScanlineCamera, HorizontalViewAngleIsTheEquivalentVerticalAngle)
{
  Scene scene;
  const int W = 60, H = 30;
  Render horizontal;
  vtkCamera* cam = horizontal.renderer->GetActiveCamera();
  plainCamera(cam);
  cam->SetUseHorizontalViewAngle(true);
  cam->SetViewAngle(50);
  const std::vector<float> image = horizontal.run(scene.data(), scene.prop, W, H);

  Render vertical;
  vtkCamera* v = vertical.renderer->GetActiveCamera();
  plainCamera(v);
  v->SetViewAngle(2 * std::atan(std::tan(25 * kPi / 180) * H / W) * 180 / kPi);
  expectSameImage(image, vertical.run(scene.data(), scene.prop, W, H), "horizontal view angle");
}

// Stereo: each eye's sheared frustum (vtkCamera's Stereo, EyeAngle) is the
// camera moved sideways to that eye, looking the same way, its window
// centre keeping the focal point in the middle of the image.
TEST(vtkScanlineCamera, StereoEyesAreTheCameraMovedToEachEye)
{
  Scene scene;
  const int W = 48, H = 36;
  std::vector<float> eyes[2];
  for (int right = 0; right < 2; ++right)
  {
    vtkNew<vtkScanlineVolumeMapper> mapper;
    mapper->SetEarlyTerminationOpacity(1.0);
    mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::HOMOGENEOUS);
    mapper->SetInputDataObject(scene.data());
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(scene.prop);
    vtkNew<vtkRenderer> ren;
    ren->AddVolume(volume);
    vtkNew<vtkRenderWindow> win;
    win->SetOffScreenRendering(1);
    win->SetMultiSamples(0);
    win->SetSize(W, H);
    win->AddRenderer(ren);
    win->StereoRenderOn();
    if (right)
      win->SetStereoTypeToRight();
    else
      win->SetStereoTypeToLeft();
    vtkCamera* cam = ren->GetActiveCamera();
    plainCamera(cam);
    cam->SetEyeAngle(8);
    win->Render();
    EXPECT_EQ(cam->GetLeftEye(), right ? 0 : 1);
    vtkNew<vtkImageData> out;
    ASSERT_TRUE(mapper->GetLastImage(out));
    auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
    eyes[right].assign(a->GetPointer(0), a->GetPointer(0) + 4 * W * H);

    // The eye: the shear's centre of projection, Distance tan(+-EyeAngle/2)
    // to the right of the camera (vtkPerspectiveTransform::Stereo).
    Render moved;
    vtkCamera* m = moved.renderer->GetActiveCamera();
    plainCamera(m);
    const double t = std::tan((right ? 4.0 : -4.0) * kPi / 180) * cam->GetDistance();
    double dir[3], side[3];
    cam->GetDirectionOfProjection(dir);
    const double* up = cam->GetViewUp();
    side[0] = dir[1] * up[2] - dir[2] * up[1];
    side[1] = dir[2] * up[0] - dir[0] * up[2];
    side[2] = dir[0] * up[1] - dir[1] * up[0];
    const double n = std::sqrt(side[0] * side[0] + side[1] * side[1] + side[2] * side[2]);
    const double* p = cam->GetPosition();
    const double* f = cam->GetFocalPoint();
    m->SetPosition(p[0] + t * side[0] / n, p[1] + t * side[1] / n, p[2] + t * side[2] / n);
    m->SetFocalPoint(f[0] + t * side[0] / n, f[1] + t * side[1] / n, f[2] + t * side[2] / n);
    const double halfHeight = std::tan(0.5 * cam->GetViewAngle() * kPi / 180);
    m->SetWindowCenter(-(t / cam->GetDistance()) / (halfHeight * W / H), 0);
    expectSameImage(
      eyes[right], moved.run(scene.data(), scene.prop, W, H), right ? "right eye" : "left eye");
  }
  EXPECT_GT(compare(eyes[0], eyes[1]).maxLevels, 10.0) << "the eyes see different images";
}

// The camera's model transform moves the scene as OpenGL draws it: a
// uniform scale by 2 is the camera at half the distance (perspective images
// do not change with the eye space's scale).
TEST(vtkScanlineCamera, ModelTransformScalesTheSceneAsOpenGLDoes)
{
  Scene scene;
  const int W = 44, H = 33;
  Render scaled;
  vtkCamera* cam = scaled.renderer->GetActiveCamera();
  const double pos[3] = { 4.4, 3.2, 6.8 }, focal[3] = { 0.1, -0.2, 0 };
  lookAt(cam, pos, focal);
  vtkNew<vtkMatrix4x4> model;
  for (int k = 0; k < 3; ++k)
    model->SetElement(k, k, 2);
  cam->SetModelTransformMatrix(model);
  cam->SetClippingRange(1, 40);
  const std::vector<float> image = scaled.run(scene.data(), scene.prop, W, H);

  Render plain;
  plainCamera(plain.renderer->GetActiveCamera());
  plain.renderer->GetActiveCamera()->SetClippingRange(0.5, 20);
  expectSameImage(image, plain.run(scene.data(), scene.prop, W, H), "model transform");
}

// Projections outside a pinhole or parallel camera with a perpendicular
// near plane are refused with an error naming what is wrong, and nothing
// is drawn.
TEST(vtkScanlineCamera, UnsupportedProjectionsAreRefused)
{
  Scene scene;
  const struct
  {
    int row, column;
    double value;
    const char* reason;
  } cases[] = {
    { 2, 0, 0.5, "oblique near plane" }, // depth varies across the image
    { 0, 0, -1.0, "mirrors" },           // x flipped
    { 3, 2, 0.0, "w <= 0" },             // no w: nothing in front
  };
  for (const auto& c : cases)
  {
    Render r;
    vtkNew<MessageCounter> messages;
    r.mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    vtkCamera* cam = r.renderer->GetActiveCamera();
    plainCamera(cam);
    vtkNew<vtkMatrix4x4> m;
    m->DeepCopy(cam->GetProjectionTransformMatrix(1.0, -1, 1));
    m->SetElement(c.row, c.column, c.value * (c.row == 0 ? m->GetElement(0, 0) : 1));
    cam->SetExplicitProjectionTransformMatrix(m);
    cam->SetUseExplicitProjectionTransformMatrix(true);
    EXPECT_TRUE(r.run(scene.data(), scene.prop, 16, 16).empty()) << c.reason;
    EXPECT_GE(messages->errors, 1) << c.reason;
    EXPECT_NE(messages->text.find("not supported"), std::string::npos) << messages->text;
    EXPECT_NE(messages->text.find(c.reason), std::string::npos) << messages->text;
  }
}
