#include "vtkScanlineFrameSettings.h"

#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkImplicitFunction.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include "vtkScanlineSceneBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vtkScanlineFrameSettings
{

bool InvertibleAffine(const std::array<double, 16>& m)
{
  if (!std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); }))
    return false;
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    return false;
  const double det = vtkMatrix4x4::Determinant(m.data());
  double scale = 0; // the determinant against the columns' lengths: scale-free
  for (int c = 0; c < 3; ++c)
    scale = std::max(scale, std::abs(m[c]) + std::abs(m[4 + c]) + std::abs(m[8 + c]));
  return std::isfinite(det) && std::abs(det) > 1e-12 * scale * scale * scale;
}

namespace
{
/// What a renderer subclass's own aspect computation adds to the viewport's
/// (vtkRenderer::GetTiledAspectRatio): 1 for VTK's renderers.
double aspectModification(vtkRenderer* ren)
{
  double aspect[2], plain[2];
  ren->ComputeAspect();
  ren->GetAspect(aspect);
  ren->vtkViewport::ComputeAspect();
  ren->vtkViewport::GetAspect(plain);
  const double m = aspect[0] * plain[1] / (aspect[1] * plain[0]);
  return std::isfinite(m) && m > 0 ? m : 1.0;
}

/// A camera that its position, focal point, view-up and vertical view angle
/// or parallel scale describe: the core projects it as it always has, bit
/// for bit. Every other vtkCamera setting changes the projection matrix.
bool plainCamera(vtkCamera* cam, vtkRenderer* ren)
{
  const double* centre = cam->GetWindowCenter();
  const double* shear = cam->GetViewShear();
  return !cam->GetUseExplicitProjectionTransformMatrix() && !cam->GetUseOffAxisProjection() &&
         !cam->GetUseHorizontalViewAngle() && !cam->GetUseExplicitAspectRatio() &&
         !cam->GetStereo() && centre[0] == 0 && centre[1] == 0 && shear[0] == 0 && shear[1] == 0 &&
         !cam->GetUserTransform() && !cam->GetUserViewTransform() &&
         cam->GetModelTransformMatrix()->IsIdentity() && aspectModification(ren) == 1.0;
}

slv::Camera viewAngleCamera(vtkCamera* cam)
{
  slv::Camera c;
  const double* p = cam->GetPosition();
  const double* f = cam->GetFocalPoint();
  const double* u = cam->GetViewUp();
  c.position = { p[0], p[1], p[2] };
  c.focalPoint = { f[0], f[1], f[2] };
  c.viewUp = { u[0], u[1], u[2] };
  c.viewAngle = cam->GetViewAngle();
  c.parallel = cam->GetParallelProjection() != 0;
  c.parallelScale = cam->GetParallelScale();
  c.nearClip = cam->GetClippingRange()[0];
  return c;
}

/// The focal point in world coordinates: the scale the core measures
/// "near" and "ahead" against when the eye is inside the scene.
slv::Vec3 worldFocalPoint(vtkCamera* cam)
{
  double inverse[16];
  vtkMatrix4x4::Invert(&cam->GetModelViewTransformMatrix()->Element[0][0], inverse);
  const double eye[4] = { 0, 0, -cam->GetDistance(), 1 };
  double f[4];
  vtkMatrix4x4::MultiplyPoint(inverse, eye, f);
  return f[3] != 0 ? slv::Vec3{ f[0] / f[3], f[1] / f[3], f[2] / f[3] } : slv::Vec3{ 0, 0, 0 };
}
} // namespace

bool Camera(
  vtkRenderer* ren, double viewportW, double viewportH, slv::Camera& out, std::string& error)
{
  vtkCamera* cam = ren->GetActiveCamera();
  out = viewAngleCamera(cam);
  if (plainCamera(cam, ren))
    return true;
  // World -> clip as vtkOpenGLCamera composes it, over this viewport's
  // aspect: everything the camera does to the image is in these numbers.
  const double aspect = aspectModification(ren) * viewportW / viewportH;
  double worldToClip[16];
  vtkMatrix4x4::Multiply4x4(&cam->GetProjectionTransformMatrix(aspect, -1, 1)->Element[0][0],
    &cam->GetModelViewTransformMatrix()->Element[0][0], worldToClip);
  std::string why;
  if (!slv::cameraFromWorldToClip(worldToClip, out, why))
  {
    error = "The camera's projection is not supported: " + why +
            " (the scan-line renderer needs a pinhole or parallel projection whose near plane is "
            "perpendicular to the view); nothing rendered.";
    return false;
  }
  out.focalPoint = worldFocalPoint(cam);
  return true;
}

