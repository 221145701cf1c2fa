#!/usr/bin/env python3
"""Writes the Cycles comparison scene as glTF 2.0 binary: a ground, 20 pillars, an emissive quad
as the only light, diffuse materials and a camera. Standard library only (Blender's Python and
the system's both run it); deterministic: the same file every time.

    bench/cycles/make_scene.py out.glb
"""
import json
import math
import struct
import sys


def cylinder(radius, height, x, z, segments=24):
    """A closed cylinder standing on y = 0 (glTF is y-up), flat-shaded caps, smooth sides."""
    pos, nrm, idx = [], [], []
    for i in range(segments + 1):
        a = 2.0 * math.pi * i / segments
        c, s = math.cos(a), math.sin(a)
        for y in (0.0, height):
            pos.append((x + radius * c, y, z + radius * s))
            nrm.append((c, 0.0, s))
    for i in range(segments):
        b = 2 * i
        idx += [b, b + 1, b + 2, b + 1, b + 3, b + 2]
    top = len(pos)
    pos.append((x, height, z))
    nrm.append((0.0, 1.0, 0.0))
    for i in range(segments + 1):
        a = 2.0 * math.pi * i / segments
        pos.append((x + radius * math.cos(a), height, z + radius * math.sin(a)))
        nrm.append((0.0, 1.0, 0.0))
    for i in range(segments):
        idx += [top, top + 2 + i, top + 1 + i]
    return pos, nrm, idx


def quad(cx, y, cz, half_x, half_z, normal_y):
    pos = [(cx - half_x, y, cz - half_z), (cx + half_x, y, cz - half_z),
           (cx + half_x, y, cz + half_z), (cx - half_x, y, cz + half_z)]
    nrm = [(0.0, normal_y, 0.0)] * 4
    idx = [0, 2, 1, 0, 3, 2] if normal_y > 0 else [0, 1, 2, 0, 2, 3]
    return pos, nrm, idx


def main(out):
    meshes = []  # (name, material index, pos, nrm, idx)
    meshes.append(("ground", 0, *quad(0.0, 0.0, 0.0, 10.0, 10.0, 1.0)))
    # 20 pillars on a jittered 5 x 4 grid, heights 0.6-2.5 m (a fixed pattern, no RNG state).
    for i in range(20):
        col, row = i % 5, i // 5
        x = -3.0 + 1.5 * col + 0.25 * math.sin(1.7 * i)
        z = -3.5 + 1.6 * row + 0.25 * math.cos(2.3 * i)
        h = 0.6 + 1.9 * (0.5 + 0.5 * math.sin(0.9 * i + 0.4))
        meshes.append((f"pillar{i:02d}", 1 + i % 2, *cylinder(0.19, h, x, z)))
    # The light: a 2 m x 2 m quad facing down, 5 m up and off to one side.
    meshes.append(("light", 3, *quad(-1.5, 5.0, 1.0, 1.0, 1.0, -1.0)))

    materials = [
        {"name": "ground", "pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.55, 0.5, 1.0],
                                                    "metallicFactor": 0.0, "roughnessFactor": 1.0}},
        {"name": "pillar_red", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.15, 0.1, 1.0],
                                                        "metallicFactor": 0.0, "roughnessFactor": 1.0}},
        {"name": "pillar_wood", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.35, 0.2, 1.0],
                                                         "metallicFactor": 0.0, "roughnessFactor": 1.0}},
        {"name": "light", "pbrMetallicRoughness": {"baseColorFactor": [0.0, 0.0, 0.0, 1.0],
                                                   "metallicFactor": 0.0, "roughnessFactor": 1.0},
         "emissiveFactor": [1.0, 0.9, 0.8],
         "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 12.0}}},
    ]

    # Diffuse only: no dielectric specular layer (Cycles' side uses a Diffuse BSDF to match).
    for m in materials:
        m.setdefault("extensions", {})["KHR_materials_specular"] = {"specularFactor": 0.0}

    blob = bytearray()
    views, accessors, gl_meshes, nodes = [], [], [], []

    def add_view(data, target):
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                      "target": target})
        blob.extend(data)
        return len(views) - 1

    for name, material, pos, nrm, idx in meshes:
        pv = add_view(b"".join(struct.pack("<3f", *p) for p in pos), 34962)
        lo = [min(p[k] for p in pos) for k in range(3)]
        hi = [max(p[k] for p in pos) for k in range(3)]
        accessors.append({"bufferView": pv, "componentType": 5126, "count": len(pos),
                          "type": "VEC3", "min": lo, "max": hi})
        nv = add_view(b"".join(struct.pack("<3f", *n) for n in nrm), 34962)
        accessors.append({"bufferView": nv, "componentType": 5126, "count": len(nrm),
                          "type": "VEC3"})
        iv = add_view(struct.pack(f"<{len(idx)}I", *idx), 34963)
        accessors.append({"bufferView": iv, "componentType": 5125, "count": len(idx),
                          "type": "SCALAR"})
        a = len(accessors)
        gl_meshes.append({"name": name, "primitives": [
            {"attributes": {"POSITION": a - 3, "NORMAL": a - 2}, "indices": a - 1,
             "material": material}]})
        nodes.append({"name": name, "mesh": len(gl_meshes) - 1})

    # Camera 9 m back, 3.5 m up, looking at (0, 0.8, 0): rotation about x by the pitch.
    pitch = -math.atan2(3.5 - 0.8, 9.0)
    nodes.append({"name": "camera", "camera": 0, "translation": [0.0, 3.5, 9.0],
                  "rotation": [math.sin(pitch / 2), 0.0, 0.0, math.cos(pitch / 2)]})
    gltf = {
        "asset": {"version": "2.0", "generator": "liondance bench/cycles/make_scene.py"},
        "extensionsUsed": ["KHR_materials_emissive_strength", "KHR_materials_specular"],
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": gl_meshes,
        "materials": materials,
        "cameras": [{"type": "perspective", "perspective": {
            "yfov": math.radians(40.0), "aspectRatio": 16.0 / 9.0, "znear": 0.05}}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    while len(blob) % 4:
        blob.append(0)
    with open(out, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob)))
        f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        f.write(struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "cycles_scene.glb")
