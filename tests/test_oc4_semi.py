"""oc4_semi (OC4-DeepCwind): displacement, mass, mooring, heave plates and natural periods."""

from __future__ import annotations

import numpy as np
import pytest

from floatenv.analysis.decay import free_decay
from floatenv.analysis.linear import linearise
from floatenv.analysis.mooring import restoring_curve
from floatenv.models import build
from floatenv.models.oc4_semi import (
    DISPLACED_VOLUME,
    FAIRLEAD_DEPTH,
    PLATFORM_MASS,
    RNA_MASS,
    SEED,
    TOWER_MASS,
    mass_properties,
)

RHO, G = 1025.0, 9.81


@pytest.fixture(scope="module")
def oc4():
    return build("oc4_semi")


def test_mass_properties_parallel_axis():
    m, zg, inertia = mass_properties(True)
    assert m == pytest.approx(PLATFORM_MASS + TOWER_MASS + RNA_MASS)
    assert zg == pytest.approx((PLATFORM_MASS * -13.46 + TOWER_MASS * 48.8 + RNA_MASS * 89.55)
                               / m)
    m0, zg0, i0 = mass_properties(False)
    assert (m0, zg0) == (PLATFORM_MASS, -13.46) and i0[0] == 6.827e9
    assert inertia[0] > i0[0] and inertia[2] == i0[2]


def test_floats_at_the_design_draft_with_the_published_volume(oc4, make_sim):
    sim = make_sim(oc4)
    volume = sim.hydro.w0[2] / (RHO * G)
    assert volume == pytest.approx(DISPLACED_VOLUME, rel=1e-3)
    # the 20 m draft: body origin (12 m below SWL in the design pose) within 2 cm
    assert oc4.equilibrium_qpos[2] == pytest.approx(-12.0, abs=0.02)
    # buoyancy = weight + mooring pull of the three lines
    m = sim.model.body_subtreemass[0]
    fair = [sim.data.site_xpos[sim.model.site(f"fairlead_{k}").id][2] for k in (1, 2, 3)]
    assert np.allclose(fair, -FAIRLEAD_DEPTH, atol=0.03)
    assert RHO * volume > m


def test_mooring_stiffness_near_definition(oc4):
    curve = restoring_curve(oc4, "surge", np.array([-1.0, 0.0, 1.0]))
    k11 = -(curve["restoring_force_N"][2] - curve["restoring_force_N"][0]) / 2.0
    assert k11 == pytest.approx(SEED["mooring_stiffness"]["surge"], rel=0.03)


def test_heave_plates_carry_the_heave_added_mass(oc4, make_sim):
    sim = make_sim(oc4)
    a33 = sim.hydro.added_mass[2, 2]
    plates = 3 * RHO * 24.0**3 / 3  # three discs ρD³/3; the rest: pontoons and braces
    assert plates < a33 < 1.03 * plates
    assert a33 == pytest.approx(SEED["added_mass_wamit_kg"]["heave"], rel=0.05)
    without = build("oc4_semi", plate_cd=0.0)
    assert make_sim(without).hydro.added_mass[2, 2] == pytest.approx(a33)


def test_linearised_periods_against_published(oc4, make_sim):
    system = linearise(make_sim(oc4))
    m, k = np.diag(system.mass), np.diag(system.stiffness)
    periods = 2 * np.pi * np.sqrt(m / k)
    pub = SEED["natural_periods_s"]
    assert periods[2] == pytest.approx(pub["heave"], rel=0.03)
    assert periods[4] == pytest.approx(pub["pitch"], rel=0.06)
    assert periods[3] == pytest.approx(pub["roll"], rel=0.06)
    # the strip surge added mass is larger than WAMIT's: surge period ≈ 10 % long (README)
    assert periods[0] == pytest.approx(pub["surge"], rel=0.15) and periods[0] > pub["surge"]


@pytest.mark.slow
@pytest.mark.parametrize("dof,offset,duration,tol", [("heave", 1.0, 120.0, 0.03),
                                                     ("pitch", 0.035, 160.0, 0.06)])
def test_free_decay_periods(oc4, dof, offset, duration, tol):
    r = free_decay(oc4, dof, offset=offset, duration=duration)
    assert r.period_s == pytest.approx(SEED["natural_periods_s"][dof], rel=tol)


def test_potential_path_meshes_the_columns_and_keeps_the_slender_members(oc4):
    """hydrodynamics=potential: the columns and base columns form the
    BEM mesh, which passes the mesh checks (watertight, volumes, no duplicate or internal
    panel, its hydrostatics against floatenv's); they keep Morison drag only, while the 1.6 m
    pontoons and braces keep Froude–Krylov and Ca = 1."""
    pytest.importorskip("capytaine", reason="capytaine (optional 'bem' extra) not installed")
    from floatenv.hydrodynamics import bem, mesh_checks
    from floatenv.models.oc4_semi import BEM_GEOMS, bem_settings, potential_sidecar

    s = bem_settings()
    assert s.geoms == BEM_GEOMS
    body = bem.hull_mesh(oc4, s.geoms, s.resolution, omega_max=float(max(s.omegas)))
    report = mesh_checks.check_mesh(oc4, body, body.floatenv_surface,
                                    bem.hull_parts(oc4, s.geoms), s.resolution, s.geoms)
    assert all(r["ok"] for r in report.values())
    sidecar = potential_sidecar(oc4.hydro)
    for m in sidecar.members:
        meshed = m.geom in BEM_GEOMS
        assert (m.Ca == 0.0) == meshed and m.froude_krylov != meshed and m.Cd > 0, m.geom
    assert all(p.added_mass == "none" and p.Cd > 0 for p in sidecar.plates)
