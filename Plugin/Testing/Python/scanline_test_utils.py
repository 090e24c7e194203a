"""Helpers shared by the Scan-line Volume plugin tests (pvpython and the GUI).

Environment (set by Plugin/Testing/CMakeLists.txt):
  SCANLINE_PLUGIN       the plugin library (ScanlineVolume.so) to load
  SCANLINE_TEST_OUTPUT  a folder for screenshots and logs
"""
import ctypes
import math
import os
import sys
import time

_failures = []
_display = None


def hold_x_display(timeout=20.0):
    """Opens a connection to $DISPLAY, retrying, and keeps it open.

    An X server (Xvfb under xvfb-run) resets when its last client
    disconnects, and a connection attempted during the reset fails; VTK then
    aborts ("bad X server connection"). Holding one connection for the life
    of the process stops resets while the test runs. Returns True if the
    display could be opened.
    """
    global _display
    if _display:
        return True
    if not os.environ.get("DISPLAY"):
        return False
    try:
        x11 = ctypes.cdll.LoadLibrary("libX11.so.6")
    except OSError:
        return False
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    deadline = time.time() + timeout
    while True:
        d = x11.XOpenDisplay(None)
        if d:
            _display = d  # deliberately never closed
            return True
        if time.time() > deadline:
            print("cannot open display %r" % os.environ.get("DISPLAY"), flush=True)
            return False
        time.sleep(0.1)


hold_x_display()


def log(msg):
    print(msg, flush=True)


def check(cond, msg):
    """Records a failed check without stopping, so one run reports them all."""
    if cond:
        log("  ok: " + msg)
    else:
        log("FAIL: " + msg)
        _failures.append(msg)
    return cond


def finish(name):
    """Prints the verdict and returns the exit status (0 passed, 1 failed)."""
    if _failures:
        log("%s: %d check(s) failed:" % (name, len(_failures)))
        for f in _failures:
            log("  - " + f)
        return 1
    log("%s: all checks passed" % name)
    return 0


def exit_with(name):
    """Prints the verdict, ends the session and exits with 0 (passed) or 1.

    Disconnect() first: with ParaView 5.11 (Debian), sys.exit() while a render
    view is alive crashes in the view's destructor at interpreter teardown.
    """
    code = finish(name)
    from paraview.simple import Disconnect
    Disconnect()
    sys.stdout.flush()
    sys.exit(code)


def run_child(script, mode, name, timeout=240):
    """Runs `script` again as a child pvpython (SCANLINE_PVPYTHON) with the
    arguments `mode outdir`, outdir a fresh folder of the output; the child
    writes its findings to outdir/record.json. Returns (outdir, record,
    captured output); a child that fails or writes no record fails the test
    `name` and ends it."""
    import json
    import subprocess
    outdir = output_path(mode)
    os.makedirs(outdir, exist_ok=True)
    proc = subprocess.run([os.environ["SCANLINE_PVPYTHON"], os.path.abspath(script), mode, outdir],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout)
    log("---- %s child (exit %d) ----\n%s" % (mode, proc.returncode, proc.stdout))
    check(proc.returncode == 0, "%s child exits with 0" % mode)
    record = os.path.join(outdir, "record.json")
    if not os.path.isfile(record):
        check(False, "%s child wrote its record" % mode)
        sys.exit(finish(name))
    with open(record) as f:
        return outdir, json.load(f), proc.stdout


def output_dir():
    d = os.environ.get("SCANLINE_TEST_OUTPUT") or os.getcwd()
    os.makedirs(d, exist_ok=True)
    return d


def output_path(name):
    return os.path.join(output_dir(), name)


def free_port():
    """A TCP port on localhost that was free a moment ago (for pvserver)."""
    import socket
    sock = socket.socket()
    sock.bind(("localhost", 0))
    port = sock.getsockname()[1]
    sock.close()
    return port


def plugin_path():
    p = os.environ.get("SCANLINE_PLUGIN")
    if not p or not os.path.isfile(p):
        log("FAIL: SCANLINE_PLUGIN does not name the plugin library: %r" % p)
        sys.exit(2)
    return p


def load_plugin(ns, remote=False):
    from paraview.simple import LoadPlugin
    path = plugin_path()
    log("loading plugin %s (remote=%s)" % (path, remote))
    LoadPlugin(path, remote=remote, ns=ns)


