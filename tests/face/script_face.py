#!/usr/bin/env python3
# A face written by a script, not by facegen: the kind of head a new user brings.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# usage: script_face.py OUT.glb [--blender] [--points OUT.tsv]
#
# Default: a head scan as scans come: one skin mesh (a displaced ellipsoid) whose lips are fused
# (2.2 = 2.3: no cut between them), eyes, lips and brows painted on as materials, no eyeballs, no
# lids, no teeth, no tongue, no mouth cavity, and all 84 feature points as empties "fp.G.I" under
# the skin. `toonface face check` must warn about all of that, and `face prepare` must make it
# speak.
#
# --blender: the same head as Blender's glTF exporter writes a face made by the naming convention
# of docs/faces.md: a root empty carrying the objects (translation, rotation and scale, not
# matrices), the skin named "Head", eyeballs "Left_Eye" and "Right_Eye.001" (a Blender duplicate
# suffix) with a material named "Pupil", a camera node, and feature points as empties named
# "fp.G.I" (some "FP_G_I") under their object, positioned relative to it.
#
# --points writes each feature point's face-space position ("3.5<TAB>x<TAB>y<TAB>z"), what
# `toonface face check --points` must read back.
import json
import math
import struct
import sys

A, B, C = 0.085, 0.10, 0.09  # the ellipsoid's half axes (x left, y up, z forward), metres

# Feature points on the face's front, as (x, y) in metres: projected onto the surface below.
# Interior points (head pivot, teeth, tongue) are given with their depth and kept as they are.
SURFACE = {
    "2.1": (0.0, -0.0886), "2.2": (0.0, -0.0458), "2.3": (0.0, -0.0458), "2.4": (0.0214, -0.0418),
    "2.5": (-0.0214, -0.0418), "2.6": (0.0107, -0.0448), "2.7": (-0.0107, -0.0448),
    "2.8": (0.0107, -0.0448), "2.9": (-0.0107, -0.0448), "2.10": (0.0, -0.0597),
    "2.11": (0.0124, -0.0731), "2.12": (-0.0124, -0.0731), "2.13": (0.0621, -0.0509),
    "2.14": (-0.0621, -0.0509),
    "3.1": (0.026, 0.0204), "3.2": (-0.026, 0.0204), "3.3": (0.026, 0.0037),
    "3.4": (-0.026, 0.0037), "3.5": (0.026, 0.012), "3.6": (-0.026, 0.012),
    "3.7": (0.0419, 0.012), "3.8": (-0.0101, 0.012), "3.9": (0.026, -0.0048),
    "3.10": (-0.026, -0.0048), "3.11": (0.0101, 0.012), "3.12": (-0.0419, 0.012),
    "3.13": (0.026, 0.0288), "3.14": (-0.026, 0.0288),
    "4.1": (0.0121, 0.047), "4.2": (-0.0121, 0.047), "4.3": (0.0286, 0.0475),
    "4.4": (-0.0286, 0.0475), "4.5": (0.0382, 0.0429), "4.6": (-0.0382, 0.0429),
    "5.1": (0.0521, -0.0312), "5.2": (-0.0521, -0.0312), "5.3": (0.0454, -0.0136),
    "5.4": (-0.0454, -0.0136),
    "8.1": (0.0, -0.0414), "8.2": (0.0, -0.0513), "8.3": (0.0231, -0.0411),
    "8.4": (-0.0231, -0.0411), "8.5": (0.0107, -0.0411), "8.6": (-0.0107, -0.0411),
    "8.7": (0.0107, -0.0495), "8.8": (-0.0107, -0.0495), "8.9": (-0.0053, -0.0406),
    "8.10": (0.0053, -0.0406),
    "9.1": (0.0105, -0.0209), "9.2": (-0.0105, -0.0209), "9.3": (0.0, -0.018),
    "9.4": (-0.0066, -0.0261), "9.5": (0.0066, -0.0261), "9.6": (-0.0051, 0.0131),
    "9.7": (0.0051, 0.0131), "9.12": (0.0, 0.0), "9.13": (0.0052, -0.0046),
    "9.14": (-0.0052, -0.0046), "9.15": (0.0, -0.0275),
    "11.1": (0.0, 0.0573), "11.2": (-0.0363, 0.0537), "11.3": (0.0363, 0.0537),
}
# Points by angle about the vertical axis (rad from +Z toward +X) and height: sides and back.
AROUND = {
    "10.1": (1.45, 0.022), "10.2": (-1.45, 0.022), "10.3": (1.6, 0.003), "10.4": (-1.6, 0.003),
    "10.5": (1.45, -0.017), "10.6": (-1.45, -0.017), "10.7": (1.35, -0.012),
    "10.8": (-1.35, -0.012), "10.9": (1.35, 0.012), "10.10": (-1.35, 0.012),
    "11.4": (0.0, 0.0927), "11.5": (0.0, 0.0959), "11.6": (math.pi, 0.0189),
}
INSIDE = {
    "7.1": (0.0, -0.0649, -0.0308), "6.1": (0.0, -0.0499, 0.0737), "6.2": (0.0, -0.0488, 0.0487),
    "6.3": (0.0158, -0.0499, 0.0487), "6.4": (-0.0158, -0.0499, 0.0487),
    "9.8": (0.0, -0.0398, 0.0672), "9.9": (0.0, -0.0502, 0.0672), "9.10": (0.0, -0.0439, 0.0692),
    "9.11": (0.0, -0.0461, 0.0692),
}


