cmake_minimum_required(VERSION 3.16)
project(ScanlineVolume VERSION 0.1.0 LANGUAGES C CXX)

# Layers, one-way: Core (std + OpenMP) <- Rendering/Filters (VTK modules)
# <- Plugin (ParaView only). Applications and Testing sit on top.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the VTK modules as shared libraries" ON)
include(GNUInstallDirs)
include(CTest)

option(SCANLINE_WITH_PARAVIEW
  "Build against ParaView and build the plugin; OFF builds the VTK modules and tools against VTK_DIR only" ON)
set(SCANLINE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared test datasets (../shared/data)")

# libFuzzer targets of the VTK layers (Testing/Fuzz), clang only. The flags
# go in before Core and the VTK modules are added, so that our own code is
# instrumented for coverage and sanitized, not just the harness.
option(SCANLINE_BUILD_FUZZERS
  "Build the libFuzzer targets of Testing/Fuzz (clang; instruments the whole build)" OFF)
if(SCANLINE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SCANLINE_BUILD_FUZZERS needs clang (libFuzzer): CC=clang CXX=clang++")
  endif()
  set(scanline_sanitizers "-fsanitize=address,undefined -fno-sanitize-recover=undefined")
  string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link ${scanline_sanitizers}")
  string(APPEND CMAKE_C_FLAGS " -fsanitize=fuzzer-no-link ${scanline_sanitizers}")
  # Every other executable and library of the build links too (with the
  # sanitizers' runtimes, not libFuzzer's main).
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -fsanitize=address,undefined")
  # One thread, deterministic, as libFuzzer's process model wants.
  set(CMAKE_DISABLE_FIND_PACKAGE_OpenMP ON)
endif()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

add_subdirectory(Core)

set(scanline_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem ParallelCore
  RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2
  InteractionStyle FiltersCore FiltersExtraction FiltersGeneral FiltersSources FiltersGeometry
  IOXML IOLegacy IOParallel IOExodus IOImage ImagingCore)

if(SCANLINE_WITH_PARAVIEW)
  # The component form: the bare find_package(ParaView) pulls in Qt5/HDF5 and fails.
  find_package(ParaView REQUIRED COMPONENTS RemotingViews RemotingServerManager VTKExtensionsCore)
  message(STATUS "ScanlineVolume: building against ParaView ${ParaView_VERSION}")
endif()
# Without ParaView: the system VTK where there is one (libvtk9-dev), else the
# VTK that Debian's ParaView bundles (PATHS are searched last).
file(GLOB scanline_paraview_vtk_dirs
  "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk")
find_package(VTK REQUIRED COMPONENTS ${scanline_vtk_components}
  PATHS ${scanline_paraview_vtk_dirs})
message(STATUS "ScanlineVolume: VTK ${VTK_VERSION} (${VTK_DIR})")
# Every difference between the supported VTK and ParaView versions.
include(cmake/ScanlineVolumeCompat.cmake)

vtk_module_find_modules(scanline_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering" "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
vtk_module_scan(
  MODULE_FILES ${scanline_module_files}
  REQUEST_MODULES ScanlineVolume::Rendering ScanlineVolume::Filters
  PROVIDES_MODULES scanline_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${scanline_modules}
  INSTALL_EXPORT ScanlineVolumeModules
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanlineVolume"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ScanlineVolume"
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1
  TEST_DIRECTORY_NAME NONE)

# Python: `from scanlinevolume import vtkScanlineVolumeMapper` in pvpython, and
# in Debian's /usr/bin/python3 with PYTHONPATH=<prefix>/lib/python3/dist-packages.
option(SCANLINE_WRAP_PYTHON "Wrap the VTK modules for Python (package scanlinevolume)" ON)
if(SCANLINE_WRAP_PYTHON)
  include(cmake/ScanlineVolumePython.cmake)
endif()

add_subdirectory(Applications/scanline-render)
option(SCANLINE_BUILD_BENCHMARKS
  "Build the benchmark tools of Testing/Benchmarks (its README.md is the index)" ON)
# The test-only libraries that the benchmark tools and the tests share: added
# here, so that the tools build with the tests off (the benchmark preset).
if(SCANLINE_BUILD_BENCHMARKS OR BUILD_TESTING)
  add_subdirectory(Testing/OracleCommon)
  add_subdirectory(Testing/Reference)
  add_subdirectory(Testing/GroundTruth)
  add_subdirectory(Testing/Scenes)
endif()
if(SCANLINE_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif()

if(SCANLINE_WITH_PARAVIEW)
  paraview_plugin_scan(
    # Plugin/paraview.plugin links to the root paraview.plugin: the build
    # adds the folder of the file it scans, which must not be the root itself.
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS scanline_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${scanline_plugins}
    TARGET ScanlineVolumePlugins
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    # Lists the plugin for ParaView's plugin configuration (paraview.conf).
    PLUGINS_FILE_NAME "ScanlineVolume.plugins.xml")
endif()

install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}")
option(SCANLINE_DEBIAN_PACKAGE
  "Make the Debian package (cpack): the install registers the plugin with Debian's ParaView, outside the prefix; for CMAKE_INSTALL_PREFIX=/usr only" OFF)
if(SCANLINE_DEBIAN_PACKAGE)
  if(NOT SCANLINE_WITH_PARAVIEW OR NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    message(FATAL_ERROR "SCANLINE_DEBIAN_PACKAGE needs SCANLINE_WITH_PARAVIEW and CMAKE_INSTALL_PREFIX=/usr")
  endif()
  include(cmake/ScanlineVolumePackaging.cmake)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
if(SCANLINE_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif()

# find_package(ScanlineVolume) for VTK applications built against an install.
include(CMakePackageConfigHelpers)
configure_file(cmake/ScanlineVolumeConfig.cmake.in
  "${CMAKE_BINARY_DIR}/ScanlineVolumeConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/ScanlineVolumeConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/ScanlineVolumeConfig.cmake"
  "${CMAKE_BINARY_DIR}/ScanlineVolumeConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanlineVolume")
