// Which per-pixel kernel a frame runs: only the effects its scene calls for.
#pragma once

#include "slv/Grid.h"
#include "slv/GridSummary.h"
#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"

#include <vector>

namespace slv
{

/// What one frame's scene and settings call for, derived once per render.
/// An effect that is present but cannot change the image is not active: a
/// restrict box containing every grid, a clipping plane with every grid on
/// its kept side.
struct Effects
{
  bool overlap = false;      ///< two grids' bounds intersect: per-grid inside/outside tracking
  bool cellScalars = false;  ///< some volume grid has cell scalars
  bool pointScalars = false; ///< some volume grid has point scalars
  bool perspective = true;
  bool rayInterval = false; ///< a restrict box, clipping plane or depth buffer may cut rays
  BlendMode blend = BlendMode::Composite;
  /// Shading on, not neutral (ambient 1, diffuse and specular 0 change
  /// nothing), composite blending, and some grid has gradients.
  bool shade = false;
  /// A gradient opacity function that is not 1 everywhere, composite
  /// blending, and some grid has gradients.
  bool gradientOpacity = false;
  bool gradients() const { return shade || gradientOpacity; }
  /// Some embedded surface (Grid::surface) can show: visible, and Composite
  /// blending (the other blend modes draw no surfaces).
  bool surfaces = false;
  /// Some volume grid takes its colour from a field of its own
  /// (Grid::colourField), which the vertices carry like surface colours.
  bool colourFields = false;
  /// Cells of NaN values (Grid::nanCells) can show: the table's NaN entry
  /// is not transparent, and the blend mode is Composite or Slice (the
  /// others take extrema or crossings of the values, which NaN has not).
  bool nanShown = false;
  /// Do the vertices carry colours (FrameData::lit, cq)?
  bool colours() const { return surfaces || colourFields; }
  IntegrationMethod method = IntegrationMethod::Homogeneous; ///< after its fallbacks

  /// The settings' shading and gradient opacity can change the image (the
  /// scene must also have gradients).
  static bool shadingActive(const RenderSettings& s);
  static bool gradientOpacityActive(const RenderSettings& s);
  /// Is grid g left out of the frame: a surface that cannot show (fully
  /// transparent, or a blend mode other than Composite), or NaN cells that
  /// cannot (nanShown false)? Its triangles then never reach the
  /// Y-buckets, so that it changes nothing (nor the overlap policy's mix).
  bool hidden(const Grid& g) const;
  bool hidden(const GridSummary& g) const;
  /// From the summaries of all grids of the frame (GridSummary.h), held
  /// here or not: every process rendering a part of one image decides alike.
  static Effects of(const std::vector<GridSummary>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings, const double* depthLimit);
};

/// The kernels there are, each a template instance of the scan-line driver
/// (Renderer.cpp), eleven in all:
/// - MinimalKernel<Perspective, Method, CellScalars>, Perspective in {true,
///   false}, Method in {Homogeneous, PreIntegrated} and CellScalars in
///   {false, true}: Composite, no overlap, every grid's scalars per point
///   (or every grid's per cell), no ray interval. Nothing is checked per
///   fragment.
/// - ExtremumKernel<Max>, Max in {true, false}: maximum and minimum
///   intensity with no ray interval; no depth sort.
/// - Compositor, the generic kernel: every other combination, each effect
///   checked at run time (also forced by RenderSettings::genericKernel);
///   the only one that shades, draws embedded surfaces and colours by a
///   field of its own (Grid::colourField).
enum class KernelKind : int
{
  MinimalPerspectiveHomogeneous,
  MinimalPerspectivePreIntegrated,
  MinimalParallelHomogeneous,
  MinimalParallelPreIntegrated,
  MinimalPerspectiveHomogeneousCells,
  MinimalPerspectivePreIntegratedCells,
  MinimalParallelHomogeneousCells,
  MinimalParallelPreIntegratedCells,
  MaximumIntensity,
  MinimumIntensity,
  Generic
};

/// settings.integration after its fallbacks: under Sum, pre-integration
/// becomes Subdivided (a sum of media is not linear in one scalar); without
/// a table, Homogeneous.
IntegrationMethod resolvedIntegration(const RenderSettings& settings);

KernelKind chooseKernel(const Effects& e, const RenderSettings& settings);
const char* kernelName(KernelKind k);

} // namespace slv
