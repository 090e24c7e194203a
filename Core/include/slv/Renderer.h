// The scan-line volume renderer (thesis 3.1): the per-frame driver.
#pragma once

#include "slv/Box.h"
#include "slv/Grid.h"
#include "slv/KdTree.h"
#include "slv/PreIntegration.h"
#include "slv/ScreenTransform.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace slv
{

/// A directional light (VTK's lights; a positional one is taken along its
/// axis).
struct Light
{
  Vec3 direction; ///< unit vector from the scene towards the light
  Vec3 colour;    ///< colour times intensity
};

/// Gradient-based Phong shading of the volume (vtkVolumeProperty's Shade,
/// Ambient, Diffuse, Specular, SpecularPower). Each sample's emitted colour
/// c becomes c (ambient + diffuse sum_l colour_l (n . l)+) + specular sum_l
/// colour_l ((n . h_l)+)^power, n the unit gradient turned towards the eye (two
/// sided), clamped to [0, 1]; where the gradient is zero the colour is left
/// as it is. Needs Grid::gradients. The lights are RenderSettings::lights.
struct Shading
{
  bool enabled = false;
  double ambient = 1, diffuse = 0, specular = 0, specularPower = 1;
};

/// Gradient opacity (vtkVolumeProperty's gradient opacity function): the
/// opacity per unit distance of every sample is multiplied by f(|grad s|),
/// sampled here at `factors.size()` points over [lo, hi] and clamped
/// outside; each factor counts clamped to [0, 1] (NaN as 0). Needs
/// Grid::gradients. Empty factors: off.
struct GradientOpacity
{
  double lo = 0, hi = 1;
  std::vector<float> factors;
  double at(double magnitude) const
  {
    // Factors are used clamped to [0, 1], NaN as 0: interpolating raw Inf
    // or NaN factors would give NaN opacities (a fuzzer find).
    const auto factor = [this](int i)
    {
      const double f = factors[i];
      return f > 0 ? std::min(f, 1.0) : 0.0;
    };
    const int n = static_cast<int>(factors.size());
    if (n == 1 || !(hi > lo))
      return factor(0);
    const double t = (magnitude - lo) / (hi - lo) * (n - 1);
    if (!(t > 0))
      return factor(0);
    if (t >= n - 1)
      return factor(n - 1);
    const int i = static_cast<int>(t);
    return factor(i) + (t - i) * (factor(i + 1) - factor(i));
  }
};

struct RenderSettings
{
  OverlapPolicy overlap = OverlapPolicy::Average;
  PriorityRule priorityRule = PriorityRule::FinestCell;
  IntegrationMethod integration = IntegrationMethod::Homogeneous;
  int subdivisions = 8; ///< sub-steps per interval under Subdivided (1..1024)
  /// The table for PreIntegrated, built from the same TransferTable; when
  /// null, render() builds one of size 256 for the frame.
  const PreIntegrationTable* preIntegration = nullptr;
  double earlyTerminationOpacity = 0.99; ///< stop compositing a ray at this opacity
  int threads = 0; ///< scan-line threads; 0 = all OpenMP offers (1 without OpenMP)
  /// The restrict box (3.1.5; vtkVolumeMapper's cropping planes): only the
  /// parts of rays inside it are composited, partial segments included.
  bool crop = false;
  Box cropBox;
  /// Clipping planes (vtkAbstractMapper::AddClippingPlane): like the box,
  /// each ray is composited only where it is on every plane's kept side.
  std::vector<Plane> clipPlanes;
  BlendMode blend = BlendMode::Composite;
  /// Under AverageIntensity only scalars in [lo, hi] count (VTK's
  /// AverageIPScalarRange; the default counts all).
  double averageRange[2] = { -1e300, 1e300 };
  /// Use the generic kernel, with run-time checks for every effect, even
  /// where a specialised one applies (Kernels.h): for tests and benchmarks.
  bool genericKernel = false;
  Shading shading;
  GradientOpacity gradientOpacity;
  /// The renderer's lights: for volume shading and for embedded surfaces
  /// (Grid::surface), which are lit per point (Phong) and drawn only under
  /// Composite blending.
  std::vector<Light> lights;
  /// Optional k-d tree over the global triangle IDs of these grids, or of
  /// the first of them (KdTree built from sceneTriangleBoxes; the grids
  /// after the ones it indexes are never culled): subtrees outside the
  /// restrict box or the view are skipped before the Y-buckets (3.4.2).
  const KdTree* tree = nullptr;
};

struct RenderStats
{
  std::uint64_t triangles = 0;            ///< triangle IDs of all grids
  std::uint64_t activeTriangles = 0;      ///< triangles that entered a Y-bucket
  std::uint64_t fragments = 0;            ///< pixel-face crossings
  std::uint64_t nearClippedTriangles = 0; ///< faces cut at the near plane (NearClip.h)
  std::uint64_t stateErrors =
    0; ///< inside/outside contradictions: missed crossings, or a grid overlapping itself
  std::uint64_t culledTriangles = 0; ///< skipped by the k-d tree traversal
  bool tooManyTriangles = false;     ///< over 2^32 - 1 triangle IDs: nothing rendered
  bool treeMismatch = false; ///< the tree indexes more triangles than these grids have: not used
  const char* kernel = "";   ///< the per-pixel kernel that ran (Core/src/Kernels.h)
  double transformSeconds = 0, cullSeconds = 0, bucketSeconds = 0, scanSeconds = 0;
  /// The part of bucketSeconds no thread shares (combining the per-thread
  /// counts, Figure 3.7), and each scan-line band's own seconds: what a
  /// model of more cores needs (Testing/Benchmarks).
  double bucketSerialSeconds = 0;
  std::vector<double> bandSeconds;
};

/// Premultiplied RGBA, float, row 0 at the bottom (as VTK's framebuffer).
struct Image
{
  int width = 0, height = 0;
  std::vector<float> rgba;
};

/// Renders a set of possibly intersecting grids.
/// The scene (grids) is built once per dataset; render() is per frame.
class Renderer
{
public:
  /// depthLimit: optional, width*height view depths z_e (opaque geometry):
  /// rays end there exactly, partial segments truncated. nullptr = none.
  void render(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, const double* depthLimit, Image& out,
    RenderStats& stats) const;
};

} // namespace slv
