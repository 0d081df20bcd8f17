#!/usr/bin/env python3
"""Compare Phosphor with Mitsuba 3 on a scene both can render.

    tools/mitsuba_compare.py SCENE.json [SCENE.json ...] --phosphor build/bin/phosphor

Translates each scene (tools/mitsuba_translate.py; anything it cannot
translate is refused, naming the scene key), renders it with K seeds in each
renderer, and compares the CIE X, Y, Z means of regions: an n × n grid of
blocks without the directly visible lamps, plus the lamp pixels as a region of
their own. Standard errors come from the spread over the seeds
(tools/region_stats.py). Exit status: 0 all regions agree; 1 some |z|
exceeds the Bonferroni threshold; 2 usage or translation error; 3 too few
samples for a 0.5 % bias to be detected; 77 Mitsuba cannot be imported (a
ctest SKIP).
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from phosphor_spectra import Untranslatable  # noqa: E402
import region_stats  # noqa: E402

SKIP = 77
CHANNELS = ("X", "Y", "Z")


def import_mitsuba(preferred):
    # drjit's llvm variants need libLLVM >= 17; tools/setup_mitsuba.sh notes
    # where it found one beside the venv.
    note = Path(sys.prefix) / "libllvm-path"
    if "DRJIT_LIBLLVM_PATH" not in os.environ and note.exists():
        os.environ["DRJIT_LIBLLVM_PATH"] = note.read_text().strip()
    try:
        import mitsuba as mi
    except ImportError as e:
        print(f"mitsuba_compare: SKIP: Mitsuba 3 is not importable ({e}); run tools/setup_mitsuba.sh", file=sys.stderr)
        sys.exit(SKIP)
    for variant in (preferred, "scalar_spectral"):
        try:
            mi.set_variant(variant)
            return mi, variant
        except Exception as e:  # noqa: BLE001 (Mitsuba raises several kinds)
            print(f"mitsuba_compare: variant {variant} unavailable ({e})", file=sys.stderr)
    print("mitsuba_compare: SKIP: no spectral Mitsuba variant", file=sys.stderr)
    sys.exit(SKIP)


def read_xyz(path):
    """Phosphor's XYZ.X, XYZ.Y, XYZ.Z layers as an (H, W, 3) array."""
    try:
        import OpenImageIO as oiio
        inp = oiio.ImageInput.open(str(path))
        spec = inp.spec()
        # Mitsuba renders the whole image; a crop (Phosphor's data window) would not line up.
        if (spec.x, spec.y, spec.width, spec.height) != (spec.full_x, spec.full_y, spec.full_width, spec.full_height):
            sys.exit(f"mitsuba_compare: {path}: holds a crop of the image (its data window); render it whole")
        names = list(spec.channelnames)
        px = inp.read_image(0, 0, 0, spec.nchannels, "float")
        inp.close()
        return np.stack([px[:, :, names.index(f"XYZ.{c}")] for c in CHANNELS], -1).astype(float)
    except ImportError:  # Mitsuba's own EXR reader
        import mitsuba as mi
        bitmap = mi.Bitmap(str(path))
        struct = bitmap.struct_()
        names = [struct[i].name for i in range(bitmap.channel_count())]
        px = np.array(bitmap, dtype=float)
        return np.stack([px[:, :, names.index(f"XYZ.{c}")] for c in CHANNELS], -1)


def render_phosphor(args, scene, t, seed, out):
    cmd = [args.phosphor, "render", str(scene), "-o", str(out), "--spp", str(args.phosphor_spp), "--seed", str(seed),
           "--resolution", str(t.width), str(t.height), "--max-depth", str(t.max_depth), "--quiet"]
    if args.threads:
        cmd += ["--threads", str(args.threads)]
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode:
        sys.stderr.write(run.stderr)
        raise subprocess.CalledProcessError(run.returncode, cmd)
    return read_xyz(out)


def lamp_mask(mi, t):
    """Pixels where an emitter is seen directly (Mitsuba max_depth 1 renders
    only those), grown by one pixel so partly covered pixels count too."""
    d = dict(t.scene)
    d["integrator"] = {"type": "path", "max_depth": 1, "hide_emitters": False}
    img = np.array(mi.render(mi.load_dict(d), spp=64, seed=12345))
    m = img.sum(-1) > 0
    grown = m.copy()
    grown[1:, :] |= m[:-1, :]
    grown[:-1, :] |= m[1:, :]
    grown[:, 1:] |= grown[:, :-1].copy()
    grown[:, :-1] |= grown[:, 1:].copy()
    return grown


