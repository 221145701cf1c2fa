# Imports an exported shot (liondance animate --glb) into Blender and checks that it comes in
# as animated armatures with skinned meshes. Not run by CI (Blender is a 640 MB install):
#
#   apt-get install blender python3-numpy
#   blender -b --python-exit-code 1 --python scripts/blender-import-check.py -- shot.glb [out.png]
#
# With out.png it also renders the middle frame through the file's camera (Cycles, CPU).
# Prints what it found and exits non-zero when a check fails.
import sys

import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else "shot.glb"
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)

scene = bpy.context.scene
armatures = [o for o in scene.objects if o.type == "ARMATURE"]
meshes = [o for o in scene.objects if o.type == "MESH"]
skinned = [o for o in meshes if any(m.type == "ARMATURE" for m in o.modifiers)]
cameras = [o for o in scene.objects if o.type == "CAMERA"]
actions = list(bpy.data.actions)
bones = sum(len(a.data.bones) for a in armatures)
print(f"blender-import-check: {path}")
print(f"  armatures {len(armatures)}, bones {bones}, meshes {len(meshes)}, "
      f"skinned meshes {len(skinned)}, cameras {len(cameras)}, actions {len(actions)}")
for a in actions:
    print(f"  action {a.name}: {len(a.fcurves)} fcurves, frames {tuple(a.frame_range)}")

failures = []
if not armatures:
    failures.append("no armature")
if len(skinned) < 3:
    failures.append(f"expected 3 skinned meshes (two dancers, costume), got {len(skinned)}")
if not actions or max(len(a.fcurves) for a in actions) == 0:
    failures.append("no animation")


# A bone must move between the first and a later frame: the armature is animated.
def head_positions():
    out = {}
    for arm in armatures:
        for pb in arm.pose.bones:
            out[(arm.name, pb.name)] = (arm.matrix_world @ pb.head).copy()
    return out


if armatures and actions:
    start, end = (int(x) for x in actions[0].frame_range)
    scene.frame_set(start)
    a = head_positions()
    scene.frame_set(start + (end - start) // 2)
    b = head_positions()
    moved = max((a[k] - b[k]).length for k in a)
    print(f"  largest bone move between frames {start} and {start + (end - start) // 2}: "
          f"{moved:.3f} m")
    if moved < 0.05:
        failures.append("bones do not move")
    # Blender is z up like liondance: the head dancer's pelvis is above the ground.
    zs = [v.z for (arm, bone), v in b.items() if bone.endswith("pelvis")]
    print(f"  pelvis heights: {', '.join(f'{z:.2f}' for z in zs)}")
    if zs and min(zs) <= 0:
        failures.append("pelvis below the ground: axis conversion wrong?")

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) > 1 and cameras and actions:
    scene.camera = cameras[0]
    # Cycles on the CPU: Workbench and Eevee need an OpenGL/EGL display a server may not have.
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False  # Debian builds Cycles without OpenImageDenoise
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
    sun.rotation_euler = (0.6, 0.3, 0.8)
    scene.collection.objects.link(sun)
    if scene.world is None:
        scene.world = bpy.data.worlds.new("world")
    scene.world.color = (0.6, 0.65, 0.7)
    scene.render.resolution_x, scene.render.resolution_y = 960, 540
    scene.render.filepath = args[1]
    bpy.ops.render.render(write_still=True)
    print(f"  rendered frame {scene.frame_current} to {args[1]}")

if failures:
    print("blender-import-check: FAILED: " + "; ".join(failures))
    sys.exit(1)
print("blender-import-check: OK")
