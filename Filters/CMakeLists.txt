set(classes
  vtkScanlineBlockSource
  vtkScanlineKdTreeFilter
  vtkScanlineOverlapSource
  vtkScanlineShuttleSource)

vtk_module_add_module(ScanlineVolume::Filters
  CLASSES ${classes})
