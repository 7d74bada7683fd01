"""The hydrodynamic sidecar: coefficients MJCF cannot hold, naming the MJCF geoms they belong to.

A sidecar is a YAML file next to the MJCF (``<model>.hydro.yaml``).  It never repeats geometry:
diameters, lengths and positions come from the geoms.  Example::

    body: hull                 # the floating body (has a free joint)
    members:                   # Morison strips: transverse drag and inertia
      - {geom: hull_column, Cd: 1.0, Ca: 1.0, n_strips: 40}
    plates:                    # discs with axial added mass and drag (heave plates, keels)
      - {geom: heave_plate, column: hull_column, added_mass: heave_plate, Cd: 2.0}
    hydrostatics_geoms: [hull_column, heave_plate]
    damping:
      linear: {heave: 12.0}            # N·s/m on the diagonal, or a full 6×6 under `matrix`
      quadratic: {}                    # N·s²/m² (translations), N·m·s²/rad² (rotations)
    stiffness: {yaw: 9.834e7}          # extra linear restoring at the body origin, N/m and
                                       # N·m/rad (e.g. a crowfoot's yaw stiffness)
    settings: {hydrostatics: linear, kinematics: mean, drag: false}

A user model's sidecar also describes the platform (:data:`PLATFORM_KEYS`, read by
:func:`load_model_sidecar`): ``depth``, ``motion_point``, ``mooring`` (line types; catenary,
multi-segment and tendon lines), ``bem`` (potential-flow settings), ``damping: {ratios: ...}``,
``summary``, ``source`` and ``published`` — see ``docs/new_platform.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from floatenv.checks import reject_unknown
from floatenv.constants import GRAVITY, RHO_SEAWATER
from floatenv.mooring.catenary import LineType

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")

HYDROSTATICS = ("linear", "nonlinear")
KINEMATICS = ("mean", "instantaneous")
STRETCHING = ("wheeler", "linear", "none")
ADDED_MASS_KINDS = ("heave_plate", "disc", "hemisphere", "none")


@dataclass(frozen=True)
class HydroSettings:
    """How forces are evaluated.

    Attributes:
        hydrostatics: ``"linear"`` (C matrix about the equilibrium plus the waterline wave term)
            or ``"nonlinear"`` (columns clipped at the instantaneous wave surface).
        kinematics: ``"mean"`` — wave kinematics at the members' mean positions, precomputed
            per point (fast, linear theory) — or ``"instantaneous"`` (at the displaced points,
            with stretching above the mean surface).
        stretching: ``"wheeler"``, ``"linear"`` or ``"none"`` (see :mod:`floatenv.waves`).
        drag: include Morison (transverse and axial) drag.
        froude_krylov: include incident-wave Froude–Krylov and diffraction (inertia) forces.
        rho: water density [kg/m³]; g: gravity [m/s²].
    """

    hydrostatics: str = "linear"
    kinematics: str = "mean"
    stretching: str = "wheeler"
    drag: bool = True
    froude_krylov: bool = True
    rho: float = RHO_SEAWATER
    g: float = GRAVITY

    def __post_init__(self) -> None:
        for name, allowed in (("hydrostatics", HYDROSTATICS), ("kinematics", KINEMATICS),
                              ("stretching", STRETCHING)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"settings.{name} must be one of {allowed}, "
                                 f"got {getattr(self, name)!r}")
        if not 900.0 <= self.rho <= 1100.0:
            raise ValueError(f"settings.rho must be in [900, 1100] kg/m³, got {self.rho}")
        if not 9.0 <= self.g <= 10.5:
            raise ValueError(f"settings.g must be in [9.0, 10.5] m/s², got {self.g}")


@dataclass(frozen=True)
class MemberSpec:
    """Morison coefficients of one geom: transverse Cd, Ca (per section axis for boxes)."""

    geom: str
    Cd: float = 1.0
    Ca: float = 1.0
    Cd2: float | None = None  # boxes: coefficient for flow along the second section axis
    Ca2: float | None = None
    n_strips: int = 20
    axis: str | None = None  # boxes: local geom axis that is the member axis
    froude_krylov: bool = True  # False for members already in a BEM model (drag only)

    def __post_init__(self) -> None:
        _check_range(f"members[{self.geom}].Cd", self.Cd, 0.0, 10.0)
        _check_range(f"members[{self.geom}].Ca", self.Ca, 0.0, 10.0)
        if not 1 <= self.n_strips <= 1000:
            raise ValueError(f"members[{self.geom}].n_strips must be in [1, 1000], "
                             f"got {self.n_strips}")


@dataclass(frozen=True)
class PlateSpec:
    """A disc (heave plate or keel) with axial added mass and drag.

    ``added_mass``: ``"heave_plate"`` (geometric formula with the column named by ``column``),
    ``"disc"`` (ρ D³/3), ``"hemisphere"`` (ρ π D³/12), ``"none"``, or a number in kg.
    ``Cd``: axial drag coefficient on the disc area (point-wise, so rocking is damped too).
    """

    geom: str
    added_mass: str | float = "heave_plate"
    column: str | None = None
    Cd: float = 0.0
    n_points: int = 72

    def __post_init__(self) -> None:
        if isinstance(self.added_mass, str) and self.added_mass not in ADDED_MASS_KINDS:
            raise ValueError(f"plates[{self.geom}].added_mass must be a number [kg] or one of "
                             f"{ADDED_MASS_KINDS}, got {self.added_mass!r}")
        if self.added_mass == "heave_plate" and self.column is None:
            raise ValueError(f"plates[{self.geom}].column is required for added_mass: heave_plate")
        _check_range(f"plates[{self.geom}].Cd", self.Cd, 0.0, 20.0)


@dataclass(frozen=True)
class HydroSpec:
    """Everything the force model needs besides the MJCF."""

    body: str
    members: tuple[MemberSpec, ...]
    plates: tuple[PlateSpec, ...] = ()
    hydrostatics_geoms: tuple[str, ...] = ()
    linear_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    quadratic_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    extra_stiffness: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    settings: HydroSettings = field(default_factory=HydroSettings)
    n_columns: int = 72
    #: the sidecar's ``limits:`` block (:class:`floatenv.limits.LimitSpec`), None if absent
    limits: Any = None

    def with_settings(self, **changes: Any) -> HydroSpec:
        """Copy with some :class:`HydroSettings` fields changed."""
        return replace(self, settings=replace(self.settings, **changes))


def _check_range(name: str, value: float, low: float, high: float) -> None:
    if not (np.isfinite(value) and low <= value <= high):
        raise ValueError(f"{name} must be in [{low}, {high}], got {value}")


def damping_matrix(entry: dict | None, name: str) -> np.ndarray:
    """6×6 matrix from ``{matrix: [[...]]}`` or a per-DOF diagonal ``{heave: 12.0, ...}``
    (damping or extra stiffness; ``name`` is used in error messages)."""
    out = np.zeros((6, 6))
    if not entry:
        return out
    if "matrix" in entry:
        mat = np.asarray(entry["matrix"], dtype=float)
        if mat.shape != (6, 6):
            raise ValueError(f"{name}.matrix must be 6×6, got shape {mat.shape}")
        return mat
    for key, value in entry.items():
        if key not in DOF_NAMES:
            raise ValueError(f"{name}: unknown DOF {key!r}; allowed: {DOF_NAMES}")
        if float(value) < 0:
            raise ValueError(f"{name}.{key} must be ≥ 0, got {value}")
        out[DOF_NAMES.index(key), DOF_NAMES.index(key)] = float(value)
    return out


def _build(cls: type, entry: dict, where: str) -> Any:
    reject_unknown(where, entry, {f.name for f in fields(cls)})
    return cls(**entry)


def spec_from_dict(data: dict) -> HydroSpec:
    """Validate a sidecar dictionary and build a :class:`HydroSpec`."""
    allowed = {"body", "members", "plates", "hydrostatics_geoms", "damping", "stiffness",
               "settings", "n_columns"} | set(PLATFORM_KEYS) | {"limits"}
    reject_unknown("sidecar", data, allowed)
    if "body" not in data or "members" not in data:
        raise ValueError("sidecar: 'body' and 'members' are required")
    members = tuple(_build(MemberSpec, m, "members") for m in data["members"])
    plates = tuple(_build(PlateSpec, p, "plates") for p in data.get("plates", []))
    damping = data.get("damping", {}) or {}
    reject_unknown("damping", damping, ("linear", "quadratic", "ratios"))
    geoms = tuple(data.get("hydrostatics_geoms", [m.geom for m in members]))
    return HydroSpec(
        body=data["body"],
        members=members,
        plates=plates,
        hydrostatics_geoms=geoms,
        linear_damping=damping_matrix(damping.get("linear"), "damping.linear"),
        quadratic_damping=damping_matrix(damping.get("quadratic"), "damping.quadratic"),
        extra_stiffness=damping_matrix(data.get("stiffness"), "stiffness"),
        settings=_build(HydroSettings, data.get("settings", {}) or {}, "settings"),
        n_columns=int(data.get("n_columns", 72)),
        limits=_limits(data.get("limits")),
    )


def _limits(entry: Any) -> Any:
    """The ``limits:`` block, validated by :func:`floatenv.limits.limits_from_dict`."""
    from floatenv.limits import limits_from_dict

    return limits_from_dict(entry)


def load_spec(path: str | Path) -> HydroSpec:
    """Read and validate a sidecar YAML file."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise ValueError(f"{path}: not valid YAML ({err})") from err
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping at the top level")
    try:
        return spec_from_dict(data)
    except ValueError as err:
        raise ValueError(f"{path}: {err}") from err


