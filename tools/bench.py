#!/usr/bin/python3
"""Speed against error: render scenes with each wavelength sampler at a ladder
of time budgets and of sample counts, measure each image against a converged
reference with `phosphor compare`, and write a CSV, log-log plots of error
against wall time, and a table of equal-time error ratios against hero.

    tools/bench.py [--quick] [--out DIR] [--scenes NAME ...] [--techniques T ...] [--repeat N] [--mitsuba [PYTHON]]

The reference is a cmis render with its own seed at many samples, rendered
once and cached under a hash of the scene's files, the phosphor binary and
the settings (--cache, default ~/.cache/phosphor/bench). Equal-time ratios
are of relMSE·seconds (the inverse efficiency, which is constant for a
1/N-converging estimator), so a render that overshoots its budget by part of
a pass is not penalised.

--repeat N times every render of the spp ladder N times, in N rounds over
the scene's renderers (Phosphor's techniques, then Mitsuba), and keeps the
fastest: each repeat renders the same image (the same seed), and on a
shared machine the fastest run is the one least slowed by other load. The
time-budget renders run once.

--mitsuba also renders every scene with Mitsuba 3 (tools/mitsuba_render.py
in the venv of tools/setup_mitsuba.sh) at the spp ladder, against the same
reference (its XYZ layers), and tabulates each technique's relMSE·t over
Mitsuba's at equal spp. Both times are of the render alone: Phosphor's
summary line (no start-up, no EXR write), Mitsuba's mi.render after a
warm-up that compiles its kernels. Not a test: `--quick` is what the `bench` ctest runs
to check that the outputs exist and are finite.
"""

import argparse
import csv
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SUMMARY = re.compile(r"(\d+)x(\d+), (\d+) spp in ([0-9.]+) s, ([0-9.]+) Msamples/s")

# Full mode: the scenes the README reports, at a resolution where the
# reference converges in about a minute and a half on 2 cores.
FULL = dict(scenes=["cornell-fl11", "cornell-d65", "line-lamps", "cornell-glossy"], resolution=(128, 128),
            reference_spp=8192, seconds=[0.5, 1, 2, 4, 8], spp=[1, 4, 16, 64, 256])
QUICK = dict(scenes=["cornell-fl11", "line-lamps"], resolution=(32, 32), reference_spp=1024,
             seconds=[0.1, 0.4], spp=[1, 4])
# Each technique is an integrator and a wavelength sampler.
TECHNIQUES = {"hero": ["--wavelengths", "hero"], "visible": ["--wavelengths", "visible"],
              "cmis": ["--wavelengths", "cmis"], "reuse": ["--integrator", "reuse", "--wavelengths", "cmis"]}
METRICS = ["relMSE", "MSE", "SMAPE", "MAPE"]


def fail(message):
    sys.exit(f"bench: error: {message}")


def scene_path(name):
    p = Path(name)
    if p.suffix == ".json" and p.exists():
        return p.resolve()
    p = ROOT / "data" / "scenes" / f"{name}.json"
    if not p.exists():
        fail(f"no scene '{name}' (give a .json file or a name from data/scenes/)")
    return p


def strip_comments(text):
    """Scene files allow // and /* */ comments (nlohmann's reader); json does not."""
    out, i, quoted = [], 0, False
    while i < len(text):
        c = text[i]
        if quoted:
            out.append(c)
            if c == "\\":
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                quoted = False
        elif c == '"':
            quoted = True
            out.append(c)
        elif text.startswith("//", i):
            i = text.find("\n", i)
            if i < 0:
                break
            continue
        elif text.startswith("/*", i):
            i = text.find("*/", i) + 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def scene_files(scene):
    """The scene file and every existing file its strings name (meshes,
    spectra, textures), so that editing any of them changes the hash."""
    files = [scene]
    def walk(v):
        if isinstance(v, str):
            f = (scene.parent / v)
            if f.is_file():
                files.append(f.resolve())
        elif isinstance(v, dict):
            for x in v.values():
                walk(x)
        elif isinstance(v, list):
            for x in v:
                walk(x)
    walk(json.loads(strip_comments(scene.read_text())))
    return sorted(set(files))


