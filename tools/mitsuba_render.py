#!/usr/bin/env python3
"""Render a Phosphor scene with Mitsuba 3 for the benchmark (tools/bench.py
--mitsuba), timed as a user of Mitsuba would see it.

    BUILD/mitsuba-venv/bin/python tools/mitsuba_render.py SCENE.json --out OUT.exr \\
        --resolution W H --spp N [N ...] --seed S [--variant llvm_ad_spectral]

The scene goes through tools/mitsuba_translate.py (refused, naming the key,
if it cannot be translated exactly). Each sample count is one render whose
wall time is of `mi.render` alone, after a 1 spp warm-up render that
compiles (or loads from Dr.Jit's cache) the kernels, so neither the
translation, the scene load nor the JIT is counted; each writes
OUT-<N>spp.exr with channels XYZ.X, XYZ.Y, XYZ.Z in Phosphor's units (the
specfilm's CIE bands times K_m). Prints one JSON line per render:
{"spp": N, "seconds": T, "image": PATH}. Exit 3 when the scene cannot be
translated (the key on stderr), 77 when Mitsuba cannot be imported.
"""

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mitsuba_compare import import_mitsuba  # noqa: E402
from mitsuba_translate import translate  # noqa: E402
from phosphor_spectra import Untranslatable  # noqa: E402

UNTRANSLATABLE = 3


def main():
    root = Path(__file__).resolve().parent.parent
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--out", required=True, help="OUT.exr: renders go to OUT-<N>spp.exr")
    ap.add_argument("--resolution", type=int, nargs=2, metavar=("W", "H"), required=True)
    ap.add_argument("--spp", type=int, nargs="+", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--variant", default="llvm_ad_spectral")
    ap.add_argument("--data", default=str(root / "data"))
    args = ap.parse_args()
    mi, variant = import_mitsuba(args.variant)
    out = Path(args.out)
    with tempfile.TemporaryDirectory(prefix="mitsuba-render-") as work:
        try:
            t = translate(args.scene, args.data, Path(work), resolution=args.resolution, spp=max(args.spp))
        except Untranslatable as e:
            print(f"mitsuba_render: {args.scene}: cannot translate {e}", file=sys.stderr)
            return UNTRANSLATABLE
        scene = mi.load_dict(t.scene)
        mi.render(scene, spp=1, seed=0)  # the kernels, compiled or loaded from the cache
        for i, spp in enumerate(args.spp):
            start = time.perf_counter()
            img = mi.render(scene, spp=spp, seed=args.seed + 7919 * i)
            pixels = np.array(img, dtype=np.float32)  # waits for the render to finish
            seconds = time.perf_counter() - start
            xyz = np.ascontiguousarray(pixels[:, :, :3] * np.float32(t.xyz_factor))
            path = out.with_name(f"{out.stem}-{spp}spp.exr")
            bitmap = mi.Bitmap(xyz, pixel_format=mi.Bitmap.PixelFormat.MultiChannel,
                               channel_names=["XYZ.X", "XYZ.Y", "XYZ.Z"])
            bitmap.write(str(path))
            print(json.dumps({"spp": spp, "seconds": seconds, "image": str(path), "variant": variant}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
