/**
 * @class   vtkScanlineImageDrawer
 * @brief   Draws the mapper's premultiplied float image over the renderer's
 *          viewport (private to vtkScanlineVolumeMapper).
 *
 * Texel (i, j) lands exactly on the viewport point its ray went through:
 * the texture spans the viewport with texture coordinates 0..1, so at 1:1
 * every pixel centre samples a texel centre, and at ImageSampleDistance > 1
 * the texture is upsampled bilinearly between ray samples.
 * vtkRayCastImageDisplayHelper insets its coordinates by half a texel, which
 * resamples even a 1:1 image; hence this small class.
 * Blending is premultiplied "over" without depth test: the image already
 * ends at the opaque geometry.
 */
#ifndef vtkScanlineImageDrawer_h
#define vtkScanlineImageDrawer_h

#include "vtkNew.h"
#include "vtkObject.h"

#include <memory>

class vtkOpenGLQuadHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class vtkScanlineImageDrawer : public vtkObject
{
public:
  static vtkScanlineImageDrawer* New();
  vtkTypeMacro(vtkScanlineImageDrawer, vtkObject);

  /// Draw width x height premultiplied RGBA floats (row 0 at the bottom)
  /// over the renderer's viewport. Returns false without an OpenGL window.
  /// With `writeDepth`, every pixel the image covers (any channel non-zero)
  /// also gets depth 0, the nearest: a depth compositor of several
  /// processes' images then keeps it (parallel rendering, where the other
  /// processes draw no volume).
  bool Draw(vtkRenderer* ren, int width, int height, const float* rgba, bool writeDepth = false);

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkScanlineImageDrawer();
  ~vtkScanlineImageDrawer() override;

private:
  vtkScanlineImageDrawer(const vtkScanlineImageDrawer&) = delete;
  void operator=(const vtkScanlineImageDrawer&) = delete;

  vtkNew<vtkTextureObject> Texture;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::unique_ptr<vtkOpenGLQuadHelper> DepthQuad; ///< the same, writing depth
};

#endif
