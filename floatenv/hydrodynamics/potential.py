"""Potential-flow loads from a BEM database: wave excitation and Cummins radiation memory.

Cummins (1962) equation of a floating body about its reference point (the body origin)::

    (M + A∞) ẍ + ∫₀ᵗ K(t − τ) ẋ(τ) dτ + C x = F_exc(t) + …

This force model supplies the excitation and the memory integral; A∞ goes into the mass matrix
(``dof_armature``, its off-diagonal residual explicitly with the previous step's acceleration,
as for strip theory), hydrostatics stay with the column model of
:mod:`floatenv.hydrodynamics.forces`, and members that are in the BEM model keep Morison drag
only (``froude_krylov: false``, ``Ca: 0`` in the sidecar).

* Excitation: each wave component m contributes Re(a_m X(ω_m, β_m) e^{i(ω_m t + φ_m − k·x_0)}),
  x_0 the reference point, X interpolated linearly (real and imaginary parts) in ω and in the
  heading on the *excitation table* (:meth:`PotentialFlowModel.excitation_table`, shared with
  the native plugin); precomputed per component, so a step costs one cos/sin per component.

  - Headings: between the two neighbouring BEM headings on the circle if they are at most
    :data:`MAX_HEADING_GAP` apart (the shipped databases: every 15° round the circle), else
    the BEM heading within 1° (a single-heading WAMIT file), else an error naming the
    headings that work.
  - Below the lowest BEM frequency ω_1: towards the long-wave limit X(0) = (0, 0, ρ g A_wp,
    0, 0, 0) (the heave excitation tends to the hydrostatic restoring of the wave; the other
    DOFs vanish with k), if the database has the waterplane area (or C33); otherwise ω < ω_1
    is refused.
  - Above the last BEM frequency ω_N (the panels resolve shorter waves poorly): X(ω_N) tapered
    to zero by a half cosine over one octave, X(ω) = X(ω_N) ½(1 + cos(π(ω/ω_N − 1))) for
    ω_N ≤ ω ≤ 2ω_N (sampled at 8 points, linear in between), zero beyond.  The short waves
    of an irregular sea's tail thus still act, fading out.  A regular wave above ω_N is
    refused (the error names the periods that work), and so is an irregular sea whose tail
    would carry more than :data:`MAX_TAIL_VARIANCE` of some DOF's motion variance
    (:meth:`PotentialFlowModel.tail_shares`: the tail's excitation held at X(ω_N), an upper
    bound of the taper, and the motions on the mass line |X|/ω²; a platform's natural
    frequencies lie far below ω_N, where the response per unit force is ≥ the tail's).
* Radiation: :func:`floatenv.hydrodynamics.radiation.radiation_model` (state space or direct
  convolution) driven once per physics step with the accepted velocity (``advance``); the
  force is held over the step's integrator stages (explicit in the memory, which varies on
  the scale of the natural periods, not of the time step).  Its kernel carries the
  exponential high-frequency tail of B(ω) beyond ω_N (:func:`~.radiation.impulse_response`).
"""

from __future__ import annotations

import mujoco
import numpy as np

from floatenv.forcemodel import ForceModel, apply_wrench
from floatenv.hydrodynamics.bem_io import validate_database
from floatenv.hydrodynamics.radiation import ConvolutionRadiation, radiation_model
from floatenv.native.layout import packed
from floatenv.waves import SeaState
from floatenv.waves.dispersion import wavenumber

DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")

MAX_HEADING_GAP = np.radians(45.0)
"""Largest gap [rad] between neighbouring BEM headings that the excitation interpolates."""

HEADING_MATCH = np.radians(1.0)
"""Distance [rad] within which a heading takes a BEM heading's excitation as it is."""

TAPER_POINTS = 8
"""Samples of the half-cosine taper of the excitation over [ω_N, 2 ω_N]."""

MAX_TAIL_VARIANCE = 0.05
"""Largest estimated share of a DOF's motion variance from the waves above the last BEM
frequency (:meth:`PotentialFlowModel.tail_shares`)."""

NEGLIGIBLE_DOF = 1e-6
"""A DOF whose motion variance is below this fraction of the largest of its kind
(translations, rotations) is not judged by its tail share (a symmetric hull's sway, roll and
yaw in head seas)."""


