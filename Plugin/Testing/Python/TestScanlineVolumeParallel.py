"""Parallel rendering on ParaView's MPI (sort-first: each rank scan-converts
its own row band from every rank's triangles): the overlap demo's three
intersecting grids, spread so that overlapping blocks sit on different
ranks, must give screenshots bitwise identical to the serial render:
- pvbatch serially (the reference);
- mpirun -np 2 pvbatch, blocks 0 and 2 on rank 0, block 1 on rank 1;
- mpirun -np 3 pvbatch, blocks 0 and 2 on rank 0, block 1 on rank 2, rank 1
  holding no data;
- mpirun -np 2 pvserver with this pvpython as the client, block 1 on rank 0
  and blocks 0 and 2 on rank 1.
Each at two views (the second frame's bands are balanced by the first's
band times); the rank holding no data prints no warning (its log is
checked). Ghost cells: a wavelet spread by RedistributeDataSet with a ghost
layer from the ghost cells generator, under the Sum policy, on 2 and 3
ranks and on 3 ranks with 2 pieces (one rank empty), is bitwise the serial
render: the duplicated cells count once. the 2-rank pvbatch case also with the Scan-line K-d Tree
filter and a restrict box (each rank culls with the tree of its own blocks). Also checked: the fragments equal the serial ones, rank 0 held
the blocks it was given and received triangles from the others, and the
serial render exchanged nothing.

Environment: SCANLINE_PVBATCH, SCANLINE_PVSERVER, SCANLINE_MPIRUN (the
programs), besides the usual SCANLINE_PLUGIN and SCANLINE_TEST_OUTPUT.
"""
import json
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import scanline_test_utils as u
import scanline_parallel_scene as scene

check = u.check
pvbatch = os.environ.get("SCANLINE_PVBATCH", "pvbatch")
pvserver = os.environ.get("SCANLINE_PVSERVER", "pvserver")
mpirun = os.environ.get("SCANLINE_MPIRUN", "mpirun")
script = os.path.join(here, "scanline_parallel_scene.py")
# pvpython itself runs as an MPI singleton, which leaves Open MPI's and
# PMIx's variables in its environment; mpirun started with them fails at
# once, silently (it takes itself for a nested launch).
env = {k: v for k, v in os.environ.items()
       if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_", "ORTE_"))}
# Open MPI: allowed as root (CI containers), more ranks than cores, and no
# cross-memory attach (refused where ptrace is restricted). Open MPI 4.1
# (Debian 12) reads the OMPI_MCA_ names; Open MPI 5 (Debian 13, forky) maps
# with PRRTE (PRTE_MCA_) and renamed the shared-memory transport vader to sm.
env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
            "OMPI_MCA_rmaps_base_oversubscribe": "1",
            "PRTE_MCA_rmaps_default_mapping_policy": ":oversubscribe",
            "OMPI_MCA_btl_vader_single_copy_mechanism": "none",
            "OMPI_MCA_btl_sm_single_copy_mechanism": "none"})
TIMEOUT = 240  # seconds per run: a hang fails the test instead of stalling it


def run(name, launcher, extra=()):
    """Runs the scene script under `launcher` (pvbatch, or mpirun ... pvbatch)
    with `extra` arguments; returns its JSON report (None on failure)."""
    prefix = u.output_path(name)
    log_path = prefix + ".log"
    command = list(launcher) + [script, prefix] + list(extra)
    u.log("running %s: %s" % (name, " ".join(command)))
    with open(log_path, "w") as log:
        try:
            rc = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                                timeout=TIMEOUT).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout after %d s" % TIMEOUT
    text = open(log_path).read()
    if not check(rc == 0 and os.path.exists(prefix + ".json"),
                 "%s ran (exit status %s, log %s)" % (name, rc, log_path)):
        u.log("    " + "\n    ".join(text.splitlines()[-30:]))
        return None
    check("Segmentation" not in text and "ERR|" not in text, "%s: no errors in its log" % name)
    with open(prefix + ".json") as f:
        return json.load(f)