def info(rep, name):
    """Value of an information-only property of a (composite) representation."""
    rep.SMProxy.UpdatePropertyInformation()
    prop = rep.SMProxy.GetProperty(name)
    if prop is None:
        raise KeyError("representation has no property %s" % name)
    return prop.GetElement(0)


def info3(rep, name):
    """The three values of an information-only property."""
    rep.SMProxy.UpdatePropertyInformation()
    prop = rep.SMProxy.GetProperty(name)
    return [prop.GetElement(i) for i in range(3)]


def paraview_version():
    """(major, minor) of the ParaView running this script."""
    from paraview import servermanager
    return (servermanager.vtkSMProxyManager.GetVersionMajor(),
            servermanager.vtkSMProxyManager.GetVersionMinor())


# The names that differ between the supported ParaView versions, in one place.
def matplotlib_preset(name):
    """ParaView 6.0 dropped " (matplotlib)" from the names of those colour
    presets ("Viridis (matplotlib)" is "Viridis"), and ApplyPreset raises on
    an unknown name there."""
    return name if paraview_version() >= (6, 0) else name + " (matplotlib)"


VIRIDIS = matplotlib_preset("Viridis")
INFERNO = matplotlib_preset("Inferno")
# ParaView 5.13 exposes a representation's Position as Translation, and
# refuses "Position" on representations.
TRANSLATION = "Translation" if paraview_version() >= (5, 13) else "Position"


def ghost_cells(source, layers=1):
    """ParaView's ghost cells generator on `source`, building `layers` layers
    whether or not downstream asks: "Ghost Cells" (GhostCells) with
    NumberOfGhostLayers from ParaView 5.12, "Ghost Cells Generator"
    (GhostCellsGenerator) with MinimumNumberOfGhosts before."""
    import paraview.simple as simple
    make = getattr(simple, "GhostCells", None) or simple.GhostCellsGenerator
    ghosts = make(Input=source)
    names = ghosts.ListProperties()
    ghosts.BuildIfRequired = 0
    setattr(ghosts, "NumberOfGhostLayers" if "NumberOfGhostLayers" in names
            else "MinimumNumberOfGhosts", layers)
    return ghosts


