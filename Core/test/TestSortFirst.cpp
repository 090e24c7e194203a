// Sort-first rendering over several processes (slv/SortFirst.h). The exchange
// is simulated in one process: every "process" distributes its own grids'
// triangles, the packets go through the wire format, and each band owner
// renders its rows. The image must be bitwise identical to one process's.
#include "CoreTestUtil.h"

#include "slv/Gradients.h"
#include "slv/NanCells.h"
#include "slv/SortFirst.h"
#include "slv/SurfaceBuilder.h"

#include <gtest/gtest.h>

#include <random>

using namespace slv;
using slvtest::boxGrid;

namespace
{
struct Split
{
  Image image;
  std::uint64_t fragments = 0, sentTriangles = 0, bytes = 0;
};

/// Renders `grids` as `processes` processes would, grid g held by process
/// holder[g], with the given band partition (even when empty).
Split renderSplit(const std::vector<const Grid*>& grids, const std::vector<int>& holder,
  int processes, const ScreenTransform& xf, const TransferTable& tf, const RenderSettings& rs,
  BandPartition bands = {})
{
  if (bands.first.empty())
    bands = BandPartition::even(xf.height(), processes);
  const std::vector<GridSummary> summaries = summarize(grids);
  std::vector<std::unique_ptr<Grid>> placeholders;
  for (const GridSummary& s : summaries)
    placeholders.push_back(placeholderGrid(s));
  // wire[p][d]: what process p sends process d.
  std::vector<std::vector<std::vector<unsigned char>>> wire(processes);
  Split out;
  for (int p = 0; p < processes; ++p)
  {
    std::vector<const Grid*> mine;
    for (std::size_t g = 0; g < grids.size(); ++g)
      mine.push_back(holder[g] == p ? grids[g] : placeholders[g].get());
    std::vector<TrianglePacket> packets;
    RenderStats st;
    SortFirst::distribute(mine, summaries, xf, tf, rs, bands, packets, st);
    EXPECT_EQ(packets.size(), std::size_t(processes));
    wire[p].resize(processes);
    for (int d = 0; d < processes; ++d)
    {
      out.sentTriangles += packets[d].triangles.size();
      packets[d].serialize(wire[p][d]);
      out.bytes += wire[p][d].size();
    }
  }
  out.image.width = xf.width();
  out.image.height = xf.height();
  out.image.rgba.assign(4 * std::size_t(xf.width()) * xf.height(), -1.0f); // unset
  for (int d = 0; d < processes; ++d)
  {
    std::vector<TrianglePacket> received(processes);
    std::vector<const TrianglePacket*> in;
    for (int p = 0; p < processes; ++p)
    {
      std::string error;
      EXPECT_TRUE(
        received[p].deserialize(wire[p][d].data(), wire[p][d].size(), grids.size(), error))
        << error;
      in.push_back(&received[p]);
    }
    Image rows;
    RenderStats st;
    SortFirst::renderRows(summaries, in, xf, tf, rs, bands.first[d], bands.first[d + 1], rows, st);
    out.fragments += st.fragments;
    const std::size_t row = 4 * std::size_t(xf.width());
    for (int j = 0; j < xf.height(); ++j)
    {
      const bool own = j >= bands.first[d] && j < bands.first[d + 1];
      for (std::size_t k = 0; k < row; ++k)
      {
        const float v = rows.rgba[j * row + k];
        if (own)
          out.image.rgba[j * row + k] = v;
        else if (v != 0.0f) // rows of other processes stay empty
          ADD_FAILURE() << "process " << d << " wrote row " << j;
      }
    }
  }
  return out;
}

TransferTable rampTable()
{
  std::vector<float> rgb, alpha;
  for (int k = 0; k < 64; ++k)
  {
    rgb.insert(rgb.end(), { k / 63.0f, 0.5f, 1 - k / 63.0f });
    alpha.push_back(0.8f * k / 63.0f);
  }
  return TransferTable::fromSamples(0, 1, rgb.data(), alpha.data(), 64, 0.3);
}

double field(const Vec3& p)
{
  return 0.5 + 0.4 * std::sin(3 * p.x) * std::cos(2 * p.y) + 0.2 * p.z;
}

/// Three overlapping grids: two structured boxes and a jittered tetrahedral
/// one (the overset case that sort-first must render exactly: overlapping
/// grids held by different processes). The coarsest comes first, so the
/// finest-cell priority differs from the block order.
struct Scene
{
  Grid a = boxGrid({ -0.6, -0.5, -0.5 }, { 0.3, 0.5, 0.5 }, 9, field);
  Grid b = boxGrid({ -0.2, -0.6, -0.4 }, { 0.7, 0.4, 0.6 }, 7, field);
  Grid c = slvtest::kuhnTets({ -0.4, -0.2, -0.3 }, { 0.5, 0.7, 0.4 }, 4, 0.02, 7, field);
  std::vector<const Grid*> grids() const { return { &c, &a, &b }; }
};

void expectSameAsOneProcess(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& rs, const std::string& what)
{
  Image serial;
  RenderStats st;
  Renderer().render(grids, xf, tf, rs, nullptr, serial, st);
  double sum = 0;
  for (std::size_t k = 3; k < serial.rgba.size(); k += 4)
    sum += serial.rgba[k];
  ASSERT_GT(sum, 50.0) << what << ": the scene must cover part of the image";
  // Holders: all on process 0; round robin; all on the last of three
  // (processes 0 and 1 hold nothing); two grids together, one process empty.
  const std::vector<std::pair<int, std::vector<int>>> splits = { { 1, { 0, 0, 0 } },
    { 2, { 0, 1, 0 } }, { 3, { 0, 1, 2 } }, { 3, { 2, 2, 2 } }, { 4, { 3, 0, 3 } },
    { 5, { 1, 3, 4 } } };
  for (const auto& [processes, holder] : splits)
  {
    std::vector<int> h(holder.begin(), holder.begin() + grids.size());
    const Split s = renderSplit(grids, h, processes, xf, tf, rs);
    EXPECT_EQ(s.image.rgba, serial.rgba) << what << ", " << processes << " processes";
    EXPECT_EQ(s.fragments, st.fragments) << what << ", " << processes << " processes";
    EXPECT_GE(s.sentTriangles, st.activeTriangles) << what;
  }
}

/// A 5^3-point lattice of 64 cells inside the scene, without values.
StructuredInput smallLattice()
{
  StructuredInput in;
  in.dims = { 5, 5, 5 };
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i)
        in.points.push_back({ -0.3 + 0.2 * i, -0.3 + 0.2 * j, -0.2 + 0.2 * k });
  return in;
}
} // namespace

