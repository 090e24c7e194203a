# The ParaView plugin. It packages the VTK modules for now; the "Scan-line
# Volume" representation and its server-manager XML come with the plugin issue.
paraview_add_plugin(ScanlineVolume
  VERSION "${PROJECT_VERSION}"
  MODULES ScanlineVolume::Rendering ScanlineVolume::Filters
  XML_DOCUMENTATION OFF)
