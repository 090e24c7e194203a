// Every user setting's range and default, once. The core's RenderSettings,
// the VTK mapper and ParaView representation (their clamping setters and
// initial values), the representation's XML (its defaults and range
// domains, generated from this file by cmake/ScanlineVolumeSettings.cmake)
// and scanline-render's options all read them here.
//
// VTK-free and constexpr only: the Rendering module installs this header
// beside its own, for the mapper's public header.
#pragma once

namespace slv
{

/// A setting's valid range [lo, hi] and its default. `name` is the VTK
/// property (vtkScanlineVolumeMapper's Set/Get pair and the ParaView
/// property of the same name).
template<typename T>
struct Setting
{
  const char* name;
  T lo, hi, byDefault;
  /// v clamped into [lo, hi], as vtkSetClampMacro does.
  constexpr T clamp(T v) const { return v < lo ? lo : (v > hi ? hi : v); }
};

namespace settings
{
// The table below is read by CMake too (one setting a line, in this exact
// form: Setting<type> id{ "Name", lo, hi, default };).
// clang-format off
/// Overlapping grids (slv::OverlapPolicy): Average, Priority, Sum.
inline constexpr Setting<int> overlapPolicy{ "OverlapPolicy", 0, 2, 0 };
/// Who wins under Priority (slv::PriorityRule): FinestCell, BlockOrder.
inline constexpr Setting<int> priorityRule{ "PriorityRule", 0, 1, 0 };
/// Early ray termination; 1 composites every segment.
inline constexpr Setting<double> earlyTerminationOpacity{ "EarlyTerminationOpacity", 0.0, 1.0, 0.99 };
/// Pixels per ray in each direction of still renders.
inline constexpr Setting<double> imageSampleDistance{ "ImageSampleDistance", 1.0, 32.0, 1.0 };
/// The same for interactive renders (the ParaView representation's).
inline constexpr Setting<double> interactiveImageSampleDistance{ "InteractiveImageSampleDistance", 1.0, 32.0, 4.0 };
/// Scan-line threads; 0 takes all OpenMP offers.
inline constexpr Setting<int> numberOfThreads{ "NumberOfThreads", 0, 1024, 0 };
/// Entries of the sampled transfer function.
inline constexpr Setting<int> transferFunctionSamples{ "TransferFunctionSamples", 2, 65536, 4096 };
/// slv::IntegrationMethod: Homogeneous, PreIntegrated, Subdivided. The
/// default follows the accuracy study of Testing/Benchmarks.
inline constexpr Setting<int> integrationMethod{ "IntegrationMethod", 0, 2, 1 };
/// Homogeneous sub-steps per interval under Subdivided.
inline constexpr Setting<int> subdivisions{ "Subdivisions", 1, 1024, 8 };
/// Entries per axis of the pre-integration table.
inline constexpr Setting<int> preIntegrationTableSize{ "PreIntegrationTableSize", 16, 1024, 256 };
/// Triangles per quadrilateral face: 2 or 4 (a value below 3 means 2).
inline constexpr Setting<int> quadSplit{ "QuadSplit", 2, 4, 2 };
/// slv::BlendMode: Composite, Maximum, Minimum, Average intensity, Additive,
/// Isosurface, Slice.
inline constexpr Setting<int> blendMode{ "BlendMode", 0, 6, 0 };
/// Leave out the faces between cells the transfer function shows nowhere
/// (slv::EmptySpace): exact, so only benchmarks and tests turn it off.
inline constexpr Setting<int> emptySpaceSkipping{ "EmptySpaceSkipping", 0, 1, 1 };
/// Use an attached k-d tree (culling, previews).
inline constexpr Setting<int> useKdTree{ "UseKdTree", 0, 1, 1 };
/// -1 renders the cells; 0..64 draws the k-d tree's preview at that depth.
inline constexpr Setting<int> previewDepth{ "PreviewDepth", -1, 64, -1 };
/// The same for interactive renders (the ParaView representation's).
inline constexpr Setting<int> interactivePreviewDepth{ "InteractivePreviewDepth", -1, 64, -1 };
/// A preview node whose error term is at most this is drawn whole.
inline constexpr Setting<double> previewTolerance{ "PreviewTolerance", 0.0, 1e30, 0.0 };
/// Multi-component scalars (vtkScanlineVolumeMapper::VectorModeType, as
/// vtkSmartVolumeMapper's): -1 Disabled (component 0), 0 Magnitude, 1
/// Component. One-component arrays render as they are in every mode.
inline constexpr Setting<int> vectorMode{ "VectorMode", -1, 1, -1 };
/// The component rendered under VectorMode Component; a block whose array
/// has fewer renders its last one (with a warning).
inline constexpr Setting<int> vectorComponent{ "VectorComponent", 0, 1023, 0 };
/// The component of a separate opacity array that gives the opacity: -1, or
/// any component at or beyond the array's count, is its magnitude (as
/// ParaView's Opacity Component menu lists Magnitude after the components).
inline constexpr Setting<int> opacityArrayComponent{ "OpacityArrayComponent", -1, 1023, 0 };
/// The ParaView representation's colour mapping, as stock Volume's: Map
/// Scalars (off: 2- and 4-component arrays are dependent components, see
/// vtkScanlineVolumeMapper), Multi Components Mapping (dependent components
/// with Map Scalars on) and Use Separate Opacity Array.
inline constexpr Setting<int> mapScalars{ "MapScalars", 0, 1, 1 };
inline constexpr Setting<int> multiComponentsMapping{ "MultiComponentsMapping", 0, 1, 0 };
inline constexpr Setting<int> useSeparateOpacityArray{ "UseSeparateOpacityArray", 0, 1, 0 };
/// Colour embedded surfaces by their RGB(A) point scalars.
inline constexpr Setting<int> surfaceScalarVisibility{ "SurfaceScalarVisibility", 0, 1, 1 };
/// The ParaView representation's restrict box: on/off, and each component
/// of its position and scale (the box is [position, position + scale]).
inline constexpr Setting<int> useRestrictBox{ "UseRestrictBox", 0, 1, 0 };
inline constexpr Setting<double> restrictBoxPosition{ "RestrictBoxPosition", -1e30, 1e30, 0.0 };
inline constexpr Setting<double> restrictBoxScale{ "RestrictBoxScale", -1e30, 1e30, 1.0 };
/// Scale the opacity by a function of the gradient magnitude (the volume
/// property's GradientOpacity).
inline constexpr Setting<int> useGradientOpacity{ "UseGradientOpacity", 0, 1, 0 };
/// ParaView's Volume cropping: the box CroppingOrigin + DataBounds * CroppingScale.
inline constexpr Setting<int> useCropping{ "UseCropping", 0, 1, 0 };
inline constexpr Setting<double> croppingOrigin{ "CroppingOrigin", -1e30, 1e30, 0.0 };
inline constexpr Setting<double> croppingScale{ "CroppingScale", -1e30, 1e30, 1.0 };
// clang-format on

/// QuadSplit takes 2 or 4: a value below 3 means 2, any other 4.
constexpr int snapQuadSplit(int n)
{
  return n < 3 ? 2 : 4;
}

} // namespace settings
} // namespace slv
