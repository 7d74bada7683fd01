r"""Linear potential-flow (BEM) coefficients of a hull, computed with Capytaine from the MJCF geoms.

The hull is the union of the body's cylinder and box geoms (the sidecar's ``hydrostatics_geoms``
by default) at the body's static equilibrium, in the **world frame** (z up, z = 0 the mean free
surface), clipped at z = 0.  Rotations (roll, pitch, yaw) are about the **reference point**, the
body origin ``data.xpos[body]`` at the equilibrium; forces and moments are given there too.

The frequency-domain radiation problem gives, for a body moving as
:math:`\xi_j(t) = \mathrm{Re}(\hat\xi_j e^{i\omega t})`, the force
:math:`-(-\omega^2 A_{ij}(\omega) + i\omega B_{ij}(\omega))\hat\xi_j` (Newman 1977, §6.13), with
the added mass :math:`A` [kg, kg·m, kg·m²] and the radiation damping :math:`B` [kg/s, kg·m/s,
kg·m²/s].  :math:`A_\infty = A(\omega\to\infty)` is solved directly (Capytaine accepts
``omega=inf``).  The excitation per metre of wave amplitude (Froude–Krylov + diffraction) is
:math:`F_i(t) = \mathrm{Re}(X_i e^{i\omega t})` [N/m, N·m/m] for the incident wave
:math:`\eta = \mathrm{Re}(e^{i(\omega t - k x\cos\beta - k y\sin\beta)})` (crest at the world
origin at t = 0; β is the direction the waves travel to, from +x).  This is WAMIT's and
floatenv's :math:`e^{+i\omega t}` convention; Capytaine uses :math:`e^{-i\omega t}`, so its
complex forces are conjugated here.

The hydrostatic stiffness is the buoyancy part only (the weight is MuJoCo's gravity):
:math:`C_{33} = \rho g A_w`, :math:`C_{44} = \rho g (I_{xx,w} + V z_B)` … about the reference
point (Capytaine ``compute_hydrostatic_stiffness`` with the centre of mass put at the reference
point, so that its :math:`-m g z_G` term vanishes).

Source: Capytaine documentation (https://capytaine.github.io, v3.0); Newman (1977), *Marine
Hydrodynamics*, ch. 6; WAMIT User Manual v7, ch. 3–4 (conventions).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import sys
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import xarray as xr

from floatenv.hydrodynamics import mesh as mesh_lib
from floatenv.hydrodynamics.geometry import Member, member_from_geom
from floatenv.hydrodynamics.mesh import SNAP_TILT, Part, Surface
from floatenv.hydrodynamics.spec import DOF_NAMES

CPT_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
"""Capytaine's rigid-body DOF names, in the order of :data:`DOF_NAMES`."""

FORMAT_VERSION = 2
"""Bump when the dataset layout changes: it enters the cache key."""

DEFAULT_RESOLUTION = 0.05
"""Default target panel size [m]."""

COMPLEX_VARIABLES = ("excitation_force", "froude_krylov_force", "diffraction_force")

HEADINGS = tuple(float(b) for b in np.radians(np.arange(-165.0, 180.1, 15.0)))
"""The shipped databases' wave directions [rad]: every 15° round the circle (what the
Haskind check and every environment's heading range need; interpolated in between).  For a
hull symmetric about the xz plane only 0…180° are solved, the rest mirrored."""


@dataclass(frozen=True)
class BemSettings:
    """The settings of a model's BEM database (see :func:`run_bem` for each field).

    ``omegas`` [rad/s], ``headings`` [rad], ``resolution`` [m], ``geoms`` (default the
    sidecar's ``hydrostatics_geoms``), ``tapers`` (:func:`hull_parts`), ``depth`` [m] (default
    the model's), ``lid`` (default :func:`needs_lid`).
    """

    omegas: tuple[float, ...]
    resolution: float
    headings: tuple[float, ...] = HEADINGS
    geoms: tuple[str, ...] | None = None
    tapers: tuple[tuple[str, ...], ...] = ()
    depth: float | None = None
    lid: bool | None = None

    def options(self) -> dict[str, Any]:
        """Keyword arguments of :func:`bem_database` and :func:`run_bem`."""
        return {"geoms": self.geoms, "tapers": self.tapers, "depth": self.depth,
                "lid": self.lid}

    def database(self, built: Any, **kwargs: Any) -> xr.Dataset:
        """:func:`bem_database` of ``built`` with these settings (no progress bar)."""
        kwargs.setdefault("progress", False)
        return bem_database(built, self.omegas, self.headings, self.resolution,
                            **self.options(), **kwargs)


@dataclass(frozen=True)
class WorldMember:
    """A member (cylinder or box) placed in the world frame.

    Attributes:
        name: geom name; shape: ``"cylinder"`` or ``"box"``.
        centre: axis mid-point [m]; rotation: columns ``e1, e2, axis`` (world frame).
        length: axis length [m]; width1, width2: section extents [m] (diameter for cylinders).
    """

    name: str
    shape: str
    centre: np.ndarray
    rotation: np.ndarray
    length: float
    width1: float
    width2: float

    def as_key(self) -> dict[str, Any]:
        """JSON-able description rounded to 1 µm (for the cache key: the static solver's
        round-off must not change it)."""
        def rnd(a: np.ndarray | float) -> list | float:
            return (np.round(np.asarray(a, dtype=float), 6) + 0.0).tolist()

        return {"name": self.name, "shape": self.shape, "centre": rnd(self.centre),
                "rotation": rnd(self.rotation), "length": rnd(self.length),
                "width1": rnd(self.width1), "width2": rnd(self.width2)}


