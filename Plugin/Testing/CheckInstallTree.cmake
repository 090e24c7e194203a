# Installs the build tree BUILD_DIR into the scratch prefix PREFIX and checks
# that the plugin lands in PLUGIN_DIR (<prefix>/<libdir>/PARAVIEW_PLUGIN_SUBDIR/
# ScanlineVolume) with its representation library and, beside that folder,
# the XML that lists it for ParaView's plugin configuration, the VTK modules
# it links in LIB_DIR, and the licence; prints the installed layout.
foreach(var BUILD_DIR PREFIX PLUGIN_DIR LIB_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckInstallTree.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE "${PREFIX}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}\n${err}")
endif()

file(GLOB_RECURSE installed LIST_DIRECTORIES false RELATIVE "${PREFIX}" "${PREFIX}/*")
list(SORT installed)
set(layout "")
foreach(f IN LISTS installed)
  if(NOT f MATCHES "^include/")
    string(APPEND layout "  ${f}\n")
  endif()
endforeach()
list(FILTER installed INCLUDE REGEX "^include/")
list(LENGTH installed nheaders)
message(STATUS "Install tree under ${PREFIX} (plus ${nheaders} files under include/):\n${layout}")

set(missing "")
foreach(f
    "${PLUGIN_DIR}/ScanlineVolume.so"
    "${PLUGIN_DIR}/libScanlineVolumeRepresentation.so"
    "${LIB_DIR}/libScanlineVolumeRendering.so"
    "${LIB_DIR}/libScanlineVolumeFilters.so"
    "${PLUGIN_DIR}/../ScanlineVolume.plugins.xml"
    "${PREFIX}/share/doc/ScanlineVolume/LICENSE")
  if(NOT EXISTS "${f}")
    string(APPEND missing "  ${f}\n")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "Missing from the install tree:\n${missing}")
endif()

# The installed plugin must find its libraries without LD_LIBRARY_PATH.
foreach(f "${PLUGIN_DIR}/ScanlineVolume.so" "${PLUGIN_DIR}/libScanlineVolumeRepresentation.so")
  file(READ_ELF "${f}" RUNPATH runpath RPATH rpath)
  get_filename_component(name "${f}" NAME)
  message(STATUS "${name}: RUNPATH '${runpath}' RPATH '${rpath}'")
  if(NOT "${runpath}${rpath}" MATCHES "\\$ORIGIN")
    message(FATAL_ERROR "${name} has no $ORIGIN-relative run path")
  endif()
endforeach()
message(STATUS "install tree OK")
