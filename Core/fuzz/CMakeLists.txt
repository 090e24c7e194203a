# libFuzzer targets for the VTK-free core (case 9 of Testing/Stability.md):
# scanline-fuzz and scanline-fuzz-large (the builders and the renderer),
# scanline-fuzz-kdtree (the k-d tree, culling, preview, raw face sets).
# A project of its own, built with clang (Debian's clang package carries
# libFuzzer):
#   CXX=clang++ cmake -S Core/fuzz -B build/fuzz -G Ninja && cmake --build build/fuzz
# scripts/fuzz.sh builds it and runs it for a bounded time.
cmake_minimum_required(VERSION 3.21)
project(ScanlineVolumeFuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "The fuzz target needs clang (libFuzzer): CXX=clang++")
endif()
set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "")
set(sanitizers "-fsanitize=address,undefined -fno-sanitize-recover=undefined")
# The core itself is instrumented for coverage and sanitized, with OpenMP
# (clang's libomp): the harness renders each frame on 1, 2 and 3 threads and
# compares the bits.
find_package(OpenMP REQUIRED)
string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link ${sanitizers}")
add_subdirectory(.. core)
separate_arguments(sanitizer_list UNIX_COMMAND "${sanitizers}")
add_library(scanline-fuzz-inputs STATIC FuzzInputs.cpp FuzzRenderer.cpp FuzzKdTree.cpp)
target_link_libraries(scanline-fuzz-inputs PUBLIC ScanlineVolumeCore)
foreach(target scanline-fuzz:FuzzMain scanline-fuzz-large:FuzzLargeMain
    scanline-fuzz-kdtree:FuzzKdTreeMain)
  string(REPLACE ":" ";" parts ${target})
  list(GET parts 0 name)
  list(GET parts 1 main)
  add_executable(${name} ${main}.cpp)
  target_link_libraries(${name} PRIVATE scanline-fuzz-inputs)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizer_list})
endforeach()
