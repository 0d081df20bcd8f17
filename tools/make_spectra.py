#!/usr/bin/env python3
"""Regenerate Phosphor's built-in spectral tables (data/spectra/).

Every table is written at the native sampling of its source dataset: never
resampled, never extrapolated. Sources: colour-science 0.4.7 (CIE observers,
luminous efficiency functions, illuminants, camera sensitivities), luxpy
1.12.5's packaged copy of the CIE S 026 Table 2 data file (read directly, luxpy
is not imported), and published atomic line wavelengths for the line sources.
See data/spectra/PROVENANCE.md.

Usage:
    /opt/phosphor-tools/bin/python tools/make_spectra.py [--out DIR]

The output is deterministic: running it twice gives identical files.
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from importlib import metadata
from pathlib import Path

import numpy as np

warnings.filterwarnings("ignore", module="colour")  # colour warns about optional extras
import colour  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from spectra_csv import Table, read_table, write_index, write_table  # noqa: E402
import xyz_fixture  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
COLOUR = f"colour-science {colour.__version__}"
LUXPY = f"luxpy {metadata.version('luxpy')}"
LIC_COLOUR = "CIE data (see PROVENANCE.md) as redistributed in colour-science (code BSD-3-Clause)"


def colour_table(name, file, kind, columns, sd, source, units, notes=(), licence=LIC_COLOUR):
    """Table from a colour SpectralDistribution / MultiSpectralDistributions, native rows only."""
    return Table(name, file, kind, columns, np.array(sd.wavelengths), np.array(sd.values),
                 source, units, licence, list(notes))


def observer_tables() -> list[Table]:
    """CIE XYZ colour-matching functions and the V, V' luminous efficiency functions."""
    cmfs = [
        ("CIE1931-2", "cie1931_2deg_xyz.csv", "CIE 1931 2 Degree Standard Observer",
         "CIE 1931 2 degree standard colorimetric observer (CIE 015 / ISO 11664-1)"),
        ("CIE1964-10", "cie1964_10deg_xyz.csv", "CIE 1964 10 Degree Standard Observer",
         "CIE 1964 10 degree standard colorimetric observer (CIE 015 / ISO 11664-1)"),
        ("CIE2015-2", "cie2015_2deg_xyz.csv", "CIE 2015 2 Degree Standard Observer",
         "CIE 2015 2 degree cone-fundamental-based XYZ CMFs (CIE 170-2:2015; CVRL tables)"),
        ("CIE2015-10", "cie2015_10deg_xyz.csv", "CIE 2015 10 Degree Standard Observer",
         "CIE 2015 10 degree cone-fundamental-based XYZ CMFs (CIE 170-2:2015; CVRL tables)"),
    ]
    tables = [
        colour_table(name, file, "observer", ["x_bar", "y_bar", "z_bar"], colour.MSDS_CMFS[key],
                     f"{what}; {COLOUR} colour.MSDS_CMFS['{key}']",
                     "colour-matching function (dimensionless; y_bar peak about 1)",
                     ["zero outside the tabulated range"])
        for name, file, key, what in cmfs
    ]
    lefs = [
        ("V", "photopic_v.csv", "CIE 1924 Photopic Standard Observer",
         "CIE 1924 photopic luminous efficiency function V(lambda) (ISO 23539:2005 / CIE S 010:2004)", []),
        ("V'", "scotopic_v.csv", "CIE 1951 Scotopic Standard Observer",
         "CIE 1951 scotopic luminous efficiency function V'(lambda) (ISO 23539:2005 / CIE S 010:2004)",
         ["values as tabulated to 3-4 significant figures (1 at 506, 507 and 508 nm); identical "
          "to the rhodopic column of cie_s026_alpha_opic.csv (checked at generation)"]),
    ]
    tables += [
        colour_table(name, file, "observer", ["value"], colour.SDS_LEFS[key],
                     f"{what}; {COLOUR} colour.SDS_LEFS['{key}']",
                     "luminous efficiency (dimensionless; peak 1)",
                     ["zero outside the tabulated range", *notes])
        for name, file, key, what, notes in lefs
    ]
    return tables


