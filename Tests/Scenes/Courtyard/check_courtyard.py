#!/usr/bin/env python3
"""Checks the structure of the courtyard glTF (standard library only); exits non-zero, listing
every problem, when something is wrong.

    python3 check_courtyard.py path/to/courtyard.gltf

What it checks: the buffer file and every bufferView and accessor lie inside each other; every
float is finite; every POSITION has min/max that bound its data; every index is below its
primitive's vertex count; normals are unit length; the node graph (children exist, no node has
two parents, no cycles, the scene's roots exist) is a forest; the cameras are the six the README
lists, in its order; the figure's root carries {"hbao": {"dynamic": true}}; and the file uses the
features the mini-engine's loader must handle (a matrix node, a non-indexed primitive, uint16 and
uint32 indices).
"""

import json
import math
import os
import struct
import sys

COMPONENTS = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2),
              5125: ("I", 4), 5126: ("f", 4)}
TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
YFOV = 1.0472
PERSPECTIVE_CAMERAS = ["overview", "figure", "colonnade", "sky"]


class Checker:
    def __init__(self):
        self.problems = []

    def expect(self, condition, message):
        if not condition:
            self.problems.append(message)
        return condition


def close(a, b, tol=1e-6):
    return isinstance(a, (int, float)) and abs(a - b) <= tol


def read_accessor(doc, data, index, c):
    """The accessor's elements as tuples, or None when it does not fit its view and buffer."""
    a = doc["accessors"][index]
    where = "accessor %d (%s)" % (index, a.get("name", ""))
    if not c.expect(a.get("componentType") in COMPONENTS and a.get("type") in TYPES,
                    where + ": unknown componentType or type"):
        return None
    fmt, size = COMPONENTS[a["componentType"]]
    n = TYPES[a["type"]]
    count = a.get("count", 0)
    if not c.expect(isinstance(count, int) and count >= 1, where + ": count must be >= 1"):
        return None
    if not c.expect("bufferView" in a and 0 <= a["bufferView"] < len(doc["bufferViews"]),
                    where + ": no valid bufferView"):
        return None
    view = doc["bufferViews"][a["bufferView"]]
    buffer_length = doc["buffers"][view["buffer"]]["byteLength"]
    view_offset = view.get("byteOffset", 0)
    offset = a.get("byteOffset", 0)
    element = size * n
    stride = view.get("byteStride", element)
    c.expect(offset % size == 0 and (view_offset + offset) % size == 0,
             where + ": offset not aligned to its component size")
    end = offset + stride * (count - 1) + element
    if not c.expect(end <= view["byteLength"],
                    where + ": ends at byte %d of its view, which has %d"
                    % (end, view["byteLength"])):
        return None
    if not c.expect(view_offset + view["byteLength"] <= buffer_length <= len(data),
                    where + ": its view does not fit the buffer"):
        return None
    out = []
    for k in range(count):
        out.append(struct.unpack_from("<%d%s" % (n, fmt), data, view_offset + offset + k * stride))
    if a["componentType"] == 5126:
        bad = sum(1 for e in out for v in e if not math.isfinite(v))
        c.expect(bad == 0, where + ": %d non-finite floats" % bad)
    return out


def world_forward(doc, node_index, parents):
    """The world-space -Z axis of a node (its rotations composed up to the root)."""
    def rotate(q, v):
        x, y, z, w = q
        # v' = v + 2w (q x v) + 2 q x (q x v)
        t = (2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0]))
        return (v[0] + w * t[0] + y * t[2] - z * t[1],
                v[1] + w * t[1] + z * t[0] - x * t[2],
                v[2] + w * t[2] + x * t[1] - y * t[0])
    v = (0.0, 0.0, -1.0)
    i = node_index
    while i is not None:
        v = rotate(doc["nodes"][i].get("rotation", [0.0, 0.0, 0.0, 1.0]), v)
        i = parents.get(i)
    return v


