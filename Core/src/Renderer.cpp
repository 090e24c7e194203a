#include "slv/Renderer.h"

#include "slv/MemoryBudget.h"

#include "ActiveTriangleList.h"
#include "Compositor.h"
#include "ExtremumKernel.h"
#include "FrameData.h"
#include "FramePipeline.h"
#include "Kernels.h"
#include "MinimalKernel.h"
#include "NearClip.h"
#include "RayInterval.h"
#include "SpanList.h"
#include "SurfaceLighting.h"
#include "ThreadFailure.h"
#include "YBuckets.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace slv
{
namespace
{
using Clock = std::chrono::steady_clock;
template<class T>
struct Tag
{
  using type = T;
};
double seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/// Everything one scan-line worker owns. Kept per thread so that the
/// OpenMP scan-line queue (3.2) needs no locks around it.
template<class Kernel>
struct ScanState
{
  ActiveTriangleList activeY;
  std::vector<Span> spans;
  XBuckets xBuckets;
  SpanList activeX;
  std::vector<SpanGradient> spanGradients; ///< shading only
  std::vector<Vec3> gradients;             ///< per fragment, shading only
  std::vector<SpanColour> spanColours;     ///< surfaces only
  std::vector<Rgba> colours;               ///< per fragment, surfaces only
  Kernel kernel;
  std::uint64_t fragmentCount = 0;
  std::uint64_t stateErrors = 0;

  ScanState(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings)
    : kernel(grids, xf, tf, settings)
  {
  }
};

void transformVertices(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  [[maybe_unused]] int threads, bool gradients, bool colours,
  const std::vector<Light>* surfaceLights, FrameData& frame)
{
  frame.grids = grids;
  frame.vertexOffset.assign(grids.size() + 1, 0);
  frame.triangleOffset.assign(grids.size() + 1, 0);
  for (std::size_t g = 0; g < grids.size(); ++g)
  {
    frame.vertexOffset[g + 1] = frame.vertexOffset[g] + grids[g]->points.size();
    frame.triangleOffset[g + 1] = frame.triangleOffset[g] + grids[g]->faces->size();
  }
  const std::size_t nv = frame.vertexOffset.back();
  frame.vertices = nv;
  frame.screen.reset(new ScreenVertex[nv]);
  frame.q.reset(new double[nv]);
  frame.projected.reset(new unsigned char[nv]);
  if (gradients)
    frame.gq.reset(new Vec3[nv]);
  if (colours)
  {
    frame.lit.reset(new Rgba[nv]);
    frame.cq.reset(new Rgba[nv]);
  }
  // One loop over all grids' vertices, so that many small grids still split
  // evenly over the threads.
  const std::int64_t count = static_cast<std::int64_t>(nv);
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
  for (std::int64_t v = 0; v < count; ++v)
  {
    const std::size_t g = std::upper_bound(frame.vertexOffset.begin(), frame.vertexOffset.end(),
                            static_cast<std::size_t>(v)) -
                          frame.vertexOffset.begin() - 1;
    const Grid& grid = *grids[g];
    const std::size_t local = static_cast<std::size_t>(v) - frame.vertexOffset[g];
    ScreenVertex& sv = frame.screen[v];
    frame.projected[v] = xf.project(grid.points[local], sv) ? 1 : 0;
    // s * omega(z) is affine on screen, so scalars stay perspective-correct.
    frame.q[v] = grid.cellScalars ? 0.0 : grid.scalars[local] * xf.omega(sv.z);
    if (gradients)
      frame.gq[v] = grid.gradients.size() == grid.points.size()
                      ? xf.omega(sv.z) * grid.gradients[local]
                      : Vec3{ 0, 0, 0 };
    if (colours)
    {
      // Surfaces are lit once per point and frame (the view vector moves
      // with the camera), then interpolated like the scalars (3.1.7); a
      // volume's own colour field is interpolated as it is.
      Rgba c{};
      if (grid.surface && surfaceLights)
        c = litPoint(*grid.surface, local, xf.towardsEye(grid.points[local]), *surfaceLights);
      else if (grid.hasColourField() && !grid.cellScalars && local < grid.colourField.size())
      {
        const Vec3& f = grid.colourField[local];
        c = { f.x, f.y, f.z, 1 };
      }
      frame.lit[v] = c;
      frame.cq[v] = xf.omega(sv.z) * c;
    }
  }
}

/// The lights as the shading formulas need them: a unit direction and a
/// finite, non-negative colour (NaN as 0, at most 1e6 per channel). A light
/// without a usable direction adds nothing. Unchecked, an infinite colour
/// times a sample's zero weight turned pixels NaN (a fuzzer find).
std::vector<Light> usableLights(const std::vector<Light>& lights)
{
  std::vector<Light> out;
  for (const Light& l : lights)
  {
    const double len = std::sqrt(dot(l.direction, l.direction));
    if (!(len > 0 && len < std::numeric_limits<double>::infinity()))
      continue;
    const auto channel = [](double c) { return c > 0 ? std::min(c, 1e6) : 0.0; };
    out.push_back({ { l.direction.x / len, l.direction.y / len, l.direction.z / len },
      { channel(l.colour.x), channel(l.colour.y), channel(l.colour.z) } });
  }
  return out;
}

/// Leaves the triangles of grids that cannot show (Effects::hidden) out of
/// the frame, as if culled.
void hideGrids(const Effects& effects, FrameData& frame)
{
  for (std::size_t g = 0; g < frame.grids.size(); ++g)
  {
    if (!effects.hidden(*frame.grids[g]))
      continue;
    if (frame.selected.empty())
      frame.selected.assign(frame.triangleOffset.back(), 1);
    std::fill(frame.selected.begin() + frame.triangleOffset[g],
      frame.selected.begin() + frame.triangleOffset[g + 1], 0);
  }
}

/// Leaves out the faces the frame's EmptySpace drops (of those still
/// selected); returns how many. Only where it is exact: Composite blending,
/// no depth profile, built for these very grids.
std::uint64_t skipEmptySpace(const RenderSettings& settings, const Effects& effects,
  [[maybe_unused]] int threads, FrameData& frame)
{
  const EmptySpace* es = settings.emptySpace;
  if (!es || effects.blend != BlendMode::Composite || settings.depthProfile ||
      !es->matches(frame.grids))
    return 0;
  std::uint64_t dropped = 0;
  for (std::size_t g = 0; g < frame.grids.size(); ++g)
  {
    const std::vector<unsigned char>* kept = es->kept(g);
    if (!kept)
      continue;
    if (frame.selected.empty())
      frame.selected.assign(frame.triangleOffset.back(), 1);
    unsigned char* sel = frame.selected.data() + frame.triangleOffset[g];
    const unsigned char* keep = kept->data();
    const std::int64_t n = static_cast<std::int64_t>(kept->size());
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : dropped)
#endif
    for (std::int64_t i = 0; i < n; ++i)
    {
      dropped += sel[i] & (keep[i] ^ 1);
      sel[i] &= keep[i];
    }
  }
  return dropped;
}

/// The depth profile's knots while scanning, one list per scan-line (so
/// that threads never share one), and each pixel's count.
struct ProfileLines
{
  std::vector<std::vector<ProfileKnot>> lines;
  std::vector<std::uint32_t> counts;
};

/// One scan-line: X-buckets, then pixel by pixel the active list and the
/// kernel (Figures 3.4-3.6). The kernel's flags remove what it does not
/// need at compile time: the depth sort, the ray interval, the division by
/// omega.

template<class Kernel>
void scanLine(const FrameData& frame, const ScreenTransform& xf, int line,
  const RayInterval& interval, const double* depthLimit, ScanState<Kernel>& st, Image& out,
  ProfileLines* profile)
{
  const int width = xf.width();
  st.spans.clear();
  // Only the generic kernel uses gradients (shading, gradient opacity) and
  // surface colours, and only when the frame does (gq, cq set).
  bool shade = false, surfaces = false;
  if constexpr (Kernel::kAttributes)
  {
    shade = frame.gq != nullptr;
    surfaces = frame.cq != nullptr;
  }
  st.spanGradients.clear();
  st.spanColours.clear();
  st.activeY.spans(frame, line, width, st.spans, shade ? &st.spanGradients : nullptr,
    surfaces ? &st.spanColours : nullptr);
  if (st.spans.empty())
    return;
  st.xBuckets.build(st.spans, width);
  st.activeX.clear();
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < width; ++i)
  {
    const std::uint32_t* order = st.xBuckets.order.data();
    const std::uint32_t* first = order + st.xBuckets.offsets[i];
    const std::uint32_t* last = order + st.xBuckets.offsets[i + 1];
    const ScreenTransform* perspective = Kernel::kPerspective ? &xf : nullptr;
    if constexpr (Kernel::kSorted)
      st.activeX.advance(i, st.spans, first, last, perspective);
    else
      st.activeX.advanceUnsorted(i, st.spans, first, last, perspective);
    const SpanList& list = st.activeX;
    if (list.empty())
      continue;
    const double px = i + 0.5, py = line + 0.5;
    double zBegin = -inf, zEnd = inf;
    if constexpr (Kernel::kInterval)
    {
      if (!interval.range(px, py, zBegin, zEnd))
        continue; // the ray is clipped away
      if (depthLimit)
      {
        const double ze = depthLimit[static_cast<std::size_t>(line) * width + i];
        if (ze < inf)
          zEnd = std::min(zEnd, xf.screenDepthOfViewDepth(ze));
      }
    }
    st.fragmentCount += list.size();
    const Fragment* fragments = list.fragments();
    float* px4 = &out.rgba[4 * (static_cast<std::size_t>(line) * width + i)];
    if constexpr (Kernel::kAttributes)
    {
      FragmentAttributes attributes;
      // Each fragment's attribute: the span's, divided by omega like s.
      const auto perFragment = [&](const auto& spanValues, auto& values)
      {
        values.resize(list.size());
        for (std::size_t k = 0; k < list.size(); ++k)
          values[k] = (1.0 / xf.omega(fragments[k].z)) *
                      spanValues[list.span(k)].at(st.spans[list.span(k)], px);
        return values.data();
      };
      if (shade)
        attributes.gradients = perFragment(st.spanGradients, st.gradients);
      if (surfaces)
        attributes.colours = perFragment(st.spanColours, st.colours);
      std::vector<ProfileKnot>* knots = profile ? &profile->lines[line] : nullptr;
      const std::size_t before = knots ? knots->size() : 0;
      attributes.profile = knots;
      st.stateErrors +=
        st.kernel.shade(fragments, list.size(), px, py, zBegin, zEnd, px4, attributes);
      if (knots)
        profile->counts[static_cast<std::size_t>(line) * width + i] =
          static_cast<std::uint32_t>(knots->size() - before);
    }
    else
      st.stateErrors += st.kernel.shade(fragments, list.size(), px, py, zBegin, zEnd, px4);
  }
}

