# The ParaView plugin: the VTK modules of the project, the "Scan-line Volume"
# representation (module ScanlineVolume::Representation, built here) and the
# server-manager XML (the representation, its extensions of ParaView's
# composite representations, the demo source and the k-d tree filter).
paraview_add_plugin(ScanlineVolume
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES
    ScanlineVolume::Rendering
    ScanlineVolume::Filters
    ScanlineVolume::Representation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  # The root's vtk_module_build already used the package name
  # "ScanlineVolume" (the project name), which is also this plugin's name and
  # so the default package here; the later PACKAGE wins.
  MODULE_ARGS PACKAGE ScanlineVolumePluginModules
  SERVER_MANAGER_XML
    ScanlineVolumeRepresentation.xml
    ScanlineVolumeSources.xml
    ScanlineVolumeFilters.xml
  XML_DOCUMENTATION OFF)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