def _require_capytaine() -> Any:
    try:
        import capytaine as cpt
    except ImportError as err:  # pragma: no cover - depends on the environment
        raise ImportError("floatenv.hydrodynamics.bem needs the optional 'bem' extra: "
                          "pip install 'floatenv[bem]' (capytaine, xarray, netCDF4)") from err
    return cpt


def equilibrium_pose(built: Any) -> tuple[np.ndarray, np.ndarray]:
    """World position [m] and rotation matrix of the body at ``built.equilibrium_qpos``."""
    model = built.model
    data = mujoco.MjData(model)
    if built.equilibrium_qpos is not None:
        data.qpos[:] = built.equilibrium_qpos
    mujoco.mj_kinematics(model, data)
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, built.body)
    return data.xpos[bid].copy(), data.xmat[bid].reshape(3, 3).copy()


def world_members(built: Any, geoms: Sequence[str] | None = None) -> list[WorldMember]:
    """Members of ``geoms`` (default: ``built.hydro.hydrostatics_geoms``, else the Morison
    members) at the equilibrium pose, in the world frame."""
    if geoms is None:
        geoms = built.hydro.hydrostatics_geoms or tuple(m.geom for m in built.hydro.members)
    pos, rot = mesh_pose(built)
    return [_to_world(member_from_geom(built.model, g), pos, rot) for g in geoms]


def _to_world(mem: Member, pos: np.ndarray, rot: np.ndarray) -> WorldMember:
    centre = pos + rot @ (0.5 * (mem.end_a + mem.end_b))
    frame = rot @ np.column_stack([mem.e1, mem.e2, mem.axis])
    if mem.shape == "cylinder":
        frame = _cylinder_frame(frame[:, 2])
    return WorldMember(mem.name, mem.shape, centre, frame, mem.length, mem.width1, mem.width2)


def _cylinder_frame(axis: np.ndarray) -> np.ndarray:
    """A canonical section frame of a cylinder (its facets' orientation): e1 = world x for a
    vertical axis, else the horizontal direction z × axis; e2 = axis × e1.  Mirror images of
    a member then get mirror-image polygons, so a symmetric hull meshes symmetrically."""
    axis = axis / np.linalg.norm(axis)
    if axis[2] < 0:
        axis = -axis
    h = np.cross([0.0, 0.0, 1.0], axis)
    e1 = np.array([1.0, 0.0, 0.0]) if np.linalg.norm(h) < 1e-9 else h / np.linalg.norm(h)
    e1 = e1 - (e1 @ axis) * axis
    e1 /= np.linalg.norm(e1)
    return np.column_stack([e1, np.cross(axis, e1), axis])


def mesh_pose(built: Any) -> tuple[np.ndarray, np.ndarray]:
    """:func:`equilibrium_pose` with a tilt below :data:`~.mesh.SNAP_TILT` set to zero."""
    pos, rot = equilibrium_pose(built)
    tilt = np.arccos(np.clip(rot[2, 2], -1.0, 1.0))
    if tilt < SNAP_TILT:
        yaw = np.arctan2(rot[1, 0], rot[0, 0])
        c, s = np.cos(yaw), np.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        if abs(yaw) < SNAP_TILT:
            rot = np.eye(3)
    return pos, rot


def hull_parts(built: Any, geoms: Sequence[str] | None = None,
               tapers: Sequence[Sequence[str]] = ()) -> list[Part]:
    """The hull's convex parts in the world frame at the (snapped) equilibrium pose.

    ``tapers``: groups of stacked coaxial cylinder geoms that stand for one cone (a spar's
    taper cut into slices); each group becomes a frustum from the diameter of the member below
    it to that of the member above it.  ValueError if a group is not such a stack, or if the
    frustum's volume differs from its slices' by more than 1e-6 (relative): the slices then
    do not replace that cone, and hydrostatics and BEM would see different hulls.
    """
    members = world_members(built, geoms)
    grouped = {g for group in tapers for g in group}
    names = [m.name for m in members]
    for g in grouped:
        if g not in names:
            raise ValueError(f"model {built.name}: taper geom {g!r} is not a hull geom "
                             f"({', '.join(names)})")
    parts = [Part(m.name, m.shape, m.centre, m.rotation, m.length, m.width1, m.width2)
             for m in members if m.name not in grouped]
    for group in tapers:
        parts.append(_frustum(built.name, [m for m in members if m.name in group], members))
    return [_into_neighbours(p, parts) for p in parts]


