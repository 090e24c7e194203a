# The report scenes (real data, demo grids, transfer functions, cameras),
# shared by the report tools and the tests that check the same claims.
add_library(ScanlineReportScenes STATIC ScanlineReportScenes.cxx)
target_include_directories(ScanlineReportScenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ScanlineReportScenes PUBLIC cxx_std_17)
target_compile_definitions(ScanlineReportScenes PRIVATE SCANLINE_DATA_DIR="${SCANLINE_DATA_DIR}")
set_target_properties(ScanlineReportScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ScanlineReportScenes PUBLIC VTK::CommonCore VTK::CommonDataModel
  VTK::RenderingCore VTK::RenderingVolume
  PRIVATE ScanlineVolume::Filters VTK::CommonSystem VTK::FiltersCore VTK::FiltersExtraction
  VTK::FiltersGeneral VTK::IOLegacy VTK::IOParallel VTK::IOXML)
