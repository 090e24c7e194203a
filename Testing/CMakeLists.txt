# Tests of the VTK layers. Core tests live in Core/test.
find_package(GTest REQUIRED)
include(GoogleTest)

# The test-only libraries (OracleCommon/, Reference/, GroundTruth/, Scenes/) are added by
# the root CMakeLists.txt, because the benchmark tools need them too; the
# tools and their smoke tests are in Benchmarks/CMakeLists.txt.

# Tests that open a render window need an X server: .ci/run wraps ctest in xvfb-run.
function(scanline_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SCANLINE_DATA_DIR="${SCANLINE_DATA_DIR}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900)
endfunction()

set(scanline_test_libs
  ScanlineVolume::Rendering ScanlineVolume::Filters ScanlineReference
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingVolume
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::FiltersSources VTK::FiltersGeneral
  VTK::IOXML VTK::IOImage VTK::IOLegacy VTK::IOParallel VTK::IOImage VTK::ParallelCore)

scanline_add_gtest(TestvtkScanlineVolumeMapper
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineVolumeMapper.cxx
  LIBS ${scanline_test_libs})
# The mapper's private classes that turn VTK's frame into the core's.
scanline_add_gtest(TestvtkScanlineFrameSettings
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineFrameSettings.cxx
  LIBS ${scanline_test_libs})
# vtkCamera's whole camera model: tiles, off-axis, explicit matrices, stereo.
scanline_add_gtest(TestvtkScanlineCamera
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineCamera.cxx
  LIBS ${scanline_test_libs})
# Multi-component scalars (VectorMode) and ghost cells.
scanline_add_gtest(TestvtkScanlineVectorsAndGhosts
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineVectorsAndGhosts.cxx
  LIBS ${scanline_test_libs})
# Dependent components (IndependentComponents off): direct RGBA, colour by component 0.
scanline_add_gtest(TestvtkScanlineDependentComponents
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineDependentComponents.cxx
  LIBS ${scanline_test_libs})
# ParaView's block selectors against an oracle on their paths.
# Translucent geometry and the volume in depth order (dual depth peeling).
scanline_add_gtest(TestvtkScanlineDepthPeelingDrawer
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineDepthPeelingDrawer.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestvtkScanlineBlockSelection
  SOURCES ${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx/TestvtkScanlineBlockSelection.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestvtkScanlineOverlapSource
  SOURCES ${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx/TestvtkScanlineOverlapSource.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestvtkScanlineKdTreeFilter
  SOURCES ${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx/TestvtkScanlineKdTreeFilter.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestvtkScanlineBlockSource
  SOURCES ${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx/TestvtkScanlineBlockSource.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestvtkScanlineShuttleSource
  SOURCES ${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx/TestvtkScanlineShuttleSource.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestRenderingAccuracy
  SOURCES Cxx/TestAnalytic.cxx Cxx/TestOverlap.cxx Cxx/TestAgainstReference.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestRealData
  SOURCES Cxx/TestRealData.cxx
  LIBS ${scanline_test_libs} ScanlineReportScenes)
scanline_add_gtest(TestBadInput
  SOURCES Cxx/TestBadInput.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestReferenceIntegrator
  SOURCES Reference/TestReferenceIntegrator.cxx
  LIBS ${scanline_test_libs})
scanline_add_gtest(TestIntegrationAccuracy
  SOURCES Cxx/TestIntegrationAccuracy.cxx
  LIBS ${scanline_test_libs} ScanlineGroundTruth ScanlineReportScenes)
scanline_add_gtest(TestGroundTruth
  SOURCES GroundTruth/TestGroundTruth.cxx
  LIBS ${scanline_test_libs} ScanlineGroundTruth)

# The command-line tool, end to end: each run must exit with status EXIT
# (0 unless given), print what PASS matches and nothing FAIL matches (by
# default, no VTK error or warning).
function(scanline_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 t "" "PASS;FAIL;EXIT" "ARGS")
  if(NOT DEFINED t_EXIT)
    set(t_EXIT 0)
  endif()
  if(NOT DEFINED t_FAIL)
    set(t_FAIL "ERROR: In|Warning: In")
  endif()
  add_test(NAME scanline-render.${name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:scanline-render> "-DARGS=${t_ARGS}"
      "-DPASS=${t_PASS}" "-DFAIL=${t_FAIL}" -DEXIT=${t_EXIT}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
endfunction()
# A multiblock whose second block lacks the array (a solid zone without the
# flow variables): one warning, the rest rendered, exit status 0.
scanline_cli_test(PartialArray
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/Data/partial_array/partial.vtm --array s --size 48x32 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/partial_array.png
  PASS "\"fragments\":[1-9].*\"grids\":1,.*1 of 2 blocks have no array 's'"
  FAIL "ERROR: In")
scanline_cli_test(DefaultScene
  ARGS --size 64x48 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/default.png
  PASS "\"fragments\":[1-9]")
scanline_cli_test(BluntFinPlot3D
  ARGS
    --xyz ${SCANLINE_DATA_DIR}/bluntfin/bluntfinxyz.bin --q ${SCANLINE_DATA_DIR}/bluntfin/bluntfinq.bin
    --plot3d-binary 1 --multigrid 0 --byte-count 0 --iblanking 0 --byte-order big --function 100
    --azimuth 30 --elevation 20 --size 80x60 --threads 2 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/bluntfin.png
  PASS "\"triangles\":231632,.*\"fragments\":[1-9].*\"stateErrors\":0")
scanline_cli_test(LegacyVtkTetrahedra
  ARGS ${SCANLINE_DATA_DIR}/post_tets/post.vtk --array Pressure
    --size 64x64 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/post.png
  PASS "\"fragments\":[1-9]")
# Isosurfaces of the overlap demo's field: something is drawn, by the generic kernel.
scanline_cli_test(BlendIsosurface
  ARGS --blend isosurface --iso-values 0.5,0.8 --size 64x48 --stats
  PASS "\"fragments\":[1-9].*\"blendMode\":5.*\"kernel\":\"generic\"")
# A vector (PLOT3D function 200, velocity): its magnitude, and a component.
foreach(mode IN ITEMS magnitude component:2)
  string(MAKE_C_IDENTIFIER "${mode}" mode_name)
  if(mode STREQUAL "magnitude")
    set(expect "\"vectorMode\":0,\"vectorComponent\":0,")
  else()
    set(expect "\"vectorMode\":1,\"vectorComponent\":2,")
  endif()
  scanline_cli_test(BluntFinVector_${mode_name}
    ARGS
      --xyz ${SCANLINE_DATA_DIR}/bluntfin/bluntfinxyz.bin --q ${SCANLINE_DATA_DIR}/bluntfin/bluntfinq.bin
      --plot3d-binary 1 --multigrid 0 --byte-count 0 --iblanking 0 --byte-order big --function 200
      --vector-mode ${mode} --size 40x30 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/bluntfin_${mode_name}.png
    PASS "\"fragments\":[1-9].*${expect}")
endforeach()
# The thesis-size shuttle scene, small (--demo-scale), with its default view.
scanline_cli_test(ShuttleDemo
  ARGS --demo shuttle --demo-scale 0.25 --size 64x48 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/shuttle.png
  PASS "\"fragments\":[1-9].*\"stateErrors\":0,.*\"grids\":9,.*\"input\":\"demo shuttle\",\"array\":\"Density\"")
# The k-d tree from the tool: culling with a restrict box, and a preview.
scanline_cli_test(KdTreeCrop
  ARGS --kdtree --leaf-threshold 64
    --crop -0.5,0.4,-0.6,0.3,-0.2,0.5 --size 64x48 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/crop.png
  PASS "\"fragments\":[1-9].*\"kdTreeInUse\":true.*\"culledTriangles\":[1-9]")
scanline_cli_test(PreviewDepth
  ARGS --preview-depth 4 --preview-tolerance 0.01 --size 64x48
    --stats -o ${CMAKE_CURRENT_BINARY_DIR}/preview.png
  PASS "\"kdTreeInUse\":true.*\"previewBoxes\":[1-9]")

# Integration methods from the tool.
scanline_cli_test(QuadSplit4
  ARGS --quad-split 4 --size 64x48 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/quad_split_4.png
  PASS "\"fragments\":[1-9].*\"stateErrors\":0.*\"quadSplit\":4")
foreach(method IN ITEMS preintegrated subdivided:4)
  string(MAKE_C_IDENTIFIER "${method}" method_name)
  scanline_cli_test(Integration_${method_name}
    ARGS --integration ${method} --size 64x48 --stats
      -o ${CMAKE_CURRENT_BINARY_DIR}/integration_${method_name}.png
    PASS "\"fragments\":[1-9].*\"integration\":\"(preintegrated|subdivided)\"")
endforeach()

# Blend modes and clipping planes from the tool: the kernel each one picks.
scanline_cli_test(DemoSurface
  ARGS --demo overlap --demo-surface --size 64x48 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/demo_surface.png
  PASS "\"grids\":4,\"surfaces\":1.*\"kernel\":\"generic\"")
scanline_cli_test(BlendMax
  ARGS --blend max --size 64x48 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/blend_max.png
  PASS "\"fragments\":[1-9].*\"blendMode\":1.*\"kernel\":\"maximum intensity\"")
scanline_cli_test(BlendSlice
  ARGS --blend slice --slice-plane 0,0,0,0.3,0.2,1
    --size 64x48 --stats -o ${CMAKE_CURRENT_BINARY_DIR}/blend_slice.png
  PASS "\"fragments\":[1-9].*\"blendMode\":6.*\"kernel\":\"generic\"")
scanline_cli_test(ClipPlane
  ARGS --clip-plane 0,0,0,1,0.2,0 --size 64x48 --stats
    -o ${CMAKE_CURRENT_BINARY_DIR}/clip_plane.png
  PASS "\"fragments\":[1-9].*\"clipPlanes\":1.*\"kernel\":\"generic\"")

# Bad usage: a clear message and exit status 2, never a crash.
foreach(bad IN ITEMS "--no-such-option" "--size;0x-3" "/no/such/file.vtu" "--overlap;median"
    "--blend;planar" "--iso-values;0.5" "--blend;isosurface;--iso-values;1,nan"
    "--clip-plane;0,0,0,0,0,0" "--slice-plane;0,0,0,0,0,1"
    "--blend;slice;--slice-plane;0,0,0,0,0,0" "--blend;slice;--slice-plane;0,0,0,1")
  string(MAKE_C_IDENTIFIER "${bad}" bad_name)
  add_test(NAME scanline-render.Rejects${bad_name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:scanline-render> "-DARGS=${bad}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExitCode2.cmake)
endforeach()
# --demo-scale: out of range, or without --demo shuttle; k-d tree options
# out of range, malformed, or without what they apply to.
foreach(bad IN ITEMS "--demo;shuttle;--demo-scale;9" "--demo-scale;0.5"
    "--crop;1,0,0,1,0,1" "--crop;0,1,0,1" "--crop;0,1,0,1,0,nan" "--leaf-threshold;8"
    "--preview-depth;65" "--preview-tolerance;0.1" "--kdtree;--leaf-threshold;0"
    "--integration;exact" "--integration;subdivided:0" "--preintegration-table;8"
    "--quad-split;3" "--vector-mode;length" "--vector-mode;component:1024")
  string(MAKE_C_IDENTIFIER "${bad}" bad_name)
  add_test(NAME scanline-render.Rejects${bad_name}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:scanline-render> "-DARGS=${bad}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExitCode2.cmake)
endforeach()

# Python: the plain-VTK example must render what the C++ tool renders.
if(SCANLINE_WRAP_PYTHON)
  add_test(NAME Examples.VtkPythonMatchesCli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Python/vtk_python_example_test.sh
      ${PROJECT_SOURCE_DIR} $<TARGET_FILE:scanline-render>
      ${CMAKE_BINARY_DIR}/${SCANLINE_PYTHON_DESTINATION}
      ${CMAKE_CURRENT_BINARY_DIR}/vtk_python_example ${Python3_EXECUTABLE})
  if(SCANLINE_WITH_PARAVIEW)
    find_program(SCANLINE_PVPYTHON_EXECUTABLE NAMES pvpython REQUIRED)
    add_test(NAME Examples.PvpythonBluntFinMatchesCli
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/${SCANLINE_PYTHON_DESTINATION}
        ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/Python/test_pvpython_example_matches_cli.py
        --source-dir ${PROJECT_SOURCE_DIR} --pvpython ${SCANLINE_PVPYTHON_EXECUTABLE}
        --plugin $<TARGET_FILE:ScanlineVolume> --cli $<TARGET_FILE:scanline-render>
        --data ${SCANLINE_DATA_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/pvpython_example)
    set_tests_properties(Examples.PvpythonBluntFinMatchesCli PROPERTIES TIMEOUT 300)
    add_test(NAME Examples.PvpythonOverlapVersusStockVolume
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Python/overlap_vs_volume_test.sh
        ${SCANLINE_PVPYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ScanlineVolume>
        $<TARGET_FILE:scanline-render> ${Python3_EXECUTABLE}
        ${CMAKE_CURRENT_BINARY_DIR}/overlap_vs_volume)
    set_tests_properties(Examples.PvpythonOverlapVersusStockVolume PROPERTIES TIMEOUT 300)
  endif()
  add_test(NAME Python.ImportPackage
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/${SCANLINE_PYTHON_DESTINATION}
      ${Python3_EXECUTABLE} -c "from scanlinevolume import vtkScanlineVolumeMapper, vtkScanlineOverlapSource; m = vtkScanlineVolumeMapper(); m.SetImageSampleDistance(-5); assert m.GetImageSampleDistance() == 1.0; print('ok', m.GetClassName())")
  set_tests_properties(Python.ImportPackage PROPERTIES PASS_REGULAR_EXPRESSION "ok vtkScanlineVolumeMapper")
endif()

# The installed package serves a plain VTK application (not under sanitizers:
# the consumer would need their runtime too).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME Install.PlainVtkApplication
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Install/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DGENERATOR=${CMAKE_GENERATOR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/Install/InstallAndConsume.cmake)
  set_tests_properties(Install.PlainVtkApplication PROPERTIES TIMEOUT 300)
endif()

# The VTK adapter's fuzz target (Fuzz/, libFuzzer with SCANLINE_BUILD_FUZZERS)
# replays its regressions here without libFuzzer, in every build; its
# FuzzedDataProvider.h comes with clang, found as Core/test finds it.
file(GLOB fuzz_vtk_provider_dirs /usr/lib/llvm-*/lib/clang/*/include)
find_path(SCANLINE_FUZZED_DATA_PROVIDER_DIR fuzzer/FuzzedDataProvider.h
  HINTS ${fuzz_vtk_provider_dirs})
if(SCANLINE_FUZZED_DATA_PROVIDER_DIR)
  # The header alone: clang's include directory would shadow gcc's own headers.
  configure_file(${SCANLINE_FUZZED_DATA_PROVIDER_DIR}/fuzzer/FuzzedDataProvider.h
    ${CMAKE_CURRENT_BINARY_DIR}/fuzz-include/fuzzer/FuzzedDataProvider.h COPYONLY)
  add_executable(FuzzVtkReplay Fuzz/FuzzVtkAdapter.cxx ${PROJECT_SOURCE_DIR}/Core/fuzz/ReplayMain.cpp)
  target_include_directories(FuzzVtkReplay SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/fuzz-include)
  target_link_libraries(FuzzVtkReplay PRIVATE ScanlineVolume::Rendering ScanlineVolume::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  add_test(NAME Fuzz.VtkAdapterRegressions
    COMMAND FuzzVtkReplay ${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions)
else()
  message(STATUS "No fuzzer/FuzzedDataProvider.h (clang): the VTK adapter's fuzz regressions are replayed by scripts/fuzz.sh only")
endif()