def content_hash(phosphor, scene, settings):
    h = hashlib.sha256()
    for f in scene_files(scene) + [Path(phosphor)]:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    h.update(json.dumps(settings, sort_keys=True).encode())
    return h.hexdigest()[:20]


def render(phosphor, scene, out, resolution, technique, seed, spp=None, seconds=None, threads=None):
    cmd = [phosphor, "render", str(scene), "-o", str(out), "-q", "--resolution", str(resolution[0]),
           str(resolution[1]), "--seed", str(seed)] + TECHNIQUES[technique]
    if spp is not None:
        cmd += ["--spp", str(spp)]
    if seconds is not None:
        cmd += ["--time", str(seconds)]
    if threads:
        cmd += ["--threads", str(threads)]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"{' '.join(cmd)} failed:\n{run.stderr.strip()}")
    m = SUMMARY.search(run.stderr)
    if not m:
        fail(f"no summary line from {' '.join(cmd)}:\n{run.stderr.strip()}")
    return dict(spp=int(m.group(3)), seconds=float(m.group(4)), msamples_per_s=float(m.group(5)))


def compare(phosphor, image, reference):
    run = subprocess.run([phosphor, "compare", str(image), str(reference), "--json"], capture_output=True,
                         text=True)
    if run.returncode != 0:
        fail(f"compare {image} {reference} failed:\n{run.stderr.strip()}")
    result = json.loads(run.stdout)
    out = {k: result["luminance"][k] for k in METRICS}
    out["nonFinite"] = result["luminance"]["nonFinite"]
    out["CIEDE2000"] = result["CIEDE2000"]["mean"] if result["CIEDE2000"] else float("nan")
    return out


def reference(phosphor, scene, config, cache, threads, log):
    settings = dict(resolution=config["resolution"], spp=config["reference_spp"], technique="cmis", seed=77777)
    path = cache / f"{scene.stem}-{content_hash(phosphor, scene, settings)}.exr"
    if path.exists():
        log(f"{scene.stem}: cached reference {path}")
        return path
    log(f"{scene.stem}: rendering the reference ({config['reference_spp']} spp)...")
    cache.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".partial.exr")
    r = render(phosphor, scene, tmp, config["resolution"], "cmis", settings["seed"], spp=config["reference_spp"],
               threads=threads)
    tmp.rename(path)
    log(f"{scene.stem}: reference in {r['seconds']:.1f} s")
    return path


def mitsuba_rows(python, scene, ref, config, work, log, measure=True):
    """Mitsuba renders at the spp ladder, compared with the reference's XYZ layers
    (unless not `measure`: a repeat, timed only)."""
    xyz_ref = Path(work) / f"{scene.stem}-reference-xyz.exr"
    run = subprocess.run(["oiiotool", str(ref), "--ch", "XYZ.X,XYZ.Y,XYZ.Z", "-o", str(xyz_ref)],
                         capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"oiiotool could not take the reference's XYZ layers:\n{run.stderr.strip()}")
    cmd = [python, str(ROOT / "tools" / "mitsuba_render.py"), str(scene), "--out", str(Path(work) / "mitsuba.exr"),
           "--resolution", str(config["resolution"][0]), str(config["resolution"][1]),
           "--spp"] + [str(n) for n in config["spp"]]
    # RGB colours are translated with the tables this Phosphor fits.
    run = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, PHOSPHOR=str(config["phosphor"])))
    if run.returncode == 3:  # a scene Mitsuba cannot render exactly: no rows, said why
        log(f"{scene.stem}: no Mitsuba rows: {run.stderr.strip()}")
        return []
    if run.returncode != 0:
        fail(f"{' '.join(cmd)} failed (status {run.returncode}):\n{run.stderr.strip()}")
    rows = []
    for line in run.stdout.splitlines():
        r = json.loads(line)
        m = compare(config["phosphor"], r["image"], xyz_ref) if measure else {}
        rows.append(dict(scene=scene.stem, technique="mitsuba", budget="spp", budget_value=r["spp"], spp=r["spp"],
                         seconds=r["seconds"], msamples_per_s=config["resolution"][0] * config["resolution"][1] *
                         r["spp"] / r["seconds"] / 1e6, **m))
        log(f"{scene.stem} mitsuba ({r['variant']}) spp {r['spp']:>6}: {r['seconds']:7.2f} s" +
            (f" relMSE {m['relMSE']:.4g} ΔE00 {m['CIEDE2000']:.3g}" if measure else ""))
    return rows


