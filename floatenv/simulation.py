"""Simulation: one MuJoCo model + data + the platform's force terms + a sea state.

This is the one obvious way in for analysis code and environments::

    sim = Simulation(build("spar_heaveplate", plate_ratio=1.56),
                     sea=SeaState.regular(height=0.08, period=1.5, depth=3.0))
    record = sim.run(duration=60.0)

The force terms (:mod:`floatenv.forcemodel`: strip theory and hydrostatics, potential flow,
mooring, and any ``loads`` such as :class:`~floatenv.wind.WindLoad`) run inside MuJoCo, in the
passive-force stage of the engine plugin ``floatenv.hydrodynamics`` (:mod:`floatenv.native`),
by their C++ implementation (``backend="native"``) or their Python reference
(``backend="python"``).  The sea state and every time-varying quantity of the terms live in
``data.plugin_state``, so :meth:`Simulation.get_state` is MuJoCo's own state and a restored run
continues bit for bit.

Motions are reported at the model's motion point (its CG) relative to the equilibrium:
surge, sway, heave [m] and roll, pitch, yaw [rad] (components of the small-rotation vector
in world axes, equal to the Euler angles to first order).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import mujoco
import numpy as np

from floatenv import native
from floatenv.forcemodel import ForceModel, ramp
from floatenv.hydrodynamics.spec import DOF_NAMES, HydroSpec
from floatenv.limits import resolve_limits
from floatenv.loads import make_terms
from floatenv.models.registry import BuiltModel
from floatenv.mooring.tendons import line_tension
from floatenv.native.attach import attach
from floatenv.native.layout import encode_sea
from floatenv.rigid import quat_rotate, rotation_from_vector, rotation_vector, rotation_vectors
from floatenv.statics import StaticProbe, StaticsError, equilibrium
from floatenv.waves import SeaState

BACKENDS = ("native", "python")
#: backend of a Simulation that does not name one (``FLOATENV_BACKEND`` overrides)
DEFAULT_BACKEND = os.environ.get("FLOATENV_BACKEND", "native")
#: wave components a simulation's sea block holds unless its first sea has more
DEFAULT_MAX_COMPONENTS = 256
_STATE = mujoco.mjtState.mjSTATE_INTEGRATION
_BAD_STATE = (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
              mujoco.mjtWarning.mjWARN_BADQACC)


class SimulationDiverged(RuntimeError):
    """The state became non-finite or left the physically possible range."""


class LimitExceeded(SimulationDiverged):
    """The platform crossed one of its model's physical limits (:mod:`floatenv.limits`);
    ``limit`` names it (``"inclination"``, ``"seabed"``, ``"deck"``, ``"line_break"``)."""

    def __init__(self, limit: str, message: str) -> None:
        super().__init__(message)
        self.limit = limit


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


@dataclass(frozen=True)
class History:
    """The last physics steps, from MuJoCo's sensor history (``Simulation(history=n)``): the
    state at the start of each step — ``time`` (n,) [s], ``motions`` (n, 6) [m, rad] as
    :meth:`Simulation.motions`, ``tendon_tension`` (n, L) [N] of the tendon lines."""

    time: np.ndarray
    motions: np.ndarray
    tendon_tension: np.ndarray


@dataclass(frozen=True)
class SimulationState:
    """Everything a simulation continues from: MuJoCo's integration state (``physics``, with
    ``plugin_state``: the sea block and every term's state) and the sea state object."""

    physics: np.ndarray
    sea: SeaState
    time: float


def check_backend(backend: str) -> str:
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    return backend


