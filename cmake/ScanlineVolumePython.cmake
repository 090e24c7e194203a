# Python wrapping of the ScanlineVolume VTK modules into the package
# `scanlinevolume`, next to Debian's vtkmodules/paraview packages.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The python3 first on PATH may be a non-Debian interpreter that cannot
  # import ParaView's VTK (see ../shared/PLATFORM.md).
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
# vtk-config.cmake already included vtkModuleWrapPython.cmake (VTK_WRAP_PYTHON).

set(SCANLINE_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
  "Install folder (relative to the prefix) of the scanlinevolume Python package")

vtk_module_wrap_python(
  MODULES ${scanline_modules}
  TARGET ScanlineVolume::PythonModules
  PYTHON_PACKAGE scanlinevolume
  MODULE_DESTINATION "${SCANLINE_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ScanlineVolume"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF
  INSTALL_EXPORT ScanlineVolumePython)

# The package's __init__ gathers the wrapped classes of every module.
set(_scanline_init "")
foreach(_module IN LISTS scanline_modules)
  get_property(_library TARGET "${_module}" PROPERTY OUTPUT_NAME)
  if(NOT _library)
    get_property(_library TARGET "${_module}" PROPERTY LIBRARY_OUTPUT_NAME)
  endif()
  string(APPEND _scanline_init "from .${_library} import *\n")
endforeach()
set(_scanline_init_file
  "${CMAKE_BINARY_DIR}/${SCANLINE_PYTHON_DESTINATION}/scanlinevolume/__init__.py")
file(WRITE "${_scanline_init_file}"
  "\"\"\"ScanlineVolume: scan-line volume rendering of intersecting grids.\"\"\"\n"
  "# vtkmodules first: the wrapped classes derive from VTK's.\n"
  "import vtkmodules.vtkRenderingVolume  # noqa: F401\n"
  "import vtkmodules.vtkCommonExecutionModel  # noqa: F401\n"
  "${_scanline_init}")
install(FILES "${_scanline_init_file}"
  DESTINATION "${SCANLINE_PYTHON_DESTINATION}/scanlinevolume")
