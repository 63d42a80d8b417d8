#!/usr/bin/env python3
"""Writes the mini-engine's bundled default scene, a courtyard built to exercise ambient occlusion.

    python3 make_courtyard.py OUTDIR    ->  OUTDIR/courtyard.gltf + OUTDIR/courtyard.bin

glTF 2.0, metres, +Y up, the open side of the courtyard towards -Z. Standard library only, and
byte-for-byte deterministic: every number in the JSON is rounded to 6 decimals, keys are sorted,
the buffer is little-endian float32 / uint16 / uint32, and nothing depends on the clock or the
machine. The committed courtyard.gltf/.bin beside this script are its output; CTest
(Scenes.CourtyardIsTheGeneratorsOutput) regenerates them and compares byte for byte.
"""

import argparse
import json
import math
import os
import struct

GLTF_NAME = "courtyard.gltf"
BIN_NAME = "courtyard.bin"

FLOAT = 5126
UINT16 = 5123
UINT32 = 5125
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963

YFOV = 1.0472  # 60 degrees
ZNEAR = 0.1
ZFAR = 200.0


def q6(x):
    """A float rounded to 6 decimals, never -0.0: what both the JSON and the buffer hold."""
    r = round(float(x), 6)
    return 0.0 if r == 0.0 else r


# ------------------------------------------------------------------------------------------------
# Small vector helpers.

