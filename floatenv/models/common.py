"""Steps shared by model builders — static equilibrium, damping from damping ratios — and the
declarative builder of user models: MJCF + hydrodynamic sidecar (:func:`sidecar_model`)."""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from floatenv.hydrodynamics.forces import HydroForceModel, apply_added_mass
from floatenv.hydrodynamics.spec import (
    DOF_NAMES,
    BemSpec,
    HydroSpec,
    PlatformSpec,
    load_model_sidecar,
)
from floatenv.models.registry import BuiltModel, Param
from floatenv.statics import StaticProbe, StaticsError, equilibrium
from floatenv.waves import SeaState


def finish_model(*, name: str, params: dict, model: mujoco.MjModel, hydro: HydroSpec,
                 depth: float, body: str, motion_point: np.ndarray, lines: tuple[str, ...] = (),
                 seed: dict | None = None, catenary_lines: tuple = (),
                 spec: mujoco.MjSpec | None = None) -> BuiltModel:
    """Find the static equilibrium and wrap everything in a BuiltModel (``spec``: the MjSpec
    ``model`` was compiled from)."""
    qpos = solve_equilibrium(model, hydro, depth, catenary_lines=catenary_lines)
    return BuiltModel(name=name, params=params, model=model, hydro=hydro, depth=depth,
                      motion_point=motion_point, body=body, seed=seed or {}, lines=lines,
                      equilibrium_qpos=qpos, catenary_lines=tuple(catenary_lines), spec=spec)


def solve_equilibrium(model: mujoco.MjModel, hydro: HydroSpec, depth: float,
                      tol: float = 1e-7, max_iter: int = 30,
                      catenary_lines: tuple = ()) -> np.ndarray:
    """Newton iteration on heave, roll and pitch until weight, buoyancy and lines balance
    (:func:`floatenv.statics.equilibrium`, the Jacobian refreshed at every iterate).

    Uses nonlinear (column) hydrostatics in still water and returns the equilibrium ``qpos``.
    For a free joint it also becomes ``model.qpos0`` (so ``mj_resetData`` starts there); slide
    and hinge joints measure from ``qpos0``, so theirs stays the design pose.
    Raises ValueError if the body cannot float (e.g. heavier than its displacement).
    """
    still = hydro.with_settings(hydrostatics="nonlinear", kinematics="instantaneous",
                               drag=False, froude_krylov=False)
    force_model = HydroForceModel(model, replace(still, linear_damping=np.zeros((6, 6)),
                                                 quadratic_damping=np.zeros((6, 6))),
                                  SeaState.still(depth))
    armature = model.dof_armature.copy()
    data = mujoco.MjData(model)
    apply_added_mass(model, force_model, data)
    mujoco.mj_forward(model, data)
    force_model.set_reference(model, data)
    terms = [force_model]
    if catenary_lines:
        from floatenv.mooring.quasistatic import QuasiStaticMooring

        terms.append(QuasiStaticMooring(model, list(catenary_lines), "direct"))
    probe = StaticProbe(model, data, force_model.dofs, terms)
    # heave, roll, pitch: the DOFs with hydrostatic stiffness
    free = [i for i, k in enumerate(force_model.axes) if k in (2, 3, 4)]
    try:
        equilibrium_qpos = equilibrium(
            probe, data.qpos.copy(), free=free, step_tolerance=0.0,
            force_tolerance=tol * max(1.0, model.body_subtreemass[0] * 9.81),
            iterations=max_iter, max_step=0.1 * depth, refresh=True, fd_step=1e-6)
    except StaticsError as err:
        raise ValueError(f"body {hydro.body!r} found no floating equilibrium: {err}: check "
                         f"mass, displacement and mooring") from None
    finally:
        model.dof_armature[:] = armature
        mujoco.mj_setConst(model, mujoco.MjData(model))
    data.qpos[:] = equilibrium_qpos
    mujoco.mj_kinematics(model, data)
    if data.xpos[force_model.body_id][2] < -depth:
        raise ValueError(f"body {hydro.body!r} sinks below the sea bed ({depth} m): its mass "
                         f"exceeds its displacement")
    if force_model.free:
        model.qpos0[:] = equilibrium_qpos
    return equilibrium_qpos


