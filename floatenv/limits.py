"""Physical limits of a platform model: where a run stops being physically valid.

Each bundled model declares, in the ``limits:`` block of its hydrodynamic sidecar
(``models/<name>/<name>.hydro.yaml``)::

    limits:
      inclination_deg: 30        # hull axis from the vertical beyond which the run is invalid
      seabed_clearance_m: 0.0    # the platform's lowest point stays this far above the seabed
      deck: [column_upper]       # geoms whose top face is the deck
      deck_immersion_m: null     # how far the deck may go below the still-water level
                                 # (null: as far as it stands above it, its freeboard)
      line_breaking_load_N: null # per line [N] (a number, or {line: N}); null: the catenary
                                 # line types' MBL where they give one, else not checked

and :func:`resolve_limits` turns it into a :class:`PlatformLimits` of the built model (the
points of its geometry at the equilibrium), which :class:`floatenv.simulation.Simulation` checks
after every ``step`` call (``SimulationDiverged`` subclass ``LimitExceeded`` naming the limit)
and the environments check on every control step's sensor history (``terminated`` with
``info["reason"]`` the limit's name).  The limits, by name:

``inclination``
    angle θ between the hull's equilibrium vertical and the world vertical,
    cos θ = R₃₃ of the rotation from the equilibrium.  The force models are first order in the
    rotation (linear hydrostatics, wave kinematics at the members' mean positions, BEM
    coefficients at the mean pose): their neglected terms grow as 1 − cos θ (13 % at 30°).
``seabed``
    the lowest corner of the platform's geom bounding boxes below z = −h + clearance: the hull
    would be in the seabed.
``deck``
    the deck (the top face of the ``deck`` geoms, each at its centre) deeper below the
    still-water level than ``deck_immersion_m``: with the default (its freeboard) the platform
    has sunk by twice its freeboard, where the linear hydrostatic restoring force is twice the
    physical one (the reserve buoyancy above the deck does not exist).  Transient deck wetness
    in waves is not a limit: the 1:100 spar's validation RAO at resonance (H = 8 cm,
    T = 2.25 s, heave 0.21 m) dips its top 0.09 m under the still-water level.
``line_break``
    a mooring line's tension above its minimum breaking load.

Vertical positions of body points follow from the motions (n, 6) at the motion point
(surge, sway, heave [m], rotation vector [rad], :meth:`Simulation.motions
<floatenv.simulation.Simulation.motions>`): with q the point's offset from the motion point at
the equilibrium (world axes) and R the rotation from the equilibrium (Rodrigues),

    z(t) = z₀ + ζ₃(t) + R₃·q,   R₃ = cos θ e_z + sin θ (−k_y, k_x, 0) + (1 − cos θ) k_z k,

k the unit rotation axis — one (n, 3) × (3, m) product per block of samples.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from floatenv.checks import reject_unknown

LIMIT_NAMES = ("inclination", "seabed", "deck", "line_break")
LIMIT_KEYS = ("inclination_deg", "seabed_clearance_m", "deck", "deck_immersion_m",
              "line_breaking_load_N")
#: suffixes of the catenary and lumped-mass entries of ``Simulation.line_names``
_LINE_ENDS = ("_fairlead", "_anchor")


@dataclass(frozen=True)
class LimitSpec:
    """The sidecar's ``limits:`` block (see the module docstring; SI units, angles in deg)."""

    inclination_deg: float = 30.0
    seabed_clearance_m: float = 0.0
    deck: tuple[str, ...] = ()
    deck_immersion_m: float | None = None
    #: the ``line_breaking_load_N`` key [N]: one value for every line, or per line name
    line_breaking_load: float | dict[str, float] | None = None


