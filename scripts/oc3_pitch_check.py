"""OC3-Hywind pitch period, strip theory against the closed-mesh BEM database (issue 16).

Prints a markdown table: the added mass about the body origin at the pitch frequency, the
coupled natural periods of the linearised system with A∞ and with A(ω) at the period itself
(fixed point), and the free-decay period.  ``python scripts/oc3_pitch_check.py``
"""

from __future__ import annotations

import numpy as np

from floatenv.analysis.decay import free_decay
from floatenv.analysis.linear import linearise
from floatenv.models import build
from floatenv.simulation import Simulation

PITCH = 4


def pitch_period(mass: np.ndarray, stiffness: np.ndarray) -> float:
    """The natural period whose mode is mostly pitch [s]."""
    w2, modes = np.linalg.eig(np.linalg.solve(mass, stiffness))
    share = np.abs(modes[PITCH]) / np.linalg.norm(modes, axis=0)
    return float(2 * np.pi / np.sqrt(w2[int(np.argmax(share))].real))


def main() -> None:
    rows = []
    for hyd in ("strip", "potential"):
        built = build("oc3_hywind", hydrodynamics=hyd)
        lin = linearise(Simulation(built))
        t_linear = pitch_period(lin.mass, lin.stiffness)
        t_omega, a55 = t_linear, float("nan")
        if hyd == "potential":
            db = built.potential
            a_inf = db["added_mass_inf"].values
            for _ in range(20):  # A(ω) at the period it gives
                a = db["added_mass"].interp(omega=2 * np.pi / t_omega).values
                t_omega = pitch_period(lin.mass - a_inf + a, lin.stiffness)
            a55 = float(a[PITCH, PITCH])
        else:
            hm = next(t for t in Simulation(built).terms if type(t).__name__ == "HydroForceModel")
            a55 = float(hm._added_mass_matrix(hm._mean_frac)[PITCH, PITCH])
        decay = free_decay(built, "pitch").period_s
        rows.append((hyd, a55, t_linear, t_omega, decay))
    print("| hull model | A55 about the body origin [kg m²] | linear, A∞ [s] | linear, A(ω) "
          "[s] | free decay [s] |\n|---|---|---|---|---|")
    for hyd, a55, t0, t1, td in rows:
        print(f"| {hyd} | {a55:.4g} | {t0:.2f} | {t1:.2f} | {td:.2f} |")
    print(f"\nall linear periods (potential, A∞) [s]: {np.round(lin.natural_periods(), 2)}")


if __name__ == "__main__":
    main()
