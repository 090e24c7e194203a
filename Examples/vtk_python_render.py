#!/usr/bin/env python3
"""Render a dataset with vtkScanlineVolumeMapper from plain Python VTK.

No ParaView modules are used: only Debian's `vtkmodules` and the wrapped
`scanlinevolume` package. Run with Debian's interpreter and the package on
PYTHONPATH, under an X server (Debian's VTK is GLX only), e.g.

    PYTHONPATH=build/release/lib/python3/dist-packages \\
      xvfb-run -a /usr/bin/python3 Examples/vtk_python_render.py -o demo.png

With no input file it renders the built-in overlap demo (three intersecting
curvilinear grids).
"""
import argparse
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader, vtkXMLImageDataWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)

from scanlinevolume import vtkScanlineOverlapSource, vtkScanlineVolumeMapper


def triples(text, width):
    """'a:b:c,d:e:f' -> [[a, b, c], [d, e, f]] with `width` numbers each."""
    out = []
    for item in text.split(","):
        values = [float(v) for v in item.split(":")]
        if len(values) != width:
            raise ValueError(f"'{item}' needs {width} numbers separated by ':'")
        out.append(values)
    return out


def vector(text):
    values = [float(v) for v in text.split(",")]
    if len(values) != 3:
        raise ValueError(f"'{text}' is not x,y,z")
    return values


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("input", nargs="?", help="a VTK XML file (.vtm .vts .vtu .vti); default: the overlap demo")
    p.add_argument("--array", default="Field", help="point array to render")
    p.add_argument("--size", default="300x300", help="WxH")
    p.add_argument("--camera-position", type=vector, default=[2.5, 1.8, 3.2])
    p.add_argument("--focal-point", type=vector, default=[0.0, 0.0, 0.0])
    p.add_argument("--view-up", type=vector, default=[0.0, 1.0, 0.0])
    p.add_argument("--view-angle", type=float, default=30.0)
    p.add_argument("--color", default="0:0.23:0.30:0.75,1:0.71:0.02:0.15", help="s:r:g:b,...")
    p.add_argument("--opacity", default="0:0,1:0.6", help="s:o,...")
    p.add_argument("--unit-distance", type=float, default=0.1)
    p.add_argument("--overlap", choices=["average", "priority", "sum"], default="average")
    p.add_argument("-o", "--output", default="vtk_python_render.png")
    p.add_argument("--output-float", help="also write the mapper's float RGBA image (.vti)")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))

    if args.input:
        reader = vtkXMLGenericDataObjectReader()
        reader.SetFileName(args.input)
        source = reader
    else:
        source = vtkScanlineOverlapSource()

    mapper = vtkScanlineVolumeMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.SelectScalarArray(args.array)
    mapper.SetScalarModeToUsePointFieldData()
    {"average": mapper.SetOverlapPolicyToAverage,
     "priority": mapper.SetOverlapPolicyToPriority,
     "sum": mapper.SetOverlapPolicyToSum}[args.overlap]()

    color = vtkColorTransferFunction()
    for s, r, g, b in triples(args.color, 4):
        color.AddRGBPoint(s, r, g, b)
    opacity = vtkPiecewiseFunction()
    for s, o in triples(args.opacity, 2):
        opacity.AddPoint(s, o)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(args.unit_distance)

    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*args.camera_position)
    camera.SetFocalPoint(*args.focal_point)
    camera.SetViewUp(*args.view_up)
    camera.SetViewAngle(args.view_angle)
    renderer.ResetCameraClippingRange()
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if args.output_float:
        image = vtkImageData()
        if not mapper.GetLastImage(image):
            print("no image was rendered", file=sys.stderr)
            return 1
        out = vtkXMLImageDataWriter()
        out.SetFileName(args.output_float)
        out.SetInputData(image)
        out.Write()
    print(f"{args.output}: {mapper.GetLastFragmentCount()} fragments, "
          f"{mapper.GetLastTriangleCount()} triangles, {mapper.GetLastScanTime():.3f} s scan")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
