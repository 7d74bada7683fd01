"""Linearisation of a simulation about its equilibrium, and the frequency-domain solver.

The linear coefficients come from the *same* MuJoCo model and force model that the time domain
integrates, by central differences of the generalised forces (qfrc_passive − qfrc_bias) in
still water:

* M — MuJoCo's joint-space inertia (rigid body + added mass in ``dof_armature``) plus the
  off-diagonal added-mass residual that the force model applies explicitly;
* K = −∂f/∂q — gravity, hydrostatics and mooring together;
* B = −∂f/∂q̇ — linear damping matrices and line damping (quadratic drag has no slope at rest);
* F̂(ω, β) — the wave force on the body held at equilibrium, from two instants of a regular
  wave of unit amplitude: F(t) = Re(F̂ e^{iωt}) ⇒ F̂ = F(0) − i F(π/2ω).

Then (Newman 1977, §6.20; seed 000 eqs. 31–37)::

    [−ω² M + i ω B + K] q̂ = F̂

and the RAO is |q̂| per metre of wave amplitude, the phase arg q̂ relative to the wave
elevation at the origin.  Motions are transformed to the model's motion point (the CG).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import mujoco
import numpy as np

from floatenv.hydrodynamics import callback
from floatenv.hydrodynamics.spec import DOF_NAMES
from floatenv.waves import SeaState


@dataclass
class LinearSystem:
    """Linearised equations of motion in the free joint's DOFs (about the body origin).

    ``transform`` (6,6) maps DOF amplitudes to motions of the motion point in world axes
    (surge, sway, heave [m]; roll, pitch, yaw [rad]).
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    transform: np.ndarray
    axes: np.ndarray  # axis index (0–5 = surge … yaw) of each DOF

    def index(self, name: str) -> int:
        """Position of DOF ``name`` (surge … yaw) in the matrices; ValueError if it is held."""
        k = DOF_NAMES.index(name)
        if k not in self.axes:
            raise ValueError(f"{name} is not a degree of freedom of this model")
        return int(np.flatnonzero(self.axes == k)[0])

    def natural_periods(self) -> np.ndarray:
        """Undamped natural periods [s] of the coupled system, sorted (inf for zero stiffness)."""
        eig = np.linalg.eigvals(np.linalg.solve(self.mass, self.stiffness))
        eig = np.real(eig)
        with np.errstate(divide="ignore", invalid="ignore"):
            periods = np.where(eig > 1e-12, 2 * np.pi / np.sqrt(np.abs(eig)), np.inf)
        return np.sort(periods)

    def uncoupled_period(self, index: int) -> float:
        """2π √(M_ii / K_ii) of one DOF [s] (inf without stiffness)."""
        k = self.stiffness[index, index]
        return float(2 * np.pi * np.sqrt(self.mass[index, index] / k)) if k > 0 else np.inf

    def response(self, omega: float, force: np.ndarray) -> np.ndarray:
        """Complex motion amplitudes of the motion point for a complex DOF force amplitude."""
        z = -omega**2 * self.mass + 1j * omega * self.damping + self.stiffness
        return self.transform @ np.linalg.solve(z, force)


class _Probe:
    """A scratch MjData with the simulation's force model, for finite differences."""

    def __init__(self, sim) -> None:
        self.sim = sim
        self.model = sim.model
        self.data = mujoco.MjData(sim.model)
        for force_model in [sim.hydro, *sim.force_models]:
            callback.register(self.data, force_model)
        self.dofs = sim.hydro.dofs

    def force(self, dq: np.ndarray | None = None, qvel: np.ndarray | None = None,
              t: float = 0.0) -> np.ndarray:
        m, d = self.model, self.data
        self.sim.built.reset(m, d)
        if dq is not None:
            full = np.zeros(m.nv)
            full[self.dofs] = dq
            mujoco.mj_integratePos(m, d.qpos, full, 1.0)
        if qvel is not None:
            d.qvel[self.dofs] = qvel
        d.time = t
        mujoco.mj_forward(m, d)
        f = d.qfrc_passive + d.qfrc_actuator - d.qfrc_bias
        return f[self.dofs].copy()

    def close(self) -> None:
        callback.unregister(self.data)


@contextmanager
def _still_water_probe(sim) -> Iterator[_Probe]:
    """A :class:`_Probe` of ``sim`` in still water without the start-up ramp; ``sim``'s sea
    and ramp are restored afterwards."""
    hydro = sim.hydro
    sea, ramp = hydro.sea, hydro.ramp_time
    hydro.set_sea(SeaState.still(sim.built.depth))
    hydro.ramp_time = 0.0
    probe = _Probe(sim)
    try:
        yield probe
    finally:
        probe.close()
        hydro.set_sea(sea)
        hydro.ramp_time = ramp


def linearise(sim, step: float = 1e-5) -> LinearSystem:
    """Linear M, B, K of ``sim`` about its equilibrium (still water, any current ignored)."""
    hydro = sim.hydro
    with _still_water_probe(sim) as probe:
        m, d = probe.model, probe.data
        sim.built.reset(m, d)
        mujoco.mj_forward(m, d)
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, full)
        dofs = probe.dofs
        n = len(dofs)
        # MuJoCo's inertia holds the added mass's diagonal (armature); the off-diagonal
        # residual, applied explicitly in the time domain, belongs to the mass as well
        axes = np.asarray(hydro.axes)
        mass = full[np.ix_(dofs, dofs)] + hydro.residual_added_mass[np.ix_(axes, axes)]
        stiffness = np.zeros((n, n))
        damping = np.zeros((n, n))
        for j in range(n):
            e = np.zeros(n)
            e[j] = step
            stiffness[:, j] = -(probe.force(dq=e) - probe.force(dq=-e)) / (2 * step)
            damping[:, j] = -(probe.force(qvel=e) - probe.force(qvel=-e)) / (2 * step)
        transform = _motion_transform(sim)
    return LinearSystem(mass, damping, stiffness, transform, np.asarray(hydro.axes))


