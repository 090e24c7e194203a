"""The properties panel shows, for 'Scan-line Volume', only what acts on it.

ParaView's panel (pqProxyWidget) places each property in the last property
group that lists it and shows its widget when every visibility decorator in
that group's hints and in the property's own hints agrees. This test
evaluates exactly that rule on the composite representations the plugin
extends (image data, rectilinear, structured and unstructured grids, a
multiblock), for the GenericDecorator and CompositeDecorator types that
ParaView's XML uses; any other decorator type counts as "shown".

It runs itself twice as child processes, without and with the plugin:
  - for every other representation type (Outline, Surface, Volume, ...) every
    property is shown or hidden exactly as without the plugin;
  - for 'Scan-line Volume' the surface controls are hidden: Styling (Opacity,
    Point Size, Line Width), Scalar Coloring (Map Scalars, Interpolate Scalars
    Before Mapping), textures, polygon lighting, edge and backface styling,
    ray tracing and the OpenGL-only options; colouring, the Scan-line Volume
    group and the shading controls (Ambient, Diffuse, Specular, Specular
    Power) are shown;
  - each shown shading control changes a shaded image, and the hidden
    controls leave it bit for bit as it was, both where the properties are
    shared from ParaView's Volume (an unstructured grid) and from its Surface
    (a multiblock).
"""
import builtins
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u

SCANLINE = "Scan-line Volume"
# Must be hidden for Scan-line Volume where the representation has them.
INERT = ["Opacity", "PointSize", "LineWidth", "RenderLinesAsTubes", "RenderPointsAsSpheres",
         "MapScalars", "InterpolateScalarsBeforeMapping", "MultiComponentsMapping",
         "Interpolation", "Luminosity", "Roughness", "Metallic", "Texture",
         "SelectTCoordArray", "EdgeColor", "BackfaceRepresentation", "BackfaceOpacity",
         "OSPRayMaterial", "Triangulate", "NonlinearSubdivisionLevel",
         "CoordinateShiftScaleMethod", "ComputePointNormals", "DisableLighting"]
# Must stay shown for Scan-line Volume (the second list only where it exists).
ACTIVE = ["ColorArrayName", "LookupTable", "OverlapPolicy", "IntegrationMethod",
          "EarlyTerminationOpacity", "Ambient", "Diffuse", "Specular", "SpecularPower"]
SHADING = {"Ambient": 0.35, "Diffuse": 0.55, "Specular": 0.65, "SpecularPower": 23.0}


# ---- pqProxyWidget's visibility rule, on the server-manager objects ----------
def decorators(hints):
    if hints is None:
        return []
    out = []
    for i in range(hints.GetNumberOfNestedElements()):
        e = hints.GetNestedElement(i)
        if e.GetName() == "PropertyWidgetDecorator" and e.GetAttribute("type"):
            out.append(e)
    return out


def value_matches(smproxy, e):
    prop = smproxy.GetProperty(e.GetAttribute("property") or "")
    if prop is None or not prop.IsA("vtkSMVectorProperty"):
        return True  # pqGenericPropertyWidgetDecorator ignores it
    index = int(e.GetAttribute("index") or 0)
    if index >= prop.GetNumberOfElements():
        return False
    current = prop.GetElement(index)
    wanted = [e.GetAttribute("value")] if e.GetAttribute("value") is not None else \
        (e.GetAttribute("values") or "").split(" ")
    if isinstance(current, str):
        return current in wanted
    return builtins.any(float(w) == float(current) for w in wanted if w not in ("", None))


def shows(smproxy, e):
    kind = e.GetAttribute("type")
    if kind == "GenericDecorator":
        if e.GetAttribute("mode") != "visibility":
            return True
        match = value_matches(smproxy, e)
        return (not match) if e.GetAttribute("inverse") == "1" else match
    if kind == "CompositeDecorator":
        for i in range(e.GetNumberOfNestedElements()):
            x = e.GetNestedElement(i)
            if x.GetName() == "Expression":
                return expression(smproxy, x)
        return True
    return True


def expression(smproxy, x):
    terms = []
    for i in range(x.GetNumberOfNestedElements()):
        c = x.GetNestedElement(i)
        if c.GetName() == "PropertyWidgetDecorator":
            terms.append(shows(smproxy, c))
        elif c.GetName() == "Expression":
            terms.append(expression(smproxy, c))
    return builtins.any(terms) if x.GetAttribute("type") == "or" else builtins.all(terms)