# ------------------------------------------------------------------ user-model (platform) blocks
#: sidecar keys describing the platform rather than its force terms: read by
#: :func:`platform_from_dict` for the declarative builder of user models
#: (:func:`floatenv.models.common.sidecar_model`, ``docs/new_platform.md``); bundled models set
#: these in their Python builders instead.
PLATFORM_KEYS = ("depth", "motion_point", "mooring", "bem", "summary", "source", "published")
LINE_KINDS = ("catenary", "tendon")
MOORING_METHODS = ("table", "direct")
RADIATION_METHODS = ("state_space", "convolution")
HYDRODYNAMICS = ("strip", "potential")


#: fields of a ``mooring.line_types`` entry and their allowed ranges [SI]
LINE_TYPE_RANGES = {"w": (1e-9, 1e12), "EA": (1e-9, 1e15), "mass_per_length": (1e-12, 1e15),
                    "diameter": (1e-12, 1e15), "MBL": (1e-12, 1e15)}


def line_type_from_dict(name: str, entry: dict) -> LineType:
    """A ``mooring.line_types`` entry as the catenary solver's
    :class:`~floatenv.mooring.catenary.LineType`: submerged weight ``w`` [N/m], axial
    stiffness ``EA`` [N], optional mass per length [kg/m], nominal diameter [m] and minimum
    breaking load [N]; errors name the sidecar field and its range."""
    where = f"mooring.line_types.{name}"
    entry = _keys(entry, set(LINE_TYPE_RANGES), where)
    if "w" not in entry or "EA" not in entry:
        raise ValueError(f"{where} needs w [N/m, submerged weight per length] and EA [N]")
    for field_name, value in entry.items():
        _check_range(f"{where}.{field_name}", float(value), *LINE_TYPE_RANGES[field_name])
    return LineType(name, **{k: float(v) for k, v in entry.items()})