def gauss(x, y, cx, cy, sx, sy):
    return math.exp(-(((x - cx) / sx) ** 2 + ((y - cy) / sy) ** 2))


def bump(x, y):
    """Outward displacement (metres) of the front at (x, y): nose, lips, brows, cheeks, eyes."""
    d = 0.016 * gauss(x, y, 0, -0.02, 0.009, 0.016)  # nose
    d += 0.006 * gauss(x, y, 0, 0.005, 0.006, 0.02)  # bridge
    d += 0.0045 * gauss(x, y, 0, -0.0425, 0.02, 0.0045)  # upper lip
    d += 0.0045 * gauss(x, y, 0, -0.0495, 0.018, 0.0045)  # lower lip (fused to the upper)
    d += 0.003 * (gauss(x, y, 0.028, 0.037, 0.02, 0.006) + gauss(x, y, -0.028, 0.037, 0.02, 0.006))
    d += 0.003 * (gauss(x, y, 0.045, -0.02, 0.012, 0.012) + gauss(x, y, -0.045, -0.02, 0.012, 0.012))
    d += 0.002 * (gauss(x, y, 0.026, 0.012, 0.011, 0.007) + gauss(x, y, -0.026, 0.012, 0.011, 0.007))
    return d


def surface(theta, phi):
    """The skin point at longitude theta (0 = +Z, toward +X) and latitude phi."""
    bx = A * math.cos(phi) * math.sin(theta)
    by = B * math.sin(phi)
    bz = C * math.cos(phi) * math.cos(theta)
    front = max(0.0, bz / C) ** 2
    r = math.sqrt(bx * bx + by * by + bz * bz)
    s = 1 + front * bump(bx, by) / r
    return (bx * s, by * s, bz * s)


def on_front(x, y):
    """The surface point seen straight ahead at (x, y): solve the base ellipsoid's angles."""
    phi = math.asin(max(-1.0, min(1.0, y / B)))
    xc = A * math.cos(phi)
    theta = math.asin(max(-1.0, min(1.0, x / xc))) if xc > 0 else 0.0
    for _ in range(30):  # the displacement moves the point; walk back to (x, y)
        p = surface(theta, phi)
        phi -= (p[1] - y) / B
        theta -= (p[0] - x) / max(1e-6, A * math.cos(phi))
    return surface(theta, phi)


def feature_points():
    pts = {}
    for k, (x, y) in SURFACE.items():
        pts[k] = on_front(x, y)
    for k, (th, y) in AROUND.items():
        pts[k] = surface(th, math.asin(max(-1.0, min(1.0, y / B))))
    pts.update(INSIDE)
    return pts