class Simulation:
    """A platform in a sea state.

    Args:
        built: a :class:`BuiltModel` from :func:`floatenv.models.build`.
        sea: sea state (default: still water at the model's depth).
        hydro: override the model's hydrodynamic spec (e.g. ``built.hydro.with_settings(...)``).
        ramp_time: waves, current and wind grow from zero over this time [s] (cosine ramp), so
            that start-up transients stay small.
        timestep: physics time step [s] (default: the model's).
        backend: ``"native"`` (the C++ terms) or ``"python"`` (the reference terms).
        loads: further force terms (e.g. :class:`~floatenv.wind.WindLoad`), built on
            ``built.model``.
        max_components: wave components the simulation can hold (default: the larger of
            256 and the first sea's).
        history: keep the last ``history`` physics steps' motions and tendon tensions in
            MuJoCo's sensor history (:meth:`history`), for callers that step many at once.
    """

    def __init__(
        self,
        built: BuiltModel,
        sea: SeaState | None = None,
        hydro: HydroSpec | None = None,
        ramp_time: float = 0.0,
        timestep: float | None = None,
        *,
        backend: str | None = None,
        loads: Sequence[ForceModel] = (),
        max_components: int | None = None,
        history: int = 0,
    ) -> None:
        self.backend = check_backend(backend or DEFAULT_BACKEND)
        if not (np.isfinite(ramp_time) and ramp_time >= 0):
            raise ValueError(f"ramp_time must be a finite number ≥ 0 s, got {ramp_time}")
        if built.spec is None:
            raise ValueError(f"model {built.name!r} has no MjSpec (BuiltModel.spec): it cannot "
                             f"take the engine plugin")
        if not (isinstance(history, (int, np.integer)) and 0 <= history <= 100_000):
            raise ValueError(f"history must be an integer in [0, 100000] steps, got {history!r}")
        self._args = (built, sea, hydro, ramp_time, timestep, self.backend, tuple(loads),
                      max_components, int(history))
        self.built = built
        setup = copy_model(built.model)
        if timestep is not None:
            check_timestep(timestep)
            setup.opt.timestep = timestep
        self.sea = sea if sea is not None else SeaState.still(built.depth)
        self.ramp_time = float(ramp_time)
        self.hydro, terms = make_terms(built, setup, self.sea, hydro)
        self.terms: list[ForceModel] = terms + list(loads)
        self.capacity = int(max_components or max(DEFAULT_MAX_COMPONENTS,
                                                  self.sea.n_components))
        attached = attach(built.spec, built.body, self.terms, setup, self.capacity,
                          built.depth, history=int(history), tendons=tuple(built.lines))
        self.model = attached.model
        self._sea_address = attached.sea_address
        for term in self.terms:
            if hasattr(term, "model"):
                term.model = self.model  # terms that evaluate outputs on demand
        self.data = self.make_data()
        self._bad_counts = [0] * len(_BAD_STATE)
        self._closed = False
        self.body_id = self.hydro.body_id
        self.motion_point = np.asarray(built.motion_point, float)
        self.line_ids = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_TENDON, n)
                         for n in built.lines]
        self.max_excursion = 10.0 * max(built.depth, 1.0)
        #: the model's physical limits (floatenv.limits.PlatformLimits), checked after every
        #: step call; None (or ``sim.limits = None``): not checked
        self.limits = built.limits if built.limits is not None else resolve_limits(built)
        self._breaking: tuple | None = None  # (limits, MBL per line_names entry or None)
        self._state_check: tuple | None = None  # the native check's inputs (_state_passes)
        block = self._sea_block(self.sea, self.ramp_time)
        self._write_sea(self.data, block)
        for term in self.terms:  # built in this sea: nothing to recompute
            term.seen_sea(block)
        self.reset()
        self._ref_pos = self.data.xpos[self.body_id].copy()
        self._ref_quat = self.data.xquat[self.body_id].copy()
        self._ref_point = self._point_world()
        if timestep is not None:
            self._check_resolution(timestep)

    # --------------------------------------------------------------------------- terms
    @property
    def force_models(self) -> list[ForceModel]:
        """The terms besides the strip-theory and hydrostatics model :attr:`hydro`."""
        return [t for t in self.terms if t is not self.hydro]

    def term(self, kind: str) -> ForceModel | None:
        """The first term of ``kind`` ("potential", "catenary", "lumped", "wind", …) or None."""
        return next((t for t in self.terms if t.kind == kind), None)

    def _check_resolution(self, timestep: float, steps_per_period: float = 10.0) -> None:
        """ValueError if ``timestep`` resolves the shortest natural period with < 10 steps.

        RK4 stays stable up to ω dt ≈ 2.8, but the response is wrong long before that; ten
        steps per period keeps the period error of the integrator below 0.1 %.
        """
        periods = natural_periods(self.mass_matrix(), self.stiffness_matrix())
        shortest = float(periods[np.isfinite(periods)].min()) if np.isfinite(periods).any() \
            else np.inf
        if timestep > shortest / steps_per_period:
            self.close()
            raise ValueError(f"timestep={timestep} s is too large for {self.built.name}: its "
                             f"shortest natural period is {shortest:.4g} s, so timestep must be "
                             f"≤ {shortest / steps_per_period:.4g} s")

    # ------------------------------------------------------------------------------ sea
    def _sea_block(self, sea: SeaState, ramp_time: float) -> np.ndarray:
        for term in self.terms:
            term.check_sea(sea)
        return encode_sea(sea, self.capacity, ramp_time)

    def set_sea(self, sea: SeaState) -> None:
        """Change the sea state between steps (ValueError, naming the limit, for a sea the
        terms cannot take: more components than ``max_components``, outside a BEM range)."""
        block = self._sea_block(sea, self.ramp_time)
        self.sea = sea
        self._write_sea(self.data, block)
        for term in self.terms:  # the Python objects follow without recomputing
            if self.backend == "python" or term.kind == "python":
                term.set_sea(sea)
                term.seen_sea(block)

    def _write_sea(self, data: mujoco.MjData, block: np.ndarray) -> None:
        data.plugin_state[self._sea_address:self._sea_address + len(block)] = block

    # ------------------------------------------------------------------------------ state
    def _inputs(self, data: mujoco.MjData) -> list[np.ndarray]:
        return [term.block(data)[:term.input_size].copy() for term in self.terms]

    def _restore_inputs(self, data: mujoco.MjData, inputs: list[np.ndarray]) -> None:
        for term, values in zip(self.terms, inputs, strict=True):
            term.block(data)[:term.input_size] = values

    def reset(self, offsets: dict[str, float] | None = None, settle: bool = False) -> None:
        """Back to equilibrium at t = 0, optionally displaced: ``{"heave": 0.05, "pitch": 0.1}``.

        Translations [m] move the motion point; rotations [rad] turn the body about it.  The
        terms' settings (anchor positions, line lengths, wind) and the sea state stay; their
        state (radiation memory, …) starts afresh.  ``settle``: start from the still-water
        static equilibrium of the model's *current* mass properties and line lengths (after
        moving ballast or paying out line) instead of the design's; the motions stay relative
        to the design's equilibrium.
        """
        self._check_open()
        qpos = self.static_equilibrium() if settle else None
        inputs = self._inputs(self.data)
        self.built.reset(self.model, self.data)
        self._restore_inputs(self.data, inputs)
        self._write_sea(self.data, encode_sea(self.sea, self.capacity, self.ramp_time))
        if qpos is not None:
            self.data.qpos[:] = qpos
        if offsets:
            self.displace(offsets)
        self.forward()
        self._sync_warnings()

    def _sync_warnings(self) -> None:
        self._bad_counts = [int(self.data.warning[w].number) for w in _BAD_STATE]

    def forward(self) -> None:
        """``mj_forward`` (every term evaluated at the current state), re-raising what a
        term raised."""
        try:
            mujoco.mj_forward(self.model, self.data)
        except Exception as err:
            native.raise_pending(self.data, err)

    def get_state(self) -> SimulationState:
        """The whole simulator state (MuJoCo's integration state with ``plugin_state``: the sea
        block and every term's state)."""
        self._check_open()
        physics = np.empty(mujoco.mj_stateSize(self.model, _STATE))
        mujoco.mj_getState(self.model, self.data, physics, _STATE)
        return SimulationState(physics, self.sea, float(self.data.time))

    def set_state(self, state: SimulationState) -> None:
        """Continue from a state of :meth:`get_state` (of this simulation or an identical
        one); the run then continues bit for bit."""
        self._check_open()
        size = mujoco.mj_stateSize(self.model, _STATE)
        if not isinstance(state, SimulationState) or state.physics.shape != (size,):
            raise ValueError(f"state must be a SimulationState of this model ({size} values), "
                             f"got {type(state).__name__}")
        mujoco.mj_setState(self.model, self.data, state.physics, _STATE)
        self.sea = state.sea
        self._kinematics()
        self._sync_warnings()

    def copy(self) -> Simulation:
        """An independent simulation in the same state (same model, terms and backend)."""
        return copy.deepcopy(self)

    def __deepcopy__(self, memo: dict) -> Simulation:
        built, sea, hydro, ramp, timestep, backend, loads, capacity, history = self._args
        other = Simulation(built, sea, hydro, ramp, timestep, backend=backend,
                           loads=copy.deepcopy(loads, memo), max_components=capacity,
                           history=history)
        other.limits = self.limits  # as this one checks them (or not)
        if not self._closed:
            other.set_state(self.get_state())
        else:
            other.close()
        memo[id(self)] = other
        return other

    def __getstate__(self) -> dict:
        return {"args": self._args, "state": None if self._closed else self.get_state(),
                "limits": self.limits}

    def __setstate__(self, saved: dict) -> None:
        built, sea, hydro, ramp, timestep, backend, loads, capacity, history = saved["args"]
        self.__init__(built, sea, hydro, ramp, timestep, backend=backend, loads=loads,
                      max_components=capacity, history=history)
        self.limits = saved.get("limits", self.limits)
        if saved["state"] is None:
            self.close()
        else:
            self.set_state(saved["state"])

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("this Simulation was closed (Simulation.close()); make a new "
                               "one")

    # ------------------------------------------------------------------------------ pose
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
            mujoco.mj_kinematics(self.model, self.data)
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
        (wx, wy, wz), (vx, vy, vz) = vel[:3], vel[3:]
        ax, ay, az = self._point_world() - self.data.xpos[self.body_id]
        # v + ω × arm, written out (np.cross costs more than the rest of this call)
        return np.array([vx + wy * az - wz * ay, vy + wz * ax - wx * az,
                         vz + wx * ay - wy * ax, wx, wy, wz])

    def line_tensions(self) -> np.ndarray:
        """Mooring line tensions [N] in the order of :attr:`line_names`: each tendon line
        (≥ 0: a line never pushes; both ends carry it), then the fairlead and anchor tension of
        each quasi-static catenary and lumped-mass line (of the last force evaluation)."""
        out = [line_tension(self.model, self.data, i) for i in self.line_ids]
        for term in self.terms:
            if term.kind in ("catenary", "lumped"):
                out += np.column_stack([term.output(self.data, "fairlead_tension"),
                                        term.output(self.data, "anchor_tension")]).ravel().tolist()
        return np.array(out, dtype=float)

    @property
    def line_names(self) -> tuple[str, ...]:
        """Names of the :meth:`line_tensions` entries: tendon names, then
        ``<line>_fairlead`` and ``<line>_anchor`` of each catenary or lumped-mass line."""
        names = list(self.built.lines)
        for term in self.terms:
            if term.kind in ("catenary", "lumped"):
                names += [f"{ln.name}_{end}" for ln in term.lines
                          for end in ("fairlead", "anchor")]
        return tuple(names)

    # ------------------------------------------------------------------------------- run
    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps (one MuJoCo call); raise :class:`SimulationDiverged`
        on a bad state, and re-raise what a force term raised."""
        self._check_open()
        try:
            mujoco.mj_step(self.model, self.data, int(n))
        except Exception as err:  # an error inside the plugin (a term, a bad state)
            native.raise_pending(self.data, err)
        self._kinematics()
        self.check_state()

    def _kinematics(self) -> None:
        """Positions and velocities of the accepted state (``mj_step`` leaves those of its last
        integrator stage, and ``mujoco.batch`` none in this data), tendon lengths and
        velocities included (the line tensions read them); no force is evaluated."""
        m, d = self.model, self.data
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        if m.ntendon:
            mujoco.mj_tendon(m, d)  # lengths and the Jacobian ten_J
            if mujoco.mj_isSparse(m):  # ten_J holds the non-zeros of the model's pattern
                rows, cols = self._tendon_pattern()
                d.ten_velocity[:] = np.bincount(rows, d.ten_J[:len(rows)] * d.qvel[cols],
                                                minlength=m.ntendon)
            else:
                mujoco.mju_mulMatVec(d.ten_velocity, d.ten_J.reshape(m.ntendon, m.nv), d.qvel)

    def _tendon_pattern(self) -> tuple[np.ndarray, np.ndarray]:
        """Row and column of each non-zero of the sparse tendon Jacobian (built once)."""
        if getattr(self, "_ten_pattern", None) is None:
            m = self.model
            rows = np.concatenate([np.full(n, t) for t, n in enumerate(m.ten_J_rownnz)])
            cols = np.concatenate([m.ten_J_colind[a:a + n]
                                   for a, n in zip(m.ten_J_rowadr, m.ten_J_rownnz, strict=True)])
            self._ten_pattern = (rows.astype(np.intp), cols.astype(np.intp))
        return self._ten_pattern

    def _history_layout(self) -> tuple[int, np.ndarray, np.ndarray, dict[str, slice]]:
        """The floatenv history sensors in ``data.history`` (built once): samples kept n, the
        ring cursors' addresses, each value column's address of ring row 0 and row stride,
        and each sensor's columns.  MuJoCo's buffer per sensor is a ring
        [user, cursor, times(n), values(n × dim)], the cursor at the newest sample."""
        if getattr(self, "_layout", None) is None:
            m = self.model
            cursors, base, stride, columns, kept = [], [], [], {}, set()
            for sid in range(m.nsensor):
                name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_SENSOR, sid) or ""
                if not name.startswith("floatenv/") or m.sensor_historyadr[sid] < 0:
                    continue
                adr, n, dim = (int(m.sensor_historyadr[sid]), int(m.sensor_history[sid, 0]),
                               int(m.sensor_dim[sid]))
                kept.add(n)
                if not base:  # the first sensor's times serve all (one write per step)
                    cursors.append(adr + 1)
                    base.append(adr + 2)
                    stride.append(1)
                cursors.append(adr + 1)
                columns[name] = slice(len(base), len(base) + dim)
                base += [adr + 2 + n + k for k in range(dim)]
                stride += [dim] * dim
            if len(kept) > 1:
                raise RuntimeError(f"history sensors keep different sample counts {kept}")
            self._layout = (kept.pop() if kept else 0, np.array(cursors), np.array(base),
                            np.array(stride), columns)
        return self._layout

    def _history_table(self, last: int) -> tuple[np.ndarray, dict[str, slice]]:
        """(last, 1 + Σ dim) table of the last ``last`` samples, oldest first: time, then each
        sensor's values at its columns — one gather from ``data.history``."""
        n, cursors, base, stride, columns = self._history_layout()
        if not columns:
            raise ValueError("this Simulation keeps no history: make it with history=n")
        if not 0 < last <= n:
            raise ValueError(f"history: last must be in [1, {n}] samples, got {last}")
        buf = self.data.history
        cursor = buf[cursors]
        if np.any(cursor != cursor[0]):
            raise RuntimeError("history sensors out of step (their ring cursors differ)")
        rows = (int(cursor[0]) + 1 + np.arange(n - last, n)) % n
        return buf[base[None, :] + rows[:, None] * stride[None, :]], columns

    def history(self, last: int | None = None) -> History:
        """The last ``last`` (default all kept) physics steps' motions and tendon tensions,
        oldest first, each at the start of its step (see :class:`History`)."""
        return histories([self], self._args[-1] if last is None else last)[0]

    def _native_history(self, last: int) -> History:
        """:meth:`history` by the native library (``floatenv_block_history``, the same
        arithmetic as the reference :func:`histories` ``(..., reference=True)``, bit for
        bit): one call instead of some forty array operations."""
        if getattr(self, "_native_ids", None) is None:  # the sensors and lines, once
            m, lines = self.model, self.built.lines
            names = ["floatenv/body_pos", "floatenv/body_quat",
                     *(f"floatenv/tendon_length/{k}" for k in lines),
                     *(f"floatenv/tendon_velocity/{k}" for k in lines)]
            ids = (np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, name)
                             for name in names], np.int32),
                   np.array(self.line_ids, np.int32).reshape(-1))
            self._native_ids = (*ids, ids[0].ctypes.data, ids[1].ctypes.data)
        _, _, sensors, tendons = self._native_ids
        frame = np.concatenate([self.motion_point, self._ref_point, self._ref_quat])
        n_lines = len(self.built.lines)
        out = np.empty((last, 7 + n_lines))
        code = native.load().floatenv_block_history(
            self.model._address, self.data._address, sensors, tendons, n_lines, int(last),
            frame.ctypes.data, out.ctypes.data)
        if code:
            self._history_table(last)  # raises what the reference raises
            raise RuntimeError(f"floatenv_block_history failed ({code})")
        return History(out[:, 0], out[:, 1:7], out[:, 7:])

    def check_state(self) -> None:
        """Raise :class:`SimulationDiverged` if the state is non-finite or runs away (MuJoCo
        resets a data whose position, velocity or acceleration became non-finite, with a
        warning: that counts too)."""
        if self._state_passes():
            return
        d = self.data
        counts = [int(d.warning[w].number) for w in _BAD_STATE]
        if counts != self._bad_counts:
            self._bad_counts = counts
            raise SimulationDiverged("the state became non-finite (MuJoCo reset it)")
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SimulationDiverged(f"non-finite state at t = {d.time:.3f} s")
        excursion = np.abs(self._point_world() - self._ref_point).max()
        if excursion > self.max_excursion:
            raise SimulationDiverged(f"platform moved {excursion:.1f} m from its equilibrium at "
                                     f"t = {d.time:.3f} s (limit {self.max_excursion:.0f} m)")
        if self.limits is not None:
            self._check_limits()

    def _state_passes(self) -> bool:
        """The native fast path of :meth:`check_state`: True if the state passes every one
        of its checks (False: let them run, and name what failed).  The line tensions are
        not among its checks: with breaking loads declared it leaves the limits to
        :meth:`_check_limits`."""
        limits = self.limits
        if self._state_check is None or self._state_check[0] is not limits \
                or self._state_check[1] != self.max_excursion:
            if limits is not None and self._line_breaking(limits) is not None:
                points = None  # the lines' breaking loads: the whole check in Python
            elif limits is None:
                points = np.zeros((3, 0))
            else:
                points = np.asarray(limits.body_points, float).reshape(3, -1)
            check = np.concatenate([
                self.motion_point, self._ref_point, [self.max_excursion],
                [0.0] * 6 if limits is None else
                [limits._cos_max, limits.seabed_z, limits.deck_floor, *limits.up_body],
                np.zeros(0) if points is None else points.ravel()])
            n_points = -1 if limits is None else (-2 if points is None else points.shape[1])
            n_keel = 0 if limits is None else limits.keel.shape[1]
            self._state_check = (limits, self.max_excursion, check, check.ctypes.data,
                                 n_points, n_keel)
        _, _, _, address, n_points, n_keel = self._state_check
        if n_points == -2:
            return False
        qpos, qvel, qacc = self._bad_counts
        return native.load().floatenv_state_ok(
            self.model._address, self.data._address, self.body_id, qpos, qvel, qacc, address,
            n_points, n_keel) == 0

    def _line_breaking(self, limits) -> np.ndarray | None:
        """The breaking load of each :attr:`line_names` entry [N], None if none is declared."""
        if self._breaking is None or self._breaking[0] is not limits:
            mbl = limits.breaking_loads(self.line_names)
            self._breaking = (limits, mbl if np.isfinite(mbl).any() else None)
        return self._breaking[1]

    def _check_limits(self) -> None:
        """Raise :class:`LimitExceeded` if the state is beyond one of the model's limits
        (inclination, seabed, deck; line tensions only where breaking loads are declared)."""
        limits = self.limits
        mbl = self._line_breaking(limits)
        tensions = None if mbl is None else self.line_tensions()
        b = self.body_id
        name, message = limits.check_pose(float(self.data.xpos[b, 2]), self.data.xmat[b, 6:9],
                                          tensions, mbl)
        if name is not None:
            raise LimitExceeded(name, f"{message} at t = {self.data.time:.3f} s")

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
            elev[i] = ramp(self.data.time, self.ramp_time) * float(
                self.sea.elevation(np.zeros(1), np.zeros(1), self.data.time)[0])
        return Record(times, motions, vels, tens, elev, names)

    def make_data(self) -> mujoco.MjData:
        """A new MjData of this simulation's model with its force terms and backend (initial
        state; e.g. to evaluate forces at a state of :meth:`get_state` with ``mj_setState``)."""
        data = mujoco.MjData(self.model)
        python_terms = self.terms if self.backend == "python" else \
            [t for t in self.terms if t.kind == "python"]
        native.bind(self.model, data, python_terms, native=self.backend == "native")
        mujoco.mj_resetData(self.model, data)
        return data

    # --------------------------------------------------------------------------- statics
    @contextmanager
    def probe(self, sea: SeaState | None = None) -> Iterator[StaticProbe]:
        """A :class:`~floatenv.statics.StaticProbe` of this simulation on a scratch data: the
        same model, terms, settings and backend, in ``sea`` (default still water, no ramp) and
        without wind."""
        sea = sea if sea is not None else SeaState.still(self.built.depth)
        block = self._sea_block(sea, 0.0)
        inputs = self._inputs(self.data)
        data = self.make_data()

        def prepare(d: mujoco.MjData) -> None:
            mujoco.mj_resetData(self.model, d)
            self._restore_inputs(d, inputs)
            for term in self.terms:
                term.still(term.block(d))
            self._write_sea(d, block)

        try:
            yield StaticProbe(self.model, data, self.hydro.dofs, prepare=prepare)
        finally:
            native.unbind(self.model, data)

    def _reset_qpos(self) -> np.ndarray:
        scratch = mujoco.MjData(self.model)
        self.built.reset(self.model, scratch)
        return scratch.qpos.copy()

    def static_equilibrium(self, tolerance: float = 1e-9, iterations: int = 20) -> np.ndarray:
        """``qpos`` of the still-water, no-wind static equilibrium of the model's *current*
        mass properties and line lengths (moved ballast, paid-out lines), found from the
        reset pose (:func:`floatenv.statics.equilibrium`); ValueError if there is none."""
        with self.probe() as probe:
            try:
                return equilibrium(probe, self._reset_qpos(), step_tolerance=tolerance,
                                   iterations=iterations)
            except StaticsError as err:
                raise ValueError(f"{self.built.name}: {err} from the reset pose: mass "
                                 f"properties or line lengths out of the model's range") from None

    def mass_matrix(self) -> np.ndarray:
        """Mass of the body's DOFs about the body origin at the reset pose: MuJoCo's inertia
        (added mass diagonal in the armature) plus the explicit added-mass residual."""
        data = mujoco.MjData(self.model)
        self.built.reset(self.model, data)
        mujoco.mj_fwdPosition(self.model, data)  # the inertia; no force is evaluated
        full = np.zeros((self.model.nv, self.model.nv))
        mujoco.mj_fullM(self.model, data, full)
        dofs, axes = self.hydro.dofs, np.asarray(self.hydro.axes)
        return full[np.ix_(dofs, dofs)] + self.hydro.residual_added_mass[np.ix_(axes, axes)]

    def stiffness_matrix(self, step: float = 1e-5) -> np.ndarray:
        """Still-water stiffness K = −∂f/∂q of the body's DOFs at the reset pose."""
        with self.probe() as probe:
            return probe.stiffness(self._reset_qpos(), step)

    def close(self) -> None:
        """Detach the force terms; stepping afterwards raises."""
        if not getattr(self, "_closed", True):
            native.unbind(self.model, self.data)
            self._closed = True


