# Tests of the ParaView plugin. Everything that renders needs an X server:
# run ctest under `xvfb-run -a` (as scripts/test.sh and .ci/run do). Xvfb
# resets when its last client leaves and refuses connections meanwhile, so
# the scripts first open and hold a display connection
# (scanline_test_utils.hold_x_display; run_holding_display.py for the GUI).
#
#   ScanlineVolumePlugin.Render          (a) demo source as Scan-line Volume, images checked
#   ScanlineVolumePlugin.Switch          (b) Surface / Scan-line Volume / Volume back and forth
#   ScanlineVolumePlugin.BadProperties   (c) clamped and refused values, unknown arrays
#   ScanlineVolumePlugin.Effects         (e) embedded surface block and Shade from the panel
#   ScanlineVolumePlugin.Interaction     interactive LOD sample distance, depth peeling, occlusion
#   ScanlineVolumePlugin.StockVolume     stock Volume on image data identical with and without the plugin
#   ScanlineVolumePlugin.UnitDistance    a refused unit distance goes back in the property and the state
#   ScanlineVolumePlugin.Panel           the panel hides the surface controls for Scan-line Volume only
#   ScanlineVolumePlugin.Isosurface      the Isosurface blend mode against stock Volume's on image data
#   ScanlineVolumePlugin.Slice           the Slice blend mode against stock Volume's on image data
#   ScanlineVolumePlugin.ImageDataHint   image data only: one warning that stock Volume is faster there
#   ScanlineVolumePlugin.Cropping        stock Volume's cropping properties, against the restrict box and stock Volume
#   ScanlineVolumePlugin.ColourMapping   Map Scalars, Multi Components Mapping and a separate opacity array against closed forms and stock Volume
#   ScanlineVolumePlugin.DepthPeeling    translucent geometry in depth order (peeling for volumes) against a closed form and stock Volume
#   ScanlineVolumePlugin.NanColour       cells touching NaN in the colour map's NaN colour and opacity, against a closed form
#   ScanlineVolumePlugin.GradientOpacity the gradient-opacity table against scaled opacity
#   ScanlineVolumePlugin.PickArray       block or solid colour switched to Scan-line Volume picks a point array
#   ScanlineVolumePlugin.BlockVisibility hidden blocks (Multiblock Inspector) against ExtractBlock
#   ScanlineVolumePlugin.PolyData        polygonal data: nothing drawn, one warning saying why
#   ScanlineVolumePlugin.KdTree          Scan-line K-d Tree filter, restrict box, previews, preview as LOD
#   ScanlineVolumePlugin.Vectors         a vector by Magnitude / a component = the scalar; stock Volume alike
#   ScanlineVolumePlugin.TiledScreenshot screenshot at 3x the view (tiles) = a 3x view rendered directly
#   ScanlineVolumePlugin.ClientServer    pvserver + client
#   ScanlineVolumePlugin.Parallel        mpirun -np 2/3 pvbatch, mpirun -np 2 pvserver: bitwise = serial
#   ScanlineVolumePlugin.PluginPath      auto-load from PV_PLUGIN_PATH (build tree)
#   ScanlineVolumePlugin.GUI             (d) paraview --dr --script=... under the caller's X server
#   ScanlineVolumePlugin.Install         cmake --install into a scratch prefix, layout checked
#   ScanlineVolumePlugin.InstalledPluginPath  auto-load from the installed tree

# scanline_find_tool(<var> <name>): ParaView's target for <name> where the
# build has it, else the program on PATH (empty when there is none).
function(scanline_find_tool var name)
  if(TARGET ParaView::${name})
    set(${var} "$<TARGET_FILE:ParaView::${name}>" PARENT_SCOPE)
  else()
    find_program(SCANLINE_TOOL_${name} NAMES ${name})
    set(${var} "${SCANLINE_TOOL_${name}}" PARENT_SCOPE)
  endif()
endfunction()
scanline_find_tool(scanline_pvpython pvpython)
if(NOT scanline_pvpython)
  message(FATAL_ERROR "The plugin tests need pvpython")
endif()
scanline_find_tool(scanline_pvserver pvserver)
scanline_find_tool(scanline_paraview paraview)
scanline_find_tool(scanline_pvbatch pvbatch)

