# The "Scan-line Volume" representation: a vtkPVDataRepresentation holding a
# plain vtkVolume with vtkScanlineVolumeMapper (see the class documentation),
# and its client-side proxy class.
vtk_module_add_module(ScanlineVolume::Representation
  CLASSES
    vtkScanlineVolumeRepresentation
    vtkSMScanlineVolumeRepresentationProxy)
