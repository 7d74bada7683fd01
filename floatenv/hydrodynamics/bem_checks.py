r"""Physics checks of a BEM database: relations the coefficients must satisfy whatever the hull.

Each check compares two quantities the BEM computed independently (different boundary-value
problems, or a limit the solution must reach), so that a wrong mesh, a wrong convention or a
wrong unit shows up even when floatenv's time and frequency domains agree with each other.

``long_wave_heave``
    As ω → 0 the heave excitation tends to the hydrostatic restoring of a wave of unit
    amplitude, :math:`X_3 \to \rho g A_{wp}` (the incident pressure becomes hydrostatic over
    the whole hull; Newman 1977 §6.17).  The finite-depth incident pressure differs from
    hydrostatic by a series in :math:`k^2` (in k in deep water), so
    :math:`\mathrm{Re}\,X_3` at the lowest three or four frequencies with kT ≤ 0.5 (and kh ≤ 1)
    is extrapolated to k = 0 (least squares in 1, k², k⁴; deep water 1, k, k²) and compared with
    :math:`\rho g A_{wp}` (the database's waterplane area, else :math:`C_{33}/\rho g`) within
    1 %; :math:`|\mathrm{Im}\,X_3|/|X_3|` at the lowest frequency must be below 5 %.
``haskind``
    The Haskind–Newman relation between the radiation damping and the excitation in all
    directions, in the form valid at any depth (Newman 1976, 1977 §6.19; Mei, Stiassnie &
    Yue 2005 §8.6):

    .. math::

        B_{jj}(\omega) = \frac{k}{8\pi\rho g\,c_g}\int_0^{2\pi}|X_j(\beta)|^2\,d\beta,
        \qquad c_g = \frac{\omega}{2k}\Big(1 + \frac{2kh}{\sinh 2kh}\Big)

    (deep water: :math:`\omega^3/(4\pi\rho g^3)\int|X_j|^2 d\beta`), with X per metre of wave
    amplitude.  It needs headings round the whole circle (gaps of at most 30°) and is
    evaluated by the periodic trapezoidal rule, which is exact for trigonometric polynomials
    of degree below the number N of headings.  The excitation of a hull whose plan fits in a
    circle of radius R has angular harmonics up to about kR (Jacobi–Anger expansion of the
    incident wave, :math:`e^{ikr\cos(\beta-\theta)} = \sum i^n J_n(kr) e^{in(\beta-\theta)}`,
    :math:`J_n(x)` falls off like an Airy function beyond :math:`n = x`, to about 1 % of its
    peak at :math:`n = x + 2x^{1/3}`), so :math:`|X|^2` has harmonics up to about
    :math:`x + 2x^{1/3}`, x = 2kR, and the rule (whose harmonics N and above alias) is exact
    to about 1 % while :math:`x + 2x^{1/3} \le N` (R: ``plan_radius_m`` of the database,
    about the centre of the plan; |X|² does not depend on that centre).  Beyond it the
    heading grid, not the BEM, decides the integral (on the 1 m SWATH with 24 headings
    above 11.5 rad/s; at 13.5–16 rad/s the rule is 15–50 % off); without ``plan_radius_m``
    the grid counts as resolved where every other heading (N/2) gives the same integral
    within 1 %.
    The relation must hold for every DOF whose damping matters, over the *energetic band*:
    where :math:`B_{jj} \ge 10\,\%` of its peak over the grid, the waves are resolved by the
    panels (wavelength ≥ 8 panel sizes at depth; ``resolution_m`` of the database settings)
    and the headings resolve |X|², with :math:`|B^{H}_{jj} - B_{jj}| \le 5\,\%` of the peak
    of :math:`B_{jj}` over the band.  The scale is the peak, not the local value, because
    between the interaction peaks of a multi-hull B passes through deep minima where a small
    absolute discretisation error is a large relative one (as for the mesh convergence,
    :func:`floatenv.hydrodynamics.bem.mesh_convergence`); the local relative error is
    reported too (``local_max_error``).  Constant panels make both sides of the relation
    first-order accurate in the panel size: on a truncated cylinder of radius R meshed by
    floatenv, the surge ratio is 0.954, 0.972, 0.986 for panels of 0.4, 0.2, 0.1 R.
``added_mass_limit``
    :math:`A(\omega) \to A_\infty` at high frequency, tested through causality: the added mass
    follows from the damping and :math:`A_\infty` (Ogilvie 1964; Kramers–Kronig),
    :math:`A(\omega) = A_\infty - \frac{1}{\omega}\int_0^\infty K(t)\sin\omega t\,dt`,
    :math:`K(t) = \frac{2}{\pi}\int_0^\infty B\cos\omega t\,d\omega`
    (:mod:`floatenv.hydrodynamics.radiation`, with its high-frequency tail of B).  Rebuilt so,
    A(ω) must match the BEM's on the upper half of the grid within 5 % of the spread
    :math:`\max|A - A_\infty|` (+1 % of :math:`A_\infty`), for every DOF whose added mass is
    not negligible: A∞ solved at ω = ∞ is then the limit the finite-frequency A(ω) reach.
    The transform needs B(ω) beyond the grid, which the tail of
    :func:`~floatenv.hydrodynamics.radiation.impulse_response` supplies; that is only known
    when B over the last five frequencies has decayed below 10 % of its peak, or decreases
    steadily *and* the rebuilt A(ω) does not depend on the tail's form: the exponential and
    the power-law tails of :func:`~floatenv.hydrodynamics.radiation.impulse_response`, both
    fitted to the same last samples, give A(ω) within the check's 5 % of the spread of each
    other (``tail_form_sensitivity``; a decay slower than ω^-1.5 gets no power tail, and so
    differs by the whole tail).  On the spars' surge and pitch, 39–87 % of their peak at ω_N,
    the two tails agree within 0.1–3.3 %; on oc4_semi's yaw, 51 % of its peak and decaying
    slower than ω^-1.5, they differ by 74 %.  For a DOF whose B is still above 10 % of its
    peak there and oscillates, or whose tail's form matters (the
    SWATH's twin-hull interaction resonances go on past its
    16 rad/s, kL = 26), the unknown tail alone changes A by up to
    :math:`\frac{B_{tail}}{\pi\omega}\ln\frac{\omega_N+\omega}{\omega_N-\omega}`, 10–30 % of
    the spread there, so the Ogilvie form cannot be applied; the check then takes the weaker
    *bracket* form: A∞ lies within the range of A(ω) over the upper half of the grid,
    widened by 5 % of the spread (the high-frequency A(ω) oscillate about A∞; a wrong sign,
    factor or unit of A∞ falls outside).  The form used is reported per DOF (``form``).

A failure raises :class:`DatabaseCheckError` naming the model and the check
(:func:`check_database`); :func:`database_report` returns every value.

Sources: J. N. Newman (1976), *The interaction of stationary vessels with regular waves*, 11th
Symp. Naval Hydrodynamics; J. N. Newman (1977), *Marine Hydrodynamics*, MIT Press, §6.17–6.19;
C. C. Mei, M. Stiassnie, D. K.-P. Yue (2005), *Theory and Applications of Ocean Surface Waves*,
World Scientific, §8.6.
"""

