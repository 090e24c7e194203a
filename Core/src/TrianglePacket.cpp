#include "slv/TrianglePacket.h"

#include "WireFormat.h"

namespace slv
{
namespace
{
constexpr std::uint32_t kMagic = 0x50564c53; // "SLVP"
constexpr std::uint32_t kVersion = 2;
} // namespace

using wire::put;
using wire::putArray;
using wire::putValue;
using wire::Reader;

void TrianglePacket::clear()
{
  screen.clear();
  q.clear();
  gradients.clear();
  colours.clear();
  triangles.clear();
  cells.clear();
}

void TrianglePacket::serialize(std::vector<unsigned char>& out) const
{
  out.clear();
  putValue(out, kMagic);
  putValue(out, kVersion);
  putArray(out, screen);
  putArray(out, q);
  putArray(out, gradients);
  putArray(out, colours);
  putArray(out, triangles);
  putValue(out, static_cast<std::uint64_t>(cells.size()));
  for (const PacketCells& c : cells)
  {
    putValue(out, c.grid);
    putValue(out, c.count);
    putArray(out, c.size);
    putArray(out, c.scalar);
    putArray(out, c.colour);
  }
}

bool TrianglePacket::deserialize(
  const unsigned char* data, std::size_t size, std::size_t grids, std::string& error)
{
  clear();
  const auto fail = [&](const char* why)
  {
    clear();
    error = why;
    return false;
  };
  if (!data && size)
    return fail("no data");
  Reader in{ data, size };
  std::uint32_t magic = 0, version = 0;
  if (!in.value(magic) || magic != kMagic)
    return fail("not a triangle packet");
  if (!in.value(version) || version != kVersion)
    return fail("triangle packet of another version");
  if (!in.array(screen) || !in.array(q) || !in.array(gradients) || !in.array(colours) ||
      !in.array(triangles))
    return fail("truncated triangle packet");
  const std::size_t nv = screen.size();
  if (q.size() != nv || (!gradients.empty() && gradients.size() != nv) ||
      (!colours.empty() && colours.size() != nv))
    return fail("triangle packet with per-vertex arrays of different lengths");
  std::uint64_t tables = 0;
  if (!in.value(tables) || tables > grids)
    return fail("triangle packet with more cell tables than grids");
  cells.resize(static_cast<std::size_t>(tables));
  std::vector<std::int64_t> tableOf(grids, -1);
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    PacketCells& c = cells[k];
    if (!in.value(c.grid) || !in.value(c.count) || !in.array(c.size) || !in.array(c.scalar) ||
        !in.array(c.colour))
      return fail("truncated triangle packet");
    if (c.grid >= grids || tableOf[c.grid] >= 0)
      return fail("triangle packet with a bad cell table");
    if ((!c.size.empty() && c.size.size() != c.count) ||
        (!c.scalar.empty() && c.scalar.size() != c.count) ||
        (!c.colour.empty() && c.colour.size() != c.count))
      return fail("triangle packet with a cell table of the wrong length");
    tableOf[c.grid] = static_cast<std::int64_t>(k);
  }
  if (in.left)
    return fail("triangle packet with trailing bytes");
  for (const PacketTriangle& t : triangles)
  {
    if (t.v[0] >= nv || t.v[1] >= nv || t.v[2] >= nv || t.grid >= grids)
      return fail("triangle packet with an index out of range");
    const std::int64_t table = tableOf[t.grid];
    const std::int64_t count = table < 0 ? 0 : cells[static_cast<std::size_t>(table)].count;
    for (std::int32_t c : { t.cellPos, t.cellNeg })
      if (c < -1 || c >= count)
        return fail("triangle packet with a cell out of range");
  }
  return true;
}

} // namespace slv