def _into_neighbours(part: Part, parts: Sequence[Part]) -> Part:
    """A cylinder whose end centre lies on another member's surface (a brace ending at a
    column) lengthened at that end by its radius, into the other member.  The union is the
    same, but the end cap no longer lies against the faceted surface of the other member,
    leaving a slit of nearly coincident panels facing each other (and a brace's flat end
    never fits a curved wall)."""
    if part.shape != "cylinder":
        return part
    from floatenv.hydrodynamics.mesh import part_planes

    radius = 0.5 * part.width1
    ends = {-1.0: 0.0, 1.0: 0.0}
    for sign in ends:
        tip = part.centre + sign * 0.5 * part.length * part.axis
        for other in parts:
            smallest = min(other.width1, other.width2, other.length)
            if other is part or smallest < 4 * radius or (
                    other.shape != "box" and abs(part.axis @ other.axis) > 0.99):
                continue  # only a thin member into a much larger one, not along its axis
            normals, offsets = part_planes(other, max(other.width1, other.width2))
            dist = float(np.max(tip @ normals.T - offsets))
            deeper = float(np.max((tip + sign * radius * part.axis) @ normals.T - offsets))
            # the end on the other's surface (faceted or round: within 2 % of its size),
            # and the lengthened end inside it
            if abs(dist) <= 0.02 * max(other.width1, other.width2) and deeper < 0.0:
                ends[sign] = radius
    if not any(ends.values()):
        return part
    shift = 0.5 * (ends[1.0] - ends[-1.0])
    return Part(part.name, part.shape, part.centre + shift * part.axis, part.frame,
                part.length + ends[1.0] + ends[-1.0], part.width1, part.width2)


def _frustum(model: str, group: list[WorldMember], members: list[WorldMember]) -> Part:
    label = f"model {model}: taper {[m.name for m in group]}"
    if any(m.shape != "cylinder" or abs(abs(m.rotation[2, 2]) - 1.0) > 1e-9 for m in group):
        raise ValueError(f"{label}: a taper must be vertical cylinders")
    group = sorted(group, key=lambda m: m.centre[2])
    z_lo = group[0].centre[2] - 0.5 * group[0].length
    z_hi = group[-1].centre[2] + 0.5 * group[-1].length
    tol = 1e-6 * (z_hi - z_lo)
    for a, b in zip(group[:-1], group[1:], strict=True):
        if abs((a.centre[2] + 0.5 * a.length) - (b.centre[2] - 0.5 * b.length)) > tol:
            raise ValueError(f"{label}: the slices {a.name} and {b.name} do not touch")
    xy = group[0].centre[:2]

    def neighbour(z: float) -> WorldMember:
        for m in members:
            if m in group or m.shape != "cylinder" or np.max(np.abs(m.centre[:2] - xy)) > tol:
                continue
            if abs(m.centre[2] - 0.5 * m.length - z) <= tol or \
                    abs(m.centre[2] + 0.5 * m.length - z) <= tol:
                return m
        raise ValueError(f"{label}: no coaxial cylinder meets it at z = {z:.4g} m (its end "
                         f"diameters are taken from the members it joins)")

    d_lo, d_hi = neighbour(z_lo).width1, neighbour(z_hi).width1
    height = z_hi - z_lo
    cone = np.pi * height * (d_lo**2 + d_lo * d_hi + d_hi**2) / 12.0
    slices = sum(np.pi * m.width1**2 / 4.0 * m.length for m in group)
    if abs(cone / slices - 1.0) > 1e-6:
        raise ValueError(f"{label}: the frustum from D = {d_lo:.6g} m to {d_hi:.6g} m holds "
                         f"{cone:.6g} m³, its slices {slices:.6g} m³: they do not stand for it")
    centre = np.r_[xy, 0.5 * (z_lo + z_hi)]
    return Part("+".join(m.name for m in group), "frustum", centre, np.eye(3), height,
                d_lo, d_hi)


def hull_surface(built: Any, geoms: Sequence[str] | None = None,
                 resolution: float = DEFAULT_RESOLUTION, tapers: Sequence[Sequence[str]] = (),
                 depth: float | None = None) -> Surface:
    """The closed wetted surface of the hull (:func:`floatenv.hydrodynamics.mesh.hull_surface`:
    one wedge of a body of revolution, the half or quarter of a mirror-symmetric hull)."""
    if not resolution > 0.0:
        raise ValueError(f"resolution (target panel size) must be > 0 m, got {resolution}")
    parts = hull_parts(built, geoms, tapers)
    if not parts:
        raise ValueError(f"model {built.name}: no hull member to mesh")
    try:
        return mesh_lib.hull_surface(parts, resolution,
                                     float(built.depth if depth is None else depth))
    except ValueError as err:
        raise ValueError(f"model {built.name}: BEM mesh: {err}") from None


def hull_mesh(built: Any, geoms: Sequence[str] | None = None,
              resolution: float = DEFAULT_RESOLUTION, tapers: Sequence[Sequence[str]] = (),
              lid: bool | None = None, omega_max: float = np.inf,
              depth: float | None = None) -> Any:
    """Capytaine ``FloatingBody`` of the immersed hull with six rigid-body DOFs.

    Args:
        built: a :class:`floatenv.models.BuiltModel`.
        geoms: cylinder/box geom names (default: the sidecar's ``hydrostatics_geoms``).
        resolution: target panel size [m] at depth (:func:`floatenv.hydrodynamics.mesh.
            local_size`: finer towards the waterline).
        tapers: groups of geoms meshed as one frustum (:func:`hull_parts`).
        lid: a lid in the interior waterplane (Capytaine's irregular-frequency removal, the
            extended boundary-integral equation); None: :func:`needs_lid` for frequencies up
            to ``omega_max`` [rad/s].  Without it the solution is spoiled near the interior
            sloshing (irregular) frequencies, e.g. 1.17 and 1.48 rad/s for the 35 m otec_spar
            column; with it the small heave damping of a deep spar loses accuracy (on
            oc3_hywind B33 at 1.8 rad/s moves 10–20 % with the lid's depth), so the lid is used
            only where an irregular frequency can fall inside the range.
        depth: water depth of the BEM [m] (default the model's).

    The mesh is closed and has no internal faces (:mod:`floatenv.hydrodynamics.mesh`); it is
    checked by :func:`floatenv.hydrodynamics.mesh_checks.check_mesh` before every BEM run.
    Rotations are about the body origin at the equilibrium (``data.xpos[body]``).
    """
    cpt = _require_capytaine()
    surface = hull_surface(built, geoms, resolution, tapers, depth)
    parts = hull_parts(built, geoms, tapers)
    mesh = mesh_lib.to_capytaine(surface, cpt, name=built.name)
    if lid is None:
        lid = needs_lid(parts, omega_max, float(built.hydro.settings.g))
    lid_mesh = mesh_lib.lid_mesh(surface, cpt, resolution) if lid else None
    ref, _ = equilibrium_pose(built)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=ref),
                            center_of_mass=ref, name=built.name)
    body.floatenv_surface = surface
    return body