class PotentialFlowModel(ForceModel):
    """Excitation and radiation memory of one body from a BEM dataset (:mod:`.bem`).

    Block in ``plugin_state``: the radiation force held over the step (6), then the state of
    the radiation model (:meth:`~.radiation.StateSpaceRadiation.step`).

    Args:
        model: compiled model; body: the floating body's name.
        database: dataset with ``omega``, ``radiation_damping``, ``added_mass_inf``,
            ``excitation_force`` (and ``wave_direction``) — from ``run_bem`` or ``read_wamit``.
        sea: the sea state; method: ``"state_space"`` or ``"convolution"``.
        memory: search horizon of the kernel [s] (truncated where it has decayed).
        axes: indices (0–5, surge … yaw) of the DOFs the body is free in (default all six);
            the memory of the others is not fitted (their velocity is zero, their force is
            taken by the constraint).
    """

    def __init__(self, model: mujoco.MjModel, body: str, database, sea: SeaState,
                 method: str = "state_space", memory: float | None = None,
                 axes: tuple[int, ...] | None = None) -> None:
        self.body_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
        if self.body_id < 0:
            raise ValueError(f"potential flow: no body {body!r} in the model")
        validate_database(database, free=tuple(range(6)) if axes is None else axes)
        self.db = database.sel(influenced_dof=list(DOFS), radiating_dof=list(DOFS))
        self.omega = np.asarray(self.db["omega"].values, float)
        finite = np.isfinite(self.omega) & (self.omega > 0)
        # the rows of the database that the excitation is interpolated on (WAMIT files may
        # hold the ω = 0 and ω = ∞ limits)
        self._rows = finite
        self.omega = self.omega[finite]
        damping = np.asarray(self.db["radiation_damping"].values, float)[finite]
        # entries at the BEM's round-off level (yaw of an axisymmetric hull, symmetric
        # couplings) carry no memory: zero them rather than fit noise.  The reference is the
        # largest diagonal entry among DOFs of the same units (translations, rotations), so
        # that a small but real term (a deep spar's heave) is not measured against pitch
        peak = np.abs(np.diagonal(damping, axis1=1, axis2=2)).max(0)
        group = np.r_[np.full(3, peak[:3].max()), np.full(3, peak[3:].max())]
        scale = np.sqrt(np.outer(group, group))
        damping = np.where(np.abs(damping).max(0) > 1e-6 * np.maximum(scale, 1e-300), damping,
                           0.0)
        if axes is not None:
            free = np.zeros(6, bool)
            free[list(axes)] = True
            damping = np.where(np.outer(free, free), damping, 0.0)
        self.added_mass = np.asarray(self.db["added_mass_inf"].values, float)
        self.reference = np.asarray(self.db["reference_point"].values, float)
        dt = model.opt.timestep
        if memory is None:
            memory = 40.0 * 2 * np.pi / self.omega[np.argmax(np.diagonal(damping, axis1=1,
                                                                          axis2=2).max(1))]
        # state-space fits to 1 % of each kernel (L2): the memory force is a small part of
        # the load, and tighter fits need orders the ERA cannot always keep stable
        options = {"dof_names": DOFS, "tol": 1e-2} if method == "state_space" else {}
        self.radiation = radiation_model(self.omega, damping, dt, memory, method=method,
                                         **options)
        self.method = method
        self._build_excitation_table()
        self.set_sea(sea)

    kind = "potential"

    @property
    def state_size(self) -> int:
        return 6 + self.radiation.state_size

    # ------------------------------------------------------------------ excitation table
    def _waterplane_area(self) -> float | None:
        db = self.db
        if "waterplane_area" in db:
            return float(db["waterplane_area"])
        if "hydrostatic_stiffness" in db:
            rho, g = float(db.attrs.get("rho", 1025.0)), float(db.attrs.get("g", 9.81))
            c33 = float(db["hydrostatic_stiffness"].sel(influenced_dof="heave",
                                                       radiating_dof="heave"))
            return c33 / (rho * g) if c33 > 0 else None
        return None

    def _build_excitation_table(self) -> None:
        """The (ω, β) table the excitation is interpolated on (module docstring): BEM rows
        between the long-wave limit at ω = 0 (if known) and the taper over [ω_N, 2 ω_N];
        headings sorted on (−π, π], the first repeated + 2π at the end when the grid closes
        round the circle (gaps ≤ MAX_HEADING_GAP)."""
        x = np.asarray(self.db["excitation_force"].values)[self._rows]  # (W, β, 6)
        headings = np.angle(np.exp(1j * np.asarray(self.db["wave_direction"].values, float)))
        order = np.argsort(headings, kind="stable")
        headings, x = headings[order], x[:, order]
        keep = np.r_[True, np.diff(headings) > 1e-12]
        headings, x = headings[keep], x[:, keep]
        gaps = np.diff(np.r_[headings, headings[0] + 2 * np.pi])
        self.full_circle = bool(len(headings) > 1 and gaps.max() <= MAX_HEADING_GAP + 1e-12)
        if self.full_circle:
            headings = np.r_[headings, headings[0] + 2 * np.pi]
            x = np.concatenate([x, x[:, :1]], axis=1)
        omega = self.omega
        rows = [x]
        a_wp = self._waterplane_area()
        self.static_limit = a_wp is not None
        if self.static_limit:
            rho, g = float(self.db.attrs.get("rho", 1025.0)), float(self.db.attrs.get("g", 9.81))
            x0 = np.zeros((1, len(headings), 6), complex)
            x0[..., 2] = rho * g * a_wp
            rows.insert(0, x0)
            omega = np.r_[0.0, omega]
        j = np.arange(1, TAPER_POINTS + 1)
        taper = 0.5 * (1.0 + np.cos(np.pi * j / TAPER_POINTS))
        rows.append(x[-1][None] * taper[:, None, None])
        omega = np.r_[omega, self.omega[-1] * (1.0 + j / TAPER_POINTS)]
        self.table_omega = omega
        self.table_headings = headings
        self.table_excitation = np.concatenate(rows, axis=0)

    def excitation_table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ω [rad/s], headings [rad], X (ω, β, 6) [N/m, N·m/m]) the excitation is
        interpolated on (linear in ω and β; beyond the last ω, zero)."""
        return self.table_omega, self.table_headings, self.table_excitation

    def _heading_weights(self, beta: float) -> tuple[int, int, float]:
        """(j, j + 1, w): X(β) = X_j + w (X_{j+1} − X_j) on the table's headings; ValueError
        naming the headings that work."""
        h = self.table_headings
        n = len(h)
        b = h[0] + np.mod(beta - h[0], 2 * np.pi)  # β in [h_0, h_0 + 2π)
        j = int(np.searchsorted(h, b, side="right")) - 1
        if j < n - 1 and h[j + 1] - h[j] <= MAX_HEADING_GAP + 1e-12:
            return j, j + 1, float((b - h[j]) / (h[j + 1] - h[j]))
        # no interpolating pair: the nearest heading if it is within 1°
        off = np.abs(np.angle(np.exp(1j * (h - beta))))
        k = int(np.argmin(off))
        if off[k] <= HEADING_MATCH:
            return k, k, 0.0
        raise ValueError(f"potential flow: wave heading {np.degrees(beta):.1f}° is not covered "
                         f"by the BEM database: headings within 1° of "
                         f"{np.degrees(h).round(1).tolist()} deg work"
                         + (", and between neighbours at most "
                            f"{np.degrees(MAX_HEADING_GAP):.0f}° apart" if n > 1 else ""))

    def _interpolate(self, omega: float, beta: float) -> np.ndarray:
        """X(ω, β) (6,) per metre of amplitude, crest at the origin (module docstring)."""
        return self._interpolate_many(np.array([omega], float), np.array([beta], float))[0]

    def _interpolate_many(self, omega: np.ndarray, beta: np.ndarray) -> np.ndarray:
        """X(ω_m, β_m) (M, 6) of many wave components: the components of one heading pair
        interpolated together (numpy's interp is element-wise, so each row is what
        :meth:`_interpolate` of that component alone gives)."""
        omega = np.asarray(omega, float)
        table, grid = self.table_excitation, self.table_omega
        out = np.empty((len(omega), 6), complex)
        pairs: dict[tuple[int, int, float], list[int]] = {}
        for m, b in enumerate(np.asarray(beta, float)):
            pairs.setdefault(self._heading_weights(float(b)), []).append(m)
        for (j0, j1, w), rows in pairs.items():
            x = omega[rows]
            for i in range(6):
                a = np.interp(x, grid, table[:, j0, i].real) + \
                    1j * np.interp(x, grid, table[:, j0, i].imag)
                b = np.interp(x, grid, table[:, j1, i].real) + \
                    1j * np.interp(x, grid, table[:, j1, i].imag)
                out[rows, i] = a + w * (b - a)
        return out

    def frequency_range(self) -> tuple[float, float]:
        """[ω_low, ω_N] [rad/s] of the excitation without the high-frequency taper."""
        return (0.0 if self.static_limit else float(self.omega[0]), float(self.omega[-1]))

    def check_sea(self, sea: SeaState) -> None:
        """ValueError if a wave component lies outside the database's headings, below its
        frequencies (without the long-wave limit), if a regular wave lies above the last
        BEM frequency, or if an irregular sea's tail above it would carry more than
        MAX_TAIL_VARIANCE of a DOF's motion variance (:meth:`tail_shares`)."""
        if len(sea.amplitude) == 0:
            return
        for beta in sea.heading:
            self._heading_weights(float(beta))
        low, high = self.frequency_range()
        w = np.asarray(sea.omega, float)
        periods = f"periods {2 * np.pi / high:.4g}–{np.inf if low == 0 else 2 * np.pi / low:.4g} s"
        if np.any(w < low):
            raise ValueError(f"potential flow: wave frequency {w.min():.4g} rad/s is below the "
                             f"BEM range [{low:.4g}, {high:.4g}] rad/s ({periods}) and the "
                             f"database has no waterplane area for the long-wave limit")
        if not np.any(w > high * (1 + 1e-12)):
            return
        if len(w) == 1:
            raise ValueError(f"potential flow: a regular wave of {w[0]:.4g} rad/s "
                             f"({2 * np.pi / w[0]:.4g} s) lies above the last BEM frequency "
                             f"{high:.4g} rad/s, where the excitation is only a tapered "
                             f"extrapolation: regular waves need {periods}")
        shares = self.tail_shares(sea)
        dof = max(shares, key=shares.get)
        if shares[dof] > MAX_TAIL_VARIANCE:
            raise ValueError(f"potential flow: the sea's waves above the last BEM frequency "
                             f"{high:.4g} rad/s, where the excitation is only a tapered "
                             f"extrapolation, would carry {100 * shares[dof]:.3g} % of the "
                             f"{dof} motion's variance (at most {100 * MAX_TAIL_VARIANCE:g} % "
                             f"allowed): an irregular sea needs less energy above {high:.4g} "
                             f"rad/s (a longer peak period); regular waves need {periods}")

    def tail_shares(self, sea: SeaState) -> dict[str, float]:
        """Estimated share of each DOF's motion variance from the components above the last
        BEM frequency ω_N:

            s_j = Σ_tail a² |X_j(ω_N, β)|² / ω⁴  /  Σ_all a² |X_j(min(ω, ω_N), β)|² / ω⁴

        (the tail's excitation held at its last BEM value, an upper bound of the taper when
        |X| falls with ω; each component's motion on the mass line |X| / (ω² (M + A)), the
        response well above the natural frequencies, with M + A common to all components).
        DOFs whose motion is negligible (:data:`NEGLIGIBLE_DOF`) are left out."""
        w = np.asarray(sea.omega, float)
        a = np.asarray(sea.amplitude, float)
        high = self.frequency_range()[1]
        x = self._interpolate_many(np.minimum(w, high), sea.heading)
        power = (a**2 / w**4)[:, None] * np.abs(x) ** 2
        total = power.sum(axis=0)
        tail = power[w > high * (1 + 1e-12)].sum(axis=0)
        out = {}
        for group in (slice(0, 3), slice(3, 6)):
            floor = NEGLIGIBLE_DOF * total[group].max()
            for j in range(6)[group]:
                if total[j] > floor and total[j] > 0.0:
                    out[DOFS[j]] = float(tail[j] / total[j])
        return out or {"heave": 0.0}

    def set_sea(self, sea: SeaState) -> None:
        """Precompute the complex excitation (6, M) of each wave component."""
        self.check_sea(sea)
        self.sea = sea
        if len(sea.amplitude) == 0:
            self._excitation = None
            return
        x = self._interpolate_many(sea.omega, sea.heading)
        spatial = np.asarray(sea.kx) * self.reference[0] + np.asarray(sea.ky) * self.reference[1]
        phase = np.exp(1j * (np.asarray(sea.phase) - spatial))
        self._excitation = np.ascontiguousarray((np.asarray(sea.amplitude)[:, None] * x
                                                 * phase[:, None]).T)

    def frequency_terms(self, omega: float, heading: float = 0.0
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A(ω) [kg…], B(ω) [N·s/m…] and X(ω, β) per metre of wave amplitude (complex, about
        the reference point, wave crest at the origin) — for the frequency-domain solver.

        Below the lowest BEM frequency A is held and B falls linearly to B(0) = 0; above the
        last one a ValueError names the range (the radiation terms are not extrapolated)."""
        low, high = float(self.omega[0]), float(self.omega[-1])
        if omega > high * (1 + 1e-12) or omega <= 0:
            raise ValueError(f"potential flow: frequency {omega:.4g} rad/s "
                             f"({2 * np.pi / omega if omega > 0 else np.inf:.4g} s) is outside "
                             f"the BEM range (0, {high:.4g}] rad/s: periods ≥ "
                             f"{2 * np.pi / high:.4g} s work")
        sel = {"influenced_dof": list(DOFS), "radiating_dof": list(DOFS)}
        a_all = np.asarray(self.db["added_mass"].sel(**sel).values, float)[self._rows]
        b_all = np.asarray(self.db["radiation_damping"].sel(**sel).values, float)[self._rows]
        if omega < low:
            a, b = a_all[0], b_all[0] * (omega / low)
        else:
            a = np.array([[np.interp(omega, self.omega, a_all[:, i, j]) for j in range(6)]
                          for i in range(6)])
            b = np.array([[np.interp(omega, self.omega, b_all[:, i, j]) for j in range(6)]
                          for i in range(6)])
        x = self._interpolate(omega, heading)
        k = float(wavenumber(omega, self.sea.depth))
        spatial = k * (np.cos(heading) * self.reference[0] + np.sin(heading) * self.reference[1])
        return a, b, x * np.exp(-1j * spatial)

    def wrench(self, data: mujoco.MjData | None) -> np.ndarray:
        """Excitation plus radiation memory [N, N·m] about the body origin, world axes."""
        w = self.block(data)[:6].copy()
        if self._excitation is not None:
            t = data.time if data is not None else 0.0
            phase = self.sea.omega * t
            w += self.ramp(t) * (self._excitation.real @ np.cos(phase)
                                 - self._excitation.imag @ np.sin(phase))
        return w

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.sync_sea(data)
        apply_wrench(model, data, self.body_id, self.wrench(data), data.xpos[self.body_id])

    def advance(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Advance the radiation memory with the velocity of the body origin (inside mj_step,
        after the state advanced; MuJoCo's velocities are still those of the last stage) and
        hold the new memory force over the next step's stages."""
        vel = np.empty(6)
        # mjOBJ_XBODY: the velocity of the body frame origin (mjOBJ_BODY would give that of
        # the centre of mass, which is not the BEM reference point when the CG is offset)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_XBODY, self.body_id, vel, 0)
        block = self.block(data)
        block[:6] = self.radiation.step(np.r_[vel[3:], vel[:3]], block[6:])

    def native_tables(self, model: mujoco.MjModel) -> dict[str, np.ndarray]:
        """BEM excitation on its (ω, β) grid and the discrete radiation model, laid out as
        ``src/potential.h`` reads them: the state-space model's structured form (one row per
        state: Φ's diagonal, upper and lower couplings, Γ₀, Γ₁, C, input and output DOF), or
        the convolution kernel of the DOF pairs that carry memory (the others are zero)."""
        omega, headings, x = self.excitation_table()
        rad = self.radiation
        tables: dict[str, np.ndarray] = {
            "body": np.array([self.body_id], float),
            "reference": self.reference,
            "omega": omega,
            "headings": headings,
            "excitation_re": x.real, "excitation_im": x.imag,
        }
        if isinstance(rad, ConvolutionRadiation):
            kernel = rad.kernel  # (N, 6, 6): force DOF i, velocity DOF j
            pairs = np.argwhere(np.any(kernel != 0.0, axis=0))  # row-major (i, j)
            tables.update(method=np.array([1.0]), dt=np.array([rad.dt]),
                          taps=np.array([float(rad.n_taps)]), pairs=pairs.astype(float),
                          kernel=np.array([kernel[:, i, j] for i, j in pairs]))
        else:
            tables.update(method=np.array([0.0]), state_space=packed(
                [(rad._d, 1), (rad._up, 1), (rad._lo, 1), (rad._g0, 1), (rad._g1, 1),
                 (rad._c, 1), (rad._inp, 1), (rad._out, 1)], rad.n_states))
        return tables
