"""Client-server mode: start pvserver (SCANLINE_PVSERVER), connect, load the
plugin on both sides, show the demo source as 'Scan-line Volume' and check
the screenshot (rendered on the server: the client holds only a placeholder),
Reset Camera (bounds from the server) and the LOD switch on the server; then
the Scan-line K-d Tree filter with a restrict box and the interactive preview.
"""
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

check = u.check
pvserver = os.environ.get("SCANLINE_PVSERVER", "pvserver")

port = u.free_port()
server_log_path = u.output_path("pvserver.log")
server_log = open(server_log_path, "w")
u.log("starting %s --server-port=%d (log %s)" % (pvserver, port, server_log_path))
# --timeout (minutes): a safety net should this client die without closing.
server = subprocess.Popen([pvserver, "--server-port=%d" % port, "--timeout=10"],
                          stdout=server_log, stderr=subprocess.STDOUT)


def server_text():
    with open(server_log_path) as f:
        return f.read()


def stop_server(kill=False):
    """Shows the server log. The server ends by itself when this client
    process exits (ParaView 5.11 closes the connection only then, not at
    Disconnect()); it is killed only if the test could not connect."""
    if kill and server.poll() is None:
        server.kill()
        server.wait()
    server_log.flush()
    u.log("pvserver log:\n    " + "\n    ".join(server_text().splitlines()))


deadline = time.time() + 60
while "Accepting connection" not in server_text():
    if server.poll() is not None or time.time() > deadline:
        u.log("FAIL: pvserver did not start")
        stop_server(kill=True)
        sys.exit(1)
    time.sleep(0.1)

connected = False
try:
    Connect("localhost", port)
    connected = True
    u.load_plugin(globals(), remote=True)
    u.load_plugin(globals(), remote=False)
    view = u.make_view((300, 300))
    src = ScanlineOverlapDemo()
    src.Resolution = 11
    moved = Transform(Input=src)
    moved.Transform.Translate = [0.0, 4.0, -1.0]
    rep = Show(moved, view)
    check("Scan-line Volume" in list(rep.Representation.Available), "'Scan-line Volume' offered")
    rep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(rep)
    Render(view)  # updates the view: the client learns the bounds from the server
    view.ResetCamera()
    fp = view.CameraFocalPoint
    check(max(abs(a - b) for a, b in zip(fp, [0.0, 4.0, -1.0])) < 1e-3,
          "Reset Camera uses the bounds from the server (focal point %s)" % list(fp))
    Render(view)
    u.check_volume_image(u.screenshot(view, "cs_render.png"), "client-server render")
    view.SMProxy.InteractiveRender()
    check(u.info(rep, "LastRenderImageSampleDistance") == 4.0, "interactive render on the server at 4")
    view.StillRender()
    check(u.info(rep, "LastRenderImageSampleDistance") == 1.0, "still render on the server at 1")
    for kind in ("Surface", "Scan-line Volume", "Outline", "Scan-line Volume"):
        rep.SetRepresentationType(kind)
        Render(view)
    u.check_volume_image(u.screenshot(view, "cs_render_again.png"), "after switching types")

    # The k-d tree filter on the server. The representation's information
    # properties are pulled from the client (ParaView pulls from the client
    # first when a proxy lives there too), whose mapper has no data: the k-d
    # tree statistics are 0 there, so the images show what the server did.
    kd = ScanlineKdTree(Input=moved)
    kd.UpdatePipeline()
    kd.SMProxy.UpdatePropertyInformation()
    check(kd.SMProxy.GetProperty("NumberOfNodes").GetElement(0) > 0,
          "the k-d tree filter's NumberOfNodes comes from the server")
    Hide(moved, view)
    krep = Show(kd, view)
    krep.SetRepresentationType("Scan-line Volume")
    u.colour_volume(krep)
    Render(view)
    full = u.Image(u.screenshot(view, "cs_kd_exact.png"))
    krep.UseRestrictBox = 1
    krep.RestrictBoxPosition = [-1.0, 3.0, -2.0]  # half of the moved [-1, 1] x [3, 5] x [-2, 0]
    krep.RestrictBoxScale = [1.0, 2.0, 2.0]
    Render(view)
    half = u.check_volume_image(u.screenshot(view, "cs_restrict_box.png"),
                                "client-server restrict box", min_fraction=0.05)
    check(half.mean_difference(full) > 1.0, "the server renders the restrict box only")
    krep.UseRestrictBox = 0
    krep.PreviewDepth = 3
    Render(view)
    preview = u.Image(u.screenshot(view, "cs_preview3.png"))
    mean = preview.mean_difference(full)
    check(preview.max_difference(full) > 10 and mean <= 6.0,
          "the server draws the k-d tree preview (PreviewDepth 3: mean difference %.2f)" % mean)
    krep.PreviewDepth = -1
    Render(view)
    check(u.Image(u.screenshot(view, "cs_kd_exact_again.png")).max_difference(full) <= 1,
          "PreviewDepth -1: the exact image again")
    # Drop the proxies before disconnecting (their deletion talks to the server).
    del krep, kd, rep, moved, src, view
    Disconnect()
finally:
    check(server.poll() is None, "pvserver is still running after the session (no crash)")
    stop_server(kill=not connected)
check("SIGSEGV" not in server_text() and " ERR|" not in server_text(),
      "no errors in the pvserver log")
sys.exit(u.finish("TestScanlineVolumeClientServer"))