def same_image(a, b, what):
    ia, ib = u.Image(a), u.Image(b)
    same = (ia.width, ia.height) == (ib.width, ib.height) and ia.pixels == ib.pixels
    check(same, "%s: bitwise identical to the serial render (max difference %d of 255)"
          % (what, 0 if same else ia.max_difference(ib)))


ref = run("serial", [pvbatch])
if ref:
    for v, entry in enumerate(ref["views"]):
        check(entry["LastRenderProcesses"] == 1 and entry["LastRenderBytesSent"] == 0 and
              entry["LastRenderBytesReceived"] == 0,
              "serial view %d: one process, nothing exchanged" % v)
        check(entry["LastRenderNumberOfGrids"] == 3, "serial view %d: rank 0 holds all 3 grids" % v)
        check(entry["LastRenderSuspendedDepthPeelingForVolumes"] == 0,
              "serial view %d: depth peeling for volumes stays on" % v)
        u.check_volume_image(u.output_path("serial-%d.png" % v), "serial view %d" % v)

# (name, ranks, BlockPieces, grids on rank 0)
for name, ranks, pieces, root_grids in [("np2", 2, "0,1,0", 2), ("np3", 3, "0,2,0", 2)]:
    got = run(name, [mpirun, "-np", str(ranks), pvbatch], ["--pieces", pieces])
    if not (got and ref):
        continue
    for v, entry in enumerate(got["views"]):
        what = "%s (BlockPieces %s) view %d" % (name, pieces, v)
        same_image(u.output_path("serial-%d.png" % v), u.output_path("%s-%d.png" % (name, v)), what)
        check(entry["LastRenderProcesses"] == ranks, "%s: %d processes" % (what, ranks))
        check(entry["LastRenderSuspendedDepthPeelingForVolumes"] == 1,
              "%s: depth peeling for volumes is switched off for a parallel frame" % what)
        check(entry["LastRenderNumberOfGrids"] == root_grids,
              "%s: rank 0 holds %d grids (got %d)" % (what, root_grids,
                                                     entry["LastRenderNumberOfGrids"]))
        check(entry["LastRenderBytesReceived"] > 0 and entry["LastRenderBytesSent"] > 0,
              "%s: rank 0 exchanged triangles (sent %d, received %d bytes)"
              % (what, entry["LastRenderBytesSent"], entry["LastRenderBytesReceived"]))
        check(entry["LastRenderFragmentCount"] == ref["views"][v]["LastRenderFragmentCount"],
              "%s: the serial render's %d fragments (got %d)"
              % (what, ref["views"][v]["LastRenderFragmentCount"], entry["LastRenderFragmentCount"]))
        # The second still render of an unchanged view exchanged nothing.
        check(entry["LastRenderTrianglesReused"] == 0 and entry["repeat_reused"] == 1,
              "%s: the frame after a camera move exchanged triangles, its repeat none" % what)
    what = "%s (BlockPieces %s) after a transfer function edit" % (name, pieces)
    same_image(u.output_path("serial-tf.png"), u.output_path("%s-tf.png" % name), what)
    edited = got["edited"]
    check(edited["LastRenderTrianglesReused"] == 1 and edited["LastRenderBytesSent"] == 0 and
          edited["LastRenderBytesReceived"] == 0,
          "%s: no triangles exchanged (sent %d, received %d bytes)"
          % (what, edited["LastRenderBytesSent"], edited["LastRenderBytesReceived"]))



def warnings_in_log(name, only_scanline=False):
    """The warning lines of a run's log (of this plugin's classes only, with
    `only_scanline`: ParaView's own filters may warn about their inputs)."""
    with open(u.output_path(name + ".log")) as f:
        lines = [l for l in f.read().splitlines() if "WARN|" in l]
    return [l for l in lines if "Scanline" in l] if only_scanline else lines


# The rank holding nothing (np3: rank 1) has nothing to say.
if ref:
    quiet = warnings_in_log("np3")
    check(not quiet, "np3 (rank 1 holds no data): no warning printed (%s)" % quiet)