def mitsuba_table(rows, scenes, techniques):
    """Markdown: per scene and spp, each technique's relMSE·t over Mitsuba's."""
    lines = ["| scene | spp | Mitsuba relMSE | Mitsuba s | " + " | ".join(f"{t} / Mitsuba" for t in techniques) + " |",
             "| --- | --- | --- | --- | " + " | ".join("---" for _ in techniques) + " |"]
    for scene in scenes:
        for r in sorted((r for r in rows if r["scene"] == scene and r["technique"] == "mitsuba"),
                        key=lambda r: r["spp"]):
            by = {q["technique"]: q for q in rows
                  if q["scene"] == scene and q["budget"] == "spp" and q["budget_value"] == r["spp"]}
            ref = r["relMSE"] * r["seconds"]
            ratios = [f"{by[t]['relMSE'] * by[t]['seconds'] / ref:.3g}" if t in by and ref > 0 else "n/a"
                      for t in techniques]
            lines.append(f"| {scene} | {r['spp']} | {r['relMSE']:.4g} | {r['seconds']:.2f} | " + " | ".join(ratios)
                         + " |")
    return "\n".join(lines) + "\n"


def write_csv(path, rows):
    fields = ["scene", "technique", "budget", "budget_value", "spp", "seconds", "msamples_per_s"] + METRICS + \
             ["CIEDE2000", "nonFinite"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def plot(rows, scenes, techniques, out, log):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("matplotlib is missing (apt-get install python3-matplotlib)")
    paths = []
    for scene in scenes:
        fig, (ax_t, ax_s) = plt.subplots(1, 2, figsize=(10, 4))
        for t in techniques:
            for ax, kind, key in ((ax_t, "time", "seconds"), (ax_s, "spp", "spp")):
                pts = sorted((r[key], r["relMSE"]) for r in rows
                             if r["scene"] == scene and r["technique"] == t and r["budget"] == kind)
                if pts:
                    ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=t)
        ax_t.set_xlabel("wall time (s)")
        ax_s.set_xlabel("samples per pixel")
        for ax in (ax_t, ax_s):
            ax.set_ylabel("relative MSE of Y")
            ax.grid(True, which="both", alpha=0.3)
            ax.legend()
        fig.suptitle(scene)
        fig.tight_layout()
        path = out / f"{scene}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
        log(f"wrote {path}")
    return paths


def equal_time_table(rows, scenes, techniques):
    """Markdown: per scene and budget, relMSE·t of each technique over hero's."""
    others = [t for t in techniques if t != "hero"]
    lines = ["| scene | budget (s) | hero relMSE | " + " | ".join(f"{t} / hero" for t in others) + " |",
             "| --- | --- | --- | " + " | ".join("---" for _ in others) + " |"]
    for scene in scenes:
        budgets = sorted({r["budget_value"] for r in rows if r["scene"] == scene and r["budget"] == "time"})
        for b in budgets:
            by = {r["technique"]: r for r in rows
                  if r["scene"] == scene and r["budget"] == "time" and r["budget_value"] == b}
            if "hero" not in by:
                continue
            hero = by["hero"]["relMSE"] * by["hero"]["seconds"]
            ratios = [f"{by[t]['relMSE'] * by[t]['seconds'] / hero:.3g}" if t in by and hero > 0 else "n/a"
                      for t in others]
            lines.append(f"| {scene} | {b:g} | {by['hero']['relMSE']:.4g} | " + " | ".join(ratios) + " |")
    return "\n".join(lines) + "\n"