def _number(where: str, value: Any, low: float, high: float, unit: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if isinstance(value, bool) or not (math.isfinite(number) and low <= number <= high):
        raise ValueError(f"limits.{where} must be a number in [{low:g}, {high:g}] {unit}, "
                         f"got {value!r}")
    return number


def limits_from_dict(data: Any) -> LimitSpec | None:
    """Validate a sidecar's ``limits:`` block (None: the model declares none)."""
    if data is None:
        return None
    if not isinstance(data, dict):
        raise ValueError(f"limits must be a mapping with keys {', '.join(LIMIT_KEYS)}, got "
                         f"{data!r}")
    reject_unknown("limits", data, LIMIT_KEYS)
    out: dict[str, Any] = {}
    if "inclination_deg" in data:
        out["inclination_deg"] = _number("inclination_deg", data["inclination_deg"], 1.0, 180.0,
                                         "deg")
    if "seabed_clearance_m" in data:
        out["seabed_clearance_m"] = _number("seabed_clearance_m", data["seabed_clearance_m"],
                                            0.0, 1e4, "m")
    deck = data.get("deck") or ()
    if isinstance(deck, str) or not all(isinstance(g, str) and g for g in deck):
        raise ValueError(f"limits.deck must be a list of geom names, got {deck!r}")
    out["deck"] = tuple(deck)
    if data.get("deck_immersion_m") is not None:
        out["deck_immersion_m"] = _number("deck_immersion_m", data["deck_immersion_m"], 0.0,
                                          1e4, "m")
    mbl = data.get("line_breaking_load_N")
    if isinstance(mbl, dict):
        out["line_breaking_load"] = {str(k): _number(f"line_breaking_load_N.{k}", v, 1e-6,
                                                     1e12, "N") for k, v in mbl.items()}
    elif mbl is not None:
        out["line_breaking_load"] = _number("line_breaking_load_N", mbl, 1e-6, 1e12, "N")
    return LimitSpec(**out)


@dataclass(frozen=True)
class PlatformLimits:
    """The limits of one built model, resolved on its geometry at the equilibrium.

    Attributes:
        model: model name (for messages).
        max_inclination: [rad].
        ref_z: height of the motion point at the equilibrium [m].
        seabed_z: the lowest allowed height of any platform point [m] (−depth + clearance).
        keel: (3, K) offsets of the platform's bounding-box corners from the motion point at
            the equilibrium, world axes [m]; ``deck`` (3, D) those of the deck points.
        deck_floor: the lowest allowed height of a deck point [m] (−immersion).
        breaking_load: line name → minimum breaking load [N].
    """

    model: str
    max_inclination: float
    ref_z: float
    seabed_z: float
    keel: np.ndarray
    deck: np.ndarray = field(default_factory=lambda: np.zeros((3, 0)))
    deck_floor: float = -math.inf
    breaking_load: dict[str, float] = field(default_factory=dict)
    #: the same points (3, K + D) in the body frame, from the body origin [m], and the body
    #: axis that is vertical at the equilibrium (for :meth:`check_pose`)
    body_points: np.ndarray = field(default_factory=lambda: np.zeros((3, 0)))
    up_body: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def __post_init__(self) -> None:
        object.__setattr__(self, "_cos_max", math.cos(self.max_inclination))
        object.__setattr__(self, "_points", np.hstack([self.keel, self.deck]))
        for part, points in (("keel", self.keel), ("deck", self.deck)):  # for _clear
            low = float(points[2].min()) if points.size else 0.0
            reach = float(np.sqrt((points**2).sum(axis=0)).max()) if points.size else 0.0
            object.__setattr__(self, f"_{part}_low", low)
            object.__setattr__(self, f"_{part}_reach", reach)

    # ------------------------------------------------------------------------ queries
    @property
    def keel_z0(self) -> float:
        """Height of the platform's lowest point at the equilibrium [m]."""
        return self.ref_z + float(self.keel[2].min())

    @property
    def deck_z0(self) -> float:
        """Height of the lowest deck point at the equilibrium (the freeboard) [m]."""
        return self.ref_z + float(self.deck[2].min()) if self.deck.size else math.inf

    def heave_range(self, deck: bool = True) -> tuple[float, float]:
        """Static heave offsets [m] (no rotation) that keep the platform above the seabed
        (and, with ``deck``, its deck above ``deck_floor``)."""
        low = self.seabed_z - self.keel_z0
        if deck and self.deck.size:
            low = max(low, self.deck_floor - self.deck_z0)
        return low, math.inf

    def breaking_loads(self, names: tuple[str, ...]) -> np.ndarray:
        """MBL [N] of each entry of ``Simulation.line_names`` (inf where none is declared)."""
        out = np.full(len(names), np.inf)
        for i, name in enumerate(names):
            base = name
            for end in _LINE_ENDS:
                if name.endswith(end) and name not in self.breaking_load:
                    base = name[: -len(end)]
            out[i] = self.breaking_load.get(base, np.inf)
        return out

    def without_lines(self) -> PlatformLimits:
        """These limits without line breaking (a caller that checks its lines itself)."""
        return replace(self, breaking_load={})

    def describe(self) -> dict:
        """The limits in SI units (angles in deg, labelled) for reports and JSON."""
        return {"inclination_deg": math.degrees(self.max_inclination),
                "seabed_z_m": self.seabed_z, "keel_z_m": self.keel_z0,
                "deck_z_m": None if not self.deck.size else self.deck_z0,
                "deck_floor_m": None if not self.deck.size else self.deck_floor,
                "line_breaking_load_N": dict(self.breaking_load)}

    # -------------------------------------------------------------------------- check
    def first_crossing(self, motions: np.ndarray, tensions: np.ndarray | None = None,
                       breaking: np.ndarray | None = None) -> tuple[int, str | None, str]:
        """(index, limit, message) of the first sample of ``motions`` (n, 6) [m, rad] beyond a
        limit — ``tensions`` (n, L) [N] against ``breaking`` (L,) [N] too, if given — or
        ``(n, None, "")``."""
        m = np.asarray(motions, float)
        n = len(m)
        if n == 0:
            return 0, None, ""
        r = m[:, 3:6]
        theta2 = np.einsum("ij,ij->i", r, r)
        lines = tensions is not None and breaking is not None and len(breaking)
        if not lines and self._clear(float(theta2.max()), float(m[:, 2].min())):
            return n, None, ""
        theta = np.sqrt(theta2)
        k = r / np.maximum(theta, 1e-300)[:, None]
        c, s = np.cos(theta), np.sin(theta)
        row = ((1.0 - c) * k[:, 2])[:, None] * k
        row[:, 0] -= s * k[:, 1]
        row[:, 1] += s * k[:, 0]
        row[:, 2] += c
        # row = third row of R: R₃₃ = cos of the inclination; R₃·q the points' height change
        z = (self.ref_z + m[:, 2])[:, None] + row @ self._points
        nk = self.keel.shape[1]
        masks = [row[:, 2] < self._cos_max, z[:, :nk].min(axis=1) < self.seabed_z]
        if self.deck.size:
            masks.append(z[:, nk:].min(axis=1) < self.deck_floor)
        else:
            masks.append(np.zeros(n, bool))
        if lines:
            masks.append((np.asarray(tensions, float) > breaking).any(axis=1))
        bad = np.column_stack(masks)
        rows = np.flatnonzero(bad.any(axis=1))
        if rows.size == 0:
            return n, None, ""
        i = int(rows[0])
        which = int(np.argmax(bad[i]))
        return i, LIMIT_NAMES[which], self._message(LIMIT_NAMES[which], row[i], z[i, :nk],
                                                    z[i, nk:], tensions, breaking, i)

    def check_pose(self, origin_z: float, row: np.ndarray, tensions: np.ndarray | None = None,
                   breaking: np.ndarray | None = None) -> tuple[str | None, str]:
        """(limit, message) of one state from the body's pose — its origin's height [m] and
        the third row of its rotation matrix (body to world) — or ``(None, "")``: the one-state
        check of a simulation step, without the motions."""
        z = origin_z + row @ self.body_points
        nk = self.keel.shape[1]
        if row @ self.up_body < self._cos_max:
            name = "inclination"
        elif z[:nk].min() < self.seabed_z:
            name = "seabed"
        elif nk < len(z) and z[nk:].min() < self.deck_floor:
            name = "deck"
        elif tensions is not None and breaking is not None and np.any(tensions > breaking):
            name = "line_break"
        else:
            return None, ""
        cos = float(row @ self.up_body)
        incl = np.array([0.0, 0.0, cos])
        t = None if tensions is None else np.asarray(tensions, float)[None]
        return name, self._message(name, incl, z[:nk], z[nk:], t, breaking, 0)

    def _clear(self, theta2_max: float, heave_min: float) -> bool:
        """Whether no sample can be beyond a motion limit, from bounds alone: a rotation by
        at most θ tilts by at most θ and lowers a point at distance |q| by at most |q| θ."""
        theta = math.sqrt(theta2_max)
        if theta > self.max_inclination:
            return False
        base = self.ref_z + heave_min
        if base + self._keel_low - self._keel_reach * theta < self.seabed_z:
            return False
        return not (self.deck.size
                    and base + self._deck_low - self._deck_reach * theta < self.deck_floor)

    def _message(self, name: str, row: np.ndarray, keel: np.ndarray, deck: np.ndarray,
                 tensions, breaking, i: int) -> str:
        if name == "inclination":
            angle = math.degrees(math.acos(float(np.clip(row[2], -1.0, 1.0))))
            return (f"{self.model} inclined {angle:.1f} deg, beyond its limit "
                    f"{math.degrees(self.max_inclination):g} deg")
        if name == "seabed":
            return (f"{self.model}'s lowest point reached z = {keel.min():.3g} m, below the "
                    f"seabed limit {self.seabed_z:.3g} m")
        if name == "deck":
            return (f"{self.model}'s deck went to z = {deck.min():.3g} m, below its limit "
                    f"{self.deck_floor:.3g} m (sunk)")
        ratio = np.asarray(tensions, float)[i] / breaking
        j = int(np.argmax(ratio))
        return (f"a mooring line of {self.model} reached {ratio[j]:.2f} × its breaking load "
                f"{breaking[j]:.4g} N")


# ------------------------------------------------------------------------------ resolution
_SIGNS = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)