namespace
{
/// The cropping region as the restrict box, or six world planes under a
/// volume matrix (exact for any affine map).
bool crop(vtkVolumeMapper* m, const vtkScanlineSceneBuilder& scene, slv::RenderSettings& rs,
  std::ostream& error)
{
  if (m->GetCroppingRegionFlags() != VTK_CROP_SUBVOLUME)
  {
    error << "CroppingRegionFlags " << m->GetCroppingRegionFlags()
          << " are not supported: only VTK_CROP_SUBVOLUME (one restrict box); nothing rendered.";
    return false;
  }
  const double* planes = m->GetCroppingRegionPlanes();
  rs.crop = true;
  rs.cropBox = slv::Box::fromBounds(planes);
  for (int k = 0; k < 6; ++k)
    if (!std::isfinite(planes[k]))
      rs.cropBox = slv::Box{};
  if (rs.cropBox.empty())
  {
    error << "CroppingRegionPlanes (" << planes[0] << ", " << planes[1] << ", ...) are not "
          << "a box (min > max or not finite); nothing rendered.";
    return false;
  }
  if (scene.GetTransformed())
  {
    for (int a = 0; a < 3; ++a)
    {
      slv::Vec3 n{ 0, 0, 0 };
      (a == 0 ? n.x : a == 1 ? n.y : n.z) = 1;
      const slv::Box& c = rs.cropBox;
      rs.clipPlanes.push_back(
        { scene.ToWorld({ c.lo[0], c.lo[1], c.lo[2] }), scene.NormalToWorld(n) });
      rs.clipPlanes.push_back(
        { scene.ToWorld({ c.hi[0], c.hi[1], c.hi[2] }), scene.NormalToWorld(-1.0 * n) });
    }
    rs.crop = false;
  }
  return true;
}

/// vtkAbstractMapper's clipping planes, in world coordinates.
bool clipPlanes(vtkPlaneCollection* planes, slv::RenderSettings& rs, std::ostream& error)
{
  const int count = planes ? planes->GetNumberOfItems() : 0;
  for (int i = 0; i < count; ++i)
  {
    vtkPlane* plane = planes->GetItem(i);
    const double* o = plane ? plane->GetOrigin() : nullptr;
    const double* nrm = plane ? plane->GetNormal() : nullptr;
    const bool usable = plane && std::isfinite(o[0] + o[1] + o[2]) &&
                        std::isfinite(nrm[0] + nrm[1] + nrm[2]) &&
                        nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2] > 0;
    if (!usable)
    {
      error << "Clipping plane " << i << " has no finite origin and non-zero normal; nothing "
            << "rendered.";
      return false;
    }
    rs.clipPlanes.push_back({ { o[0], o[1], o[2] }, { nrm[0], nrm[1], nrm[2] } });
  }
  return true;
}
} // namespace

bool FromVolumeMapper(vtkVolumeMapper* m, const vtkScanlineSceneBuilder& scene,
  slv::RenderSettings& rs, std::string& error)
{
  std::ostringstream why;
  const double* average = m->GetAverageIPScalarRange();
  rs.averageRange[0] = average[0];
  rs.averageRange[1] = average[1];
  bool ok = !m->GetCropping() || crop(m, scene, rs, why);
  const int blend = m->GetBlendMode();
  if (ok && (blend < vtkVolumeMapper::COMPOSITE_BLEND || blend > vtkVolumeMapper::SLICE_BLEND))
  {
    why << "BlendMode " << blend
        << " is not supported (composite, maximum, minimum, average intensity, additive, "
           "isosurface and slice are); nothing rendered.";
    ok = false;
  }
  rs.blend = static_cast<slv::BlendMode>(blend);
  ok = ok && clipPlanes(m->GetClippingPlanes(), rs, why);
  error = why.str();
  return ok;
}