def linear_damping_from_ratios(built: BuiltModel, ratios: dict[str, float]) -> BuiltModel:
    """Add diagonal linear damping B_ii = 2 ζ_i √(K_ii M_ii) for the given DOFs.

    M and K come from the model linearised in still water (added mass included; the force
    terms of :func:`floatenv.loads.make_terms` on a scratch model).  For roll and pitch the
    inertia is reduced by the coupling to an unrestrained sway/surge (Schur complement), so
    that ζ is the damping ratio of the mode a free-decay test excites.
    """
    from floatenv.loads import make_terms

    model = copy.copy(built.model)
    hydro, terms = make_terms(built, model, SeaState.still(built.depth))
    data = mujoco.MjData(model)
    built.reset(model, data)
    qpos = data.qpos.copy()
    stiffness = StaticProbe(model, data, hydro.dofs, terms).stiffness(qpos)
    built.reset(model, data)
    mujoco.mj_fwdPosition(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    axes = list(hydro.axes)
    mass = full[np.ix_(hydro.dofs, hydro.dofs)] + hydro.residual_added_mass[np.ix_(axes, axes)]
    b = np.array(built.hydro.linear_damping, float)
    for name, zeta in ratios.items():
        i = axes.index(DOF_NAMES.index(name))
        m, k = mass[i, i], stiffness[i, i]
        partner = {"roll": "sway", "pitch": "surge"}.get(name)
        c = axes.index(DOF_NAMES.index(partner)) if partner and DOF_NAMES.index(partner) in axes \
            else None
        if c is not None and abs(stiffness[c, c]) < 1e-9 * k:
            m -= mass[i, c] * mass[c, i] / mass[c, c]
        if k <= 0:
            raise ValueError(f"{built.name}: {name} has no restoring stiffness, a damping ratio "
                             f"is undefined")
        axis = DOF_NAMES.index(name)
        b[axis, axis] += 2.0 * zeta * np.sqrt(k * m)
    built.hydro = replace(built.hydro, linear_damping=b)
    built.notes.append("linear damping from ratios " + ", ".join(f"{k} ζ={v:.3f}"
                                                                for k, v in ratios.items()))
    return built


# --------------------------------------------------------------- user models from the sidecar
def sidecar_model(name: str, xml: Path, sidecar: Path, module: Any = None
                  ) -> tuple[str, tuple[Param, ...], str, str, Callable[..., BuiltModel]]:
    """(name, params, summary, source, builder) of the user model ``xml`` + ``sidecar``
    (``docs/new_platform.md``): everything comes from the MJCF and the sidecar's blocks —
    depth, mooring lines, BEM settings, damping ratios — so a platform without custom physics
    needs no Python.

    ``module`` is the model's optional Python builder module: its ``PARAMS`` (a tuple of
    :class:`Param`) are added to the model's parameters, and its
    ``customise(spec, hydro, **params)`` edits the ``MjSpec`` (and may return a changed
    :class:`HydroSpec`) before compilation.  The sidecar is read now (errors surface at
    registration) and again at every build (edits take effect).
    """
    hydro, platform = load_model_sidecar(sidecar)
    own = tuple(getattr(module, "PARAMS", ()) or ())
    customise = getattr(module, "customise", None)
    if module is not None and customise is None and not own:
        raise ValueError(f"{module.__file__}: a user model's Python file registers a builder "
                         f"with floatenv.models.register_model, or defines customise(spec, "
                         f"hydro, **params) (and PARAMS)")
    params = _sidecar_params(hydro, platform)
    clash = {p.name for p in own} & {p.name for p in params}
    if clash:
        raise ValueError(f"{module.__file__}: PARAMS {sorted(clash)} clash with the sidecar "
                         f"model's own parameters")
    params += own

    def builder(**values: Any) -> BuiltModel:
        return build_sidecar_model(name, xml, sidecar, values, customise,
                                   tuple(p.name for p in own))

    summary = platform.summary or getattr(module, "SUMMARY", "") or f"user model in {xml.parent}"
    source = platform.source or getattr(module, "SOURCE", "") or str(sidecar)
    return name, params, summary, source, builder


def _sidecar_params(hydro: HydroSpec, platform: PlatformSpec) -> tuple[Param, ...]:
    """The parameters every sidecar model has (defaults from the sidecar)."""
    bem = platform.bem
    params = [
        Param("hydrostatics", hydro.settings.hydrostatics, "", "linear | nonlinear "
              "(instantaneous wetted surface)", choices=("linear", "nonlinear")),
        Param("hydrodynamics", bem.hydrodynamics if bem else "strip", "", "strip (Morison) | "
              "potential (BEM database cached in the model's bem/, computed by `floatenv bem` "
              "or on first use)", choices=("strip", "potential")),
        Param("radiation", bem.radiation if bem else "state_space", "", "radiation memory "
              "(hydrodynamics=potential): state_space | convolution",
              choices=("state_space", "convolution")),
    ]
    if platform.mooring and any(line.kind == "catenary" for line in platform.mooring.lines):
        params.append(Param("mooring_method", platform.mooring.method, "", "catenary lines: "
                            "table (bicubic) | direct (Newton solve)",
                            choices=("table", "direct")))
    return tuple(params)


def build_sidecar_model(name: str, xml: Path, sidecar: Path, values: dict,
                        customise: Callable | None = None,
                        own: tuple[str, ...] = ()) -> BuiltModel:
    """Build a sidecar model (:func:`sidecar_model`) with validated parameter ``values``."""
    hydro, platform = load_model_sidecar(sidecar)
    spec = mujoco.MjSpec.from_file(str(xml))
    if customise is not None:
        changed = customise(spec, hydro, **{k: values[k] for k in own})
        if isinstance(changed, HydroSpec):
            hydro = changed
    if spec.body(hydro.body) is None:
        raise ValueError(f"{sidecar}: body {hydro.body!r} is not a body of {xml.name}")
    tendons, catenary = _add_mooring(spec, hydro.body, platform, where=str(sidecar))
    try:
        model = spec.compile()
    except ValueError as err:
        raise ValueError(f"{xml}: MuJoCo cannot compile it: {err}") from None
    hydro = hydro.with_settings(hydrostatics=values["hydrostatics"])
    potential = values["hydrodynamics"] == "potential"
    if potential:  # BEM gives added mass and excitation: the members keep Morison drag only
        hydro = replace(hydro,
                        members=tuple(replace(m, Ca=0.0, Ca2=None if m.Ca2 is None else 0.0,
                                              froude_krylov=False) for m in hydro.members),
                        plates=tuple(replace(p, added_mass="none") for p in hydro.plates))
    built = finish_model(spec=spec, name=name, params=dict(values), model=model, hydro=hydro,
                         depth=platform.depth, body=hydro.body,
                         motion_point=_motion_point(model, hydro.body, platform.motion_point,
                                                    str(sidecar)),
                         lines=tendons, seed=dict(platform.published), catenary_lines=catenary)
    built.directory = xml.parent
    if platform.bem is not None:
        fixed = {"omegas": platform.bem.omegas, "headings": platform.bem.headings,
                 "resolution": platform.bem.resolution}
        built.bem_settings = {k: v for k, v in fixed.items() if v is not None}
    if "mooring_method" in values:
        built.mooring_method = values["mooring_method"]
    if potential:
        built.potential = potential_database(built, platform.bem or BemSpec())
        built.radiation = values["radiation"]
    if platform.damping_ratios:
        built = linear_damping_from_ratios(built, platform.damping_ratios)
    mass = float(model.body_subtreemass[model.body(hydro.body).id])
    built.notes += [f"user model {name}: {xml.name} + {sidecar.name} in {xml.parent}",
                    f"mass {mass:.6g} kg, depth {platform.depth:g} m, {len(tendons)} tendon and "
                    f"{len(catenary)} catenary line(s), hydrodynamics {values['hydrodynamics']}"]
    return built


def _motion_point(model: mujoco.MjModel, body: str, given: Any, where: str) -> np.ndarray:
    """Body-frame motion point: the body's centre of mass, a site of the body, or a point."""
    bid = model.body(body).id
    if given is None:
        return model.body_ipos[bid].copy()
    if isinstance(given, str):
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, given)
        if sid < 0 or model.site_bodyid[sid] != bid:
            raise ValueError(f"{where}: motion_point {given!r} is not a site of body {body!r}")
        return model.site_pos[sid].copy()
    return np.asarray(given, float)


