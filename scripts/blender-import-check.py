# Imports an exported shot (liondance animate --glb) into Blender and checks that it comes in
# as we wrote it: animated armatures, skinned meshes, a camera, and, at a keyframe in the middle
# of the shot, every bone where the file puts its joint and every skinned mesh where the file's
# skin puts it. The expected positions are computed here from the .glb itself (its nodes,
# animation samplers, skins and inverse bind matrices, read with numpy), independently of
# Blender's importer. CTest runs it (blender_import_linear, blender_import_cubic):
#
#   blender -b --factory-startup --python-exit-code 1 \
#           --python scripts/blender-import-check.py -- shot.glb [out.png]
#
# With out.png it also renders that frame through the file's camera (Cycles, CPU).
# Prints what it found and exits non-zero when a check fails.
import json
import struct
import sys
import warnings

import numpy

# Blender 3.4's glTF importer still uses numpy.bool, which numpy 1.24 removed.
with warnings.catch_warnings():
    warnings.simplefilter("ignore", FutureWarning)
    if not hasattr(numpy, "bool"):
        numpy.bool = bool

import bpy  # noqa: E402

TOLERANCE_M = 1e-3

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if not args:
    print("usage: blender -b --python blender-import-check.py -- shot.glb [out.png]")
    sys.exit(2)
path = args[0]


# --- The file, read directly -------------------------------------------------------------
def read_glb(p):
    with open(p, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2:
        raise SystemExit(f"blender-import-check: {p}: not a glTF 2.0 binary")
    offset, doc, binary = 12, None, b""
    while offset < length:
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk)
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + size
    return doc, binary


DOC, BIN = read_glb(path)
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
DTYPES = {5120: numpy.int8, 5121: numpy.uint8, 5122: numpy.int16, 5123: numpy.uint16,
          5125: numpy.uint32, 5126: numpy.float32}


def accessor(i):
    a = DOC["accessors"][i]
    view = DOC["bufferViews"][a["bufferView"]]
    n = COMPONENTS[a["type"]]
    dtype = numpy.dtype(DTYPES[a["componentType"]])
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    stride = view.get("byteStride", n * dtype.itemsize)
    rows = [numpy.frombuffer(BIN, dtype, n, start + k * stride) for k in range(a["count"])]
    out = numpy.array(rows, dtype=numpy.float64)
    if a.get("normalized"):
        out /= numpy.iinfo(dtype).max
    return out


def quat_matrix(q):
    x, y, z, w = q / numpy.linalg.norm(q)
    return numpy.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def local_matrices(key):
    """Every node's local matrix at keyframe `key` of the file's first animation."""
    trs = []
    for n in DOC["nodes"]:
        trs.append({"translation": numpy.array(n.get("translation", [0, 0, 0]), float),
                    "rotation": numpy.array(n.get("rotation", [0, 0, 0, 1]), float),
                    "scale": numpy.array(n.get("scale", [1, 1, 1]), float)})
    anim = DOC["animations"][0]
    for ch in anim["channels"]:
        s = anim["samplers"][ch["sampler"]]
        out = accessor(s["output"])
        # CUBICSPLINE keys are (in-tangent, value, out-tangent) triples.
        row = 3 * key + 1 if s.get("interpolation") == "CUBICSPLINE" else key
        trs[ch["target"]["node"]][ch["target"]["path"]] = out[row]
    local = []
    for i, n in enumerate(DOC["nodes"]):
        if "matrix" in n:
            local.append(numpy.array(n["matrix"], float).reshape(4, 4).T)
            continue
        m = numpy.eye(4)
        m[:3, :3] = quat_matrix(trs[i]["rotation"]) * trs[i]["scale"]
        m[:3, 3] = trs[i]["translation"]
        local.append(m)
    return local


def world_matrices(key):
    local = local_matrices(key)
    parent = {c: i for i, n in enumerate(DOC["nodes"]) for c in n.get("children", [])}
    world = {}

    def of(i):
        if i not in world:
            world[i] = local[i] if i not in parent else of(parent[i]) @ local[i]
        return world[i]

    for i in range(len(DOC["nodes"])):
        of(i)
    return world


# glTF is y up, Blender z up: the importer maps (x, y, z) to (x, -z, y).
Y_UP_TO_Z_UP = numpy.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], float)


