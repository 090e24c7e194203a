"""The gradient-opacity editor: UseGradientOpacity and GradientOpacityPoints
(a table of gradient magnitude and opacity factor) on Scan-line Volume.

ParaView's own Volume has no gradient opacity in its panel, so the oracle
is the opacity itself: on tetrahedra of a Wavelet,
  - a constant factor of 1 is the image without gradient opacity, bit for
    bit (the mapper finds it inactive);
  - a constant factor c is the image whose opacity function is scaled by c
    (the mapper scales each sample's opacity by the factor), within 2
    levels;
  - a ramp over the gradient magnitudes present changes the image, and
    differs from every constant factor's;
  - off again, the plain image; a NaN point is refused with an error.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import GetOpacityTransferFunction, Render, Show, Tetrahedralize, Wavelet

u.hold_x_display()
u.load_plugin(globals())
check = u.check

view = u.make_view((200, 200))
src = Wavelet()
src.WholeExtent = [-10, 10, -10, 10, -10, 10]
rep = Show(Tetrahedralize(Input=src), view)
rep.SetRepresentationType("Scan-line Volume")
u.colour_volume(rep, ("POINTS", "RTData"))
pwf = GetOpacityTransferFunction("RTData")
points = list(pwf.Points)
view.CameraPosition = [35.0, 25.0, 45.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()


def shoot(name):
    Render(view)
    return u.Image(u.screenshot(view, name))


plain = shoot("plain.png")
rep.UseGradientOpacity = 1
rep.GradientOpacityPoints = [0.0, 1.0, 1e6, 1.0]
check(shoot("factor_1.png").max_difference(plain) == 0, "a factor of 1 is the plain image")

C = 0.4
rep.GradientOpacityPoints = [0.0, C, 1e6, C]
constant = shoot("factor_c.png")
rep.UseGradientOpacity = 0
pwf.Points = [v * C if i % 4 == 1 else v for i, v in enumerate(points)]
scaled = shoot("opacity_scaled.png")
pwf.Points = points
check(constant.max_difference(plain) > 20, "a factor of %g changes the image (%d levels)"
      % (C, constant.max_difference(plain)))
check(constant.max_difference(scaled) <= 2, "a factor of %g is the opacity scaled by %g (max "
      "difference %d, mean %.3f)" % (C, C, constant.max_difference(scaled),
                                     constant.mean_difference(scaled)))

# A ramp over the Wavelet's gradient magnitudes (RTData changes by tens per unit).
rep.UseGradientOpacity = 1
rep.GradientOpacityPoints = [0.0, 0.0, 30.0, 1.0]
ramp = shoot("ramp.png")
check(ramp.max_difference(plain) > 20 and ramp.max_difference(constant) > 20,
      "a ramp is another image (%d levels from plain, %d from the constant)"
      % (ramp.max_difference(plain), ramp.max_difference(constant)))
with u.CapturedMessages() as m:
    rep.GradientOpacityPoints = [0.0, float("nan"), 30.0, 1.0]
    Render(view)
check("GradientOpacityPoints must be finite" in m.text, "a NaN point is refused with an error")
rep.UseGradientOpacity = 0
check(shoot("off.png").max_difference(plain) == 0, "off again: the plain image")

u.exit_with("TestScanlineVolumeGradientOpacity")