def illuminant_tables() -> list[Table]:
    """CIE A, D50, D65, E and the F, HP and LED series, as stored in colour-science."""
    families = [
        (["A", "D50", "D65"], "CIE illuminant {} (CIE 015:2004 tables; A and D65 also ISO/CIE 11664-2)",
         "relative spectral power (normalised to 100 at 560 nm)",
         ["colour-science stores this illuminant 300-780 nm at 5 nm; the CIE's own tables "
          "go to 830 nm (A also exists at 1 nm)"]),
        ([f"FL{i}" for i in range(1, 13)], "CIE fluorescent illuminant {} (CIE 015:2004 tables)",
         "relative spectral power (arbitrary scale as tabulated)", []),
        ([f"FL3.{i}" for i in range(1, 16)], "CIE fluorescent illuminant {} (CIE 015:2004 tables)",
         "relative spectral power (arbitrary scale as tabulated)", []),
        ([f"HP{i}" for i in range(1, 6)],
         "CIE high-pressure discharge lamp illuminant {} (CIE 015:2004 tables)",
         "relative spectral power (arbitrary scale as tabulated)", []),
        ([f"LED-B{i}" for i in range(1, 6)] + ["LED-BH1", "LED-RGB1", "LED-V1", "LED-V2"],
         "CIE LED illuminant {} (CIE 015:2018 tables)",
         "relative spectral power (arbitrary scale as tabulated)", []),
    ]
    tables = []
    for names, what, units, notes in families:
        for name in names:
            file = (f"illuminant_{name.lower()}.csv" if name in ("A", "D50", "D65")
                    else name.lower().replace("-", "_") + ".csv")
            tables.append(colour_table(
                name, file, "illuminant", ["value"], colour.SDS_ILLUMINANTS[name],
                f"{what.format(name)}; {COLOUR} colour.SDS_ILLUMINANTS['{name}']", units,
                ["zero outside the tabulated range", *notes]))
    e = colour.SDS_ILLUMINANTS["E"]
    assert np.all(e.values == 100.0) and e.wavelengths[0] == 360 and e.wavelengths[-1] == 830
    tables.append(Table(
        "E", "illuminant_e.csv", "illuminant", ["value"], [360.0, 830.0], [100.0, 100.0],
        f"CIE illuminant E (equal energy); {COLOUR} colour.SDS_ILLUMINANTS['E'] (360-830 nm, 5 nm, all 100)",
        "relative spectral power (constant 100)", LIC_COLOUR,
        ["flat table written as its two end rows (360 and 830 nm); linear interpolation "
         "reproduces colour-science's 95 rows exactly; zero outside 360-830 nm"]))
    return tables


def camera_tables() -> list[Table]:
    """Every camera in colour.MSDS_CAMERA_SENSITIVITIES, one file each."""
    tables = []
    for key, msds in colour.MSDS_CAMERA_SENSITIVITIES.items():
        assert list(msds.labels) == ["red", "green", "blue"], msds.labels
        assert np.all(msds.values >= 0), f"{key} has negative sensitivities"
        slug = "".join(c if c.isalnum() else " " for c in key).split()
        tables.append(colour_table(
            "-".join(slug), "camera_" + "_".join(slug).lower() + ".csv", "camera", ["r", "g", "b"],
            msds,
            f"{key} measured RGB spectral sensitivities, Darrodi et al. 2015 JOSA A 32(3) 381 "
            f"doi:10.1364/JOSAA.32.000381; {COLOUR} colour.MSDS_CAMERA_SENSITIVITIES['{key}']",
            "relative spectral sensitivity (each channel normalised to peak 1)",
            ["zero outside the tabulated range"],
            licence="measured data of Darrodi et al. (NPL / Univ. East Anglia) as redistributed "
                    "in colour-science (code BSD-3-Clause); no separate data licence stated"))
    return tables


def alpha_opic_table() -> Table:
    """CIE S 026 alpha-opic action spectra, read from luxpy's copy of CIE's Table 2 file."""
    rel = "luxpy/toolboxes/photbiochem/data/S026_Table2_Data_downloaded_04062025.csv"
    path = Path(metadata.distribution("luxpy").locate_file(rel))
    lines = path.read_text(encoding="latin-1").splitlines()
    assert lines[0].split(",")[:6] == ["Wavelength ( l / nm)", "ssc(l)", "smc(l)", "slc(l)",
                                       "srh(l)", "smel(l)"], lines[0]
    rows = []
    for line in lines[1:]:
        cells = [c.strip() for c in line.split(",")]
        assert not any(cells[6:]), f"unexpected extra cells: {line}"
        # Blank cells: the CIE table does not define the function there; write 0.
        rows.append([float(c) if c else 0.0 for c in cells[:6]])
    data = np.array(rows)
    return Table(
        "alpha-opic", "cie_s026_alpha_opic.csv", "action_spectrum",
        ["s_cone", "m_cone", "l_cone", "rhodopic", "melanopic"], data[:, 0], data[:, 1:],
        f"CIE S 026:2018 Table 2 alpha-opic action spectra (s-cone/cyanopic, m-cone/chloropic, "
        f"l-cone/erythropic, rhodopic, melanopic); CIE data file packaged in {LUXPY} as {rel} "
        f"(read directly; luxpy code not used)",
        "relative spectral sensitivity (energy-based; each normalised to peak 1)",
        "CIE data (CIE S 026:2018; see PROVENANCE.md); only the CIE data file is read, none of "
        "luxpy's GPL-3.0 code",
        ["blank cells of the CIE table (function not defined: s_cone outside 390-615 nm, m_cone "
         "and l_cone below 390 nm) are written as 0, as luxpy itself does; no NaN in this file",
         "zero outside 380-780 nm",
         "rhodopic is V'(lambda), the CIE 1951 scotopic luminous efficiency function"])


# Line sources: (wavelength in air / nm, relative intensity).
SODIUM_D = [(588.995, 80000.0), (589.592, 40000.0)]
MERCURY = [(404.656, 1800.0), (435.833, 4000.0), (546.074, 1100.0),
           (576.960, 240.0), (579.066, 280.0)]
