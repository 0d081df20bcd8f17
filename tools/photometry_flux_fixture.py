#!/usr/bin/env python3
"""The independent flux of the example EULUMDAT files, for the C++ test
(tests/unit/photometry_files_test.cpp).

Reads each file with eulumdat-py (pyldt: its own parser and symmetry
expansion) and integrates with eulumdat-analysis (ldt_analysis.flux: the
CIE 190 zonal trapezoid over the C-plane mean), then scales cd/klm to lm by
the lamp flux. Neither shares code with Phosphor. Also prints the closed
form of the formula files (tools/make_photometry_examples.py).

    python3 -m venv /tmp/ldt && /tmp/ldt/bin/pip install eulumdat-py==1.0.0 eulumdat-analysis==1.4.0
    /tmp/ldt/bin/python tools/photometry_flux_fixture.py > data/photometry/independent-flux.json

Validation only: never imported by the renderer.
"""
import json
import os
import sys
from importlib.metadata import version

from ldt_analysis.flux import luminous_flux
from pyldt import LdtReader

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "photometry")
FILES = {"downlight.ldt": 1700.0}  # closed-form flux (lm)


def main():
    out = {
        "about": "flux of the example files by an independent reader and quadrature; "
                 "written by tools/photometry_flux_fixture.py",
        "tools": f"eulumdat-py {version('eulumdat-py')}, eulumdat-analysis {version('eulumdat-analysis')}",
        "files": {},
    }
    for name, closed in FILES.items():
        ldt = LdtReader.read(os.path.join(HERE, name))
        h = ldt.header
        per_klm = luminous_flux(ldt)
        lumens = per_klm * h.lamp_flux[0] * h.conv_factor / 1000.0
        scale = h.lamp_flux[0] * h.conv_factor / 1000.0
        # Intensities of pyldt's own symmetry expansion, one per quadrant,
        # so a wrong mirror in either reader shows.
        samples = []
        for c in (30.0, 135.0, 210.0, 285.0, 345.0):
            ci = h.c_angles.index(c)
            for g in (0.0, 22.5, 60.0, 120.0):
                samples.append([c, g, round(ldt.intensities[ci][h.g_angles.index(g)] * scale, 6)])
        out["files"][name] = {"flux_lm": round(lumens, 4), "closed_form_lm": closed,
                              "lamp_flux_lm": h.lamp_flux[0], "method": "CIE 190 zonal trapezoid",
                              "candela_samples": samples}
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
