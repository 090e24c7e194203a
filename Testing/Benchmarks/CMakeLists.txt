# The benchmark tools, one per study folder (README.md here is the index).
# Not tests: timings never decide pass or fail. The root CMakeLists.txt adds
# this folder under SCANLINE_BUILD_BENCHMARKS, and with it the test-only
# libraries the tools link (ScanlineGroundTruth, ScanlineReportScenes).
set(scanline_bench_common "${CMAKE_CURRENT_SOURCE_DIR}/common")
set(scanline_bench_gl_modules VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# phases/, memory/, culling/ and preview/: one tool, one mode per study.
add_executable(scanline-bench common/scanline-bench.cxx phases/phases.cxx memory/memory.cxx
  culling/culling.cxx preview/preview.cxx)
target_include_directories(scanline-bench PRIVATE ${scanline_bench_common})
target_link_libraries(scanline-bench PRIVATE ScanlineVolume::Rendering ScanlineVolume::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore
  VTK::RenderingVolume VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS scanline-bench MODULES VTK::RenderingOpenGL2)

# accuracy/: every integration method against the ground truth.
add_executable(accuracy-vs-time accuracy/accuracy-vs-time.cxx)
target_include_directories(accuracy-vs-time PRIVATE ${scanline_bench_common})
target_link_libraries(accuracy-vs-time PRIVATE ScanlineGroundTruth ScanlineReportScenes
  ScanlineVolume::Rendering VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::IOImage VTK::RenderingCore VTK::RenderingVolume ${scanline_bench_gl_modules})
vtk_module_autoinit(TARGETS accuracy-vs-time MODULES ${scanline_bench_gl_modules})

# effect-costs/: it includes valgrind's client-request header, for callgrind
# counts of exactly one frame.
add_executable(effect-costs effect-costs/effect-costs.cxx)
target_include_directories(effect-costs PRIVATE ${scanline_bench_common})
target_link_libraries(effect-costs PRIVATE ScanlineReportScenes ScanlineVolume::Rendering
  ScanlineVolumeCore VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersSources
  VTK::RenderingCore VTK::RenderingVolume ${scanline_bench_gl_modules})
vtk_module_autoinit(TARGETS effect-costs MODULES ${scanline_bench_gl_modules})

# anchors/ (also parallel/ and compare-builds/): this mapper against VTK's
# ZSweep, Bunyk and projected-tetrahedra mappers.
add_executable(anchors anchors/anchors.cxx)
target_include_directories(anchors PRIVATE ${scanline_bench_common})
target_link_libraries(anchors PRIVATE ScanlineGroundTruth ScanlineReportScenes
  ScanlineVolume::Rendering ScanlineVolumeCore VTK::CommonCore VTK::CommonDataModel
  VTK::CommonSystem VTK::RenderingCore VTK::RenderingVolume ${scanline_bench_gl_modules}
  VTK::IOXML VTK::IOImage)
vtk_module_autoinit(TARGETS anchors MODULES ${scanline_bench_gl_modules})

# empty-space/: exact empty-space skipping on and off, side by side.
add_executable(empty-space empty-space/empty-space.cxx)
target_include_directories(empty-space PRIVATE ${scanline_bench_common})
target_link_libraries(empty-space PRIVATE ScanlineReportScenes ScanlineVolume::Rendering
  ScanlineVolume::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem
  VTK::RenderingCore VTK::RenderingVolume ${scanline_bench_gl_modules})
vtk_module_autoinit(TARGETS empty-space MODULES ${scanline_bench_gl_modules})

if(BUILD_TESTING)
  # Smoke tests, so that the harness cannot rot: the tiny scene, one frame
  # per renderer, no timing asserted; it fails only when a renderer errs or
  # draws nothing.
  add_test(NAME anchors.Smoke COMMAND anchors --smoke)
  # The whole report path on the tiny scene: tool, memory runs and the report.
  add_test(NAME anchors.ReportSmoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/anchors/run_anchors.sh --smoke)
  set_tests_properties(anchors.ReportSmoke PROPERTIES ENVIRONMENT
    "ANCHORS_TOOL=$<TARGET_FILE:anchors>;ANCHORS_OUT=${CMAKE_CURRENT_BINARY_DIR}/AnchorsSmoke.md"
    PASS_REGULAR_EXPRESSION "wrote .*AnchorsSmoke.md")
endif()
