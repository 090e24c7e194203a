#include "Compositor.h"

#include "Kernels.h"
#include "Phong.h"
#include "SegmentIntegrals.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{

Compositor::Compositor(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& settings)
  : Grids(grids)
  , Xf(xf)
  , Tf(tf)
  , Settings(settings)
  , State(grids.size())
  , Pre(settings.preIntegration)
  , Method(resolvedIntegration(settings))
  , ShadeOn(Effects::shadingActive(settings))
  , GradientOpacityOn(Effects::gradientOpacityActive(settings))
{
  for (const Grid* g : grids)
  {
    IsSurface.push_back(g->surface ? 1 : 0);
    ColourFieldsOn = ColourFieldsOn || g->hasColourField();
  }
}

double Compositor::gridValue(std::uint32_t g, const Fragment* f, double ua, double ub) const
{
  // Homogeneous integration takes the mean of the segment's two ends (3.1.6).
  double va, vb;
  gridEnds(g, f, ua, ub, va, vb);
  return 0.5 * (va + vb);
}

void Compositor::gridEnds(
  std::uint32_t g, const Fragment* f, double ua, double ub, double& va, double& vb) const
{
  const std::int32_t p = State[g].prev;
  const Grid& grid = *Grids[g];
  if (grid.cellScalars)
  {
    va = vb = grid.scalars[State[g].cell];
    return;
  }
  const std::int32_t nx = State[g].ahead ? -1 : Next[p];
  if (nx < 0)
  {
    va = vb = f[p].s;
    return;
  }
  const double u0 = U[p], u1 = U[nx];
  const double s0 = f[p].s, s1 = f[nx].s;
  if (!(u1 > u0))
  {
    va = vb = 0.5 * (s0 + s1);
    return;
  }
  // A segment that spans the whole crossing interval takes the crossings'
  // values as they are: the specialised kernels (Kernels.h) do, and the
  // image must not depend on which kernel ran.
  va = ua == u0 ? s0 : s0 + (s1 - s0) * (ua - u0) / (u1 - u0);
  vb = ub == u1 ? s1 : s0 + (s1 - s0) * (ub - u0) / (u1 - u0);
}

namespace
{
/// Separate media (OverlapPolicy::Sum): extinctions add, emission is
/// extinction-weighted; entryOf(g) is grid g's colour and extinction at the
/// sample.
template<typename EntryOf>
TransferTable::Entry mixMedia(const std::vector<std::uint32_t>& covering, EntryOf entryOf)
{
  if (covering.size() == 1)
    return entryOf(covering[0]); // one medium: as without overlap
  double r = 0, gg = 0, b = 0, sigma = 0;
  for (std::uint32_t g : covering)
  {
    const TransferTable::Entry e = entryOf(g);
    r += double(e.sigma) * e.r;
    gg += double(e.sigma) * e.g;
    b += double(e.sigma) * e.b;
    sigma += e.sigma;
  }
  if (!(sigma > 0))
    return { 0, 0, 0, 0 };
  return { float(r / sigma), float(gg / sigma), float(b / sigma), float(sigma) };
}
} // namespace

TransferTable::Entry Compositor::sumAt(const Fragment* f, double ua, double ub, double t) const
{
  return mixMedia(Covering,
    [&](std::uint32_t g)
    {
      double va, vb;
      gridEnds(g, f, ua, ub, va, vb);
      return coloured(g, ua + (ub - ua) * t, Tf.lookup(va + (vb - va) * t));
    });
}

bool Compositor::integrate(const Fragment* f, double ua, double ub, double C[3], double& A) const
{
  // With gradients (shading, gradient opacity) every sample is tinted by the
  // interval's normal; without, the same arithmetic untouched (NoTint).
  if (Grads)
    return integrateWith(f, ua, ub, C, A, tintOf(f, ua, ub));
  return integrateWith(f, ua, ub, C, A, NoTint{});
}