from __future__ import annotations

import json
import warnings
from typing import Any

import numpy as np

from floatenv.waves.dispersion import group_velocity, wavenumber

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
HASKIND_TOLERANCE = 0.05
LONG_WAVE_TOLERANCE = 0.01
ADDED_MASS_TOLERANCE = 0.05
MIN_KRAMERS_KRONIG_POINTS = 12
MAX_HEADING_GAP = np.radians(30.0)
DECAYED_FRACTION = 0.1
"""B(ω_N) below this fraction of its peak: the grid reaches the high-frequency regime."""
CHECKS = ("long_wave_heave", "haskind", "added_mass_limit")


class DatabaseCheckError(ValueError):
    """A BEM database failed a physics check; ``model`` and ``check`` name it."""

    def __init__(self, model: str, check: str, detail: str) -> None:
        super().__init__(f"model {model}: BEM database check '{check}' failed: {detail}")
        self.model = model
        self.check = check


def normalise(ds: Any) -> Any:
    """``ds`` with complex variables stored as a (re, im) ``complex`` axis (a file opened
    directly with xarray, as :func:`floatenv.hydrodynamics.bem.save_database` writes it)
    made complex, and the arrays in the dimension order the checks index by."""
    if "complex" in ds.dims:
        ds = ds.copy()
        for name in list(ds.data_vars):
            if "complex" in ds[name].dims:
                da = ds[name]
                ds[name] = da.sel(complex="re", drop=True) + 1j * da.sel(complex="im",
                                                                        drop=True)
        ds = ds.drop_vars("complex", errors="ignore")
    order = {"excitation_force": ("omega", "wave_direction", "influenced_dof"),
             "added_mass": ("omega", "influenced_dof", "radiating_dof"),
             "radiation_damping": ("omega", "influenced_dof", "radiating_dof"),
             "added_mass_inf": ("influenced_dof", "radiating_dof")}
    for name, dims in order.items():
        if name in ds and set(ds[name].dims) == set(dims):
            ds[name] = ds[name].transpose(*dims)
    return ds


