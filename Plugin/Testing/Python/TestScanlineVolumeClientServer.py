"""Client-server mode: start pvserver (SCANLINE_PVSERVER), connect, load the
plugin on both sides, show the demo source as 'Scan-line Volume' and check
the screenshot (rendered on the server: the client holds only a placeholder),
Reset Camera (bounds from the server) and the LOD switch on the server.
"""
import os
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scanline_test_utils as u
from paraview.simple import *

check = u.check
pvserver = os.environ.get("SCANLINE_PVSERVER", "pvserver")

sock = socket.socket()
sock.bind(("localhost", 0))
port = sock.getsockname()[1]
sock.close()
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
    # Drop the proxies before disconnecting (their deletion talks to the server).
    del rep, moved, src, view
    Disconnect()
finally:
    check(server.poll() is None, "pvserver is still running after the session (no crash)")
    stop_server(kill=not connected)
check("SIGSEGV" not in server_text() and " ERR|" not in server_text(),
      "no errors in the pvserver log")
sys.exit(u.finish("TestScanlineVolumeClientServer"))