@dataclass(frozen=True)
class MooringLineSpec:
    """One mooring line of the sidecar (after azimuth patterns are expanded).

    Attributes:
        name: line name (a tendon's MJCF name).
        kind: ``"catenary"`` (quasi-static, :mod:`floatenv.mooring.quasistatic`) or
            ``"tendon"`` (a MuJoCo spatial tendon: a spring k = EA/L that pulls only when
            longer than its unstretched length L).
        fairlead: a site of the floating body, or a point [m] in the world frame at the
            design pose (the MJCF's body position), where the builder adds a site.
        anchor: a world point [m] (or, for tendons, a world site).
        segments: catenary segments (line type name, unstretched length [m]) from the anchor
            to the fairlead; several make a multi-segment line.
        length, EA, damping: a tendon's unstretched length [m], axial stiffness [N] and
            damping [N·s/m]; with all of them and the fairlead and anchor None, ``name`` is a
            tendon of the MJCF as it is.
        seabed_friction: catenary seabed friction coefficient [-].
    """

    name: str
    kind: str = "catenary"
    fairlead: str | tuple[float, float, float] | None = None
    anchor: str | tuple[float, float, float] | None = None
    segments: tuple[tuple[str, float], ...] = ()
    length: float | None = None
    EA: float | None = None
    damping: float = 0.0
    seabed_friction: float = 0.0

    @property
    def defined_in_mjcf(self) -> bool:
        return self.kind == "tendon" and self.fairlead is None and self.anchor is None