def irregular_frequency(parts: Sequence[Part], g: float = 9.81) -> float:
    r"""Estimate [rad/s] of the lowest irregular frequency of a hull with one surface-piercing
    member: the interior Dirichlet problem of its waterplane (John 1950; Lee & Sclavounos
    1989) has :math:`\omega^2 = g k \coth(kT) \ge g k`, k = 2.405/R for a circle of radius R
    (the first zero of J₀), :math:`\pi\sqrt{a^{-2} + b^{-2}}` for an a × b rectangle; the bound
    :math:`\sqrt{g k}` is returned.  0 if several members pierce the surface (their interiors
    connect through the hull: U-tube-like interior modes come at low frequency) or the
    piercing member is neither."""
    piercing = [p for p in parts if p.centre[2] - 0.5 * p.length * abs(p.axis[2]) < 0.0
                < p.centre[2] + 0.5 * p.length * abs(p.axis[2])]
    if len(piercing) != 1:
        return 0.0 if piercing else np.inf
    p = piercing[0]
    if abs(abs(p.axis[2]) - 1.0) > 1e-6:
        return 0.0
    if p.shape == "box":
        k = np.pi * np.hypot(1.0 / p.width1, 1.0 / p.width2)
    else:
        top = p.width2 if p.shape == "frustum" and p.axis[2] > 0 else p.width1
        k = 2.405 / (0.5 * top)
    return float(np.sqrt(g * k))


def needs_lid(parts: Sequence[Part], omega_max: float, g: float = 9.81) -> bool:
    """Whether an irregular frequency can lie below 1.05 ``omega_max`` [rad/s]
    (:func:`irregular_frequency`)."""
    return irregular_frequency(parts, g) < 1.05 * omega_max


@contextlib.contextmanager
def _quiet_capytaine() -> Iterator[None]:
    """Silence Capytaine's per-problem warnings (e.g. 'deep finite depth' at ω = ∞)."""
    logger = logging.getLogger("capytaine")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


def _progress(items: list, enabled: bool, desc: str) -> Iterator:
    """tqdm progress bar on stderr if available (falls back to a plain counter)."""
    if not enabled:
        yield from items
        return
    try:
        from tqdm import tqdm
    except ImportError:
        for n, item in enumerate(items, 1):
            yield item
            print(f"\r{desc}: {n}/{len(items)}", end="\n" if n == len(items) else "",
                  file=sys.stderr, flush=True)
        return
    yield from tqdm(items, desc=desc, file=sys.stderr)


def _problems(cpt: Any, body: Any, omegas: np.ndarray, headings: np.ndarray, depth: float,
              rho: float, g: float) -> list:
    common = {"body": body, "water_depth": depth, "rho": rho, "g": g}
    out = []
    for w in [*omegas, np.inf]:
        out += [cpt.RadiationProblem(radiating_dof=d, omega=w, **common) for d in CPT_DOFS]
    for w in omegas:
        out += [cpt.DiffractionProblem(wave_direction=b, omega=w, **common) for b in headings]
    return out


MIRROR_XZ = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
"""Sign of each DOF's force under the mirror y → −y (surge … yaw): a hull symmetric about the
xz plane has X(−β) = MIRROR_XZ · X(β)."""


def mirrored_headings(headings: np.ndarray, symmetric: bool) -> dict[int, int]:
    """{index of a heading: index of its mirror image −β} for the headings that need no
    diffraction solve (β in (−π, 0) whose −β is in the grid), if the hull is symmetric about
    the xz plane."""
    if not symmetric:
        return {}
    wrapped = np.angle(np.exp(1j * headings))
    out = {}
    for i, b in enumerate(wrapped):
        if -np.pi + 1e-9 < b < -1e-9:
            match = np.flatnonzero(np.abs(wrapped + b) < 1e-9)
            if match.size:
                out[i] = int(match[0])
    return out


def _xz_symmetric(surface: Surface) -> bool:
    return bool(surface.symmetry) and (surface.symmetry[0] == "rotation"
                                       or "xOz" in surface.symmetry)


def _check_grid(omegas: Sequence[float], headings: Sequence[float]) -> tuple[np.ndarray,
                                                                              np.ndarray]:
    w = np.asarray(omegas, dtype=float)
    if w.ndim != 1 or w.size == 0 or not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise ValueError(f"omegas must be a non-empty list of finite frequencies > 0 rad/s, "
                         f"got {omegas!r} (A∞ is always computed)")
    if np.any(np.diff(w) <= 0):
        raise ValueError("omegas must be strictly increasing")
    return w, np.asarray(headings, dtype=float).reshape(-1)