def _attrs(ds: Any) -> tuple[float, float, float]:
    rho, g = float(ds.attrs.get("rho", 1025.0)), float(ds.attrs.get("g", 9.81))
    depth = float(ds.attrs.get("water_depth", np.inf))
    return rho, g, depth


def _omegas(ds: Any) -> tuple[np.ndarray, np.ndarray]:
    w = np.asarray(ds["omega"].values, float)
    rows = np.isfinite(w) & (w > 0)
    return w[rows], rows


def full_circle(ds: Any) -> tuple[np.ndarray, np.ndarray] | None:
    """Headings [rad] in [0, 2π) and excitation (ω, β, 6) if the grid closes round the circle
    with gaps of at most 30°; None otherwise."""
    if ds.sizes.get("wave_direction", 0) < 3 or "excitation_force" not in ds:
        return None
    _, rows = _omegas(ds)
    beta = np.mod(np.asarray(ds["wave_direction"].values, float), 2 * np.pi)
    order = np.argsort(beta)
    beta = beta[order]
    keep = np.r_[True, np.diff(beta) > 1e-9]
    beta = beta[keep]
    x = np.asarray(ds["excitation_force"].values)[rows][:, order][:, keep]
    if beta.size < 3:
        return None
    gaps = np.diff(np.r_[beta, beta[0] + 2 * np.pi])
    if gaps.max() > MAX_HEADING_GAP + 1e-9:
        return None
    return beta, x


def haskind_damping(ds: Any) -> np.ndarray | None:
    """B_jj [N·s/m, N·m·s/rad] from the excitation round the circle (see the module doc), or
    None without such a heading grid.  Shape (ω, 6)."""
    circle = full_circle(ds)
    if circle is None:
        return None
    beta, x = circle
    rho, g, depth = _attrs(ds)
    w, _ = _omegas(ds)
    k = wavenumber(w, depth)
    cg = group_velocity(w, depth)
    gaps = np.diff(np.r_[beta, beta[0] + 2 * np.pi])
    weights = 0.5 * (gaps + np.roll(gaps, 1))  # periodic trapezoidal rule
    integral = np.einsum("b,wbi->wi", weights, np.abs(x) ** 2)
    return (k / (8 * np.pi * rho * g * cg))[:, None] * integral