@dataclass(frozen=True)
class MooringSpec:
    """The sidecar's ``mooring:`` block: line types, lines and the catenary solver."""

    lines: tuple[MooringLineSpec, ...]
    line_types: dict[str, LineType] = field(default_factory=dict)
    method: str = "direct"


@dataclass(frozen=True)
class BemSpec:
    """The sidecar's ``bem:`` block: settings of the model's BEM database (Capytaine).

    ``omegas`` [rad/s], ``headings`` [rad] (waves travel towards, from +x), ``resolution``
    (panel size [m]); None: see :func:`floatenv.models.common.sidecar_model` (the database
    already cached for the geometry, else defaults).  ``hydrodynamics`` is the model's default
    (``potential`` or ``strip``), ``radiation`` the memory method.
    """

    omegas: tuple[float, ...] | None = None
    headings: tuple[float, ...] | None = None
    resolution: float | None = None
    hydrodynamics: str = "potential"
    radiation: str = "state_space"


@dataclass(frozen=True)
class PlatformSpec:
    """The platform part of a user model's sidecar.

    Attributes:
        depth: water depth [m].
        motion_point: body-frame point [m] (or a site of the body) whose motions are reported;
            None: the body's centre of mass.
        mooring: lines (None: unmoored, or moored by the MJCF alone).
        bem: potential-flow settings (None: strip theory by default).
        damping_ratios: linear damping from ratios ζ per DOF (``damping.ratios``).
        summary, source: one line for ``floatenv models`` and the source document.
        published: the source's data (e.g. ``natural_periods_s``) for tests and reports.
    """

    depth: float
    motion_point: str | tuple[float, float, float] | None = None
    mooring: MooringSpec | None = None
    bem: BemSpec | None = None
    damping_ratios: dict[str, float] = field(default_factory=dict)
    summary: str = ""
    source: str = ""
    published: dict = field(default_factory=dict)


def _point(value: Any, where: str) -> tuple[float, float, float]:
    try:
        out = tuple(float(x) for x in value)
    except (TypeError, ValueError):
        raise ValueError(f"{where} must be [x, y, z] in m, got {value!r}") from None
    if len(out) != 3 or not all(np.isfinite(out)):
        raise ValueError(f"{where} must be [x, y, z] in m (finite), got {value!r}")
    return out  # type: ignore[return-value]


def _site_or_point(value: Any, where: str) -> str | tuple[float, float, float]:
    return value if isinstance(value, str) else _point(value, where)


def _number(entry: dict, key: str, where: str, low: float, high: float,
            default: float | None = None) -> float | None:
    value = entry.get(key, default)
    if value is None:
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where}.{key} must be a number in [{low}, {high}], got "
                         f"{value!r}") from None
    _check_range(f"{where}.{key}", number, low, high)
    return number


def _keys(entry: Any, allowed: set[str], where: str) -> dict:
    if not isinstance(entry, dict):
        raise ValueError(f"{where} must be a mapping, got {entry!r}")
    reject_unknown(where, entry, allowed)
    return entry


def _pattern_point(value: Any, azimuth: float, where: str, default_z: float | None):
    """A point of an azimuth pattern: ``{radius, z}`` at ``azimuth`` [rad] from +x."""
    if isinstance(value, dict):
        entry = _keys(value, {"radius", "z"}, where)
        radius = _number(entry, "radius", where, 0.0, 1e6)
        z = _number(entry, "z", where, -1e5, 1e5, default_z)
        if radius is None or z is None:
            raise ValueError(f"{where} needs radius [m] and z [m]")
        return (radius * np.cos(azimuth), radius * np.sin(azimuth), z)
    raise ValueError(f"{where}: with azimuths_deg give {{radius: R, z: Z}} [m], got {value!r}")