def run_bem(built: Any, omegas: Sequence[float], headings: Sequence[float] = (0.0,),
            resolution: float = DEFAULT_RESOLUTION, progress: bool = True,
            geoms: Sequence[str] | None = None, rho: float | None = None,
            tapers: Sequence[Sequence[str]] = (), check: bool = True,
            depth: float | None = None, lid: bool | None = None) -> xr.Dataset:
    """Solve radiation (ω and ∞) and diffraction problems of the hull with Capytaine.

    Args:
        built: a :class:`floatenv.models.BuiltModel`; its ``depth`` [m] is the water depth
            (``inf`` allowed).
        omegas: wave frequencies [rad/s], increasing, > 0.
        headings: wave directions β [rad] (direction of travel, from +x).
        resolution: target panel size [m] (see :func:`hull_mesh`).
        progress: tqdm progress bar on stderr.
        geoms: geoms making the hull (default ``hydrostatics_geoms``); rho: density [kg/m³]
            (default: the sidecar's ``settings.rho``); tapers: see :func:`hull_parts`.
        check: run the mesh checks (:func:`floatenv.hydrodynamics.mesh_checks.check_mesh`)
            before solving and the physics checks (:mod:`floatenv.hydrodynamics.bem_checks`)
            after; a failure raises :class:`~.mesh_checks.MeshCheckError` or
            :class:`~.bem_checks.DatabaseCheckError` naming the model and the check.
        depth: water depth of the BEM [m] (default the model's; e.g. ``inf`` for 1500 m of
            water, where kh > 3 above 0.14 rad/s); lid: see :func:`hull_mesh`.

    Returns:
        Dataset with coordinates ``omega`` [rad/s], ``period`` [s], ``wave_direction`` [rad],
        ``influenced_dof``/``radiating_dof`` (``surge`` … ``yaw``) and variables
        ``added_mass``, ``radiation_damping`` (omega, i, j), ``added_mass_inf`` (i, j),
        ``excitation_force`` = ``froude_krylov_force`` + ``diffraction_force``
        (omega, wave_direction, i; complex, e^{+iωt}, per metre of amplitude),
        ``hydrostatic_stiffness`` (i, j), ``displaced_volume`` [m³], ``reference_point`` [m];
        the attribute ``mesh_checks`` holds the check values (JSON).
    """
    cpt = _require_capytaine()
    w, beta = _check_grid(omegas, headings)
    rho = float(built.hydro.settings.rho if rho is None else rho)
    g = float(built.hydro.settings.g)
    depth = float(built.depth if depth is None else depth)
    body = hull_mesh(built, geoms, resolution, tapers, lid=lid, omega_max=float(w[-1]),
                     depth=depth)
    report = None
    if check:
        from floatenv.hydrodynamics.mesh_checks import check_mesh

        report = check_mesh(built, body, body.floatenv_surface,
                            hull_parts(built, geoms, tapers), resolution, geoms)
    start = time.perf_counter()
    ds = solve_body(body, w, beta, depth, rho, g, progress=progress, label=built.name,
                    xz_symmetric=_xz_symmetric(body.floatenv_surface))
    elapsed = time.perf_counter() - start
    ds.attrs.update(_attributes(built, body, resolution, w, beta, depth, rho, g, geoms, cpt,
                                tapers))
    ds.attrs["key"] = database_key(built, w, beta, resolution, geoms, rho, tapers, depth, lid)
    ds.attrs["solve_seconds"] = elapsed
    if report is not None:
        ds.attrs["mesh_checks"] = json.dumps(_jsonable(report))
    if check:
        from floatenv.hydrodynamics.bem_checks import DatabaseCheckError, check_database

        try:
            report = check_database(ds, built.name)
        except DatabaseCheckError as err:
            err.dataset = ds  # the computed coefficients, for inspection
            raise
        ds.attrs["physics_checks"] = json.dumps(_jsonable(report))
    return ds


def _clear_matrix_caches() -> None:
    """Free the matrices Capytaine 3.0 keeps in ``functools.lru_cache`` of its block-circulant
    matrix classes (``NestedBlockCirculantMatrix.to_BlockCirculantMatrix``): the cache holds
    the influence matrices of up to 128 earlier frequencies of a hull with symmetry planes —
    ≈ 0.35 GB per frequency for semisub_1500m at 3 m panels, 16 GB after 40 frequencies, where
    its run ran out of memory (measured: 1 356 panels grow by 50 MB per frequency without this,
    not at all with it).  A no-op where the module or the caches are absent."""
    try:
        from capytaine.tools import block_circulant_matrices as bcm
    except ImportError:
        return
    for cls in vars(bcm).values():
        if isinstance(cls, type):
            for attr in vars(cls).values():
                if callable(getattr(attr, "cache_clear", None)):
                    attr.cache_clear()