bool SlicePlane(vtkVolumeProperty* prop, slv::RenderSettings& rs, std::string& error)
{
  // VTK's ray casters slice only by a plane, given in world coordinates.
  vtkPlane* plane = vtkPlane::SafeDownCast(prop->GetSliceFunction());
  if (!plane)
  {
    error =
      prop->GetSliceFunction()
        ? std::string("SLICE_BLEND slices by a vtkPlane only; the volume property's SliceFunction "
                      "is a ") +
            prop->GetSliceFunction()->GetClassName() + "; nothing rendered."
        : std::string("SLICE_BLEND needs a vtkPlane as the volume property's SliceFunction; it "
                      "has none; nothing rendered.");
    return false;
  }
  const double* o = plane->GetOrigin();
  const double* n = plane->GetNormal();
  if (!std::isfinite(o[0] + o[1] + o[2]) || !std::isfinite(n[0] + n[1] + n[2]) ||
      !(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0))
  {
    error = "The slice plane has no finite origin and non-zero normal; nothing rendered.";
    return false;
  }
  rs.slicePlane = { { o[0], o[1], o[2] }, { n[0], n[1], n[2] } };
  return true;
}

void FromProperty(vtkVolumeProperty* prop, slv::RenderSettings& rs, std::string& warning)
{
  // The iso-values of ISOSURFACE_BLEND; a value that is not finite is
  // crossed nowhere, and the caller is told.
  warning.clear();
  rs.isoValues.clear();
  vtkContourValues* iso = prop->GetIsoSurfaceValues();
  int dropped = 0;
  for (int i = 0; iso && i < iso->GetNumberOfContours(); ++i)
    if (std::isfinite(iso->GetValue(i)))
      rs.isoValues.push_back(iso->GetValue(i));
    else
      ++dropped;
  if (dropped > 0)
    warning = "IsoSurfaceValues holds " + std::to_string(dropped) +
              " value(s) that are NaN or infinite; no surface is drawn for them.";
  if (!prop->GetDisableGradientOpacity(0))
  {
    // VTK's default function is 1 everywhere: then the core finds it
    // inactive and nothing is computed.
    vtkPiecewiseFunction* go = prop->GetGradientOpacity(0);
    double range[2];
    go->GetRange(range);
    rs.gradientOpacity.lo = range[0];
    rs.gradientOpacity.hi = range[1] > range[0] ? range[1] : range[0] + 1;
    rs.gradientOpacity.factors.resize(256);
    go->GetTable(
      rs.gradientOpacity.lo, rs.gradientOpacity.hi, 256, rs.gradientOpacity.factors.data());
  }
  if (prop->GetShade(0))
  {
    rs.shading.enabled = true;
    rs.shading.ambient = prop->GetAmbient(0);
    rs.shading.diffuse = prop->GetDiffuse(0);
    rs.shading.specular = prop->GetSpecular(0);
    rs.shading.specularPower = prop->GetSpecularPower(0);
  }
}

bool NeedsGradients(const slv::RenderSettings& rs)
{
  const auto& f = rs.gradientOpacity.factors;
  return rs.shading.enabled || std::any_of(f.begin(), f.end(), [](float v) { return v != 1.0f; });
}

void AddLights(vtkRenderer* ren, std::vector<slv::Light>& lights)
{
  vtkCamera* cam = ren->GetActiveCamera();
  const auto direction = [](const double* from, const double* to)
  {
    slv::Vec3 v{ from[0] - to[0], from[1] - to[1], from[2] - to[2] };
    const double n = std::sqrt(slv::dot(v, v));
    return n > 0 ? (1.0 / n) * v : slv::Vec3{ 0, 0, 1 };
  };
  vtkLightCollection* all = ren->GetLights();
  vtkCollectionSimpleIterator it;
  all->InitTraversal(it);
  while (vtkLight* l = all->GetNextLight(it))
  {
    if (!l->GetSwitch() || !(l->GetIntensity() > 0))
      continue;
    slv::Light out;
    if (l->LightTypeIsHeadlight())
      out.direction = direction(cam->GetPosition(), cam->GetFocalPoint());
    else
    {
      double p[3], f[3];
      l->GetTransformedPosition(p);
      l->GetTransformedFocalPoint(f);
      out.direction = direction(p, f);
    }
    const double* c = l->GetDiffuseColor();
    const double k = l->GetIntensity();
    out.colour = { k * c[0], k * c[1], k * c[2] };
    lights.push_back(out);
  }
  if (all->GetNumberOfItems() == 0)
    lights.push_back({ direction(cam->GetPosition(), cam->GetFocalPoint()), { 1, 1, 1 } });
}

