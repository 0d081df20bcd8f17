"""Phosphor's spectra read in Python, for the Mitsuba comparison.

A Phosphor spectrum is a table: linear between its rows, exactly zero outside
them (docs/spectrum-csv.md). This module resolves every SPECTRUM form of
docs/scene-format.md that has a closed definition (built-in names, CSV files,
inline tables, constants, black bodies, scaling) into such a table, and
reproduces the photometric scaling of core/render/scene.cpp `emissionScale`.
RGB colours have no closed definition (Phosphor fits a smooth spectrum to
each): their tables are asked of Phosphor itself (`phosphor info FORM
--role ROLE --write-csv`), which writes the exact table it renders with.
"""

import csv
import json
import math
import os
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# K_m, the maximum luminous efficacy of photopic vision (lm/W), as in
# spectral/colorimetry.h.
K_M = 683.002
LAMBDA_MIN, LAMBDA_MAX = 360.0, 830.0  # the range of constants and black bodies


class Untranslatable(Exception):
    """A scene feature the translation cannot reproduce; names the scene key."""

    def __init__(self, key, reason):
        super().__init__(f"{key}: {reason}")
        self.key = key


@dataclass
class Table:
    wavelengths: np.ndarray  # nm, strictly increasing
    values: np.ndarray

    def scaled(self, s):
        return Table(self.wavelengths.copy(), self.values * s)

    def eval(self, lam):
        return np.interp(lam, self.wavelengths, self.values, left=0.0, right=0.0)

    def max(self):
        return float(np.max(self.values))


def integrate_product(a, b):
    """∫ a(λ) b(λ) dλ, exactly: on each interval of the union of both tables'
    wavelengths the product of two linear functions is a quadratic, which
    Simpson's rule integrates without error."""
    lo = max(a.wavelengths[0], b.wavelengths[0])
    hi = min(a.wavelengths[-1], b.wavelengths[-1])
    if not lo < hi:
        return 0.0
    x = np.union1d(a.wavelengths, b.wavelengths)
    x = np.union1d(x[(x > lo) & (x < hi)], [lo, hi])
    mid = 0.5 * (x[1:] + x[:-1])
    f = lambda t: a.eval(t) * b.eval(t)
    return float(np.sum((x[1:] - x[:-1]) / 6.0 * (f(x[:-1]) + 4.0 * f(mid) + f(x[1:]))))


def read_csv_table(path, column=None):
    """A spectrum CSV (docs/spectrum-csv.md): '#' comments, a header whose
    first column is wavelength_nm, then rows. Returns {column: Table}."""
    rows = []
    header = None
    with open(path, newline="", encoding="utf-8-sig") as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            cells = [c.strip() for c in next(csv.reader([s]))]
            if header is None:
                header = cells
                continue
            rows.append([float(c) for c in cells])
    data = np.array(rows, dtype=float)
    tables = {name: Table(data[:, 0].copy(), data[:, i + 1].copy()) for i, name in enumerate(header[1:])}
    if column is None:
        return tables
    if column not in tables:
        raise KeyError(f"{path}: no column '{column}' (columns: {', '.join(tables)})")
    return tables[column]


class Catalog:
    """data/spectra/index.csv: built-in names (matched without regard to case)."""

    def __init__(self, data_dir):
        self.dir = Path(data_dir) / "spectra"
        self.entries = {}
        with open(self.dir / "index.csv", newline="") as f:
            for row in csv.DictReader(f):
                self.entries[row["name"].lower()] = row

    def columns(self, name):
        e = self.entries[name.lower()]
        tables = read_csv_table(self.dir / e["file"])
        return [tables[c] for c in e["columns"].split(";")]

    def single(self, name):
        cols = self.columns(name)
        if len(cols) != 1:
            raise KeyError(f"built-in '{name}' has {len(cols)} columns")
        return cols[0]

    def __contains__(self, name):
        return name.lower() in self.entries


