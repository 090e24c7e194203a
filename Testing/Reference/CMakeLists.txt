# Independent brute-force reference integrator: shares no code with the engine
# so that tests comparing the two are meaningful.
add_library(ScanlineReference STATIC vtkScanlineReference.cxx)
target_include_directories(ScanlineReference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ScanlineReference PUBLIC cxx_std_17)
set_target_properties(ScanlineReference PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ScanlineReference PUBLIC ScanlineOracleCommon
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::RenderingCore
  VTK::RenderingVolume)