namespace
{
/// Has anything that writes depth been drawn before the volume?
bool hasOpaqueProps(vtkRenderer* ren)
{
  vtkPropCollection* props = ren->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* p = props->GetNextProp(it))
    if (p->GetVisibility() && !vtkVolume::SafeDownCast(p) && !vtkActor2D::SafeDownCast(p) &&
        p->HasOpaqueGeometry())
      return true;
  return false;
}
} // namespace

std::vector<double> OpaqueDepth(vtkRenderer* ren, int iw, int ih)
{
  std::vector<double> depth;
  vtkRenderWindow* win = ren->GetRenderWindow();
  if (!win || !hasOpaqueProps(ren))
    return depth;
  int vw = 0, vh = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &x0, &y0);
  std::vector<float> zbuf(static_cast<std::size_t>(vw) * vh, 1.0f);
  if (!win->GetZbufferData(x0, y0, x0 + vw - 1, y0 + vh - 1, zbuf.data()) ||
      std::none_of(zbuf.begin(), zbuf.end(), [](float z) { return z < 1.0f; }))
    return depth;
  slv::Camera camera;
  std::string error;
  if (!Camera(ren, vw, vh, camera, error))
    return depth; // the frame is refused with this error
  vtkCamera* cam = ren->GetActiveCamera();
  double range[2];
  cam->GetClippingRange(range);
  const double n = range[0], f = range[1];
  const bool parallel = camera.parallel;
  const slv::Projection& projection = camera.projection;
  depth.assign(static_cast<std::size_t>(iw) * ih, std::numeric_limits<double>::infinity());
  for (int j = 0; j < ih; ++j)
    for (int i = 0; i < iw; ++i)
    {
      const int px = std::min(vw - 1, static_cast<int>((i + 0.5) * vw / iw));
      const int py = std::min(vh - 1, static_cast<int>((j + 0.5) * vh / ih));
      const double zb = zbuf[static_cast<std::size_t>(py) * vw + px];
      if (zb >= 1.0)
        continue;
      // A plain camera's depth row is its clipping range's; any other is
      // read from the projection matrix, in the core's world view depth.
      depth[static_cast<std::size_t>(j) * iw + i] =
        projection.enabled ? projection.viewDepthOfNdc(2 * zb - 1, parallel)
        : parallel         ? n + zb * (f - n)
                           : 2 * n * f / ((f + n) - (2 * zb - 1) * (f - n));
    }
  return depth;
}

bool WindowDepths(vtkRenderer* ren, WindowDepthMap& out)
{
  int vw = 0, vh = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &x0, &y0);
  slv::Camera camera;
  std::string error;
  if (vw <= 0 || vh <= 0 || !Camera(ren, vw, vh, camera, error))
    return false;
  out.parallel = camera.parallel;
  if (camera.projection.enabled)
  {
    out.a = camera.projection.depth[0];
    out.b = camera.projection.depth[1];
    return true;
  }
  double range[2];
  ren->GetActiveCamera()->GetClippingRange(range);
  const double n = range[0], f = range[1];
  if (!(f > n))
    return false;
  // OpenGL's projection of a plain camera: perspective
  // z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z_e), parallel linear.
  out.a = (out.parallel ? -1 : 1) * (f + n) / (f - n);
  out.b = out.parallel ? 2 / (f - n) : -2 * f * n / (f - n);
  return true;
}

} // namespace vtkScanlineFrameSettings