def _add_mooring(spec: mujoco.MjSpec, body: str, platform: PlatformSpec,
                 where: str) -> tuple[tuple[str, ...], tuple]:
    """Add the sidecar's lines to ``spec``: fairlead and anchor sites where points are given,
    MuJoCo spatial tendons for ``tendon`` lines; return (tendon names, catenary lines)."""
    if platform.mooring is None:
        return (), ()
    from floatenv.mooring.catenary import Segment
    from floatenv.mooring.quasistatic import CatenaryLine

    try:
        design = spec.compile()  # the design pose: world frame → body frame for given points
    except ValueError as err:
        raise ValueError(f"{where}: the MJCF does not compile: {err}") from None
    data = mujoco.MjData(design)
    mujoco.mj_kinematics(design, data)
    bid = design.body(body).id
    origin, rot = data.xpos[bid].copy(), data.xmat[bid].reshape(3, 3).copy()
    types = platform.mooring.line_types
    width = 1e-3 * platform.depth  # drawn tendon radius [m]: visible at any scale
    tendons, catenary = [], []
    for line in platform.mooring.lines:
        label = f"{where}: mooring line {line.name!r}"
        if line.defined_in_mjcf:
            if spec.tendon(line.name) is None:
                raise ValueError(f"{label}: no tendon of that name in the MJCF (give fairlead, "
                                 f"anchor, length and EA to add one)")
            tendons.append(line.name)
            continue
        fairlead = _fairlead_site(spec, body, line, origin, rot, label)
        if line.kind == "catenary":
            anchor = _world_point(design, data, line.anchor, label)
            segments = tuple(Segment(types[t], length) for t, length in line.segments)
            catenary.append(CatenaryLine(line.name, fairlead, anchor, segments,
                                         seabed_friction=line.seabed_friction))
            continue
        if spec.tendon(line.name) is not None:
            raise ValueError(f"{label}: the MJCF already has a tendon of that name")
        anchor = line.anchor
        if not isinstance(anchor, str):
            anchor = f"{line.name}_anchor"
            spec.worldbody.add_site(name=anchor, pos=list(line.anchor), size=[width] * 3)
        elif spec.site(anchor) is None:
            raise ValueError(f"{label}: no anchor site {anchor!r} in the MJCF")
        tendon = spec.add_tendon(name=line.name)
        tendon.stiffness = [line.EA / line.length, 0.0, 0.0]
        tendon.damping = [line.damping, 0.0, 0.0]
        tendon.springlength = [0.0, line.length]  # pulls only when longer than its length
        tendon.width = width
        tendon.rgba = [0.1, 0.1, 0.1, 1.0]
        tendon.wrap_site(fairlead)
        tendon.wrap_site(anchor)
        tendons.append(line.name)
    return tuple(tendons), tuple(catenary)


