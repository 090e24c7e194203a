"""After `apt install ./paraview-scanlinevolume_*.deb`: ParaView lists the
plugin 'ScanlineVolume' in its Plugin Manager from its own plugin
configuration (no PV_PLUGIN_PATH, no path given), it is not loaded at start,
pvpython loads it by name, and 'Scan-line Volume' renders the demo source.
With SCANLINE_EXPECT_ABSENT=1 (after the package is removed): it is no longer
listed. Run by scripts/check-deb.sh under an X server.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

check = u.check
check("PV_PLUGIN_PATH" not in os.environ, "no PV_PLUGIN_PATH set")
plm = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
listing = plm.GetLocalInformation()
listed = {listing.GetPluginName(i): (listing.GetPluginFileName(i), listing.GetPluginLoaded(i))
          for i in range(listing.GetNumberOfPlugins())}
u.log("Plugin Manager: %d plugins; ScanlineVolume: %s"
      % (len(listed), listed.get("ScanlineVolume")))
if os.environ.get("SCANLINE_EXPECT_ABSENT") == "1":
    check("ScanlineVolume" not in listed, "removed: ScanlineVolume is no longer listed")
    u.exit_with("CheckInstalledPackage (removed)")

check("ScanlineVolume" in listed, "the Plugin Manager lists ScanlineVolume")
if "ScanlineVolume" in listed:
    path, loaded = listed["ScanlineVolume"]
    check(os.path.realpath(path).startswith("/usr/lib/"),
          "listed from the package's files (%s -> %s)" % (path, os.path.realpath(path)))
    check(not loaded, "not loaded at start, as Debian lists plugins")
    check("ScanlineOverlapDemo" not in globals(), "its proxies are absent before loading")
    LoadDistributedPlugin("ScanlineVolume", remote=False, ns=globals())
    check("ScanlineOverlapDemo" in globals(), "loaded by name: the demo source exists")
    listing = plm.GetLocalInformation()
    check(any(listing.GetPluginName(i) == "ScanlineVolume" and listing.GetPluginLoaded(i)
              for i in range(listing.GetNumberOfPlugins())),
          "the Plugin Manager shows it loaded")
if "ScanlineOverlapDemo" in globals():
    view = u.make_view((200, 200))
    rep = Show(ScanlineOverlapDemo(Resolution=9), view)
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    view.ResetCamera()
    Render(view)
    u.check_volume_image(u.screenshot(view, "installed_package.png"), "installed plugin render")
u.exit_with("CheckInstalledPackage")
