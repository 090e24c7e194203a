// libFuzzer target for the VTK-free core (case 9 of Testing/Stability.md):
// arbitrary structured and unstructured grids (any vertex coordinates and
// scalars, NaN and Inf included; any cell shapes and point IDs, valid or
// not), embedded surfaces (any coordinates, indices, colours and normals),
// grid lines collapsed, folded or seamed as real CFD grids keep them,
// cameras, transfer tables and settings (volume shading, lights and gradient
// opacity included) go through the builders and one render. The run must not
// crash, hang, or trip ASan/UBSan, and every pixel it writes must be finite
// and in [0, 1]; anything else aborts, which libFuzzer reports with the input
// that caused it (Testing/Stability.md says how such an input becomes a
// regression test). The same frame is then rendered sort-first over simulated
// processes (slv/SortFirst.h), which must give the same bits, and a packet
// with bytes changed is fed back in.
#include "FuzzInputs.h"

#include "slv/Gradients.h"
#include "slv/PreIntegration.h"
#include "slv/Renderer.h"
#include "slv/SortFirst.h"
#include "slv/StructuredGridBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace slvfuzz
{
int fuzzFrame(const std::uint8_t* data, std::size_t size, const Limits& limits)
{
  FuzzedDataProvider in(data, size);
  std::vector<slv::Grid> grids, nanCells;
  const int ng = in.ConsumeIntegralInRange<int>(1, 3);
  std::vector<std::pair<std::size_t, slv::StructuredInput>> lattices; // to collapse at the end
  for (int g = 0; g < ng; ++g)
    if (in.ConsumeBool())
    {
      lattices.emplace_back(grids.size(), slv::StructuredInput{});
      grids.push_back(structured(in, limits, nanCells, &lattices.back().second));
    }
    else
      grids.push_back(unstructured(in, limits, nanCells));

  slv::Camera cam;
  cam.position = anyPoint(in);
  cam.focalPoint = in.ConsumeBool() ? slv::Vec3{ 0, 0, 0 } : anyPoint(in);
  cam.viewUp = in.ConsumeBool() ? slv::Vec3{ 0, 1, 0 } : anyPoint(in);
  cam.parallel = in.ConsumeBool();
  cam.viewAngle = in.ConsumeBool() ? 30.0 : anyDouble(in) * 90;
  cam.parallelScale = in.ConsumeBool() ? 1.0 : anyDouble(in);
  cam.nearClip = in.ConsumeBool() ? 0.0 : anyDouble(in); // may cut the grids (NearClip)
  const int w = in.ConsumeIntegralInRange<int>(1, limits.image),
            h = in.ConsumeIntegralInRange<int>(1, limits.image);
  const int iw = in.ConsumeIntegralInRange<int>(1, w), ih = in.ConsumeIntegralInRange<int>(1, h);
  const slv::ScreenTransform xf(cam, w, h, iw, ih, in.ConsumeBool() ? slv::Vec3{} : anyPoint(in));
  if (!xf.valid())
    return 0; // the mapper refuses such a camera with an error

  const int samples = in.ConsumeIntegralInRange<int>(2, 8);
  std::vector<float> rgb(3 * samples), alpha(samples);
  for (float& v : rgb)
    v = in.ConsumeFloatingPointInRange<float>(0, 1);
  for (float& v : alpha)
    v = in.ConsumeBool() ? in.ConsumeFloatingPointInRange<float>(0, 1) : anyScalar(in);
  const double unit = in.ConsumeBool() ? 1.0 : std::abs(anyDouble(in));
  const double lo = in.ConsumeFloatingPointInRange<double>(-1, 1);
  const double hi = lo + (in.ConsumeBool() ? 1.0 : std::abs(anyDouble(in)));
  slv::TransferTable tf = slv::TransferTable::fromSamples(
    lo, hi, rgb.data(), alpha.data(), samples, std::isfinite(unit) && unit > 0 ? unit : 1.0);

  slv::RenderSettings rs;
  rs.threads = 1;
  rs.overlap = static_cast<slv::OverlapPolicy>(in.ConsumeIntegralInRange<int>(0, 2));
  rs.priorityRule = static_cast<slv::PriorityRule>(in.ConsumeIntegralInRange<int>(0, 1));
  rs.earlyTerminationOpacity = in.ConsumeFloatingPointInRange<double>(0, 1);
  const int method = in.ConsumeIntegralInRange<int>(0, 2);
  rs.integration = static_cast<slv::IntegrationMethod>(method);
  rs.subdivisions = in.ConsumeIntegralInRange<int>(1, 16);
  std::unique_ptr<slv::PreIntegrationTable> pre;
  if (method == 1)
  {
    pre = std::make_unique<slv::PreIntegrationTable>(tf, 16);
    rs.preIntegration = pre.get();
  }
  if (in.ConsumeBool())
  {
    rs.crop = true;
    const slv::Vec3 a = anyPoint(in), b = anyPoint(in);
    const double lo3[3] = { a.x, a.y, a.z }, hi3[3] = { b.x, b.y, b.z };
    for (int k = 0; k < 3; ++k)
    {
      rs.cropBox.lo[k] = std::fmin(lo3[k], hi3[k]);
      rs.cropBox.hi[k] = std::fmax(lo3[k], hi3[k]);
    }
  }
  rs.blend = static_cast<slv::BlendMode>(in.ConsumeIntegralInRange<int>(0, 4));
  rs.averageRange[0] = in.ConsumeBool() ? -1e300 : anyDouble(in);
  rs.averageRange[1] = in.ConsumeBool() ? 1e300 : anyDouble(in);
  for (int k = in.ConsumeIntegralInRange<int>(0, 2); k > 0; --k)
    rs.clipPlanes.push_back({ anyPoint(in), anyPoint(in) });
  rs.genericKernel = in.ConsumeBool();
  std::vector<double> depth;
  if (in.ConsumeBool())
    for (int k = 0; k < iw * ih; ++k)
      depth.push_back(anyDouble(in));

  // Shading, lights, gradient opacity and embedded surfaces, read after all
  // of the above: the bytes read so far keep their meaning, and an input
  // used up by now renders without them.
  rs.shading = anyShading(in);
  for (int k = in.ConsumeIntegralInRange<int>(0, 3); k > 0; --k)
    rs.lights.push_back({ anyDirection(in), anyColour(in) });
  rs.gradientOpacity = anyGradientOpacity(in);
  // Gradients make shading and gradient opacity apply (for some grids
  // only, so that grids with and without them meet in one frame).
  for (slv::Grid& g : grids)
    if (in.ConsumeBool())
      g.gradients = slv::pointGradients(g);
  std::vector<slv::Grid> surfaces;
  for (int k = in.ConsumeIntegralInRange<int>(0, 2); k > 0; --k)
    surfaces.push_back(surface(in, limits));
  // The NaN cells' colour and opacity (none: transparent, left out).
  if (in.ConsumeBool())
  {
    const slv::Vec3 c = anyColour(in);
    tf.setNan(c.x, c.y, c.z,
      in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(0, 1) : anyDouble(in));
  }

  // Volume grids first, in order, then NaN cells (as the VTK layer orders
  // them); each surface goes in at any position (the renderer must not
  // care where among the grids it is).
  std::vector<const slv::Grid*> ptrs;
  for (const slv::Grid& g : grids)
    ptrs.push_back(&g);
  for (const slv::Grid& g : nanCells)
    ptrs.push_back(&g);
  for (const slv::Grid& g : surfaces)
    ptrs.insert(ptrs.begin() + in.ConsumeIntegralInRange<std::size_t>(0, ptrs.size()), &g);

  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer().render(ptrs, xf, tf, rs, depth.empty() ? nullptr : depth.data(), img, stats);
  // Every pixel must be there to be checked.
  checkImage(img, xf, "the frame");
  checkThreads(ptrs, xf, tf, rs, depth, img);
  checkEmptySpace(ptrs, xf, tf, rs, depth);

  // The same frame sort-first over 1 to 4 simulated processes, each grid on
  // one of them, must give the same bits (without a depth buffer, which
  // sort-first does not take); and a packet with bytes changed must be
  // refused or render without harm.
  const int processes = in.ConsumeIntegralInRange<int>(1, 4);
  const std::vector<slv::GridSummary> summaries = slv::summarize(ptrs);
  std::vector<std::unique_ptr<slv::Grid>> placeholders;
  for (const slv::GridSummary& s : summaries)
    placeholders.push_back(slv::placeholderGrid(s));
  std::vector<int> holder(ptrs.size());
  for (int& h : holder)
    h = in.ConsumeIntegralInRange<int>(0, processes - 1);
  const slv::BandPartition bands = slv::BandPartition::even(xf.height(), processes);
  std::vector<std::vector<slv::TrianglePacket>> sent(processes);
  for (int p = 0; p < processes; ++p)
  {
    std::vector<const slv::Grid*> mine;
    for (std::size_t g = 0; g < ptrs.size(); ++g)
      mine.push_back(holder[g] == p ? ptrs[g] : placeholders[g].get());
    slv::RenderStats st;
    slv::SortFirst::distribute(mine, summaries, xf, tf, rs, bands, sent[p], st);
  }
  const bool compare = depth.empty() && !stats.tooManyTriangles;
  for (int d = 0; d < processes; ++d)
  {
    std::vector<slv::TrianglePacket> got(processes);
    std::vector<const slv::TrianglePacket*> ptrsIn;
    for (int p = 0; p < processes; ++p)
    {
      std::vector<unsigned char> bytes;
      sent[p][d].serialize(bytes);
      std::string error;
      if (!got[p].deserialize(bytes.data(), bytes.size(), summaries.size(), error))
      {
        std::fprintf(stderr, "a packet of %d to %d does not read back: %s\n", p, d, error.c_str());
        std::abort();
      }
      ptrsIn.push_back(&got[p]);
    }
    slv::Image rows;
    slv::RenderStats st;
    slv::SortFirst::renderRows(
      summaries, ptrsIn, xf, tf, rs, bands.first[d], bands.first[d + 1], rows, st);
    const std::size_t row = 4 * static_cast<std::size_t>(xf.width());
    for (std::size_t k = row * bands.first[d]; compare && k < row * bands.first[d + 1]; ++k)
      if (!(rows.rgba[k] == img.rgba[k]) && !(std::isnan(rows.rgba[k]) && std::isnan(img.rgba[k])))
      {
        std::fprintf(stderr, "sort-first over %d processes: value %zu is %.9g, one process %.9g\n",
          processes, k, double(rows.rgba[k]), double(img.rgba[k]));
        std::abort();
      }
  }
  if (processes > 1 && !sent[0][processes - 1].empty())
  {
    std::vector<unsigned char> bytes;
    sent[0][processes - 1].serialize(bytes);
    for (int k = in.ConsumeIntegralInRange<int>(1, 8); k > 0; --k)
      bytes[in.ConsumeIntegralInRange<std::size_t>(0, bytes.size() - 1)] =
        in.ConsumeIntegral<unsigned char>();
    bytes.resize(in.ConsumeIntegralInRange<std::size_t>(0, bytes.size()));
    slv::TrianglePacket bad;
    std::string error;
    if (bad.deserialize(bytes.data(), bytes.size(), summaries.size(), error))
    {
      slv::Image rows;
      slv::RenderStats st;
      slv::SortFirst::renderRows(summaries, { &bad }, xf, tf, rs, 0, xf.height(), rows, st);
      for (float v : rows.rgba)
        if (!(v >= 0 && v <= 1))
        {
          std::fprintf(stderr, "a changed packet rendered %g, outside [0, 1]\n", double(v));
          std::abort();
        }
    }
  }

  // Grid lines collapsed, folded or seamed as real CFD grids keep them
  // (collapseLines), read last so that every input before keeps its
  // meaning: the lattices are built again and the frame is rendered again
  // under the same checks.
  bool collapsed = false;
  for (auto& entry : lattices)
  {
    slv::StructuredInput& lattice = entry.second;
    const std::size_t n = static_cast<std::size_t>(lattice.dims[0]) * lattice.dims[1] *
                          static_cast<std::size_t>(lattice.dims[2]);
    if (n == 0 || lattice.points.size() != n)
      continue;
    const int times = in.ConsumeIntegralInRange<int>(0, 3);
    for (int c = 0; c < times; ++c)
      collapseLines(in, lattice);
    if (times == 0)
      continue;
    slv::BuildReport report;
    grids[entry.first] = slv::buildStructuredGrid(lattice, report);
    collapsed = true;
  }
  if (collapsed)
  {
    slv::Image again;
    slv::RenderStats st;
    slv::Renderer().render(ptrs, xf, tf, rs, depth.empty() ? nullptr : depth.data(), again, st);
    checkImage(again, xf, "the frame with collapsed grid lines");
    checkThreads(ptrs, xf, tf, rs, depth, again);
  }
  return 0;
}

} // namespace slvfuzz