def panel_visibility(smproxy):
    """{exposed property name: shown} for every property in a group.
    (builtins.all and any: paraview.simple's names replace them here.)"""
    group_of = {}
    for g in range(smproxy.GetNumberOfPropertyGroups()):
        group = smproxy.GetPropertyGroup(g)
        for i in range(group.GetNumberOfProperties()):
            group_of[group.GetPropertyName(i)] = group  # the last group wins
    out = {}
    for name, group in group_of.items():
        prop = smproxy.GetProperty(name)
        if prop is None:
            continue
        decos = decorators(group.GetHints()) + decorators(prop.GetHints())
        out[name] = builtins.all(shows(smproxy, e) for e in decos)
    return out


# ---- the data ----------------------------------------------------------------
def datasets():
    from paraview.simple import (Clip, GroupDatasets, ProgrammableSource, Sphere, Wavelet)
    image = Wavelet()
    image.WholeExtent = [-6, 6, -6, 6, -6, 6]
    structured = ProgrammableSource(OutputDataSetType="vtkStructuredGrid")
    structured.ScriptRequestInformation = (
        "from paraview import util\n"
        "util.SetOutputWholeExtent(self, [0, 7, 0, 7, 0, 7])\n")
    structured.Script = (
        "from vtkmodules.vtkCommonCore import vtkPoints, vtkDoubleArray\n"
        "out = self.GetStructuredGridOutput()\n"
        "out.SetExtent(0, 7, 0, 7, 0, 7)\n"
        "pts = vtkPoints()\n"
        "f = vtkDoubleArray()\n"
        "f.SetName('Field')\n"
        "for k in range(8):\n"
        "    for j in range(8):\n"
        "        for i in range(8):\n"
        "            x, y, z = i / 7.0, j / 7.0 + 0.1 * i / 7.0, k / 7.0\n"
        "            pts.InsertNextPoint(x, y, z)\n"
        "            f.InsertNextValue(x * x + y + z * z)\n"
        "out.SetPoints(pts)\n"
        "out.GetPointData().AddArray(f)\n")
    rect = ProgrammableSource(OutputDataSetType="vtkRectilinearGrid")
    rect.ScriptRequestInformation = (
        "from paraview import util\n"
        "util.SetOutputWholeExtent(self, [0, 7, 0, 7, 0, 7])\n")
    rect.Script = (
        "from vtkmodules.vtkCommonCore import vtkDoubleArray\n"
        "out = self.GetRectilinearGridOutput()\n"
        "out.SetExtent(0, 7, 0, 7, 0, 7)\n"
        "for setter in (out.SetXCoordinates, out.SetYCoordinates, out.SetZCoordinates):\n"
        "    a = vtkDoubleArray()\n"
        "    for v in range(8):\n"
        "        a.InsertNextValue((v / 7.0) ** 1.5)\n"
        "    setter(a)\n")
    clip = Clip(Input=image)
    clip.ClipType = "Plane"
    clip.ClipType.Normal = [1.0, 0.3, 0.0]
    multiblock = GroupDatasets(Input=[clip, Sphere()])
    return [("image", image), ("structured", structured), ("rectilinear", rect),
            ("unstructured", clip), ("multiblock", multiblock)]


def child(mode, outdir):
    from paraview.simple import Render, Show
    if mode == "plugin":
        u.load_plugin(globals())
    view = u.make_view((200, 200))
    record = {}
    for name, src in datasets():
        rep = Show(src, view)
        Render(view)
        entry = {"xml": rep.SMProxy.GetXMLName(), "types": {}}
        for rtype in [str(t) for t in rep.GetProperty("Representation").Available]:
            rep.Representation = rtype
            entry["types"][rtype] = panel_visibility(rep.SMProxy)
        rep.Visibility = 0
        record[name] = entry
    if mode == "plugin":
        record["images"] = render_effects(view)
    with open(os.path.join(outdir, "record.json"), "w") as f:
        json.dump(record, f, indent=1)