def region(x, y, z):
    """The painted material of the skin at a point: 0 skin, 1 lips, 2 white, 3 iris, 4 pupil, 5 brow."""
    if z < 0.03:
        return 0
    for cx in (0.026, -0.026):
        e = ((x - cx) / 0.016) ** 2 + ((y - 0.012) / 0.0085) ** 2
        if e < 1:
            d = math.hypot(x - cx, y - 0.012)
            return 4 if d < 0.0028 else 3 if d < 0.0062 else 2
        b = ((x - cx * 1.1) / 0.017) ** 2 + ((y - 0.046) / 0.0032) ** 2
        if b < 1:
            return 5
    mouth = (x / 0.0235) ** 2
    if mouth < 1:
        top = -0.0405 + 0.0012 * (1 - mouth) - 0.0035 * mouth
        bot = -0.052 + 0.004 * mouth
        if bot < y < top:
            return 1
    return 0


def sphere(c, r, rows, cols):
    pos, tri = [], []
    for i in range(rows + 1):
        phi = -math.pi / 2 + math.pi * i / rows
        for j in range(cols):
            th = 2 * math.pi * j / cols
            pos.append((c[0] + r * math.cos(phi) * math.sin(th), c[1] + r * math.sin(phi),
                        c[2] + r * math.cos(phi) * math.cos(th)))
    for i in range(rows):
        for j in range(cols):
            a, b = i * cols + j, i * cols + (j + 1) % cols
            c2, d = a + cols, b + cols
            tri += [(a, b, d), (a, d, c2)]
    return pos, tri


def head_mesh():
    rows, cols = 150, 220
    pos = []
    for i in range(rows + 1):
        phi = -math.pi / 2 + math.pi * i / rows
        for j in range(cols):
            pos.append(surface(-math.pi + 2 * math.pi * j / cols, phi))
    tris = [[] for _ in range(6)]
    for i in range(rows):
        for j in range(cols):
            a, b = i * cols + j, i * cols + (j + 1) % cols
            c, d = a + cols, b + cols
            for t in ((a, b, d), (a, d, c)):
                m = [sum(pos[v][k] for v in t) / 3 for k in range(3)]
                tris[region(*m)].append(t)
    return pos, tris


class Glb:
    def __init__(self):
        self.bin = bytearray()
        self.g = {"asset": {"version": "2.0", "generator": "toonface tests/face/script_face.py"},
                  "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                  "materials": [], "scenes": [{"nodes": []}], "scene": 0}

    def view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.g["bufferViews"].append({"buffer": 0, "byteOffset": len(self.bin),
                                      "byteLength": len(data), "target": target})
        self.bin += data
        return len(self.g["bufferViews"]) - 1

    def positions(self, pos):
        data = b"".join(struct.pack("<3f", *p) for p in pos)
        v = self.view(data, 34962)
        lo = [min(p[k] for p in pos) for k in range(3)]
        hi = [max(p[k] for p in pos) for k in range(3)]
        self.g["accessors"].append({"bufferView": v, "componentType": 5126, "count": len(pos),
                                    "type": "VEC3", "min": lo, "max": hi})
        return len(self.g["accessors"]) - 1

    def indices(self, tris):
        data = b"".join(struct.pack("<3I", *t) for t in tris)
        v = self.view(data, 34963)
        self.g["accessors"].append({"bufferView": v, "componentType": 5125, "count": 3 * len(tris),
                                    "type": "SCALAR"})
        return len(self.g["accessors"]) - 1

    def material(self, name, rgb):
        self.g["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [rgb[0], rgb[1], rgb[2], 1.0], "metallicFactor": 0.0,
            "roughnessFactor": 0.8}})
        return len(self.g["materials"]) - 1

    def mesh(self, name, pos, tris_by_material):
        p = self.positions(pos)
        prims = [{"attributes": {"POSITION": p}, "indices": self.indices(t), "material": m}
                 for m, t in tris_by_material if t]
        self.g["meshes"].append({"name": name, "primitives": prims})
        return len(self.g["meshes"]) - 1

    def node(self, spec, parent=None):
        self.g["nodes"].append(spec)
        i = len(self.g["nodes"]) - 1
        if parent is None:
            self.g["scenes"][0]["nodes"].append(i)
        else:
            self.g["nodes"][parent].setdefault("children", []).append(i)
        return i

    def write(self, path):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.g["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(self.g).encode()
        js += b" " * ((4 - len(js) % 4) % 4)
        out = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(self.bin))
        out += struct.pack("<II", len(js), 0x4E4F534A) + js
        out += struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin)
        with open(path, "wb") as f:
            f.write(out)


