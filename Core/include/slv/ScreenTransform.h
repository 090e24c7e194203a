// World -> screen transform with the thesis' numerically stable depth (3.3).
#pragma once

#include "slv/Box.h"
#include "slv/Types.h"

#include <string>

namespace slv
{

/// The image plane of a camera that a view angle cannot describe: a
/// shifted principal point (vtkCamera's WindowCenter, tiled screenshots),
/// an off-axis screen, a view shear, a stereo eye, a horizontal view angle
/// or an explicit projection matrix (cameraFromWorldToClip). Normalized
/// device coordinates, -1..1 across the viewport, are the affine map `ndc`
/// (row-major 2x3) of (x_e / z_e, y_e / z_e, 1) in perspective and of
/// (x_e, y_e, 1) in parallel projection, x_e, y_e, z_e being the point's
/// coordinates along right, up and direction from the camera's position.
struct Projection
{
  bool enabled = false;
  Vec3 right{ 1, 0, 0 }, up{ 0, 1, 0 }, direction{ 0, 0, -1 }; ///< orthonormal
  double ndc[6] = { 0, 0, 0, 0, 0, 0 };
  /// The depth row: z_ndc = depth[0] + depth[1] / z_e (perspective) or
  /// depth[0] + depth[1] * z_e (parallel), to read a depth buffer with.
  double depth[2] = { 0, 0 };
  /// The view depth z_e at normalized device depth zNdc (-1 near, 1 far).
  double viewDepthOfNdc(double zNdc, bool parallel) const
  {
    return parallel ? (zNdc - depth[0]) / depth[1] : depth[1] / (zNdc - depth[0]);
  }
};

struct Camera
{
  Vec3 position{ 0, 0, 1 };
  Vec3 focalPoint{ 0, 0, 0 };
  Vec3 viewUp{ 0, 1, 0 };
  double viewAngle = 30.0; ///< degrees, vertical (VTK's convention)
  bool parallel = false;
  double parallelScale = 1.0; ///< half the viewport height in world units
  /// View depth of the near clipping plane (VTK's ClippingRange[0]): the
  /// volume in front of it is cut away (NearClip.h). 0 = as close to the eye
  /// as projection allows (1e-9 of the distance to the scene centre).
  double nearClip = 0.0;
  /// When enabled, the image plane instead of viewUp, viewAngle and
  /// parallelScale; position is then the centre of projection (in parallel
  /// projection a point on the near plane's central ray) and focalPoint only
  /// says how far ahead the scene is.
  Projection projection;
};

/// The camera of a world -> clip matrix (row-major; OpenGL's conventions:
/// x_ndc, y_ndc in [-1, 1] across the viewport, z_ndc -1 on the near plane,
/// w > 0 in front), as vtkCamera's model-view and projection matrices
/// compose: any pinhole camera with its centre of projection anywhere
/// (perspective: w varies over space) or any parallel one (w constant).
/// False, with the reason in `why`, for what the scan-line renderer cannot
/// draw: a matrix that is not finite, flattens the view, mirrors the image,
/// has w <= 0 everywhere (parallel) or a depth row not parallel to w (an
/// oblique near plane); `out` then has no valid projection.
bool cameraFromWorldToClip(const double worldToClip[16], Camera& out, std::string& why);

struct ScreenVertex
{
  double x, y; ///< pixels; pixel (i, j) samples the ray through (i+0.5, j+0.5)
  double z;    ///< screen depth, increasing away from the eye
};

/// Screen depth is z_s = K * (z_e - z_c) / z_e for perspective (thesis eq. 3.3
/// with the screen-Z translation of eq. 3.2 putting the scene centre at 0) and
/// z_s = z_e - z_c for parallel projection. z_e - z_c is computed directly as
/// (p - centre) . dir, so depths near the volume keep their full precision
/// instead of piling up near 1 as a projection-matrix depth does.
/// Both are affine in screen x, y over a planar triangle, so depth and
/// s * omega(z) (omega proportional to 1/z_e) interpolate linearly in screen
/// space and scalars stay perspective-correct.
class ScreenTransform
{
public:
  /// viewport: the full-resolution viewport in pixels; image: the pixels
  /// actually rendered (smaller with ImageSampleDistance > 1), which cover
  /// the viewport exactly; sceneCenter: the point mapped to depth 0.
  ScreenTransform(const Camera& cam, double viewportWidth, double viewportHeight, int imageWidth,
    int imageHeight, const Vec3& sceneCenter);