def render_effects(view):
    """Scan-line Volume, shaded, on an unstructured grid (its properties
    shared from ParaView's Volume) and on a multiblock (shared from Surface):
    the hidden controls change nothing; each shown shading control changes
    the image."""
    from paraview.simple import Clip, GroupDatasets, Hide, Render, Show, Wavelet
    src = Wavelet()
    src.WholeExtent = [-10, 10, -10, 10, -10, 10]
    clip = Clip(Input=src)
    clip.ClipType = "Plane"
    clip.ClipType.Normal = [1.0, 0.3, 0.0]
    box = Wavelet()  # an image block beside the unstructured one: mixed types
    box.WholeExtent = [4, 10, 4, 10, 4, 10]
    shots = {}
    for name, data in [("unstructured", clip), ("multiblock", GroupDatasets(Input=[clip, box]))]:
        rep = Show(data, view)
        shots[name + "_xml"] = rep.SMProxy.GetXMLName()
        rep.SetRepresentationType(SCANLINE)
        u.colour_volume(rep, ("POINTS", "RTData"))
        rep.Shade = 1
        view.CameraPosition = [40.0, 30.0, 55.0]
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.ResetCamera()
        Render(view)
        steps = [("before", u.screenshot(view, name + "_before.png"))]
        for prop, value in [("Opacity", 0.3), ("MapScalars", 0),
                            ("InterpolateScalarsBeforeMapping", 0), ("PointSize", 9.0),
                            ("LineWidth", 7.0), ("Interpolation", "Flat"),
                            ("BackfaceRepresentation", "Cull Frontface"), ("Triangulate", 1),
                            ("EdgeColor", [1.0, 0.0, 0.0])]:
            rep.SetPropertyWithName(prop, value)
        Render(view)
        steps.append(("hidden", u.screenshot(view, name + "_hidden_changed.png")))
        for prop, value in SHADING.items():
            rep.SetPropertyWithName(prop, value)
            Render(view)
            steps.append((prop, u.screenshot(view, "%s_%s.png" % (name, prop))))
        shots[name] = steps
        Hide(data, view)
    return shots


def run_child(mode):
    return u.run_child(__file__, mode, "TestScanlineVolumePanel")


def parent():
    check = u.check
    _, stock, _ = run_child("stock")
    _, plugin, plugin_out = run_child("plugin")
    check("Failed to locate property" not in plugin_out, "no property group refers to a missing property")
    for name in [n for n in stock if n != "images"]:
        s, p = stock[name], plugin[name]
        check(s["xml"] == p["xml"], "%s: the same composite (%s)" % (name, s["xml"]))
        check(SCANLINE in p["types"], "%s: 'Scan-line Volume' offered" % name)
        for rtype, shown in s["types"].items():
            theirs = p["types"].get(rtype, {})
            differ = sorted(k for k in shown if theirs.get(k) != shown[k])
            check(not differ, "%s, %s: every control shown or hidden as without the plugin%s"
                  % (name, rtype, (": differs for " + ", ".join(differ)) if differ else ""))
        ours = p["types"][SCANLINE]
        present = [k for k in INERT if k in ours]
        shown_inert = [k for k in present if ours[k]]
        check(len(present) >= 10 and not shown_inert,
              "%s: %d surface controls hidden for Scan-line Volume%s"
              % (name, len(present), (", shown: " + ", ".join(shown_inert)) if shown_inert else ""))
        missing = [k for k in ACTIVE if not ours.get(k)]
        check(not missing, "%s: colouring, shading and the Scan-line Volume group shown%s"
              % (name, (", not shown: " + ", ".join(missing)) if missing else ""))
        if "Volume" in s["types"] and "Opacity" in s["types"]["Volume"]:
            check(not s["types"]["Volume"]["Opacity"] and s["types"]["Surface"]["Opacity"],
                  "%s: the rule reads ParaView's own hints (Opacity hidden for Volume, shown "
                  "for Surface)" % name)
    images = plugin["images"]
    check(images.pop("unstructured_xml") == "UnstructuredGridRepresentation" and
          images.pop("multiblock_xml") == "GeometryRepresentation",
          "the images cover both sharing paths (UnstructuredGridRepresentation, "
          "GeometryRepresentation)")
    for name, steps in images.items():
        before = u.check_volume_image(steps[0][1], name + ": shaded Scan-line Volume")
        hidden = u.Image(steps[1][1])
        check(before.max_difference(hidden) == 0,
              "%s: the hidden controls change nothing in the image (max difference %d)"
              % (name, before.max_difference(hidden)))
        previous = hidden
        for prop, path in steps[2:]:
            image = u.Image(path)
            check(previous.max_difference(image) > 2,
                  "%s: %s, shown, reaches the volume's shading (%d levels)"
                  % (name, prop, previous.max_difference(image)))
            previous = image
    return u.finish("TestScanlineVolumePanel")


if __name__ == "__main__":
    if len(sys.argv) == 3:
        child(sys.argv[1], sys.argv[2])
    else:
        u.hold_x_display()
        sys.exit(parent())