/// The shared queue of scan-line bands (3.2), run with one kernel.
template<class Kernel>
void scanBands(const FrameData& frame, const YBuckets& buckets,
  const std::vector<std::pair<std::size_t, int>>& order, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& settings, const double* depthLimit,
  [[maybe_unused]] int threads, Image& out, RenderStats& stats, ProfileLines* profile)
{
  const RayInterval interval(xf, settings);
  const int bands = static_cast<int>(order.size()); // those asked for
  std::uint64_t fragments = 0, stateErrors = 0;
  double tolerance = 0;
  // Progress and abort: only thread 0 calls back (the caller's thread, where
  // a VTK observer may run); an abort makes every thread skip what is left.
  std::atomic<int> finished{ 0 }, reported{ 0 };
  std::atomic<bool> abort{ false };
  ThreadFailure failure; // out of memory on a thread: the frame stops, then rethrows
#ifdef _OPENMP
#pragma omp parallel num_threads(threads) reduction(+ : fragments, stateErrors) \
  reduction(max : tolerance)
#endif
  {
    std::unique_ptr<ScanState<Kernel>> state;
    failure.run(
      [&] { state = std::make_unique<ScanState<Kernel>>(frame.grids, xf, tf, settings); });
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
    for (int next = 0; next < bands; ++next)
    {
      if (abort.load(std::memory_order_relaxed) || failure.failed())
        continue;
      failure.run(
        [&]
        {
          ScanState<Kernel>& st = *state;
          const int band = order[next].second;
          const auto bandStart = Clock::now();
          st.activeY.clear();
          st.activeY.add(frame, buckets.carryIds.data() + buckets.carryOffsets[band],
            buckets.carryIds.data() + buckets.carryOffsets[band + 1]);
          const int first = band * YBuckets::kBandLines;
          const int last = std::min(out.height, first + YBuckets::kBandLines);
          for (int line = first; line < last; ++line)
          {
            // Update the active Y list: retire, then add this line's Y-bucket.
            st.activeY.retire(line);
            st.activeY.add(frame, buckets.ids.data() + buckets.begin(line),
              buckets.ids.data() + buckets.end(line));
            if (!st.activeY.empty())
              scanLine(frame, xf, line, interval, depthLimit, st, out, profile);
          }
          stats.bandSeconds[band] = seconds(bandStart, Clock::now()); // one writer per band
          const int done = ++finished;
#ifdef _OPENMP
          const bool caller = omp_get_thread_num() == 0;
#else
          const bool caller = true;
#endif
          if (caller && settings.progress)
          {
            reported = done;
            if (settings.progress(double(done) / bands))
              abort = true;
          }
        });
    }
    if (state)
    {
      fragments += state->fragmentCount;
      stateErrors += state->stateErrors;
      if constexpr (Kernel::kAttributes)
        tolerance = std::max(tolerance, state->kernel.profileTolerance());
    }
  }
  failure.rethrow();
  // Thread 0 may have finished no band, or not the last: the end is
  // reported here, and may still abort (the image is then dropped).
  if (settings.progress && !abort && reported != bands && settings.progress(1.0))
    abort = true;
  stats.fragments = fragments;
  stats.stateErrors = stateErrors;
  stats.aborted = abort;
  if (profile)
    out.profile.tolerance = tolerance;
}