template<class TintT>
bool Compositor::integrateWith(
  const Fragment* f, double ua, double ub, double C[3], double& A, const TintT& tint) const
{
  const double L = ub - ua;
  const IntegrationMethod method = Method;
  if (method == IntegrationMethod::Homogeneous)
  {
    compositeHomogeneous(tint(segmentSample(f, ua, ub)), L, C, A);
    return A >= Settings.earlyTerminationOpacity;
  }

  // The covering field at both ends (Average: the mean, Priority: the winner).
  double s0 = 0, s1 = 0;
  coveringEnds(f, ua, ub, s0, s1);
  if (method == IntegrationMethod::Subdivided)
  {
    const int n = std::max(1, Settings.subdivisions);
    for (int k = 0; k < n; ++k)
    {
      const double t = (k + 0.5) / n;
      compositeHomogeneous(tint(Settings.overlap == OverlapPolicy::Sum
                                  ? sumAt(f, ua, ub, t)
                                  : coveringColoured(ua + L * t, Tf.lookup(s0 + (s1 - s0) * t))),
        L / n, C, A);
    }
    return A >= Settings.earlyTerminationOpacity;
  }
  if (ColourFieldsOn)
    preIntegrateColoured(ua, s0, s1, L, C, A, tint);
  else
    compositePreIntegrated(Tf, *Pre, s0, s1, L, C, A, tint);
  return A >= Settings.earlyTerminationOpacity;
}

template<class TintT>
void Compositor::preIntegrateColoured(
  double ua, double s0, double s1, double L, double C[3], double& A, const TintT& tint) const
{
  // The pieces follow the opacity's breakpoints; each end takes the colour
  // field's value there. A direct colour is linear along the interval, so
  // it is linear on every piece too, as the piece formula assumes.
  // The covering grids do not change over the interval: under Priority the
  // winner is found once.
  const std::int32_t winner = Settings.overlap == OverlapPolicy::Priority ? priorityWinner() : -1;
  const auto recolour = [&](double u, const TransferTable::Entry& e)
  { return winner >= 0 ? coloured(std::uint32_t(winner), u, e) : coveringColoured(u, e); };
  double at = ua;
  forEachPiece(*Pre, s0, Tf.lookup(s0), s1, Tf.lookup(s1), L,
    [&](const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D)
    {
      const TransferTable::Entry cf = recolour(at, ef);
      at += D;
      compositePiece(tint(cf), tint(recolour(at, eb)), D, *Pre, C, A);
    });
}

bool Compositor::gridColour(std::uint32_t g, double u, float rgb[3]) const
{
  const Grid& grid = *Grids[g];
  if (!grid.hasColourField())
    return false;
  Vec3 c{ 0, 0, 0 };
  if (grid.cellScalars)
  {
    const std::size_t cell = static_cast<std::size_t>(State[g].cell);
    if (cell < grid.colourField.size())
      c = grid.colourField[cell];
  }
  else if (Colours)
  {
    // Linear between the grid's crossings, as its scalar (gridEnds).
    const std::int32_t p = State[g].prev;
    const std::int32_t nx = State[g].ahead ? -1 : Next[p];
    const Rgba& a = Colours[p];
    c = { a.r, a.g, a.b };
    if (nx >= 0 && U[nx] > U[p])
    {
      const Rgba& b = Colours[nx];
      const double t = (u - U[p]) / (U[nx] - U[p]);
      c = c + t * Vec3{ b.r - a.r, b.g - a.g, b.b - a.b };
    }
  }
  if (grid.colourSource == ColourSource::Component)
  {
    const TransferTable::Entry e = Tf.lookup(c.x);
    rgb[0] = e.r;
    rgb[1] = e.g;
    rgb[2] = e.b;
    return true;
  }
  // Direct colours are clamped to [0, 1] as VTK clamps them; NaN is 0.
  const auto unit = [](double v) { return float(v > 0 ? std::min(v, 1.0) : 0.0); };
  rgb[0] = unit(c.x);
  rgb[1] = unit(c.y);
  rgb[2] = unit(c.z);
  return true;
}

