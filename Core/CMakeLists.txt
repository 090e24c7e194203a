# The VTK-free core: std and OpenMP only (OpenMP optional: without it, one thread).
set(core_sources
  src/ScreenTransform.cpp
  src/TransferTable.cpp
  src/StructuredGridBuilder.cpp
  src/CoincidentPoints.cpp
  src/UnstructuredGridBuilder.cpp
  src/NanCells.cpp
  src/SurfaceBuilder.cpp
  src/YBuckets.cpp
  src/NearClip.cpp
  src/RayInterval.cpp
  src/Kernels.cpp
  src/EmptySpace.cpp
  src/Gradients.cpp
  src/ActiveTriangleList.cpp
  src/SpanList.cpp
  src/Compositor.cpp
  src/DepthProfile.cpp
  src/Renderer.cpp
  src/MemoryBudget.cpp
  src/GridSummary.cpp
  src/BandPartition.cpp
  src/TrianglePacket.cpp
  src/SortFirst.cpp
  src/KdTree.cpp
  src/KdApproximation.cpp
  src/SceneIndex.cpp
  src/PreviewGrid.cpp
  src/PreIntegration.cpp)

# Layering check: the core must never include VTK.
file(GLOB_RECURSE core_files "${CMAKE_CURRENT_SOURCE_DIR}/*.h" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(f IN LISTS core_files)
  file(STRINGS "${f}" vtk_includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]vtk")
  if(vtk_includes)
    message(FATAL_ERROR "VTK include in the VTK-free core: ${f}: ${vtk_includes}")
  endif()
endforeach()

add_library(ScanlineVolumeCore STATIC ${core_sources})
add_library(ScanlineVolume::Core ALIAS ScanlineVolumeCore)
target_include_directories(ScanlineVolumeCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(ScanlineVolumeCore PUBLIC cxx_std_17)
# OpenMP from the compiler; without it the core still builds, single-threaded.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ScanlineVolumeCore PUBLIC OpenMP::OpenMP_CXX)
endif()
set(SCANLINE_HAVE_OPENMP "${OpenMP_CXX_FOUND}" CACHE INTERNAL "The core uses OpenMP")
target_compile_options(ScanlineVolumeCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

if(BUILD_TESTING)
  add_subdirectory(test)
endif()

# The VTK modules link the core privately; CMake still lists a static
# dependency in their exported link interface, so it joins their export set.
install(TARGETS ScanlineVolumeCore EXPORT ScanlineVolumeModules
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
