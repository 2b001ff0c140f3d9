"""Times Blender's Ocean modifier, the reference of bench/author_bench.cpp (docs/authoring.md).

Run: blender -b --factory-startup --python scripts/blender_ocean_bench.py -- [GRID] [FRAMES]

GRID (default 1024) is the side of the generated grid in cells: Blender's Ocean grid is
resolution^2 cells a side, so resolution = sqrt(GRID) (1024 -> 32: 1025^2 vertices; 256 -> 16:
257^2 = 66,049 vertices, the count is printed). Each of FRAMES (default 5) frames sets a new
time, so the modifier recomputes its FFT and displacement, and the evaluated mesh is read back
(what a frame costs a Blender scene). Prints one line:
  WATERCAST_OCEAN grid=G vertices=V resolution=R frames=F median_s=M min_s=N
"""
import math
import statistics
import sys
import time

import bpy


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    grid = int(argv[0]) if argv else 1024
    frames = int(argv[1]) if len(argv) > 1 else 5
    resolution = int(round(math.sqrt(grid)))
    if resolution * resolution != grid:
        raise SystemExit(f"grid {grid} is not a square number (the Ocean's grid is resolution^2)")

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.mesh.primitive_plane_add(size=10)
    obj = bpy.context.active_object
    mod = obj.modifiers.new("ocean", "OCEAN")
    mod.geometry_mode = "GENERATE"
    mod.resolution = resolution
    if hasattr(mod, "viewport_resolution"):  # Blender 3.0+: the one a background run evaluates
        mod.viewport_resolution = resolution
    mod.spatial_size = 50
    mod.use_normals = True
    mod.use_foam = True  # the authored frame has foam too
    mod.foam_coverage = 0.1

    times = []
    vertices = 0
    for t in range(frames + 1):  # frame 0 builds the modifier's data, not timed
        start = time.perf_counter()
        mod.time = 1.0 + 0.04 * t
        depsgraph = bpy.context.evaluated_depsgraph_get()
        depsgraph.update()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        vertices = len(mesh.vertices)
        evaluated.to_mesh_clear()
        if t > 0:
            times.append(time.perf_counter() - start)
    print(
        f"WATERCAST_OCEAN grid={grid} vertices={vertices} resolution={resolution} "
        f"frames={frames} median_s={statistics.median(times):.4f} min_s={min(times):.4f}",
        flush=True,
    )


main()
