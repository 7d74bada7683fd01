"""Simulation: one MuJoCo model + data + hydrodynamic force model + sea state.

This is the one obvious way in for analysis code and environments::

    sim = Simulation(build("spar_heaveplate", plate_ratio=1.56),
                     sea=SeaState.regular(height=0.08, period=1.5, depth=3.0))
    record = sim.run(duration=60.0)

Motions are reported at the model's motion point (its CG) relative to the equilibrium:
surge, sway, heave [m] and roll, pitch, yaw [rad] (components of the small-rotation vector
in world axes, equal to the Euler angles to first order).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from floatenv.hydrodynamics import callback
from floatenv.hydrodynamics.forces import HydroForceModel, apply_added_mass
from floatenv.hydrodynamics.potential import PotentialFlowModel
from floatenv.hydrodynamics.spec import DOF_NAMES, HydroSpec
from floatenv.models.registry import BuiltModel
from floatenv.mooring.quasistatic import QuasiStaticMooring
from floatenv.mooring.tendons import line_tension
from floatenv.rigid import rotation_from_vector, rotation_vector
from floatenv.waves import SeaState


class SimulationDiverged(RuntimeError):
    """The state became non-finite or left the physically possible range."""


@dataclass
class Record:
    """Time series of one run: ``time`` (T,) s, ``motions`` (T,6) m/rad, ``tensions`` (T,L) N."""

    time: np.ndarray
    motions: np.ndarray
    velocities: np.ndarray
    tensions: np.ndarray
    elevation: np.ndarray
    line_names: tuple[str, ...] = ()
    info: dict = field(default_factory=dict)

    def dof(self, name: str) -> np.ndarray:
        """Motion history of one DOF by name (surge … yaw)."""
        return self.motions[:, DOF_NAMES.index(name)]


class Simulation:
    """A platform in a sea state.

    Args:
        built: a :class:`BuiltModel` from :func:`floatenv.models.build`.
        sea: sea state (default: still water at the model's depth).
        hydro: override the model's hydrodynamic spec (e.g. ``built.hydro.with_settings(...)``).
        ramp_time: waves and current grow from zero over this time [s] (cosine ramp), so that
            start-up transients stay small.
        timestep: physics time step [s] (default: the model's).
    """

    def __init__(
        self,
        built: BuiltModel,
        sea: SeaState | None = None,
        hydro: HydroSpec | None = None,
        ramp_time: float = 0.0,
        timestep: float | None = None,
    ) -> None:
        self.built = built
        self.model = copy_model(built.model)
        if timestep is not None:
            check_timestep(timestep)
            self.model.opt.timestep = timestep
        self.sea = sea if sea is not None else SeaState.still(built.depth)
        self.hydro = HydroForceModel(self.model, hydro or built.hydro, self.sea)
        self.data = mujoco.MjData(self.model)
        apply_added_mass(self.model, self.hydro, self.data)
        built.reset(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)
        self.hydro.set_reference(self.model, self.data)
        self.hydro.ramp_time = float(ramp_time)
        callback.register(self.data, self.hydro)
        self.force_models: list = []  # further force models (see add_force_model)
        if built.potential is not None:
            self.add_force_model(PotentialFlowModel(self.model, built.body, built.potential,
                                                    self.sea, method=built.radiation,
                                                    axes=tuple(self.hydro.axes)))
        if built.catenary_lines:
            self.add_force_model(QuasiStaticMooring(self.model, list(built.catenary_lines),
                                                    built.mooring_method))
        lumped = getattr(built, "lumped_lines", ())  # dynamic lines (floatenv.mooring.lumped)
        if lumped:
            from floatenv.mooring.lumped import LumpedLineModel

            self.add_force_model(LumpedLineModel(self.model, list(lumped), self.sea))
        self.body_id = self.hydro.body_id
        self._ref_pos = self.data.xpos[self.body_id].copy()
        self._ref_quat = self.data.xquat[self.body_id].copy()
        self.motion_point = np.asarray(built.motion_point, float)
        self._ref_point = self._point_world()
        self.line_ids = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_TENDON, n)
                         for n in built.lines]
        self.max_excursion = 10.0 * max(built.depth, 1.0)
        if timestep is not None:
            self._check_resolution(timestep)

    def _check_resolution(self, timestep: float, steps_per_period: float = 10.0) -> None:
        """ValueError if ``timestep`` resolves the shortest natural period with < 10 steps.

        RK4 stays stable up to ω dt ≈ 2.8, but the response is wrong long before that; ten
        steps per period keeps the period error of the integrator below 0.1 %.
        """
        from floatenv.analysis.linear import linearise

        periods = linearise(self).natural_periods()
        shortest = float(periods[np.isfinite(periods)].min()) if np.isfinite(periods).any() \
            else np.inf
        if timestep > shortest / steps_per_period:
            self.close()
            raise ValueError(f"timestep={timestep} s is too large for {self.built.name}: its "
                             f"shortest natural period is {shortest:.4g} s, so timestep must be "
                             f"≤ {shortest / steps_per_period:.4g} s")

    # ------------------------------------------------------------------------------ state
    def reset(self, offsets: dict[str, float] | None = None, settle: bool = False) -> None:
        """Back to equilibrium at t = 0, optionally displaced: ``{"heave": 0.05, "pitch": 0.1}``.

        Translations [m] move the motion point; rotations [rad] turn the body about it.
        ``settle``: start from the still-water static equilibrium of the model's *current*
        mass properties and line lengths (after moving ballast or paying out line, see
        :func:`floatenv.analysis.linear.static_offset`) instead of the design's; the motions
        stay relative to the design's equilibrium.
        """
        move = None
        if settle:  # first: the solver's probe runs the force models, which are reset next
            from floatenv.analysis.linear import static_offset

            move = static_offset(self)
        self.built.reset(self.model, self.data)
        for force_model in self.force_models:
            if hasattr(force_model, "reset"):
                force_model.reset()
        if move is not None and np.any(move):
            full = np.zeros(self.model.nv)
            full[self.hydro.dofs] = move
            mujoco.mj_integratePos(self.model, self.data.qpos, full, 1.0)
        if offsets:
            self.displace(offsets)
        mujoco.mj_forward(self.model, self.data)

    def displace(self, offsets: dict[str, float]) -> None:
        """Displace the body from its current pose (see :meth:`reset`)."""
        unknown = set(offsets) - set(DOF_NAMES)
        if unknown:
            raise ValueError(f"unknown DOF(s) {sorted(unknown)}; allowed: {', '.join(DOF_NAMES)}")
        if not self.hydro.free:
            self._displace_joints(offsets)
            return
        qadr = self.model.jnt_qposadr[self.model.body_jntadr[self.body_id]]
        qpos = self.data.qpos
        rotvec = np.array([offsets.get(k, 0.0) for k in ("roll", "pitch", "yaw")])
        trans = np.array([offsets.get(k, 0.0) for k in ("surge", "sway", "heave")])
        if np.any(rotvec):
            # rotate about the motion point: the origin moves by (R - I)(p0 - g)
            rot = rotation_from_vector(rotvec)
            mujoco.mj_forward(self.model, self.data)
            g = self._point_world()
            origin = self.data.xpos[self.body_id].copy()
            qpos[qadr:qadr + 3] = g + rot @ (origin - g)
            quat = np.empty(4)
            mujoco.mju_mat2Quat(quat, rot.ravel())
            new = np.empty(4)
            mujoco.mju_mulQuat(new, quat, qpos[qadr + 3:qadr + 7].copy())
            qpos[qadr + 3:qadr + 7] = new
        qpos[qadr:qadr + 3] += trans
        self.data.qvel[self.hydro.dofs] = 0.0

    def _displace_joints(self, offsets: dict[str, float]) -> None:
        """Slide/hinge bodies: add the offsets to the joints (rotations about the origin)."""
        axes = list(self.hydro.axes)
        first = self.model.body_jntadr[self.body_id]
        for name, value in offsets.items():
            k = DOF_NAMES.index(name)
            if value and k not in axes:
                held = [n for i, n in enumerate(DOF_NAMES) if i not in axes]
                raise ValueError(f"{name} is held by {self.built.name}'s joints (held: "
                                 f"{', '.join(held)})")
            if value:
                j = first + axes.index(k)
                self.data.qpos[self.model.jnt_qposadr[j]] += value
        self.data.qvel[self.hydro.dofs] = 0.0

    def _point_world(self) -> np.ndarray:
        b = self.body_id
        return self.data.xpos[b] + self.data.xmat[b].reshape(3, 3) @ self.motion_point

    def motions(self) -> np.ndarray:
        """Surge, sway, heave [m], roll, pitch, yaw [rad] of the motion point."""
        b = self.body_id
        trans = self._point_world() - self._ref_point
        return np.concatenate([trans, rotation_vector(self.data.xquat[b], self._ref_quat)])

    def velocities(self) -> np.ndarray:
        """Velocity of the motion point [m/s] and angular velocity [rad/s], world frame."""
        vel = np.empty(6)
        # velocity of the body origin (mjOBJ_XBODY), then moved to the motion point
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_XBODY,
                                 self.body_id, vel, 0)
        omega, v = vel[:3], vel[3:]
        arm = self._point_world() - self.data.xpos[self.body_id]
        return np.concatenate([v + np.cross(omega, arm), omega])

    def line_tensions(self) -> np.ndarray:
        """Mooring line tensions [N] in the order of :attr:`line_names`: each tendon line
        (≥ 0: a line never pushes; both ends carry it), then the fairlead and anchor tension of
        each quasi-static catenary and lumped-mass line."""
        out = [line_tension(self.model, self.data, i) for i in self.line_ids]
        for m in self.force_models:
            if isinstance(m, QuasiStaticMooring):
                out += np.column_stack(m.tensions(self.data)).ravel().tolist()
            elif hasattr(m, "fairlead_tension") and hasattr(m, "anchor_tension"):
                fair = np.atleast_1d(m.fairlead_tension(self.data, None))
                anchor = np.atleast_1d(m.anchor_tension(self.data, None))
                out += np.column_stack([fair, anchor]).ravel().tolist()
        return np.array(out, dtype=float)

    @property
    def line_names(self) -> tuple[str, ...]:
        """Names of the :meth:`line_tensions` entries: tendon names, then
        ``<line>_fairlead`` and ``<line>_anchor`` of each catenary or lumped-mass line."""
        names = list(self.built.lines)
        for m in self.force_models:
            if isinstance(m, QuasiStaticMooring) or (hasattr(m, "fairlead_tension")
                                                     and hasattr(m, "anchor_tension")):
                names += [f"{ln.name}_{end}" for ln in m.lines for end in ("fairlead", "anchor")]
        return tuple(names)

    def add_force_model(self, force_model) -> None:
        """Apply another force model (mooring lines, potential flow) to this simulation's
        data at every passive-force evaluation; linearisation includes it.

        A model with an ``added_mass`` matrix (6×6 about the body origin, e.g. A∞ of a BEM
        database) has its diagonal added to the armature and its off-diagonal part applied
        explicitly; one with ``after_step(model, data)`` is called after every physics step.
        """
        extra = getattr(force_model, "added_mass", None)
        if extra is not None:
            self.hydro.add_added_mass(self.model, extra)
            mujoco.mj_setConst(self.model, self.data)
            self.built.reset(self.model, self.data)
            mujoco.mj_forward(self.model, self.data)
        if hasattr(force_model, "ramp_time"):
            force_model.ramp_time = self.hydro.ramp_time
        callback.register(self.data, force_model)
        self.force_models.append(force_model)

    def set_sea(self, sea: SeaState) -> None:
        """Change the sea state between steps."""
        self.sea = sea
        self.hydro.set_sea(sea)
        for force_model in self.force_models:
            if hasattr(force_model, "set_sea"):
                force_model.set_sea(sea)

    # ------------------------------------------------------------------------------- run
    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps; raise :class:`SimulationDiverged` on a bad state."""
        stepped = [m for m in self.force_models if hasattr(m, "after_step")]
        for _ in range(n):
            mujoco.mj_step(self.model, self.data)
            for force_model in stepped:
                force_model.after_step(self.model, self.data)
        self.check_state()

    def check_state(self) -> None:
        """Raise :class:`SimulationDiverged` if the state is non-finite or runs away."""
        d = self.data
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SimulationDiverged(f"non-finite state at t = {d.time:.3f} s")
        excursion = np.abs(self.motions()[:3]).max()
        if excursion > self.max_excursion:
            raise SimulationDiverged(f"platform moved {excursion:.1f} m from its equilibrium at "
                                     f"t = {d.time:.3f} s (limit {self.max_excursion:.0f} m)")

    def run(self, duration: float, sample_every: float | None = None) -> Record:
        """Simulate ``duration`` seconds from the current state and record the motions.

        Args:
            duration: simulated time [s] > 0.
            sample_every: output interval [s] (default: every physics step).
        """
        if not (np.isfinite(duration) and duration > 0):
            raise ValueError(f"duration must be > 0 s, got {duration}")
        dt = self.model.opt.timestep
        every = max(1, int(round((sample_every or dt) / dt)))
        n_out = int(np.floor(duration / dt / every)) + 1
        times = np.empty(n_out)
        motions = np.empty((n_out, 6))
        vels = np.empty((n_out, 6))
        names = self.line_names
        tens = np.empty((n_out, len(names)))
        elev = np.empty(n_out)
        for i in range(n_out):
            if i:
                self.step(every)
            times[i] = self.data.time
            motions[i] = self.motions()
            vels[i] = self.velocities()
            tens[i] = self.line_tensions()
            elev[i] = self.hydro.ramp(self.data.time) * float(
                self.sea.elevation(np.zeros(1), np.zeros(1), self.data.time)[0])
        return Record(times, motions, vels, tens, elev, names)

    def close(self) -> None:
        """Detach the force model from the process-wide callback."""
        callback.unregister(self.data)


def copy_model(model: mujoco.MjModel) -> mujoco.MjModel:
    """An independent copy of a compiled model (armature and options can then be changed)."""
    import copy

    return copy.copy(model)


def check_timestep(timestep: float, low: float = 1e-5, high: float = 0.1) -> None:
    """ValueError unless ``low ≤ timestep ≤ high`` [s]."""
    if not (np.isfinite(timestep) and low <= timestep <= high):
        raise ValueError(f"timestep must be in [{low}, {high}] s, got {timestep}")
