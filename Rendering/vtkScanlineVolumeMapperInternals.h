// The state vtkScanlineVolumeMapper keeps between frames, each part in the
// class that owns its job (private to the mapper's sources).
#ifndef vtkScanlineVolumeMapperInternals_h
#define vtkScanlineVolumeMapperInternals_h

#include "vtkScanlineVolumeMapper.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkSmartPointer.h"

#include "vtkScanlineDepthPeelingDrawer.h"
#include "vtkScanlineImageDrawer.h"
#include "vtkScanlinePreviewCache.h"
#include "vtkScanlineScene.h"
#include "vtkScanlineSortFirst.h"
#include "vtkScanlineTransferTables.h"

#include "slv/Renderer.h"

#include <array>
#include <string>

struct vtkScanlineVolumeMapper::Internals
{
  vtkNew<vtkScanlineScene> Scene;     ///< grids, k-d tree, gradients, materials
  vtkScanlineTransferTables Transfer; ///< sampled transfer function, pre-integration
  vtkScanlinePreviewCache Preview;    ///< the k-d tree preview's grid
  slv::EmptySpace EmptySpace;         ///< faces the transfer function lets frames leave out
  double LastEmptySpaceBuildTime = 0;
  vtkNew<vtkScanlineImageDrawer> Display;
  vtkNew<vtkScanlineDepthPeelingDrawer> Peeling; ///< inside VTK's dual depth peeling
  bool PeelingReady = false;                     ///< this frame's depth profile is uploaded
  vtkNew<vtkScanlineSortFirst> SortFirst;        ///< parallel frames (SetController)
  /// The volume's matrix (vtkProp3D::GetMatrix, row-major) of the last frame
  /// that had a valid one; GetBounds builds the scene with it too.
  std::array<double, 16> Matrix = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  double GlobalBounds[6] = { 0, -1, 0, -1, 0, -1 }; ///< all processes' (parallel)
  slv::Image Image;
  /// The last frame's statistics: every statistic getter reads them here.
  slv::RenderStats Stats;

  vtkSmartPointer<vtkProperty> SurfaceProperty;
  vtkSmartPointer<vtkCompositeDataDisplayAttributes> Attributes;

  // One warning per cause, not one per frame.
  int PreviewBuild = -1; ///< the scene build PreviewWarned and Preview belong to
  bool PreviewWarned = false;
  /// The last rendered property's IndependentComponents was off: 2- and
  /// 4-component arrays colour by their own components (GetBounds builds
  /// the scene as the last render did, so the two never rebuild in turn).
  bool DependentComponents = false;
  bool WarnedParallelDepth = false, WarnedParallelPreview = false, WarnedParallelPeeling = false;
  int WarnedSurfaceBlend = -1; ///< the blend mode last warned about
  std::string WarnedProperty;  ///< the volume property's last warning, said once
};

#endif