def blackbody(temperature):
    """Planck's law tabulated every 0.5 nm over 360-830 nm, peak 1
    (docs/scene-format.md, Black bodies; CODATA 2018 constants)."""
    h, c, k = 6.62607015e-34, 299792458.0, 1.380649e-23
    lam = np.linspace(LAMBDA_MIN, LAMBDA_MAX, 941)
    m = lam * 1e-9
    b = 2.0 * h * c * c / m**5 / np.expm1(h * c / (m * k * temperature))
    return Table(lam, b / b.max())


def default_phosphor():
    """The phosphor binary that fits RGB colours: $PHOSPHOR, else build/bin/phosphor."""
    return os.environ.get("PHOSPHOR", str(Path(__file__).resolve().parent.parent / "build" / "bin" / "phosphor"))


def phosphor_table(phosphor, value, role, key):
    """The table Phosphor renders with for a spectrum form (an RGB colour)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "spectrum.csv"
        cmd = [phosphor, "info", json.dumps(value), "--role", role, "--write-csv", str(out)]
        try:
            run = subprocess.run(cmd, capture_output=True, text=True)
        except OSError as e:
            raise Untranslatable(key, f"an RGB colour needs Phosphor's fit, but {phosphor} cannot run ({e}); "
                                      "set PHOSPHOR to the binary") from None
        if run.returncode != 0:
            raise Untranslatable(key, f"phosphor info refused it: {run.stderr.strip()}")
        return next(iter(read_csv_table(out).values()))


class SpectrumResolver:
    def __init__(self, catalog, scene_dir, phosphor=None):
        self.catalog = catalog
        self.scene_dir = Path(scene_dir)
        self.phosphor = phosphor or default_phosphor()

    def resolve(self, value, key, role="reflectance"):
        """role: "reflectance" or "emission" (what an RGB colour means)."""
        if isinstance(value, bool):
            raise Untranslatable(key, "a boolean is not a spectrum")
        if isinstance(value, (int, float)):
            return Table(np.array([LAMBDA_MIN, LAMBDA_MAX]), np.array([float(value)] * 2))
        if isinstance(value, str):
            if value.lower().endswith(".csv"):
                tables = read_csv_table(self._path(value))
                if len(tables) != 1:
                    raise Untranslatable(key, f"'{value}' has several columns; name one with {{\"file\", \"column\"}}")
                return next(iter(tables.values()))
            if value not in self.catalog:
                raise Untranslatable(key, f"unknown built-in spectrum '{value}'")
            return self.catalog.single(value)
        if isinstance(value, list):
            rows = np.array(value, dtype=float)
            return Table(rows[:, 0].copy(), rows[:, 1].copy())
        if isinstance(value, dict):
            if set(value) == {"file", "column"}:
                return read_csv_table(self._path(value["file"]), value["column"])
            if set(value) == {"spectrum", "scale"}:
                return self.resolve(value["spectrum"], key + ".spectrum", role).scaled(float(value["scale"]))
            if set(value) == {"blackbody"}:
                return blackbody(float(value["blackbody"]))
            if set(value) == {"rgb"}:
                return phosphor_table(self.phosphor, value, role, key)
        raise Untranslatable(key, f"spectrum form not translated: {value!r}")

    def _path(self, name):
        p = Path(name)
        return p if p.is_absolute() else self.scene_dir / p


def emission_scale(amount_key, amount, spectrum, photopic, area_factor):
    """The factor Phosphor multiplies an emission table by (core/render/scene.cpp
    `emissionScale`): radiometric `scale` as given; photometric amounts
    divided by K_m ∫ S V dλ (and, for flux, by the light's power factor:
    π A per emitting face of an area light, 4π for a point light)."""
    if amount_key == "scale":
        return amount
    luminous = K_M * integrate_product(spectrum, photopic)
    if not luminous > 0.0:
        raise ValueError("emission spectrum has no visible content")
    if amount_key == "flux_lm":
        return amount / (luminous * area_factor)
    if amount_key in ("luminance", "intensity_cd"):
        return amount / luminous
    raise ValueError(f"unknown emission amount '{amount_key}'")


def point_light_factor():
    return 4.0 * math.pi