def compare_scene(args, mi, scene):
    from mitsuba_translate import translate
    work = Path(args.work) / Path(scene).stem
    t = translate(scene, args.data, work, resolution=args.resolution, max_depth=args.max_depth, spp=args.mitsuba_spp)
    for n in t.notes:
        print(f"  note: {n}")
    if args.translate_only:
        print("  translates")
        return 0

    t0 = time.time()
    mask = lamp_mask(mi, t)
    mscene = mi.load_dict(t.scene)
    m_imgs = [np.array(mi.render(mscene, spp=args.mitsuba_spp, seed=1000 + k), dtype=float)[:, :, :3] * t.xyz_factor
              for k in range(args.seeds)]
    t_mi = time.time() - t0
    t0 = time.time()
    p_imgs = [render_phosphor(args, scene, t, 1 + k, work / f"phosphor-{k}.exr") for k in range(args.seeds)]
    t_ph = time.time() - t0

    regions = region_stats.grid_regions(t.width, t.height, args.grid, mask)
    if mask.any():
        regions.append(("lamp", mask))
    rows = region_stats.compare(region_stats.region_means(p_imgs, regions),
                                region_stats.region_means(m_imgs, regions), regions, CHANNELS)
    threshold, nu = region_stats.bonferroni_threshold(rows, args.alpha)

    print(f"  {t.width}x{t.height}, max_depth {t.max_depth} (Mitsuba {t.max_depth + 1}), {args.seeds} seeds each: "
          f"Phosphor {args.phosphor_spp} spp/seed in {t_ph:.1f} s, Mitsuba ({args.variant}) "
          f"{args.mitsuba_spp} spp/seed in {t_mi:.1f} s")
    print(f"  {'region':8} {'ch':2} {'Phosphor':>12} {'Mitsuba':>12} {'rel.diff':>9} {'z':>7} {'z(0.5%)':>8}"
          + (f" {'se P':>8} {'se M':>8}" if args.verbose else ""))
    worst = max(rows, key=lambda r: abs(r.z))
    for r in rows:
        flag = " FAIL" if abs(r.z) > threshold else ""
        if args.verbose or flag or r.region in ("all", "lamp") or r is worst or r.channel == "Y":
            print(f"  {r.region:8} {r.channel:2} {r.p_mean:12.6g} {r.m_mean:12.6g} {100 * r.rel:+8.3f}% "
                  f"{r.z:+7.2f} {r.z_half_percent:8.1f}"
                  + (f" {100 * r.se_p:7.3f}% {100 * r.se_m:7.3f}%" if args.verbose else "") + flag)
    n_fail = sum(abs(r.z) > threshold for r in rows)
    whole = [r for r in rows if r.region == "all"]
    weakest = min(r.z_half_percent for r in whole)
    print(f"  {len(rows)} tests ({len(regions)} regions × X, Y, Z); threshold |z| > {threshold:.2f} "
          f"(two-sided, overall α = {args.alpha}, Bonferroni α/{len(rows)}, Student t with ν = {nu:.1f}, "
          f"the smallest Welch ν)")
    print(f"  failures: {n_fail}; worst z = {worst.z:+.2f} ({worst.region} {worst.channel}); "
          f"a uniform 0.5 % bias gives |z| ≥ {weakest:.1f} in region 'all' "
          f"({min(r.z_half_percent for r in rows):.1f} in the least certain region)")
    status = 1 if n_fail else 0
    if weakest < threshold + 1.65 and not status:
        print(f"  too few samples: a uniform 0.5 % bias would give |z| of only {weakest:.1f} in region 'all', "
              f"below threshold + 1.65 (95 % power); raise --phosphor-spp, --mitsuba-spp or --seeds")
        status = 3
    return status


def main():
    root = Path(__file__).resolve().parent.parent
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="+")
    ap.add_argument("--phosphor", default=str(root / "build" / "bin" / "phosphor"))
    ap.add_argument("--data", default=str(root / "data"), help="Phosphor's data folder (spectra)")
    ap.add_argument("--resolution", type=int, nargs=2, metavar=("W", "H"), default=[64, 64])
    ap.add_argument("--grid", type=int, default=3, help="regions: an N x N grid of blocks (default 3)")
    ap.add_argument("--seeds", type=int, default=16, help="independent runs per renderer (default 16)")
    ap.add_argument("--phosphor-spp", type=int, default=160, help="per seed (default 160)")
    ap.add_argument("--mitsuba-spp", type=int, default=256, help="per seed (default 256)")
    ap.add_argument("--max-depth", type=int, help="Phosphor's max_depth (default: the scene's)")
    ap.add_argument("--alpha", type=float, default=0.001, help="overall false-alarm rate per scene")
    ap.add_argument("--variant", default="llvm_ad_spectral")
    ap.add_argument("--threads", type=int, help="Phosphor's worker threads")
    ap.add_argument("--work", help="folder for meshes and renders (default: a temporary one)")
    ap.add_argument("--translate-only", action="store_true", help="only check that the scenes translate")
    ap.add_argument("-v", "--verbose", action="store_true", help="every region and channel, not only Y and failures")
    args = ap.parse_args()
    if args.seeds < 2:
        ap.error("--seeds must be at least 2 (standard errors come from the spread over seeds)")
    mi, args.variant = import_mitsuba(args.variant)
    if not os.access(args.phosphor, os.X_OK):
        print(f"mitsuba_compare: no Phosphor binary at {args.phosphor}", file=sys.stderr)
        return 2
    os.environ["PHOSPHOR"] = args.phosphor  # the translation asks it for the tables of RGB colours
    tmp = None
    if not args.work:
        tmp = tempfile.TemporaryDirectory(prefix="mitsuba-compare-")
        args.work = tmp.name
    status = 0
    for scene in args.scenes:
        print(f"{scene}:")
        try:
            s = compare_scene(args, mi, scene)
        except Untranslatable as e:
            print(f"mitsuba_compare: {scene}: cannot translate {e}", file=sys.stderr)
            s = 2
        except subprocess.CalledProcessError as e:
            print(f"mitsuba_compare: {scene}: Phosphor failed ({e})", file=sys.stderr)
            s = 2
        status = 1 if 1 in (status, s) else max(status, s)  # a disagreement outranks the rest
    print("PASS" if status == 0 else f"FAIL (status {status})")
    return status


if __name__ == "__main__":
    sys.exit(main())