_LINE_KEYS = {"name", "kind", "fairlead", "anchor", "segments", "length", "EA", "type",
              "damping", "seabed_friction", "azimuths_deg"}


def _mooring_lines(entry: dict, index: int, depth: float,
                   types: dict[str, LineType]) -> list[MooringLineSpec]:
    where = f"mooring.lines[{index}]"
    entry = _keys(entry, _LINE_KEYS, where)
    name = entry.get("name")
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"{where}.name must be an identifier (letters, digits, _), got {name!r}")
    kind = entry.get("kind", "catenary")
    if kind not in LINE_KINDS:
        raise ValueError(f"{where}.kind must be one of {LINE_KINDS}, got {kind!r}")
    segments: tuple[tuple[str, float], ...] = ()
    if kind == "catenary":
        raw = entry.get("segments")
        if not raw:
            raise ValueError(f"{where}.segments: a catenary needs segments [{{type, length}}, "
                             f"...] from the anchor to the fairlead")
        segs = []
        for k, seg in enumerate(raw):
            sw = f"{where}.segments[{k}]"
            seg = _keys(seg, {"type", "length"}, sw)
            if seg.get("type") not in types:
                raise ValueError(f"{sw}.type must name a mooring.line_types entry "
                                 f"({', '.join(types) or 'none defined'}), got "
                                 f"{seg.get('type')!r}")
            segs.append((seg["type"], _number(seg, "length", sw, 1e-6, 1e6)))
        segments = tuple(segs)
        if entry.get("fairlead") is None or entry.get("anchor") is None:
            raise ValueError(f"{where}: a catenary needs fairlead and anchor")
    ea = _number(entry, "EA", where, 1e-9, 1e15)
    if kind == "tendon" and ea is None and entry.get("type") is not None:
        if entry["type"] not in types:
            raise ValueError(f"{where}.type must name a mooring.line_types entry, got "
                             f"{entry['type']!r}")
        ea = types[entry["type"]].EA
    common = {"kind": kind, "segments": segments, "length": _number(entry, "length", where,
                                                                      1e-6, 1e6),
              "EA": ea, "damping": _number(entry, "damping", where, 0.0, 1e12, 0.0),
              "seabed_friction": _number(entry, "seabed_friction", where, 0.0, 10.0, 0.0)}
    if kind == "tendon" and (entry.get("fairlead") is None) != (entry.get("anchor") is None):
        raise ValueError(f"{where}: give a tendon both fairlead and anchor (a new tendon), or "
                         f"neither (a tendon of the MJCF)")
    if kind == "tendon" and entry.get("fairlead") is not None and (
            common["length"] is None or common["EA"] is None):
        raise ValueError(f"{where}: a new tendon needs length [m] and EA [N] (or type)")
    azimuths = entry.get("azimuths_deg")
    if azimuths is None:
        fairlead = entry.get("fairlead")
        anchor = entry.get("anchor")
        return [MooringLineSpec(
            name=name, fairlead=None if fairlead is None else
            _site_or_point(fairlead, f"{where}.fairlead"),
            anchor=None if anchor is None else _site_or_point(anchor, f"{where}.anchor"),
            **common)]
    out = []
    for k, az in enumerate(azimuths, start=1):
        a = np.radians(float(az))
        out.append(MooringLineSpec(
            name=f"{name}_{k}",
            fairlead=_pattern_point(entry.get("fairlead"), a, f"{where}.fairlead", None),
            anchor=_pattern_point(entry.get("anchor"), a, f"{where}.anchor", -depth),
            **common))
    return out


def mooring_from_dict(data: dict, depth: float) -> MooringSpec:
    """Validate the ``mooring:`` block (see ``docs/new_platform.md``)."""
    data = _keys(data, {"method", "line_types", "lines"}, "mooring")
    # "direct" by default: the bicubic table spans ±60 m of fairlead excursion (a full-scale
    # range, floatenv.loads), which a line much shorter than that cannot reach
    method = data.get("method", "direct")
    if method not in MOORING_METHODS:
        raise ValueError(f"mooring.method must be one of {MOORING_METHODS}, got {method!r}")
    types = {}
    for tname, entry in (data.get("line_types") or {}).items():
        types[str(tname)] = line_type_from_dict(str(tname), entry)
    lines: list[MooringLineSpec] = []
    for i, entry in enumerate(data.get("lines") or []):
        lines += _mooring_lines(entry, i, depth, types)
    names = [line.name for line in lines]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError(f"mooring.lines: duplicate line name(s) {duplicates}")
    return MooringSpec(lines=tuple(lines), line_types=types, method=method)


