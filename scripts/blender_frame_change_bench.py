"""Times Blender's frame change on a watercast Blender export (docs/export.md "Speed": the
target is <= 0.5 s for a 1M-vertex export).

Run after DIR/load.py has built the scene (scripts/blender_frame_change_bench does both):
  blender -b --factory-startup --python DIR/load.py --python scripts/blender_frame_change_bench.py -- [CHANGES]

With motion blur off, then on: CHANGES (default 8) changes alternating between the export's
first and last frame (scene.frame_set: each water surface's Mesh Cache modifier reads the
frame's positions from its point cache, water.pc2 or water.NAME.pc2; load.py loads the
velocity attribute only as a render starts, so motion blur should make no difference), each
followed by reading one vertex of every surface's evaluated mesh so the change has really
happened. Checks that every surface's evaluated vertices are its frame file's (blender.json
`surfaces`) and that no mesh has a velocity attribute.
Prints one line per case (V, T: over every surface; S: the number of surfaces):
  WATERCAST_FRAME_CHANGE blur=on|off surfaces=S vertices=V triangles=T changes=C median_s=M min_s=N max_s=X cpu_median_s=P checked=B
(wall seconds; P: the process's CPU seconds, all threads, per change)
"""
import json
import os
import statistics
import sys
import time

import bpy
import numpy as np


def measure(scene, water, changes, blur):
    """water: (object, positions file pattern) per surface."""
    scene.render.use_motion_blur = blur
    first, last = scene.frame_start, scene.frame_end
    scene.frame_set(first)
    times, cpu = [], []
    for k in range(changes):
        f = last if k % 2 == 0 else first
        t0, c0 = time.perf_counter(), time.process_time()
        scene.frame_set(f)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        for obj, _ in water:
            ev = obj.evaluated_get(depsgraph).data
            _ = ev.vertices[len(ev.vertices) - 1].co[2]
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    # The evaluated vertices are the last changed-to frame's.
    for obj, pattern in water:
        ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
        n = len(ev.vertices)
        co = np.empty(3 * n, dtype=np.float32)
        ev.vertices.foreach_get("co", co)
        path = os.path.join(os.path.dirname(obj.modifiers["WaterCache"].filepath),
                            pattern.replace("####", "%04d" % scene.frame_current))
        ref = np.fromfile(path, dtype="<f4", count=3 * n)
        err = float(np.abs(co - ref).max()) if ref.size == co.size else float("inf")
        if err > 0:
            raise SystemExit("frame %d: %s's vertices differ from %s by %g" % (scene.frame_current, obj.name, path, err))
        # load.py loads the velocity attribute only for renders: a frame change leaves none.
        if "velocity" in ev.attributes:
            raise SystemExit("%s: a velocity attribute after a frame change (motion blur %s)" % (obj.name, blur))
    print("WATERCAST_FRAME_CHANGE blur=%s surfaces=%d vertices=%d triangles=%d changes=%d median_s=%.4f min_s=%.4f "
          "max_s=%.4f cpu_median_s=%.4f checked=True" % (
              "on" if blur else "off", len(water), sum(len(o.data.vertices) for o, _ in water),
              sum(len(o.data.polygons) for o, _ in water), changes, statistics.median(times), min(times),
              max(times), statistics.median(cpu)), flush=True)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    changes = int(argv[0]) if argv else 8
    scene = bpy.context.scene
    # Every water surface load.py built (blender.json beside the point caches).
    any_cache = next(o for o in bpy.data.objects if "WaterCache" in o.modifiers).modifiers["WaterCache"].filepath
    with open(os.path.join(os.path.dirname(any_cache), "blender.json")) as f:
        surfaces = json.load(f)["surfaces"]
    water = [(bpy.data.objects[s["object"]], s["positions"]) for s in surfaces]
    measure(scene, water, changes, False)
    measure(scene, water, changes, True)


main()