/// The scan-lines' knots as one DepthProfile, in pixel order.
void gatherProfile(ProfileLines& lines, int width, int height, DepthProfile& out)
{
  out.width = width;
  out.height = height;
  out.offsets.assign(lines.counts.size() + 1, 0);
  for (std::size_t p = 0; p < lines.counts.size(); ++p)
    out.offsets[p + 1] = out.offsets[p] + lines.counts[p];
  out.knots.clear();
  out.knots.reserve(out.offsets.back());
  for (std::vector<ProfileKnot>& line : lines.lines)
  {
    out.knots.insert(out.knots.end(), line.begin(), line.end());
    std::vector<ProfileKnot>().swap(line);
  }
}

/// The view-frustum test of a node's element bounds against the image.
KdTree::Overlap viewTest(const KdNode& n, const ScreenTransform& xf)
{
  if (n.bounds.empty())
    return KdTree::Overlap::Outside;
  double xlo = std::numeric_limits<double>::infinity(), ylo = xlo, xhi = -xlo, yhi = -xlo;
  int behind = 0;
  for (int k = 0; k < 8; ++k)
  {
    ScreenVertex v;
    if (!xf.project(n.bounds.corner(k), v))
    {
      ++behind;
      continue;
    }
    xlo = std::min(xlo, v.x);
    xhi = std::max(xhi, v.x);
    ylo = std::min(ylo, v.y);
    yhi = std::max(yhi, v.y);
  }
  if (behind == 8)
    return KdTree::Overlap::Outside; // wholly behind the near limit
  if (behind > 0)
    return KdTree::Overlap::Partial; // projection unbounded: look inside
  // A box in front of the eye projects into the hull of its corners.
  if (xhi < 0 || yhi < 0 || xlo > xf.width() || ylo > xf.height())
    return KdTree::Overlap::Outside;
  if (xlo >= 0 && ylo >= 0 && xhi <= xf.width() && yhi <= xf.height())
    return KdTree::Overlap::Inside;
  return KdTree::Overlap::Partial;
}