def check(path):
    c = Checker()
    with open(path, "rb") as f:
        raw = f.read()
    c.expect(raw.endswith(b"\n") and b"\r" not in raw, "the JSON is not plain LF text")
    doc = json.loads(raw.decode("ascii"))
    c.expect(doc.get("asset", {}).get("version") == "2.0", "asset.version is not 2.0")

    # Buffer and views.
    buffers = doc.get("buffers", [])
    if not c.expect(len(buffers) == 1 and buffers[0].get("uri") == "courtyard.bin",
                    "expected one buffer with uri courtyard.bin"):
        return c.problems
    with open(os.path.join(os.path.dirname(os.path.abspath(path)), buffers[0]["uri"]), "rb") as f:
        data = f.read()
    c.expect(buffers[0]["byteLength"] == len(data),
             "buffer byteLength %d, file has %d bytes" % (buffers[0]["byteLength"], len(data)))
    for i, v in enumerate(doc.get("bufferViews", [])):
        c.expect(v.get("buffer") == 0, "bufferView %d: bad buffer" % i)
        c.expect(v.get("byteOffset", 0) + v.get("byteLength", 0) <= buffers[0]["byteLength"],
                 "bufferView %d lies outside the buffer" % i)

    accessors = {i: read_accessor(doc, data, i, c) for i in range(len(doc.get("accessors", [])))}

    # Meshes.
    triangles = 0
    index_types = set()
    non_indexed = 0
    for mi, mesh in enumerate(doc.get("meshes", [])):
        for pi, prim in enumerate(mesh.get("primitives", [])):
            where = "mesh %d (%s) primitive %d" % (mi, mesh.get("name", ""), pi)
            attrs = prim.get("attributes", {})
            if not c.expect("POSITION" in attrs and "NORMAL" in attrs,
                            where + ": needs POSITION and NORMAL"):
                continue
            c.expect(prim.get("mode", 4) == 4, where + ": not triangles")
            c.expect(0 <= prim.get("material", -1) < len(doc.get("materials", [])),
                     where + ": no valid material")
            pa = doc["accessors"][attrs["POSITION"]]
            positions, normals = accessors[attrs["POSITION"]], accessors[attrs["NORMAL"]]
            if positions is None or normals is None:
                continue
            c.expect(pa["componentType"] == 5126 and pa["type"] == "VEC3",
                     where + ": POSITION not float VEC3")
            c.expect(len(positions) == len(normals), where + ": NORMAL count differs")
            if c.expect("min" in pa and "max" in pa, where + ": POSITION has no min/max"):
                for k in range(3):
                    lo = min(p[k] for p in positions)
                    hi = max(p[k] for p in positions)
                    c.expect(abs(lo - pa["min"][k]) <= 1e-5 and abs(hi - pa["max"][k]) <= 1e-5,
                             where + ": POSITION min/max do not bound the data (axis %d)" % k)
            c.expect(all(abs(math.sqrt(sum(x * x for x in n)) - 1.0) < 1e-4 for n in normals),
                     where + ": a normal is not unit length")
            if "indices" in prim:
                ia = doc["accessors"][prim["indices"]]
                index_types.add(ia["componentType"])
                c.expect(ia["componentType"] in (5123, 5125), where + ": indices not uint16/32")
                indices = accessors[prim["indices"]]
                if indices is None:
                    continue
                flat = [e[0] for e in indices]
                c.expect(len(flat) % 3 == 0, where + ": index count not a multiple of 3")
                c.expect(max(flat) < len(positions),
                         where + ": index %d is out of range, the primitive has %d vertices"
                         % (max(flat), len(positions)))
                triangles_here = len(flat) // 3
            else:
                non_indexed += 1
                c.expect(len(positions) % 3 == 0, where + ": vertex count not a multiple of 3")
                triangles_here = len(positions) // 3
            instances = sum(1 for n in doc["nodes"] if n.get("mesh") == mi)
            triangles += triangles_here * instances

    # Nodes: a forest reached from the scene's roots.
    nodes = doc.get("nodes", [])
    parents = {}
    for i, n in enumerate(nodes):
        c.expect(isinstance(n.get("name"), str) and n["name"], "node %d has no name" % i)
        for ch in n.get("children", []):
            if not c.expect(isinstance(ch, int) and 0 <= ch < len(nodes),
                            "node %d: child %r does not exist" % (i, ch)):
                continue
            c.expect(ch not in parents, "node %d has two parents" % ch)
            parents[ch] = i
        if "mesh" in n:
            c.expect(0 <= n["mesh"] < len(doc.get("meshes", [])), "node %d: bad mesh" % i)
        if "matrix" in n:
            c.expect(len(n["matrix"]) == 16 and not any(k in n for k in
                                                       ("translation", "rotation", "scale")),
                     "node %d: matrix together with TRS" % i)
        if "rotation" in n:
            c.expect(abs(math.sqrt(sum(x * x for x in n["rotation"])) - 1.0) < 1e-5,
                     "node %d: rotation is not a unit quaternion" % i)
        for key in ("matrix", "translation", "rotation", "scale"):
            c.expect(all(math.isfinite(x) for x in n.get(key, [])),
                     "node %d: non-finite %s" % (i, key))
    names = [n.get("name") for n in nodes]
    c.expect(len(set(names)) == len(names), "node names are not unique")
    for i in range(len(nodes)):  # walking up from every node must end at a root
        seen, j = set(), i
        while j in parents:
            if not c.expect(j not in seen, "the node graph has a cycle through node %d" % j):
                break
            seen.add(j)
            j = parents[j]
    scene = doc["scenes"][doc.get("scene", 0)]
    roots = scene.get("nodes", [])
    c.expect(all(0 <= r < len(nodes) and r not in parents for r in roots),
             "a scene root does not exist or has a parent")
    reached, stack = set(), list(roots)
    while stack:
        i = stack.pop()
        if i in reached or not 0 <= i < len(nodes):
            continue
        reached.add(i)
        stack.extend(nodes[i].get("children", []))
    c.expect(len(reached) == len(nodes),
             "%d nodes are not in the scene" % (len(nodes) - len(reached)))

    # Cameras: the four named perspective views, one infinite perspective, one orthographic,
    # each instanced by one root node of the same name.
    cams = doc.get("cameras", [])
    c.expect(len(cams) == 6, "expected 6 cameras, found %d" % len(cams))
    for i, cam in enumerate(cams):
        where = "camera %d (%s)" % (i, cam.get("name"))
        users = [j for j, n in enumerate(nodes) if n.get("camera") == i]
        if c.expect(len(users) == 1, where + ": instanced by %d nodes" % len(users)):
            c.expect(nodes[users[0]]["name"] == cam.get("name"),
                     where + ": its node has another name")
        if i < 5:
            p = cam.get("perspective", {})
            c.expect(cam.get("type") == "perspective", where + ": not perspective")
            c.expect(close(p.get("yfov"), YFOV), where + ": yfov is not 1.0472")
            c.expect("aspectRatio" not in p, where + ": has an aspectRatio")
            c.expect(close(p.get("znear"), 0.1), where + ": znear is not 0.1")
            if i < 4:
                c.expect(cam.get("name") == PERSPECTIVE_CAMERAS[i],
                         where + ": expected the name %s" % PERSPECTIVE_CAMERAS[i])
                c.expect(close(p.get("zfar"), 200.0), where + ": zfar is not 200")
            else:
                c.expect("zfar" not in p, where + ": should be infinite (no zfar)")
        elif i == 5:
            o = cam.get("orthographic", {})
            c.expect(cam.get("type") == "orthographic", where + ": not orthographic")
            c.expect(close(o.get("xmag"), 8.0) and close(o.get("ymag"), 4.5),
                     where + ": xmag/ymag are not 8/4.5")
            c.expect(close(o.get("znear"), 0.1) and close(o.get("zfar"), 100.0),
                     where + ": znear/zfar are not 0.1/100")
            if len(users) == 1:
                c.expect(world_forward(doc, users[0], parents)[1] < -0.3,
                         where + ": should look down at an angle")
    sky = [j for j, n in enumerate(nodes) if n.get("name") == "sky" and "camera" in n]
    if sky:
        c.expect(world_forward(doc, sky[0], parents)[1] > 0.2, "the sky camera does not look up")

    # The figure: its root is dynamic, nothing else is.
    dynamic = [n["name"] for n in nodes
               if n.get("extras", {}).get("hbao", {}).get("dynamic") is True]
    c.expect(dynamic == ["Figure"], "expected only the Figure root dynamic, found %r" % dynamic)
    figure = [i for i, n in enumerate(nodes) if n.get("name") == "Figure"]
    if figure:
        c.expect(figure[0] in roots and nodes[figure[0]].get("children"),
                 "the Figure is not a root with children")

    # The features the loader must meet, and the size.
    c.expect(any("matrix" in n for n in nodes), "no node has a matrix")
    c.expect(non_indexed >= 1, "no primitive is non-indexed")
    c.expect({5123, 5125} <= index_types, "uint16 and uint32 indices are not both used")
    c.expect(0 < triangles < 100000, "%d triangles" % triangles)
    c.expect(len(raw) + len(data) < 3 * 1024 * 1024, "the files are over 3 MB")
    print("%s: %d nodes, %d meshes, %d triangles in the scene, %d cameras"
          % (path, len(nodes), len(doc.get("meshes", [])), triangles, len(cams)))
    return c.problems


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: check_courtyard.py courtyard.gltf")
    problems = check(sys.argv[1])
    for p in problems:
        print("FAIL: " + p)
    if problems:
        sys.exit(1)
    print("courtyard.gltf: all checks passed")


if __name__ == "__main__":
    main()