COLOURS = [("skin", (0.93, 0.72, 0.6)), ("lips", (0.75, 0.32, 0.32)),
           ("eye white", (0.95, 0.95, 0.93)), ("iris", (0.25, 0.45, 0.7)),
           ("eye pupil", (0.02, 0.02, 0.03)), ("brows", (0.3, 0.18, 0.1))]


def main(argv):
    if len(argv) < 2:
        sys.stderr.write("usage: script_face.py OUT.glb [--blender] [--points OUT.tsv]\n")
        return 2
    out, blender = argv[1], "--blender" in argv
    points_out = argv[argv.index("--points") + 1] if "--points" in argv else None
    g = Glb()
    mats = [g.material(n, c) for n, c in COLOURS]
    pos, tris = head_mesh()
    pts = feature_points()
    if not blender:
        skin = g.node({"name": "skin", "mesh": g.mesh("skin", pos, list(zip(mats, tris)))})
        for k in sorted(pts):
            g.node({"name": "fp." + k, "translation": list(pts[k])}, skin)
        world = pts
    else:
        # Blender's exporter: a root empty with a rotation (a half turn about Y turned back by the
        # head's own: the world stays the face's frame), a scale of 2 on the root and 0.5 on the
        # head, and a lift of 1.6 m; children relative to their parents.
        root_t = (0.0, 1.6, 0.0)
        root = g.node({"name": "Face Rig", "translation": list(root_t),
                       "rotation": [0.0, 1.0, 0.0, 0.0], "scale": [2.0, 2.0, 2.0]})
        head = g.node({"name": "Head", "mesh": g.mesh("Head", pos, list(zip(mats, tris))),
                       "rotation": [0.0, 1.0, 0.0, 0.0], "scale": [0.5, 0.5, 0.5]}, root)
        g.node({"name": "Camera", "camera": 0, "translation": [0.0, 0.0, 0.6]}, root)
        g.g["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.01}}]
        # Eyeballs: each a sphere modelled at twice its size with the pupil toward -Z, its node
        # turned a half turn about Y and scaled by a half (world = root · head · eye · local).
        white = g.material("Eye_White", (0.95, 0.95, 0.93))
        pupil = g.material("Pupil", (0.02, 0.02, 0.03))
        eyes = {}
        r = 0.0105
        for side, name, x in (("L", "Left_Eye", 0.026), ("R", "Right_Eye.001", -0.026)):
            centre = (x, 0.012, pts["3.5" if side == "L" else "3.6"][2] - r + 0.0015)
            p, t = sphere((0, 0, 0), 2 * r, 16, 24)
            front = [tt for tt in t if max(p[v][2] for v in tt) < -0.92 * 2 * r]
            rest = [tt for tt in t if max(p[v][2] for v in tt) >= -0.92 * 2 * r]
            mesh = g.mesh(name, p, [(white, rest), (pupil, front)])
            eyes[side] = (g.node({"name": name, "mesh": mesh, "translation": list(centre),
                                  "rotation": [0.0, 1.0, 0.0, 0.0], "scale": [0.5, 0.5, 0.5]},
                                 head), centre)
        world = {}
        for k in sorted(pts):
            w = pts[k]
            if k in ("3.5", "3.6"):
                node, centre = eyes["L" if k == "3.5" else "R"]
                w = (centre[0], centre[1], centre[2] + r)
                loc, parent = [0.0, 0.0, -2 * r], node
            else:
                loc, parent = list(w), head  # root · head is the lift alone
            name = ("FP_" + k.replace(".", "_")) if k.startswith("9.") else "fp." + k
            g.node({"name": name, "translation": loc}, parent)
            world[k] = (w[0], w[1] + root_t[1], w[2])
    g.write(out)
    if points_out:
        with open(points_out, "w") as f:
            for k in sorted(world, key=lambda s: tuple(int(p) for p in s.split("."))):
                f.write("%s\t%.6f\t%.6f\t%.6f\n" % (k, *world[k]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