def solve_body(body: Any, omegas: np.ndarray, headings: np.ndarray, depth: float, rho: float,
               g: float, progress: bool = False, label: str = "",
               xz_symmetric: bool = False) -> xr.Dataset:
    """Radiation (ω and ∞) and diffraction problems of a Capytaine ``body`` with six rigid
    DOFs, assembled as :func:`run_bem` does (no checks, no attributes but the hydrostatics):
    the solver step shared by floatenv's hulls and other bodies (e.g. the reference shapes of
    the tests).  ``xz_symmetric``: headings β < 0 whose −β is in the grid are mirrored."""
    cpt = _require_capytaine()
    w, beta = _check_grid(omegas, headings)
    solver = cpt.BEMSolver()
    mirror = mirrored_headings(beta, xz_symmetric)
    solved = np.array([i for i in range(len(beta)) if i not in mirror], int)
    problems = _problems(cpt, body, w, beta[solved], depth, rho, g)
    # one frequency at a time (radiation, then diffraction): Capytaine keeps the matrices and
    # LU factors of the last frequency only, so this builds and factors each once, not twice
    order = sorted(range(len(problems)), key=lambda k: problems[k].omega)  # stable
    results: list = [None] * len(problems)
    with _quiet_capytaine():
        last = None
        for k, p in zip(order, _progress([problems[k] for k in order], progress,
                                         f"BEM {label}"), strict=True):
            if p.omega != last:
                _clear_matrix_caches()
                last = p.omega
            results[k] = solver.solve(p, keep_details=False, _check_wavelength=False)
        _clear_matrix_caches()
        fk = [cpt.bem.airy_waves.froude_krylov_force(p) for p in problems
              if isinstance(p, cpt.DiffractionProblem)]
    ds = _assemble(results, fk, w, beta, solved, mirror)
    _add_hydrostatics(ds, body, rho, g)
    ds.attrs.update({"water_depth": depth, "rho": rho, "g": g})
    return ds


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


def _assemble(results: list, fk: list[dict], w: np.ndarray, beta: np.ndarray,
              solved: np.ndarray | None = None, mirror: dict[int, int] | None = None
              ) -> xr.Dataset:
    nw, nb = len(w), len(beta)
    solved = np.arange(nb) if solved is None else solved
    A, B = np.zeros((nw + 1, 6, 6)), np.zeros((nw + 1, 6, 6))
    for k, res in enumerate(results[:6 * (nw + 1)]):
        i_w, j = divmod(k, 6)
        A[i_w, :, j] = [res.added_mass[d] for d in CPT_DOFS]
        B[i_w, :, j] = [res.radiation_damping[d] for d in CPT_DOFS]
    diff = np.zeros((nw, nb, 6), dtype=complex)
    froude = np.zeros((nw, nb, 6), dtype=complex)
    for k, (res, f) in enumerate(zip(results[6 * (nw + 1):], fk, strict=True)):
        i_w, i_s = divmod(k, len(solved))
        i_b = solved[i_s]
        diff[i_w, i_b] = np.conj([res.forces[d] for d in CPT_DOFS])  # e^{-iωt} → e^{+iωt}
        froude[i_w, i_b] = np.conj([f[d] for d in CPT_DOFS])
    for i_b, i_m in (mirror or {}).items():  # X(−β) of a hull symmetric about y = 0
        diff[:, i_b] = diff[:, i_m] * MIRROR_XZ
        froude[:, i_b] = froude[:, i_m] * MIRROR_XZ
    ij = ("influenced_dof", "radiating_dof")
    wbi = ("omega", "wave_direction", "influenced_dof")
    return xr.Dataset(
        {"added_mass": (("omega", *ij), A[:nw]), "radiation_damping": (("omega", *ij), B[:nw]),
         "added_mass_inf": (ij, A[nw]), "froude_krylov_force": (wbi, froude),
         "diffraction_force": (wbi, diff), "excitation_force": (wbi, froude + diff)},
        coords=_coords(w, beta))


def _coords(w: np.ndarray, beta: np.ndarray) -> dict[str, Any]:
    return {"omega": w, "period": ("omega", 2 * np.pi / w), "wave_direction": beta,
            "influenced_dof": list(DOF_NAMES), "radiating_dof": list(DOF_NAMES),
            "xyz": ["x", "y", "z"]}


def _add_hydrostatics(ds: xr.Dataset, body: Any, rho: float, g: float) -> None:
    """Buoyancy stiffness about the reference point and displaced volume (see module doc)."""
    C = np.asarray(body.compute_hydrostatic_stiffness(rho=rho, g=g)).real
    ds["hydrostatic_stiffness"] = (("influenced_dof", "radiating_dof"), C)
    ds["displaced_volume"] = float(body.volume)
    ds["reference_point"] = ("xyz", np.asarray(body.center_of_mass, dtype=float))
    ds["waterplane_area"] = float(body.waterplane_area)


def _attributes(built: Any, body: Any, resolution: float, w: np.ndarray, beta: np.ndarray,
                depth: float, rho: float, g: float, geoms: Sequence[str] | None,
                cpt: Any, tapers: Sequence[Sequence[str]] = ()) -> dict[str, Any]:
    members = world_members(built, geoms)
    surface = body.floatenv_surface
    lid = 0 if body.lid_mesh is None else int(body.lid_mesh.nb_faces)
    return {"model": built.name, "geometry_hash": geometry_hash(members),
            "key": database_key(built, w, beta, resolution, geoms, rho, tapers),
            "settings": json.dumps({"resolution_m": resolution, "geoms": [m.name for m in
                                                                           members],
                                    "tapers": [list(t) for t in tapers]}),
            "water_depth": depth, "rho": rho, "g": g, "capytaine_version": cpt.__version__,
            "n_panels": int(body.mesh.nb_faces), "n_lid_panels": lid,
            "mesh_symmetry": json.dumps(list(surface.symmetry)), "source": "capytaine",
            "draft_m": float(-np.min(mesh_lib.full_panels(surface)[0][:, 2])),
            "plan_radius_m": plan_radius(surface),
            "format_version": FORMAT_VERSION,
            "convention": "F(t) = Re(X exp(+i omega t)); per metre of wave amplitude; "
                          "moments about reference_point"}


