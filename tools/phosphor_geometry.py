"""Phosphor's shapes as world-space triangle meshes, for the Mitsuba comparison.

Phosphor renders every shape as triangles (core/render/shape_builder.cpp): disks as
96-gons and spheres as 64 × 128 latitude-longitude meshes. Mitsuba's analytic
disk and sphere differ from those by about 0.1 % in area, a bias the
comparison is meant to see at 0.5 %, so the same polygons are handed to
Mitsuba. The transforms follow docs/scene-format.md (Transforms): M = T·R·S
per object, and a list [A, B, C] is C·B·A.
"""

import math
from dataclasses import dataclass

import numpy as np

from phosphor_spectra import Untranslatable

DISK_SEGMENTS = 96
SPHERE_RINGS, SPHERE_SEGMENTS = 64, 128


@dataclass
class Mesh:
    positions: np.ndarray  # (n, 3)
    indices: np.ndarray  # (m, 3) int, counter-clockwise seen from the front
    normals: np.ndarray = None  # (n, 3) shading normals, or None (geometric)

    def triangle_areas(self):
        p = self.positions
        a, b, c = p[self.indices[:, 0]], p[self.indices[:, 1]], p[self.indices[:, 2]]
        return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def rotation(axis, angle_deg):
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    t = math.radians(angle_deg)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(t) * k + (1.0 - math.cos(t)) * (k @ k)  # Rodrigues


def parse_transform(value, key):
    """A TRANSFORM value → 4 × 4 object-to-world matrix."""
    if value is None:
        return np.eye(4)
    if isinstance(value, list):
        m = np.eye(4)
        for i, v in enumerate(value):
            m = parse_transform(v, f"{key}[{i}]") @ m
        return m
    if not isinstance(value, dict):
        raise Untranslatable(key, "not a transform")
    unknown = set(value) - {"scale", "rotate", "translate", "matrix"}
    if unknown:
        raise Untranslatable(key, f"unknown transform keys {sorted(unknown)}")
    if "matrix" in value:
        return np.array(value["matrix"], dtype=float).reshape(4, 4)
    s = value.get("scale", 1.0)
    s = np.diag([float(s)] * 3 if isinstance(s, (int, float)) else [float(x) for x in s])
    r = np.eye(3)
    if "rotate" in value:
        r = rotation(value["rotate"]["axis"], float(value["rotate"]["angle"]))
    m = np.eye(4)
    m[:3, :3] = r @ s
    m[:3, 3] = value.get("translate", [0.0, 0.0, 0.0])
    return m


def rectangle(w, h):
    x, y = 0.5 * w, 0.5 * h
    p = np.array([[-x, -y, 0], [x, -y, 0], [x, y, 0], [-x, y, 0]], dtype=float)
    return Mesh(p, np.array([[0, 1, 2], [0, 2, 3]]))


def box(size):
    h = 0.5 * np.asarray(size, dtype=float)
    faces = [((1, 0, 0), (0, 1, 0)), ((-1, 0, 0), (0, 1, 0)), ((0, 1, 0), (0, 0, 1)),
             ((0, -1, 0), (0, 0, 1)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (1, 0, 0))]
    pos, idx = [], []
    for n, s in faces:
        n, s = np.array(n, float), np.array(s, float)
        t = np.cross(n, s)  # (s, t, n) right-handed: corners counter-clockwise from outside
        base = len(pos)
        for i, j in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            pos.append(h * (n + i * s + j * t))
        idx += [[base, base + 1, base + 2], [base, base + 2, base + 3]]
    return Mesh(np.array(pos), np.array(idx))


def disk(r):
    phi = 2.0 * math.pi * np.arange(DISK_SEGMENTS) / DISK_SEGMENTS
    p = np.vstack([[0, 0, 0], np.stack([r * np.cos(phi), r * np.sin(phi), np.zeros_like(phi)], 1)])
    i = np.arange(DISK_SEGMENTS)
    return Mesh(p, np.stack([np.zeros_like(i), 1 + i, 1 + (i + 1) % DISK_SEGMENTS], 1))


