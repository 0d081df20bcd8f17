#!/usr/bin/env python3
# Two builds' sensor standard errors on one scene (issue 17: the i.i.d.
# formula of the build before the batches against the batches): per sensor
# point, the RMS reported SE over independent seeds against the observed
# spread of the illuminance over those seeds, and the ratio of the two
# builds' spreads (what the batches cost in accuracy).
#   compare_sensor_errors.py OLD_PHOSPHOR NEW_PHOSPHOR SCENE SPP SEEDS
import json, math, os, statistics as st, subprocess, sys, tempfile
old, new, scene, spp, seeds = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4], int(sys.argv[5])
bins = {"old": os.path.abspath(old), "new": os.path.abspath(new)}
os.chdir(tempfile.mkdtemp(prefix="sensor-errors-"))
res = {}
for k, b in bins.items():
    runs = []
    for s in range(seeds):
        subprocess.run([b, "measure", scene, "-o", f"{k}{s}.json", "--spp", spp, "--seed", str(100 + s), "-q"], check=True, capture_output=True)
        runs.append(json.load(open(f"{k}{s}.json"))["readings"])
    res[k] = runs
n = len(res["old"][0])
ratios = {"old": [], "new": []}
for k in ("old", "new"):
    for i in range(n):
        est = [r[i]["values"]["illuminance"]["mean"] for r in res[k]]
        se = [r[i]["values"]["illuminance"]["standardError"] for r in res[k]]
        rms = math.sqrt(sum(x * x for x in se) / len(se)); spread = st.stdev(est)
        ratios[k].append(rms / spread)
    q = sorted(ratios[k])
    print(f"{k}: reported SE / observed spread over {seeds} seeds, {n} points: median {st.median(q):.2f}, range {q[0]:.2f} to {q[-1]:.2f}")
for i in [0, n // 2, n - 1]:
    row = []
    for k in ("old", "new"):
        est = [r[i]["values"]["illuminance"]["mean"] for r in res[k]]
        se = [r[i]["values"]["illuminance"]["standardError"] for r in res[k]]
        row.append(f"{k}: {st.mean(est):.3f} lx, SE {math.sqrt(sum(x*x for x in se)/len(se)):.3g}, spread {st.stdev(est):.3g}")
    print(f"  point {i} ({res['new'][0][i]['sensor']} {res['new'][0][i]['row']},{res['new'][0][i]['column']}): " + "; ".join(row))
cost = []
for i in range(n):
    a = st.stdev([r[i]["values"]["illuminance"]["mean"] for r in res["new"]])
    b = st.stdev([r[i]["values"]["illuminance"]["mean"] for r in res["old"]])
    cost.append(a / b)
cost.sort()
print(f"observed spread, 16 batches / one sequence: median {st.median(cost):.2f}, range {cost[0]:.2f} to {cost[-1]:.2f}")