TEST(BandPartition, EvenSplitsWholeBands)
{
  const BandPartition p = BandPartition::even(53, 3); // 7 bands of 8 rows
  ASSERT_EQ(p.first.size(), 4u);
  EXPECT_EQ(p.first.front(), 0);
  EXPECT_EQ(p.first.back(), 53);
  for (int r = 1; r < 3; ++r)
    EXPECT_EQ(p.first[r] % 8, 0);
  for (int line = 0; line < 53; ++line)
  {
    const int o = p.owner(line);
    EXPECT_LE(p.first[o], line);
    EXPECT_LT(line, p.first[o + 1]);
  }
  // More processes than bands: some own nothing, every row has an owner.
  const BandPartition q = BandPartition::even(16, 5);
  for (int line = 0; line < 16; ++line)
  {
    const int o = q.owner(line);
    EXPECT_LT(q.first[o], q.first[o + 1]) << line;
  }
}

TEST(BandPartition, BalancedFollowsTheCost)
{
  // All the cost in the last two of 8 bands: 2 processes split them.
  std::vector<double> cost(8, 0.0);
  cost[6] = cost[7] = 1.0;
  const BandPartition p = BandPartition::balanced(64, 2, cost);
  EXPECT_EQ(p.first[1], 56);
  // Unusable costs fall back to the even split.
  const std::vector<double> bad = { NAN, -1, INFINITY, 0, 0, 0, 0, 0 };
  EXPECT_EQ(BandPartition::balanced(64, 2, bad).first[1], 32);
  EXPECT_EQ(BandPartition::balanced(64, 2, { 1.0 }).first[1], 32); // wrong length
  EXPECT_EQ(BandPartition::balanced(64, 0, cost).processes(), 1);
}

