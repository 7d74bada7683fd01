"""The BEM path against published values of simple shapes, and the physics checks of
:mod:`floatenv.hydrodynamics.bem_checks` catching what they are for.

* A floating hemisphere in deep water, heaving: A. Hulme (1982), *The wave forces acting on a
  floating hemisphere undergoing forced periodic oscillations*, J. Fluid Mech. 121, 443–463,
  table of A33/(ρ ⅔πa³) and B33/(ρ ⅔πa³ ω) against Ka = ω²a/g (as tabulated in LHEEA's
  Hulme_Heaving_Sphere repository, ``comparison/HulmeResult.dat``).  Its heave excitation
  follows from the damping by Haskind's relation for an axisymmetric body in deep water,
  |X3|² = 2ρg³B33/ω³, exactly.  Constant panels converge as the first power of the panel size,
  so the solutions on two meshes are extrapolated to zero size (Richardson), then compared
  within 2 %.
* A vertical cylinder standing on the sea bed and piercing the surface, meshed from a
  cylinder part by floatenv's mesher: surge excitation against the closed form of
  R. C. MacCamy & R. A. Fuchs (1954), *Wave forces on piles: a diffraction theory*, Beach
  Erosion Board TM-69: |X1| = 4ρg tanh(kh) / (k² |H1'(kR)|), within 2 %.
"""

from __future__ import annotations

import numpy as np
import pytest

cpt = pytest.importorskip("capytaine", reason="capytaine (optional 'bem' extra) not installed")

from floatenv.hydrodynamics import bem, bem_checks  # noqa: E402
from floatenv.hydrodynamics import mesh as hm  # noqa: E402

RHO, G = 1000.0, 9.81

#: Hulme (1982): Ka → (A33/(ρ⅔πa³), B33/(ρ⅔πa³ω))
HULME = {0.5: (0.5861, 0.3391), 1.0: (0.4284, 0.2484)}


def hemisphere_body(n_theta: int, n_phi: int, radius: float = 1.0):
    """A floating hemisphere of revolution, its radius scaled so that the faceted volume is
    the hemisphere's (as floatenv's equal-area polygons do for cylinders)."""
    th = np.linspace(0.0, np.pi / 2, n_phi + 1)
    profile = np.column_stack([radius * np.sin(th), np.zeros_like(th), -radius * np.cos(th)])
    first = cpt.RotationSymmetricMesh.from_profile_points(profile, n_theta)
    scale = (2.0 / 3.0 * np.pi * radius**3 / first.merged().volume) ** (1.0 / 3.0)
    mesh = cpt.RotationSymmetricMesh.from_profile_points(profile * scale, n_theta)
    return cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0))


def hemisphere_heave(n_theta: int, n_phi: int, ka: np.ndarray) -> np.ndarray:
    """(A33, B33, |X3|) normalised as Hulme's table (|X3| by the Haskind value of his B)."""
    w = np.sqrt(ka * G)
    ds = bem.solve_body(hemisphere_body(n_theta, n_phi), w, np.array([0.0]), np.inf, RHO, G)
    mass = RHO * 2.0 / 3.0 * np.pi
    a = ds.added_mass.sel(influenced_dof="heave", radiating_dof="heave").values / mass
    b = ds.radiation_damping.sel(influenced_dof="heave", radiating_dof="heave").values / (
        mass * w)
    x = np.abs(ds.excitation_force.sel(influenced_dof="heave").values[:, 0])
    b_hulme = np.array([HULME[k][1] for k in ka]) * mass * w
    return np.array([a, b, x / np.sqrt(2 * RHO * G**3 * b_hulme / w**3)])


@pytest.mark.slow
def test_floating_hemisphere_against_hulme():
    """Extrapolated to zero panel size from 24×8 and 48×16 panels: A33, B33 and |X3| within
    2 % of Hulme's (seen: 0.1–0.6 %; the finer mesh alone is 1.9–2.4 % off)."""
    ka = np.array(sorted(HULME))
    coarse = hemisphere_heave(24, 8, ka)
    fine = hemisphere_heave(48, 16, ka)
    limit = 2.0 * fine - coarse  # first order in the panel size
    a_ref = np.array([HULME[k][0] for k in ka])
    b_ref = np.array([HULME[k][1] for k in ka])
    np.testing.assert_allclose(limit[0], a_ref, rtol=0.02)
    np.testing.assert_allclose(limit[1], b_ref, rtol=0.02)
    np.testing.assert_allclose(limit[2], 1.0, rtol=0.02)


