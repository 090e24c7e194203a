// Per-pixel traversal and front-to-back compositing (thesis 3.1.5, 3.1.6).
#pragma once

#include "Fragment.h"
#include "PieceBatch.h"

#include "slv/Grid.h"
#include "slv/PreIntegration.h"
#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace slv
{

/// Walks a pixel's sorted fragments, tracking per grid whether the ray is
/// inside it (no limit on the number of grids), and integrates every depth
/// interval covered by at least one grid. A grid's own field is interpolated
/// between that grid's consecutive crossings only, never across other grids'
/// faces. One instance per thread: it owns scratch state.
/// This is the generic kernel (Kernels.h): it checks every effect (overlap,
/// cell scalars, the ray interval, blend modes, integration methods,
/// shading, embedded surfaces) at run time, and renders every scene.
class Compositor
{
public:
  static constexpr bool kSorted = true;
  static constexpr bool kInterval = true;
  static constexpr bool kAttributes = true;
  static constexpr bool kPerspective = true; ///< s = q / omega (omega is 1 in parallel)

  Compositor(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings);

  /// Composite `n` fragments for the ray through (px, py) between screen
  /// depths zBegin (the restrict box's entry; -inf when none) and zEnd (its
  /// exit or opaque geometry; +inf when none). Writes premultiplied RGBA and
  /// returns the inside/outside contradictions met.
  /// `attributes.gradients`: the field's gradient at each fragment, when the
  /// frame shades (RenderSettings::shading). `attributes.colours`: the lit
  /// colour at each fragment of an embedded surface (thesis 3.1.7), which is
  /// composited where the ray crosses it, between the volume segments in
  /// front of and behind it; null when the frame draws no surfaces.
  unsigned shade(const Fragment* frags, std::size_t n, double px, double py, double zBegin,
    double zEnd, float rgba[4], const FragmentAttributes& attributes = {});
  /// The largest tolerance a ray's depth profile needed so far
  /// (simplifyProfile); 0 before any.
  double profileTolerance() const { return ProfileTolerance; }

private:
  struct GridState
  {
    std::uint32_t stamp = 0;
    std::int32_t next = -1; ///< used while linking same-grid successors
    std::int32_t prev = -1; ///< last crossing of this grid while inside
    std::int32_t slot = -1; ///< position in Covering, -1 = outside
    int depth = 0;          ///< how many times the ray is inside this grid (1 unless it folds)
    std::int32_t cell = -1; ///< the cell the ray is in (cell scalars, Priority)
    bool synced = false;    ///< state taken at the restrict box's entry
    bool ahead = false;     ///< prev is the crossing behind: value is homogeneous
  };
  /// Colour and extinction of the covered depth interval [ua, ub] (3.1.6).
  TransferTable::Entry segmentSample(const Fragment* f, double ua, double ub) const;
  /// Composites [ua, ub] into (C, A) by Settings.integration; true once the
  /// ray is opaque enough to stop.
  bool integrate(const Fragment* f, double ua, double ub, double C[3], double& A) const;
  /// integrate() with each sample's colour and opacity mapped by `tint`.
  template<class TintT>
  bool integrateWith(
    const Fragment* f, double ua, double ub, double C[3], double& A, const TintT& tint) const;
  /// The covering field at ua and ub: the mean of the covering grids' own
  /// fields (Average), or the winner's (Priority).
  void coveringEnds(const Fragment* f, double ua, double ub, double& s0, double& s1) const;
  /// Grid g's own field at ua and at ub (linear between its crossings).
  void gridEnds(
    std::uint32_t g, const Fragment* f, double ua, double ub, double& va, double& vb) const;
  /// Under Sum: extinction-weighted colour and summed extinction of the
  /// covering grids at fraction t of [ua, ub].
  TransferTable::Entry sumAt(const Fragment* f, double ua, double ub, double t) const;
  /// Shading of the interval [ua, ub] (RenderSettings::shading): emitted
  /// colour c becomes min(1, c gain + spec), constant over the interval.
  /// With gradient opacity, the opacity per unit distance u is scaled too:
  /// sigma' = -ln(1 - opacity(sigma) * factor) / u.
  struct Tint
  {
    double gain[3] = { 1, 1, 1 }, spec[3] = { 0, 0, 0 };
    double factor = 1, unit = 1;
    TransferTable::Entry operator()(const TransferTable::Entry& e) const
    {
      float sigma = e.sigma;
      if (factor != 1)
        sigma = float(-std::log1p(std::expm1(-double(e.sigma) * unit) * factor) / unit);
      return { float(std::min(1.0, e.r * gain[0] + spec[0])),
        float(std::min(1.0, e.g * gain[1] + spec[1])),
        float(std::min(1.0, e.b * gain[2] + spec[2])), sigma };
    }
  };
  Tint tintOf(const Fragment* f, double ua, double ub) const;
  /// Grid g's colour at ray distance u from its own field (Grid::colourField:
  /// linear between its crossings, or its cell's), mapped by the transfer
  /// function for ColourSource::Component; false where the grid's colour is
  /// the transfer function's of its scalars.
  bool gridColour(std::uint32_t g, double u, float rgb[3]) const;
  /// Entry e with grid g's own colour at u, where it has one.
  TransferTable::Entry coloured(std::uint32_t g, double u, TransferTable::Entry e) const;
  /// Entry e of the covering field with the covering colour at u: the
  /// winner's under Priority, the mean of the covering grids' under Average
  /// (a grid without a colour field adds e's). Untouched without colour fields.
  TransferTable::Entry coveringColoured(double u, TransferTable::Entry e) const;
  /// Pre-integration of [ua, ub] when colour fields give each piece's ends
  /// their own colour (SegmentIntegrals.h's pieces, recoloured).
  template<class TintT>
  void preIntegrateColoured(
    double ua, double s0, double s1, double L, double C[3], double& A, const TintT& tint) const;
  const Rgba* Colours = nullptr; ///< this pixel's fragment colours (FragmentAttributes)
  /// The depth profile (FragmentAttributes::profile): the exact knot at ray
  /// distance u of what is composited so far, (C, A).
  void recordKnot(double u, const double C[3], double A);
  std::vector<ProfileKnot> Raw;                ///< this ray's exact knots
  std::vector<ProfileKnot>* Profile = nullptr; ///< where they go, simplified
  double ProfileDepth0 = 0, ProfileFactor = 1; ///< view depth = depth0 + u / factor
  double ProfileTolerance = 0;
  /// The tint at u from the covering field's gradient, or grid g's (g >= 0).
  Tint tintAt(double u, std::int32_t g) const;
  /// Grid g's gradient at u, linear between its crossings.
  Vec3 gridGradient(std::uint32_t g, double u) const;
  const Vec3* Grads = nullptr; ///< this pixel's fragment gradients, or none
  Vec3 View{ 0, 0, 1 };        ///< unit vector from the samples towards the eye
  /// Composites a surface crossing of straight colour c over (C, A), front
  /// to back; true once the ray is opaque enough to stop.
  bool compositeSurface(const Rgba& c, double C[3], double& A) const;
  /// The blend modes other than Composite: accumulate [ua, ub], then write
  /// the pixel; true once the rest of the ray can change nothing (the slice
  /// sampled, the isosurfaces opaque enough).
  bool accumulate(const Fragment* f, double ua, double ub);
  void finishBlend(float rgba[4]) const;
  struct BlendState
  {
    bool any = false;
    double extremum = 0;
    double sum = 0, length = 0;
    double C[3] = { 0, 0, 0 }, A = 0; ///< Isosurface: premultiplied, front to back
    bool ownColour = false;           ///< the extremum's grid has a colour field ...
    float colour[3] = { 0, 0, 0 };    ///< ... which gives it this colour
  };
  /// Appends the iso-surface crossings of a field linear over the current
  /// interval, va at its front and vb at its back (grid g's when g >= 0).
  void gatherIsoCrossings(double va, double vb, std::int32_t g);
  /// Composites the gathered crossings of [ua, ub] in depth order, shaded,
  /// when shading is on, by their grid's gradient there.
  void compositeIsoCrossings(double ua, double ub);
  struct IsoCrossing
  {
    double t, value; ///< fraction of the interval, iso-value
    std::int32_t grid;
  };
  std::vector<IsoCrossing> Crossings; ///< reused
  /// Under BlendMode::Slice: the ray distance from the crossing at screen
  /// depth zFirst to the slice plane, or -1 where the ray does not meet it
  /// in front of that crossing's far side.
  double sliceDistance(double px, double py, double zFirst, double factor) const;
  double SliceU = -1; ///< this pixel's sliceDistance
  BlendState Blend;
  /// Under OverlapPolicy::Priority, does grid g win over grid h here?
  bool outranks(std::uint32_t g, std::uint32_t h) const;
  /// The covering grid that wins under Priority (Covering non-empty).
  std::int32_t priorityWinner() const;
  double gridValue(std::uint32_t g, const Fragment* f, double ua, double ub) const;

  const std::vector<const Grid*>& Grids;
  const ScreenTransform& Xf;
  const TransferTable& Tf;
  RenderSettings Settings;

  std::uint32_t Stamp = 0;
  std::vector<GridState> State;
  std::vector<std::uint32_t> Covering;
  std::vector<std::int32_t> Next; ///< next crossing of the same grid, -1 = none
  std::vector<double> U;          ///< world distance of each crossing from the first
  const PreIntegrationTable* Pre; ///< for IntegrationMethod::PreIntegrated
  IntegrationMethod Method;       ///< after its fallbacks (resolvedIntegration)
  bool ShadeOn = false, GradientOpacityOn = false; ///< the settings can change the image
  bool ColourFieldsOn = false;                     ///< some grid has Grid::colourField
  std::vector<unsigned char> IsSurface;            ///< per grid: Grid::surface set
  PieceBatch Batch;                                ///< untinted pre-integration (shade())
  struct
  {
    double s = std::numeric_limits<double>::quiet_NaN();
    TransferTable::Entry e{};
  } Memo; ///< the last table lookup of shade()'s batching path
};

} // namespace slv