TransferTable::Entry Compositor::coloured(std::uint32_t g, double u, TransferTable::Entry e) const
{
  float rgb[3];
  if (ColourFieldsOn && gridColour(g, u, rgb))
    e = { rgb[0], rgb[1], rgb[2], e.sigma };
  return e;
}

TransferTable::Entry Compositor::coveringColoured(double u, TransferTable::Entry e) const
{
  if (!ColourFieldsOn || Covering.empty())
    return e;
  if (Settings.overlap == OverlapPolicy::Priority)
    return coloured(std::uint32_t(priorityWinner()), u, e);
  if (Covering.size() == 1)
    return coloured(Covering[0], u, e);
  double sum[3] = { 0, 0, 0 };
  for (std::uint32_t g : Covering)
  {
    const TransferTable::Entry c = coloured(g, u, e);
    sum[0] += c.r;
    sum[1] += c.g;
    sum[2] += c.b;
  }
  const double n = double(Covering.size());
  return { float(sum[0] / n), float(sum[1] / n), float(sum[2] / n), e.sigma };
}

std::int32_t Compositor::priorityWinner() const
{
  std::uint32_t best = Covering[0];
  for (std::uint32_t g : Covering)
    if (outranks(g, best))
      best = g;
  return std::int32_t(best);
}

Vec3 Compositor::gridGradient(std::uint32_t g, double u) const
{
  const std::int32_t p = State[g].prev;
  const std::int32_t nx = State[g].ahead ? -1 : Next[p];
  if (nx < 0 || !(U[nx] > U[p]))
    return Grads[p];
  const double t = (u - U[p]) / (U[nx] - U[p]);
  return Grads[p] + t * (Grads[nx] - Grads[p]);
}

Compositor::Tint Compositor::tintOf(const Fragment*, double ua, double ub) const
{
  return tintAt(0.5 * (ua + ub), -1);
}

Compositor::Tint Compositor::tintAt(double um, std::int32_t grid) const
{
  Tint tint;
  Vec3 g{ 0, 0, 0 };
  if (grid >= 0)
    g = gridGradient(std::uint32_t(grid), um);
  else if (Settings.overlap == OverlapPolicy::Priority)
  {
    std::uint32_t best = Covering[0];
    for (std::uint32_t h : Covering)
      if (outranks(h, best))
        best = h;
    g = gridGradient(best, um);
  }
  else
    for (std::uint32_t h : Covering)
      g = g + gridGradient(h, um);
  const double len = std::sqrt(dot(g, g));
  if (GradientOpacityOn && std::isfinite(len))
  {
    tint.factor = std::clamp(Settings.gradientOpacity.at(len), 0.0, 1.0);
    tint.unit = Tf.unitDistance;
  }
  if (!ShadeOn || !(len > 0) || !std::isfinite(len))
    return tint; // no normal: the colour stays as it is
  Vec3 n = (1.0 / len) * g;
  if (dot(n, View) < 0)
    n = -1.0 * n; // two-sided: the side facing the eye
  const Shading& sh = Settings.shading;
  double diffuse[3], specular[3];
  phongSums(n, View, Settings.lights, sh.specularPower, diffuse, specular);
  for (int k = 0; k < 3; ++k)
  {
    tint.gain[k] = sh.ambient + sh.diffuse * diffuse[k];
    tint.spec[k] = sh.specular * specular[k];
  }
  return tint;
}

void Compositor::coveringEnds(const Fragment* f, double ua, double ub, double& s0, double& s1) const
{
  s0 = s1 = 0;
  if (Settings.overlap == OverlapPolicy::Priority)
  {
    std::uint32_t best = Covering[0];
    for (std::uint32_t g : Covering)
      if (outranks(g, best))
        best = g;
    gridEnds(best, f, ua, ub, s0, s1);
    return;
  }
  // Average (and Sum, whose callers use each grid's ends instead).
  for (std::uint32_t g : Covering)
  {
    double va, vb;
    gridEnds(g, f, ua, ub, va, vb);
    s0 += va;
    s1 += vb;
  }
  if (Covering.size() > 1) // x / 1 is x: no division for the common case
  {
    s0 /= Covering.size();
    s1 /= Covering.size();
  }
}

