# The "Scan-line Volume" representation: a vtkPVDataRepresentation holding a
# plain vtkVolume with vtkScanlineVolumeMapper (see the class documentation).
vtk_module_add_module(ScanlineVolume::Representation
  CLASSES vtkScanlineVolumeRepresentation)
