"""Haskind check of oc4_semi's column mesh against the panel size, at the two frequencies where
the shipped-database run fails it (models/oc4_semi/README.md).

    python scripts/oc4_haskind_convergence.py [OUT.json]

Solves the radiation and diffraction problems of the columns (``oc4_semi.BEM_GEOMS``) at
1.25 and 1.3 rad/s on the database's 24 headings with 2, 1.5 and 1.25 m panels (≈ 4 min on
one core) and prints B33 and the Haskind damping from the excitation, in % of the peak B33 of
the full 2 m grid (the check's measure, 7.18e5 N·s/m)."""

from __future__ import annotations

import json
import sys
import time

from floatenv.hydrodynamics import bem_checks
from floatenv.hydrodynamics.bem import run_bem
from floatenv.models import oc4_semi

OMEGAS = (1.25, 1.3)  # rad/s
RESOLUTIONS = (2.0, 1.5, 1.25)  # m
PEAK_B33 = 7.181e5  # N·s/m, at 1.275 rad/s on the 2 m grid


def main() -> None:
    built, settings = oc4_semi.bem_reference(), oc4_semi.bem_settings()
    out = {}
    for size in RESOLUTIONS:
        start = time.perf_counter()
        ds = run_bem(built, OMEGAS, settings.headings, size, geoms=settings.geoms,
                     check=False, progress=False)
        b33 = ds.radiation_damping.values[:, 2, 2]
        haskind = bem_checks.haskind_damping(ds)[:, 2]
        off = 100 * (haskind - b33) / PEAK_B33
        out[str(size)] = {"panels": int(ds.attrs["n_panels"]),
                          "seconds": time.perf_counter() - start, "omega_rad_s": list(OMEGAS),
                          "B33": b33.tolist(), "haskind33": haskind.tolist(),
                          "off_percent_of_peak": off.tolist()}
        cells = [f"{o:.2f} % at {w:g} rad/s" for o, w in zip(off, OMEGAS, strict=True)]
        print(f"{size:g} m, {out[str(size)]['panels']} panels: Haskind − B33 = "
              + ", ".join(cells), flush=True)
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
