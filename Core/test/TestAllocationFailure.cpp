// Running out of memory (case 11 of Testing/Stability.md). This executable
// replaces the global operator new with one that can be told to fail the
// n-th allocation from now on (an injected allocator), then renders the same
// scenes with every n up to the frame's allocation count, on 1 and 2
// threads: the frame must never crash or leak an exception (one escaping an
// OpenMP thread would terminate the host process), and must come back either
// complete and bitwise equal to an undisturbed frame, or empty with
// RenderStats::outOfMemory. A frame too large for the process's memory is
// refused before anything is allocated, with both sizes.
#include "CoreTestUtil.h"
#include "slv/MemoryBudget.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace
{
/// Allocations left before one fails; negative: never fail.
std::atomic<long> gAllocationsLeft{ -1 };
/// Allocations made while counting.
std::atomic<long> gAllocations{ 0 };

void* allocate(std::size_t n)
{
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (gAllocationsLeft.load(std::memory_order_relaxed) >= 0 &&
      gAllocationsLeft.fetch_sub(1, std::memory_order_relaxed) == 0)
  {
    gAllocationsLeft.store(-1, std::memory_order_relaxed); // one failure per frame
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(n ? n : 1))
    return p;
  throw std::bad_alloc();
}
} // namespace

void* operator new(std::size_t n)
{
  return allocate(n);
}
void* operator new[](std::size_t n)
{
  return allocate(n);
}
// The nothrow forms too (std::stable_sort's buffer uses them): every
// operator new here must pair with the operator delete here.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try
  {
    return allocate(n);
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try
  {
    return allocate(n);
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}
void operator delete(void* p) noexcept
{
  std::free(p);
}
void operator delete[](void* p) noexcept
{
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}

using namespace slv;
using namespace slvtest;

namespace
{
struct Frame
{
  Image image;
  RenderStats stats;
};

Frame render(const std::vector<const Grid*>& grids, const RenderSettings& rs, long failAt)
{
  Frame f;
  Camera c = orthoCamera();
  c.position = { 2, 3, 9 };
  ScreenTransform xf(c, 40, 32, 40, 32, { 0, 0, 0 });
  const TransferTable tf = linearExtinction();
  gAllocations = 0;
  gAllocationsLeft = failAt;
  Renderer().render(grids, xf, tf, rs, nullptr, f.image, f.stats);
  gAllocationsLeft = -1;
  return f;
}
} // namespace

TEST(AllocationFailure, EveryFailingAllocationGivesTheFrameOrNothing)
{
  // Two overlapping grids, one structured and one of tetrahedra, so that
  // the generic kernel, the near clip and both builders' faces all run.
  Grid a = boxGrid(
    { -0.6, -0.6, -0.6 }, { 0.4, 0.4, 0.4 }, 5, [](const Vec3& p) { return 0.5 + 0.3 * p.x; });
  Grid b = kuhnTets({ -0.3, -0.3, -0.3 }, { 0.6, 0.6, 0.6 }, 3, 0.0, 1,
    [](const Vec3& p) { return 0.4 + 0.2 * p.y; });
  const std::vector<const Grid*> grids{ &a, &b };
  for (int threads : { 1, 2 })
    for (bool generic : { false, true })
    {
      RenderSettings rs;
      rs.threads = threads;
      rs.genericKernel = generic;
      const Frame whole = render(grids, rs, -1);
      ASSERT_FALSE(whole.stats.outOfMemory);
      ASSERT_FALSE(whole.image.rgba.empty());
      const long count = gAllocations;
      ASSERT_GT(count, 10);
      int refused = 0;
      for (long k = 0; k <= count; ++k)
      {
        const Frame f = render(grids, rs, k);
        if (f.stats.outOfMemory)
        {
          ++refused;
          EXPECT_TRUE(f.image.rgba.empty()) << "allocation " << k;
          EXPECT_EQ(f.image.width, 0) << "allocation " << k;
        }
        else
          EXPECT_EQ(f.image.rgba, whole.image.rgba) << "allocation " << k;
      }
      std::printf("%d thread(s), %s kernel: %ld allocations per frame, each failed in turn: %d "
                  "frames came back empty, the others whole\n",
        threads, generic ? "generic" : "specialised", count, refused);
      EXPECT_GT(refused, count / 2) << "most failures must reach the frame";
    }
}

TEST(AllocationFailure, AFrameTooLargeIsRefusedBeforeAnythingIsAllocated)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4);
  Camera c = orthoCamera();
  // 2^17 x 2^17 pixels of 16 bytes: 256 GiB for the image alone.
  const int n = 1 << 17;
  ScreenTransform xf(c, n, n, n, n, { 0, 0, 0 });
  const TransferTable tf = linearExtinction();
  RenderSettings rs;
  Image im;
  RenderStats st;
  gAllocations = 0;
  Renderer().render({ &g }, xf, tf, rs, nullptr, im, st);
  const long made = gAllocations;
  EXPECT_TRUE(st.outOfMemory);
  EXPECT_GE(st.memoryNeeded, std::size_t(16) << 34);
  EXPECT_LT(st.memoryAvailable, st.memoryNeeded);
  EXPECT_TRUE(im.rgba.empty());
  EXPECT_EQ(im.width, 0);
  EXPECT_LT(made, 16) << "the refusal comes before the frame's buffers";
  std::printf("refused: needs %zu MiB, %zu MiB allocatable\n", st.memoryNeeded >> 20,
    st.memoryAvailable >> 20);
  EXPECT_EQ(frameBytes({ &g }, 10, 10, rs) > frameBytes({ &g }, 5, 5, rs), true);
}
