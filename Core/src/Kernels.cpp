#include "Kernels.h"

#include <algorithm>

namespace slv
{
namespace
{
/// Is some point of box b on the clipped side of plane p?
bool cuts(const Plane& p, const Box& b)
{
  for (int k = 0; k < 8; ++k)
    if (!(dot(b.corner(k) - p.origin, p.normal) >= 0))
      return true;
  return false;
}
} // namespace

bool Effects::hidden(const Grid& g) const
{
  if (g.nanCells)
    return !nanShown;
  return g.surface && (blend != BlendMode::Composite || !g.surface->visible());
}

bool Effects::hidden(const GridSummary& g) const
{
  if (g.nanCells)
    return !nanShown;
  return g.surface && (blend != BlendMode::Composite || !g.surfaceVisible);
}

Effects Effects::of(const std::vector<GridSummary>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& settings, const double* depthLimit)
{
  Effects e;
  e.perspective = !xf.isParallel();
  e.blend = settings.blend;
  e.nanShown = tf.nan.sigma > 0 && (e.blend == BlendMode::Composite || e.blend == BlendMode::Slice);
  std::vector<Box> bounds; // of the volume grids
  Box all;                 // of everything drawn
  bool gradients = false;
  for (const GridSummary& g : grids)
  {
    if (e.hidden(g))
      continue;
    all.add(g.bounds);
    if (g.surface)
    {
      e.surfaces = true; // a surface needs no inside/outside state: not in `bounds`
      continue;
    }
    e.cellScalars = e.cellScalars || g.cellScalars;
    e.pointScalars = e.pointScalars || !g.cellScalars;
    e.colourFields = e.colourFields || g.colourSource != ColourSource::Scalars;
    gradients = gradients || g.gradients;
    bounds.push_back(g.bounds);
  }
  // Grids whose closed bounds touch may share faces: they take the generic
  // kernel, whose per-grid state orders coincident crossings safely.
  for (std::size_t a = 0; a < bounds.size() && !e.overlap; ++a)
    for (std::size_t b = a + 1; b < bounds.size() && !e.overlap; ++b)
      e.overlap = bounds[a].overlaps(bounds[b]);
  e.rayInterval = depthLimit != nullptr || (settings.crop && !settings.cropBox.contains(all));
  for (const Plane& p : settings.clipPlanes)
    e.rayInterval = e.rayInterval || cuts(p, all);
  e.method = resolvedIntegration(settings);
  const bool composite = e.blend == BlendMode::Composite;
  // Isosurfaces and slices are shaded by the field's gradient as the volume is.
  const bool surfaceLike = e.blend == BlendMode::Isosurface || e.blend == BlendMode::Slice;
  e.shade = (composite || surfaceLike) && gradients && shadingActive(settings);
  e.gradientOpacity = composite && gradients && gradientOpacityActive(settings);
  return e;
}

bool Effects::shadingActive(const RenderSettings& s)
{
  const Shading& sh = s.shading;
  return sh.enabled && !(sh.ambient == 1 && sh.diffuse == 0 && sh.specular == 0);
}

bool Effects::gradientOpacityActive(const RenderSettings& s)
{
  const auto& go = s.gradientOpacity.factors;
  return std::any_of(go.begin(), go.end(), [](float f) { return f != 1.0f; });
}

IntegrationMethod resolvedIntegration(const RenderSettings& s)
{
  if (s.integration != IntegrationMethod::PreIntegrated)
    return s.integration;
  if (s.overlap == OverlapPolicy::Sum)
    return IntegrationMethod::Subdivided;
  return s.preIntegration ? IntegrationMethod::PreIntegrated : IntegrationMethod::Homogeneous;
}

KernelKind chooseKernel(const Effects& e, const RenderSettings& settings)
{
  if (settings.genericKernel || e.rayInterval || e.colourFields)
    return KernelKind::Generic;
  if (e.blend == BlendMode::MaximumIntensity)
    return KernelKind::MaximumIntensity;
  if (e.blend == BlendMode::MinimumIntensity)
    return KernelKind::MinimumIntensity;
  // Point and cell scalars in one frame: the generic kernel, whose per-grid
  // state knows which a covering grid has.
  if (e.blend != BlendMode::Composite || e.overlap || (e.cellScalars && e.pointScalars) ||
      e.gradients() || e.surfaces || e.colourFields || e.method == IntegrationMethod::Subdivided)
    return KernelKind::Generic;
  const bool pre = e.method == IntegrationMethod::PreIntegrated;
  if (e.cellScalars)
  {
    if (e.perspective)
      return pre ? KernelKind::MinimalPerspectivePreIntegratedCells
                 : KernelKind::MinimalPerspectiveHomogeneousCells;
    return pre ? KernelKind::MinimalParallelPreIntegratedCells
               : KernelKind::MinimalParallelHomogeneousCells;
  }
  if (e.perspective)
    return pre ? KernelKind::MinimalPerspectivePreIntegrated
               : KernelKind::MinimalPerspectiveHomogeneous;
  return pre ? KernelKind::MinimalParallelPreIntegrated : KernelKind::MinimalParallelHomogeneous;
}

const char* kernelName(KernelKind k)
{
  switch (k)
  {
    case KernelKind::MinimalPerspectiveHomogeneous:
      return "minimal, perspective, homogeneous";
    case KernelKind::MinimalPerspectivePreIntegrated:
      return "minimal, perspective, pre-integrated";
    case KernelKind::MinimalParallelHomogeneous:
      return "minimal, parallel, homogeneous";
    case KernelKind::MinimalParallelPreIntegrated:
      return "minimal, parallel, pre-integrated";
    case KernelKind::MinimalPerspectiveHomogeneousCells:
      return "minimal, perspective, homogeneous, cell scalars";
    case KernelKind::MinimalPerspectivePreIntegratedCells:
      return "minimal, perspective, pre-integrated, cell scalars";
    case KernelKind::MinimalParallelHomogeneousCells:
      return "minimal, parallel, homogeneous, cell scalars";
    case KernelKind::MinimalParallelPreIntegratedCells:
      return "minimal, parallel, pre-integrated, cell scalars";
    case KernelKind::MaximumIntensity:
      return "maximum intensity";
    case KernelKind::MinimumIntensity:
      return "minimum intensity";
    case KernelKind::Generic:
    default:
      return "generic";
  }
}

} // namespace slv
