"""A Phosphor scene (docs/scene-format.md) as a Mitsuba 3 scene dict.

Translated: pinhole camera with the CIE 1931 2° observer; diffuse materials
(one- or two-sided) with table reflectances; mesh, rectangle, box, disk and
sphere shapes with their transforms and flip_normals; area lights (one- or
two-sided) and point lights in any unit. Anything else raises
`Untranslatable` naming the scene key, never a silent approximation.

Conventions (checked by rendering both, see docs/validation-mitsuba.md):
- Mitsuba's max_depth counts the emitter seen by the camera as depth 1, so
  it is Phosphor's max_depth + 1.
- `specfilm` with the CIE tables as bands gives ∫ L x̄ dλ (no K_m): the
  caller multiplies by K_m (and by the camera's exposure) to get Phosphor's
  XYZ layers.
- Mitsuba's diffuse BSDF and area emitter are one-sided. A two-sided area
  light becomes two one-sided copies back to back, the back one moved
  inwards by 10⁻⁵ of the scene's size so the two never coincide.
- The shapes go to Mitsuba as the triangles Phosphor renders (PLY files
  in the work folder); see phosphor_geometry.py.
"""

import json
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from phosphor_geometry import Mesh, build_shape
from phosphor_spectra import (K_M, Catalog, SpectrumResolver, Untranslatable, emission_scale,
                              integrate_product, point_light_factor)


