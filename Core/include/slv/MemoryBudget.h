// What a frame will allocate, and what the process may still allocate: a
// frame that cannot fit is refused with both numbers before anything is
// allocated, instead of taking the host process (ParaView, pvserver) down.
#pragma once

#include "slv/Grid.h"

#include <cstddef>
#include <vector>

namespace slv
{
struct RenderSettings;

/// The bytes a frame of these grids at width x height allocates at least:
/// per vertex its screen position, projection flag and scalar (and gradient
/// or colour when the frame uses them), per triangle its Y-bucket entries
/// and culling flag, per pixel the RGBA image (and the depth profile's
/// offsets). Per-thread scratch grows with what a scan-line holds and is
/// not counted.
std::size_t frameBytes(
  const std::vector<const Grid*>& grids, int width, int height, const RenderSettings& settings);

/// The bytes a scene block of `points` points, `cells` cells and `faces`
/// face triangles takes once built (coordinates, scalars, faces, cell data).
std::size_t blockBytes(std::size_t points, std::size_t cells, std::size_t faces);

/// What this process may still allocate: the smaller of the system's
/// available memory (MemAvailable in /proc/meminfo) and what the
/// address-space limit (ulimit -v, in /proc/self/limits) leaves above the
/// process's current size (/proc/self/statm). SIZE_MAX where neither is known.
std::size_t allocatableBytes();

} // namespace slv