# Ghost cells (DUPLICATECELL) are skipped as VTK's mappers skip them.
ref_ghosts = run("serial-ghosts", [pvbatch], ["--source", "ghosts"])
for name, ranks, extra in [("np2-ghosts", 2, []), ("np3-ghosts", 3, []),
                           ("np3-ghosts-2pieces", 3, ["--partitions", "2"])]:
    got = run(name, [mpirun, "-np", str(ranks), pvbatch], ["--source", "ghosts"] + extra)
    if not (got and ref_ghosts):
        continue
    for v in range(len(got["views"])):
        same_image(u.output_path("serial-ghosts-%d.png" % v), u.output_path("%s-%d.png" % (name, v)),
                   "%s, Sum over a ghost layer, view %d" % (name, v))
    same_image(u.output_path("serial-ghosts-tf.png"), u.output_path("%s-tf.png" % name),
               "%s, Sum over a ghost layer, after a transfer function edit" % name)
    said = warnings_in_log(name, only_scanline=True)
    check(not said, "%s: no warning from Scan-line Volume (%s)" % (name, said))

# Each rank culls its own triangles with the k-d tree of its own blocks
# (the Scan-line K-d Tree filter upstream, a restrict box): the same bits.
ref_kd = run("serial-kd", [pvbatch], ["--kdtree"])
got_kd = run("np2-kd", [mpirun, "-np", "2", pvbatch], ["--kdtree", "--pieces", "0,1,0"])
if ref_kd and got_kd:
    for v, entry in enumerate(got_kd["views"]):
        what = "np2 (BlockPieces 0,1,0) with k-d trees and a restrict box, view %d" % v
        same_image(u.output_path("serial-kd-%d.png" % v), u.output_path("np2-kd-%d.png" % v),
                   what)
        check(entry["LastRenderKdTreeInUse"] == 1 and entry["LastRenderCulledTriangleCount"] > 0,
              "%s: rank 0's tree in use, %d triangles culled over the ranks"
              % (what, entry["LastRenderCulledTriangleCount"]))
        check(ref_kd["views"][v]["LastRenderCulledTriangleCount"] > 0,
              "serial view %d with the tree culls (%d)"
              % (v, ref_kd["views"][v]["LastRenderCulledTriangleCount"]))

# pvserver on two MPI ranks, this process as its client.
port = u.free_port()
server_log_path = u.output_path("pvserver-np2.log")
server_log = open(server_log_path, "w")
server_command = [mpirun, "-np", "2", pvserver, "--server-port=%d" % port, "--timeout=5"]
u.log("starting " + " ".join(server_command))
server = subprocess.Popen(server_command, stdout=server_log, stderr=subprocess.STDOUT, env=env)


def server_text():
    with open(server_log_path) as f:
        return f.read()


deadline = time.time() + 90
while "Accepting connection" not in server_text() and server.poll() is None \
        and time.time() < deadline:
    time.sleep(0.2)
if check("Accepting connection" in server_text(), "pvserver -np 2 started"):
    from paraview.simple import Connect, Disconnect, SaveScreenshot
    Connect("localhost", port)
    # The proxies go where the scene's code looks them up.
    u.load_plugin(vars(scene), remote=True)
    u.load_plugin(vars(scene), remote=False)
    view, rep = scene.build(pieces=[1, 0, 1])
    for v in range(len(scene.VIEWS)):
        scene.look(view, v)
        view.StillRender()
        path = u.output_path("pvserver-np2-%d.png" % v)
        SaveScreenshot(path, view, ImageResolution=list(view.ViewSize), TransparentBackground=0)
        if ref:
            same_image(u.output_path("serial-%d.png" % v), path,
                       "pvserver -np 2 (BlockPieces 1,0,1), client pvpython, view %d" % v)
    code = u.finish("TestScanlineVolumeParallel")
    Disconnect()
else:
    code = u.finish("TestScanlineVolumeParallel")
# The server leaves when its client goes; make sure it does.
try:
    server.wait(timeout=30)
except subprocess.TimeoutExpired:
    server.kill()
    server.wait()
server_log.flush()
text = server_text()
u.log("pvserver log:\n    " + "\n    ".join(text.splitlines()[-20:]))
if "ERR|" in text or "Segmentation" in text:
    u.log("FAIL: errors in the pvserver log")
    code = 1
sys.stdout.flush()
os._exit(code)