/// Could triangle `id` (global) reach into `box`? Its vertices' bounds,
/// grown by its node's margin, contain its reach (its two cells).
bool mayReach(const FrameData& frame, std::uint32_t id, const Box& margin, const Box& box)
{
  const auto& off = frame.triangleOffset;
  const std::size_t g = std::upper_bound(off.begin(), off.end(), std::size_t(id)) - off.begin() - 1;
  Face f;
  if (g >= frame.grids.size() || !frame.grids[g]->faces->face(id - off[g], f))
    return false;
  Box b;
  for (std::uint32_t v : f.v)
    b.add(frame.grids[g]->points[v]);
  for (int a = 0; a < 3; ++a)
  {
    b.lo[a] -= margin.lo[a];
    b.hi[a] += margin.hi[a];
  }
  return box.overlaps(b);
}

/// Thesis 3.4.2: mark the triangles of the subtrees the restrict box and
/// the view keep. Leaves frame.selected empty when everything is kept.
/// Beyond the thesis, the own triangles of a node the restrict box cuts are
/// tested one by one: Greene's placement leaves the triangles that straddle
/// the top splitting planes in the top nodes, a slab across the whole
/// scene that a small box would otherwise always keep.
std::uint64_t cull(const KdTree& tree, const ScreenTransform& xf, const RenderSettings& settings,
  FrameData& frame, [[maybe_unused]] int threads)
{
  const auto test = [&](const KdNode& n)
  {
    KdTree::Overlap o = viewTest(n, xf);
    if (o != KdTree::Overlap::Outside && settings.crop)
      o = std::min(o, KdTree::boxTest(n, settings.cropBox));
    return o;
  };
  std::vector<KdTree::Range> ranges;
  tree.select(test, ranges);
  const std::size_t total = frame.triangleOffset.back();
  // The tree may index a prefix of the grids (the volume input's, with
  // surfaces from a second input after them): the rest are always kept.
  const std::size_t indexed = tree.elementCount();
  // Marking costs about as much per kept triangle as the Y-buckets' own
  // screen test saves per culled one, so a view-only traversal that keeps
  // most of the scene is not worth marking: then every triangle goes on,
  // as without a tree (see the callgrind report in Testing/Benchmarks). With
  // a restrict box the triangles of partial nodes are still to be tested
  // one by one, which is where most of the culling happens.
  std::uint64_t candidates = 0;
  for (const KdTree::Range& r : ranges)
    candidates += r.end - r.begin;
  if (candidates == indexed || (!settings.crop && 4 * candidates >= 3 * std::uint64_t(indexed)))
    return 0;
  frame.selected.assign(total, 0);
  std::fill(frame.selected.begin() + indexed, frame.selected.end(), 1);
  std::uint64_t kept = 0;
  const std::int64_t nr = static_cast<std::int64_t>(ranges.size());
  // Every ID is in one range only: the threads write disjoint entries.
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(dynamic, 8) reduction(+ : kept)
#endif
  for (std::int64_t i = 0; i < nr; ++i)
  {
    const KdTree::Range& r = ranges[i];
    const bool each = settings.crop && !r.whole;
    const Box& margin = tree.nodes()[r.node].margin;
    for (std::uint32_t k = r.begin; k < r.end; ++k)
    {
      const std::uint32_t id = tree.ids()[k];
      if (each && !mayReach(frame, id, margin, settings.cropBox))
        continue;
      frame.selected[id] = 1;
      ++kept;
    }
  }
  return indexed - kept;
}
} // namespace

