"""Renders a glTF scene with Blender's Cycles for a side-by-side comparison with liondance.

    blender -b --factory-startup -noaudio --python-exit-code 1 -P bench/cycles/cycles_render.py \
        -- scene.glb out.exr --spp 64 --width 640 --height 360 --bounces 8 --threads 2 --seed 0

Unbiased settings to match ours: no denoising, no adaptive sampling, no light-tree tricks, no
clamping, no filter glossy, no caustics switches; Blackman-Harris 1.5 px (Cycles' default pixel
filter; Cycles doubles this filter's width, so its window spans 3 px, liondance's default). The EXR is scene-linear in Blender's working space
(linear Rec.709), float, no view transform. Prints one line: `cycles_render_seconds <s>`.
"""
import argparse
import sys
import time

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer uses numpy.bool, gone in numpy 1.24

import bpy  # noqa: E402


def lambert_materials():
    """Principled BSDF -> Diffuse BSDF (Lambert) + Emission: the scene is meant to be diffuse, and
    Principled's Disney diffuse (retro-reflection, a specular layer added on top without energy
    compensation) is not what a glTF metallic-roughness material with specular 0 means."""
    for m in bpy.data.materials:
        if not m.use_nodes:
            continue
        t = m.node_tree
        out = next((n for n in t.nodes if n.type == "OUTPUT_MATERIAL"), None)
        p = next((n for n in t.nodes if n.type == "BSDF_PRINCIPLED"), None)
        if out is None or p is None:
            continue
        diffuse = t.nodes.new("ShaderNodeBsdfDiffuse")
        diffuse.inputs["Roughness"].default_value = 0.0
        base = p.inputs["Base Color"]
        if base.is_linked:
            t.links.new(base.links[0].from_socket, diffuse.inputs["Color"])
        else:
            diffuse.inputs["Color"].default_value = base.default_value
        emission = t.nodes.new("ShaderNodeEmission")
        emission.inputs["Color"].default_value = p.inputs["Emission"].default_value
        emission.inputs["Strength"].default_value = p.inputs["Emission Strength"].default_value
        add = t.nodes.new("ShaderNodeAddShader")
        t.links.new(diffuse.outputs[0], add.inputs[0])
        t.links.new(emission.outputs[0], add.inputs[1])
        t.links.new(add.outputs[0], out.inputs["Surface"])


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--spp", type=int, default=64)
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=360)
    p.add_argument("--bounces", type=int, default=8)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=a.scene)
    scene = bpy.context.scene
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if not cameras:
        raise SystemExit(f"{a.scene}: no camera")
    scene.camera = cameras[0]  # the importer does not set it
    lambert_materials()
    scene.world = bpy.data.worlds.new("black")
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0

    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = a.spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    c.max_bounces = a.bounces
    c.diffuse_bounces = a.bounces
    c.glossy_bounces = a.bounces
    c.transmission_bounces = a.bounces
    c.volume_bounces = 0
    c.transparent_max_bounces = a.bounces
    c.seed = a.seed
    c.pixel_filter_type = "BLACKMAN_HARRIS"
    c.filter_width = 1.5
    c.use_light_tree = False if hasattr(c, "use_light_tree") else None
    if a.threads > 0:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = a.threads
    scene.render.resolution_x = a.width
    scene.render.resolution_y = a.height
    scene.render.resolution_percentage = 100
    scene.render.use_persistent_data = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    s = scene.render.image_settings
    s.file_format = "OPEN_EXR"
    s.color_depth = "32"
    s.color_mode = "RGBA"
    s.exr_codec = "ZIP"
    scene.render.filepath = a.out

    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"cycles_render_seconds {time.perf_counter() - t0:.3f}", flush=True)


main()
