"""Run inside Debian's Blender (``blender -b --factory-startup --python THIS -- RUN_DIR OUT.json``):
import a run's exports the way a user does, with the importers' defaults, and write what
Blender sees (world positions at a few frames, frame range, fps, keyframe times) as JSON
for ``tests/test_clients.py`` to compare against the decoded animation.

- ``sequence.glb``: ``bpy.ops.import_scene.gltf``; the morph-target animation's keys;
- ``sequence.usdc``: ``bpy.ops.wm.usd_import`` (a Mesh Sequence Cache) where this Blender has
  it (Debian's 3.4 is built without USD);
- ``sequence.obj`` + ``sequence.pc2``: ``bpy.ops.wm.obj_import`` and a Mesh Cache modifier
  (format PC2) with its defaults.

Debian's Blender 3.4 glTF importer uses ``numpy.bool``, which Debian's NumPy 1.24 no longer
has: it is restored below (``np.bool = bool``) before the importer runs.
"""

import json
import sys

import numpy as np

np.bool = bool  # Debian's Blender 3.4 glTF importer + NumPy 1.24 (see the docstring)

import bpy  # noqa: E402

run_dir, out_json = sys.argv[sys.argv.index("--") + 1:][:2]
FRAMES = json.loads(sys.argv[sys.argv.index("--") + 3]) if len(sys.argv) > sys.argv.index("--") + 3 else [0, 1, 2]


def reset() -> None:
    bpy.ops.wm.read_factory_settings(use_empty=True)


def mesh_object():
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        raise SystemExit(f"expected one mesh object, found {len(meshes)}")
    return meshes[0]


def world(obj, frame: float) -> list:
    scene = bpy.context.scene
    scene.frame_set(int(np.floor(frame)), subframe=float(frame - np.floor(frame)))
    dg = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(dg)
    me = ev.to_mesh()
    co = np.empty(len(me.vertices) * 3)
    me.vertices.foreach_get("co", co)
    M = np.array(ev.matrix_world)
    co = co.reshape(-1, 3) @ M[:3, :3].T + M[:3, 3]
    ev.to_mesh_clear()
    return co.tolist()


def scene_info() -> dict:
    s = bpy.context.scene
    return {"frame_start": s.frame_start, "frame_end": s.frame_end, "fps": s.render.fps / s.render.fps_base}


report = {}

# glTF: keyframes of the shape-key action give the frames' times
reset()
bpy.ops.import_scene.gltf(filepath=f"{run_dir}/sequence.glb")
o = mesh_object()
keys = o.data.shape_keys
act = keys.animation_data.action if keys and keys.animation_data else None
times = sorted({k.co[0] for fc in act.fcurves for k in fc.keyframe_points}) if act else []
report["glb"] = {**scene_info(), "key_frames": times, "shape_keys": len(keys.key_blocks) if keys else 0,
                 "positions": {str(n): world(o, times[n]) for n in FRAMES if n < len(times)}}

# USD: time code n is scene frame n (Debian's Blender 3.4 is built without USD: reported, and
# the test reads the file with usd-core instead)
reset()
if hasattr(bpy.ops.wm, "usd_import") and "usd_import" in dir(bpy.ops.wm):
    try:
        bpy.ops.wm.usd_import(filepath=f"{run_dir}/sequence.usdc")
        o = mesh_object()
        report["usd"] = {**scene_info(), "positions": {str(n): world(o, n) for n in FRAMES}}
    except AttributeError as e:
        report["usd"] = {"unavailable": str(e)}
else:
    report["usd"] = {"unavailable": "this Blender has no USD importer"}

# OBJ + Point Cache 2 through the Mesh Cache modifier, defaults
reset()
bpy.ops.wm.obj_import(filepath=f"{run_dir}/sequence.obj")
o = mesh_object()
m = o.modifiers.new("pano4d", "MESH_CACHE")
m.cache_format = "PC2"
m.filepath = f"{run_dir}/sequence.pc2"
report["pc2"] = {**scene_info(), "frame_start": m.frame_start, "positions": {str(n): world(o, n) for n in FRAMES}}

with open(out_json, "w") as fh:
    json.dump(report, fh)
print("blender_check: wrote", out_json)
