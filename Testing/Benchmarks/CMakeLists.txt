# Benchmarks (not tests): built with the project, run by the scripts here.
add_executable(scanline-bench scanline-bench.cxx)
target_link_libraries(scanline-bench PRIVATE ScanlineVolume::Rendering ScanlineVolume::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore
  VTK::RenderingVolume VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS scanline-bench MODULES VTK::RenderingOpenGL2)