def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mul(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    n = math.sqrt(dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n)


def quat_axis_angle(axis, degrees):
    axis = normalize(axis)
    h = math.radians(degrees) / 2.0
    s = math.sin(h)
    return (axis[0] * s, axis[1] * s, axis[2] * s, math.cos(h))


def quat_from_basis(x, y, z):
    """Unit quaternion (x, y, z, w) of the rotation whose matrix has columns x, y, z."""
    m00, m01, m02 = x[0], y[0], z[0]
    m10, m11, m12 = x[1], y[1], z[1]
    m20, m21, m22 = x[2], y[2], z[2]
    trace = m00 + m11 + m22
    if trace > 0.0:
        s = math.sqrt(trace + 1.0) * 2.0
        q = ((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    elif m00 > m11 and m00 > m22:
        s = math.sqrt(1.0 + m00 - m11 - m22) * 2.0
        q = (0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    elif m11 > m22:
        s = math.sqrt(1.0 + m11 - m00 - m22) * 2.0
        q = ((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    else:
        s = math.sqrt(1.0 + m22 - m00 - m11) * 2.0
        q = ((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    if q[3] < 0.0:
        q = (-q[0], -q[1], -q[2], -q[3])
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


def look_at_rotation(eye, target, up=(0.0, 1.0, 0.0)):
    """Rotation of a glTF camera node at eye looking at target: the camera looks down its local
    -Z with local +Y up, so local +Z points from the target back to the eye."""
    z = normalize(sub(eye, target))
    x = normalize(cross(up, z))
    y = cross(z, x)
    return quat_from_basis(x, y, z)


# ------------------------------------------------------------------------------------------------
# Mesh building. Triangles wind counter-clockwise seen from the side their normal points to.

class MeshData:
    def __init__(self):
        self.positions = []
        self.normals = []
        self.indices = []

    def vertex(self, p, n):
        self.positions.append(tuple(q6(c) for c in p))
        self.normals.append(tuple(q6(c) for c in normalize(n)))
        return len(self.positions) - 1

    def tri(self, a, b, c):
        self.indices.extend((a, b, c))

    def flat_quad(self, p0, p1, p2, p3, n):
        """A planar quad p0 p1 p2 p3 (in order around it) facing n, with its own 4 vertices."""
        if dot(cross(sub(p1, p0), sub(p2, p0)), n) < 0.0:
            p0, p1, p2, p3 = p0, p3, p2, p1
        i = [self.vertex(p, n) for p in (p0, p1, p2, p3)]
        self.tri(i[0], i[1], i[2])
        self.tri(i[0], i[2], i[3])

    def check_winding(self):
        """Every triangle's geometric normal agrees with its vertex normals."""
        indices = self.indices
        if indices is None:
            indices = list(range(len(self.positions)))
        for t in range(0, len(indices), 3):
            a, b, c = (indices[t + k] for k in range(3))
            pa, pb, pc = self.positions[a], self.positions[b], self.positions[c]
            g = cross(sub(pb, pa), sub(pc, pa))
            nsum = add(add(self.normals[a], self.normals[b]), self.normals[c])
            assert dot(g, nsum) > 0.0, "triangle %d winds the wrong way" % (t // 3)


def box(size, center=(0.0, 0.0, 0.0)):
    """An axis-aligned box, flat normals (4 vertices a face)."""
    hx, hy, hz = size[0] / 2.0, size[1] / 2.0, size[2] / 2.0
    cx, cy, cz = center
    m = MeshData()
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u, v = (axis + 1) % 3, (axis + 2) % 3
            h = (hx, hy, hz)
            corners = []
            for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign * h[axis]
                p[u] = su * h[u]
                p[v] = sv * h[v]
                corners.append((p[0] + cx, p[1] + cy, p[2] + cz))
            m.flat_quad(*corners, n=tuple(n))
    return m


def box_from_floor(size):
    """A box standing on y = 0, centred on x and z."""
    return box(size, (0.0, size[1] / 2.0, 0.0))


def cylinder(radius, y0, y1, segments):
    """A vertical cylinder: smooth sides (the seam's vertices doubled), flat caps."""
    m = MeshData()
    ring = []
    for i in range(segments + 1):
        a = 2.0 * math.pi * (i % segments) / segments
        ring.append((math.cos(a), math.sin(a)))
    for i in range(segments):
        (c0, s0), (c1, s1) = ring[i], ring[i + 1]
        # Around +Y counter-clockwise seen from above means x = cos, z = -sin.
        n0, n1 = (c0, 0.0, -s0), (c1, 0.0, -s1)
        a = m.vertex((radius * c0, y0, -radius * s0), n0)
        b = m.vertex((radius * c1, y0, -radius * s1), n1)
        c = m.vertex((radius * c1, y1, -radius * s1), n1)
        d = m.vertex((radius * c0, y1, -radius * s0), n0)
        m.tri(a, b, c)
        m.tri(a, c, d)
    for y, n in ((y1, (0.0, 1.0, 0.0)), (y0, (0.0, -1.0, 0.0))):
        centre = m.vertex((0.0, y, 0.0), n)
        rim = [m.vertex((radius * c, y, -radius * s), n) for c, s in ring[:segments]]
        for i in range(segments):
            a, b = rim[i], rim[(i + 1) % segments]
            if n[1] > 0.0:
                m.tri(centre, a, b)
            else:
                m.tri(centre, b, a)
    return m


def sphere(radius, center, segments, rings):
    """A UV sphere with smooth normals; one vertex ring per latitude, the seam doubled."""
    m = MeshData()
    rows = []
    for r in range(rings + 1):
        phi = math.pi * r / rings  # 0 at the top
        row = []
        for s in range(segments + 1):
            theta = 2.0 * math.pi * (s % segments) / segments
            n = (math.sin(phi) * math.cos(theta), math.cos(phi), -math.sin(phi) * math.sin(theta))
            if r == 0:
                n = (0.0, 1.0, 0.0)
            elif r == rings:
                n = (0.0, -1.0, 0.0)
            row.append(m.vertex(add(center, mul(n, radius)), n))
        rows.append(row)
    for r in range(rings):
        for s in range(segments):
            a, b = rows[r][s], rows[r][s + 1]
            c, d = rows[r + 1][s + 1], rows[r + 1][s]
            if r != rings - 1:  # the bottom row's d and c are both the south pole
                m.tri(a, d, c)
            if r != 0:  # the top row's a and b are both the north pole
                m.tri(a, c, b)
    return m


def arch_ring(inner, outer, depth, segments):
    """A semicircular arch ring in the XY plane (span along X, springing line at y = 0, centre at
    the origin), extruded along Z from -depth/2 to +depth/2. Smooth intrados and extrados, flat
    faces front, back and where it springs from its piers."""
    m = MeshData()
    hz = depth / 2.0
    angles = [math.pi * i / segments for i in range(segments + 1)]  # 0 = +X, pi = -X
    for r, sign in ((outer, 1.0), (inner, -1.0)):  # extrados faces out, intrados in
        for i in range(segments):
            a0, a1 = angles[i], angles[i + 1]
            n0 = (sign * math.cos(a0), sign * math.sin(a0), 0.0)
            n1 = (sign * math.cos(a1), sign * math.sin(a1), 0.0)
            p = [m.vertex((r * math.cos(a), r * math.sin(a), z), n)
                 for a, n, z in ((a0, n0, -hz), (a1, n1, -hz), (a1, n1, hz), (a0, n0, hz))]
            if sign > 0.0:
                m.tri(p[0], p[1], p[2])
                m.tri(p[0], p[2], p[3])
            else:
                m.tri(p[0], p[2], p[1])
                m.tri(p[0], p[3], p[2])
    for z, n in ((hz, (0.0, 0.0, 1.0)), (-hz, (0.0, 0.0, -1.0))):
        for i in range(segments):
            a0, a1 = angles[i], angles[i + 1]
            m.flat_quad((inner * math.cos(a0), inner * math.sin(a0), z),
                        (outer * math.cos(a0), outer * math.sin(a0), z),
                        (outer * math.cos(a1), outer * math.sin(a1), z),
                        (inner * math.cos(a1), inner * math.sin(a1), z), n)
    for x0, x1 in ((inner, outer), (-outer, -inner)):  # the springers, resting on the piers
        m.flat_quad((x0, 0.0, -hz), (x1, 0.0, -hz), (x1, 0.0, hz), (x0, 0.0, hz), (0.0, -1.0, 0.0))
    return m


def ground(half):
    """The courtyard floor: one quad facing +Y, as two triangles with no index buffer."""
    m = MeshData()
    n = (0.0, 1.0, 0.0)
    corners = [(-half, 0.0, -half), (-half, 0.0, half), (half, 0.0, half), (half, 0.0, -half)]
    # (-x,-z) -> (-x,+z) -> (+x,+z) winds counter-clockwise seen from above.
    for k in (0, 1, 2, 0, 2, 3):
        m.vertex(corners[k], n)
    m.indices = None
    return m


# ------------------------------------------------------------------------------------------------
# The glTF document.

class Gltf:
    def __init__(self):
        self.bin = bytearray()
        self.buffer_views = []
        self.accessors = []
        self.meshes = []
        self.mesh_index = {}
        self.materials = []
        self.material_index = {}
        self.nodes = []
        self.cameras = []

    def material(self, name, rgb):
        self.material_index[name] = len(self.materials)
        self.materials.append({"name": name,
                               "pbrMetallicRoughness": {"baseColorFactor": list(rgb) + [1.0]}})

    def _view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.buffer_views.append({"buffer": 0, "byteOffset": len(self.bin),
                                  "byteLength": len(data), "target": target})
        self.bin.extend(data)
        return len(self.buffer_views) - 1

    def _accessor(self, name, view, component, count, type_, minmax=None):
        a = {"name": name, "bufferView": view, "byteOffset": 0, "componentType": component,
             "count": count, "type": type_}
        if minmax:
            a["min"], a["max"] = minmax
        self.accessors.append(a)
        return len(self.accessors) - 1

    def mesh(self, name, data, material, index_type=UINT16):
        """Adds mesh name (one primitive) and returns its index; index_type UINT16 or UINT32."""
        data.check_winding()
        count = len(data.positions)
        pos = b"".join(struct.pack("<3f", *p) for p in data.positions)
        nrm = b"".join(struct.pack("<3f", *n) for n in data.normals)
        # min/max of the float32 values the buffer holds, written back as 6-decimal numbers.
        stored = [struct.unpack("<3f", struct.pack("<3f", *p)) for p in data.positions]
        lo = [min(p[k] for p in stored) for k in range(3)]
        hi = [max(p[k] for p in stored) for k in range(3)]
        attributes = {
            "POSITION": self._accessor(name + ".POSITION", self._view(pos, ARRAY_BUFFER), FLOAT,
                                       count, "VEC3", (lo, hi)),
            "NORMAL": self._accessor(name + ".NORMAL", self._view(nrm, ARRAY_BUFFER), FLOAT,
                                     count, "VEC3"),
        }
        primitive = {"attributes": attributes, "material": self.material_index[material],
                     "mode": 4}
        if data.indices is not None:
            if index_type == UINT16:
                assert count <= 65535
                idx = struct.pack("<%dH" % len(data.indices), *data.indices)
            else:
                idx = struct.pack("<%dI" % len(data.indices), *data.indices)
            primitive["indices"] = self._accessor(name + ".indices",
                                                  self._view(idx, ELEMENT_ARRAY_BUFFER),
                                                  index_type, len(data.indices), "SCALAR")
        self.mesh_index[name] = len(self.meshes)
        self.meshes.append({"name": name, "primitives": [primitive]})
        return self.mesh_index[name]

    def node(self, name, mesh=None, translation=None, rotation=None, scale=None, matrix=None,
             children=(), extras=None, camera=None):
        n = {"name": name}
        if mesh is not None:
            n["mesh"] = self.mesh_index[mesh]
        if camera is not None:
            n["camera"] = camera
        if matrix is not None:
            n["matrix"] = list(matrix)
        if translation is not None:
            n["translation"] = list(translation)
        if rotation is not None:
            n["rotation"] = list(rotation)
        if scale is not None:
            n["scale"] = list(scale)
        if children:
            n["children"] = list(children)
        if extras is not None:
            n["extras"] = extras
        self.nodes.append(n)
        return len(self.nodes) - 1

    def camera_node(self, name, eye, target, projection):
        """A camera and the root node that instances it, at eye looking at target."""
        self.cameras.append(dict(projection, name=name))
        return self.node(name, camera=len(self.cameras) - 1, translation=eye,
                         rotation=look_at_rotation(eye, target))

    def document(self, roots):
        return {
            "asset": {"generator": "Tests/Scenes/Courtyard/make_courtyard.py", "version": "2.0"},
            "scene": 0,
            "scenes": [{"name": "Courtyard", "nodes": roots}],
            "nodes": self.nodes,
            "meshes": self.meshes,
            "materials": self.materials,
            "cameras": self.cameras,
            "accessors": self.accessors,
            "bufferViews": self.buffer_views,
            "buffers": [{"byteLength": len(self.bin), "uri": BIN_NAME}],
        }


def to_json(value, indent=0):
    """Deterministic JSON: sorted keys, numbers rounded to 6 decimals, arrays of numbers on one
    line, everything else one item a line."""
    pad = "  " * indent
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        r = q6(value)
        assert math.isfinite(r)
        return repr(r)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=True)
    if isinstance(value, (list, tuple)):
        if not value:
            return "[]"
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return "[" + ", ".join(to_json(v) for v in value) + "]"
        inner = ",\n".join(pad + "  " + to_json(v, indent + 1) for v in value)
        return "[\n" + inner + "\n" + pad + "]"
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = ",\n".join(pad + "  " + json.dumps(k) + ": " + to_json(value[k], indent + 1)
                           for k in sorted(value))
        return "{\n" + items + "\n" + pad + "}"
    raise TypeError(type(value))


# ------------------------------------------------------------------------------------------------
# The courtyard. Floor x, z in [-12, 12]; walls 4 m tall and 0.5 m thick, inside the floor's
# edge, at the back (+Z), on the left (+X) and on the right (-X), as seen from the open side (-Z)
# looking in, which is how the overview camera looks; there is no roof.

HALF = 12.0
WALL_T = 0.5
WALL_H = 4.0
INNER = HALF - WALL_T  # 11.5: the inner faces of the walls

# The figure: root at its feet, in front of the back wall, facing the open side.
FIGURE_AT = (-2.0, 0.0, 10.75)  # its back (torso half-depth 0.12) is 0.63 m from the wall

CAMERAS = [
    # name, eye, target
    ("overview", (1.0, 3.4, -10.5), (0.0, 1.2, 8.0)),
    ("figure", (-1.1, 1.4, 8.1), (-2.0, 1.0, 10.75)),
    ("colonnade", (8.3, 1.7, -11.0), (10.2, 1.9, 6.0)),
    ("sky", (0.5, 1.7, 6.0), (-1.0, 8.0, -9.0)),
]
INFINITE_CAMERA = ("entrance-infinite", (-4.0, 1.7, -11.0), (1.0, 1.4, 8.0))
ORTHO_CAMERA = ("plan-orthographic", (4.0, 19.0, -14.0), (-5.0, 1.0, 8.5))


def build():
    g = Gltf()
    g.material("stone", (0.62, 0.60, 0.56))
    g.material("plaster", (0.86, 0.83, 0.77))
    g.material("wood", (0.55, 0.38, 0.22))
    g.material("metal", (0.34, 0.35, 0.37))
    g.material("clothing", (0.20, 0.30, 0.55))
    g.material("skin", (0.80, 0.62, 0.50))

    roots = []

    # Ground and walls: the big creases along the foot of every wall, and the corners.
    g.mesh("Ground", ground(HALF), "stone")  # non-indexed
    roots.append(g.node("Ground", mesh="Ground"))
    g.mesh("WallBack", box((2 * HALF, WALL_H, WALL_T)), "plaster")
    g.mesh("WallSide", box((WALL_T, WALL_H, 2 * HALF - WALL_T)), "plaster")
    roots.append(g.node("Wall.Back", mesh="WallBack",
                        translation=(0.0, WALL_H / 2, HALF - WALL_T / 2)))
    roots.append(g.node("Wall.Right", mesh="WallSide",
                        translation=(-HALF + WALL_T / 2, WALL_H / 2, -WALL_T / 2)))
    roots.append(g.node("Wall.Left", mesh="WallSide",
                        translation=(HALF - WALL_T / 2, WALL_H / 2, -WALL_T / 2)))

    # Colonnade along the left wall: round columns 0.3 m from the wall under a beam that reaches
    # the wall, so the gap behind each shaft is a narrow slot lit from one side.
    shaft_r, plinth, abacus, top = 0.22, 0.15, 0.15, 3.6
    g.mesh("ColumnShaft", cylinder(shaft_r, plinth, top - abacus, 32), "stone")
    g.mesh("ColumnBlock", box_from_floor((0.52, plinth, 0.52)), "stone")
    column_x = INNER - 0.3 - shaft_r  # 10.98
    beam_w = INNER - (column_x - 0.26)  # from the front of the blocks to the wall
    g.mesh("ColonnadeBeam", box((beam_w, 0.3, 6.52), (INNER - column_x - beam_w / 2, 0.15, 0.0)),
           "stone")
    groups = []
    for group, centre_z in (("Near", -5.0), ("Far", 3.0)):
        columns = []
        for k, local_z in enumerate((-3.0, -1.0, 1.0, 3.0)):
            label = "Column.%s%d" % (group, k + 1)
            base = g.node(label + ".Plinth", mesh="ColumnBlock")
            cap = g.node(label + ".Abacus", mesh="ColumnBlock",
                         translation=(0.0, top - abacus, 0.0))
            columns.append(g.node(label, mesh="ColumnShaft", translation=(0.0, 0.0, local_z),
                                  children=(base, cap)))
        columns.append(g.node("Colonnade.%s.Beam" % group, mesh="ColonnadeBeam",
                              translation=(0.0, top, 0.0)))
        groups.append(g.node("Colonnade." + group, translation=(0.0, 0.0, centre_z),
                             children=columns))
    roots.append(g.node("Colonnade", translation=(column_x, 0.0, 0.0), children=groups))

    # Arcade: three semicircular arches on four piers, free-standing 3 m in front of the right
    # wall; the undersides of the arches and the inner faces of the piers occlude each other.
    # Built along local X; its root node is the scene's one node with a matrix (a quarter turn
    # about Y, then a translation), so local X runs along world -Z.
    pier_w, pier_h, ring_in, ring_out = 0.6, 2.2, 1.2, 1.5
    g.mesh("Pier", box_from_floor((pier_w, pier_h, pier_w)), "stone")
    g.mesh("ArchRing", arch_ring(ring_in, ring_out, pier_w, 24), "stone", index_type=UINT32)
    g.mesh("ArcadeBeam", box_from_floor((9.6, 0.3, pier_w)), "stone")
    arcade = []
    for k, x in enumerate((-4.5, -1.5, 1.5, 4.5)):
        arcade.append(g.node("Arcade.Pier%d" % (k + 1), mesh="Pier", translation=(x, 0.0, 0.0)))
    for k, x in enumerate((-3.0, 0.0, 3.0)):
        arcade.append(g.node("Arcade.Arch%d" % (k + 1), mesh="ArchRing",
                             translation=(x, pier_h, 0.0)))
    arcade.append(g.node("Arcade.Beam", mesh="ArcadeBeam",
                         translation=(0.0, pier_h + ring_out, 0.0)))
    ax, az = -8.5, -1.5
    # Column-major 4x4: rotation of 90 degrees about +Y maps local X to world -Z.
    roots.append(g.node("Arcade", matrix=(0.0, 0.0, -1.0, 0.0,
                                          0.0, 1.0, 0.0, 0.0,
                                          1.0, 0.0, 0.0, 0.0,
                                          ax, 0.0, az, 1.0), children=arcade))

    # Raised platform in the back-left corner, and a flight of four steps up its front face
    # (five risers with the platform's own): a stack of inside corners.
    plat_x0, plat_z0, plat_h = 4.0, 7.5, 1.0
    g.mesh("Platform", box_from_floor((INNER - plat_x0, plat_h, INNER - plat_z0)), "stone")
    roots.append(g.node("Platform", mesh="Platform",
                        translation=((plat_x0 + INNER) / 2, 0.0, (plat_z0 + INNER) / 2)))
    stair_x0, stair_x1, rise, tread = 5.5, 7.5, 0.2, 0.3
    steps = []
    for i in range(4):
        depth = tread * (4 - i)
        g.mesh("Step%d" % (i + 1), box_from_floor((stair_x1 - stair_x0, rise * (i + 1), depth)),
               "stone")
        steps.append(g.node("Steps.Step%d" % (i + 1), mesh="Step%d" % (i + 1),
                            translation=(0.0, 0.0, -depth / 2)))
    roots.append(g.node("Steps", translation=((stair_x0 + stair_x1) / 2, 0.0, plat_z0),
                        children=steps))

    # Railing along the platform's edges: 3.5 cm square posts and a 5 x 4 cm top rail, thin
    # enough that AO must neither miss them nor smear them.
    post, rail_w, rail_h, rail_top = 0.035, 0.05, 0.04, 1.0
    inset = 0.08
    g.mesh("RailPost", box_from_floor((post, rail_top - rail_h, post)), "metal")
    rail_z = plat_z0 + inset
    rail_x = plat_x0 + inset
    runs = [  # name, start, end (x, z on the platform)
        ("Front.Right", (rail_x, rail_z), (stair_x0 - 0.05, rail_z)),
        ("Front.Left", (stair_x1 + 0.05, rail_z), (INNER - 0.06, rail_z)),
        ("Right", (rail_x, rail_z), (rail_x, INNER - 0.06)),
    ]
    railing = []
    for name, (x0, z0), (x1, z1) in runs:
        length = math.hypot(x1 - x0, z1 - z0)
        n_posts = max(2, int(round(length / 0.45)) + 1)
        parts = []
        # The right run starts at the front-right corner post, which the front run already has.
        for k in range(1 if name == "Right" else 0, n_posts):
            t = k / (n_posts - 1)
            parts.append(g.node("Railing.%s.Post%d" % (name, k + 1), mesh="RailPost",
                                translation=(x0 + (x1 - x0) * t - (x0 + x1) / 2, 0.0,
                                             z0 + (z1 - z0) * t - (z0 + z1) / 2)))
        along_x = abs(x1 - x0) > abs(z1 - z0)
        size = (length + post, rail_h, rail_w) if along_x else (rail_w, rail_h, length + post)
        g.mesh("Rail." + name, box_from_floor(size), "metal")
        parts.append(g.node("Railing.%s.Rail" % name, mesh="Rail." + name,
                            translation=(0.0, rail_top - rail_h, 0.0)))
        railing.append(g.node("Railing." + name, translation=((x0 + x1) / 2, 0.0, (z0 + z1) / 2),
                              children=parts))
    roots.append(g.node("Railing", translation=(0.0, plat_h, 0.0), children=railing))

    # Crates: pushed into the back-right corner and against each other (contact shadows between
    # boxes and in the three-way corner), one rotated by a quaternion, one scaled non-uniformly.
    g.mesh("Crate", box_from_floor((1.0, 1.0, 1.0)), "wood")
    crates = [
        # Relative to the corner (x = -11.5, z = 11.5): +x along the back wall, -z along the right.
        g.node("Crate.Corner", mesh="Crate", translation=(0.5, 0.0, -0.5)),
        g.node("Crate.Small", mesh="Crate", translation=(0.4, 0.0, -1.4), scale=(0.8, 0.8, 0.8)),
        g.node("Crate.Stacked", mesh="Crate", translation=(0.45, 1.0, -0.45),
               rotation=quat_axis_angle((0.0, 1.0, 0.0), 25.0), scale=(0.6, 0.6, 0.6)),
        g.node("Crate.Long", mesh="Crate", translation=(1.8, 0.0, -0.35), scale=(1.6, 0.5, 0.7)),
        g.node("Crate.Turned", mesh="Crate", translation=(1.95, 0.0, -1.19),
               rotation=quat_axis_angle((0.0, 1.0, 0.0), -35.0), scale=(0.7, 0.7, 0.7)),
    ]
    roots.append(g.node("Crates", translation=(-INNER, 0.0, INNER), children=crates))
    # One more, in the inside corner between the platform's right face and the back wall.
    roots.append(g.node("Crate.ByPlatform", mesh="Crate",
                        translation=(plat_x0 - 0.45, 0.0, INNER - 0.45), scale=(0.9, 0.9, 0.9)))

    # The figure, 1.8 m, standing 0.63 m in front of the back wall. Its root carries the hbao
    # dynamic extra (its children inherit it): the renderer leaves it out of the second depth
    # layer, so dual-layer HBAO+ does not darken the wall in a halo around it.
    seg = 24
    g.mesh("Leg", cylinder(0.085, 0.0, 0.86, seg), "clothing")
    g.mesh("Torso", box_from_floor((0.42, 0.62, 0.24)), "clothing")
    g.mesh("Arm", cylinder(0.055, -0.64, 0.0, seg), "clothing")
    g.mesh("Neck", cylinder(0.05, 0.0, 0.12, seg), "skin")
    g.mesh("Head", sphere(0.125, (0.0, 0.0, 0.0), 32, 16), "skin", index_type=UINT32)
    figure = [
        g.node("Figure.LegLeft", mesh="Leg", translation=(0.11, 0.0, 0.0)),
        g.node("Figure.LegRight", mesh="Leg", translation=(-0.11, 0.0, 0.0)),
        g.node("Figure.Torso", mesh="Torso", translation=(0.0, 0.84, 0.0)),
        g.node("Figure.ArmLeft", mesh="Arm", translation=(0.27, 1.43, 0.0),
               rotation=quat_axis_angle((0.0, 0.0, 1.0), 8.0)),
        g.node("Figure.ArmRight", mesh="Arm", translation=(-0.27, 1.43, 0.0),
               rotation=quat_axis_angle((0.0, 0.0, 1.0), -8.0)),
        g.node("Figure.Neck", mesh="Neck", translation=(0.0, 1.44, 0.0)),
        g.node("Figure.Head", mesh="Head", translation=(0.0, 1.675, 0.0)),
    ]
    roots.append(g.node("Figure", translation=FIGURE_AT,
                        rotation=quat_axis_angle((0.0, 1.0, 0.0), 180.0),
                        children=figure, extras={"hbao": {"dynamic": True}}))

    # Cameras: four named views, then an infinite perspective one and an orthographic one.
    perspective = {"type": "perspective",
                   "perspective": {"yfov": YFOV, "znear": ZNEAR, "zfar": ZFAR}}
    for name, eye, target in CAMERAS:
        roots.append(g.camera_node(name, eye, target, perspective))
    name, eye, target = INFINITE_CAMERA
    roots.append(g.camera_node(name, eye, target,
                               {"type": "perspective",
                                "perspective": {"yfov": YFOV, "znear": ZNEAR}}))
    name, eye, target = ORTHO_CAMERA
    roots.append(g.camera_node(name, eye, target,
                               {"type": "orthographic",
                                "orthographic": {"xmag": 8.0, "ymag": 4.5, "znear": ZNEAR,
                                                 "zfar": 100.0}}))
    return g, roots


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", help="folder to write %s and %s into" % (GLTF_NAME, BIN_NAME))
    args = parser.parse_args()
    g, roots = build()
    text = to_json(g.document(roots)) + "\n"
    os.makedirs(args.outdir, exist_ok=True)
    with open(os.path.join(args.outdir, BIN_NAME), "wb") as f:
        f.write(bytes(g.bin))
    with open(os.path.join(args.outdir, GLTF_NAME), "wb") as f:
        f.write(text.encode("ascii"))


if __name__ == "__main__":
    main()
