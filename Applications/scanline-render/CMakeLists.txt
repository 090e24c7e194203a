# scanline-render: the command-line renderer (offscreen, needs an X server).
if(NOT TARGET VTK::jsoncpp)
  # VTK's bundled jsoncpp parses the ParaView preset files.
  find_package(VTK REQUIRED COMPONENTS jsoncpp)
endif()
find_package(X11 QUIET)

add_executable(scanline-render
  main.cxx
  Options.cxx
  Options.h
  OptionTable.cxx
  OptionTable.h
  Usage.cxx
  ValueParsing.cxx
  ValueParsing.h
  EnumNames.cxx
  EnumNames.h
  ToolSettings.h
  DataLoading.cxx
  DataLoading.h
  TransferFunction.cxx
  TransferFunction.h
  Diagnostics.cxx
  Diagnostics.h)

target_link_libraries(scanline-render
  PRIVATE
    ScanlineVolume::Rendering
    ScanlineVolume::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::CommonSystem
    VTK::RenderingCore
    VTK::RenderingVolume
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle
    VTK::IOXML
    VTK::IOLegacy
    VTK::IOParallel
    VTK::IOExodus
    VTK::IOImage
    VTK::jsoncpp
    VTK::vtksys)

# slv/Settings.h: the settings' ranges and defaults (header only).
target_include_directories(scanline-render PRIVATE
  $<TARGET_PROPERTY:ScanlineVolumeCore,INTERFACE_INCLUDE_DIRECTORIES>)

if(X11_FOUND)
  # Lets the tool report a missing X server instead of VTK aborting.
  target_link_libraries(scanline-render PRIVATE X11::X11)
  target_compile_definitions(scanline-render PRIVATE SCANLINE_HAVE_X11)
endif()

vtk_module_autoinit(
  TARGETS scanline-render
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

install(TARGETS scanline-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
