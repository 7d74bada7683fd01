"""Water ballast pumped between tanks: the actuator system of the ``*Ballast`` environments.

Tanks are vertical cylinders fixed in the hull (axis position and bottom relative to the
model's CG, cross-section area A, height h).  Pumps move sea water between tank pairs at up
to ``max_rate`` [m³/s]; action a ∈ [−1, 1] of pump k gives q_k = a_k q_max,k from its
``source`` to its ``target`` tank.  The water never leaves the hull, so **the total mass is
constant**: the model's nominal mass includes the nominal tank contents, and at run time

    M  = M_dry + Σ ρ V_i                                 (= the nominal mass)
    c  = (M_dry c_dry + Σ ρ V_i p_i) / M                 p_i = tank axis + (0, 0, V_i / 2A)
    I_c = I_dry + M_dry S(c_dry − c) + Σ [I_w,i + ρ V_i S(p_i − c)],   S(d) = |d|² 1 − d dᵀ

with each tank's water a solid cylinder (I_w = m diag(r²/4 + ℓ²/12, r²/4 + ℓ²/12, r²/2),
ℓ = V/A; sloshing and the free-surface reduction of GM are neglected).  ``body_mass``,
``body_ipos``, ``body_inertia`` and ``body_iquat`` (principal axes of I_c) are written into the
MjModel once per control step; MuJoCo recomputes the composite inertia and the gravity load
from them at every step (``body_subtreemass`` stays valid because M is unchanged).

Pump power P = ρ g (max(Δz, 0) + H_loss) |q| / η with Δz the rise of the water surface from
source to target tank, H_loss the pipe loss head and η the pump efficiency.  A pump command
that would overfill or empty a tank ends the episode (``info["reason"] = "tank_limit"``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from floatenv.constants import GRAVITY, RHO_SEAWATER
from floatenv.envs.lines import MooringLines


@dataclass(frozen=True)
class Tank:
    """A vertical cylindrical tank: axis at (x, y), bottom at z, all relative to the CG in the
    body frame [m]; cross-section ``area`` [m²], ``height`` [m], nominal ``fill`` fraction."""

    name: str
    x: float
    y: float
    bottom: float
    area: float
    height: float
    fill: float = 0.5

    @property
    def capacity(self) -> float:
        """Volume [m³]."""
        return self.area * self.height


@dataclass(frozen=True)
class Pump:
    """Transfer pump from tank ``source`` to tank ``target`` (indices), up to ``max_rate``
    [m³/s] either way."""

    source: int
    target: int
    max_rate: float


@dataclass(frozen=True)
class BallastDesign:
    """Tanks, pumps, pump hydraulics and the lines' breaking load [N] (for observations)."""

    tanks: tuple[Tank, ...]
    pumps: tuple[Pump, ...]
    breaking_load: float
    head_loss: float = 5.0  # m
    efficiency: float = 0.7

    def describe(self) -> dict:
        return {"tanks": [{"name": t.name, "x_m": t.x, "y_m": t.y, "bottom_m": t.bottom,
                           "area_m2": t.area, "height_m": t.height,
                           "capacity_m3": t.capacity, "nominal_fill": t.fill}
                          for t in self.tanks],
                "pumps": [{"from": self.tanks[p.source].name, "to": self.tanks[p.target].name,
                           "max_rate_m3_s": p.max_rate} for p in self.pumps],
                "head_loss_m": self.head_loss, "pump_efficiency": self.efficiency,
                "line_breaking_load_N": self.breaking_load}


def _matrix_from_quat(quat: np.ndarray) -> np.ndarray:
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, float))
    return mat.reshape(3, 3)


def _shift(d: np.ndarray) -> np.ndarray:
    """Parallel-axis term S(d) = |d|² 1 − d dᵀ [m²]."""
    return float(d @ d) * np.eye(3) - np.outer(d, d)