def _fairlead_site(spec: mujoco.MjSpec, body: str, line: Any, origin: np.ndarray,
                   rot: np.ndarray, label: str) -> str:
    """The fairlead site's name; a world point (design pose) becomes a new site of the body."""
    if isinstance(line.fairlead, str):
        site = spec.site(line.fairlead)
        if site is None:
            raise ValueError(f"{label}: no fairlead site {line.fairlead!r} in the MJCF")
        return line.fairlead
    name = f"{line.name}_fairlead"
    local = rot.T @ (np.asarray(line.fairlead, float) - origin)
    spec.body(body).add_site(name=name, pos=local.tolist())
    return name


def _world_point(model: mujoco.MjModel, data: mujoco.MjData, anchor: Any,
                 label: str) -> tuple[float, float, float]:
    if not isinstance(anchor, str):
        return tuple(float(x) for x in anchor)  # type: ignore[return-value]
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, anchor)
    if sid < 0:
        raise ValueError(f"{label}: no anchor site {anchor!r} in the MJCF")
    return tuple(float(x) for x in data.site_xpos[sid])  # type: ignore[return-value]


def potential_database(built: BuiltModel, bem: BemSpec) -> Any:
    """The BEM database of a user model, cached in its ``bem/`` directory.

    With ``omegas`` and ``resolution`` in the sidecar: that database (computed with Capytaine
    and saved if missing).  Otherwise the finest database already cached there for this wetted
    geometry, depth and density (whatever ``floatenv bem`` options made it); if there is none,
    one is computed with the defaults of ``floatenv bem``: 40 frequencies from 0.1 to
    6 √(g/L) rad/s and panels of L/8, L = (M/ρ)^(1/3) the hull's length scale [m].
    """
    try:
        from floatenv.hydrodynamics import bem as bemlib
    except ImportError as err:
        raise ValueError(f"model {built.name}: hydrodynamics=potential needs the 'bem' extra "
                         f"(pip install 'floatenv[bem]'): {err}") from None
    cache = Path(built.directory) / "bem"
    headings = bem.headings or (0.0,)
    if bem.omegas is not None and bem.resolution is not None:
        settings = (np.asarray(bem.omegas), np.asarray(headings), bem.resolution)
    else:
        settings = _cached_settings(built, bem, cache, bemlib) or _default_settings(
            built, bem, headings)
    omegas, headings_rad, resolution = settings
    try:
        return bemlib.bem_database(built, omegas, headings_rad, resolution, cache_dir=cache)
    except ImportError as err:
        raise ValueError(f"model {built.name}: no cached BEM database in {cache} for these "
                         f"settings, and computing one needs the 'bem' extra (pip install "
                         f"'floatenv[bem]'): {err}") from None


