// What the fuzz targets make of their bytes (Testing/Stability.md case 9).
// Each choice's "no input left" value (0, false) turns its feature off, so
// that an input written for an older harness renders as before; new choices
// are read after the old ones.
#pragma once

#include "slv/Grid.h"
#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/TransferTable.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cstdint>
#include <vector>

namespace slvfuzz
{

/// How large the inputs may be. The defaults are the sizes the regressions
/// in Core/fuzz/regressions were found at (they keep their meaning only
/// under them); large() reaches what the defaults cannot: grids of hundreds
/// of points, images wider than the 24 pixels a band of scan-lines and the
/// active lists are tested at.
struct Limits
{
  int latticeSide = 5;    ///< points along each structured direction
  int wrongPoints = 130;  ///< a wrong point count, up to this
  int points = 40;        ///< unstructured points
  int cells = 24;         ///< unstructured cells
  int surfacePoints = 24; ///< embedded surface points
  int surfaceTriangles = 16;
  int image = 24; ///< image width and height
  /// Structured points mostly on a jittered lattice rather than anywhere.
  bool lattices = false;
  static Limits large() { return { 8, 600, 400, 200, 100, 64, 96, true }; }
};

double anyDouble(FuzzedDataProvider& in);
float anyScalar(FuzzedDataProvider& in);
slv::Vec3 anyPoint(FuzzedDataProvider& in);
slv::Vec3 anyColour(FuzzedDataProvider& in);
/// Points of a lattice of dims[0] x dims[1] x dims[2], any spacing and
/// origin, each moved by up to a quarter cell or not at all: valid cells.
void latticePoints(
  FuzzedDataProvider& in, const std::array<int, 3>& dims, std::vector<slv::Vec3>& points);
/// Lines collapsed, folded or seamed as real CFD grids keep them.
void collapseLines(FuzzedDataProvider& in, slv::StructuredInput& s);
/// A structured grid through the builder; its NaN cells into `nan` when it
/// has any; its input into `keep` when given.
slv::Grid structured(FuzzedDataProvider& in, const Limits& limits, std::vector<slv::Grid>& nan,
  slv::StructuredInput* keep = nullptr);
/// An unstructured grid of any cell shapes and point IDs, through the builder.
slv::Grid unstructured(FuzzedDataProvider& in, const Limits& limits, std::vector<slv::Grid>& nan);
/// An embedded surface through its builder (aborts if the builder's
/// verdict on the input is wrong), with any material.
slv::Grid surface(FuzzedDataProvider& in, const Limits& limits);
slv::Shading anyShading(FuzzedDataProvider& in);
slv::GradientOpacity anyGradientOpacity(FuzzedDataProvider& in);
slv::Vec3 anyDirection(FuzzedDataProvider& in);

/// Every pixel there and in [0, 1], or abort.
void checkImage(const slv::Image& img, const slv::ScreenTransform& xf, const char* what);
/// Where the build has OpenMP: 2 and 3 threads share the scan-lines and
/// must give one thread's bits, or abort.
void checkThreads(const std::vector<const slv::Grid*>& grids, const slv::ScreenTransform& xf,
  const slv::TransferTable& tf, const slv::RenderSettings& rs, const std::vector<double>& depth,
  const slv::Image& img);

/// Empty-space skipping (slv::EmptySpace), under a feature table made from
/// `tf` (zero below its largest extinction), must not change a bit of a
/// frame whose inside/outside walks found no contradiction; with
/// contradictions (tangled cells) the frame must still be sound. Aborts
/// otherwise.
void checkEmptySpace(const std::vector<const slv::Grid*>& grids, const slv::ScreenTransform& xf,
  const slv::TransferTable& tf, const slv::RenderSettings& rs, const std::vector<double>& depth);

/// The renderer's target: one frame from the bytes, under every check.
int fuzzFrame(const std::uint8_t* data, std::size_t size, const Limits& limits);
/// The k-d tree's target (FuzzKdTree.cpp).
int fuzzKdTree(const std::uint8_t* data, std::size_t size);

} // namespace slvfuzz