def make_view(size=(400, 400)):
    from paraview.simple import CreateView
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    if view.GetProperty("UseColorPaletteForBackground") is not None:
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def look_down(view, scale):
    """Parallel projection straight down -z onto the origin, half height
    `scale`; renders once first, since the first render places the camera."""
    from paraview.simple import Render
    Render(view)
    view.CameraPosition = [0.0, 0.0, 100.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale


def colour_volume(rep, array=("POINTS", "Field"), preset=VIRIDIS):
    """Colours rep by array with a preset and a linear opacity ramp over the data range."""
    from paraview.simple import ColorBy, GetColorTransferFunction, GetOpacityTransferFunction
    ColorBy(rep, array)
    rep.RescaleTransferFunctionToDataRange(True, False)
    lut = GetColorTransferFunction(array[1])
    if not lut.ApplyPreset(preset, True):
        log("FAIL: preset %r not found" % preset)
        _failures.append("preset")
    pwf = GetOpacityTransferFunction(array[1])
    lo, hi = lut.RGBPoints[0], lut.RGBPoints[-4]
    pwf.Points = [lo, 0.0, 0.5, 0.0, hi, 0.9, 0.5, 0.0]
    return lut, pwf


def screenshot(view, name):
    from paraview.simple import SaveScreenshot
    path = output_path(name)
    SaveScreenshot(path, view, ImageResolution=list(view.ViewSize), TransparentBackground=0)
    return path


def grab_window(view, name):
    """Writes what the view's render window shows now, without rendering again
    (SaveScreenshot renders a still frame; this keeps an interactive one),
    and returns it as an Image."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    grab.Update()
    path = output_path(name)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(grab.GetOutput())
    writer.Write()
    return Image(path)


class Image:
    """An RGB(A) PNG read with vtkPNGReader, with a few statistics."""

    def __init__(self, path):
        from vtkmodules.vtkIOImage import vtkPNGReader
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        img = reader.GetOutput()
        dims = img.GetDimensions()
        self.width, self.height = dims[0], dims[1]
        scalars = img.GetPointData().GetScalars()
        if scalars is None or self.width * self.height == 0:
            raise RuntimeError("cannot read image %s" % path)
        self.ncomp = scalars.GetNumberOfComponents()
        self.pixels = [tuple(int(scalars.GetComponent(i, c)) for c in range(3))
                       for i in range(scalars.GetNumberOfTuples())]
        self.path = path

    def pixel(self, x, y):
        return self.pixels[y * self.width + x]

    def background(self):
        """The most frequent colour along the border."""
        counts = {}
        w, h = self.width, self.height
        border = [(x, 0) for x in range(w)] + [(x, h - 1) for x in range(w)] + \
                 [(0, y) for y in range(h)] + [(w - 1, y) for y in range(h)]
        for x, y in border:
            p = self.pixel(x, y)
            counts[p] = counts.get(p, 0) + 1
        return max(counts, key=counts.get)

    def foreground(self, bg=None, tol=8):
        bg = bg or self.background()
        return [p for p in self.pixels if max(abs(p[i] - bg[i]) for i in range(3)) > tol]

    def stats(self):
        bg = self.background()
        fg = self.foreground(bg)
        lum = [0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] for p in fg]
        mean = sum(lum) / len(lum) if lum else 0.0
        std = math.sqrt(sum((v - mean) ** 2 for v in lum) / len(lum)) if lum else 0.0
        return {
            "background": bg,
            "foreground_fraction": len(fg) / float(len(self.pixels)),
            "distinct_colours": len(set(fg)),
            "luminance_mean": mean,
            "luminance_std": std,
        }

    def max_difference(self, other):
        if (self.width, self.height) != (other.width, other.height):
            return 255
        return max(max(abs(a[i] - b[i]) for i in range(3)) for a, b in zip(self.pixels, other.pixels))

    def mean_difference(self, other):
        if (self.width, self.height) != (other.width, other.height):
            return 255.0
        total = sum(sum(abs(a[i] - b[i]) for i in range(3)) for a, b in zip(self.pixels, other.pixels))
        return total / (3.0 * len(self.pixels))


def check_volume_image(path, what, min_fraction=0.10, min_colours=50, min_std=4.0):
    """Asserts that the screenshot shows a non-empty, varying volume image."""
    img = Image(path)
    s = img.stats()
    log("  %s: %dx%d, background %s, foreground %.1f%%, %d colours, luminance %.1f +- %.1f (%s)"
        % (what, img.width, img.height, s["background"], 100 * s["foreground_fraction"],
           s["distinct_colours"], s["luminance_mean"], s["luminance_std"], path))
    check(s["foreground_fraction"] >= min_fraction,
          "%s: at least %.0f%% of the pixels differ from the background (got %.1f%%)"
          % (what, 100 * min_fraction, 100 * s["foreground_fraction"]))
    check(s["distinct_colours"] >= min_colours,
          "%s: at least %d distinct colours (got %d)" % (what, min_colours, s["distinct_colours"]))
    check(s["luminance_std"] >= min_std,
          "%s: pixel values vary (luminance std %.1f >= %.1f)" % (what, s["luminance_std"], min_std))
    return img


# Scan-line Volume's own, expected once where it shows image data only.
IMAGE_DATA_HINT = "ParaView's 'Volume' representation ray casts image data"


def without_hint(text):
    """text without the image-data hint: its message line, and the
    'Warning: In <file>, line N' line VTK's output window puts before it."""
    lines = text.splitlines()
    keep = []
    for i, line in enumerate(lines):
        if IMAGE_DATA_HINT in line:
            continue
        if i + 1 < len(lines) and IMAGE_DATA_HINT in lines[i + 1] and line.startswith("Warning: In"):
            continue
        keep.append(line)
    return "\n".join(keep)


class CapturedMessages:
    """Captures VTK errors and warnings of this process (vtkStringOutputWindow)."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
        self._previous = vtkOutputWindow.GetInstance()  # kept alive by this reference
        self._window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self._window)
        self.text = ""
        return self

    def __exit__(self, *exc):
        from vtkmodules.vtkCommonCore import vtkOutputWindow
        self.text = self._window.GetOutput()
        vtkOutputWindow.SetInstance(self._previous)
        if self.text.strip():
            log("  captured VTK messages:\n    " + "\n    ".join(self.text.strip().splitlines()))
        return False