class BallastSystem:
    """Tank contents and their effect on the body's mass properties (module docstring)."""

    def __init__(self, env, design: BallastDesign, static_mode: str = "azimuth") -> None:
        if static_mode not in ("azimuth", "vertical"):
            raise ValueError(f"static_mode must be 'azimuth' or 'vertical', got {static_mode!r}")
        self.static_mode = static_mode
        self.design = design
        sim = env.sim
        self.model = sim.model
        b = self.body = sim.body_id
        tanks = design.tanks
        if len(tanks) < 2 or not design.pumps:
            raise ValueError("ballast design: need at least two tanks and one pump")
        for p in design.pumps:
            if not (0 <= p.source < len(tanks) and 0 <= p.target < len(tanks)
                    and p.source != p.target and p.max_rate > 0):
                raise ValueError(f"ballast design: bad pump {p} (tank indices in "
                                 f"[0, {len(tanks) - 1}], max_rate > 0 m³/s)")
        self.n_actions = len(design.pumps)
        self.lines = MooringLines(sim, design.breaking_load)
        self.n_obs = len(tanks) + self.lines.n
        cg = np.asarray(sim.motion_point, float)
        self.axis = np.array([[cg[0] + t.x, cg[1] + t.y, cg[2] + t.bottom] for t in tanks])
        self.area = np.array([t.area for t in tanks])
        self.capacity = np.array([t.capacity for t in tanks])
        self.radius = np.sqrt(self.area / math.pi)
        self.nominal = np.array([t.fill for t in tanks]) * self.capacity
        self.azimuth = np.arctan2([t.y for t in tanks], [t.x for t in tanks])
        # incidence: dV = B q
        self.incidence = np.zeros((len(tanks), len(design.pumps)))
        for k, p in enumerate(design.pumps):
            self.incidence[p.source, k] = -1.0
            self.incidence[p.target, k] = 1.0
        self.max_rate = np.array([p.max_rate for p in design.pumps])
        # dry body = nominal body minus the nominal water
        m0 = float(self.model.body_mass[b])
        c0 = self.model.body_ipos[b].copy()
        i0 = _matrix_from_quat(self.model.body_iquat[b]) @ np.diag(self.model.body_inertia[b]) \
            @ _matrix_from_quat(self.model.body_iquat[b]).T
        self._nominal_props = (m0, c0.copy(), self.model.body_inertia[b].copy(),
                               self.model.body_iquat[b].copy())
        masses, points, level = self._water(self.nominal)
        md = m0 - masses.sum()
        if md <= 0:
            raise ValueError(f"ballast design: nominal water {masses.sum():.4g} kg exceeds the "
                             f"body mass {m0:.4g} kg")
        cd = (m0 * c0 - masses @ points) / md
        idry = i0 + m0 * _shift(c0 - cd) - self._water_inertia(masses, points, level, cd)
        self.dry = (md, cd, idry)
        self.volumes = self.nominal.copy()
        self._power = 0.0

    # ------------------------------------------------------------------------ mass props
    def _water(self, volumes: np.ndarray):
        """Water masses [kg] and centroids (body frame) [m] of the tanks (upright cylinders
        filled from their bottom point ``axis``)."""
        masses = RHO_SEAWATER * volumes
        level = volumes / self.area
        points = self.axis.copy()
        points[:, 2] += level / 2
        return masses, points, level

    def _water_inertia(self, masses: np.ndarray, points: np.ndarray, level: np.ndarray,
                       about: np.ndarray) -> np.ndarray:
        """Inertia of all tanks' water about the point ``about`` [kg m²]: each a solid
        cylinder, diag(r²/4 + h²/12, r²/4 + h²/12, r²/2) m, plus m S(p − about)."""
        side = masses * (self.radius**2 / 4 + level**2 / 12)
        own = np.diag([side.sum(), side.sum(), (masses * self.radius**2 / 2).sum()])
        d = points - about
        return own + (masses @ np.einsum("ij,ij->i", d, d)) * np.eye(3) - (masses * d.T) @ d

    def mass_properties(self, volumes: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """Total mass [kg], CoM (body frame) [m] and inertia about the CoM [kg m²]."""
        md, cd, idry = self.dry
        masses, points, level = self._water(volumes)
        mass = md + masses.sum()
        com = (md * cd + masses @ points) / mass
        inertia = idry + md * _shift(cd - com) + self._water_inertia(masses, points, level, com)
        return float(mass), com, inertia

    def apply_mass(self) -> None:
        """Write the mass properties of the current tank contents into the MjModel."""
        mass, com, inertia = self.mass_properties(self.volumes)
        # MuJoCo's own 3×3 eigensolver: deterministic (LAPACK's results can depend on memory
        # alignment, which broke bit-identical episodes), and it returns the frame quaternion
        w, vec, quat = np.empty(3), np.empty(9), np.empty(4)
        mujoco.mju_eig3(w, vec, quat, np.ascontiguousarray(0.5 * (inertia + inertia.T)).ravel())
        b = self.body
        self.model.body_mass[b] = mass
        self.model.body_ipos[b] = com
        self.model.body_inertia[b] = w
        self.model.body_iquat[b] = quat

    # --------------------------------------------------------------------- env interface
    def static_dim(self) -> int:
        return 1

    def static_state(self, theta: np.ndarray, heading: float) -> np.ndarray:
        """Fills (normalised 2f − 1) of a static setting s = theta[0] ∈ [−1, 1]:
        V_i = V_nom,i + s c w_i with w_i = cos(φ_i − heading) (``azimuth``: water moved along
        ``heading`` [rad], for a ring of tanks) or w = +1 for the lowest tank and −1 for the
        highest (``vertical``: s = 1 moves the water down); c is the largest amount every tank
        can give or take."""
        s = float(np.clip(theta[0], -1.0, 1.0))
        c = float(np.min(np.minimum(self.nominal, self.capacity - self.nominal)))
        if self.static_mode == "vertical":
            z = self.axis[:, 2]
            w = -(z - z.mean()) / max(np.abs(z - z.mean()).max(), 1e-12)
        else:
            w = np.cos(self.azimuth - heading)
        vol = self.nominal + s * c * w
        vol *= self.nominal.sum() / vol.sum()
        return 2 * np.clip(vol / self.capacity, 0, 1) - 1

    def reset(self, env, state) -> None:
        if state is None:
            self.volumes = self.nominal.copy()
        else:
            fills = np.asarray(state, float).reshape(-1)
            if fills.shape != (len(self.capacity),) or not np.all(np.isfinite(fills)) \
                    or np.any(np.abs(fills) > 1):
                raise ValueError(f"actuator_state: {len(self.capacity)} tank fills 2f−1 in "
                                 f"[−1, 1] expected, got {np.asarray(state).tolist()}")
            vol = (fills + 1) / 2 * self.capacity
            if abs(vol.sum() - self.nominal.sum()) > 1e-6 * max(self.nominal.sum(), 1e-9):
                raise ValueError(f"actuator_state: tank fills must keep the total ballast "
                                 f"volume {self.nominal.sum():.6g} m³ (water is only "
                                 f"transferred), got {vol.sum():.6g} m³")
            self.volumes = vol
        self.apply_mass()
        env._max_tension_ratio = 0.0

    def begin_step(self, env, action: np.ndarray) -> str | None:
        q = action * self.max_rate
        dv = self.incidence @ q * env.control_dt
        new = self.volumes + dv
        tol = 1e-9 * self.capacity
        if np.any(new < -tol) or np.any(new > self.capacity + tol):
            return "tank_limit"
        level = self.volumes / self.area + self.axis[:, 2]
        d = self.design
        power = 0.0
        for k, p in enumerate(d.pumps):
            rise = level[p.target] - level[p.source] if q[k] > 0 else \
                level[p.source] - level[p.target]
            power += RHO_SEAWATER * GRAVITY * (max(rise, 0.0) + d.head_loss) * abs(q[k])
        self._power = power / d.efficiency
        new = np.clip(new, 0.0, self.capacity)
        if not np.array_equal(new, self.volumes):  # the pumps ran: new mass properties
            self.volumes = new
            self.apply_mass()
        self.lines.start_block()
        return None

    def energy(self, env, tendon: np.ndarray, seconds: float) -> float:
        """Pump energy over ``seconds`` of the step [J] (the power is constant over it)."""
        return self._power * seconds

    def check(self, env, tendon: np.ndarray) -> tuple[int, str | None]:
        """(index, "line_break") of the first physics step with a line above its breaking
        load, or (−1, None); ``tendon``: the tendon lines' tensions over the block."""
        first, worst, _ = self.lines.block_peaks(tendon)
        env._max_tension_ratio = max(env._max_tension_ratio, worst)
        return (first, "line_break") if first >= 0 else (-1, None)

    def command_towards(self, state: np.ndarray, dt: float) -> np.ndarray:
        """Pump commands in [−1, 1] that move the tanks towards ``state`` (fills 2f − 1) as
        fast as the pumps allow: the least-norm flows q with B q = ΔV / dt, scaled down
        together (same direction) when one exceeds its rate; ``dt`` [s] the control step."""
        target = (np.asarray(state, float) + 1) / 2 * self.capacity
        q, *_ = np.linalg.lstsq(self.incidence, (target - self.volumes) / dt, rcond=None)
        a = q / self.max_rate
        return a / max(1.0, float(np.abs(a).max()))

    def fills(self) -> np.ndarray:
        return self.volumes / self.capacity

    def get_state(self) -> dict:
        """Tank volumes and the step's pump power (with the simulation's, the whole state)."""
        return {"volumes": self.volumes.copy(), "power": self._power}

    def set_state(self, env, state: dict) -> None:
        self.volumes = np.array(state["volumes"], float)
        self._power = float(state["power"])
        self.apply_mass()

    def observation(self, env) -> np.ndarray:
        return np.concatenate([2 * self.fills() - 1,
                               self.lines.tensions() / self.lines.breaking_load])

    def describe(self) -> dict:
        mass, com, _ = self.mass_properties(self.volumes)
        return {"fills": self.fills().tolist(), "volumes_m3": self.volumes.tolist(),
                "mass_kg": mass, "com_m": com.tolist()}