def histories(sims: Sequence[Simulation], last: int, reference: bool = False
              ) -> list[History]:
    """:meth:`Simulation.history` of several simulations of one model layout (the rows of a
    vector environment): by the native library, one call per simulation, or with
    ``reference`` (the definition, kept for the comparison tests) in one numpy pass — a
    gather per simulation, then the rotations and tendon tensions of all rows together,
    element-wise, so each result equals, bit for bit, that simulation's own
    ``history(last)``."""
    if not reference:
        return [sim._native_history(last) for sim in sims]
    tables = [sim._history_table(last) for sim in sims]
    col = tables[0][1]
    table = np.concatenate([t for t, _ in tables]) if len(sims) > 1 else tables[0][0]

    def rows(values) -> np.ndarray:  # one value per simulation → one per history row
        if len(sims) == 1:  # broadcast: the same element-wise operations, no copies
            return np.asarray(values, float)
        return np.repeat(np.asarray(values, float), last, axis=0)

    pos, quat = table[:, col["floatenv/body_pos"]], table[:, col["floatenv/body_quat"]]
    point = pos + quat_rotate(quat, rows([sim.motion_point for sim in sims]))
    motions = np.hstack([point - rows([sim._ref_point for sim in sims]),
                         rotation_vectors(quat, rows([sim._ref_quat for sim in sims]))])
    names = sims[0].built.lines
    if names:
        length = table[:, [col[f"floatenv/tendon_length/{k}"].start for k in names]]
        rate = table[:, [col[f"floatenv/tendon_velocity/{k}"].start for k in names]]
        rest, stiffness, damping = (rows([getattr(sim.model, key)[sim.line_ids] for sim in sims])
                                    for key in ("tendon_lengthspring", "tendon_stiffness",
                                                "tendon_damping"))
        stretch = length - rest[:, :, 1]
        taut = np.maximum(stiffness * stretch + damping * rate, 0.0)
        tension = np.where(stretch > 0.0, taut, 0.0)
    else:
        tension = np.zeros((len(table), 0))
    return [History(table[k * last:(k + 1) * last, 0], motions[k * last:(k + 1) * last],
                    tension[k * last:(k + 1) * last]) for k in range(len(sims))]


def natural_periods(mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
    """Undamped natural periods [s] of M ẍ + K x = 0, sorted (inf for zero stiffness)."""
    eig = np.real(np.linalg.eigvals(np.linalg.solve(mass, stiffness)))
    with np.errstate(divide="ignore", invalid="ignore"):
        periods = np.where(eig > 1e-12, 2 * np.pi / np.sqrt(np.abs(eig)), np.inf)
    return np.sort(periods)


def copy_model(model: mujoco.MjModel) -> mujoco.MjModel:
    """An independent copy of a compiled model (armature and options can then be changed)."""
    return copy.copy(model)


def check_timestep(timestep: float, low: float = 1e-5, high: float = 0.1) -> None:
    """ValueError unless ``low ≤ timestep ≤ high`` [s]."""
    if not (np.isfinite(timestep) and low <= timestep <= high):
        raise ValueError(f"timestep must be in [{low}, {high}] s, got {timestep}")
