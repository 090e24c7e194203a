# libFuzzer target for the VTK-free core (case 9 of Testing/Stability.md).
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
# The core itself is instrumented for coverage and sanitized; no OpenMP (one
# thread, deterministic, and libFuzzer's process model).
set(CMAKE_DISABLE_FIND_PACKAGE_OpenMP ON)
string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link ${sanitizers}")
add_subdirectory(.. core)
add_executable(scanline-fuzz FuzzRenderer.cpp)
target_link_libraries(scanline-fuzz PRIVATE ScanlineVolumeCore)
separate_arguments(sanitizer_list UNIX_COMMAND "${sanitizers}")
target_link_options(scanline-fuzz PRIVATE -fsanitize=fuzzer ${sanitizer_list})