TEST(SortFirst, OverlappingGridsOnDifferentProcessesMatchOneProcessBitwise)
{
  Scene s;
  const TransferTable tf = rampTable();
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 61, 53, 61, 53, { 0, 0, 0 });
  RenderSettings rs;
  rs.threads = 2;
  expectSameAsOneProcess(s.grids(), xf, tf, rs, "average");
  rs.overlap = OverlapPolicy::Priority; // reads the cells' sizes
  expectSameAsOneProcess(s.grids(), xf, tf, rs, "finest-cell priority");
  rs.priorityRule = PriorityRule::BlockOrder;
  expectSameAsOneProcess(s.grids(), xf, tf, rs, "block-order priority");
  rs = {};
  rs.integration = IntegrationMethod::PreIntegrated;
  expectSameAsOneProcess(s.grids(), xf, tf, rs, "pre-integrated");
  rs = {};
  rs.blend = BlendMode::MaximumIntensity;
  expectSameAsOneProcess(s.grids(), xf, tf, rs, "maximum intensity");
}

TEST(SortFirst, OneGridPerProcessTakesTheMinimalKernelAsOneProcessDoes)
{
  // Disjoint bounds: the minimal kernel on every process.
  Grid a = boxGrid({ -0.9, -0.5, -0.5 }, { -0.1, 0.5, 0.5 }, 8, field);
  Grid b = boxGrid({ 0.1, -0.5, -0.5 }, { 0.9, 0.5, 0.5 }, 6, field);
  Camera c;
  c.position = { 0.3, 0.4, 3 };
  const ScreenTransform xf(c, 48, 40, 48, 40, { 0, 0, 0 });
  expectSameAsOneProcess({ &a, &b }, xf, rampTable(), {}, "disjoint");
}

TEST(SortFirst, EyeInsideAGridClipsTheSameOnEveryProcess)
{
  Scene s;
  Camera c;
  c.position = { -0.1, 0.0, 0.2 }; // inside a (and c)
  c.focalPoint = { 0.3, 0.1, -1 };
  const ScreenTransform xf(c, 40, 37, 40, 37, { 0, 0, 0 });
  RenderStats st;
  Image serial;
  Renderer().render(s.grids(), xf, rampTable(), {}, nullptr, serial, st);
  ASSERT_GT(st.nearClippedTriangles, 0u);
  expectSameAsOneProcess(s.grids(), xf, rampTable(), {}, "near clip");
}

TEST(SortFirst, ShadingAndCellScalarsTravelWithTheTriangles)
{
  Scene s;
  s.a.gradients = pointGradients(s.a);
  s.b.gradients = pointGradients(s.b);
  s.c.gradients = pointGradients(s.c);
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 50, 41, 50, 41, { 0, 0, 0 });
  RenderSettings rs;
  rs.shading.enabled = true;
  rs.shading.ambient = 0.3;
  rs.shading.diffuse = 0.7;
  rs.shading.specular = 0.2;
  rs.shading.specularPower = 10;
  rs.lights.push_back({ { 0.3, 0.5, 0.8 }, { 1, 1, 1 } });
  expectSameAsOneProcess(s.grids(), xf, rampTable(), rs, "shaded");

  // A grid with cell scalars among point-scalar grids.
  StructuredInput in = smallLattice();
  for (int cell = 0; cell < 64; ++cell)
    in.scalars.push_back(static_cast<float>((cell * 37 % 64) / 63.0));
  in.cellScalars = true;
  BuildReport report;
  Grid cells = buildStructuredGrid(std::move(in), report);
  ASSERT_TRUE(report.error.empty());
  expectSameAsOneProcess({ &s.a, &cells, &s.b }, xf, rampTable(), {}, "cell scalars");
}

