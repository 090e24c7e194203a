# The Debian package paraview-scanlinevolume: `cpack` in a build made with
# the "deb" preset (SCANLINE_DEBIAN_PACKAGE=ON and CMAKE_INSTALL_PREFIX=/usr, so
# the install holds the registration below, and the libraries land in
# /usr/lib/<arch> and the plugin in ParaView's own plugin folder
# /usr/lib/<arch>/<PARAVIEW_PLUGIN_SUBDIR>/ScanlineVolume), on the Debian
# release it is for: a plugin loads only into the ParaView it was built with.
#
# ParaView lists a plugin in its Plugin Manager, and pvpython's
# LoadDistributedPlugin finds it by name, only from its plugin configuration
# (paraview.conf, naming plugin XML files and folders):
# - From ParaView 5.13, Debian's <libdir>/paraview-X.Y/paraview.conf names a
#   folder for other packages' plugins (/usr/share/paraview/plugins), whose
#   plugins are listed without being loaded at start. The package puts a link
#   to the plugin's folder there.
# - Debian 12's ParaView 5.11 reads /usr/bin/paraview.conf, which none of its
#   packages ships. The package's maintainer scripts add one line naming the
#   plugin's XML file (ScanlineVolume.plugins.xml, auto_load 0, as Debian lists
#   its own plugins) and take it out again on removal.
set(SCANLINE_DEB_PACKAGE "paraview-scanlinevolume")
set(SCANLINE_PLUGINS_FILE "ScanlineVolume.plugins.xml")

get_filename_component(_scanline_pv_libdir "${ParaView_DIR}/../.." ABSOLUTE)
get_filename_component(_scanline_pv_conf
  "${_scanline_pv_libdir}/${PARAVIEW_PLUGIN_SUBDIR}/../paraview.conf" ABSOLUTE)
set(SCANLINE_DEB_PLUGIN_FOLDER "")
if(EXISTS "${_scanline_pv_conf}")
  file(STRINGS "${_scanline_pv_conf}" _scanline_conf_lines)
  foreach(_line IN LISTS _scanline_conf_lines)
    if(NOT SCANLINE_DEB_PLUGIN_FOLDER AND IS_ABSOLUTE "${_line}" AND NOT _line MATCHES "\\.xml$")
      set(SCANLINE_DEB_PLUGIN_FOLDER "${_line}")
    endif()
  endforeach()
endif()

# Debian's place for the licence.
install(FILES "${CMAKE_SOURCE_DIR}/LICENSE"
  DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/${SCANLINE_DEB_PACKAGE}" RENAME copyright)

set(_scanline_plugin_install_dir "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}")
set(_scanline_scripts "")
if(SCANLINE_DEB_PLUGIN_FOLDER)
  # The link travels in the package as a file of its own.
  set(_scanline_link "${CMAKE_BINARY_DIR}/debian/ScanlineVolume")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/debian")
  # Relative, as Debian's policy asks for links within /usr.
  file(RELATIVE_PATH _scanline_target "${SCANLINE_DEB_PLUGIN_FOLDER}"
    "${CMAKE_INSTALL_PREFIX}/${_scanline_plugin_install_dir}/ScanlineVolume")
  file(CREATE_LINK "${_scanline_target}" "${_scanline_link}" SYMBOLIC)
  install(FILES "${_scanline_link}" DESTINATION "${SCANLINE_DEB_PLUGIN_FOLDER}")
  set(_scanline_registration "a link in ${SCANLINE_DEB_PLUGIN_FOLDER}")
else()
  set(SCANLINE_DEB_CONF_LINE
    "${CMAKE_INSTALL_PREFIX}/${_scanline_plugin_install_dir}/${SCANLINE_PLUGINS_FILE}")
  foreach(_script postinst postrm)
    configure_file("${CMAKE_CURRENT_LIST_DIR}/debian/${_script}.in"
      "${CMAKE_BINARY_DIR}/debian/${_script}" @ONLY
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
      WORLD_READ WORLD_EXECUTE)
    list(APPEND _scanline_scripts "${CMAKE_BINARY_DIR}/debian/${_script}")
  endforeach()
  set(_scanline_registration "a line in /usr/bin/paraview.conf")
endif()

# This machine's release, for the package's version (one package per release).
set(SCANLINE_DEB_CODENAME "unknown")
if(EXISTS /etc/os-release)
  file(STRINGS /etc/os-release _scanline_os REGEX "^VERSION_CODENAME=")
  string(REGEX REPLACE "^VERSION_CODENAME=\"?([^\"]*)\"?$" "\\1" _scanline_os "${_scanline_os}")
  if(_scanline_os)
    set(SCANLINE_DEB_CODENAME "${_scanline_os}")
  endif()
endif()

string(REGEX MATCH "^[0-9]+\\.[0-9]+" _scanline_pv_minor "${ParaView_VERSION}")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME "${SCANLINE_DEB_PACKAGE}")
set(CPACK_PACKAGE_VENDOR "the ScanlineVolume developers")
set(CPACK_PACKAGE_CONTACT "ScanlineVolume developers <scanlinevolume@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Scan-line volume rendering of intersecting grids for ParaView ${_scanline_pv_minor}")
set(CPACK_PACKAGE_DESCRIPTION
  "A CPU direct volume renderer after Tarantino's scan-line algorithm, for\n"
  "curvilinear and unstructured grids that may overlap (overset grids): the\n"
  "ParaView plugin 'ScanlineVolume' (the 'Scan-line Volume' representation),\n"
  "its VTK modules, their Python package scanlinevolume and scanline-render.")
string(JOIN " " CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_SOURCE_DIR}/LICENSE")
set(CPACK_DEBIAN_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_DEBIAN_PACKAGE_RELEASE "1~${SCANLINE_DEB_CODENAME}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps ties the package to the exact ParaView (and VTK) it links;
# pvpython's Python modules are a package of their own.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-paraview (>= ${_scanline_pv_minor})")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${_scanline_scripts})
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/package")
include(CPack)
message(STATUS "ScanlineVolume: cpack makes ${SCANLINE_DEB_PACKAGE} for ${SCANLINE_DEB_CODENAME}, "
  "registered with ParaView by ${_scanline_registration}")