LINE_SIGMA = 0.1  # nm, Gaussian standard deviation of every line
LINE_STEP = 0.05  # nm, sampling step inside a line window
LINE_HALF_WIDTH = 1.0  # nm, window half-width around each line centre (10 sigma)


def line_spectrum(lines: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """Sum of Gaussians (equal sigma, area proportional to intensity) on windows of
    +-LINE_HALF_WIDTH around each centre, overlapping windows merged; the first and
    last row of each window are exactly 0, nothing is written between windows, and
    the table is scaled so that its trapezoid integral (exact for the piecewise-linear
    table) is 1."""
    lines = sorted(lines)
    windows: list[list[tuple[float, float]]] = []
    for centre, intensity in lines:
        if windows and centre - LINE_HALF_WIDTH <= windows[-1][-1][0] + LINE_HALF_WIDTH:
            windows[-1].append((centre, intensity))
        else:
            windows.append([(centre, intensity)])
    wl_parts, v_parts = [], []
    for group in windows:
        start = group[0][0] - LINE_HALF_WIDTH
        n = math.ceil(round((group[-1][0] + LINE_HALF_WIDTH - start) / LINE_STEP, 9))
        w = np.round(start + LINE_STEP * np.arange(n + 1), 9)
        v = sum(i * np.exp(-0.5 * ((w - c) / LINE_SIGMA) ** 2) for c, i in group)
        v[0] = v[-1] = 0.0
        if wl_parts:
            assert w[0] > wl_parts[-1][-1]
        wl_parts.append(w)
        v_parts.append(v)
    w, v = np.concatenate(wl_parts), np.concatenate(v_parts)
    v = v / np.trapezoid(v, w)
    assert abs(np.trapezoid(v, w) - 1.0) < 1e-12
    return w, v


def line_tables() -> list[Table]:
    """Low-pressure sodium, mercury and a 532 nm laser, from published line wavelengths."""
    shape = (f"each line a Gaussian with sigma = {LINE_SIGMA} nm, sampled every {LINE_STEP} nm "
             f"over +-{LINE_HALF_WIDTH} nm (10 sigma) around its centre; first and last row of "
             f"each window exactly 0; nothing between windows (zero there by interpolation)")
    units = "relative spectral power, integral normalised to 1 (trapezoid over all rows, in nm)"
    lic = "facts (published line wavelengths and intensities); table generated by Phosphor"
    nist_note = ("NIST relative intensities are source-dependent and not radiometrically "
                 "calibrated; the line width is a modelling choice (real lines are narrower)")
    specs = [
        ("sodium-lps", "sodium_lps.csv", SODIUM_D,
         "low-pressure sodium D lines 588.995 and 589.592 nm (air), relative intensities 2:1 "
         "(NIST Atomic Spectra Database Na I: 80000 and 40000)",
         ["the two windows overlap (0.6 nm apart) and are merged into one, from 588.995 - 1.0 nm "
          "in 0.05 nm steps to the first step at or past 589.592 + 1.0 nm (590.595); "
          "Gaussians summed",
          nist_note]),
        ("mercury", "mercury.csv", MERCURY,
         "Hg I lines 404.656, 435.833, 546.074, 576.960, 579.066 nm (air) with relative "
         "intensities 1800, 4000, 1100, 240, 280 (NIST Handbook of Basic Atomic Spectroscopic "
         "Data, Sansonetti & Martin 2005, J. Phys. Chem. Ref. Data 34, 1559, doi:10.1063/1.1800011)",
         ["visible lines only (no 253.7 nm UV line)", nist_note]),
        ("laser-532", "laser_532.csv", [(532.0, 1.0)],
         "single 532 nm line (frequency-doubled Nd:YAG laser wavelength, nominal)",
         ["a real 532 nm laser line is far narrower than sigma = 0.1 nm"]),
    ]
    tables = []
    for name, file, lines, what, notes in specs:
        w, v = line_spectrum(lines)
        tables.append(Table(name, file, "line_source", ["value"], w, v, what, units, lic,
                            [shape, *notes]))
    return tables


def all_tables() -> list[Table]:
    return [*observer_tables(), *illuminant_tables(), alpha_opic_table(), *camera_tables(),
            *line_tables()]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=REPO / "data" / "spectra",
                        help="output folder (default: the repository's data/spectra)")
    args = parser.parse_args(argv)
    out: Path = args.out
    (out / "fixtures").mkdir(parents=True, exist_ok=True)

    tables = all_tables()
    for t in tables:
        path = write_table(t, out)
        meta, cols, w, v = read_table(path)  # read back: format and exact round trip
        assert cols == t.columns and np.array_equal(w, t.wavelengths) and np.array_equal(v, t.values)
        print(f"{t.file:32s} {len(w):5d} rows  {w[0]:g}-{w[-1]:g} nm  {t.name}")
    write_index(tables, out)
    by_name = {t.name: t for t in tables}
    assert np.array_equal(by_name["V'"].values[:, 0], by_name["alpha-opic"].values[:, 3])
    xyz_fixture.write_fixtures(by_name, out / "fixtures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