def skinned_bounds(node_index, world):
    """Bounding box, in Blender's axes, of the node's mesh skinned as the file says."""
    node = DOC["nodes"][node_index]
    skin = DOC["skins"][node["skin"]]
    ibm = accessor(skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    joint_matrix = numpy.array([world[j] @ ibm[k] for k, j in enumerate(skin["joints"])])
    lo, hi = numpy.full(3, numpy.inf), numpy.full(3, -numpy.inf)
    for prim in DOC["meshes"][node["mesh"]]["primitives"]:
        attr = prim["attributes"]
        pos = accessor(attr["POSITION"])
        joints = accessor(attr["JOINTS_0"]).astype(int)
        weights = accessor(attr["WEIGHTS_0"])
        homogeneous = numpy.hstack([pos, numpy.ones((len(pos), 1))])
        skinned = numpy.zeros((len(pos), 3))
        for slot in range(4):
            m = joint_matrix[joints[:, slot]]
            moved = numpy.einsum("vij,vj->vi", m, homogeneous)[:, :3]
            skinned += weights[:, slot:slot + 1] * moved
        skinned = skinned @ Y_UP_TO_Z_UP.T
        lo, hi = numpy.minimum(lo, skinned.min(0)), numpy.maximum(hi, skinned.max(0))
    return lo, hi


# --- What Blender made of it -------------------------------------------------------------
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
if len(skinned) != sum(1 for n in DOC["nodes"] if "skin" in n):
    failures.append(f"expected a skinned mesh per skinned node of the file, got {len(skinned)}")
if len(cameras) != sum(1 for n in DOC["nodes"] if "camera" in n):
    failures.append(f"expected the file's camera, got {len(cameras)} cameras")
if not actions or max(len(a.fcurves) for a in actions) == 0:
    failures.append("no animation")

# The file's keyframe times against Blender's frames (the importer keeps seconds x scene fps).
times = accessor(DOC["animations"][0]["samplers"][0]["input"])[:, 0]
key = len(times) // 2
frame = times[key] * scene.render.fps / scene.render.fps_base
if actions:
    last = max(a.frame_range[1] for a in actions)
    expected_last = times[-1] * scene.render.fps / scene.render.fps_base
    print(f"  shot {times[-1]:.3f} s: last frame {last:.2f} (expected {expected_last:.2f})")
    if abs(last - expected_last) > 0.01:
        failures.append(f"animation ends at frame {last}, the file at {expected_last}")

world = world_matrices(key)
node_index = {n.get("name"): i for i, n in enumerate(DOC["nodes"])}
if armatures and actions and abs(frame - round(frame)) < 1e-3:
    scene.frame_set(0)
    at_start = {(a.name, pb.name): (a.matrix_world @ pb.head).copy()
                for a in armatures for pb in a.pose.bones}
    scene.frame_set(int(round(frame)))
    bpy.context.view_layer.update()

    # Bones: where the file's joints are at this keyframe.
    worst, compared, moved = 0.0, 0, 0.0
    for arm in armatures:
        for pb in arm.pose.bones:
            head = arm.matrix_world @ pb.head
            moved = max(moved, (head - at_start[(arm.name, pb.name)]).length)
            i = node_index.get(pb.name)
            if i is None:
                continue
            want = Y_UP_TO_Z_UP @ world[i][:3, 3]
            worst = max(worst, float(numpy.linalg.norm(numpy.array(head) - want)))
            compared += 1
    print(f"  frame {int(round(frame))} (key {key}): {compared} bones against the file's joints, "
          f"worst {1000 * worst:.3f} mm; largest bone move since frame 0 {moved:.3f} m")
    if compared < 30:
        failures.append(f"only {compared} bones carry the file's joint names")
    if worst > TOLERANCE_M:
        failures.append(f"a bone is {1000 * worst:.1f} mm from its joint")
    if moved < 0.05:
        failures.append("bones do not move")
    pelvis = [Y_UP_TO_Z_UP @ world[i][:3, 3] for name, i in node_index.items()
              if name and name.endswith(".pelvis")]
    print("  pelvis heights: " + ", ".join(f"{p[2]:.3f}" for p in pelvis))

    # Skinned meshes: deformed by Blender's armature modifier where the file's skin puts them.
    depsgraph = bpy.context.evaluated_depsgraph_get()
    skinned_nodes = {n["name"]: i for i, n in enumerate(DOC["nodes"]) if "skin" in n}
    for obj in skinned:
        i = skinned_nodes.get(obj.name)
        if i is None:
            failures.append(f"skinned mesh {obj.name} is not a skinned node of the file")
            continue
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        points = numpy.array([tuple(evaluated.matrix_world @ v.co) for v in mesh.vertices])
        evaluated.to_mesh_clear()
        lo, hi = skinned_bounds(i, world)
        off = max(numpy.abs(points.min(0) - lo).max(), numpy.abs(points.max(0) - hi).max())
        print(f"  {obj.name}: {len(points)} vertices, bounds {numpy.round(points.min(0), 3)} - "
              f"{numpy.round(points.max(0), 3)}, {1000 * off:.3f} mm from the file's skinning")
        if off > TOLERANCE_M:
            failures.append(f"{obj.name} is skinned {1000 * off:.1f} mm from the file's skin")
elif armatures and actions:
    failures.append(f"keyframe {key} falls between Blender's frames ({frame})")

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