def _platform_geoms(model, body: int) -> list[int]:
    import mujoco

    root = model.body_rootid[body]
    return [g for g in range(model.ngeom)
            if model.body_rootid[model.geom_bodyid[g]] == root
            and model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]


def _line_mbl(line: Any) -> float | None:
    """The smallest MBL [N] of a catenary or lumped line's segments (None if one has none)."""
    segments = getattr(line, "segments", None) or getattr(line, "sections", None) or ()
    values = [getattr(getattr(s, "line_type", None), "MBL", None) for s in segments]
    if not values or any(v is None for v in values):
        return None
    return float(min(values))


def resolve_limits(built: Any) -> PlatformLimits | None:
    """:class:`PlatformLimits` of a :class:`~floatenv.models.registry.BuiltModel` from its
    sidecar's ``limits:`` block (None if it declares none); ValueError names a deck geom
    the model does not have."""
    import mujoco

    spec: LimitSpec | None = getattr(built.hydro, "limits", None)
    if spec is None:
        return None
    model = built.model
    data = mujoco.MjData(model)
    built.reset(model, data)
    mujoco.mj_kinematics(model, data)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, built.body)
    rot = data.xmat[body].reshape(3, 3)
    ref = data.xpos[body] + rot @ np.asarray(built.motion_point, float)
    corners = []
    for g in _platform_geoms(model, body):
        aabb = model.geom_aabb[g]
        local = aabb[:3] + _SIGNS * aabb[3:]
        corners.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    keel = (np.vstack(corners) - ref).T if corners else np.zeros((3, 1))
    deck_points = []
    for name in spec.deck:
        g = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
        if g < 0:
            raise ValueError(f"{built.name}: limits.deck names geom {name!r}, which the model "
                             f"does not have")
        aabb = model.geom_aabb[g]
        ends = aabb[:3] + np.array([[0.0, 0.0, aabb[5]], [0.0, 0.0, -aabb[5]]])
        ends = data.geom_xpos[g] + ends @ data.geom_xmat[g].reshape(3, 3).T
        deck_points.append(ends[np.argmax(ends[:, 2])])  # centre of the upper face
    deck = (np.array(deck_points) - ref).T if deck_points else np.zeros((3, 0))
    floor = -math.inf
    if deck_points:
        freeboard = float(np.min(np.array(deck_points)[:, 2]))
        immersion = freeboard if spec.deck_immersion_m is None else spec.deck_immersion_m
        floor = -max(immersion, 0.0)
    offsets = np.hstack([keel, deck]) + (ref - data.xpos[body])[:, None]
    return PlatformLimits(model=built.name, max_inclination=math.radians(spec.inclination_deg),
                          ref_z=float(ref[2]), seabed_z=-float(built.depth)
                          + spec.seabed_clearance_m, keel=keel, deck=deck, deck_floor=floor,
                          breaking_load=_breaking_loads(built, spec),
                          body_points=rot.T @ offsets, up_body=rot[2].copy())


def _breaking_loads(built: Any, spec: LimitSpec) -> dict[str, float]:
    names = list(built.lines) + [ln.name for ln in built.catenary_lines] \
        + [ln.name for ln in built.lumped_lines]
    given = spec.line_breaking_load
    out: dict[str, float] = {}
    if isinstance(given, dict):
        unknown = set(given) - set(names)
        if unknown:
            raise ValueError(f"{built.name}: limits.line_breaking_load_N names unknown line(s) "
                             f"{sorted(unknown)}; lines: {', '.join(names) or 'none'}")
        out.update(given)
    elif given is not None:
        out.update(dict.fromkeys(names, float(given)))
    for line in (*built.catenary_lines, *built.lumped_lines):
        mbl = _line_mbl(line)
        if line.name not in out and mbl is not None:
            out[line.name] = mbl
    return out
