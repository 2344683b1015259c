"""Renders a scene stage that `coif export --scene` wrote (z up, metres) with
Blender Cycles at matched settings, for bench/realism.bench.ts.

Usage: python cycles_render.py SCENE.usda LOOK.json OUTDIR SPP[,SPP...] [--mask]
LOOK.json holds what the stage leaves to the renderer: width, height, the
background (a display colour, as ours takes it), and the constant look
(cuticleTilt in degrees, ior, melanin, tipMelanin, redness, melaninVariation).

Per SPP it writes OUTDIR/cycles-SPP.npy (linear light, rows from the top, RGB:
the render over the background as ours composites, in linear light) and prints
one JSON line {"spp", "ms"}; with --mask it also writes OUTDIR/hair-mask.npy,
the hair's coverage in front of the head and the backdrop (0..1).

The hair is the Principled Hair BSDF (Chiang): melanin where the look gives
one, else Direct Coloring of the stage's displayColor (root to tip), with each
curve's roughness and radial roughness from its primvars (their per-strand
variation is baked there); no coat, as ours has none. The head is diffuse with
our head shader's albedo; a uniform world of 0.12 gives its ambient (rays that
leave the scene see it; the camera sees the backdrop, added after in Python,
as the film is transparent).
"""
import json
import math
import os
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from display import undisplay  # noqa: E402

HEAD_ALBEDO = (0.62, 0.5, 0.42)
AMBIENT = 0.12


def fail(message):
    sys.exit(f"cycles_render.py: {message}")


def hair_material(look, attributes):
    mat = bpy.data.materials.new("CoifHair")
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    bsdf = nodes.new("ShaderNodeBsdfHairPrincipled")
    bsdf.model = "CHIANG"
    out = nodes.new("ShaderNodeOutputMaterial")
    links.new(bsdf.outputs[0], out.inputs["Surface"])

    def attribute(name, socket, output="Fac"):
        node = nodes.new("ShaderNodeAttribute")
        node.attribute_name = name
        links.new(node.outputs[output], bsdf.inputs[socket])

    if "melanin" in attributes or look.get("melanin") is not None:
        bsdf.parametrization = "MELANIN"
        if "melanin" in attributes:
            attribute("melanin", "Melanin")
        else:
            bsdf.inputs["Melanin"].default_value = look["melanin"]
        bsdf.inputs["Melanin Redness"].default_value = look["redness"]
        bsdf.inputs["Random Color"].default_value = 0.0 if "melanin" in attributes else look["melaninVariation"]
    else:
        bsdf.parametrization = "COLOR"
        if "displayColor" not in attributes:
            fail("the hair has no displayColor attribute to colour it with")
        attribute("displayColor", "Color", "Color")
    for name, socket in (("roughness", "Roughness"), ("radialRoughness", "Radial Roughness")):
        if name in attributes:
            attribute(name, socket)
        else:
            bsdf.inputs[socket].default_value = look[name]
    bsdf.inputs["Random Roughness"].default_value = 0.0
    bsdf.inputs["Coat"].default_value = 0.0
    bsdf.inputs["IOR"].default_value = look["ior"]
    bsdf.inputs["Offset"].default_value = math.radians(look["cuticleTilt"])
    return mat


def head_material():
    mat = bpy.data.materials.new("CoifHead")
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    mat.node_tree.nodes.remove(bsdf)
    diffuse = mat.node_tree.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*HEAD_ALBEDO, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    mat.node_tree.links.new(diffuse.outputs[0], mat.node_tree.nodes["Material Output"].inputs["Surface"])
    return mat


def assign(obj, mat):
    obj.data.materials.clear()
    obj.data.materials.append(mat)


def lights_without_shadows(scene_path):
    from pxr import Usd
    stage = Usd.Stage.Open(scene_path)
    return {p.GetName() for p in stage.Traverse() if p.GetTypeName() == "DistantLight" and p.GetAttribute("inputs:shadow:enable").Get() is False}


