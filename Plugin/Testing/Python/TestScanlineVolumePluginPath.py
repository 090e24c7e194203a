"""The plugin loads by itself from a folder named in PV_PLUGIN_PATH (no
LoadPlugin call): the demo source and the 'Scan-line Volume' type exist and
render. Also run against the install tree (SCANLINE_EXPECT_DIR then names the
folder the plugin must come from).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
import paraview.simple as simple
from paraview.simple import *

check = u.check
u.log("PV_PLUGIN_PATH=%s" % os.environ.get("PV_PLUGIN_PATH"))
check(hasattr(simple, "ScanlineOverlapDemo"),
      "the demo source 'Scan-line Overlap Demo' is available without LoadPlugin")
pm = servermanager.ProxyManager().SMProxyManager  # the session proxy manager
check(pm.GetPrototypeProxy("representations", "ScanlineVolumeRepresentation") is not None,
      "the ScanlineVolumeRepresentation proxy is defined")
expected = os.environ.get("SCANLINE_EXPECT_DIR")
if expected:
    maps = open("/proc/self/maps").read()
    plugin = os.path.join(expected, "ScanlineVolume.so")
    check(plugin in maps, "the plugin was loaded from %s" % plugin)
    check(os.path.join(expected, "libScanlineVolumeRepresentation.so") in maps,
          "its representation library comes from the same folder")
if hasattr(simple, "ScanlineOverlapDemo"):
    view = u.make_view((200, 200))
    rep = Show(simple.ScanlineOverlapDemo(Resolution=9), view)
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    view.ResetCamera()
    Render(view)
    u.check_volume_image(u.screenshot(view, "plugin_path.png"), "auto-loaded plugin render")
u.exit_with("TestScanlineVolumePluginPath")
