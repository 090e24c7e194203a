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
  TestCollapsedGridLines.cpp
  TestEmptySpace.cpp)
target_include_directories(CoreTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(CoreTests PRIVATE ScanlineVolumeCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(CoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
add_test(NAME Core.NoVtkIncludes
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/..
  -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreIsVtkFree.cmake)
# Its own executable: it replaces the global operator new.
add_executable(CoreAllocationTests TestAllocationFailure.cpp)
target_include_directories(CoreAllocationTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(CoreAllocationTests PRIVATE ScanlineVolumeCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(CoreAllocationTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)

# The fuzz targets' regressions, replayed by ctest without libFuzzer (its
# FuzzedDataProvider.h comes with clang, which the host's set-up installs),
# with OpenMP: the targets then also check several threads against one.
# Named outside Core.*, which the single-threaded core stage selects and
# builds alone.
file(GLOB fuzz_provider_dirs /usr/lib/llvm-*/lib/clang/*/include)
find_path(SCANLINE_FUZZED_DATA_PROVIDER_DIR fuzzer/FuzzedDataProvider.h HINTS ${fuzz_provider_dirs})
if(SCANLINE_FUZZED_DATA_PROVIDER_DIR)
  # The header alone: clang's include directory would shadow gcc's own headers.
  configure_file(${SCANLINE_FUZZED_DATA_PROVIDER_DIR}/fuzzer/FuzzedDataProvider.h
    ${CMAKE_CURRENT_BINARY_DIR}/fuzz-include/fuzzer/FuzzedDataProvider.h COPYONLY)
  set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz)
  add_library(FuzzHarness STATIC
    ${fuzz_dir}/FuzzInputs.cpp ${fuzz_dir}/FuzzRenderer.cpp ${fuzz_dir}/FuzzKdTree.cpp)
  target_include_directories(FuzzHarness SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fuzz-include)
  target_link_libraries(FuzzHarness PUBLIC ScanlineVolumeCore)
  # target, its entry point, the test, its inputs
  foreach(replay
      FuzzReplay:FuzzMain:Fuzz.Regressions:regressions
      FuzzLargeReplay:FuzzLargeMain:Fuzz.LargeRegressions:regressions-large
      FuzzKdTreeReplay:FuzzKdTreeMain:Fuzz.KdTreeRegressions:regressions-kdtree)
    string(REPLACE ":" ";" parts ${replay})
    list(GET parts 0 target)
    list(GET parts 1 main)
    list(GET parts 2 test)
    list(GET parts 3 inputs)
    add_executable(${target} ${fuzz_dir}/${main}.cpp ${fuzz_dir}/ReplayMain.cpp)
    target_link_libraries(${target} PRIVATE FuzzHarness)
    add_test(NAME ${test} COMMAND ${target} ${fuzz_dir}/${inputs})
  endforeach()
else()
  message(STATUS "No fuzzer/FuzzedDataProvider.h (clang): the fuzz regressions are replayed by scripts/fuzz.sh only")
endif()