void planFrame(const std::vector<GridSummary>& summaries, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& requested, const double* depthLimit,
  FramePlan& plan)
{
  plan.settings = requested;
  plan.settings.lights = usableLights(requested.lights);
  plan.ownTable.reset();
  if (plan.settings.integration == IntegrationMethod::PreIntegrated &&
      !plan.settings.preIntegration && !tf.entries.empty())
  {
    plan.ownTable =
      std::make_unique<PreIntegrationTable>(tf, settings::preIntegrationTableSize.byDefault);
    plan.settings.preIntegration = plan.ownTable.get();
  }
#ifdef _OPENMP
  plan.threads = plan.settings.threads > 0 ? plan.settings.threads : omp_get_max_threads();
#else
  plan.threads = 1;
#endif
  plan.effects = Effects::of(summaries, xf, tf, plan.settings, depthLimit);
}

bool prepareFrame(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const FramePlan& plan, FrameData& frame, RenderStats& stats)
{
  const RenderSettings& settings = plan.settings;
  const int threads = plan.threads;
  const auto t0 = Clock::now();
  transformVertices(grids, xf, threads, plan.effects.gradients(), plan.effects.colours(),
    plan.effects.surfaces ? &settings.lights : nullptr, frame);
  stats.triangles = frame.triangleOffset.back();
  if (stats.triangles >= UINT32_MAX) // Y-bucket IDs are 32-bit
  {
    stats.tooManyTriangles = true;
    return false;
  }
  const auto t1 = Clock::now();
  if (settings.tree && settings.tree->elementCount() > stats.triangles)
    stats.treeMismatch = true;
  else if (settings.tree)
    stats.culledTriangles = cull(*settings.tree, xf, settings, frame, threads);
  hideGrids(plan.effects, frame);
  stats.emptySpaceTriangles = skipEmptySpace(settings, plan.effects, threads, frame);
  // After the culling, which decides whether a cut face's pieces are kept.
  if (std::any_of(frame.projected.get(), frame.projected.get() + frame.vertexOffset.back(),
        [](unsigned char p) { return p == 0; }))
    stats.nearClippedTriangles = clipAtNearPlane(xf, threads, frame);
  if (frame.triangleCount() >= UINT32_MAX)
  {
    stats.tooManyTriangles = true;
    return false;
  }
  stats.transformSeconds = seconds(t0, t1);
  stats.cullSeconds = seconds(t1, Clock::now());
  return true;
}

