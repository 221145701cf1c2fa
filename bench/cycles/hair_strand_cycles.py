"""One hair strand in Cycles' Principled Hair BSDF (Chiang et al. 2016), the scene of
bench/cycles/hair_strand.cpp, for bench/cycles/hair_compare.py. Run by Blender:

    blender -b --factory-startup -noaudio --python-exit-code 1 -P hair_strand_cycles.py -- \
        OUT.json SPP SIGMA_R SIGMA_G SIGMA_B BETA_M BETA_N ALPHA_DEG SUN_ELEVATION_DEG

A straight strand of radius 0.25 m along x through the origin, seen from 3 m by a 10 degree
camera (64 x 48), lit by a sun of irradiance 1 at the given elevation above the view direction,
black world. Blender is z-up: our (x, y, z) is Blender's (x, -z, y). Writes the image's linear
Rec.709 pixels (row-major from the top, RGB) as JSON.
"""
import json
import math
import os
import sys
import tempfile

import bpy
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:]
out = argv[0]
spp = int(argv[1])
sigma = [float(v) for v in argv[2:5]]
beta_m, beta_n, alpha_deg, elevation = (float(v) for v in argv[5:9])

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.engine = "CYCLES"
c = scene.cycles
c.device = "CPU"
c.samples = spp
c.use_adaptive_sampling = False
c.use_denoising = False
c.max_bounces = c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = 8
c.transparent_max_bounces = 8
c.sample_clamp_direct = 0
c.sample_clamp_indirect = 0
c.blur_glossy = 0
c.caustics_reflective = True
c.caustics_refractive = True
c.pixel_filter_type = "BLACKMAN_HARRIS"
c.filter_width = 1.5
c.seed = 1
scene.cycles_curves.shape = "THICK"
scene.cycles_curves.subdivisions = 4
scene.render.resolution_x = 64
scene.render.resolution_y = 48
scene.render.resolution_percentage = 100
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"

world = bpy.data.worlds.new("black")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0
scene.world = world

# The strand: a geometry-nodes curve line with a radius and the hair material
mat = bpy.data.materials.new("hair")
mat.use_nodes = True
nt = mat.node_tree
for n in list(nt.nodes):
    nt.nodes.remove(n)
hair = nt.nodes.new("ShaderNodeBsdfHairPrincipled")
hair.parametrization = "ABSORPTION"
hair.inputs["Absorption Coefficient"].default_value = (sigma[0], sigma[1], sigma[2])
hair.inputs["Roughness"].default_value = beta_m
hair.inputs["Radial Roughness"].default_value = beta_n
hair.inputs["Coat"].default_value = 0
hair.inputs["IOR"].default_value = 1.55
hair.inputs["Offset"].default_value = math.radians(alpha_deg)
hair.inputs["Random Roughness"].default_value = 0
hair.inputs["Random Color"].default_value = 0
output = nt.nodes.new("ShaderNodeOutputMaterial")
nt.links.new(hair.outputs[0], output.inputs["Surface"])

mesh = bpy.data.hair_curves.new("holder")  # a Curves object: Cycles renders its curves as hair
holder = bpy.data.objects.new("strand", mesh)
scene.collection.objects.link(holder)
modifier = holder.modifiers.new("strand", "NODES")
group = bpy.data.node_groups.new("strand", "GeometryNodeTree")
group.outputs.new("NodeSocketGeometry", "Geometry")
nodes = group.nodes
out_node = nodes.new("NodeGroupOutput")
line = nodes.new("GeometryNodeCurvePrimitiveLine")
line.inputs["Start"].default_value = (-3, 0, 0)
line.inputs["End"].default_value = (3, 0, 0)
radius = nodes.new("GeometryNodeSetCurveRadius")
radius.inputs["Radius"].default_value = 0.25
set_mat = nodes.new("GeometryNodeSetMaterial")
set_mat.inputs["Material"].default_value = mat
group.links.new(line.outputs["Curve"], radius.inputs["Curve"])
group.links.new(radius.outputs["Curve"], set_mat.inputs["Geometry"])
group.links.new(set_mat.outputs["Geometry"], out_node.inputs["Geometry"])
modifier.node_group = group

# Camera 3 m in front (ours +z = Blender -y), looking at the strand, 10 degrees vertically
cam_data = bpy.data.cameras.new("cam")
cam_data.sensor_fit = "VERTICAL"
cam_data.lens_unit = "FOV"
cam_data.angle_y = math.radians(10)
cam = bpy.data.objects.new("cam", cam_data)
cam.location = (0, -3, 0)
cam.rotation_euler = (math.radians(90), 0, 0)
scene.collection.objects.link(cam)
scene.camera = cam

# The sun `elevation` degrees above the view direction (ours (0, sin e, cos e))
e = math.radians(elevation)
towards = Vector((0, -math.cos(e), math.sin(e)))
sun_data = bpy.data.lights.new("sun", "SUN")
sun_data.energy = 1.0  # W/m^2: the irradiance on a surface facing it
sun_data.angle = math.radians(0.53)
sun = bpy.data.objects.new("sun", sun_data)
sun.rotation_mode = "QUATERNION"
sun.rotation_quaternion = towards.to_track_quat("Z", "Y")  # a sun shines down its -Z
scene.collection.objects.link(sun)

path = os.path.join(tempfile.mkdtemp(), "strand.exr")
scene.render.filepath = path
bpy.ops.render.render(write_still=True)
image = bpy.data.images.load(path)
w, h = image.size
px = list(image.pixels)
rgb = []
for y in range(h - 1, -1, -1):  # Blender's rows start at the bottom
    for x in range(w):
        i = 4 * (y * w + x)
        rgb.extend(px[i:i + 3])
with open(out, "w") as f:
    json.dump({"width": w, "height": h, "rgb": rgb}, f)
