# libFuzzer target of the VTK adapter layer (datasets and k-d tree field
# data built from the bytes), added by the root CMakeLists.txt with
# SCANLINE_BUILD_FUZZERS, which instruments the whole build. ctest replays
# regressions/ in every build through FuzzVtkReplay (Testing/CMakeLists.txt).
add_executable(scanline-fuzz-vtk FuzzVtkAdapter.cxx)
# Not ScanlineVolumeCore itself: the rendering module carries the core (and
# its headers), and a second copy here would be an ODR violation to ASan.
target_link_libraries(scanline-fuzz-vtk PRIVATE
  ScanlineVolume::Rendering ScanlineVolume::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_link_options(scanline-fuzz-vtk PRIVATE -fsanitize=fuzzer,address,undefined)