TEST(SortFirst, ColourFieldsTravelWithTheTriangles)
{
  // Point colour fields ride on the vertices, cell ones in the cell tables.
  Scene s;
  const auto colourOf = [](const Vec3& p) { return Vec3{ 0.5 + p.x, 0.5 - p.y, 0.5 + 0.5 * p.z }; };
  for (Grid* g : { &s.a, &s.b, &s.c })
  {
    g->colourSource = ColourSource::Direct;
    for (const Vec3& p : g->points)
      g->colourField.push_back(colourOf(p));
  }
  s.b.colourSource = ColourSource::Component;
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 50, 41, 50, 41, { 0, 0, 0 });
  expectSameAsOneProcess(s.grids(), xf, rampTable(), {}, "point colour fields");

  StructuredInput in = smallLattice();
  for (int cell = 0; cell < 64; ++cell)
  {
    in.scalars.push_back(0.6f);
    in.colourField.push_back({ (cell % 4) / 3.0, (cell / 16) / 3.0, 0.5 });
  }
  in.cellScalars = true;
  in.colourSource = ColourSource::Direct;
  BuildReport report;
  Grid cells = buildStructuredGrid(std::move(in), report);
  ASSERT_TRUE(report.error.empty());
  expectSameAsOneProcess({ &s.a, &cells, &s.b }, xf, rampTable(), {}, "cell colour field");
}

TEST(SortFirst, NanCellsTravelWithTheTriangles)
{
  // A block's NaN cells are a grid of their own, next to its finite cells.
  Scene s;
  StructuredInput in = smallLattice();
  for (const Vec3& p : in.points)
    in.scalars.push_back(p.x > 0.05 && p.z < 0.1 ? NAN : static_cast<float>(0.5 + p.y));
  BuildReport report;
  Grid nan = buildNanCells(in, report);
  Grid finite = buildStructuredGrid(std::move(in), report);
  ASSERT_TRUE(nan.nanCells);
  ASSERT_GT(report.nanCells, 0u);
  TransferTable tf = rampTable();
  tf.setNan(1, 1, 0, 0.6);
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 50, 41, 50, 41, { 0, 0, 0 });
  expectSameAsOneProcess({ &s.a, &finite, &nan }, xf, tf, {}, "NaN cells");
}

TEST(SortFirst, EmbeddedSurfacesTravelWithTheTriangles)
{
  Scene s;
  SurfaceInput in;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
    {
      in.points.push_back({ -0.8 + 0.4 * i, -0.8 + 0.4 * j, 0.05 * i });
      in.colours.push_back({ 0.2 * i, 0.2 * j, 0.5, 0.6 });
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
    {
      const std::int64_t a = j * 5 + i;
      in.triangles.push_back({ a, a + 1, a + 6 });
      in.triangles.push_back({ a, a + 6, a + 5 });
    }
  BuildReport report;
  Grid sheet = buildSurface(std::move(in), report);
  ASSERT_TRUE(report.error.empty());
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 45, 44, 45, 44, { 0, 0, 0 });
  RenderSettings rs;
  rs.lights.push_back({ { 0.3, 0.5, 0.8 }, { 1, 1, 1 } });
  expectSameAsOneProcess({ &s.a, &sheet, &s.c }, xf, rampTable(), rs, "surface");
}

TEST(SortFirst, BalancedBandsGiveTheSameImage)
{
  Scene s;
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 61, 53, 61, 53, { 0, 0, 0 });
  const TransferTable tf = rampTable();
  Image serial;
  RenderStats st;
  Renderer().render(s.grids(), xf, tf, {}, nullptr, serial, st);
  ASSERT_EQ(st.bandSeconds.size(), 7u);
  const BandPartition bands = BandPartition::balanced(53, 3, st.bandSeconds);
  const Split split = renderSplit(s.grids(), { 0, 1, 2 }, 3, xf, tf, {}, bands);
  EXPECT_EQ(split.image.rgba, serial.rgba);
}

