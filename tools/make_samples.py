#!/usr/bin/env python3
"""Writes the glTF sample scenes in samples/ (run from anywhere; output is deterministic).

spot_and_sun.gltf: a floor, spheres and a box in phong, blinn-phong and toon materials, lit by a spot light
and a directional light (KHR_lights_punctual), with a camera. It is the engine's spot + directional showcase.
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = os.path.join(HERE, "..", "samples")


class Builder:
    def __init__(self):
        self.blob = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "illum tools/make_samples.py"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "materials": [],
                     "nodes": [], "scenes": [{"nodes": []}], "scene": 0}

    def _view(self, data, target):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.gltf["bufferViews"]) - 1

    def _accessor(self, values, kind, component, count, extra=None):
        fmt = {5126: "f", 5125: "I"}[component]
        view = self._view(struct.pack("<%d%s" % (len(values), fmt), *values), 34963 if component == 5125 else 34962)
        acc = {"bufferView": view, "componentType": component, "count": count, "type": kind}
        acc.update(extra or {})
        self.gltf["accessors"].append(acc)
        return len(self.gltf["accessors"]) - 1

    def mesh(self, name, positions, normals, indices, material):
        xs, ys, zs = positions[0::3], positions[1::3], positions[2::3]
        bounds = {"min": [min(xs), min(ys), min(zs)], "max": [max(xs), max(ys), max(zs)]}
        pos = self._accessor(positions, "VEC3", 5126, len(positions) // 3, bounds)
        nor = self._accessor(normals, "VEC3", 5126, len(normals) // 3)
        idx = self._accessor(indices, "SCALAR", 5125, len(indices))
        self.gltf["meshes"].append({"name": name, "primitives": [
            {"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": idx, "material": material}]})
        return len(self.gltf["meshes"]) - 1

    def material(self, name, color, roughness, metallic=0.0, illum=None):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": color + [1.0], "roughnessFactor": roughness,
                                                   "metallicFactor": metallic}}
        if illum:
            m["extras"] = {"illum": illum}
        self.gltf["materials"].append(m)
        return len(self.gltf["materials"]) - 1

    def node(self, **fields):
        self.gltf["nodes"].append(fields)
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def write(self, path):
        self.gltf["buffers"] = [{"byteLength": len(self.blob),
                                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()}]
        with open(path, "w") as f:
            json.dump(self.gltf, f, indent=1)
            f.write("\n")


def sphere(rings, segments):
    p, n, idx = [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            v = [math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi)]
            p += v
            n += v
    for r in range(rings):
        for s in range(segments):
            a, b = r * (segments + 1) + s, (r + 1) * (segments + 1) + s
            idx += [a, a + 1, b, b, a + 1, b + 1]
    return p, n, idx


def plane(half):
    p = [-half, 0, -half, -half, 0, half, half, 0, half, half, 0, -half]
    return p, [0, 1, 0] * 4, [0, 1, 2, 0, 2, 3]


def box(half):
    p, n, idx = [], [], []
    for axis in range(3):
        for sign in (-1, 1):
            normal = [0, 0, 0]
            normal[axis] = sign
            u, v = [(axis + 1) % 3, (axis + 2) % 3] if sign > 0 else [(axis + 2) % 3, (axis + 1) % 3]
            base = len(p) // 3
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                c = [0, 0, 0]
                c[axis], c[u], c[v] = sign * half, a * half, b * half
                p += c
                n += normal
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return p, n, idx


def look_rotation(direction):
    """Quaternion turning local -Z onto `direction` (unit)."""
    dx, dy, dz = direction
    # axis = cross(-Z, d), angle = acos(dot(-Z, d))
    ax, ay, az = dy, -dx, 0.0
    cos = -dz
    s = math.sqrt(max(0.0, (1 - cos) / 2))
    length = math.sqrt(ax * ax + ay * ay + az * az) or 1.0
    return [ax / length * s, ay / length * s, az / length * s, math.sqrt((1 + cos) / 2)]


def normalize(v):
    length = math.sqrt(sum(c * c for c in v))
    return [c / length for c in v]


def spot_and_sun():
    b = Builder()
    floor = b.material("floor", [0.8, 0.8, 0.78], 0.9)
    red = b.material("red phong", [0.8, 0.12, 0.1], 0.25, illum={"model": "phong", "shininess": 48, "ks": [0.5, 0.5, 0.5]})
    blue = b.material("blue blinn-phong", [0.15, 0.3, 0.85], 0.25, illum={"model": "blinn-phong", "shininess": 96, "ks": [0.5, 0.5, 0.5]})
    toon = b.material("green toon", [0.2, 0.75, 0.3], 0.3, illum={"model": "toon", "shininess": 32, "toonBands": 4, "ks": [0.4, 0.4, 0.4]})
    gold = b.material("gold metal", [0.9, 0.7, 0.3], 0.35, metallic=1.0)
    b.node(name="floor", mesh=b.mesh("floor", *plane(6.0), floor))
    s = sphere(32, 64)
    b.node(name="red sphere", mesh=b.mesh("red sphere", *s, red), translation=[-1.6, 0.8, 0], scale=[0.8] * 3)
    b.node(name="blue sphere", mesh=b.mesh("blue sphere", *s, blue), translation=[0.2, 0.8, -0.4], scale=[0.8] * 3)
    b.node(name="toon sphere", mesh=b.mesh("toon sphere", *s, toon), translation=[1.9, 0.6, 0.3], scale=[0.6] * 3)
    b.node(name="box", mesh=b.mesh("box", *box(0.45), gold), translation=[-0.3, 0.45, 1.5],
           rotation=[0, math.sin(0.3), 0, math.cos(0.3)])
    b.gltf["extensionsUsed"] = ["KHR_lights_punctual"]
    b.gltf["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "spot", "type": "spot", "color": [1.0, 0.85, 0.6], "intensity": 24.0,
         "spot": {"innerConeAngle": 0.35, "outerConeAngle": 0.6}, "extras": {"illum": {"castShadows": True}}},
        {"name": "sun", "type": "directional", "color": [0.55, 0.65, 1.0], "intensity": 0.5,
         "extras": {"illum": {"castShadows": True}}},
    ]}}
    spot_pos = [0.5, 5.0, 2.5]
    b.node(name="spot", translation=spot_pos, rotation=look_rotation(normalize([-0.6 - spot_pos[0], -spot_pos[1], -spot_pos[2]])),
           extensions={"KHR_lights_punctual": {"light": 0}})
    b.node(name="sun", rotation=look_rotation(normalize([0.6, -0.8, -0.4])), extensions={"KHR_lights_punctual": {"light": 1}})
    b.gltf["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.75, "znear": 0.1, "zfar": 100.0, "aspectRatio": 1.5}}]
    eye, target = [0.0, 3.2, 6.5], [0.0, 0.5, 0.0]
    b.node(name="camera", camera=0, translation=eye, rotation=look_rotation(normalize([t - e for t, e in zip(target, eye)])))
    b.write(os.path.join(SAMPLES, "spot_and_sun.gltf"))


if __name__ == "__main__":
    spot_and_sun()