def strip_comments(text):
    """JSON with // and /* */ comments (outside strings) → plain JSON."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            out.append(" ")
            i = n if j < 0 else j + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def irregular(table):
    return {"type": "irregular",
            "wavelengths": ", ".join(repr(float(x)) for x in table.wavelengths),
            "values": ", ".join(repr(float(x)) for x in table.values)}


def write_ply(path, mesh):
    """Binary little-endian PLY: float positions (and normals), int faces."""
    has_n = mesh.normals is not None
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(mesh.positions)}",
              "property float x", "property float y", "property float z"]
    if has_n:
        header += ["property float nx", "property float ny", "property float nz"]
    header += [f"element face {len(mesh.indices)}", "property list uchar int vertex_indices", "end_header"]
    verts = mesh.positions if not has_n else np.hstack([mesh.positions, mesh.normals])
    faces = np.zeros(len(mesh.indices), dtype=[("n", "u1"), ("i", "<i4", 3)])
    faces["n"] = 3
    faces["i"] = mesh.indices
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode())
        f.write(verts.astype("<f4").tobytes())
        f.write(faces.tobytes())


def check_keys(obj, allowed, key):
    for k in obj:
        if k not in allowed:
            raise Untranslatable(f"{key}.{k}", "key not translated")


@dataclass
class Translation:
    scene: dict  # the Mitsuba scene dict (without the sampler's seed)
    width: int
    height: int
    max_depth: int  # Phosphor's
    xyz_factor: float  # Mitsuba's specfilm pixels × this = Phosphor's XYZ layers
    notes: list = field(default_factory=list)


BLACK = {"type": "diffuse", "reflectance": {"type": "uniform", "value": 0.0}}


def translate(scene_path, data_dir, work_dir, resolution=None, max_depth=None, spp=16):
    scene_path = Path(scene_path)
    scene_dir = scene_path.parent
    work_dir = Path(work_dir)
    work_dir.mkdir(parents=True, exist_ok=True)
    desc = json.loads(strip_comments(scene_path.read_text()))
    check_keys(desc, {"camera", "render", "materials", "shapes", "lights", "sensors"}, "scene")
    catalog = Catalog(data_dir)
    spectra = SpectrumResolver(catalog, scene_dir)
    photopic = catalog.single("V")
    notes = []
    if "sensors" in desc:
        notes.append("the 'sensors' block (irradiance sensors) is not part of the image; ignored")

    # Camera.
    cam = desc["camera"]
    check_keys(cam, {"type", "position", "look_at", "up", "fov", "resolution", "sensor", "exposure"}, "camera")
    if cam.get("type", "pinhole") != "pinhole":
        raise Untranslatable("camera.type", f"'{cam['type']}' camera not translated (pinhole only)")
    sensor = cam.get("sensor", "CIE1931-2")
    first = sensor[0] if isinstance(sensor, list) else sensor
    if first.lower() != "cie1931-2":
        raise Untranslatable("camera.sensor", f"sensor '{first}' not translated (CIE1931-2 only)")
    width, height = resolution or cam.get("resolution", [512, 512])
    xbar, ybar, zbar = catalog.columns("CIE1931-2")
    film = {"type": "specfilm", "width": int(width), "height": int(height),
            "rfilter": {"type": "box"}, "component_format": "float32",
            "X": irregular(xbar), "Y": irregular(ybar), "Z": irregular(zbar)}

    render = desc.get("render", {})
    check_keys(render, {"spp", "max_depth", "seed", "integrator", "reuse_block", "branches", "wavelengths", "dispersion"},
               "render")
    depth = int(max_depth if max_depth is not None else render.get("max_depth", 16))

    # Materials: only the ones a shape uses must translate.
    materials = desc.get("materials", {})

    def bsdf_of(name, key):
        m = materials[name]
        mkey = f"materials.{name}"
        if m.get("type") != "diffuse":
            raise Untranslatable(f"{mkey}.type", f"'{m.get('type')}' material not translated (diffuse only)")
        check_keys(m, {"type", "reflectance", "two_sided"}, mkey)
        if "reflectance" not in m:
            raise Untranslatable(mkey, "textured diffuse not translated (give a reflectance)")
        bsdf = {"type": "diffuse", "reflectance": irregular(spectra.resolve(m["reflectance"], f"{mkey}.reflectance"))}
        return ({"type": "twosided", "bsdf": bsdf}, True) if m.get("two_sided", False) else (bsdf, False)

    # Shapes; their extent sizes the back offset of two-sided lights.
    built = []
    for i, s in enumerate(desc["shapes"]):
        key = f"shapes[{i}]"
        check_keys(s, {"type", "material", "transform", "emission", "flip_normals", "file", "width", "height",
                       "size", "radius"}, key)
        built.append((key, s, build_shape(s, key, scene_dir)))
    all_pos = np.vstack([m.positions for _, _, m in built])
    extent = float(np.linalg.norm(all_pos.max(0) - all_pos.min(0)))

    mi_scene = {"type": "scene"}
    for i, (key, s, mesh) in enumerate(built):
        bsdf, two_sided_bsdf = bsdf_of(s["material"], key) if "material" in s else (BLACK, False)
        emitter = None
        two_sided_light = False
        if "emission" in s:
            e = s["emission"]
            ekey = f"{key}.emission"
            check_keys(e, {"spectrum", "flux_lm", "luminance", "scale", "two_sided"}, ekey)
            two_sided_light = bool(e.get("two_sided", False))
            table = spectra.resolve(e["spectrum"], f"{ekey}.spectrum", "emission")
            (unit,) = [k for k in ("flux_lm", "luminance", "scale") if k in e]
            area = float(np.sum(mesh.triangle_areas()))
            factor = (2.0 if two_sided_light else 1.0) * np.pi * area
            scale = emission_scale(unit, float(e[unit]), table, photopic, factor)
            radiance = table.scaled(scale)
            emitter = {"type": "area", "radiance": irregular(radiance)}
            notes.append(f"{key}: radiance = table × {scale:.6g} (from {unit} = {e[unit]}; "
                         f"K_m ∫ S V dλ = {K_M * integrate_product(table, photopic):.6g}, "
                         f"area {area:.6g})")
        if emitter is not None and mesh.normals is not None:
            # Phosphor's lamps emit by their geometric normal (the cosine
            # and the side); a Mitsuba mesh emitter would use the
            # interpolated one, so the lamp goes without vertex normals.
            notes.append(f"{key}: emitting, so given to Mitsuba without its vertex normals"
                         + ("; its reflection is shaded with geometric normals there" if "material" in s else ""))
            mesh = Mesh(mesh.positions, mesh.indices, None)
        ply = work_dir / f"shape{i}.ply"
        write_ply(ply, mesh)
        entry = {"type": "ply", "filename": str(ply), "face_normals": mesh.normals is None, "bsdf": bsdf}
        if emitter:
            entry["emitter"] = emitter
        mi_scene[f"shape{i}"] = entry
        if two_sided_light:
            back = back_copy(mesh, 1e-5 * extent)
            ply_b = work_dir / f"shape{i}_back.ply"
            write_ply(ply_b, back)
            mi_scene[f"shape{i}_back"] = {"type": "ply", "filename": str(ply_b), "face_normals": back.normals is None,
                                          "bsdf": bsdf if two_sided_bsdf else BLACK, "emitter": dict(emitter)}

    for i, l in enumerate(desc.get("lights", [])):
        key = f"lights[{i}]"
        if l.get("type") != "point":
            raise Untranslatable(f"{key}.type", f"'{l.get('type')}' light not translated (point lights only)")
        check_keys(l, {"type", "position", "emission"}, key)
        e = l["emission"]
        check_keys(e, {"spectrum", "flux_lm", "intensity_cd", "scale"}, f"{key}.emission")
        table = spectra.resolve(e["spectrum"], f"{key}.emission.spectrum", "emission")
        (unit,) = [k for k in ("flux_lm", "intensity_cd", "scale") if k in e]
        scale = emission_scale(unit, float(e[unit]), table, photopic, point_light_factor())
        mi_scene[f"light{i}"] = {"type": "point", "position": [float(x) for x in l["position"]],
                                 "intensity": irregular(table.scaled(scale))}

    import mitsuba as mi  # the variant is set by the caller
    position = [float(x) for x in cam.get("position", [0, 0, 0])]
    far = 10.0 * (extent + float(np.linalg.norm(np.array(position) - all_pos.mean(0))))
    mi_scene["sensor"] = {
        "type": "perspective", "fov": float(cam.get("fov", 40.0)), "fov_axis": "y",
        "near_clip": 1e-4 * extent, "far_clip": far,
        "to_world": mi.ScalarTransform4f().look_at(origin=position,
                                                  target=[float(x) for x in cam.get("look_at", [0, 0, -1])],
                                                  up=[float(x) for x in cam.get("up", [0, 1, 0])]),
        "film": film,
        "sampler": {"type": "independent", "sample_count": int(spp)},
    }
    mi_scene["integrator"] = {"type": "path", "max_depth": depth + 1, "hide_emitters": False}
    return Translation(mi_scene, int(width), int(height), depth, K_M * float(cam.get("exposure", 1.0)), notes)


def back_copy(mesh, offset):
    """The mesh turned around (reversed winding, negated normals) and moved
    by `offset` against its front, per vertex along the area-weighted mean
    of the normals of the triangles that use it."""
    p = mesh.positions
    a, b, c = p[mesh.indices[:, 0]], p[mesh.indices[:, 1]], p[mesh.indices[:, 2]]
    fn = np.cross(b - a, c - a)  # area-weighted face normals
    vn = np.zeros_like(p)
    for k in range(3):
        np.add.at(vn, mesh.indices[:, k], fn)
    length = np.linalg.norm(vn, axis=1, keepdims=True)
    vn = np.where(length > 0, vn / np.where(length > 0, length, 1), 0.0)
    normals = None if mesh.normals is None else -mesh.normals
    return Mesh(p - offset * vn, mesh.indices[:, [0, 2, 1]].copy(), normals)
