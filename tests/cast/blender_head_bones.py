# Blender imports the exported shot with the lion head's bones: lion_jaw, both eyelids, both ears
# and the brow, each a child of lion_head in the armature, each animated by the file's action.
# Run: blender -b --factory-startup --python-exit-code 1 --python blender_head_bones.py -- SHOT.glb
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses it (numpy 1.24 removed it)
import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
failures = []
if len(armatures) != 1:
    failures.append(f"expected one armature, got {len(armatures)}")
else:
    bones = armatures[0].data.bones
    animated = {fc.data_path.split('"')[1] for a in bpy.data.actions for fc in a.fcurves
                if fc.data_path.startswith("pose.bones[")}
    for name in ["lion_jaw", "lion_eyelid_l", "lion_eyelid_r", "lion_ear_l", "lion_ear_r",
                 "lion_brow"]:
        bone = bones.get(name)
        if bone is None:
            failures.append(f"no bone {name}")
            continue
        parent = bone.parent.name if bone.parent else None
        print(f"blender-head-bones: {name} (parent {parent}, animated {name in animated})")
        if parent != "lion_head":
            failures.append(f"{name} hangs from {parent}, not lion_head")
        if name not in animated:
            failures.append(f"{name} has no animation")
for f in failures:
    print("blender-head-bones: FAIL:", f)
sys.exit(1 if failures else 0)