def headings_resolve(ds: Any) -> np.ndarray | None:
    """Mask (ω,) of the frequencies whose |X(β)|² the heading grid integrates to about 1 %
    (see the module doc: x + 2x^{1/3} ≤ N, x = 2kR, R = ``plan_radius_m``; without it, every
    other heading gives the same integral within 1 % for every DOF).  None without a full
    circle of headings."""
    circle = full_circle(ds)
    if circle is None:
        return None
    beta, x = circle
    w, _ = _omegas(ds)
    radius = float(ds.attrs.get("plan_radius_m", 0.0) or 0.0)
    if radius > 0.0:
        k = wavenumber(w, _attrs(ds)[2])
        x = 2.0 * k * radius
        return x + 2.0 * np.cbrt(x) <= beta.size
    power = np.abs(x) ** 2
    full = power.sum(1)
    if beta.size % 2 or np.ptp(np.diff(beta)) > 1e-9:
        return np.ones(len(w), bool)  # not an even uniform grid: no halving test
    half = 2.0 * power[:, ::2].sum(1)
    scale = np.maximum(full.max(0, keepdims=True) * 1e-6, full)
    return np.all(np.abs(half - full) <= 0.01 * scale, axis=1)


def _waterplane_area(ds: Any) -> float | None:
    rho, g, _ = _attrs(ds)
    if "waterplane_area" in ds:
        return float(ds["waterplane_area"])
    if "hydrostatic_stiffness" in ds:
        c33 = float(ds["hydrostatic_stiffness"].sel(influenced_dof="heave",
                                                    radiating_dof="heave"))
        return c33 / (rho * g)
    return None


def _long_wave(ds: Any) -> dict[str, Any]:
    rho, g, depth = _attrs(ds)
    a_wp = _waterplane_area(ds)
    w, rows = _omegas(ds)
    if a_wp is None or "excitation_force" not in ds or ds.sizes.get("wave_direction", 0) == 0:
        return {"ok": True, "skipped": True, "detail": "no waterplane area or no excitation"}
    x3 = np.asarray(ds["excitation_force"].sel(influenced_dof="heave").values)[rows][:, 0]
    k = wavenumber(w, depth)
    draft = float(ds.attrs.get("draft_m", 0.0)) or np.sqrt(a_wp)
    small = k * draft <= 0.5
    if np.isfinite(depth):
        small &= k * depth <= 1.0
    low = np.flatnonzero(small)[:4]
    if low.size < 3:
        return {"ok": True, "skipped": True,
                "detail": f"fewer than three frequencies with k T ≤ 0.5 (T = {draft:.3g} m)"}
    # the incident pressure departs from hydrostatic by a series in k² in finite depth
    # (cosh k(z + h)/cosh kh), in k in deep water (e^{kz}); diffraction adds O(k²)
    x = k[low]
    basis = np.column_stack([np.ones_like(x), x**2, x**4] if np.isfinite(depth) else
                            [np.ones_like(x), x, x**2])
    coef, *_ = np.linalg.lstsq(basis, x3[low].real, rcond=None)
    limit = float(coef[0])
    target = rho * g * a_wp
    err = abs(limit / target - 1.0) if target > 0 else abs(limit)
    phase = float(abs(x3[0].imag) / max(abs(x3[0]), 1e-300))
    ok = err <= LONG_WAVE_TOLERANCE and phase <= 0.05
    return {"ok": ok, "X3_limit_N_per_m": limit, "rho_g_Awp_N_per_m": target, "error": err,
            "X3_lowest_N_per_m": [float(x3[0].real), float(x3[0].imag)],
            "omega_lowest_rad_s": float(w[0]), "imaginary_fraction": phase,
            "detail": f"Re X3 extrapolated to ω = 0 is {limit:.6g} N/m against ρ g A_wp = "
                      f"{target:.6g} N/m ({100 * err:.3g} % off, allowed "
                      f"{100 * LONG_WAVE_TOLERANCE:g} %); |Im X3|/|X3| = {phase:.3g} at "
                      f"{w[0]:.3g} rad/s"}