def test_coarse_hemisphere_is_near_hulme():
    """One coarse mesh (192 panels, ≈ 4 s): within 5 % already, converging from above."""
    ka = np.array([0.5])
    out = hemisphere_heave(24, 8, ka)
    assert out[0, 0] == pytest.approx(HULME[0.5][0], rel=0.05) and out[0, 0] > HULME[0.5][0]
    assert out[1, 0] == pytest.approx(HULME[0.5][1], rel=0.05)
    assert out[2, 0] == pytest.approx(1.0, rel=0.05)


def test_bottom_mounted_cylinder_against_maccamy_fuchs():
    """floatenv's mesher on a pile of radius 1 m in 2 m of water (its bottom on the sea bed
    not meshed): surge excitation within 2 % of MacCamy & Fuchs at kR = 1 and 2 (seen
    0.4–1.1 %)."""
    from scipy.special import jvp, yvp

    radius, depth = 1.0, 2.0
    part = hm.Part("pile", "cylinder", np.array([0.0, 0.0, -0.5]), np.eye(3), 3.0, 2 * radius,
                  2 * radius)
    surface = hm.hull_surface([part], 0.25, depth)
    body = cpt.FloatingBody(mesh=hm.to_capytaine(surface, cpt),
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0))
    k = np.array([1.0, 2.0]) / radius
    w = np.sqrt(G * k * np.tanh(k * depth))
    ds = bem.solve_body(body, w, np.array([0.0]), depth, RHO, G)
    x1 = np.abs(ds.excitation_force.sel(influenced_dof="surge").values[:, 0])
    closed = 4 * RHO * G * np.tanh(k * depth) / (
        k**2 * np.hypot(jvp(1, k * radius), yvp(1, k * radius)))
    np.testing.assert_allclose(x1, closed, rtol=0.02)


def _synthetic(depth: float = np.inf) -> object:
    """A database obeying Haskind exactly: a heaving body with X3 = ρ g A (long-wave) and
    B33 from |X3|² (isotropic in β), the other DOFs with tiny excitation and damping."""
    import xarray as xr

    w = np.linspace(0.1, 2.0, 20)
    beta = np.radians(np.arange(-165.0, 180.1, 15.0))
    k = w**2 / G
    x = np.zeros((len(w), len(beta), 6), complex)
    x[:, :, 2] = (RHO * G * 10.0 * np.exp(-k * 2.0))[:, None]
    b = np.zeros((len(w), 6, 6))
    b[:, 2, 2] = k / (8 * np.pi * RHO * G * (G / (2 * w))) * 2 * np.pi * np.abs(x[:, 0, 2]) ** 2
    a = np.zeros((len(w), 6, 6))
    a[:, 2, 2] = 5e3
    dims = ("omega", "influenced_dof", "radiating_dof")
    dofs = list(bem_checks.DOFS)
    ds = xr.Dataset({"added_mass": (dims, a), "radiation_damping": (dims, b),
                     "excitation_force": (("omega", "wave_direction", "influenced_dof"), x),
                     "waterplane_area": 10.0},
                    coords={"omega": w, "wave_direction": beta, "influenced_dof": dofs,
                            "radiating_dof": dofs})
    ds.attrs.update(rho=RHO, g=G, water_depth=depth)
    return ds


def test_haskind_check_passes_a_consistent_database_and_catches_a_wrong_one():
    ds = _synthetic()
    report = bem_checks.database_report(ds)
    assert report["haskind"]["ok"] and report["haskind"]["error"] < 1e-9
    assert report["long_wave_heave"]["ok"]
    bad = ds.copy(deep=True)
    bad["radiation_damping"][:, 2, 2] *= 1.2  # e.g. a damping assembled with ρ of fresh water
    with pytest.raises(bem_checks.DatabaseCheckError,
                       match=r"model demo: BEM database check 'haskind' failed: heave"):
        bem_checks.check_database(bad, "demo")


def test_long_wave_check_catches_a_half_waterplane():
    """The issue-16 symptom: the heave excitation of a mesh that kept half its lid tends to
    half of ρ g A_wp."""
    ds = _synthetic()
    ds["excitation_force"][:, :, 2] *= 0.5
    with pytest.raises(bem_checks.DatabaseCheckError, match="'long_wave_heave' failed"):
        bem_checks.check_database(ds, "demo", ("long_wave_heave",))


def test_haskind_needs_the_full_circle():
    ds = _synthetic().isel(wave_direction=[11, 12, 13])
    assert bem_checks.database_report(ds)["haskind"]["skipped"]


