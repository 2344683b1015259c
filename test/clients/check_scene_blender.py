"""Imports a scene stage that `coif export --scene` wrote into Blender (PyPI bpy).

Usage: python check_scene_blender.py FILE
Prints one JSON object of what Blender made of it: the cameras (view
direction and up in Blender's world, lens, sensor, vertical angle), the lights
(type, direction toward each, strength, colour), the Curves objects (counts and
attribute names), the meshes and the scene's resolution. Nothing is rendered.
Lights are imported at a quarter of Blender's strength: its importer makes a
distant light of intensity I a sun of strength 4 I, and a sun of strength I is
the light the stage means (the illuminance of a normalized distant light).
"""
import json
import sys
import bpy
from mathutils import Vector

path = sys.argv[1]
bpy.ops.wm.read_factory_settings(use_empty=True)
result = bpy.ops.wm.usd_import(filepath=path, light_intensity_scale=0.25)
if "FINISHED" not in result:
    sys.exit(f"{path}: Blender's importer said {result}")
depsgraph = bpy.context.evaluated_depsgraph_get()
axis = lambda obj, v: list((obj.matrix_world.to_3x3() @ Vector(v)).normalized())
out = {"blender": bpy.app.version_string, "cameras": [], "lights": [], "curves": [], "meshes": [],
       "resolution": [bpy.context.scene.render.resolution_x, bpy.context.scene.render.resolution_y],
       "sceneCamera": bpy.context.scene.camera and bpy.context.scene.camera.name}
for obj in bpy.context.scene.objects:
    if obj.type == "CAMERA":
        c = obj.data
        out["cameras"].append({"name": obj.name, "view": axis(obj, (0, 0, -1)), "up": axis(obj, (0, 1, 0)), "location": list(obj.matrix_world.translation),
                               "lens": c.lens, "sensor": [c.sensor_width, c.sensor_height], "fit": c.sensor_fit, "angleY": c.angle_y})
    elif obj.type == "LIGHT":
        out["lights"].append({"name": obj.name, "type": obj.data.type, "toward": axis(obj, (0, 0, 1)), "energy": obj.data.energy, "color": list(obj.data.color)})
    elif obj.type == "CURVES":
        curves = obj.evaluated_get(depsgraph).data
        out["curves"].append({"name": obj.name, "curves": len(curves.curves), "points": len(curves.points), "attributes": sorted(a.name for a in curves.attributes)})
    elif obj.type == "MESH":
        out["meshes"].append({"name": obj.name, "vertices": len(obj.data.vertices)})
print(json.dumps(out))