def _energetic(ds: Any, b: np.ndarray) -> np.ndarray:
    """Mask (ω, 6) of the energetic band: B_jj ≥ 10 % of its peak, waves resolved."""
    w, _ = _omegas(ds)
    _, _, depth = _attrs(ds)
    try:
        size = float(json.loads(ds.attrs.get("settings", "{}")).get("resolution_m", 0.0))
    except (TypeError, ValueError):
        size = 0.0
    resolved = np.ones(len(w), bool)
    if size > 0:
        resolved = 2 * np.pi / wavenumber(w, depth) >= 8 * size
    peak = np.abs(b).max(0)
    return (b >= 0.1 * peak[None, :]) & resolved[:, None]


def _haskind(ds: Any) -> dict[str, Any]:
    hb = haskind_damping(ds)
    if hb is None:
        return {"ok": True, "skipped": True,
                "detail": "headings do not close round the circle (gaps ≤ 30°)"}
    _, rows = _omegas(ds)
    b = np.asarray(ds["radiation_damping"].values, float)[rows]
    bd = np.diagonal(b, axis1=1, axis2=2)
    # DOFs whose damping matters: at least 1e-3 of the largest of its kind (yaw of a body of
    # revolution radiates nothing)
    peak = np.abs(bd).max(0)
    scale = np.r_[np.full(3, peak[:3].max()), np.full(3, peak[3:].max())]
    active = peak > 1e-3 * scale
    resolved = headings_resolve(ds)
    band = _energetic(ds, bd) & active[None, :] & resolved[:, None]
    band_peak = np.where(band, np.abs(bd), 0.0).max(0)
    diff = np.abs(hb - bd)
    err = np.where(band, diff / np.maximum(band_peak, 1e-300)[None, :], 0.0)
    local = np.where(band, diff / np.maximum(np.abs(bd), 1e-300), 0.0)
    worst = np.unravel_index(int(np.argmax(err)), err.shape)
    w, _ = _omegas(ds)
    e = float(err[worst])
    per_dof = {DOFS[j]: float(err[:, j].max()) for j in range(6) if band[:, j].any()}
    unresolved = w[~resolved]
    return {"ok": e <= HASKIND_TOLERANCE and bool(band.any()), "error": e,
            "per_dof_max_error": per_dof, "band_points": int(band.sum()),
            "local_max_error": {DOFS[j]: float(local[:, j].max()) for j in range(6)
                                if band[:, j].any()},
            "headings_unresolved_from_rad_s": float(unresolved[0]) if unresolved.size
            else None,
            "detail": f"{DOFS[worst[1]]} at {w[worst[0]]:.4g} rad/s: B = {bd[worst]:.6g}, "
                      f"Haskind {hb[worst]:.6g} (off by {100 * e:.3g} % of the band's peak "
                      f"B, allowed {100 * HASKIND_TOLERANCE:g} % where B ≥ 10 % of its peak "
                      f"and the {len(full_circle(ds)[0])} headings resolve |X(β)|²)"}


def _decayed(b: np.ndarray) -> bool:
    """B over the last five frequencies below :data:`DECAYED_FRACTION` of its peak."""
    return bool(np.abs(b[-5:]).max() <= DECAYED_FRACTION * np.abs(b).max())


def _decreasing(b: np.ndarray) -> bool:
    """B of one sign and decreasing steadily over the last five frequencies."""
    end = b[-5:]
    return bool(np.all(np.sign(end) == np.sign(end[-1])) and np.all(np.diff(np.abs(end)) < 0))


def _ogilvie(w: np.ndarray, b: np.ndarray, t: np.ndarray, ainf: float,
             tail: str = "exponential") -> np.ndarray:
    """A(ω) rebuilt from B(ω) (with the fitted ``tail`` beyond ω_N) and A∞."""
    from floatenv.hydrodynamics.radiation import added_mass_from_kernel, impulse_response

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        kernel = impulse_response(w, b, t, tail=tail)
    return added_mass_from_kernel(kernel, t, w, ainf)


