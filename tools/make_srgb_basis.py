#!/usr/bin/env python3
"""Compute Phosphor's bounded linear RGB-to-spectrum basis (data/spectra/srgb_basis.csv).

After C. Mallett and C. Yuksel, "Spectral Primary Decomposition for Rendering
with sRGB Reflectance", Eurographics Symposium on Rendering (EGSR) 2019: three
reflectance spectra b_r, b_g, b_b such that a linear Rec.709 colour (r, g, b)
in [0, 1]^3 has the reflectance

    rho(lambda) = r b_r(lambda) + g b_g(lambda) + b b_b(lambda),

which lies in [0, 1] because every b_k >= 0 and b_r + b_g + b_b = 1. The
basis is our own solution of the paper's problem (the paper's published basis
is not used):

    minimise   sum_k sum_i (b_k[i-1] - 2 b_k[i] + b_k[i+1])^2   (smoothness)
    subject to rgb(b_k) = e_k for k = r, g, b                   (each is its primary)
               b_r + b_g + b_b = 1 at every node                (white is exactly 1)
               b_k >= 0

on nodes every 5 nm over 360-830 nm, the basis being linear between nodes
and zero outside (as every Phosphor table). rgb(s) is the colour of
reflectance s under D65 seen by the CIE 1931 2 degree observer, XYZ scaled so
that the perfect white has Y = 1, converted to linear Rec.709 with the matrix
built from the Rec.709 primaries and the white point of the D65 table itself,
exactly as spectral/rgb_color_space.cpp and spectral/rgb_upsampling.cpp do.
D65 and the CMFs are read from data/spectra (linear between their own rows,
zero outside); the integrals are exact (three-point Gauss-Legendre on every
interval between the union of all breakpoints, where the integrand is a cubic).

Solving: b_b = 1 - b_r - b_g is eliminated, leaving a convex QP in (b_r, b_g)
with six equalities and the inequalities b_r, b_g >= 0, b_r + b_g <= 1.
scipy's HiGHS (linprog) gives a feasible start; a primal active-set method
(Nocedal and Wright, algorithm 16.3) then solves the QP exactly: each step is
a KKT linear solve, so the equalities hold to rounding. (SLSQP stalls on this
problem with "positive directional derivative for linesearch".)

Usage:
    /opt/phosphor-tools/bin/python tools/make_srgb_basis.py [--out DIR]

Writes DIR/srgb_basis.csv and adds (or keeps) its line in DIR/index.csv. The
output is deterministic.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import scipy
from scipy.optimize import linprog

sys.path.insert(0, str(Path(__file__).resolve().parent))
from spectra_csv import Table, read_table, write_table  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
START, END, STEP = 360.0, 830.0, 5.0
NAME, FILE, KIND, COLUMNS = "srgb-basis", "srgb_basis.csv", "basis", ["r", "g", "b"]
REC709 = [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06)]


def interp(w: np.ndarray, v: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Linear between rows, zero outside [w[0], w[-1]] (Phosphor's table rule)."""
    return np.interp(x, w, v, left=0.0, right=0.0)


def xyz_of(xy: tuple[float, float]) -> np.ndarray:
    x, y = xy
    return np.array([x / y, 1.0, (1.0 - x - y) / y])


def xyz_to_rgb_matrix(white_xy: tuple[float, float]) -> np.ndarray:
    """SMPTE RP 177, as spectral/rgb_color_space.cpp: RGB->XYZ = P diag(P^-1 W)."""
    p = np.column_stack([xyz_of(c) for c in REC709])
    s = np.linalg.solve(p, xyz_of(white_xy))
    return np.linalg.inv(p * s)


