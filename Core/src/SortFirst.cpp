#include "slv/SortFirst.h"

#include "FramePipeline.h"
#include "YBuckets.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace slv
{
namespace
{
/// Renumbers one destination's vertices and cells as its packet's own.
class PacketWriter
{
public:
  PacketWriter(const FrameData& frame, const FramePlan& plan)
    : Frame(frame)
    , VertexStamp(frame.vertices, -1)
    , VertexSlot(frame.vertices, 0)
    , CellStamp(frame.grids.size())
    , CellSlot(frame.grids.size())
    , TableStamp(frame.grids.size(), -1)
    , TableSlot(frame.grids.size(), 0)
    // The finest-cell priority rule reads cell sizes; nothing else does.
    , Sizes(plan.settings.overlap == OverlapPolicy::Priority &&
            plan.settings.priorityRule == PriorityRule::FinestCell)
  {
  }

  void write(int dest, const std::vector<FrameTriangle>& tris, TrianglePacket& p)
  {
    p.clear();
    p.triangles.reserve(tris.size());
    for (const FrameTriangle& f : tris)
    {
      PacketTriangle t;
      for (int k = 0; k < 3; ++k)
        t.v[k] = vertex(dest, f.v[k], p);
      t.grid = f.grid;
      t.cellPos = cell(dest, f.grid, f.cellPos, p);
      t.cellNeg = cell(dest, f.grid, f.cellNeg, p);
      t.key = f.key;
      p.triangles.push_back(t);
    }
  }

private:
  std::uint32_t vertex(int dest, std::uint32_t v, TrianglePacket& p)
  {
    if (VertexStamp[v] != dest)
    {
      VertexStamp[v] = dest;
      VertexSlot[v] = static_cast<std::uint32_t>(p.screen.size());
      p.screen.push_back(Frame.screen[v]);
      p.q.push_back(Frame.q[v]);
      if (Frame.gq)
        p.gradients.push_back(Frame.gq[v]);
      if (Frame.cq)
        p.colours.push_back(Frame.cq[v]);
    }
    return VertexSlot[v];
  }

  std::int32_t cell(int dest, std::uint32_t g, std::int32_t c, TrianglePacket& p)
  {
    if (c < 0)
      return -1;
    const Grid& grid = *Frame.grids[g];
    if (TableStamp[g] != dest)
    {
      TableStamp[g] = dest;
      TableSlot[g] = static_cast<std::uint32_t>(p.cells.size());
      p.cells.push_back({});
      p.cells.back().grid = g;
      if (CellStamp[g].empty())
      {
        CellStamp[g].assign(grid.numberOfCells(), -1);
        CellSlot[g].assign(grid.numberOfCells(), 0);
      }
    }
    PacketCells& table = p.cells[TableSlot[g]];
    const std::size_t local = static_cast<std::size_t>(c);
    if (local >= CellStamp[g].size())
      return -1; // not a cell of the grid: the builders never make one
    if (CellStamp[g][local] != dest)
    {
      CellStamp[g][local] = dest;
      CellSlot[g][local] = static_cast<std::int32_t>(table.count++);
      if (Sizes)
        table.size.push_back(grid.cellSize[local]);
      if (grid.cellScalars)
        table.scalar.push_back(local < grid.scalars.size() ? grid.scalars[local] : 0.0f);
      if (grid.cellScalars && grid.hasColourField())
        table.colour.push_back(
          local < grid.colourField.size() ? grid.colourField[local] : Vec3{ 0, 0, 0 });
    }
    return CellSlot[g][local];
  }

  const FrameData& Frame;
  std::vector<int> VertexStamp;
  std::vector<std::uint32_t> VertexSlot;
  std::vector<std::vector<int>> CellStamp;
  std::vector<std::vector<std::int32_t>> CellSlot;
  std::vector<int> TableStamp;
  std::vector<std::uint32_t> TableSlot;
  bool Sizes;
};
} // namespace

void SortFirst::distribute(const std::vector<const Grid*>& grids,
  const std::vector<GridSummary>& summaries, const ScreenTransform& xf, const TransferTable& tf,
  const RenderSettings& settings, const BandPartition& bands, std::vector<TrianglePacket>& out,
  RenderStats& stats)
{
  stats = RenderStats{};
  const int processes = std::max(0, bands.processes());
  out.resize(processes);
  for (TrianglePacket& p : out)
    p.clear();
  if (grids.empty() || grids.size() != summaries.size() || !xf.valid() || tf.entries.empty() ||
      bands.height() != xf.height())
    return;
  FramePlan plan;
  planFrame(summaries, xf, tf, settings, nullptr, plan);
  // Whether a cell is alone (EmptySpace.h) depends on the other processes'
  // grids, which this one's EmptySpace has not seen.
  plan.settings.emptySpace = nullptr;
  FrameData frame;
  if (!prepareFrame(grids, xf, plan, frame, stats))
    return;

  // Each triangle goes to the owners of the rows it covers (the Y-bucket
  // test of 3.1.1, so a band owner gets exactly what its buckets hold).
  std::vector<std::vector<FrameTriangle>> lists(processes);
  const auto route = [&](const FrameTriangle& f)
  {
    int j0, j1;
    if (!coveredLines(frame, f, xf.width(), xf.height(), j0, j1))
      return;
    ++stats.activeTriangles;
    for (int p = bands.owner(j0), last = bands.owner(j1); p <= last; ++p)
      if (bands.first[p] < bands.first[p + 1])
        lists[p].push_back(f);
  };
  FrameTriangle f;
  for (std::uint32_t g = 0; g < frame.grids.size(); ++g)
    for (std::size_t id = frame.triangleOffset[g]; id < frame.triangleOffset[g + 1]; ++id)
      if ((frame.selected.empty() || frame.selected[id]) && frame.gridTriangle(g, id, f))
        route(f);
  for (const FrameTriangle& c : frame.clipped)
    route(c);

  PacketWriter writer(frame, plan);
  for (int p = 0; p < processes; ++p)
  {
    writer.write(p, lists[p], out[p]);
    std::vector<FrameTriangle>().swap(lists[p]); // free as we go
  }
}

void SortFirst::renderRows(const std::vector<GridSummary>& summaries,
  const std::vector<const TrianglePacket*>& in, const ScreenTransform& xf, const TransferTable& tf,
  const RenderSettings& settings, int firstLine, int lastLine, Image& out, RenderStats& stats)
{
  stats = RenderStats{};
  out.width = xf.width();
  out.height = xf.height();
  out.rgba.assign(4 * static_cast<std::size_t>(out.width) * out.height, 0.0f);
  if (summaries.empty() || !xf.valid() || tf.entries.empty() || firstLine >= lastLine)
    return;
  FramePlan plan;
  planFrame(summaries, xf, tf, settings, nullptr, plan);

  // The grids as the kernels see them: each summary's placeholder, with the
  // cells the packets bring, packet after packet.
  const std::size_t G = summaries.size();
  std::vector<std::unique_ptr<Grid>> proxies;
  std::vector<const Grid*> grids;
  for (const GridSummary& s : summaries)
  {
    proxies.push_back(placeholderGrid(s));
    grids.push_back(proxies.back().get());
  }
  std::vector<std::vector<std::uint32_t>> cellBase(in.size(), std::vector<std::uint32_t>(G, 0));
  std::size_t vertices = 0, triangles = 0;
  for (std::size_t k = 0; k < in.size(); ++k)
  {
    if (!in[k])
      continue;
    vertices += in[k]->screen.size();
    triangles += in[k]->triangles.size();
    for (const PacketCells& c : in[k]->cells)
    {
      if (c.grid >= G)
        continue; // deserialize() refuses such packets
      Grid& g = *proxies[c.grid];
      cellBase[k][c.grid] = static_cast<std::uint32_t>(g.cellSize.size());
      if (c.size.size() == c.count)
        g.cellSize.insert(g.cellSize.end(), c.size.begin(), c.size.end());
      else
        g.cellSize.resize(g.cellSize.size() + c.count, 0.0f);
      if (c.scalar.size() == c.count)
        g.scalars.insert(g.scalars.end(), c.scalar.begin(), c.scalar.end());
      else
        g.scalars.resize(g.cellSize.size(), 0.0f);
      if (g.hasColourField() && g.cellScalars)
      {
        if (c.colour.size() == c.count)
          g.colourField.insert(g.colourField.end(), c.colour.begin(), c.colour.end());
        else
          g.colourField.resize(g.cellSize.size(), Vec3{ 0, 0, 0 });
      }
    }
  }
  stats.triangles = triangles;
  if (vertices >= UINT32_MAX || triangles >= UINT32_MAX)
  {
    stats.tooManyTriangles = true;
    return;
  }

  // One frame of every packet's vertices, and all triangles as explicit
  // ones (FrameData::clipped), packet after packet.
  FrameData frame;
  frame.grids = grids;
  frame.vertexOffset.assign(G + 1, 0);
  frame.triangleOffset.assign(G + 1, 0);
  frame.vertices = vertices;
  frame.screen.reset(new ScreenVertex[vertices]);
  frame.q.reset(new double[vertices]);
  frame.projected.reset(new unsigned char[vertices]);
  std::fill(frame.projected.get(), frame.projected.get() + vertices, 1);
  if (plan.effects.gradients())
    frame.gq.reset(new Vec3[vertices]);
  if (plan.effects.colours())
    frame.cq.reset(new Rgba[vertices]);
  frame.clipped.reserve(triangles);
  std::size_t base = 0;
  for (std::size_t k = 0; k < in.size(); ++k)
  {
    if (!in[k])
      continue;
    const TrianglePacket& p = *in[k];
    const std::size_t n = p.screen.size();
    std::copy(p.screen.begin(), p.screen.end(), frame.screen.get() + base);
    for (std::size_t v = 0; v < n; ++v)
    {
      frame.q[base + v] = v < p.q.size() ? p.q[v] : 0.0;
      if (frame.gq)
        frame.gq[base + v] = v < p.gradients.size() ? p.gradients[v] : Vec3{ 0, 0, 0 };
      if (frame.cq)
        frame.cq[base + v] = v < p.colours.size() ? p.colours[v] : Rgba{};
    }
    for (const PacketTriangle& t : p.triangles)
    {
      if (t.grid >= G || t.v[0] >= n || t.v[1] >= n || t.v[2] >= n)
        continue; // deserialize() refuses such packets
      const auto cell = [&](std::int32_t c)
      { return c < 0 ? -1 : static_cast<std::int32_t>(cellBase[k][t.grid] + c); };
      frame.clipped.push_back(
        { { static_cast<std::uint32_t>(base + t.v[0]), static_cast<std::uint32_t>(base + t.v[1]),
            static_cast<std::uint32_t>(base + t.v[2]) },
          t.grid, cell(t.cellPos), cell(t.cellNeg), t.key });
    }
    base += n;
  }
  // The caller's (process) order is fixed, though any would give the same
  // image: depth ties go by key.
  const int first = std::max(0, firstLine), last = std::min(out.height, lastLine);
  if (first >= last)
    return;
  scanFrame(frame, xf, tf, plan, nullptr, first, last, out, stats);
  // Rows the bands hold beyond [first, last) (a range not on band
  // boundaries) belong to another process.
  const std::size_t row = 4 * static_cast<std::size_t>(out.width);
  std::fill(out.rgba.begin(), out.rgba.begin() + first * row, 0.0f);
  std::fill(out.rgba.begin() + last * row, out.rgba.end(), 0.0f);
}

} // namespace slv