def _two_sources(radius: float, plan_radius: float | None) -> object:
    """A database whose heave excitation is that of two equal sources 2R apart on the x axis,
    X(β) = X₀ (1 + e^{2ikR cos β})/2, with B33 from Haskind's relation integrated exactly:
    ∫|X|² dβ = π X₀² (1 + J₀(2kR)).  |X|² has harmonics up to 2kR."""
    from scipy.special import j0

    ds = _synthetic()
    w = ds.omega.values
    k = w**2 / G
    beta = ds.wave_direction.values
    x0 = RHO * G * 10.0
    x = ds.excitation_force.values.copy()
    x[:, :, 2] = x0 * (1 + np.exp(2j * k[:, None] * radius * np.cos(beta[None, :]))) / 2
    ds["excitation_force"] = (ds.excitation_force.dims, x)
    b = ds.radiation_damping.values.copy()
    b[:, 2, 2] = k / (8 * np.pi * RHO * G * (G / (2 * w))) * np.pi * x0**2 * (1 + j0(2 * k *
                                                                                  radius))
    ds["radiation_damping"] = (ds.radiation_damping.dims, b)
    if plan_radius is not None:
        ds.attrs["plan_radius_m"] = plan_radius
    return ds


def test_haskind_stops_where_the_headings_no_longer_resolve_the_excitation():
    """Sources 80 m apart (R = 40 m), 24 headings: from x + 2x^⅓ > 24, x = 2kR (ω ≈
    1.5 rad/s), the trapezoidal rule is 5 to tens of % off the exact integral.  With the plan
    radius the check leaves those frequencies out and passes; told the hull is small
    (R = 1 m) it evaluates them and fails; without the attribute the halving test (every
    other heading) finds them."""
    radius = 40.0
    ds = _two_sources(radius, radius)
    report = bem_checks.database_report(ds)["haskind"]
    assert report["ok"], report["detail"]
    w = ds.omega.values
    assert report["headings_unresolved_from_rad_s"] == pytest.approx(
        w[np.argmax(2 * w**2 / G * radius + 2 * np.cbrt(2 * w**2 / G * radius) > 24)])
    with pytest.raises(bem_checks.DatabaseCheckError, match="'haskind' failed: heave"):
        bem_checks.check_database(_two_sources(radius, 1.0), "demo", ("haskind",))
    fallback = bem_checks.database_report(_two_sources(radius, None))["haskind"]
    assert fallback["ok"] and fallback["headings_unresolved_from_rad_s"] <= \
        report["headings_unresolved_from_rad_s"]


def _heave_radiation(b33, a_inf: float = 5e3):
    """The synthetic database with heave damping ``b33(ω)``, A33(ω) = A∞ (1 + 0.2 sin 6ω)
    oscillating about ``a_inf``, and that A∞."""
    ds = _synthetic()
    w = ds.omega.values
    a = ds.added_mass.values.copy()
    b = ds.radiation_damping.values.copy()
    a[:, 2, 2] = a_inf * (1 + 0.2 * np.sin(6 * w))
    b[:, 2, 2] = b33(w)
    ds["added_mass"] = (ds.added_mass.dims, a)
    ds["radiation_damping"] = (ds.radiation_damping.dims, b)
    ainf = np.zeros((6, 6))
    ainf[2, 2] = a_inf
    ds["added_mass_inf"] = (("influenced_dof", "radiating_dof"), ainf)
    return ds


def _doubled_a_inf_fails(ds) -> None:
    ds["added_mass_inf"] = ds.added_mass_inf * 2
    with pytest.raises(bem_checks.DatabaseCheckError, match="'added_mass_limit' failed: heave"):
        bem_checks.check_database(ds, "demo", ("added_mass_limit",))


def test_added_mass_limit_bracket_form_when_the_damping_has_not_decayed():
    """B still oscillating at the last frequency (a twin hull's interaction resonances): the
    Ogilvie transform is not determined by the grid, so the check asks only that A∞ lies
    within the range of the upper half's A(ω); a doubled A∞ falls outside and fails."""
    ds = _heave_radiation(lambda w: 1e3 * (1.5 + np.sin(12 * w)))
    report = bem_checks.database_report(ds)["added_mass_limit"]
    assert report["ok"] and report["form"]["heave"] == "bracket"
    _doubled_a_inf_fails(ds)


def test_added_mass_limit_bracket_form_when_the_tail_form_matters():
    """B decreasing steadily at the last frequency but slowly (≈ ω^-0.4, as oc4_semi's yaw):
    the exponential tail and the power-law tail (none: slower than ω^-1.5) rebuild A(ω)
    differently, so the grid does not determine the transform and the check takes the
    bracket form; a doubled A∞ still fails it."""
    ds = _heave_radiation(lambda w: 1e3 * w / (1 + w**2) ** 0.7)
    b = ds.radiation_damping.values[:, 2, 2]
    assert np.all(np.diff(b[-5:]) < 0) and b[-1] > 0.5 * b.max()
    report = bem_checks.database_report(ds)["added_mass_limit"]
    assert report["tail_form_sensitivity"]["heave"] > bem_checks.ADDED_MASS_TOLERANCE
    assert report["ok"] and report["form"]["heave"] == "bracket"
    _doubled_a_inf_fails(ds)
