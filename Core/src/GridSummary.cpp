#include "slv/GridSummary.h"

#include "WireFormat.h"

#include <algorithm>
#include <tuple>

namespace slv
{

GridSummary summarize(const Grid& g)
{
  GridSummary s;
  s.name = g.name;
  s.bounds = g.bounds;
  if (s.bounds.empty()) // a grid not made by the builders
    for (const Vec3& p : g.points)
      s.bounds.add(p);
  s.cellScalars = g.cellScalars;
  s.gradients = !g.surface && !g.cellScalars && g.gradients.size() == g.points.size();
  s.surface = g.surface != nullptr;
  s.surfaceVisible = g.surface && g.surface->visible();
  s.colourSource = g.hasColourField() ? g.colourSource : ColourSource::Scalars;
  s.nanCells = g.nanCells;
  return s;
}

std::vector<GridSummary> summarize(const std::vector<const Grid*>& grids)
{
  std::vector<GridSummary> out;
  out.reserve(grids.size());
  for (const Grid* g : grids)
    out.push_back(summarize(*g));
  return out;
}

std::unique_ptr<Grid> placeholderGrid(const GridSummary& s)
{
  auto g = std::make_unique<Grid>();
  g->name = s.name;
  g->bounds = s.bounds;
  g->cellScalars = s.cellScalars;
  g->colourSource = s.colourSource; // the field travels with the vertices (SortFirst.h)
  g->nanCells = s.nanCells;
  g->faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
  if (s.surface)
  {
    // Surface::visible() of an uncoloured surface is its material's alpha.
    g->surface = std::make_unique<Surface>();
    g->surface->material.opacity = s.surfaceVisible ? 1 : 0;
  }
  return g;
}

namespace
{
constexpr std::uint32_t kMagic = 0x47564c53; // "SLVG"
constexpr std::uint32_t kVersion = 3;

void putBox(std::vector<unsigned char>& out, const Box& b)
{
  wire::put(out, b.lo, 3);
  wire::put(out, b.hi, 3);
}

bool readBox(wire::Reader& in, Box& b)
{
  for (double& x : b.lo)
    if (!in.value(x))
      return false;
  for (double& x : b.hi)
    if (!in.value(x))
      return false;
  return true;
}
} // namespace

void ProcessGrids::serialize(std::vector<unsigned char>& out) const
{
  out.clear();
  wire::putValue(out, kMagic);
  wire::putValue(out, kVersion);
  putBox(out, bounds);
  wire::putValue(out, static_cast<std::uint64_t>(grids.size()));
  for (std::size_t k = 0; k < grids.size(); ++k)
  {
    const GridSummary& g = grids[k];
    wire::putValue(out, k < keys.size() ? keys[k] : std::uint64_t(k));
    wire::putString(out, g.name);
    putBox(out, g.bounds);
    const std::uint8_t flags[6] = { g.cellScalars, g.gradients, g.surface, g.surfaceVisible,
      static_cast<std::uint8_t>(g.colourSource), g.nanCells };
    wire::put(out, flags, 6);
  }
}

bool ProcessGrids::deserialize(const unsigned char* data, std::size_t size, std::string& error)
{
  grids.clear();
  keys.clear();
  bounds = Box{};
  const auto fail = [&](const char* why)
  {
    grids.clear();
    keys.clear();
    error = why;
    return false;
  };
  if (!data && size)
    return fail("no data");
  wire::Reader in{ data, size };
  std::uint32_t magic = 0, version = 0;
  if (!in.value(magic) || magic != kMagic)
    return fail("not a grid list");
  if (!in.value(version) || version != kVersion)
    return fail("grid list of another version");
  std::uint64_t n = 0;
  // Each grid takes at least 70 bytes: a count beyond the input is corrupt.
  if (!readBox(in, bounds) || !in.value(n) || n > in.left / 70)
    return fail("truncated grid list");
  grids.resize(static_cast<std::size_t>(n));
  keys.resize(grids.size());
  for (std::size_t k = 0; k < grids.size(); ++k)
  {
    GridSummary& g = grids[k];
    std::uint8_t flags[6];
    if (!in.value(keys[k]) || !wire::readString(in, g.name) || !readBox(in, g.bounds) ||
        !in.value(flags))
      return fail("truncated grid list");
    g.cellScalars = flags[0] != 0;
    g.gradients = flags[1] != 0;
    g.surface = flags[2] != 0;
    g.surfaceVisible = flags[3] != 0;
    if (flags[4] > static_cast<std::uint8_t>(ColourSource::Direct))
      return fail("grid list with an unknown colour source");
    g.colourSource = static_cast<ColourSource>(flags[4]);
    g.nanCells = flags[5] != 0;
  }
  if (in.left)
    return fail("grid list with trailing bytes");
  return true;
}

GridList mergeGridLists(const std::vector<ProcessGrids>& perProcess)
{
  std::vector<std::tuple<std::uint64_t, int, std::size_t>> order;
  GridList out;
  for (std::size_t p = 0; p < perProcess.size(); ++p)
  {
    const ProcessGrids& pg = perProcess[p];
    if (!pg.bounds.empty())
      out.bounds.add(pg.bounds);
    for (std::size_t k = 0; k < pg.grids.size(); ++k)
      order.emplace_back(k < pg.keys.size() ? pg.keys[k] : k, static_cast<int>(p), k);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [key, p, k] : order)
  {
    out.summaries.push_back(perProcess[p].grids[k]);
    out.process.push_back(p);
    out.local.push_back(k);
  }
  return out;
}

} // namespace slv
