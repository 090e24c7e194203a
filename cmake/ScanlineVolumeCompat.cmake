# The one place where the supported VTK and ParaView versions differ
# (VTK 9.2 to 9.6, ParaView 5.11 to 6.1). Everything else builds unchanged.
#
#   SCANLINE_VTK_GL_HEADER  VTK's OpenGL loader header: VTK 9.4 replaced GLEW
#                           (vtk_glew.h) with glad (vtk_glad.h). The Rendering
#                           module includes it through vtkScanlineCompat.h.
#   SCANLINE_PARAVIEW_HAS_RECTILINEAR_REPRESENTATION
#                           ParaView 6.0 gives vtkRectilinearGrid its own
#                           RectilinearGridRepresentation, which the plugin must
#                           extend too (5.x ignores, with a message, an
#                           extension of a proxy it lacks).
get_target_property(_scanline_gl_dirs VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
# Installed packages may wrap the folders in $<BUILD_INTERFACE:...>.
string(REGEX REPLACE "\\$<BUILD_INTERFACE:([^>]*)>" "\\1" _scanline_gl_dirs "${_scanline_gl_dirs}")
set(SCANLINE_VTK_GL_HEADER "")
foreach(_header IN ITEMS vtk_glad.h vtk_glew.h)
  foreach(_dir IN LISTS _scanline_gl_dirs)
    if(NOT SCANLINE_VTK_GL_HEADER AND EXISTS "${_dir}/${_header}")
      set(SCANLINE_VTK_GL_HEADER "${_header}")
    endif()
  endforeach()
endforeach()
if(NOT SCANLINE_VTK_GL_HEADER)
  message(FATAL_ERROR "Neither vtk_glad.h nor vtk_glew.h is in VTK::RenderingOpenGL2's "
    "include directories (${_scanline_gl_dirs})")
endif()

set(SCANLINE_PARAVIEW_HAS_RECTILINEAR_REPRESENTATION OFF)
if(SCANLINE_WITH_PARAVIEW AND ParaView_VERSION VERSION_GREATER_EQUAL 6.0)
  set(SCANLINE_PARAVIEW_HAS_RECTILINEAR_REPRESENTATION ON)
endif()
message(STATUS "ScanlineVolume: OpenGL header ${SCANLINE_VTK_GL_HEADER}, "
  "rectilinear-grid representation ${SCANLINE_PARAVIEW_HAS_RECTILINEAR_REPRESENTATION}")
