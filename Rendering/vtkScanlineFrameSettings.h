// From VTK's frame description to the core's (private to
// vtkScanlineVolumeMapper): the mapper's settings, the vtkVolumeProperty,
// the renderer's camera, lights and depth buffer become slv::Camera,
// slv::RenderSettings and per-ray depth limits. Free functions without
// state; what must persist across frames lives in vtkScanlineScene and
// vtkScanlineTransferTables.
#ifndef vtkScanlineFrameSettings_h
#define vtkScanlineFrameSettings_h

#include "slv/Renderer.h"

#include <array>
#include <string>
#include <vector>

class vtkRenderer;
class vtkScanlineSceneBuilder;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace vtkScanlineFrameSettings
{
/// Is the volume's matrix (row-major) an affine map with an inverse, in
/// finite numbers? A projective last row would send points through
/// infinity, and a singular matrix flattens the cells to nothing.
bool InvertibleAffine(const std::array<double, 16>& m);

/// The renderer's camera as the core takes it, for a viewport of
/// viewportW x viewportH pixels; its near clipping plane cuts the volume as
/// it does VTK's other mappers (the core's NearClip). A plain camera keeps
/// its position, focal point, view-up and view angle or parallel scale;
/// anything else vtkCamera can do (window centre, off-axis screen, view
/// shear, stereo eye, horizontal view angle, model and user transforms,
/// an explicit projection matrix) becomes the general projection of the
/// composed model-view and projection matrices, exactly what OpenGL draws
/// with. False, with the reason in `error`, for a projection the core
/// cannot draw; `out` then defines none (its ScreenTransform is invalid).
bool Camera(
  vtkRenderer* renderer, double viewportW, double viewportH, slv::Camera& out, std::string& error);

/// vtkVolumeMapper's settings: its cropping (the restrict box, thesis
/// 3.1.5), clipping planes, blend mode and average-intensity range, into
/// `rs`. False, with the reason in `error`, for what cannot be rendered
/// (nothing is then drawn). Under a volume matrix the box, in data
/// coordinates, becomes six world planes through `scene`.
bool FromVolumeMapper(vtkVolumeMapper* mapper, const vtkScanlineSceneBuilder& scene,
  slv::RenderSettings& rs, std::string& error);

/// The property's SliceFunction as the plane of BlendMode::Slice; false, with
/// `error`, when it is not a vtkPlane with a finite origin and a normal.
bool SlicePlane(vtkVolumeProperty* property, slv::RenderSettings& rs, std::string& error);

/// The property's iso-values, gradient opacity and shading (component 0)
/// into `rs`; `warning` says what was left out (empty when nothing was).
void FromProperty(vtkVolumeProperty* property, slv::RenderSettings& rs, std::string& warning);

/// Whether `rs` needs the grids' gradients (shading, or a gradient opacity
/// other than 1 everywhere).
bool NeedsGradients(const slv::RenderSettings& rs);

/// The renderer's lights, as directions towards them, appended to `lights`;
/// before the first render there are none yet: a headlight, as VTK creates
/// by default.
void AddLights(vtkRenderer* renderer, std::vector<slv::Light>& lights);

/// The depth of the opaque geometry drawn before the volume, per ray of an
/// imageW x imageH image over the renderer's tiled viewport (view depth from
/// the camera's projection, sampled at each ray's pixel; +inf where nothing
/// was drawn). Empty when nothing opaque is in the renderer or the
/// buffer is clear: a scene without opaque geometry never reads it.
std::vector<double> OpaqueDepth(vtkRenderer* renderer, int imageW, int imageH);

/// Window depth (0 on the near plane, 1 on the far one, as a depth buffer
/// holds it) of a view depth z_e: z_ndc = a + b / z_e in perspective,
/// a + b z_e in parallel projection; OpaqueDepth's reading inverted.
struct WindowDepthMap
{
  bool parallel = false;
  double a = 0, b = 0;
  double operator()(double ze) const { return 0.5 * (1 + a + (parallel ? b * ze : b / ze)); }
};
/// The renderer camera's WindowDepthMap over its tiled viewport; false for
/// a camera the core refuses (Camera()).
bool WindowDepths(vtkRenderer* renderer, WindowDepthMap& out);
}

#endif