def _cached_settings(built: BuiltModel, bem: BemSpec, cache: Path, bemlib: Any):
    """(omegas, headings, resolution) of the finest cached database of ``built``'s geometry
    that agrees with whatever ``bem`` fixes; None if there is none."""
    import json

    import xarray as xr

    geometry = bemlib.geometry_hash(bemlib.world_members(built))
    found = []
    for path in sorted(cache.glob("*.nc")):
        with xr.open_dataset(path) as ds:
            attrs = dict(ds.attrs)
            omegas = np.asarray(ds["omega"].values, float)
            headings = np.asarray(ds["wave_direction"].values, float)
        omegas = omegas[np.isfinite(omegas)]
        resolution = float(json.loads(attrs.get("settings", "{}")).get("resolution_m", np.nan))
        same = (attrs.get("geometry_hash") == geometry
                and np.isclose(float(attrs.get("water_depth", np.nan)), built.depth)
                and np.isclose(float(attrs.get("rho", np.nan)), built.hydro.settings.rho)
                and (bem.omegas is None or np.allclose(omegas, bem.omegas))
                and (bem.headings is None or np.allclose(headings, bem.headings))
                and (bem.resolution is None or np.isclose(resolution, bem.resolution)))
        if same and np.isfinite(resolution):
            found.append((resolution, -omegas.size, path.name, (omegas, headings, resolution)))
    return min(found)[3] if found else None


def _default_settings(built: BuiltModel, bem: BemSpec, headings: tuple[float, ...]):
    rho, g = built.hydro.settings.rho, built.hydro.settings.g
    mass = float(built.model.body_subtreemass[built.model.body(built.body).id])
    size = (mass / rho) ** (1 / 3)
    omegas = np.asarray(bem.omegas) if bem.omegas is not None else \
        np.linspace(0.1, 6.0, 40) * np.sqrt(g / size)
    resolution = bem.resolution if bem.resolution is not None else size / 8
    return omegas, np.asarray(headings), resolution


#: BEM frequencies of the semi-submersibles' databases (oc4_semi, semisub_1500m): 63
#: frequencies 0.05–1.6 rad/s, 0.025 rad/s apart (periods 3.9–126 s; waves of ≥ 8 lengths of
#: their 3 m panels).  The spacing resolves the interference of the columns' radiated waves
#: (A and B swing by a factor 5 between 0.75 and 1.2 rad/s on semisub_1500m): at 0.05 rad/s
#: above 0.4 rad/s the Ogilvie check of A(ω) against B(ω) failed there (pitch 6.9 %).  Grids
#: reaching further failed the same check at their upper end on semisub_1500m's 3 m mesh:
#: to 2.4 rad/s yaw 7.1 % (at the last point, B rising 60 % over the last two), to 2.2 rad/s
#: sway 5.7 % (2026-12-24).  Beyond 1.6 rad/s the excitation is tapered
#: (:mod:`floatenv.hydrodynamics.potential`); the steepest sea of the environments
#: (Pierson–Moskowitz Tp 7 s, 11 % of its variance above 1.6 rad/s) puts ≤ 0.03 % of the heave,
#: roll and pitch variance there, ≤ 2 % of any motion's (PotentialFlowModel.tail_shares, any
#: heading), so every sea of their range runs
SEMI_BEM_OMEGAS = np.round(np.arange(0.05, 1.6001, 0.025), 6)
