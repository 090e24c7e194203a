"""Colouring 'Scan-line Volume' by a 3-component point array renders what the
colour map shows, as ParaView's own 'Volume' does: its Magnitude, or the
chosen component. A wavelet with a vector V from the Calculator, and the
Calculator's mag(V) and V_Z as scalars:
- Scan-line Volume of V by Magnitude is the screenshot of mag(V), and of V
  by Z the screenshot of V_Z (the colour map rescaled to the data range
  follows the mode too: the same ranges);
- ParaView's stock 'Volume' of the same image data changes between the two
  modes in the same way: Magnitude renders like mag(V), Z like V_Z, and the
  two differ as much as mag(V) and V_Z do (no comparison between the two
  renderers, which integrate differently).
No warning is printed for the vector array.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

u.load_plugin(globals())
check = u.check

wavelet = Wavelet()
wavelet.WholeExtent = [-6, 6, -6, 6, -6, 6]
vector = Calculator(Input=wavelet)
vector.ResultArrayName = "V"
vector.Function = "RTData*iHat + (30*coordsY + 150)*jHat + (25*coordsZ - 12*coordsX + 170)*kHat"
magnitude = Calculator(Input=vector)
magnitude.ResultArrayName = "Vmag"
magnitude.Function = "mag(V)"
data = Calculator(Input=magnitude)
data.ResultArrayName = "Vz"
data.Function = "V_Z"
data.UpdatePipeline()

view = u.make_view((240, 200))
view.UseFXAA = 0
rep = Show(data, view)


def look():
    cam = view.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(0, 0, 1)
    cam.SetViewUp(0, 1, 0)
    view.ResetCamera()
    cam.Azimuth(35)
    cam.Elevation(25)
    cam.OrthogonalizeViewUp()
    view.ResetCamera()


def shot(kind, colour, name):
    """Screenshot of `data` as `kind` coloured by `colour` (association,
    name[, component]), the colour map rescaled to its data range with one
    preset and opacity ramp. Returns the Image and the colour map's range."""
    rep.SetRepresentationType(kind)
    ColorBy(rep, colour)
    lut, _ = u.colour_volume(rep, colour[:2])
    rep.ScalarOpacityUnitDistance = 1.5
    look()
    Render(view)
    path = u.screenshot(view, name)
    return u.Image(path), (lut.RGBPoints[0], lut.RGBPoints[-4])


def same(a, b, what):
    d = a.max_difference(b)
    check(d == 0, "%s: bitwise the same screenshot (max difference %d of 255)" % (what, d))


with u.CapturedMessages() as messages:
    sl_mag, r_mag = shot("Scan-line Volume", ("POINTS", "V", "Magnitude"), "scanline_V_magnitude.png")
    sl_vmag, r_vmag = shot("Scan-line Volume", ("POINTS", "Vmag"), "scanline_Vmag.png")
    sl_z, r_z = shot("Scan-line Volume", ("POINTS", "V", "Z"), "scanline_V_z.png")
    sl_vz, r_vz = shot("Scan-line Volume", ("POINTS", "Vz"), "scanline_Vz.png")
check(max(abs(r_mag[0] - r_vmag[0]), abs(r_mag[1] - r_vmag[1])) < 1e-6 * abs(r_vmag[1]),
      "V by Magnitude rescales to the range of mag(V) (%s, %s)" % (r_mag, r_vmag))
check(max(abs(r_z[0] - r_vz[0]), abs(r_z[1] - r_vz[1])) < 1e-6 * abs(r_vz[1]),
      "V by Z rescales to the range of V_Z (%s, %s)" % (r_z, r_vz))
u.check_volume_image(sl_vmag.path, "Scan-line Volume of mag(V)")
u.check_volume_image(sl_vz.path, "Scan-line Volume of V_Z")
same(sl_mag, sl_vmag, "Scan-line Volume: V by Magnitude = mag(V) as a scalar")
same(sl_z, sl_vz, "Scan-line Volume: V by Z = V_Z as a scalar")
sl_change = sl_vmag.mean_difference(sl_vz)
check(sl_mag.mean_difference(sl_z) > 2.0 and sl_change > 2.0,
      "Scan-line Volume: Magnitude and Z are different images (mean difference %.2f of 255)"
      % sl_change)
check(not any(w in u.without_hint(messages.text) for w in ("Warning", "WARN", "ERROR", "ERR|")),
      "no warning or error for the vector array (but the image-data hint)")

# ParaView's stock Volume, the same modes on the same image data.
if "Volume" in list(rep.Representation.Available):
    pv_mag, _ = shot("Volume", ("POINTS", "V", "Magnitude"), "volume_V_magnitude.png")
    pv_vmag, _ = shot("Volume", ("POINTS", "Vmag"), "volume_Vmag.png")
    pv_z, _ = shot("Volume", ("POINTS", "V", "Z"), "volume_V_z.png")
    pv_vz, _ = shot("Volume", ("POINTS", "Vz"), "volume_Vz.png")
    u.check_volume_image(pv_vmag.path, "stock Volume of mag(V)")
    change = pv_vmag.mean_difference(pv_vz)
    # The GPU mapper's own magnitude and component images may differ from
    # the scalar arrays' by rounding: far below the change between modes.
    for got, want, what in [(pv_mag, pv_vmag, "Magnitude renders like mag(V)"),
                            (pv_z, pv_vz, "Z renders like V_Z")]:
        d = got.mean_difference(want)
        check(d < 0.25 * change, "stock Volume: V by %s (mean difference %.2f, modes %.2f apart)"
              % (what, d, change))
    check(pv_mag.mean_difference(pv_z) > 2.0,
          "stock Volume: V by Magnitude and by Z differ (mean difference %.2f), as for "
          "Scan-line Volume (%.2f)" % (pv_mag.mean_difference(pv_z), sl_change))
else:
    u.log("  ParaView offers no 'Volume' for this data: stock comparison skipped")

u.exit_with("TestScanlineVolumeVectors")
