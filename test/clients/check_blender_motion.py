"""Imports an animated Alembic groom into Blender (PyPI bpy) and reports its motion.

Usage: python check_blender_motion.py FILE FPS
Sets the scene to FPS (Blender reads times in seconds and turns them into
frames at the scene's rate), imports FILE with the scene's frame range set from
it, as Blender's File > Import > Alembic does by default, and prints one JSON
object: the scene's frame range, the cache files, and for each Curves object
its modifiers (a Mesh Sequence Cache for what moves) and its first point,
evaluated through the depsgraph at every frame of the range.
"""
import json
import sys
import bpy

path, fps = sys.argv[1], int(sys.argv[2])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = fps, 1
result = bpy.ops.wm.alembic_import(filepath=path, as_background_job=False, set_frame_range=True)
if "FINISHED" not in result:
    sys.exit(f"{path}: Blender's importer said {result}")
out = {
    "blender": bpy.app.version_string,
    "frameStart": scene.frame_start,
    "frameEnd": scene.frame_end,
    "cacheFiles": [c.name for c in bpy.data.cache_files],
    "objects": {},
}
curves = [o for o in scene.objects if o.type == "CURVES"]
for obj in curves:
    out["objects"][obj.name] = {"modifiers": [[m.type, m.cache_file.name if m.type == "MESH_SEQUENCE_CACHE" and m.cache_file else None] for m in obj.modifiers], "first": {}}
for frame in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    for obj in curves:
        data = obj.evaluated_get(depsgraph).data
        out["objects"][obj.name]["first"][frame] = list(data.points[0].position) if len(data.points) else None
        out["objects"][obj.name]["points"] = len(data.points)
print(json.dumps(out))
