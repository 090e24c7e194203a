# What the two oracles (Reference, GroundTruth) share besides their
# methods: camera rays, box clipping, options, the transfer function, the
# blanking conventions, the leaf order and their tests' meshes. It includes
# no engine code (Rendering/, Core/), so that the oracles stay independent.
add_library(ScanlineOracleCommon STATIC
  OracleBoxClip.cxx
  OracleCellPresence.cxx
  OracleLeaves.cxx
  OraclePixelRays.cxx
  OracleTestMeshes.cxx
  OracleTransfer.cxx)
target_include_directories(ScanlineOracleCommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(ScanlineOracleCommon PUBLIC cxx_std_17)
set_target_properties(ScanlineOracleCommon PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ScanlineOracleCommon PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingVolume)