bool Compositor::outranks(std::uint32_t g, std::uint32_t h) const
{
  if (Settings.priorityRule == PriorityRule::BlockOrder)
    return g < h;
  const float sg = Grids[g]->cellSize[State[g].cell];
  const float sh = Grids[h]->cellSize[State[h].cell];
  return sg < sh || (sg == sh && g < h);
}

TransferTable::Entry Compositor::segmentSample(const Fragment* f, double ua, double ub) const
{
  switch (Settings.overlap)
  {
    case OverlapPolicy::Average:
    {
      double sum = 0;
      for (std::uint32_t g : Covering)
        sum += gridValue(g, f, ua, ub);
      return coveringColoured(0.5 * (ua + ub), Tf.lookup(sum / Covering.size()));
    }
    case OverlapPolicy::Priority:
    {
      std::uint32_t best = Covering[0];
      for (std::uint32_t g : Covering)
        if (outranks(g, best))
          best = g;
      return coloured(best, 0.5 * (ua + ub), Tf.lookup(gridValue(best, f, ua, ub)));
    }
    case OverlapPolicy::Sum:
    default:
    {
      return mixMedia(Covering, [&](std::uint32_t g)
        { return coloured(g, 0.5 * (ua + ub), Tf.lookup(gridValue(g, f, ua, ub))); });
    }
  }
}