def sphere(r):
    theta = math.pi * np.arange(SPHERE_RINGS + 1) / SPHERE_RINGS
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    sin_t[[0, -1]], cos_t[[0, -1]] = 0.0, [1.0, -1.0]  # exact poles
    phi = 2.0 * math.pi * np.arange(SPHERE_SEGMENTS + 1) / SPHERE_SEGMENTS
    n = np.stack([np.outer(sin_t, np.cos(phi)), np.outer(sin_t, np.sin(phi)),
                  np.outer(cos_t, np.ones_like(phi))], -1).reshape(-1, 3)
    at = lambda i, j: i * (SPHERE_SEGMENTS + 1) + j
    idx = []
    for i in range(SPHERE_RINGS):
        for j in range(SPHERE_SEGMENTS):
            if i + 1 < SPHERE_RINGS:
                idx.append([at(i, j), at(i + 1, j), at(i + 1, j + 1)])
            if i > 0:
                idx.append([at(i, j), at(i + 1, j + 1), at(i, j + 1)])
    return Mesh(r * n, np.array(idx), n.copy())


def read_obj(path, key):
    """Positions and normals of an OBJ file, its faces triangulated as
    tinyobjloader does for Phosphor: a quad along its shorter diagonal,
    larger (convex) polygons as a fan. Normals are kept only if every
    corner has one (core/render/obj_mesh.cpp)."""
    v, vn, corners = [], [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t or t[0].startswith("#"):
                continue
            if t[0] == "v":
                v.append([float(x) for x in t[1:4]])
            elif t[0] == "vn":
                vn.append([float(x) for x in t[1:4]])
            elif t[0] == "f":
                face = []
                for c in t[1:]:
                    parts = c.split("/")
                    vi = int(parts[0])
                    vi = vi - 1 if vi > 0 else len(v) + vi
                    ni = -1
                    if len(parts) >= 3 and parts[2]:
                        ni = int(parts[2])
                        ni = ni - 1 if ni > 0 else len(vn) + ni
                    face.append((vi, ni))
                corners.append(face)
            elif t[0] in ("l", "p"):
                raise Untranslatable(key, f"{path}: line or point elements are not translated")
    v = np.array(v, dtype=float)
    tris = []
    for face in corners:
        if len(face) == 4:
            d02 = np.sum((v[face[2][0]] - v[face[0][0]]) ** 2)
            d13 = np.sum((v[face[3][0]] - v[face[1][0]]) ** 2)
            tris += ([face[0], face[1], face[2]], [face[0], face[2], face[3]]) if d02 < d13 else \
                    ([face[0], face[1], face[3]], [face[1], face[2], face[3]])
        else:
            tris += [[face[0], face[k], face[k + 1]] for k in range(1, len(face) - 1)]
    # One vertex per corner, as Phosphor unrolls them.
    flat = [c for tri in tris for c in tri]
    positions = v[[c[0] for c in flat]]
    normals = None
    if vn and all(c[1] >= 0 for c in flat):
        normals = np.array(vn, dtype=float)[[c[1] for c in flat]]
        if np.any(np.all(normals == 0.0, axis=1)):
            normals = None
    return Mesh(positions, np.arange(len(flat)).reshape(-1, 3), normals)


def place(mesh, to_world, flip_normals):
    """Object space → world (core/render/shape_builder.cpp placeMesh): a mirroring
    transform or flip_normals reverses the winding (both cancel), normals go
    through the inverse transpose; degenerate triangles are dropped."""
    lin = to_world[:3, :3]
    pos = mesh.positions @ lin.T + to_world[:3, 3]
    normals = None
    if mesh.normals is not None:
        normals = mesh.normals @ np.linalg.inv(lin)
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        normals = np.where(length > 0, normals / np.where(length > 0, length, 1), normals)
        if flip_normals:
            normals = -normals
    idx = mesh.indices.copy()
    if (np.linalg.det(lin) < 0) != bool(flip_normals):
        idx = idx[:, [0, 2, 1]]
    out = Mesh(pos, idx, normals)
    areas = out.triangle_areas()
    out.indices = idx[np.isfinite(areas) & (areas > 0)]
    return out


def build_shape(shape, key, scene_dir):
    kind = shape.get("type")
    if kind == "rectangle":
        m = rectangle(float(shape.get("width", 1.0)), float(shape.get("height", 1.0)))
    elif kind == "box":
        m = box(shape.get("size", [1.0, 1.0, 1.0]))
    elif kind == "disk":
        m = disk(float(shape.get("radius", 1.0)))
    elif kind == "sphere":
        m = sphere(float(shape.get("radius", 1.0)))
    elif kind == "mesh":
        path = scene_dir / shape["file"]
        m = read_obj(path, key)
    else:
        raise Untranslatable(f"{key}.type", f"shape type '{kind}' is not translated")
    return place(m, parse_transform(shape.get("transform"), f"{key}.transform"), shape.get("flip_normals", False))
