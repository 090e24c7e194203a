# The ParaView plugin: the VTK modules of the project, the "Scan-line Volume"
# representation (module ScanlineVolume::Representation, built here) and the
# server-manager XML (the representation, its extensions of ParaView's
# composite representations, the demo source and the k-d tree filter).

# The representation's proxy, its defaults and range domains read from the
# settings table (cmake/ScanlineVolumeSettings.cmake).
include("${PROJECT_SOURCE_DIR}/cmake/ScanlineVolumeSettings.cmake")
scanline_read_settings("${PROJECT_SOURCE_DIR}/Core/include/slv/Settings.h")
set(scanline_representation_xml "${CMAKE_CURRENT_BINARY_DIR}/ScanlineVolumeRepresentation.xml")
scanline_configure_with_settings(ScanlineVolumeRepresentation.xml.in
  "${scanline_representation_xml}")

# scanline_extension(<representation> <data> <shared subproxy> <note>
#                    [STOCK_NAMES <name>...]): the extension offering Scan-line
# Volume in <representation>, made from the one template. Its XML lands in
# scanline_extension_xmls. STOCK_NAMES are this representation's own
# properties that the plugin also has (BlendMode, Shade, IsosurfaceValues,
# SliceFunction and the cropping properties of image data's Volume): exposing ours under the same name would replace ParaView's, so
# they are exposed as Scanline<name>, and not shared, which leaves stock
# Volume exactly as it is without the plugin.
set(scanline_extension_xmls "")
function(scanline_extension extended data shared note)
  cmake_parse_arguments(arg "" "" "STOCK_NAMES" ${ARGN})
  set(exceptions Input Visibility Representation
    BlockSelectors BlockColors BlockOpacities Assembly)
  set(SCANLINE_BLEND_SHADE_PROPERTIES "")
  foreach(name IN ITEMS BlendMode Shade)
    if(name IN_LIST arg_STOCK_NAMES)
      list(APPEND exceptions ${name})
      string(APPEND SCANLINE_BLEND_SHADE_PROPERTIES
        "            <Property name=\"${name}\" exposed_name=\"Scanline${name}\" />\n")
    else()
      string(APPEND SCANLINE_BLEND_SHADE_PROPERTIES "            <Property name=\"${name}\" />\n")
    endif()
  endforeach()
  string(REGEX REPLACE "\n$" "" SCANLINE_BLEND_SHADE_PROPERTIES "${SCANLINE_BLEND_SHADE_PROPERTIES}")
  # The iso-values, shown while the blend mode (whichever name it has here)
  # is Isosurface.
  set(SCANLINE_BLEND_NAME BlendMode)
  set(SCANLINE_ISO_PROPERTY "<Property name=\"IsosurfaceValues\" />")
  if("BlendMode" IN_LIST arg_STOCK_NAMES)
    set(SCANLINE_BLEND_NAME ScanlineBlendMode)
  endif()
  if("IsosurfaceValues" IN_LIST arg_STOCK_NAMES)
    list(APPEND exceptions IsosurfaceValues)
    set(SCANLINE_ISO_PROPERTY
      "<Property name=\"IsosurfaceValues\" exposed_name=\"ScanlineIsosurfaceValues\" />")
  endif()
  # <Property name="X" .../>, exposed as ScanlineX where X is a stock name.
  macro(scanline_exposed var name attributes)
    if("${name}" IN_LIST arg_STOCK_NAMES)
      list(APPEND exceptions ${name})
      set(${var} "<Property ${attributes} name=\"${name}\" exposed_name=\"Scanline${name}\" />")
    else()
      set(${var} "<Property ${attributes} name=\"${name}\" />")
    endif()
  endmacro()
  scanline_exposed(SCANLINE_SLICE_PROPERTY SliceFunction "")
  scanline_exposed(SCANLINE_USE_CROPPING UseCropping "")
  scanline_exposed(SCANLINE_CROPPING_ORIGIN CroppingOrigin "function=\"Position\"")
  scanline_exposed(SCANLINE_CROPPING_SCALE CroppingScale "function=\"Scale\"")
  scanline_exposed(SCANLINE_CROPPING_INPUT DummyInput "function=\"Input\"")
  set(SCANLINE_USE_CROPPING_NAME UseCropping)
  if("UseCropping" IN_LIST arg_STOCK_NAMES)
    set(SCANLINE_USE_CROPPING_NAME ScanlineUseCropping)
  endif()
  set(sources ${shared})
  if(NOT shared STREQUAL "SurfaceRepresentation")
    list(APPEND sources SurfaceRepresentation)
  endif()
  set(blocks "")
  foreach(source IN LISTS sources)
    set(block "        <ShareProperties subproxy=\"${source}\">\n")
    foreach(name IN LISTS exceptions)
      string(APPEND block "          <Exception name=\"${name}\" />\n")
    endforeach()
    list(APPEND blocks "${block}        </ShareProperties>")
  endforeach()
  list(JOIN blocks "\n" SCANLINE_SHARE_PROPERTIES)
  set(SCANLINE_EXTENDED "${extended}")
  set(SCANLINE_EXTENDED_DATA "${data}")
  set(SCANLINE_SHARED_SUBPROXY "${shared}")
  set(SCANLINE_SHARING_NOTE "${note}")
  if(shared STREQUAL "SurfaceRepresentation")
    # Surface has no opacity function: the representation's own are exposed.
    # Nor the separate opacity array (MapScalars and MultiComponentsMapping
    # come from Surface).
    set(SCANLINE_OPACITY_PROPERTIES
      "            <Property name=\"ScalarOpacityFunction\" />\n"
      "            <Property name=\"ScalarOpacityUnitDistance\" panel_visibility=\"advanced\" />\n"
      "            <Property name=\"UseSeparateOpacityArray\" panel_visibility=\"advanced\" />\n"
      "            <Property name=\"OpacityArrayName\" panel_visibility=\"advanced\" />\n"
      "            <Property name=\"OpacityComponent\" panel_visibility=\"advanced\" />")
  else()
    set(SCANLINE_OPACITY_PROPERTIES
      "            <Property name=\"ScalarOpacityUnitDistance\" exposed_name=\"ScanlineScalarOpacityUnitDistance\" panel_visibility=\"advanced\" />")
  endif()
  string(JOIN "" SCANLINE_OPACITY_PROPERTIES ${SCANLINE_OPACITY_PROPERTIES})
  set(xml "${CMAKE_CURRENT_BINARY_DIR}/ScanlineVolume${extended}.xml")
  configure_file(ScanlineVolumeExtension.xml.in "${xml}" @ONLY)
  set(scanline_extension_xmls ${scanline_extension_xmls} "${xml}" PARENT_SCOPE)
