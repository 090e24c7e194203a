set(classes
  vtkScanlineOverlapSource)

vtk_module_add_module(ScanlineVolume::Filters
  CLASSES ${classes})
