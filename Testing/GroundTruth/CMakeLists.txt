# Ground-truth volume integrator (tests and reports only): dense sampling of
# the dataset's own interpolant, independent of the engine and of Reference.
add_library(ScanlineGroundTruth STATIC vtkScanlineGroundTruth.cxx)
target_include_directories(ScanlineGroundTruth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ScanlineGroundTruth PUBLIC cxx_std_17)
set_target_properties(ScanlineGroundTruth PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ScanlineGroundTruth PUBLIC ScanlineOracleCommon
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::RenderingCore
  VTK::RenderingVolume)
