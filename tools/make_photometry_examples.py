#!/usr/bin/env python3
"""Writes the example luminaire files of data/photometry/ from a formula,
so their flux is known in closed form (no measured file's licence needed).

The distribution, in cd per 1000 lamp lumens (cd/klm), type C:
    I(C, gamma) = A cos^3(gamma) (1 + 0.2 sin^2(gamma) cos 2C)   for gamma <= 90 degrees
                = 0                                                above
(one value at the nadir, as a real luminaire has: the C-planes meet there)
Over the sphere the cos 2C term integrates to zero and
    flux = A * 2 pi * integral_0^{pi/2} cos^3 g sin g dg = A pi / 2,
so A = 850 * 2 / pi gives a light output ratio of exactly 0.85: a 2000 lm
lamp gives 1700 lm. The same table is written as EULUMDAT (quadrant
symmetry, Isym 4) and as IES LM-63-2002 (horizontal 0..90).

    tools/make_photometry_examples.py [OUT_DIR]     (default data/photometry)
"""
import math
import os
import sys

LAMP_LUMENS = 2000.0
LOR = 0.85
A = LOR * 1000.0 * 2.0 / math.pi  # cd/klm at nadir
DC, DG = 15.0, 2.5


def cd_per_klm(c_deg, g_deg):
    if g_deg >= 90.0:
        return 0.0
    s = math.sin(math.radians(g_deg))
    return A * math.cos(math.radians(g_deg)) ** 3 * (1.0 + 0.2 * s * s * math.cos(math.radians(2.0 * c_deg)))


def fmt(v):
    return f"{v:.4f}".rstrip("0").rstrip(".") if v != 0.0 else "0"


def write_ldt(path):
    mc = int(360 / DC)
    c_angles = [k * DC for k in range(mc)]
    g_angles = [k * DG for k in range(int(180 / DG) + 1)]
    lines = ["Phosphor example luminaire (formula, see tools/make_photometry_examples.py)",
             "3", "4", str(mc), fmt(DC), str(len(g_angles)), fmt(DG),
             "PHX-1", "Formula downlight cos^3", "PHX-DL-2000", "downlight.ldt", "2026-12-16 phosphor",
             "200", "200", "80",      # luminaire length, width, height (mm)
             "150", "150",            # luminous area length, width (mm)
             "0", "0", "0", "0",      # luminous area heights C0, C90, C180, C270
             "100", fmt(LOR * 100),   # DFF %, LORL %
             "1", "0",                # conversion factor, tilt
             "1",                     # one lamp set
             "1", "LED module", fmt(LAMP_LUMENS), "3000", "80", "21"]
    lines += ["0.5"] * 10  # direct ratios (not used by Phosphor)
    lines += [fmt(c) for c in c_angles] + [fmt(g) for g in g_angles]
    for c in c_angles[: mc // 4 + 1]:  # Isym 4 stores C0..C90
        lines += [fmt(cd_per_klm(c, g)) for g in g_angles]
    with open(path, "w", encoding="latin-1", newline="\r\n") as f:
        f.write("\n".join(lines) + "\n")


def write_ies(path):
    vertical = [k * DG for k in range(int(90 / DG) + 1)]
    horizontal = [k * DC for k in range(int(90 / DC) + 1)]
    scale = LAMP_LUMENS / 1000.0
    out = ["IESNA:LM-63-2002",
           "[TEST] formula, tools/make_photometry_examples.py",
           "[TESTLAB] none (written from a closed form)",
           "[ISSUEDATE] 2026-12-16",
           "[MANUFAC] Phosphor example",
           "[LUMINAIRE] Formula downlight cos^3, quadrant symmetric",
           "[LAMP] LED module 2000 lm",
           "TILT=NONE",
           f"1 {fmt(LAMP_LUMENS)} 1 {len(vertical)} {len(horizontal)} 1 2 0.15 0.15 0",
           "1 1 21"]
    out.append(" ".join(fmt(v) for v in vertical))
    out.append(" ".join(fmt(h) for h in horizontal))
    for h in horizontal:
        values = [fmt(cd_per_klm(h, v) * scale) for v in vertical]
        for k in range(0, len(values), 10):
            out.append(" ".join(values[k:k + 10]))
    with open(path, "w", encoding="ascii", newline="\r\n") as f:
        f.write("\n".join(out) + "\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data", "photometry")
    os.makedirs(out, exist_ok=True)
    write_ldt(os.path.join(out, "downlight.ldt"))
    write_ies(os.path.join(out, "downlight.ies"))
    print(f"wrote downlight.ldt and downlight.ies in {out}: closed-form flux {LOR * LAMP_LUMENS:g} lm")


if __name__ == "__main__":
    main()
