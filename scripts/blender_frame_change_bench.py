"""Times Blender's frame change on a watercast Blender export (docs/export.md "Speed": the
target is <= 0.5 s for a 1M-vertex export).

Run after DIR/load.py has built the scene (scripts/blender_frame_change_bench does both):
  blender -b --factory-startup --python DIR/load.py --python scripts/blender_frame_change_bench.py -- [CHANGES]

With motion blur off, then on: CHANGES (default 8) changes alternating between the export's
first and last frame (scene.frame_set: the Mesh Cache modifier reads the frame's positions
from water.pc2; load.py loads the velocity attribute only as a render starts, so motion
blur should make no difference), each followed by reading one vertex of the evaluated mesh so
the change has really happened. Checks that the evaluated vertices are the frame's file's and
that the mesh has no velocity attribute.
Prints one line per case:
  WATERCAST_FRAME_CHANGE blur=on|off vertices=V triangles=T changes=C median_s=M min_s=N max_s=X cpu_median_s=P checked=B
(wall seconds; P: the process's CPU seconds, all threads, per change)
"""
import os
import statistics
import sys
import time

import bpy
import numpy as np


def measure(scene, water, changes, blur):
    scene.render.use_motion_blur = blur
    n = len(water.data.vertices)
    first, last = scene.frame_start, scene.frame_end
    scene.frame_set(first)
    times, cpu = [], []
    for k in range(changes):
        f = last if k % 2 == 0 else first
        t0, c0 = time.perf_counter(), time.process_time()
        scene.frame_set(f)
        ev = water.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
        _ = ev.vertices[n - 1].co[2]
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    # The evaluated vertices are the last changed-to frame's.
    co = np.empty(3 * n, dtype=np.float32)
    ev.vertices.foreach_get("co", co)
    path = os.path.join(os.path.dirname(water.modifiers["WaterCache"].filepath), "water.%04d.bin" % scene.frame_current)
    ref = np.fromfile(path, dtype="<f4", count=3 * n)
    err = float(np.abs(co - ref).max())
    if err > 0:
        raise SystemExit("frame %d: vertices differ from %s by %g" % (scene.frame_current, path, err))
    # load.py loads the velocity attribute only for renders: a frame change leaves none.
    if "velocity" in ev.attributes:
        raise SystemExit("a velocity attribute after a frame change (motion blur %s)" % blur)
    print("WATERCAST_FRAME_CHANGE blur=%s vertices=%d triangles=%d changes=%d median_s=%.4f min_s=%.4f max_s=%.4f "
          "cpu_median_s=%.4f checked=True" % ("on" if blur else "off", n, len(water.data.polygons), changes,
                                              statistics.median(times), min(times), max(times),
                                              statistics.median(cpu)), flush=True)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    changes = int(argv[0]) if argv else 8
    scene = bpy.context.scene
    water = bpy.data.objects["Water"]
    measure(scene, water, changes, False)
    measure(scene, water, changes, True)


main()