unsigned Compositor::shade(const Fragment* f, std::size_t n, double px, double py, double zBegin,
  double zEnd, float rgba[4], const FragmentAttributes& attributes)
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
  if (n == 0)
    return 0;
  const bool compositing = Settings.blend == BlendMode::Composite;
  const bool shadedSurfaces =
    (Settings.blend == BlendMode::Isosurface || Settings.blend == BlendMode::Slice) && ShadeOn;
  Grads = compositing || shadedSurfaces ? attributes.gradients : nullptr;
  const Rgba* colours = compositing ? attributes.colours : nullptr; // surfaces
  Colours = attributes.colours;
  if (Grads)
  {
    Vec3 o, d;
    Xf.pixelRay(px, py, o, d);
    View = (-1.0 / std::sqrt(dot(d, d))) * d;
  }
  if (++Stamp == 0) // wrapped: invalidate every stamp once
  {
    for (GridState& s : State)
      s.stamp = 0;
    Stamp = 1;
  }
  Next.resize(n);
  U.resize(n);
  // Distances from the first crossing with the stable form of eqs. 3.4-3.5.
  const double factor = Xf.rayFactor(px, py);
  for (std::size_t k = 0; k < n; ++k)
    U[k] = factor * Xf.viewDistance(f[0].z, f[k].z);
  ProfileDepth0 = Xf.viewDepthOfScreenDepth(f[0].z);
  ProfileFactor = factor;
  if (Settings.blend == BlendMode::Slice)
    SliceU = sliceDistance(px, py, f[0].z, factor);
  const double inf = std::numeric_limits<double>::infinity();
  double uLimit = inf;
  if (zEnd < inf)
    uLimit = zEnd <= f[0].z ? 0.0 : factor * Xf.viewDistance(f[0].z, zEnd);
  // The restrict box's entry (3.1.5): crossings in front of it only tell
  // which grids and cells the ray is in when it gets there.
  std::size_t kb = 0;
  double uBegin = 0;
  if (zBegin > f[0].z)
  {
    while (kb < n && f[kb].z < zBegin)
      ++kb;
    if (kb == n)
      return 0;
    uBegin = factor * Xf.viewDistance(f[0].z, zBegin);
  }

  // Link each crossing to the next crossing of the same grid (back to front).
  for (std::size_t k = n; k-- > 0;)
  {
    GridState& s = State[f[k].grid];
    if (s.stamp != Stamp)
      s = GridState{ Stamp };
    Next[k] = s.next;
    s.next = static_cast<std::int32_t>(k);
  }

  unsigned errors = 0;
  Covering.clear();
  double C[3] = { 0, 0, 0 }, A = 0;
  // Untinted pre-integration goes through the batch (PieceBatch.h), as in
  // the minimal kernel; a flush that stops the ray sets `errors` to its
  // interval's count.
  Profile = attributes.profile;
  Raw.clear();
  const bool batching = Method == IntegrationMethod::PreIntegrated && !Grads && !ColourFieldsOn &&
                        Settings.blend == BlendMode::Composite && !Profile;
  const double early = Settings.earlyTerminationOpacity;
  // Where one grid covers consecutive intervals, an interval's back value is
  // the next one's front: the last lookup is kept (same scalar, same entry).
  const auto lookup = [&](double v)
  {
    if (!(v == Memo.s))
    {
      Memo.s = v;
      Memo.e = Tf.lookup(v);
    }
    return Memo.e;
  };
  // Composites [ua, ub] of the grids in Covering (3.1.6); true once the ray
  // is opaque enough to stop.
  const auto composite = [&](double ua, double ub)
  {
    if (Covering.empty() || !(ub - ua > 0))
      return false;
    if (Settings.blend != BlendMode::Composite)
    {
      if (Profile && Raw.empty())
        recordKnot(ua, C, A); // where the step of the blend's colour will be
      return accumulate(f, ua, ub);
    }
    if (Profile)
    {
      if (Raw.empty())
        recordKnot(ua, C, A);
      const bool stop = integrate(f, ua, ub, C, A);
      recordKnot(ub, C, A);
      return stop;
    }
    if (!batching)
      return integrate(f, ua, ub, C, A);
    double s0 = 0, s1 = 0;
    coveringEnds(f, ua, ub, s0, s1);
    const TransferTable::Entry e0 = lookup(s0);
    const TransferTable::Entry e1 = lookup(s1);
    return Batch.addInterval(*Pre, s0, e0, s1, e1, ub - ua, early, C, A, errors);
  };
  Blend = BlendState{};
  const auto enter = [&](std::uint32_t g)
  {
    State[g].slot = static_cast<std::int32_t>(Covering.size());
    Covering.push_back(g);
  };

  bool done = false;
  if (kb > 0)
  {
    // The grids covering the box entry are those the next crossing says the
    // ray came from (faces outside the box may have been culled by the k-d
    // tree; those of cells the box cuts never are, see SceneBoxes). A grid's field there is
    // interpolated from its last crossing in front when that crossing entered the same cell, else
    // taken as homogeneous from the crossing behind (the thesis' fallback).
    for (std::size_t k = 0; k < kb; ++k)
      State[f[k].grid].prev = static_cast<std::int32_t>(k);
    for (std::size_t k = kb; k < n; ++k)
    {
      GridState& s = State[f[k].grid];
      if (s.synced)
        continue;
      s.synced = true;
      if (f[k].cellBefore < 0)
        continue;
      const bool consistent = s.prev >= 0 && f[s.prev].cellAfter == f[k].cellBefore;
      // Behind the box a grid's entry face may have been culled: a crossing
      // there counts only if the cell it leaves is the one entered in front.
      if (f[k].z > zEnd && !consistent)
        continue;
      s.depth = 1;
      s.cell = f[k].cellBefore;
      if (!consistent)
      {
        s.prev = static_cast<std::int32_t>(k);
        s.ahead = true;
      }
      enter(f[k].grid);
    }
    if (U[kb] > uBegin && uBegin < uLimit)
      done = composite(uBegin, std::min(U[kb], uLimit));
  }

  for (std::size_t k = kb; k < n && !done; ++k)
  {
    const std::uint32_t g = f[k].grid;
    if (IsSurface[g])
    {
      // An embedded surface (3.1.7) changes no grid's state: it composites
      // its colour between the segments in front and behind, in depth
      // order; an opaque one ends the ray. Outside the ray interval it is
      // clipped like the volume.
      if (colours && U[k] >= uBegin && U[k] < uLimit)
      {
        // The volume in front first: the batch may hold some of it.
        done = batching && Batch.flush(*Pre, early, C, A, errors);
        if (Profile)
          recordKnot(U[k], C, A);
        if (!done)
          done = compositeSurface(colours[k], C, A);
        if (Profile)
          recordKnot(U[k], C, A);
      }
      if (done)
        break;
    }
    else
    {
      // 3.1.5 with a nesting count instead of the in_out bit: a grid that
      // folds onto itself (a crushed shell) is entered twice before it is left.
      GridState& s = State[g];
      const bool wasInside = s.depth > 0;
      const bool before = f[k].cellBefore >= 0, after = f[k].cellAfter >= 0;
      // A missed crossing or a self-overlap; trust the face. Not counted
      // at or beyond the ray's end, which composites nothing: there the
      // box entry may not know the grid (its entry was culled, or the
      // faces in between were empty space, EmptySpace.h).
      if (before != wasInside && U[k] < uLimit)
        ++errors;
      if (after && !before)
        ++s.depth;
      else if (!after && before)
        s.depth = std::max(0, s.depth - 1);
      else if (after && !wasInside)
        s.depth = 1;
      const bool isInside = s.depth > 0;
      if (isInside && !wasInside)
        enter(g);
      else if (!isInside && wasInside)
      {
        const std::uint32_t moved = Covering.back();
        Covering[s.slot] = moved;
        State[moved].slot = s.slot;
        Covering.pop_back();
        s.slot = -1;
      }
      s.prev = static_cast<std::int32_t>(k);
      s.ahead = false;
      if (after)
        s.cell = f[k].cellAfter; // an exit inside a fold keeps the cell entered before
    }

    if (k + 1 == n || U[k] >= uLimit)
      break;
    done = composite(std::max(U[k], uBegin), std::min(U[k + 1], uLimit));
  }
  if (Settings.blend != BlendMode::Composite)
  {
    finishBlend(rgba);
    if (Profile && !Raw.empty())
    {
      // One step at the ray's first interval: the blend's colour as if the
      // volume were a surface there.
      const double c[3] = { rgba[0], rgba[1], rgba[2] };
      recordKnot(0, c, rgba[3]);
      Raw.back().depth = Raw[0].depth;
    }
  }
  else
  {
    if (batching && !done)
      Batch.flush(*Pre, early, C, A, errors);
    rgba[0] = float(C[0]);
    rgba[1] = float(C[1]);
    rgba[2] = float(C[2]);
    rgba[3] = float(A);
  }
  if (Profile && !Raw.empty())
  {
    // Where nothing is composited yet the mean colour is undefined: take
    // that of the volume behind, so that interpolating towards it is exact.
    for (std::size_t k = Raw.size() - 1; k-- > 0;)
      if (Raw[k].tau == 0)
      {
        Raw[k].r = Raw[k + 1].r;
        Raw[k].g = Raw[k + 1].g;
        Raw[k].b = Raw[k + 1].b;
      }
    ProfileTolerance = std::max(ProfileTolerance,
      simplifyProfile(Raw.data(), Raw.size(), kProfileTolerance, kMaxProfileKnots, *Profile));
  }
  return errors;
}