def static_offset(sim, step: float = 1e-5, tolerance: float = 1e-9,
                  iterations: int = 20) -> np.ndarray:
    """DOF displacement from the model's reset pose to the still-water, no-wind static
    equilibrium of its *current* mass properties and line lengths (moved ballast, paid-out
    lines), in the joint's coordinates (free joint: origin translation [m], world axes;
    rotation [rad], body axes); zeros when the reset pose is already in equilibrium.

    Newton iterations f(q) = 0 on the generalised force f = qfrc_passive − qfrc_bias of the
    same force model the time domain integrates (gravity, nonlinear hydrostatics, mooring),
    with the stiffness K = −∂f/∂q of the reset pose by central differences (least squares, for
    DOFs without stiffness); the iteration stops when the step is below ``tolerance`` (m or
    rad).  ValueError if it does not.
    """
    with _still_water_probe(sim) as probe:
        n = len(probe.dofs)
        stiffness = np.zeros((n, n))
        for j in range(n):
            e = np.zeros(n)
            e[j] = step
            stiffness[:, j] = -(probe.force(dq=e) - probe.force(dq=-e)) / (2 * step)
        dq = np.zeros(n)
        for _ in range(iterations):
            probe.data.qacc[:] = 0.0  # no added-mass reaction: a static balance
            force = probe.force(dq)
            # least squares: a DOF without stiffness (no mooring in yaw) and without force
            # stays where it is
            move = np.linalg.lstsq(stiffness, force, rcond=None)[0]
            if np.max(np.abs(move)) < tolerance:
                return dq
            dq = dq + move
    raise ValueError(f"{sim.built.name}: no static equilibrium within {iterations} Newton "
                     f"steps of the reset pose (last step {np.abs(move).max():.3g} m or rad, "
                     f"force {np.abs(force).max():.3g} N or N m): mass properties or line "
                     f"lengths out of the model's range")


def excitation(sim, omega: float, heading: float = 0.0) -> np.ndarray:
    """Complex wave force amplitude on the DOFs per metre of wave amplitude [N/m, N·m/m]."""
    hydro = sim.hydro
    sea, ramp = hydro.sea, hydro.ramp_time
    period = 2 * np.pi / omega
    amplitude = 1e-3  # small, so that no breaking limit applies; forces are linear in it
    hydro.set_sea(SeaState.regular(height=2 * amplitude, period=period, depth=sim.built.depth,
                                   heading=heading))
    hydro.ramp_time = 0.0
    probe = _Probe(sim)
    try:
        f0 = probe.force(t=0.0)
        f1 = probe.force(t=period / 4)
        hydro.set_sea(SeaState.still(sim.built.depth))
        still = probe.force()
    finally:
        probe.close()
        hydro.set_sea(sea)
        hydro.ramp_time = ramp
    return ((f0 - still) - 1j * (f1 - still)) / amplitude


def frequency_response(sim, periods: np.ndarray, heading: float = 0.0,
                       system: LinearSystem | None = None) -> np.ndarray:
    """Complex RAOs (P,6) at the motion point for each wave period [s].

    A potential-flow force model (:class:`floatenv.hydrodynamics.potential.PotentialFlowModel`)
    adds its frequency-dependent part: −ω² (A(ω) − A∞) + i ω B(ω) to the impedance (A∞ is
    already in the linearised mass) and X(ω, β) to the force.
    """
    system = system or linearise(sim)
    flows = [m for m in sim.force_models if hasattr(m, "frequency_terms")]
    out = np.empty((len(periods), 6), dtype=complex)
    axes = np.asarray(system.axes)
    for i, period in enumerate(periods):
        omega = 2 * np.pi / period
        z = -omega**2 * system.mass + 1j * omega * system.damping + system.stiffness
        force = excitation(sim, omega, heading)
        for flow in flows:
            a, b, x = flow.frequency_terms(omega, heading)
            z = z + (-omega**2 * (a - flow.added_mass) + 1j * omega * b)[np.ix_(axes, axes)]
            force = force + x[axes]
        out[i] = system.transform @ np.linalg.solve(z, force)
    return out


def _motion_transform(sim) -> np.ndarray:
    """DOF amplitudes → motions of the motion point (world), a 6×n matrix.

    Free joint: translations of the origin (world) and rotations (body axes).  Slide/hinge
    joints: along/about world axes at the upright equilibrium.
    """
    d = sim.data
    rot = d.xmat[sim.body_id].reshape(3, 3)
    arm = rot @ sim.motion_point
    full = np.zeros((6, 6))
    full[:3, :3] = np.eye(3)
    # δx_G = δx_O + δθ × arm = δx_O − [arm]× δθ,   δθ_world = R δθ_body
    ax = np.array([[0, -arm[2], arm[1]], [arm[2], 0, -arm[0]], [-arm[1], arm[0], 0]])
    frame = rot if sim.hydro.free else np.eye(3)
    full[:3, 3:] = -ax @ frame
    full[3:, 3:] = frame
    return full[:, sim.hydro.axes]
