// World -> screen transform with the thesis' numerically stable depth (3.3).
#pragma once

#include "slv/Box.h"
#include "slv/Types.h"

namespace slv
{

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
};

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
  /// actually rendered (smaller with ImageSampleDistance > 1); sceneCenter:
  /// the point mapped to depth 0.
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
  /// that is not positive and finite, or an empty viewport.
  bool valid() const { return Valid; }
  int width() const { return W; }
  int height() const { return H; }

private:
  Vec3 Eye, Dir, Right, Up, Center;
  bool Parallel;
  double Ex, Ey; ///< pixels per unit of x_e/z_e (perspective) or per world unit (parallel)
  double Cx, Cy; ///< principal point in image pixels
  double K = 1;  ///< perspective depth scale
  double Zc = 1; ///< view depth of the scene centre
  double OmegaA = 1, OmegaB = 0;
  double Near = 0;
  int W, H;
  bool Valid = false;
};

} // namespace slv