def rgb_weights(data: Path, nodes: np.ndarray) -> np.ndarray:
    """(n, 3): rgb(s) = sum_i W[i] s_i exactly for s linear between the nodes."""
    _, _, dw, dv = read_table(data / "illuminant_d65.csv")
    _, _, cw, cv = read_table(data / "cie1931_2deg_xyz.csv")
    d65 = dv[:, 0]
    breaks = np.unique(np.concatenate([dw, cw, nodes]))
    breaks = breaks[(breaks >= nodes[0]) & (breaks <= nodes[-1])]
    gx, gw = np.polynomial.legendre.leggauss(3)
    a, b = breaks[:-1], breaks[1:]
    x = (0.5 * (a + b))[:, None] + (0.5 * (b - a))[:, None] * gx[None, :]
    wq = (0.5 * (b - a))[:, None] * gw[None, :]
    x, wq = x.ravel(), wq.ravel()
    light = interp(dw, d65, x)
    cmf = np.column_stack([interp(cw, cv[:, c], x) for c in range(3)])
    # Hat functions of the nodes at x.
    i = np.clip(np.floor((x - nodes[0]) / STEP).astype(int), 0, len(nodes) - 2)
    u = (x - nodes[i]) / STEP
    xyz = np.zeros((len(nodes), 3))
    f = (wq * light)[:, None] * cmf
    np.add.at(xyz, i, (1.0 - u)[:, None] * f)
    np.add.at(xyz, i + 1, u[:, None] * f)
    # White: the illuminant itself (a perfect reflector), exact over its full range.
    bw = np.unique(np.concatenate([dw, cw]))
    xw = (0.5 * (bw[:-1] + bw[1:]))[:, None] + (0.5 * np.diff(bw))[:, None] * gx[None, :]
    ww = ((0.5 * np.diff(bw))[:, None] * gw[None, :]).ravel()
    xw = xw.ravel()
    white = np.array([np.sum(ww * interp(dw, d65, xw) * interp(cw, cv[:, c], xw)) for c in range(3)])
    xyz /= white[1]
    white /= white[1]
    m = xyz_to_rgb_matrix((white[0] / white.sum(), white[1] / white.sum()))
    return xyz @ m.T


def second_difference(n: int) -> np.ndarray:
    d = np.zeros((n - 2, n))
    for k in range(n - 2):
        d[k, k:k + 3] = [1.0, -2.0, 1.0]
    return d


