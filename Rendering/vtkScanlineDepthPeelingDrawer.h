/**
 * @class   vtkScanlineDepthPeelingDrawer
 * @brief   Draws the mapper's depth profiles inside VTK's dual depth
 *          peeling, so that translucent geometry and the volume mix in
 *          depth order (private to vtkScanlineVolumeMapper).
 *
 * With a renderer's UseDepthPeeling and UseDepthPeelingForVolumes, VTK's
 * vtkDualDepthPeelingPass draws volumes several times a frame: once outside
 * the translucent geometry's depth range, then once per peel, between the
 * depths of the surfaces that peel found, and at last the remainder. It
 * tells a volume mapper its stage only through shader replacements: its
 * code calls the mapper's castRay(startDepth, endDepth) per pixel, with
 * window depths, and writes the stage's outputs itself.
 *
 * This class gives the pass a castRay() over the renderer's depth profile
 * (slv::DepthProfile: knots of optical depth and mean colour per ray,
 * rendered once per frame), so that any depth range composites exactly as
 * the profile says, and draws a full-viewport quad with the pass's code.
 * The profile's knots travel as texture buffers: their view depths, the
 * mean colours with tau, and per pixel where its knots start and how many;
 * the pass's window depths become view depths in the shader, where tau is
 * linear through a homogeneous cell.
 * Image pixels are taken as they are (no upsampling) when the image is
 * smaller than the viewport (ImageSampleDistance > 1).
 */
#ifndef vtkScanlineDepthPeelingDrawer_h
#define vtkScanlineDepthPeelingDrawer_h

#include "vtkNew.h"
#include "vtkObject.h"

#include <map>
#include <memory>
#include <string>

namespace slv
{
struct DepthProfile;
}
class vtkAbstractVolumeMapper;
class vtkOpenGLBufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderPass;
class vtkRenderer;
class vtkTextureObject;
class vtkVolume;
class vtkWindow;

class vtkScanlineDepthPeelingDrawer : public vtkObject
{
public:
  static vtkScanlineDepthPeelingDrawer* New();
  vtkTypeMacro(vtkScanlineDepthPeelingDrawer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The pass's stages, as its shader code for volumes tells them.
  enum Stage
  {
    NotPeeling,    ///< no dual depth peeling pass, or one drawing no volume now
    OutsideRange,  ///< the first volume draw of a frame (InitializingDepth)
    Peel,          ///< one peel: front and back ranges
    RemainderBlend ///< the last: what the peels left (AlphaBlending)
  };

  /// Find the dual depth peeling pass drawing `volume` now, and its stage;
  /// the pass's shader code is kept for Draw(). NotPeeling, and no pass,
  /// when there is none.
  Stage Prepare(vtkVolume* volume, vtkAbstractVolumeMapper* mapper);

  /// Upload a profile rendered over the renderer's tiled viewport, with the
  /// renderer camera's map of window depth to view depth. False, with
  /// the reason in `error`, when the window is not OpenGL, the camera has no
  /// depth map or the profile exceeds the texture buffers' limit.
  bool Upload(vtkRenderer* ren, const slv::DepthProfile& profile, std::string& error);

  /// Draw the uploaded profile in the prepared stage: the pass's code
  /// around this class's castRay(). False, with the reason in `error`, when
  /// the shader does not build or nothing was uploaded.
  bool Draw(
    vtkRenderer* ren, vtkVolume* volume, vtkAbstractVolumeMapper* mapper, std::string& error);

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkScanlineDepthPeelingDrawer();
  ~vtkScanlineDepthPeelingDrawer() override;

private:
  vtkScanlineDepthPeelingDrawer(const vtkScanlineDepthPeelingDrawer&) = delete;
  void operator=(const vtkScanlineDepthPeelingDrawer&) = delete;

  vtkOpenGLRenderPass* Pass = nullptr; ///< the prepared stage's pass (not owned)
  std::string FragmentShader;          ///< the prepared stage's code
  Stage Prepared = NotPeeling;
  int ImageSize[2] = { 0, 0 };
  float DepthMap[3] = { 0, 0, 0 }; ///< window to view depth (WindowDepthMap's a, b, parallel)
  bool Uploaded = false;
  /// Texture buffers: window depths (R), mean colour and tau (RGBA), and per
  /// pixel (first knot / 4096, first knot % 4096, count, 0): floats hold
  /// integers exactly below 2^24.
  vtkNew<vtkOpenGLBufferObject> DepthBuffer, ColourBuffer, PixelBuffer;
  vtkNew<vtkTextureObject> Depths, Colours, Pixels;
  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Quads; ///< by code, one per stage
};

#endif