def _added_mass_limit(ds: Any) -> dict[str, Any]:
    if "added_mass_inf" not in ds:
        return {"ok": True, "skipped": True, "detail": "no A∞ in the database"}
    w, rows = _omegas(ds)
    if len(w) < MIN_KRAMERS_KRONIG_POINTS:
        return {"ok": True, "skipped": True,
                "detail": f"{len(w)} frequencies: too few for the Ogilvie transform "
                          f"(at least {MIN_KRAMERS_KRONIG_POINTS})"}
    a = np.diagonal(np.asarray(ds["added_mass"].values, float)[rows], axis1=1, axis2=2)
    b = np.diagonal(np.asarray(ds["radiation_damping"].values, float)[rows], axis1=1, axis2=2)
    ainf = np.diag(np.asarray(ds["added_mass_inf"].values, float))
    scale = np.abs(ainf)
    group = np.r_[np.full(3, scale[:3].max()), np.full(3, scale[3:].max())]
    active = scale > 1e-3 * group
    t = np.arange(0.0, 4 * 2 * np.pi / w[0], np.pi / (8 * w[-1]))
    upper = w >= np.median(w)
    errors, last, form, sensitivity = {}, {}, {}, {}
    for j in np.flatnonzero(active):
        spread = np.abs(a[:, j] - ainf[j]).max() + 0.01 * scale[j]
        last[DOFS[j]] = float((a[-1, j] - ainf[j]) / ainf[j])
        a_kk = _ogilvie(w, b[:, j], t, ainf[j])
        known = _decayed(b[:, j])
        if not known and _decreasing(b[:, j]):
            a_power = _ogilvie(w, b[:, j], t, ainf[j], tail="power")
            sensitivity[DOFS[j]] = float(np.abs(a_power - a_kk)[upper].max() / spread)
            known = sensitivity[DOFS[j]] <= ADDED_MASS_TOLERANCE
        if not known:
            # B has not decayed by ω_N and its tail is not determined by the grid, nor then
            # the Ogilvie transform; bracket form: distance of A∞ outside the range of the
            # upper half's A(ω)
            lo, hi = a[upper, j].min(), a[upper, j].max()
            errors[DOFS[j]] = float(max(lo - ainf[j], ainf[j] - hi, 0.0) / spread)
            form[DOFS[j]] = "bracket"
            continue
        errors[DOFS[j]] = float(np.abs(a_kk - a[:, j])[upper].max() / spread)
        form[DOFS[j]] = "ogilvie"
    worst = max(errors, key=errors.get) if errors else ""
    e = errors.get(worst, 0.0)
    how = ("A(ω) rebuilt from B(ω) and A∞ (Ogilvie) differs from the BEM's A(ω) by"
           if form.get(worst) == "ogilvie" else
           "B's tail beyond ω_N is unknown (no Ogilvie transform): A∞ lies outside the range "
           "of")
    return {"ok": e <= ADDED_MASS_TOLERANCE, "error": e, "per_dof_error": errors,
            "form": form, "tail_form_sensitivity": sensitivity,
            "A_last_minus_Ainf_relative": last,
            "detail": f"{worst}: {how} A(ω) on the upper half of the grid by {100 * e:.3g} % "
                      f"of its spread (allowed {100 * ADDED_MASS_TOLERANCE:g} %); "
                      f"A(ω_N)/A∞ − 1 = {last.get(worst, 0.0):.3g}"}


def database_report(ds: Any) -> dict[str, dict[str, Any]]:
    """Every physics check's values and verdict (see the module docstring).  ``ds`` as
    :func:`floatenv.hydrodynamics.bem.load_database` returns it, or the file opened with
    xarray (:func:`normalise`)."""
    ds = normalise(ds)
    return {"long_wave_heave": _long_wave(ds), "haskind": _haskind(ds),
            "added_mass_limit": _added_mass_limit(ds)}


def check_database(ds: Any, model: str, checks: tuple[str, ...] = CHECKS
                   ) -> dict[str, dict[str, Any]]:
    """:func:`database_report`, raising :class:`DatabaseCheckError` at the first failure."""
    report = database_report(ds)
    for name in checks:
        if not report[name]["ok"]:
            raise DatabaseCheckError(model, name, report[name]["detail"])
    return report