def solve(weights: np.ndarray) -> np.ndarray:
    """(n, 3) basis: the smoothest non-negative partition of unity reproducing each primary."""
    n = len(weights)
    d = second_difference(n)
    dtd = d.T @ d
    # Objective 1/2 z^T H z in z = (r, g), b = 1 - r - g:
    # |Dr|^2 + |Dg|^2 + |D(r+g)|^2, since D 1 = 0.
    h = np.block([[2 * dtd, dtd], [dtd, 2 * dtd]]) * 2.0
    # Equalities A z = e: W^T r = e_r, W^T g = e_g (b then reproduces e_b,
    # because the white (1, 1, 1) is reproduced by construction of the matrix).
    a = np.zeros((6, 2 * n))
    a[0:3, :n] = weights.T
    a[3:6, n:] = weights.T
    e = np.array([1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    # Inequalities G z >= q: r >= 0, g >= 0, 1 - r - g >= 0 (that is b >= 0).
    g_in = np.vstack([np.eye(2 * n), np.hstack([-np.eye(n), -np.eye(n)])])
    q_in = np.concatenate([np.zeros(2 * n), -np.ones(n)])

    # A feasible start (HiGHS), then the primal active-set method (Nocedal and
    # Wright, Numerical Optimization, 2nd ed., algorithm 16.3): exact for a
    # convex QP, every iterate feasible, each step a KKT linear solve.
    lp = linprog(np.zeros(2 * n), A_ub=-g_in, b_ub=-q_in, A_eq=a, b_eq=e,
                 bounds=[(None, None)] * (2 * n), method="highs")
    assert lp.status == 0, lp.message
    z = lp.x.copy()
    working: list[int] = []
    for _ in range(20 * n):
        c = np.vstack([a, g_in[working]]) if working else a
        m = len(c)
        kkt = np.block([[h, -c.T], [c, np.zeros((m, m))]])
        sol = np.linalg.solve(kkt, np.concatenate([-(h @ z), np.zeros(m)]))
        p, lam = sol[:2 * n], sol[2 * n:]
        if np.abs(p).max() < 1e-13:
            mult = lam[6:]
            if len(mult) == 0 or mult.min() >= -1e-14:
                break
            working.pop(int(np.argmin(mult)))
            continue
        gp = g_in @ p
        slack = g_in @ z - q_in
        alpha, block = 1.0, -1
        for i in np.flatnonzero(gp < -1e-15):
            if i in working:
                continue
            step = max(slack[i], 0.0) / -gp[i]
            if step < alpha:
                alpha, block = step, int(i)
        z = z + alpha * p
        if block >= 0:
            working.append(block)
    else:
        raise RuntimeError("active-set method did not converge")
    # Constraints in the working set hold to rounding: make them exact zeros.
    for i in working:
        if i < 2 * n:
            z[i] = 0.0
    basis = np.column_stack([z[:n], z[n:], 1.0 - z[:n] - z[n:]])
    # Zeros of the active set are zero to rounding: make them exact, then give
    # each row's largest entry 1 minus the others, so rows sum to 1 to rounding
    # and no entry exceeds 1.
    basis[np.abs(basis) < 1e-13] = 0.0
    for row in basis:
        k = int(np.argmax(row))
        row[k] = 1.0 - (row.sum() - row[k])
    assert np.all(basis >= 0.0) and np.all(basis <= 1.0), (basis.min(), basis.max())
    return basis


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=REPO / "data" / "spectra",
                        help="output folder (default: the repository's data/spectra)")
    parser.add_argument("--data", type=Path, default=REPO / "data" / "spectra",
                        help="where D65 and the CIE 1931 CMFs are read from")
    args = parser.parse_args(argv)

    nodes = np.arange(START, END + STEP / 2, STEP)
    weights = rgb_weights(args.data, nodes)
    basis = solve(weights)
    rgb = weights.T @ basis  # column k: the colour of b_k
    primary_residual = np.abs(rgb - np.eye(3)).max()
    sum_residual = np.abs(basis.sum(axis=1) - 1.0).max()
    roughness = sum(np.sum(np.diff(basis[:, k], 2) ** 2) for k in range(3))

    table = Table(
        NAME, FILE, KIND, COLUMNS, nodes, basis,
        "computed by tools/make_srgb_basis.py: the smoothest non-negative partition of unity whose "
        "columns are the linear Rec.709 primaries under D65 and the CIE 1931 2 degree observer (the "
        "problem of Mallett and Yuksel; Spectral Primary Decomposition for Rendering with sRGB "
        "Reflectance; EGSR 2019; our own solution from Phosphor's D65 and CIE1931-2 tables)",
        "reflectance (0-1); r + g + b = 1 at every row",
        "BSD-3-Clause (Phosphor); computed from CIE data (see PROVENANCE.md)",
        [f"scipy {scipy.__version__} HiGHS start then a primal active-set QP solve; max |rgb(b_k) - e_k| = "
         f"{primary_residual:.1e}; max |r + g + b - 1| = {sum_residual:.1e}; sum of squared second "
         f"differences = {roughness:.6g}",
         "D65 stops at 780 nm, so 780-830 nm is constrained by smoothness and the bounds only"])
    path = write_table(table, args.out, generator="tools/make_srgb_basis.py")
    meta, cols, w, v = read_table(path)
    assert cols == COLUMNS and np.array_equal(w, nodes) and np.array_equal(v, basis)

    index = args.out / "index.csv"
    lines = index.read_text(encoding="utf-8").splitlines() if index.exists() else ["name,file,kind,columns"]
    entry = f"{NAME},{FILE},{KIND},{';'.join(COLUMNS)}"
    lines = [l for l in lines if not l.startswith(NAME + ",")] + [entry]
    index.write_text("\n".join(lines) + "\n", encoding="utf-8", newline="\n")

    print(f"{FILE}: {len(nodes)} rows {START:g}-{END:g} nm")
    print(f"  max |rgb(b_k) - e_k| = {primary_residual:.3e}")
    print(f"  max |r + g + b - 1|  = {sum_residual:.3e}")
    print(f"  min value            = {basis.min():.3e}")
    print(f"  sum of squared second differences = {roughness:.9g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