void scanFrame(const FrameData& frame, const ScreenTransform& xf, const TransferTable& tf,
  const FramePlan& plan, const double* depthLimit, int firstLine, int lastLine, Image& out,
  RenderStats& stats)
{
  const RenderSettings& settings = plan.settings;
  const auto tc = Clock::now();
  YBuckets buckets;
  buckets.build(frame, out.width, out.height, plan.threads);
  stats.activeTriangles = buckets.ids.size();
  const auto t2 = Clock::now();

  // The shared queue of scan-lines (3.2) is OpenMP's dynamic schedule over
  // bands. The thesis' critical section (update the active list, copy it)
  // capped its speedup at 3.25 on 4 processors (4.1.2); here nothing is shared
  // while scanning: each band starts from its own precomputed initial
  // active list (YBuckets::carryIds), and each thread owns its ScanState.
  // The only synchronised steps are taking the next band and adding the
  // counters at the end. The price is re-deriving each band's first active
  // list (a triangle taller than a band is listed once per band it enters).
  // The measured speed-ups are in the threads report (the blunt fin) and
  // the phases report (the shuttle at zoom 3.58, with a model of 16 cores
  // from the measured band times), both in Testing/Benchmarks.
  const int bands = buckets.bands();
  stats.bucketSerialSeconds = buckets.serialSeconds;
  stats.bandSeconds.assign(bands, 0.0);
  const int bandBegin = std::max(0, firstLine) / YBuckets::kBandLines;
  const int bandEnd =
    std::min(bands, (std::max(0, lastLine) + YBuckets::kBandLines - 1) / YBuckets::kBandLines);
  // Heaviest bands first (longest-processing-time order), estimated by the
  // triangles each band starts with or receives: the last band a thread
  // takes is then a light one, which shortens the tail where the other
  // threads idle. Bands are independent, so the order cannot change the
  // image.
  std::vector<std::pair<std::size_t, int>> order;
  for (int band = bandBegin; band < bandEnd; ++band)
  {
    const int first = band * YBuckets::kBandLines;
    const int last = std::min(out.height, first + YBuckets::kBandLines);
    const std::size_t load = (buckets.carryOffsets[band + 1] - buckets.carryOffsets[band]) +
                             (buckets.end(last - 1) - buckets.begin(first));
    order.push_back({ load, band });
  }
  std::stable_sort(order.begin(), order.end(),
    [](const std::pair<std::size_t, int>& a, const std::pair<std::size_t, int>& b)
    { return a.first > b.first; });
  const KernelKind kernel = chooseKernel(plan.effects, settings);
  stats.kernel = kernelName(kernel);
  // Only the generic kernel records depth profiles (render() asks for it).
  ProfileLines lines;
  const bool profile = settings.depthProfile && kernel == KernelKind::Generic;
  if (profile)
  {
    lines.lines.resize(out.height);
    lines.counts.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  }
  const auto run = [&](auto tag)
  {
    using Kernel = typename decltype(tag)::type;
    scanBands<Kernel>(frame, buckets, order, xf, tf, settings, depthLimit, plan.threads, out, stats,
      profile ? &lines : nullptr);
  };
  switch (kernel)
  {
    case KernelKind::MinimalPerspectiveHomogeneous:
      run(Tag<MinimalKernel<true, IntegrationMethod::Homogeneous>>{});
      break;
    case KernelKind::MinimalPerspectivePreIntegrated:
      run(Tag<MinimalKernel<true, IntegrationMethod::PreIntegrated>>{});
      break;
    case KernelKind::MinimalParallelHomogeneous:
      run(Tag<MinimalKernel<false, IntegrationMethod::Homogeneous>>{});
      break;
    case KernelKind::MinimalParallelPreIntegrated:
      run(Tag<MinimalKernel<false, IntegrationMethod::PreIntegrated>>{});
      break;
    case KernelKind::MinimalPerspectiveHomogeneousCells:
      run(Tag<MinimalKernel<true, IntegrationMethod::Homogeneous, true>>{});
      break;
    case KernelKind::MinimalPerspectivePreIntegratedCells:
      run(Tag<MinimalKernel<true, IntegrationMethod::PreIntegrated, true>>{});
      break;
    case KernelKind::MinimalParallelHomogeneousCells:
      run(Tag<MinimalKernel<false, IntegrationMethod::Homogeneous, true>>{});
      break;
    case KernelKind::MinimalParallelPreIntegratedCells:
      run(Tag<MinimalKernel<false, IntegrationMethod::PreIntegrated, true>>{});
      break;
    case KernelKind::MaximumIntensity:
      run(Tag<ExtremumKernel<true>>{});
      break;
    case KernelKind::MinimumIntensity:
      run(Tag<ExtremumKernel<false>>{});
      break;
    case KernelKind::Generic:
      run(Tag<Compositor>{});
      break;
  }
  if (profile && !stats.aborted)
    gatherProfile(lines, out.width, out.height, out.profile);
  if (stats.aborted)
  {
    // No half-drawn image.
    out.width = out.height = 0;
    std::vector<float>().swap(out.rgba);
    out.profile = DepthProfile{};
  }
  stats.bucketSeconds = seconds(tc, t2);
  stats.scanSeconds = seconds(t2, Clock::now());
}

