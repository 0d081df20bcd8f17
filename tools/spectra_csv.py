"""Phosphor spectral CSV tables: the in-memory table, its writer and its checker.

The C++ reader depends on this format exactly:

    # name: <name>                 metadata comments, `# key: value`
    # source: ...
    # units: ...
    # licence: ...
    # note: ...                    (any number of notes)
    wavelength_nm,<col1>[,<col2>...]
    <wavelength>,<value>[,<value>...]

Numbers are written in plain positional decimal notation with the shortest
digits that read back to the identical float64 (never an exponent, never a
locale comma). Wavelengths are strictly increasing; values are finite and
non-negative.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

KINDS = ("illuminant", "observer", "action_spectrum", "camera", "reflectance", "line_source",
         "basis")


@dataclass
class Table:
    """One spectral table: user-facing name, file name, kind, and its rows."""

    name: str
    file: str
    kind: str
    columns: list[str]
    wavelengths: np.ndarray  # shape (n,)
    values: np.ndarray  # shape (n, len(columns))
    source: str
    units: str
    licence: str
    notes: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.wavelengths = np.asarray(self.wavelengths, dtype=np.float64)
        self.values = np.asarray(self.values, dtype=np.float64).reshape(len(self.wavelengths), -1)
        check_table(self)


def format_number(v: float) -> str:
    """Shortest positional decimal that round-trips to the same float64."""
    s = np.format_float_positional(float(v), unique=True, trim="-")
    assert float(s) == float(v), (s, v)
    return s


def check_table(t: Table) -> None:
    """Raise if the table breaks the format rules (see module docstring)."""
    where = f"{t.file} ({t.name})"
    assert t.kind in KINDS, f"{where}: bad kind {t.kind}"
    assert t.file == t.file.lower() and t.file.endswith(".csv"), f"{where}: bad file name"
    assert all(c.replace("_", "").isalnum() for c in t.columns), f"{where}: bad column name"
    assert t.values.shape == (len(t.wavelengths), len(t.columns)), f"{where}: shape"
    assert len(t.wavelengths) >= 2, f"{where}: fewer than 2 rows"
    assert np.all(np.isfinite(t.wavelengths)) and np.all(np.isfinite(t.values)), f"{where}: NaN/Inf"
    assert np.all(np.diff(t.wavelengths) > 0), f"{where}: wavelengths not strictly increasing"
    assert np.all(t.values >= 0), f"{where}: negative values"
    for key, text in [("source", t.source), ("units", t.units), ("licence", t.licence)]:
        assert text and "\n" not in text, f"{where}: empty or multi-line {key}"


def write_table(t: Table, out_dir: Path, generator: str = "tools/make_spectra.py") -> Path:
    """Write one table to out_dir/t.file; returns the path."""
    check_table(t)
    lines = [
        f"# name: {t.name}",
        f"# kind: {t.kind}",
        f"# source: {t.source}",
        f"# units: {t.units}",
        f"# licence: {t.licence}",
        f"# sampling: {describe_sampling(t.wavelengths)}",
    ]
    lines += [f"# note: {n}" for n in t.notes]
    lines.append(f"# generator: {generator} (do not edit by hand; see PROVENANCE.md)")
    lines.append(",".join(["wavelength_nm", *t.columns]))
    for w, row in zip(t.wavelengths, t.values):
        lines.append(",".join([format_number(w), *(format_number(v) for v in row)]))
    path = out_dir / t.file
    path.write_text("\n".join(lines) + "\n", encoding="utf-8", newline="\n")
    return path


def describe_sampling(w: np.ndarray) -> str:
    """'5 nm, 380-780 nm, 81 rows' or 'non-uniform, ... rows'."""
    steps = np.diff(w)
    span = f"{format_number(w[0])}-{format_number(w[-1])} nm, {len(w)} rows"
    if np.allclose(steps, steps[0], rtol=0, atol=1e-9):
        return f"uniform {format_number(round(steps[0], 9))} nm, {span}"
    return f"non-uniform, {span}"


def read_table(path: Path) -> tuple[dict[str, list[str]], list[str], np.ndarray, np.ndarray]:
    """Read a table back: (metadata, columns, wavelengths, values); checks the format."""
    meta: dict[str, list[str]] = {}
    header = None
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            assert header is None, f"{path}: comment after the header"
            key, sep, value = line[1:].strip().partition(": ")
            assert sep, f"{path}: comment is not '# key: value': {line}"
            meta.setdefault(key, []).append(value)
        elif header is None:
            header = line.split(",")
        else:
            rows.append([float(x) for x in line.split(",")])
    assert header and header[0] == "wavelength_nm", f"{path}: bad header {header}"
    for key in ("name", "source", "units", "licence"):
        assert key in meta, f"{path}: missing '# {key}:'"
    data = np.array(rows, dtype=np.float64)
    assert data.shape[1] == len(header), f"{path}: ragged rows"
    w, v = data[:, 0], data[:, 1:]
    assert np.all(np.diff(w) > 0) and np.all(v >= 0) and np.all(np.isfinite(data)), path
    assert not any(math.isnan(x) for x in data.ravel())
    return meta, header[1:], w, v


def write_index(tables: list[Table], out_dir: Path) -> Path:
    """data/spectra/index.csv: name,file,kind,columns (columns joined by ';')."""
    names = [t.name for t in tables]
    assert len(set(names)) == len(names), "duplicate table names"
    assert len({t.file for t in tables}) == len(tables), "duplicate file names"
    lines = ["name,file,kind,columns"]
    for t in tables:
        assert "," not in t.name and " " not in t.name, t.name
        lines.append(f"{t.name},{t.file},{t.kind},{';'.join(t.columns)}")
    path = out_dir / "index.csv"
    # Keep the rows of tables this script does not write (the transcribed
    # Cornell box reflectances, the srgb-basis of make_srgb_basis.py), so
    # regenerating never drops them.
    written = {t.file for t in tables}
    if path.exists():
        for row in path.read_text(encoding="utf-8").splitlines()[1:]:
            cells = row.split(",")
            if len(cells) == 4 and cells[1] not in written and (out_dir / cells[1]).exists():
                lines.append(row)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8", newline="\n")
    return path
