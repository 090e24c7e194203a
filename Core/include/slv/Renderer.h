// The scan-line volume renderer (thesis 3.1): the per-frame driver.
#pragma once

#include "slv/Box.h"
#include "slv/DepthProfile.h"
#include "slv/EmptySpace.h"
#include "slv/Grid.h"
#include "slv/KdTree.h"
#include "slv/PreIntegration.h"
#include "slv/ScreenTransform.h"
#include "slv/Settings.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <cstdint>
#include <functional>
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

/// One frame's settings. Defaults and ranges are slv::settings' (Settings.h).
struct RenderSettings
{
  OverlapPolicy overlap = static_cast<OverlapPolicy>(settings::overlapPolicy.byDefault);
  PriorityRule priorityRule = static_cast<PriorityRule>(settings::priorityRule.byDefault);
  IntegrationMethod integration =
    static_cast<IntegrationMethod>(settings::integrationMethod.byDefault);
  int subdivisions = settings::subdivisions.byDefault; ///< sub-steps per interval under Subdivided
  /// The table for PreIntegrated, built from the same TransferTable; when
  /// null, render() builds one of the default size for the frame.
  const PreIntegrationTable* preIntegration = nullptr;
  /// Stop compositing a ray at this opacity.
  double earlyTerminationOpacity = settings::earlyTerminationOpacity.byDefault;
  /// Scan-line threads; 0 = all OpenMP offers (1 without OpenMP).
  int threads = settings::numberOfThreads.byDefault;
  /// The restrict box (3.1.5; vtkVolumeMapper's cropping planes): only the
  /// parts of rays inside it are composited, partial segments included.
  bool crop = false;
  Box cropBox;
  /// Clipping planes (vtkAbstractMapper::AddClippingPlane): like the box,
  /// each ray is composited only where it is on every plane's kept side.
  std::vector<Plane> clipPlanes;
  BlendMode blend = static_cast<BlendMode>(settings::blendMode.byDefault);
  /// Under AverageIntensity only scalars in [lo, hi] count (VTK's
  /// AverageIPScalarRange; the default counts all).
  double averageRange[2] = { -1e300, 1e300 };
  /// The iso-values of BlendMode::Isosurface (VTK's vtkVolumeProperty
  /// IsoSurfaceValues); with none, nothing is drawn.
  std::vector<double> isoValues;
  /// The plane of BlendMode::Slice (VTK's vtkVolumeProperty SliceFunction);
  /// a ray parallel to it, or meeting it behind the eye, draws nothing.
  Plane slicePlane{ { 0, 0, 0 }, { 0, 0, 1 } };
  /// Use the generic kernel, with run-time checks for every effect, even
  /// where a specialised one applies (Kernels.h): for tests and benchmarks.
  bool genericKernel = false;
  /// Also record each ray's depth profile (Image::profile), so that the
  /// volume between any two depths can be composited later (depth peeling
  /// with translucent geometry). It runs the generic kernel. Under the blend
  /// modes other than Composite a ray's colour is one step, at the depth
  /// where the ray meets the volume.
  bool depthProfile = false;
  /// Called on the calling thread (OpenMP thread 0) after each scan-line
  /// band it finishes, with the fraction of bands done so far, and at the
  /// end with 1 if it did not finish the last; returning true aborts the
  /// frame: the bands not started are skipped and the image comes back
  /// empty (0 x 0, RenderStats::aborted). For a progress bar and for an
  /// interaction that starts a new frame.
  std::function<bool(double)> progress;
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
  /// Optional: the faces this transfer function lets a frame leave out
  /// (EmptySpace.h, built for these grids and `tf`; the caller keeps it up
  /// to date). Applied under Composite blending without a depth profile,
  /// and only when built for exactly these grids; the image is the same
  /// bit for bit, with fewer triangles to scan. Sort-first rendering
  /// (SortFirst.h) ignores it: whether a cell is alone depends on every
  /// process's grids, and a process holds its own.
  const EmptySpace* emptySpace = nullptr;
};

/// One frame's statistics: what the renderer counted and timed, and what
/// the layers above add for the same frame (previews, parallel phases).
/// vtkScanlineVolumeMapper keeps the last one and reads it in its getters.
struct RenderStats
{
  std::uint64_t triangles = 0;            ///< triangle IDs of all grids
  std::uint64_t activeTriangles = 0;      ///< triangles that entered a Y-bucket
  std::uint64_t fragments = 0;            ///< pixel-face crossings
  std::uint64_t nearClippedTriangles = 0; ///< faces cut at the near plane (NearClip.h)
  /// Inside/outside contradictions: missed crossings, or a grid overlapping itself.
  std::uint64_t stateErrors = 0;
  std::uint64_t culledTriangles = 0; ///< skipped by the k-d tree traversal
  /// Left out as empty space (RenderSettings::emptySpace), of those the
  /// tree kept.
  std::uint64_t emptySpaceTriangles = 0;
  bool tooManyTriangles = false; ///< over 2^32 - 1 triangle IDs: nothing rendered
  bool aborted = false;          ///< RenderSettings::progress asked to stop: the image is empty
  /// The frame did not fit in memory: refused before allocating
  /// (frameBytes > allocatableBytes, MemoryBudget.h) or an allocation
  /// failed on the way; the image is empty (0 x 0).
  bool outOfMemory = false;
  std::size_t memoryNeeded = 0, memoryAvailable = 0; ///< bytes, when refused up front
  bool treeMismatch = false; ///< the tree indexes more triangles than these grids have: not used
  const char* kernel = "";   ///< the per-pixel kernel that ran (Core/src/Kernels.h)
  double transformSeconds = 0, cullSeconds = 0, bucketSeconds = 0, scanSeconds = 0;
  /// The part of bucketSeconds no thread shares (combining the per-thread
  /// counts, Figure 3.7), and each scan-line band's own seconds: what a
  /// model of more cores needs (Testing/Benchmarks).
  double bucketSerialSeconds = 0;
  std::vector<double> bandSeconds;
  /// A k-d tree preview (3.4.3): the boxes drawn and their largest error
  /// term; 0 for an exact render.
  std::uint64_t previewBoxes = 0;
  double previewError = 0;
  /// The slowest process's seconds preparing triangles (transform, culling,
  /// packing), exchanging them and scanning; in serial the frame's
  /// transform and culling, 0, and its Y-buckets and scan.
  double slowestPhaseSeconds[3] = { 0, 0, 0 };
};

/// Premultiplied RGBA, float, row 0 at the bottom (as VTK's framebuffer).
struct Image
{
  int width = 0, height = 0;
  std::vector<float> rgba;
  DepthProfile profile; ///< with RenderSettings::depthProfile; else empty
};

/// Renders a set of possibly intersecting grids.
/// The scene (grids) is built once per dataset; render() is per frame.
class Renderer
{
public:
  /// depthLimit: optional, width*height view depths z_e (opaque geometry):
  /// rays end there exactly, partial segments truncated. nullptr = none.
  /// Never throws std::bad_alloc: a frame that does not fit comes back
  /// empty with RenderStats::outOfMemory.
  void render(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, const double* depthLimit, Image& out,
    RenderStats& stats) const;

private:
  void renderFrame(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, const double* depthLimit, Image& out,
    RenderStats& stats) const;
};

} // namespace slv