void Renderer::render(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& requested, const double* depthLimit, Image& out,
  RenderStats& stats) const
{
  stats = RenderStats{};
  out = Image{};
  // A frame that cannot fit is refused before anything is allocated; one
  // whose scratch outgrows what is left stops where the allocation fails.
  try
  {
    const std::size_t need = frameBytes(grids, xf.width(), xf.height(), requested);
    const std::size_t have = allocatableBytes();
    if (need > have)
    {
      stats.outOfMemory = true;
      stats.memoryNeeded = need;
      stats.memoryAvailable = have;
      return;
    }
    renderFrame(grids, xf, tf, requested, depthLimit, out, stats);
  }
  catch (const std::bad_alloc&)
  {
    out = Image{};
    stats.outOfMemory = true;
  }
}

void Renderer::renderFrame(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& requested, const double* depthLimit, Image& out,
  RenderStats& stats) const
{
  out.width = xf.width();
  out.height = xf.height();
  out.rgba.assign(4 * static_cast<std::size_t>(out.width) * out.height, 0.0f);
  out.profile = DepthProfile{};
  if (requested.depthProfile)
  {
    out.profile.width = out.width;
    out.profile.height = out.height;
    out.profile.offsets.assign(static_cast<std::size_t>(out.width) * out.height + 1, 0);
  }
  if (grids.empty() || !xf.valid() || tf.entries.empty())
    return;
  FramePlan plan;
  RenderSettings settings = requested;
  settings.genericKernel = settings.genericKernel || settings.depthProfile;
  planFrame(summarize(grids), xf, tf, settings, depthLimit, plan);
  FrameData frame;
  if (prepareFrame(grids, xf, plan, frame, stats))
    scanFrame(frame, xf, tf, plan, depthLimit, 0, out.height, out, stats);
}

} // namespace slv