def reuse_table(rows, scenes):
    """Markdown: path reuse against the path tracer with the same sampler
    (cmis) at equal time: relMSE·t, and SMAPE and MSE at the same budget."""
    lines = ["| scene | budget (s) | relMSE·t reuse / cmis | SMAPE reuse / cmis | MSE reuse / cmis | "
             "µs per sample: cmis | reuse |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for scene in scenes:
        budgets = sorted({r["budget_value"] for r in rows if r["scene"] == scene and r["budget"] == "time"})
        for b in budgets:
            by = {r["technique"]: r for r in rows
                  if r["scene"] == scene and r["budget"] == "time" and r["budget_value"] == b}
            if "cmis" not in by or "reuse" not in by:
                continue
            c, u = by["cmis"], by["reuse"]
            ratio = lambda k: f"{u[k] / c[k]:.3g}" if c[k] > 0 else "n/a"
            eff = (u["relMSE"] * u["seconds"]) / (c["relMSE"] * c["seconds"]) if c["relMSE"] > 0 else float("nan")
            cost = lambda r: f"{1.0 / r['msamples_per_s']:.3g}" if r["msamples_per_s"] > 0 else "n/a"
            lines.append(f"| {scene} | {b:g} | {eff:.3g} | {ratio('SMAPE')} | {ratio('MSE')} | {cost(c)} | "
                         f"{cost(u)} |")
    return "\n".join(lines) + "\n"


def processor():
    """The CPU's model and widest vector extension: ratios against a renderer
    that compiles for the host (Mitsuba's LLVM back end) depend on both."""
    model, flags = "an unknown CPU", set()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() == "model name":
                    model = value.strip()
                elif key.strip() == "flags":
                    flags = set(value.split())
                if model != "an unknown CPU" and flags:
                    break
    except OSError:
        pass
    widest = next((name for flag, name in (("avx512f", "AVX-512"), ("avx2", "AVX2"), ("avx", "AVX"))
                   if flag in flags), "SSE")
    return f"{model}, {widest}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="a small run (a minute or two on 2 cores)")
    ap.add_argument("--out", type=Path, default=Path("bench-out"), help="output folder (default bench-out)")
    ap.add_argument("--cache", type=Path,
                    default=Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "phosphor" / "bench",
                    help="reference cache (default ~/.cache/phosphor/bench)")
    ap.add_argument("--phosphor", default=str(ROOT / "build" / "bin" / "phosphor"), help="the phosphor binary")
    ap.add_argument("--scenes", nargs="+", help="scene names or files (default: the mode's list)")
    ap.add_argument("--techniques", nargs="+", default=list(TECHNIQUES),
                    help=f"techniques (default all: {', '.join(TECHNIQUES)}); reuse is path reuse with cmis")
    ap.add_argument("--seconds", nargs="+", type=float, help="time budgets (default: the mode's ladder)")
    ap.add_argument("--spp", nargs="+", type=int, help="sample counts (default: the mode's ladder)")
    ap.add_argument("--resolution", nargs=2, type=int, help="width and height (default: the mode's)")
    ap.add_argument("--reference-spp", type=int, help="samples per pixel of the reference")
    ap.add_argument("--threads", type=int, help="worker threads (default: all cores)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="time each spp render this many times, in rounds, and keep the fastest (default 1)")
    ap.add_argument("--mitsuba", nargs="?", const=str(ROOT / "build" / "mitsuba-venv" / "bin" / "python"),
                    help="also render with Mitsuba 3 at the spp ladder: the python of its venv "
                         "(default build/mitsuba-venv/bin/python, from tools/setup_mitsuba.sh)")
    args = ap.parse_args()

    config = dict(QUICK if args.quick else FULL)
    for key in ("scenes", "seconds", "spp", "resolution", "reference_spp"):
        if getattr(args, key) is not None:
            config[key] = getattr(args, key)
    if not Path(args.phosphor).exists():
        fail(f"{args.phosphor} does not exist (run ./setup.sh, or pass --phosphor)")
    if args.mitsuba and not Path(args.mitsuba).exists():
        fail(f"--mitsuba: no python at {args.mitsuba} (run tools/setup_mitsuba.sh)")
    config["phosphor"] = args.phosphor
    if args.repeat < 1:
        fail(f"--repeat {args.repeat}: at least 1")
    for t in args.techniques:
        if t not in TECHNIQUES:
            fail(f"unknown technique '{t}' (available: {', '.join(TECHNIQUES)})")
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    def log(msg):
        print(f"[{time.time() - started:6.1f} s] {msg}", file=sys.stderr, flush=True)

    scenes = [scene_path(s) for s in config["scenes"]]
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for scene in scenes:
            ref = reference(args.phosphor, scene, config, args.cache, args.threads, log)
            best = {}  # (technique, budget, value) -> its row, with the fastest time of the rounds

            def keep(key, row):
                if key not in best:
                    best[key] = row
                elif row["seconds"] < best[key]["seconds"]:
                    best[key]["seconds"], best[key]["msamples_per_s"] = row["seconds"], row["msamples_per_s"]

            for round_ in range(args.repeat):
                for t in args.techniques:
                    ladders = [("time", s) for s in config["seconds"]] + [("spp", n) for n in config["spp"]]
                    for i, (kind, value) in enumerate(ladders):
                        if kind == "time" and round_ > 0:
                            continue
                        image = Path(work) / f"{t}.exr"
                        r = render(args.phosphor, scene, image, config["resolution"], t, seed=1 + i,
                                   spp=value if kind == "spp" else None, seconds=value if kind == "time" else None,
                                   threads=args.threads)
                        if round_ > 0:
                            keep((t, kind, value), dict(r))
                            log(f"{scene.stem} {t:7} {kind} {value:>6g}: {r['spp']:5d} spp {r['seconds']:7.2f} s "
                                f"(round {round_ + 1})")
                            continue
                        m = compare(args.phosphor, image, ref)
                        keep((t, kind, value), dict(scene=scene.stem, technique=t, budget=kind, budget_value=value,
                                                    **r, **m))
                        log(f"{scene.stem} {t:7} {kind} {value:>6g}: {r['spp']:5d} spp {r['seconds']:7.2f} s "
                            f"relMSE {m['relMSE']:.4g} ΔE00 {m['CIEDE2000']:.3g}")
                if args.mitsuba:
                    for r in mitsuba_rows(args.mitsuba, scene, ref, config, work, log, measure=round_ == 0):
                        keep(("mitsuba", "spp", r["spp"]), r)
            rows += best.values()
            write_csv(args.out / "bench.csv", rows)  # after every scene: a failure later keeps these

    write_csv(args.out / "bench.csv", rows)
    log(f"wrote {args.out / 'bench.csv'}")
    names = [s.stem for s in scenes]
    plot(rows, names, args.techniques + (["mitsuba"] if args.mitsuba else []), args.out, log)
    table = equal_time_table(rows, names, args.techniques)
    if "reuse" in args.techniques and "cmis" in args.techniques:
        table += "\nPath reuse against the path tracer, both with cmis:\n\n" + reuse_table(rows, names)
    if args.mitsuba:
        table += "\nAgainst Mitsuba 3 at equal spp (relMSE·t over Mitsuba's; below 1 is better):\n\n" + \
            mitsuba_table(rows, names, args.techniques)
    machine = f"{os.cpu_count()} cores of {processor()}, resolution {config['resolution'][0]}x" \
              f"{config['resolution'][1]}, reference {config['reference_spp']} spp cmis" + \
              (f", spp renders the fastest of {args.repeat} rounds" if args.repeat > 1 else "")
    (args.out / "equal_time.md").write_text(f"Equal-time relMSE·t ratios against hero ({machine}).\n\n" + table)
    print(table)
    bad = [r for r in rows if not all(math.isfinite(r[k]) for k in METRICS) or r["nonFinite"] > 0]
    if bad:
        fail(f"{len(bad)} runs have non-finite errors or pixels, for example {bad[0]}")
    log("done")


if __name__ == "__main__":
    main()