  /// Returns false when p is at or in front of the near plane (view depth
  /// nearLimit()), which hides it.
  bool project(const Vec3& p, ScreenVertex& out) const;
  /// Projection of a point the caller has put on the near plane: its depth is
  /// set to the plane's exactly, so that all clip vertices share one depth.
  ScreenVertex projectOnNearPlane(const Vec3& p) const;
  /// Distance of p from the eye along the view direction (z_e).
  double viewDepth(const Vec3& p) const;
  /// Screen depth of a view depth z_e (for the opaque depth buffer).
  double screenDepthOfViewDepth(double ze) const;
  /// View depth z_e of a screen depth: screenDepthOfViewDepth's inverse.
  double viewDepthOfScreenDepth(double z) const;
  /// omega(z) = A - B z: 1 for parallel, K - z (= K z_c / z_e) for perspective.
  double omega(double z) const { return OmegaA - OmegaB * z; }
  /// World length of the pixel ray between screen depths z1 and z2 (eqs.
  /// 3.4-3.5): rayFactor(px, py) * viewDistance(z1, z2).
  double viewDistance(double z1, double z2) const
  {
    if (Parallel)
      return z2 - z1;
    // Eq. 3.4: z_e(z) = K z_c / (K - z), so the difference is
    // K z_c (z2 - z1) / ((K - z2)(K - z1)), with z2 - z1 taken directly.
    return K * Zc * (z2 - z1) / ((K - z2) * (K - z1));
  }
  double rayFactor(double px, double py) const;
  /// The ray through pixel point (px, py) as o + t d with t its view depth
  /// (d . view direction = 1; for parallel projection d is the direction).
  void pixelRay(double px, double py, Vec3& o, Vec3& d) const;
  /// The near plane's view depth: a vertex must lie beyond it to project.
  double nearLimit() const { return Near; }
  bool isParallel() const { return Parallel; }
  /// Unit vector from world point p towards the eye (for parallel
  /// projection, against the view direction): the view vector of lighting.
  Vec3 towardsEye(const Vec3& p) const;
  /// False for a camera that defines no projection: position on the focal
  /// point, view-up along the view direction, a parallel scale or view angle
  /// that is not positive and finite, an image map that is singular, mirrored
  /// or not finite, or an empty viewport.
  bool valid() const { return Valid; }
  int width() const { return W; }
  int height() const { return H; }

private:
  void fromViewAngle(const Camera& cam, double viewportWidth, double viewportHeight);
  void fromProjection(const Projection& p);
  void setDepth(const Camera& cam);
  /// Pixels of a point at (a, b) = (x_e / z_e, y_e / z_e) or (x_e, y_e).
  void toPixel(double xe, double ye, double ze, double& px, double& py) const;
  /// (a, b) of pixel point (px, py): toPixel's inverse.
  void fromPixel(double px, double py, double& a, double& b) const;

  Vec3 Eye, Dir, Right, Up, Center;
  bool Parallel;
  /// Image pixels of (x_e/z_e, y_e/z_e, 1) (perspective) or (x_e, y_e, 1)
  /// (parallel), row-major 2x3; Diagonal when it does not mix x and y (then
  /// computed as the separate scales and principal point it is).
  double A[6] = { 1, 0, 0, 0, 1, 0 };
  double Inv[4] = { 1, 0, 0, 1 }; ///< the inverse of A's 2x2 part
  bool Diagonal = true;
  double K = 1;  ///< perspective depth scale
  double Zc = 1; ///< view depth of the scene centre
  double OmegaA = 1, OmegaB = 0;
  double Near = 0;
  int W, H;
  bool Valid = false;
};

} // namespace slv