def bem_from_dict(data: dict | None) -> BemSpec:
    """Validate the ``bem:`` block: ``omegas`` ``{start, stop, n}`` [rad/s] or a list,
    ``headings_deg``, ``resolution`` [m], ``hydrodynamics``, ``radiation``."""
    data = _keys(data or {}, {"omegas", "headings_deg", "resolution", "hydrodynamics",
                              "radiation"}, "bem")
    omegas = data.get("omegas")
    if isinstance(omegas, dict):
        grid = _keys(omegas, {"start", "stop", "n"}, "bem.omegas")
        start = _number(grid, "start", "bem.omegas", 1e-4, 1e3)
        stop = _number(grid, "stop", "bem.omegas", 1e-4, 1e3)
        n = _number(grid, "n", "bem.omegas", 2, 1000)
        if None in (start, stop, n) or not start < stop:
            raise ValueError("bem.omegas needs start < stop [rad/s] and n ≥ 2")
        omegas = tuple(float(x) for x in np.linspace(start, stop, int(n)))
    elif omegas is not None:
        omegas = tuple(float(x) for x in omegas)
        if len(omegas) < 2 or omegas[0] <= 0 or not np.all(np.diff(omegas) > 0):
            raise ValueError("bem.omegas must be increasing frequencies > 0 [rad/s], at least 2")
    headings = data.get("headings_deg")
    if headings is not None:
        headings = tuple(float(np.radians(float(h))) for h in headings)
    hydrodynamics = data.get("hydrodynamics", "potential")
    if hydrodynamics not in HYDRODYNAMICS:
        raise ValueError(f"bem.hydrodynamics must be one of {HYDRODYNAMICS}, got "
                         f"{hydrodynamics!r}")
    radiation = data.get("radiation", "state_space")
    if radiation not in RADIATION_METHODS:
        raise ValueError(f"bem.radiation must be one of {RADIATION_METHODS}, got {radiation!r}")
    return BemSpec(omegas=omegas, headings=headings,
                   resolution=_number(data, "resolution", "bem", 1e-4, 1e3),
                   hydrodynamics=hydrodynamics, radiation=radiation)


def platform_from_dict(data: dict) -> PlatformSpec:
    """Validate the platform blocks of a user model's sidecar (:data:`PLATFORM_KEYS`)."""
    if data.get("depth") is None:
        raise ValueError("sidecar: depth (water depth [m], > 0) is required for a user model")
    depth = _number(data, "depth", "sidecar", 1e-3, 1e5)
    motion = data.get("motion_point")
    ratios = (data.get("damping") or {}).get("ratios") or {}
    for dof, zeta in _keys(ratios, set(DOF_NAMES), "damping.ratios").items():
        _check_range(f"damping.ratios.{dof}", float(zeta), 0.0, 2.0)
    published = data.get("published") or {}
    if not isinstance(published, dict):
        raise ValueError("published must be a mapping (the source's data)")
    for key in ("summary", "source"):
        if not isinstance(data.get(key, ""), str):
            raise ValueError(f"{key} must be a string")
    return PlatformSpec(
        depth=depth,
        motion_point=None if motion is None else _site_or_point(motion, "motion_point"),
        mooring=None if not data.get("mooring") else mooring_from_dict(data["mooring"], depth),
        bem=None if "bem" not in data else bem_from_dict(data["bem"]),
        damping_ratios={k: float(v) for k, v in ratios.items()},
        summary=data.get("summary", ""), source=data.get("source", ""), published=published)


def load_model_sidecar(path: str | Path) -> tuple[HydroSpec, PlatformSpec]:
    """Read a user model's sidecar: its force-term spec and its platform blocks; ValueError
    names the file and the field."""
    path = Path(path)
    hydro = load_spec(path)
    data = yaml.safe_load(path.read_text())
    try:
        return hydro, platform_from_dict(data)
    except ValueError as err:
        raise ValueError(f"{path}: {err}") from err