def setup(scene_path, look):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    # Blender's importer makes a distant light of intensity I a sun of strength 4 I: a quarter gives the stage's.
    if "FINISHED" not in bpy.ops.wm.usd_import(filepath=scene_path, light_intensity_scale=0.25):
        fail(f"{scene_path}: Blender's USD importer failed")
    scene = bpy.context.scene
    objects = list(scene.objects)
    cameras = [o for o in objects if o.type == "CAMERA"]
    hairs = [o for o in objects if o.type == "CURVES"]
    heads = [o for o in objects if o.type == "MESH"]
    if len(cameras) != 1 or not hairs or not heads:
        fail(f"{scene_path}: expected one camera, the hair and the head (got {len(cameras)} cameras, {len(hairs)} curves, {len(heads)} meshes)")
    # The importer casts shadows from every light; the stage says which do not (the fill), as ours draws it.
    unshadowed = lights_without_shadows(scene_path)
    lights = [o for o in objects if o.type == "LIGHT" and o.name in unshadowed]
    if len(lights) != len(unshadowed):
        fail(f"{scene_path}: lights {sorted(unshadowed)} cast no shadows in the stage, but Blender imported {sorted(o.name for o in objects if o.type == 'LIGHT')}")
    for light in lights:
        light.data.use_shadow = False
    # The importer sets neither the scene's camera nor the image size.
    scene.camera = cameras[0]
    scene.render.resolution_x, scene.render.resolution_y = look["width"], look["height"]
    scene.render.resolution_percentage = 100
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.use_adaptive_sampling = False
    scene.render.film_transparent = True
    scene.view_settings.view_transform = "Standard"
    depsgraph = bpy.context.evaluated_depsgraph_get()
    for hair in hairs:
        attributes = {a.name for a in hair.evaluated_get(depsgraph).data.attributes}
        assign(hair, hair_material(look, attributes))
    head = head_material()
    for mesh in heads:
        assign(mesh, head)
    world = bpy.data.worlds.new("CoifAmbient")
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    background.inputs["Strength"].default_value = AMBIENT
    scene.world = world
    return scene, heads


def render(scene, path):
    """Renders to an EXR at `path` and returns (RGBA linear, rows from the top, seconds of rendering)."""
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = path
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    seconds = time.perf_counter() - t0
    img = bpy.data.images.load(path)
    w, h = img.size
    pixels = np.empty(w * h * 4, dtype=np.float32)
    img.pixels.foreach_get(pixels)
    bpy.data.images.remove(img)
    os.remove(path)
    return pixels.reshape(h, w, 4)[::-1], seconds


def main():
    if len(sys.argv) < 5:
        fail("usage: cycles_render.py SCENE.usda LOOK.json OUTDIR SPP[,SPP...] [--mask]")
    scene_path, look_path, out_dir, spps = sys.argv[1:5]
    look = json.load(open(look_path))
    scene, heads = setup(scene_path, look)
    backdrop = np.array([undisplay(c) for c in look["background"]], dtype=np.float32)
    for spp in (int(s) for s in spps.split(",")):
        scene.cycles.samples = spp
        scene.cycles.use_denoising = True
        scene.cycles.denoiser = "OPENIMAGEDENOISE"
        rgba, seconds = render(scene, os.path.join(out_dir, f"cycles-{spp}.exr"))
        # Premultiplied light over the backdrop, as ours blends coverage over its clear colour.
        rgb = rgba[..., :3] + (1.0 - rgba[..., 3:4]) * backdrop
        np.save(os.path.join(out_dir, f"cycles-{spp}.npy"), rgb)
        print(json.dumps({"spp": spp, "ms": round(seconds * 1000)}), flush=True)
    if "--mask" in sys.argv[5:]:
        # The hair's coverage: the head held out, nothing lit, a few samples of alpha.
        for mesh in heads:
            mesh.is_holdout = True
        scene.cycles.samples = 16
        scene.cycles.use_denoising = False
        scene.cycles.max_bounces = 0
        rgba, _ = render(scene, os.path.join(out_dir, "hair-mask.exr"))
        np.save(os.path.join(out_dir, "hair-mask.npy"), rgba[..., 3])


main()