endfunction()

set(scanline_volume_note "LookupTable, ColorArrayName, ScalarOpacityFunction and ScalarOpacityUnitDistance follow ParaView's Volume representation (shared one way from it); ScanlineScalarOpacityUnitDistance edits this representation's own unit distance in the panel.")
scanline_extension(GeometryRepresentation
  "multiblock, partitioned and other trees of mixed block types" SurfaceRepresentation
  "LookupTable and ColorArrayName are shared with the Surface representation; ScalarOpacityFunction and ScalarOpacityUnitDistance are exposed here.")
scanline_extension(UnstructuredGridRepresentation
  "unstructured grids (single or in multiblocks)" VolumeRepresentation "${scanline_volume_note}")
scanline_extension(StructuredGridRepresentation
  "structured grids (single or in multiblocks)" VolumeRepresentation "${scanline_volume_note}")
if(SCANLINE_PARAVIEW_HAS_RECTILINEAR_REPRESENTATION)
  scanline_extension(UniformGridRepresentation
    "image data (single or in multiblocks)" VolumeRepresentation "${scanline_volume_note}"
    STOCK_NAMES BlendMode Shade IsosurfaceValues SliceFunction
    UseCropping CroppingOrigin CroppingScale DummyInput)
  scanline_extension(RectilinearGridRepresentation
    "rectilinear grids (single or in multiblocks)" VolumeRepresentation "${scanline_volume_note}"
    STOCK_NAMES BlendMode Shade IsosurfaceValues SliceFunction
    UseCropping CroppingOrigin CroppingScale DummyInput)
else()
  scanline_extension(UniformGridRepresentation
    "image data and rectilinear grids (single or in multiblocks)" VolumeRepresentation
    "${scanline_volume_note}" STOCK_NAMES BlendMode Shade IsosurfaceValues SliceFunction
    UseCropping CroppingOrigin CroppingScale DummyInput)
endif()

paraview_add_plugin(ScanlineVolume
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES
    ScanlineVolume::Rendering
    ScanlineVolume::Filters
    ScanlineVolume::Representation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  # The root's vtk_module_build already used the package name
  # "ScanlineVolume" (the project name), which is also this plugin's name and
  # so the default package here; the later PACKAGE wins.
  MODULE_ARGS PACKAGE ScanlineVolumePluginModules
  SERVER_MANAGER_XML
    "${scanline_representation_xml}"
    ScanlineVolumeSources.xml
    ScanlineVolumeFilters.xml
    ${scanline_extension_xmls}
  XML_DOCUMENTATION OFF)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