void Compositor::recordKnot(double u, const double C[3], double A)
{
  ProfileKnot k;
  k.depth = float(ProfileDepth0 + u / ProfileFactor);
  const double a = std::clamp(A, 0.0, 1.0);
  k.tau = float(std::min(double(kMaxProfileTau), -std::log1p(-a)));
  if (a > 0)
  {
    k.r = float(std::clamp(C[0] / a, 0.0, 1.0));
    k.g = float(std::clamp(C[1] / a, 0.0, 1.0));
    k.b = float(std::clamp(C[2] / a, 0.0, 1.0));
  }
  Raw.push_back(k);
}

bool Compositor::compositeSurface(const Rgba& c, double C[3], double& A) const
{
  // Interpolation keeps the vertices' [0, 1], up to rounding; NaN is 0.
  const auto unit = [](double v) { return v > 0 ? std::min(v, 1.0) : 0.0; };
  const double w = (1 - A) * unit(c.a);
  C[0] += w * unit(c.r);
  C[1] += w * unit(c.g);
  C[2] += w * unit(c.b);
  A += w;
  return A >= Settings.earlyTerminationOpacity;
}

bool Compositor::accumulate(const Fragment* f, double ua, double ub)
{
  const BlendMode mode = Settings.blend;
  if (mode == BlendMode::Isosurface)
  {
    // Under Sum every grid is a separate medium with surfaces of its own,
    // all sorted by depth together; otherwise the covering field's.
    Crossings.clear();
    if (Settings.overlap == OverlapPolicy::Sum)
      for (std::uint32_t g : Covering)
      {
        double va, vb;
        gridEnds(g, f, ua, ub, va, vb);
        gatherIsoCrossings(va, vb, std::int32_t(g));
      }
    else
    {
      double s0 = 0, s1 = 0;
      coveringEnds(f, ua, ub, s0, s1);
      gatherIsoCrossings(s0, s1, -1);
    }
    compositeIsoCrossings(ua, ub);
    return Blend.A >= Settings.earlyTerminationOpacity;
  }
  if (mode == BlendMode::Slice)
  {
    // One sample, where the ray meets the plane; a plane on the face between
    // two intervals is sampled by the front one.
    if (!(ua <= SliceU && SliceU <= ub))
      return false;
    TransferTable::Entry e;
    if (Settings.overlap == OverlapPolicy::Sum)
      e = sumAt(f, ua, ub, (SliceU - ua) / (ub - ua)); // composite() passes ub > ua only
    else
    {
      double s0 = 0, s1 = 0;
      coveringEnds(f, SliceU, SliceU, s0, s1);
      e = coveringColoured(SliceU, Tf.lookup(s0));
    }
    const double a = opacityOf(Tf, e);
    const TransferTable::Entry lit = Grads ? tintAt(SliceU, -1)(e) : e;
    Blend.C[0] = a * lit.r;
    Blend.C[1] = a * lit.g;
    Blend.C[2] = a * lit.b;
    Blend.A = a;
    return true; // the one sample: the rest of the ray adds nothing
  }
  if (mode == BlendMode::MaximumIntensity || mode == BlendMode::MinimumIntensity)
  {
    // Each covering grid's field is linear over [ua, ub]: its extremum is at an end.
    const bool max = mode == BlendMode::MaximumIntensity;
    for (std::uint32_t g : Covering)
    {
      double va, vb;
      gridEnds(g, f, ua, ub, va, vb);
      for (double v : { va, vb })
        if (!Blend.any || (max ? v > Blend.extremum : v < Blend.extremum))
        {
          Blend.extremum = v;
          Blend.any = true;
          // A colour field colours the extremum where it lies.
          Blend.ownColour = ColourFieldsOn && gridColour(g, v == va ? ua : ub, Blend.colour);
        }
    }
    return false;
  }
  // Additive and AverageIntensity: the integral of s * opacity(s) over the
  // interval, by the midpoint rule on `subdivisions` steps; Sum adds the
  // grids' terms, the other policies take the covering field.
  const int n = std::max(1, Settings.subdivisions);
  const double dl = (ub - ua) / n;
  const bool average = mode == BlendMode::AverageIntensity;
  const auto inRange = [&](double v)
  { return !average || (Settings.averageRange[0] <= v && v <= Settings.averageRange[1]); };
  const auto term = [&](double v) { return inRange(v) ? v * opacityOf(Tf, Tf.lookup(v)) : 0.0; };
  double s0 = 0, s1 = 0;
  if (Settings.overlap != OverlapPolicy::Sum)
    coveringEnds(f, ua, ub, s0, s1);
  for (int k = 0; k < n; ++k)
  {
    const double t = (k + 0.5) / n;
    double value = 0;
    bool counted = false;
    if (Settings.overlap == OverlapPolicy::Sum)
      for (std::uint32_t g : Covering)
      {
        double va, vb;
        gridEnds(g, f, ua, ub, va, vb);
        const double v = va + (vb - va) * t;
        value += term(v);
        counted = counted || inRange(v);
      }
    else
    {
      const double v = s0 + (s1 - s0) * t;
      value = term(v);
      counted = inRange(v);
    }
    Blend.sum += value * dl;
    if (counted)
      Blend.length += dl;
  }
  return false;
}

