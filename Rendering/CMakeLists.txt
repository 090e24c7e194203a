set(classes
  vtkScanlineKdTreeBuilder
  vtkScanlineVolumeMapper)
set(private_classes
  vtkScanlineImageDrawer
  vtkScanlineSceneBuilder
  vtkScanlineSortFirst)

# Generated in this module's build folder, which is on its include path.
configure_file(vtkScanlineCompat.h.in "${CMAKE_CURRENT_BINARY_DIR}/vtkScanlineCompat.h" @ONLY)

vtk_module_add_module(ScanlineVolume::Rendering
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES vtkScanlineKdTreeArrays.cxx
  PRIVATE_HEADERS vtkScanlineKdTreeArrays.h "${CMAKE_CURRENT_BINARY_DIR}/vtkScanlineCompat.h")
# The core is static and private: it never appears in the installed interface.
vtk_module_link(ScanlineVolume::Rendering PRIVATE ScanlineVolumeCore)