set(scanline_py "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(scanline_out "${CMAKE_CURRENT_BINARY_DIR}/output")
set(scanline_plugin_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ScanlineVolume")

# scanline_plugin_test(<name> <script> [PLUGIN_PATH <dir>] [EXPECT_DIR <dir>] [ENV k=v...])
function(scanline_plugin_test name script)
  cmake_parse_arguments(arg "" "PLUGIN_PATH;EXPECT_DIR" "ENV" ${ARGN})
  set(env
    PYTHONDONTWRITEBYTECODE=1 # no __pycache__ in the source tree
    "SCANLINE_TEST_OUTPUT=${scanline_out}/${name}"
    "SCANLINE_TEST_PYTHON_DIR=${scanline_py}")
  if(arg_PLUGIN_PATH)
    list(APPEND env "PV_PLUGIN_PATH=${arg_PLUGIN_PATH}")
  else()
    list(APPEND env "SCANLINE_PLUGIN=$<TARGET_FILE:ScanlineVolume>")
  endif()
  if(arg_EXPECT_DIR)
    list(APPEND env "SCANLINE_EXPECT_DIR=${arg_EXPECT_DIR}")
  endif()
  list(APPEND env ${arg_ENV})
  add_test(NAME ScanlineVolumePlugin.${name}
    COMMAND "${CMAKE_COMMAND}" -E env ${env}
            "${scanline_pvpython}" "${scanline_py}/${script}")
  set_tests_properties(ScanlineVolumePlugin.${name} PROPERTIES
    TIMEOUT 300
    LABELS "ScanlineVolumePlugin"
    FAIL_REGULAR_EXPRESSION "SIGSEGV;Segmentation fault")
endfunction()

scanline_plugin_test(Render TestScanlineVolumeRender.py)
scanline_plugin_test(Switch TestScanlineVolumeSwitch.py)
scanline_plugin_test(BadProperties TestScanlineVolumeBadProperties.py)
scanline_plugin_test(Effects TestScanlineVolumeEffects.py)
scanline_plugin_test(Interaction TestScanlineVolumeInteraction.py)
scanline_plugin_test(KdTree TestScanlineVolumeKdTree.py)
scanline_plugin_test(UnitDistance TestScanlineVolumeUnitDistance.py)
scanline_plugin_test(PickArray TestScanlineVolumePickArray.py)
scanline_plugin_test(BlockVisibility TestScanlineVolumeBlockVisibility.py)
scanline_plugin_test(PolyData TestScanlineVolumePolyData.py)
scanline_plugin_test(Vectors TestScanlineVolumeVectors.py)
scanline_plugin_test(TiledScreenshot TestScanlineVolumeTiledScreenshot.py)
scanline_plugin_test(StockVolume TestScanlineVolumeStockVolume.py
  ENV "SCANLINE_PVPYTHON=${scanline_pvpython}")
scanline_plugin_test(Isosurface TestScanlineVolumeIsosurface.py)
scanline_plugin_test(Slice TestScanlineVolumeSlice.py)
scanline_plugin_test(ColourMapping TestScanlineVolumeColourMapping.py)
scanline_plugin_test(NanColour TestScanlineVolumeNanColour.py)
scanline_plugin_test(DepthPeeling TestScanlineVolumeDepthPeeling.py)
scanline_plugin_test(ImageDataHint TestScanlineVolumeImageDataHint.py)
scanline_plugin_test(Cropping TestScanlineVolumeCropping.py)
scanline_plugin_test(GradientOpacity TestScanlineVolumeGradientOpacity.py)
scanline_plugin_test(Panel TestScanlineVolumePanel.py
  ENV "SCANLINE_PVPYTHON=${scanline_pvpython}")
if(scanline_pvserver)
  scanline_plugin_test(ClientServer TestScanlineVolumeClientServer.py
    ENV "SCANLINE_PVSERVER=${scanline_pvserver}")
endif()
find_program(SCANLINE_MPIRUN NAMES mpirun mpiexec)
if(scanline_pvserver AND scanline_pvbatch AND SCANLINE_MPIRUN)
  scanline_plugin_test(Parallel TestScanlineVolumeParallel.py
    ENV "SCANLINE_PVSERVER=${scanline_pvserver}" "SCANLINE_PVBATCH=${scanline_pvbatch}"
        "SCANLINE_MPIRUN=${SCANLINE_MPIRUN}")
  set_tests_properties(ScanlineVolumePlugin.Parallel PROPERTIES TIMEOUT 900)
endif()
scanline_plugin_test(PluginPath TestScanlineVolumePluginPath.py
  PLUGIN_PATH "${scanline_plugin_dir}" EXPECT_DIR "${scanline_plugin_dir}")

if(scanline_paraview)
  add_test(NAME ScanlineVolumePlugin.GUI
    COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1
            "SCANLINE_PLUGIN=$<TARGET_FILE:ScanlineVolume>"
            "SCANLINE_TEST_OUTPUT=${scanline_out}/GUI"
            "SCANLINE_TEST_PYTHON_DIR=${scanline_py}"
            "${scanline_pvpython}" "${scanline_py}/run_holding_display.py"
            "${scanline_paraview}" --dr "--script=${scanline_py}/CheckScanlineVolumeGUI.py")
  set_tests_properties(ScanlineVolumePlugin.GUI PROPERTIES
    TIMEOUT 300
    LABELS "ScanlineVolumePlugin"
    PASS_REGULAR_EXPRESSION "CheckScanlineVolumeGUI: exit status 0")
endif()

# The install tree: everything `cmake --install` puts in a scratch prefix,
# then the installed plugin loaded through PV_PLUGIN_PATH.
set(scanline_prefix "${CMAKE_CURRENT_BINARY_DIR}/install-tree")
set(scanline_installed_plugin_dir
  "${scanline_prefix}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/ScanlineVolume")
add_test(NAME ScanlineVolumePlugin.Install
  COMMAND "${CMAKE_COMMAND}"
          "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
          "-DPREFIX=${scanline_prefix}"
          "-DPLUGIN_DIR=${scanline_installed_plugin_dir}"
          "-DLIB_DIR=${scanline_prefix}/${CMAKE_INSTALL_LIBDIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckInstallTree.cmake")
set_tests_properties(ScanlineVolumePlugin.Install PROPERTIES
  TIMEOUT 300
  LABELS "ScanlineVolumePlugin"
  FIXTURES_SETUP ScanlineVolumeInstallTree)
scanline_plugin_test(InstalledPluginPath TestScanlineVolumePluginPath.py
  PLUGIN_PATH "${scanline_installed_plugin_dir}" EXPECT_DIR "${scanline_installed_plugin_dir}")
set_tests_properties(ScanlineVolumePlugin.InstalledPluginPath PROPERTIES
  FIXTURES_REQUIRED ScanlineVolumeInstallTree)