double Compositor::sliceDistance(double px, double py, double zFirst, double factor) const
{
  // The view depth t where o + t d meets the plane, as RayInterval cuts rays
  // at clipping planes; then the ray distance from the first crossing.
  Vec3 o, d;
  Xf.pixelRay(px, py, o, d);
  const Plane& p = Settings.slicePlane;
  const double dn = dot(d, p.normal);
  const double none = -1;
  if (dn == 0 || !std::isfinite(dn))
    return none;
  const double t = -dot(o - p.origin, p.normal) / dn;
  if (!(t > Xf.nearLimit()) || !std::isfinite(t))
    return none;
  const double z = Xf.screenDepthOfViewDepth(t);
  return z < zFirst ? none : factor * Xf.viewDistance(zFirst, z);
}

void Compositor::gatherIsoCrossings(double va, double vb, std::int32_t g)
{
  // Half-open at the front: where consecutive intervals meet, a value equal
  // to the shared end is crossed once, by the interval in front. A constant
  // field equal to an iso-value crosses nothing (no surface has a side).
  if (!(va != vb))
    return;
  for (double v : Settings.isoValues)
    if ((va < v && v <= vb) || (va > v && v >= vb))
      Crossings.push_back({ (v - va) / (vb - va), v, g });
}

void Compositor::compositeIsoCrossings(double ua, double ub)
{
  std::sort(Crossings.begin(), Crossings.end(),
    [](const IsoCrossing& a, const IsoCrossing& b)
    { return a.t != b.t ? a.t < b.t : a.grid < b.grid; });
  for (const IsoCrossing& c : Crossings)
  {
    if (Blend.A >= Settings.earlyTerminationOpacity)
      return;
    const double u = ua + c.t * (ub - ua);
    const TransferTable::Entry e = c.grid >= 0
                                     ? coloured(std::uint32_t(c.grid), u, Tf.lookup(c.value))
                                     : coveringColoured(u, Tf.lookup(c.value));
    const double w = (1 - Blend.A) * opacityOf(Tf, e);
    // Shading changes the colour only: a surface's opacity is its value's.
    const TransferTable::Entry lit = Grads ? tintAt(u, c.grid)(e) : e;
    Blend.C[0] += w * lit.r;
    Blend.C[1] += w * lit.g;
    Blend.C[2] += w * lit.b;
    Blend.A += w;
  }
}