TEST(TrianglePacket, RoundTripsAndRejectsCorruptInput)
{
  Scene s;
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  const ScreenTransform xf(c, 30, 30, 30, 30, { 0, 0, 0 });
  const std::vector<const Grid*> grids = s.grids();
  std::vector<TrianglePacket> packets;
  RenderStats st;
  RenderSettings rs;
  rs.overlap = OverlapPolicy::Priority; // with cell sizes
  SortFirst::distribute(
    grids, summarize(grids), xf, rampTable(), rs, BandPartition::even(30, 2), packets, st);
  ASSERT_EQ(packets.size(), 2u);
  ASSERT_FALSE(packets[0].empty());
  std::vector<unsigned char> bytes;
  packets[0].serialize(bytes);
  TrianglePacket back;
  std::string error;
  ASSERT_TRUE(back.deserialize(bytes.data(), bytes.size(), grids.size(), error)) << error;
  std::vector<unsigned char> again;
  back.serialize(again);
  EXPECT_EQ(again, bytes);
  ASSERT_EQ(back.cells.size(), 3u);
  EXPECT_EQ(back.cells[0].size.size(), back.cells[0].count);

  // Every truncation fails cleanly; so do too few grids.
  for (std::size_t n = 0; n < bytes.size(); n += 1 + n / 8)
    EXPECT_FALSE(back.deserialize(bytes.data(), n, grids.size(), error)) << n;
  EXPECT_FALSE(back.deserialize(bytes.data(), bytes.size(), 1, error));
  EXPECT_FALSE(back.deserialize(nullptr, 10, grids.size(), error));
  // Random byte flips (fixed seed): accepted only with every index in range.
  std::mt19937 rng(9);
  int rejected = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    std::vector<unsigned char> bad = bytes;
    for (int k = 0; k < 3; ++k)
      bad[rng() % bad.size()] = static_cast<unsigned char>(rng());
    if (!back.deserialize(bad.data(), bad.size(), grids.size(), error))
    {
      ++rejected;
      EXPECT_TRUE(back.triangles.empty());
      continue;
    }
    for (const PacketTriangle& t : back.triangles)
    {
      ASSERT_LT(t.grid, grids.size());
      for (std::uint32_t v : t.v)
        ASSERT_LT(v, back.screen.size());
    }
  }
  EXPECT_GT(rejected, 0);
}

TEST(GridList, MergesByKeyThenProcessAndRoundTrips)
{
  Scene s;
  // Process 0 holds blocks 4 and 1 (in its own order), process 1 block 2
  // and a second piece of block 4; process 2 nothing.
  std::vector<ProcessGrids> per(3);
  per[0].grids = { summarize(s.a), summarize(s.b) };
  per[0].keys = { 4, 1 };
  per[0].bounds = s.a.bounds;
  per[0].bounds.add(s.b.bounds);
  per[1].grids = { summarize(s.c), summarize(s.a) };
  per[1].grids[0].nanCells = true;
  per[1].keys = { 2, 4 };
  per[1].bounds = s.c.bounds;
  per[1].bounds.add(s.a.bounds);
  for (ProcessGrids& p : per)
  {
    std::vector<unsigned char> bytes;
    p.serialize(bytes);
    ProcessGrids back;
    std::string error;
    ASSERT_TRUE(back.deserialize(bytes.data(), bytes.size(), error)) << error;
    ASSERT_EQ(back.grids.size(), p.grids.size());
    EXPECT_EQ(back.keys, p.keys);
    for (std::size_t k = 0; k < p.grids.size(); ++k)
    {
      EXPECT_EQ(back.grids[k].name, p.grids[k].name);
      EXPECT_EQ(back.grids[k].bounds.lo[0], p.grids[k].bounds.lo[0]);
      EXPECT_EQ(back.grids[k].bounds.hi[2], p.grids[k].bounds.hi[2]);
      EXPECT_EQ(back.grids[k].cellScalars, p.grids[k].cellScalars);
      EXPECT_EQ(back.grids[k].nanCells, p.grids[k].nanCells);
    }
    p = back;
    for (std::size_t n = 0; n < bytes.size(); ++n)
      EXPECT_FALSE(back.deserialize(bytes.data(), n, error)) << n;
  }
  const GridList list = mergeGridLists(per);
  ASSERT_EQ(list.summaries.size(), 4u);
  EXPECT_EQ(list.process, (std::vector<int>{ 0, 1, 0, 1 }));
  EXPECT_EQ(list.local, (std::vector<std::size_t>{ 1, 0, 0, 1 }));
  Box all = s.a.bounds;
  all.add(s.b.bounds);
  all.add(s.c.bounds);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_EQ(list.bounds.lo[a], all.lo[a]);
    EXPECT_EQ(list.bounds.hi[a], all.hi[a]);
  }
}
