#!/usr/bin/env python3
"""Prints the α-opic daylight efficacy ratios (DER: α-opic EDI over
illuminance) of CIE illuminants A and F12 computed by luxpy, an independent
implementation of CIE S 026, for tests/support/alpha_opic_fixtures.h.

luxpy 1.12.5 needs numpy 2.1 (its data are pickled with numpy 2; numpy 2.2+
breaks its CRI module at import), so it runs in its own venv:

    python3 -m venv /opt/luxpy-venv
    /opt/luxpy-venv/bin/pip install "numpy==2.1.3" "scipy>=1.14,<1.15" luxpy==1.12.5
    /opt/luxpy-venv/bin/python tools/alpha_opic_fixture.py

Only luxpy's results are used; none of its (GPL-3.0) code is copied.
"""

import numpy as np
import luxpy as lx
from luxpy.toolboxes import photbiochem as ph

ORDER = ["s-cone", "m-cone", "l-cone", "rod", "iprgc"]  # ours: s_cone m_cone l_cone rhodopic melanopic

for name in ["A", "F12"]:
    der = np.array(ph.spd_to_aopicDER(lx._CIE_ILLUMINANTS[name], cieobs="1931_2", sid_units="W/m2")).ravel()
    values = [der[ph._PHOTORECEPTORS.index(r)] for r in ORDER]
    print(f"{name}: " + ", ".join(f"{v:.6f}" for v in values))
