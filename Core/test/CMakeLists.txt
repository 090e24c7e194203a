find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(CoreTests
  TestScreenTransform.cpp
  TestTransferTable.cpp
  TestStructuredGridBuilder.cpp
  TestUnstructuredGridBuilder.cpp
  TestScanConversion.cpp
  TestRenderer.cpp
  TestSortFirst.cpp
  TestKdTree.cpp
  TestCropAndCulling.cpp
  TestPreview.cpp
  TestIntegration.cpp
  TestStability.cpp
  TestKernels.cpp
  TestShading.cpp
  TestIsosurface.cpp
  TestSlice.cpp
  TestColourFields.cpp
  TestSurfaces.cpp
  TestPieceBatch.cpp
  TestNanCells.cpp
  TestDepthProfile.cpp
  TestCollapsedGridLines.cpp)
target_include_directories(CoreTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(CoreTests PRIVATE ScanlineVolumeCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(CoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
add_test(NAME Core.NoVtkIncludes
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/..
  -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreIsVtkFree.cmake)
