# vtkScanlineBlockSelection: ParaView's block selectors (Multiblock
# Inspector) on a data tree, for the representation and VTK applications.
set(classes
  vtkScanlineBlockSelection
  vtkScanlineKdTreeBuilder
  vtkScanlineVolumeMapper)
# One job each: the mapper's scene across frames, the sampled transfer
# function, the k-d tree preview, VTK's frame description turned into the
# core's, drawing the image, drawing depth profiles inside depth peeling, adapting blocks to core grids, sort-first.
set(private_classes
  vtkScanlineDepthPeelingDrawer
  vtkScanlineFrameSettings
  vtkScanlineImageDrawer
  vtkScanlinePreviewCache
  vtkScanlineScene
  vtkScanlineSceneBuilder
  vtkScanlineSortFirst
  vtkScanlineTransferTables)

# Generated in this module's build folder, which is on its include path.
configure_file(vtkScanlineCompat.h.in "${CMAKE_CURRENT_BINARY_DIR}/vtkScanlineCompat.h" @ONLY)

vtk_module_add_module(ScanlineVolume::Rendering
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  NOWRAP_HEADERS vtkScanlineLeaves.h
  SOURCES vtkScanlineKdTreeArrays.cxx vtkScanlineVolumeMapperStatistics.cxx
  PRIVATE_HEADERS vtkScanlineKdTreeArrays.h vtkScanlineVolumeMapperInternals.h
    "${CMAKE_CURRENT_BINARY_DIR}/vtkScanlineCompat.h")
# The one table of settings' ranges and defaults (VTK-free, constexpr only)
# is part of the mapper's public interface: installed beside its header.
vtk_module_include(ScanlineVolume::Rendering
  PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/Core/include>")
vtk_module_install_headers(FILES "${PROJECT_SOURCE_DIR}/Core/include/slv/Settings.h"
  SUBDIR slv)
# The core is static and private: it never appears in the installed interface.
vtk_module_link(ScanlineVolume::Rendering PRIVATE ScanlineVolumeCore)