def plan_radius(surface: Surface) -> float:
    """Radius [m] of a circle about the centre of the hull's plan (the middle of its x and
    y extents) that holds the whole wetted surface: the farthest panel centre plus the half
    diagonal of the largest panel.  The R of the heading-resolution condition of the Haskind
    check (:mod:`floatenv.hydrodynamics.bem_checks`)."""
    centres, _, areas, _ = mesh_lib.full_panels(surface)
    xy = centres[:, :2]
    centre = 0.5 * (xy.min(0) + xy.max(0))
    return float(np.linalg.norm(xy - centre, axis=1).max() + np.sqrt(0.5 * areas.max()))


def geometry_hash(members: Sequence[WorldMember]) -> str:
    """sha256 of the world-frame member geometry rounded to 1e-9 m."""
    text = json.dumps([m.as_key() for m in members], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


def database_key(built: Any, omegas: Sequence[float], headings: Sequence[float] = (0.0,),
                 resolution: float = DEFAULT_RESOLUTION, geoms: Sequence[str] | None = None,
                 rho: float | None = None, tapers: Sequence[Sequence[str]] = (),
                 depth: float | None = None, lid: bool | None = None) -> str:
    """Cache key: sha256 of (geometry, tapers, resolution, ω, β, depth, ρ, g, lid, format)."""
    rho = float(built.hydro.settings.rho if rho is None else rho)
    depth = float(built.depth if depth is None else depth)
    payload = {"geometry": [m.as_key() for m in world_members(built, geoms)],
               "resolution": float(resolution),
               "omegas": [float(x) for x in np.asarray(omegas, dtype=float)],
               "headings": [float(x) for x in np.asarray(headings, dtype=float).reshape(-1)],
               "depth": str(depth), "rho": rho,
               "g": float(built.hydro.settings.g), "format": FORMAT_VERSION}
    if tapers:
        payload["tapers"] = [list(t) for t in tapers]
    if lid is not None:
        payload["lid"] = bool(lid)
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def save_database(ds: xr.Dataset, path: str | Path, components: bool = False) -> Path:
    """Write ``ds`` to netCDF (zlib-compressed), complex variables split along a ``complex``
    (re, im) axis.  The Froude–Krylov and diffraction parts of the excitation are left out
    unless ``components`` (floatenv uses their sum; it keeps a shipped file small)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = ds.copy()
    if not components:
        out = out.drop_vars(["froude_krylov_force", "diffraction_force"], errors="ignore")
    for name in COMPLEX_VARIABLES:
        if name in out:
            da = out[name]
            out[name] = (("complex", *da.dims), np.stack([da.values.real, da.values.imag]))
    out = out.assign_coords(complex=["re", "im"])
    tmp = path.with_suffix(".nc.tmp")
    encoding = {name: {"zlib": True, "complevel": 6} for name in out.data_vars
                if out[name].ndim > 0}
    out.to_netcdf(tmp, encoding=encoding)
    tmp.replace(path)
    return path


def load_database(path: str | Path, expected_key: str | None = None) -> xr.Dataset:
    """Read a database written by :func:`save_database`.

    Raises:
        ValueError: ``expected_key`` given and different from the file's ``key`` attribute.
    """
    path = Path(path)
    with xr.open_dataset(path) as raw:
        ds = raw.load()
    key = ds.attrs.get("key")
    if expected_key is not None and key != expected_key:
        raise ValueError(f"BEM database {path} was computed for another geometry/settings: "
                         f"key {key}, expected {expected_key}")
    for name in COMPLEX_VARIABLES:
        if name in ds and "complex" in ds[name].dims:
            da = ds[name]
            ds[name] = da.sel(complex="re", drop=True) + 1j * da.sel(complex="im", drop=True)
    return ds.drop_vars("complex", errors="ignore")


def bem_database(built: Any, omegas: Sequence[float], headings: Sequence[float] = (0.0,),
                 resolution: float = DEFAULT_RESOLUTION, cache_dir: str | Path | None = None,
                 force: bool = False, progress: bool = True,
                 geoms: Sequence[str] | None = None, tapers: Sequence[Sequence[str]] = (),
                 depth: float | None = None, lid: bool | None = None) -> xr.Dataset:
    """Cached :func:`run_bem`: ``<cache_dir>/<key>.nc`` (default ``models/<name>/bem/``).

    Loads the file if it exists (and its key matches), otherwise computes (with the mesh and
    physics checks) and saves it; ``force`` recomputes.  With the environment variable
    ``FLOATENV_BEM_CACHE_ONLY`` set (the test suite sets it), a database missing from the
    shipped ``models/`` tree is an error instead of a BEM run of minutes.
    """
    from floatenv.models.registry import MODELS_DIR

    if cache_dir is None:
        cache_dir = MODELS_DIR / built.name / "bem"
    key = database_key(built, omegas, headings, resolution, geoms, tapers=tapers, depth=depth,
                       lid=lid)
    path = Path(cache_dir) / f"{key}.nc"
    if path.exists() and not force:
        # the key holds the wetted geometry, not the body origin: a model whose origin moved
        # (e.g. another VCG) shares the file, and the coefficients are moved to its origin
        return shift_reference(load_database(path, key), equilibrium_pose(built)[0])
    if os.environ.get("FLOATENV_BEM_CACHE_ONLY") and \
            Path(cache_dir).resolve().is_relative_to(MODELS_DIR.resolve()):
        raise RuntimeError(f"model {built.name}: no BEM database {path} for this geometry and "
                           f"these settings, and FLOATENV_BEM_CACHE_ONLY forbids computing "
                           f"it (python -m floatenv.hydrodynamics.shipped {built.name} "
                           f"regenerates a shipped model's)")
    from floatenv.hydrodynamics.bem_checks import DatabaseCheckError

    try:
        ds = run_bem(built, omegas, headings, resolution, progress=progress, geoms=geoms,
                     tapers=tapers, depth=depth, lid=lid)
    except DatabaseCheckError as err:
        failed = path.with_name(f"{key}.failed.nc")
        save_database(err.dataset, failed)
        raise DatabaseCheckError(err.model, err.check, f"{str(err).split(': ', 2)[-1]} "
                                 f"(the coefficients are in {failed})") from None
    save_database(ds, path)
    return ds


def rigid_transfer(offset: Sequence[float]) -> np.ndarray:
    r"""6×6 matrix T with :math:`\xi_O = T \xi_P` for rigid motions, :math:`d = O - P` [m].

    A point O of a body moving by :math:`(x_P, \theta)` about P moves by
    :math:`x_O = x_P + \theta \times d = x_P - [d]_\times \theta`, so
    :math:`T = \begin{pmatrix} I & -[d]_\times \\ 0 & I \end{pmatrix}`; by virtual work a
    wrench about O becomes :math:`f_P = T^\mathsf{T} f_O` (the moment gains :math:`d \times F`).
    """
    d = np.asarray(offset, dtype=float)
    cross = np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])
    t = np.eye(6)
    t[:3, 3:] = -cross
    return t


def shift_reference(ds: xr.Dataset, point: Sequence[float], tol: float = 1e-9) -> xr.Dataset:
    r"""The database with its coefficients about another reference point [m, world].

    Added mass and damping transform as :math:`T^\mathsf{T} A T`, the excitation as
    :math:`T^\mathsf{T} X`, with :math:`T` = :func:`rigid_transfer` of (old − new point)
    (Newman 1977, §6.13: rigid-body modes are linear combinations of each other).  The
    buoyancy stiffness is not transformed that way (the moment arm of the static buoyancy
    changes too), so ``hydrostatic_stiffness`` is dropped; floatenv's time domain takes its
    hydrostatics from the column model anyway.  Returns ``ds`` itself if the point is the same.
    """
    new = np.asarray(point, dtype=float)
    old = np.asarray(ds["reference_point"].values, dtype=float)
    if np.max(np.abs(new - old)) <= tol:
        return ds
    t = rigid_transfer(old - new)
    out = ds.drop_vars("hydrostatic_stiffness", errors="ignore").copy()
    for name in ("added_mass", "radiation_damping", "added_mass_inf"):
        out[name] = ds[name].copy(data=np.einsum("ki,...kl,lj->...ij", t, ds[name].values, t))
    for name in COMPLEX_VARIABLES:
        if name in ds:
            out[name] = ds[name].copy(data=np.einsum("ki,...k->...i", t, ds[name].values))
    out["reference_point"] = ("xyz", new)
    out.attrs["reference_shifted_from"] = json.dumps(old.tolist())
    return out


def _relative_change(new: np.ndarray, old: np.ndarray) -> float:
    scale = max(float(np.max(np.abs(new))), 1e-300)
    return float(np.max(np.abs(new - old)) / scale)


def mesh_convergence(built: Any, omegas: Sequence[float], resolutions: Sequence[float],
                     progress: bool = False, **options: Any) -> dict[str, Any]:
    r"""Relative change of A33, B33, A11, A55 between successive ``resolutions`` [m].

    The change is :math:`\max_\omega |q_{k+1} - q_k| / \max_\omega |q_{k+1}|` (the scale of the
    finer mesh's curve, so that near-zero values do not blow up).  Returns
    ``{"resolution": [...], "n_panels": [...], "A33": [changes], ...}`` (one change fewer than
    resolutions) plus the raw curves under ``"values"``.  ``options``: ``geoms``, ``tapers``,
    ``depth``, ``lid`` of :func:`run_bem` (e.g. ``BemSettings.options()`` of the model's
    database, so that the hull meshed is the database's).
    """
    pairs = {"A33": ("added_mass", "heave", "heave"), "B33": ("radiation_damping", "heave",
                                                              "heave"),
             "A11": ("added_mass", "surge", "surge"), "A55": ("added_mass", "pitch", "pitch")}
    curves: dict[str, list[np.ndarray]] = {k: [] for k in pairs}
    panels = []
    for res in resolutions:
        ds = run_bem(built, omegas, headings=(), resolution=res, progress=progress, **options)
        panels.append(int(ds.attrs["n_panels"]))
        for name, (var, i, j) in pairs.items():
            curves[name].append(ds[var].sel(influenced_dof=i, radiating_dof=j).values)
    out: dict[str, Any] = {"resolution": list(resolutions), "n_panels": panels,
                           "values": {k: [c.tolist() for c in v] for k, v in curves.items()}}
    for name, c in curves.items():
        out[name] = [_relative_change(c[k + 1], c[k]) for k in range(len(c) - 1)]
    return out
