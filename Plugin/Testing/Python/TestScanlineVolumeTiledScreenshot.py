"""A screenshot larger than the view, which ParaView renders in tiles (the
camera's window centre moved to each tile, the view angle narrowed to one),
equals a direct render of a view that is itself that large, with the same
camera: each tile shows its part of the volume, not the whole volume again.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

SMALL = (160, 120)
MAG = 3
LARGE = (MAG * SMALL[0], MAG * SMALL[1])

src = ScanlineOverlapDemo()
src.Resolution = 9


def show(view):
    rep = Show(src, view)
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    return rep


def same_camera(view, other):
    view.CameraPosition = list(other.CameraPosition)
    view.CameraFocalPoint = list(other.CameraFocalPoint)
    view.CameraViewUp = list(other.CameraViewUp)
    view.CameraViewAngle = other.CameraViewAngle
    view.CameraParallelProjection = other.CameraParallelProjection
    view.CameraParallelScale = other.CameraParallelScale


def region(img, x0, y0, w, h):
    """The pixels of a w x h region of img, rows from y0 (PNG rows bottom up)."""
    return [img.pixel(x, y) for y in range(y0, y0 + h) for x in range(x0, x0 + w)]


def differences(a, b):
    """Largest channel difference and the fraction of pixels that differ at all."""
    worst, differing = 0, 0
    for p, q in zip(a, b):
        d = max(abs(p[i] - q[i]) for i in range(3))
        worst = max(worst, d)
        differing += d > 0
    return worst, differing / float(len(a))


small = u.make_view(SMALL)
show(small)
small.ResetCamera()
cam = small.GetActiveCamera()
cam.Azimuth(35)
cam.Elevation(25)
small.ResetCamera()

large = u.make_view(LARGE)
show(large)

for parallel in (0, 1):
    kind = "parallel" if parallel else "perspective"
    small.CameraParallelProjection = parallel
    Render(small)
    same_camera(large, small)
    Render(large)
    tiled_path = u.output_path("tiled_%s.png" % kind)
    SaveScreenshot(tiled_path, small, ImageResolution=list(LARGE), TransparentBackground=0)
    direct_path = u.screenshot(large, "direct_%s.png" % kind)
    tiled = u.check_volume_image(tiled_path, "%s screenshot at %dx the view" % (kind, MAG))
    direct = u.check_volume_image(direct_path, "%s view of the large size" % kind)
    check((tiled.width, tiled.height) == LARGE,
          "%s screenshot is %dx%d (got %dx%d)" % (kind, LARGE[0], LARGE[1], tiled.width,
                                                  tiled.height))
    # The same rays, projected through another (shifted) frustum: vertex
    # positions round differently, and an 8-bit image shows it at most as
    # one level on a few pixels.
    worst, fraction = differences(tiled.pixels, direct.pixels)
    u.log("  %s: tiled against direct: max %d levels, %.3f%% of the pixels differ"
          % (kind, worst, 100 * fraction))
    check(worst <= 1 and fraction <= 0.005,
          "%s tiled screenshot equals the direct render (max difference %d <= 1 level, "
          "%.3f%% <= 0.5%% of the pixels differ)" % (kind, worst, 100 * fraction))
    # Each tile holds its own part of the image: no two tiles alike, and
    # the whole volume is not drawn small into each of them.
    tiles = [region(tiled, x * SMALL[0], y * SMALL[1], SMALL[0], SMALL[1])
             for y in range(MAG) for x in range(MAG)]
    alike = [(i, j) for i in range(len(tiles)) for j in range(i + 1, len(tiles))
             if tiles[i] == tiles[j]]
    check(not alike, "%s: no two tiles are identical (%s)" % (kind, alike))
    shrunk = u.Image(u.screenshot(small, "small_%s.png" % kind))
    centre = tiles[(MAG * MAG) // 2]
    worst_centre, _ = differences(centre, shrunk.pixels)
    check(worst_centre > 16, "%s: the centre tile is not the whole view again (max difference %d)"
          % (kind, worst_centre))

u.exit_with("TestScanlineVolumeTiledScreenshot")
