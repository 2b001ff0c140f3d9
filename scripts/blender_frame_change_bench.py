"""Times Blender's frame change on a watercast Blender export (docs/export.md "Speed": the
target is <= 0.5 s for a 1M-vertex export).

Run after DIR/load.py has built the scene (scripts/blender_frame_change_bench does both):
  blender -b --factory-startup --python DIR/load.py --python scripts/blender_frame_change_bench.py -- [CHANGES]

Each of CHANGES (default 8) changes alternates between the export's first and last frame
(scene.frame_set, which runs load.py's frame_change_pre handler: np.fromfile of the frame's
positions and velocities, foreach_set into the mesh, mesh.update()), then reads one vertex
back from the evaluated mesh so the change has really happened. Checks that the vertices are
the frame's file's. Prints one line:
  WATERCAST_FRAME_CHANGE vertices=V triangles=T changes=C median_s=M min_s=N max_s=X cpu_median_s=P checked=B
(wall seconds; P: the process's CPU seconds, all threads, per change)
"""
import statistics
import sys
import time

import bpy
import numpy as np


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    changes = int(argv[0]) if argv else 8
    scene = bpy.context.scene
    water = bpy.data.objects["Water"]
    mesh = water.data
    n = len(mesh.vertices)
    first, last = scene.frame_start, scene.frame_end
    times, cpu = [], []
    for k in range(changes):
        f = last if k % 2 == 0 else first
        t0, c0 = time.perf_counter(), time.process_time()
        scene.frame_set(f)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        _ = water.evaluated_get(depsgraph).data.vertices[n - 1].co[2]
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    # The vertices are the last changed-to frame's.
    co = np.empty(3 * n, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    path = None
    for fp in bpy.app.handlers.frame_change_pre:
        frame_file = getattr(fp, "__globals__", {}).get("frame_file")
        if frame_file is not None:
            path = frame_file(scene.frame_current)
    if path is not None:
        ref = np.fromfile(path, dtype="<f4", count=3 * n)
        err = float(np.abs(co - ref).max())
        if err > 0:
            raise SystemExit("frame %d: vertices differ from %s by %g" % (scene.frame_current, path, err))
    print("WATERCAST_FRAME_CHANGE vertices=%d triangles=%d changes=%d median_s=%.4f min_s=%.4f max_s=%.4f "
          "cpu_median_s=%.4f checked=%s" % (n, len(mesh.polygons), changes, statistics.median(times), min(times),
                                             max(times), statistics.median(cpu), path is not None), flush=True)


main()