void Compositor::finishBlend(float rgba[4]) const
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
  if (Settings.blend == BlendMode::Isosurface || Settings.blend == BlendMode::Slice)
  {
    for (int c = 0; c < 3; ++c)
      rgba[c] = float(Blend.C[c]);
    rgba[3] = float(Blend.A);
    return;
  }
  if (Settings.blend == BlendMode::MaximumIntensity ||
      Settings.blend == BlendMode::MinimumIntensity)
  {
    if (!Blend.any)
      return;
    TransferTable::Entry e = Tf.lookup(Blend.extremum);
    if (Blend.ownColour)
      e = { Blend.colour[0], Blend.colour[1], Blend.colour[2], e.sigma };
    const double a = opacityOf(Tf, e);
    rgba[0] = float(e.r * a);
    rgba[1] = float(e.g * a);
    rgba[2] = float(e.b * a);
    rgba[3] = float(a);
    return;
  }
  // Grey, as VTK has these two modes: the value is derived, not a scalar the
  // colour function could map.
  double v = Settings.blend == BlendMode::Additive
               ? Blend.sum / Tf.unitDistance
               : (Blend.length > 0 ? Blend.sum / Blend.length : 0.0);
  // Scalars near the double range can sum to inf - inf: NaN is no grey.
  v = std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0);
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = float(v);
}

} // namespace slv
