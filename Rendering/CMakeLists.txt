set(classes
  vtkScanlineKdTreeBuilder
  vtkScanlineVolumeMapper)
set(private_classes
  vtkScanlineImageDrawer
  vtkScanlineSceneBuilder
  vtkScanlineSortFirst)

vtk_module_add_module(ScanlineVolume::Rendering
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES vtkScanlineKdTreeArrays.cxx
  PRIVATE_HEADERS vtkScanlineKdTreeArrays.h)
# The core is static and private: it never appears in the installed interface.
vtk_module_link(ScanlineVolume::Rendering PRIVATE ScanlineVolumeCore)
