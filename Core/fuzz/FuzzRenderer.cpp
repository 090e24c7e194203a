// libFuzzer target for the VTK-free core (issue 6, case 9): arbitrary
// structured and unstructured grids (any vertex coordinates and scalars,
// NaN and Inf included; any cell shapes and point IDs, valid or not),
// cameras, transfer tables and settings go through the grid builders and
// one render. The run must not crash, hang, or trip ASan/UBSan, and every
// pixel it writes must be finite and in [0, 1]; anything else aborts, which
// libFuzzer reports with the input that caused it (Testing/Stability.md
// says how such an input becomes a regression test).
#include "slv/PreIntegration.h"
#include "slv/Renderer.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace
{
double anyDouble(FuzzedDataProvider& in)
{
  // Mostly moderate values in a small box, sometimes the special ones.
  switch (in.ConsumeIntegralInRange<int>(0, 15))
  {
    case 0:
      return NAN;
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return in.ConsumeFloatingPoint<double>(); // anything, 1e308 included
    case 3:
      return 1e6 + in.ConsumeFloatingPointInRange<double>(-1e-2, 1e-2);
    default:
      return in.ConsumeFloatingPointInRange<double>(-2.0, 2.0);
  }
}

float anyScalar(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 9))
  {
    case 0:
      return NAN;
    case 1:
      return INFINITY;
    case 2:
      return in.ConsumeFloatingPoint<float>();
    default:
      return in.ConsumeFloatingPointInRange<float>(-0.5f, 1.5f);
  }
}

slv::Vec3 anyPoint(FuzzedDataProvider& in)
{
  return { anyDouble(in), anyDouble(in), anyDouble(in) };
}

slv::Grid structured(FuzzedDataProvider& in)
{
  slv::StructuredInput s;
  for (int& d : s.dims)
    d = in.ConsumeIntegralInRange<int>(0, 5);
  const int n = s.dims[0] * s.dims[1] * s.dims[2];
  s.cellScalars = in.ConsumeBool();
  const int cells =
    std::max(0, s.dims[0] - 1) * std::max(0, s.dims[1] - 1) * std::max(0, s.dims[2] - 1);
  // Sometimes a wrong number of points or scalars: the builder must refuse.
  const int np =
    in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 130) : n;
  for (int k = 0; k < np; ++k)
    s.points.push_back(anyPoint(in));
  const int ns = s.cellScalars ? cells : np;
  for (int k = 0; k < ns; ++k)
    s.scalars.push_back(anyScalar(in));
  if (in.ConsumeBool())
    for (int k = 0; k < np; ++k)
      s.pointVisible.push_back(in.ConsumeIntegralInRange<int>(0, 7) != 0);
  s.quadSplit = in.ConsumeBool() ? 4 : 2;
  slv::BuildReport report;
  return slv::buildStructuredGrid(std::move(s), report);
}

slv::Grid unstructured(FuzzedDataProvider& in)
{
  slv::UnstructuredInput u;
  const int np = in.ConsumeIntegralInRange<int>(0, 40);
  for (int k = 0; k < np; ++k)
    u.points.push_back(anyPoint(in));
  const int nc = in.ConsumeIntegralInRange<int>(0, 24);
  u.cellScalars = in.ConsumeBool();
  u.offsets.push_back(0);
  static const int sizes[6] = { 3, 4, 8, 6, 5, 8 }; // unsupported, tet, hex, wedge, pyramid, voxel
  for (int c = 0; c < nc; ++c)
  {
    const int shape = in.ConsumeIntegralInRange<int>(0, 5);
    u.shapes.push_back(static_cast<slv::CellShape>(shape));
    const int m = in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 9)
                                                             : sizes[shape];
    for (int k = 0; k < m; ++k)
      u.connectivity.push_back(in.ConsumeIntegralInRange<std::int64_t>(-1, np));
    u.offsets.push_back(static_cast<std::int64_t>(u.connectivity.size()));
  }
  const int ns = u.cellScalars ? nc : np;
  for (int k = 0; k < ns; ++k)
    u.scalars.push_back(anyScalar(in));
  if (in.ConsumeBool())
    for (int k = 0; k < nc; ++k)
      u.cellVisible.push_back(in.ConsumeBool());
  u.quadSplit = in.ConsumeBool() ? 4 : 2;
  slv::BuildReport report;
  return slv::buildUnstructuredGrid(std::move(u), report);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  std::vector<slv::Grid> grids;
  const int ng = in.ConsumeIntegralInRange<int>(1, 3);
  for (int g = 0; g < ng; ++g)
    grids.push_back(in.ConsumeBool() ? structured(in) : unstructured(in));
  std::vector<const slv::Grid*> ptrs;
  for (const slv::Grid& g : grids)
    ptrs.push_back(&g);

  slv::Camera cam;
  cam.position = anyPoint(in);
  cam.focalPoint = in.ConsumeBool() ? slv::Vec3{ 0, 0, 0 } : anyPoint(in);
  cam.viewUp = in.ConsumeBool() ? slv::Vec3{ 0, 1, 0 } : anyPoint(in);
  cam.parallel = in.ConsumeBool();
  cam.viewAngle = in.ConsumeBool() ? 30.0 : anyDouble(in) * 90;
  cam.parallelScale = in.ConsumeBool() ? 1.0 : anyDouble(in);
  cam.nearClip = in.ConsumeBool() ? 0.0 : anyDouble(in); // may cut the grids (NearClip)
  const int w = in.ConsumeIntegralInRange<int>(1, 24), h = in.ConsumeIntegralInRange<int>(1, 24);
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
  const slv::TransferTable tf = slv::TransferTable::fromSamples(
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

  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer().render(ptrs, xf, tf, rs, depth.empty() ? nullptr : depth.data(), img, stats);
  for (float v : img.rgba)
    if (!(v >= 0 && v <= 1))
    {
      std::fprintf(stderr, "pixel value %g outside [0, 1]\n", double(v));
      std::abort();
    }
  return 0;
}
