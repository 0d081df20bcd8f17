"""CIE 1931 XYZ reference values of some built-in sources, for the C++ tests.

The C++ side computes, for a source S and the CMFs, each piecewise-linear
between its own samples and ZERO outside its own range, integrated exactly:

    X = k * integral(S * x_bar),   k = 100 / integral(S * y_bar)

(the colour of a perfect reflector lit by S, with Y = 100). Three files:

- xyz_reference.csv: colour-science's sd_to_XYZ(method="Integration") made to
  compute that same quantity (linear interpolation, zero extrapolation, a fine
  uniform grid), checked here against the exact integral to 2e-5 relative.
- xyz_reference_exact.csv: the exact integral itself (numpy; union of both
  tables' breakpoints, Simpson's rule per interval, exact for the piecewise-
  quadratic product).
- xyz_reference_colour_default.csv: for information only, colour-science's
  default sd_to_XYZ on its own 5 nm illuminant tables (ASTM E308 route, which
  extends tables as constants and sums at 5 nm); not the C++ quantity.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import colour
from colour import Extrapolator, LinearInterpolator, SpectralDistribution, SpectralShape
from colour.colorimetry import XYZ_ColourMatchingFunctions

from spectra_csv import Table, format_number

FIXTURE_SOURCES = ["D65", "A", "FL2", "FL11", "LED-B1", "sodium-lps", "mercury", "laser-532"]
OBSERVER = "CIE1931-2"
FINE_STEP = 0.01  # nm
TOLERANCE = 2e-5  # relative, colour Integration vs exact
ZERO_OUTSIDE = {"method": "Constant", "left": 0, "right": 0}
METHOD_COLOUR = (f"colour {colour.__version__} sd_to_XYZ Integration; linear interp; "
                 f"zero extrapolation; {FINE_STEP} nm")
METHOD_EXACT = "numpy exact piecewise-linear product integral (breakpoint union; Simpson per interval)"
METHOD_DEFAULT = (f"colour {colour.__version__} sd_to_XYZ default (ASTM E308; 5 nm data: 5 nm sum "
                  f"over 360-780 nm; lamp extended as constant outside its range)")


def exact_xyz(source: Table, cmfs: Table) -> np.ndarray:
    """Exact X, Y, Z (Y = 100) of two piecewise-linear tables, zero outside their ranges."""
    sw, sv = source.wavelengths, source.values[:, 0]
    cw, cv = cmfs.wavelengths, cmfs.values
    lo, hi = max(sw[0], cw[0]), min(sw[-1], cw[-1])
    assert lo < hi, f"{source.name} does not overlap {cmfs.name}"
    x = np.union1d(sw, cw)
    x = np.union1d(x[(x >= lo) & (x <= hi)], [lo, hi])

    def product(t: np.ndarray) -> np.ndarray:
        s = np.interp(t, sw, sv)
        return s[:, None] * np.column_stack([np.interp(t, cw, cv[:, j]) for j in range(3)])

    a, b = x[:-1], x[1:]
    integral = ((b - a)[:, None] * (product(a) + 4 * product((a + b) / 2) + product(b)) / 6).sum(0)
    return 100 * integral / integral[1]


def colour_integration_xyz(source: Table, cmfs: Table) -> np.ndarray:
    """colour.sd_to_XYZ(method="Integration") of the same quantity as exact_xyz.

    Both tables get a LinearInterpolator and a zero Extrapolator, and are
    evaluated through them on a uniform FINE_STEP grid over 360-830 nm. (We do
    not call SpectralDistribution.align(): in colour 0.4.7 its extrapolation
    step ignores the instance's extrapolator, and it clips the grid to the
    table's own start, which need not lie on the grid.) A perfect reflector is
    the `sd` and the lamp the `illuminant`, so Y = 100 for the lamp itself.
    """
    shape = SpectralShape(360, 830, FINE_STEP)
    w = shape.wavelengths
    lamp = SpectralDistribution(source.values[:, 0], source.wavelengths, name=source.name,
                                interpolator=LinearInterpolator, extrapolator=Extrapolator,
                                extrapolator_kwargs=ZERO_OUTSIDE)
    obs = XYZ_ColourMatchingFunctions(cmfs.values, cmfs.wavelengths, name=cmfs.name,
                                      labels=cmfs.columns, interpolator=LinearInterpolator,
                                      extrapolator=Extrapolator, extrapolator_kwargs=ZERO_OUTSIDE)
    lamp_fine = SpectralDistribution(lamp[w], w, name=source.name, interpolator=LinearInterpolator)
    obs_fine = XYZ_ColourMatchingFunctions(obs[w], w, name=cmfs.name, labels=cmfs.columns,
                                           interpolator=LinearInterpolator)
    reflector = colour.sd_ones(shape)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        xyz = colour.sd_to_XYZ(reflector, cmfs=obs_fine, illuminant=lamp_fine,
                               method="Integration", shape=shape)
    aligned = [str(c.message) for c in caught if "Align" in str(c.message)]
    assert not aligned, f"colour re-aligned data behind our back: {aligned}"
    return np.asarray(xyz, dtype=np.float64)


def colour_default_xyz(name: str) -> np.ndarray:
    """colour's default sd_to_XYZ: perfect reflector on the lamp's own shape, lamp as illuminant."""
    lamp = colour.SDS_ILLUMINANTS[name]
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return np.asarray(colour.sd_to_XYZ(colour.sd_ones(lamp.shape), cmfs=cmfs, illuminant=lamp))


def write_fixture(path: Path, rows: list[tuple[str, np.ndarray, str]], notes: list[str]) -> None:
    lines = [
        f"# name: {path.stem}",
        "# source: tools/make_spectra.py (xyz_fixture.py), from the tables in data/spectra",
        f"# units: CIE 1931 2 degree XYZ of a perfect reflector lit by the source, Y = 100; "
        f"x,y chromaticity",
        "# licence: derived from the tables it names (see PROVENANCE.md)",
        *[f"# note: {n}" for n in notes],
        "name,X,Y,Z,x,y,method",
    ]
    for name, xyz, method in rows:
        assert "," not in method
        x, y = xyz[:2] / xyz.sum()
        lines.append(",".join([name, *(format_number(v) for v in (*xyz, x, y)), method]))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8", newline="\n")


def write_fixtures(tables: dict[str, Table], out_dir: Path) -> None:
    cmfs = tables[OBSERVER]
    colour_rows, exact_rows, worst = [], [], 0.0
    for name in FIXTURE_SOURCES:
        exact = exact_xyz(tables[name], cmfs)
        via_colour = colour_integration_xyz(tables[name], cmfs)
        rel = np.abs(via_colour - exact) / np.abs(exact)
        assert np.all(rel < TOLERANCE), f"{name}: colour {via_colour} vs exact {exact} ({rel})"
        worst = max(worst, float(rel.max()))
        colour_rows.append((name, via_colour, METHOD_COLOUR))
        exact_rows.append((name, exact, METHOD_EXACT))
        print(f"XYZ {name:11s} {via_colour[0]:12.6f} {via_colour[1]:12.6f} {via_colour[2]:12.6f}"
              f"  rel. diff. to exact {rel.max():.1e}")
    common = [f"observer {OBSERVER} (cie1931_2deg_xyz.csv); source and CMFs each piecewise-linear "
              "between their own samples and zero outside their own range",
              "the method column uses ';' instead of ',' so it stays one CSV field"]
    check = (f"checked at generation: colour Integration and the exact integral agree to "
             f"{worst:.1e} relative (required < {TOLERANCE:g})")
    write_fixture(out_dir / "xyz_reference.csv", colour_rows, [*common, check])
    write_fixture(out_dir / "xyz_reference_exact.csv", exact_rows, [*common, check])
    default_rows = [(n, colour_default_xyz(n), METHOD_DEFAULT)
                    for n in FIXTURE_SOURCES if n in colour.SDS_ILLUMINANTS]
    write_fixture(out_dir / "xyz_reference_colour_default.csv", default_rows, [
        "FOR INFORMATION ONLY: colour-science's default sd_to_XYZ on its own 5 nm tables; "
        "not the quantity the C++ side computes",
        "line sources are absent: ASTM E308 accepts only 1/5/10/20 nm uniform data",
        "the method column uses ';' instead of ',' so it stays one CSV field"])
