"""``semisub_1500m`` — deep-water semi-submersible drilling platform with 12 catenary lines
(seed 004, full scale).

Source: Y. Liu, Y. Peng & D. Wan, *Numerical investigation on interaction between a
semi-submersible platform and its mooring system* (SJTU, after Shi 2011;
``shared/seeds/004_e3cba0d688a61aa1.txt``): Table 1 (platform), Table 2 (lines), Table 4
(line compositions), Table 5 (RAOs at T = 11.5 s, H = 6 m).  Files: ``models/semisub_1500m/``
(MJCF, sidecar, README with every assumption).

Geometry (Table 1): two pontoons 114.07 × 20.12 × 8.54 m, 58.56 m apart; four columns
17.385 × 15.86 m with 3.96 m fillets, 54.83 m × 58.56 m apart, from the pontoon top to the deck
at 30 m above the baseline; draft 19.0 m; deck 78.68 × 78.68 × 8.60 m (above water, visual).
The filleted column section, A = a b − (4 − π) r² = 262.27 m², is modelled as a box with the
same aspect ratio and the same area (sides × 0.9753): hydrostatic stiffness, displacement and
Morison volumes are those of the real section; the waterplane inertia differs by < 1 %.

Mass: the displacement at the 19 m draft is ρ∇ = 51 428 t (Table 1 "tonnage" 51 465 t, −0.07 %);
the lines pull down with ΣV = 12 V_fairlead (≈ 1366 t for the original lines at 200 t
pretension), so the platform mass is M = ρ∇ − ΣV/g ≈ 50 062 t and the model floats at the
19 m draft with the original lines.  The Table 4 variants keep that mass and their anchors are
placed for 200 t pretension at the design position (as the seed does), so case A (more chain
hanging) floats lower, case B higher — the seed's remark on the mean heave position.

KG (parameter ``kg``, default 20.0 m): Table 1's KG = 24.26 m gives a *negative* longitudinal
metacentric height with this geometry (KB 6.35 m, BM_L = I_L/∇ = 16.3 m ⇒ GM_L ≈ −1.7 m; roll
GM_T ≈ 0.43 m), so the printed KG cannot be that of the platform as modelled (the printed
column spacing, section and draft are mutually consistent with the tonnage, so the KG is the
odd one out).  We take KG = 20.0 m, which gives GM_T ≈ 4.7 m and GM_L ≈ 2.6 m (typical of a
drilling semi in operation, 2–5 m) — an assumption, documented in the README; the RAOs at
11.5–15.5 s, far from the pitch resonance, change by < 2 % between KG 19 and 23.5 m.

Mooring (``mooring``): ``static`` — 12 quasi-static chain–polyester–chain catenary lines
(:class:`~floatenv.mooring.quasistatic.QuasiStaticMooring`, solved from a bicubic table or
directly); ``dynamic`` — the same lines as lumped-mass lines in MuJoCo
(:mod:`floatenv.mooring.lumped`); ``none`` — hull only.  Line layout (Figure 8a is not in our
copy of the seed): four groups of three lines, group centres at 45°, 135°, 225° and 315° from
+x, 5° apart within a group; lines #1–#3 in the first group (+x, +y), #6 the last of the second
group (−x), so #1 is a downwave and #6 an upwave line in waves along +x.  All three fairleads
of a group sit on the outer corner of the column at the keel depth (19 m, an assumption: the
seed says only "at the outside surface of columns"; its two anchor tensions are matched within
0.1 % with the fairlead ≈ 3–4 m below the surface instead, +0.3 / +0.6 % at 19 m).

Dynamic lines: masses from steel/polyester densities, ``line_segments`` split by length with
at least 3 segments on the upper chain, time step = the lines' critical step (≈ 2 ms, set by
the seabed damping of grounded chain nodes).  :func:`hold_then_release` starts a free decay
with the lines settled at the offset; :func:`fairlead_motion_ratio` is the seed's forced
fairlead test (6 m at 11.5 s).
"""

from __future__ import annotations

import functools
import math
from dataclasses import replace

import mujoco
import numpy as np
from scipy.optimize import brentq

from floatenv.constants import GRAVITY, RHO_SEAWATER
from floatenv.hydrodynamics.spec import load_spec
from floatenv.models.common import SEMI_BEM_OMEGAS, finish_model
from floatenv.models.registry import MODELS_DIR, BuiltModel, Param, register_model
from floatenv.mooring.catenary import (
    POLYESTER_160MM,
    R4S_CHAIN_84MM,
    SEMISUB_1500M_FAIRLEAD_DEPTH,
    SEMISUB_1500M_PRETENSION,
    SEMISUB_1500M_WATER_DEPTH,
    Segment,
    solve_multisegment,
)
from floatenv.mooring.quasistatic import CatenaryLine

# ------------------------------------------------------------------ Table 1 (seed 004)
DECK = (78.68, 78.68, 8.60)  # m
DECK_BOTTOM = 30.0  # m above the baseline
COLUMN = (17.385, 15.86, 21.46)  # m: along x, along y, height
FILLET = 3.96  # m
COLUMN_X = 54.83  # m between column centre lines, longitudinal
COLUMN_Y = 58.56  # m, transverse
PONTOON = (114.07, 20.12, 8.54)  # m
PONTOON_Y = 58.56  # m between pontoon centre lines
TONNAGE = 51465.3e3  # kg
KG_TABLE1 = 24.26  # m above the baseline
DRAFT = 19.0  # m
ROLL_GYRADIUS = 33.3  # m
PITCH_GYRADIUS = 32.4  # m
YAW_GYRADIUS = 40.0  # m — not in the seed (assumed; affects yaw only)
DEPTH = SEMISUB_1500M_WATER_DEPTH  # 1500 m

COLUMN_AREA = COLUMN[0] * COLUMN[1] - (4.0 - math.pi) * FILLET**2  # 262.27 m²
_SCALE = math.sqrt(COLUMN_AREA / (COLUMN[0] * COLUMN[1]))
COLUMN_BOX = (COLUMN[0] * _SCALE, COLUMN[1] * _SCALE)  # equal-area box section [m]

#: Body origin below the surface [m]: centroid of the wet column volume (module docstring).
ORIGIN_DEPTH = (DRAFT - PONTOON[2]) / 2.0

# ------------------------------------------------------------------ Table 4 compositions
#: Upper chain / polyester / lower chain lengths [m] (Table 4); segments run anchor first.
COMPOSITIONS = {
    "original": (150.0, 2650.0, 1500.0),
    "A": (800.0, 2000.0, 1500.0),
    "B": (150.0, 3150.0, 1000.0),
}

#: Group centre angles [deg] and the in-group spacing [deg] (assumed, module docstring).
GROUP_ANGLES = (45.0, 135.0, 225.0, 315.0)
LINE_SPACING = 5.0

#: Seed 004 data for tests and the validation report.
SEED = {
    "source": "Liu, Peng & Wan, Numerical investigation on interaction between a "
              "semi-submersible platform and its mooring system (SJTU; after Shi 2011)",
    "tonnage_kg": TONNAGE,
    "kg_m": KG_TABLE1,
    "draft_m": DRAFT,
    "wave_height_m": 6.0,
    "wave_periods_s": [11.5, 13.0, 15.5],
    "wave_lengths_m": [206.481, 263.823, 374.197],
    "pretension_N": SEMISUB_1500M_PRETENSION,
    "anchor_tension_N": {"original": 1.60764e6, "A": 1.10279e6},
    "rao_11_5": {  # Table 5: surge m/m, heave m/m, pitch deg/m
        "original": {"surge": 0.5205, "heave": 0.3523, "pitch": 0.7612},
        "A": {"surge": 0.5521, "heave": 0.3604, "pitch": 0.7716},
        "B": {"surge": 0.5205, "heave": 0.3523, "pitch": 0.7566},
    },
    "dynamic_amplification": 6.0,  # "almost six times", fairlead moved 6 m at 11.5 s
    "linear_offset_m": 50.0,
}

PARAMS = (
    Param("mooring", "static", "", "static (quasi-static catenary lines) | dynamic (lumped-mass "
          "lines in MuJoCo) | none (hull only)", choices=("static", "dynamic", "none")),
    Param("lines", "original", "", "line composition of Table 4 (upper chain / polyester / "
          "lower chain): original 150/2650/1500, A 800/2000/1500, B 150/3150/1000 m",
          choices=("original", "a", "b")),
    Param("kg", 20.0, "m", "centre of gravity above the baseline (Table 1's 24.26 m gives "
          "GM_L < 0; see README)", 15.0, 24.26),
    Param("mooring_method", "table", "", "static lines: bicubic table | direct Newton solve",
          choices=("table", "direct")),
    Param("hydrostatics", "linear", "", "linear | nonlinear (instantaneous wetted surface)",
          choices=("linear", "nonlinear")),
    Param("line_segments", 24, "-", "dynamic lines: lumped segments per line (split over the "
          "three sections by length, ≥ 1 each)", 6, 200),
    Param("hydrodynamics", "strip", "", "strip (Morison) | potential (the shipped Capytaine "
          "database + radiation memory)", choices=("strip", "potential")),
    Param("radiation", "state_space", "", "radiation memory of the potential path: "
          "state_space (fitted) | convolution (ring buffer)",
          choices=("state_space", "convolution")),
)

#: BEM settings of the shipped database (models/semisub_1500m/bem/; its checks and the strip
#: comparison: models/semisub_1500m/README.md): the semis'
#: frequency grid (SEMI_BEM_OMEGAS), 3 m panels at depth; the
#: BEM runs in deep water (1500 m: kh > 3 above 0.14 rad/s, below the lowest natural
#: frequency of interest), which needs a fraction of the finite-depth Green function's time
BEM_OMEGAS = SEMI_BEM_OMEGAS  # rad/s (floatenv.models.common)
BEM_RESOLUTION = 3.0  # m


def bem_settings():
    """The shipped database's settings (:class:`floatenv.hydrodynamics.bem.BemSettings`)."""
    from floatenv.hydrodynamics.bem import BemSettings

    return BemSettings(tuple(BEM_OMEGAS), BEM_RESOLUTION, depth=math.inf)


def bem_reference() -> BuiltModel:
    """The model whose equilibrium pose the shipped database is computed at."""
    return build_semisub_1500m(mooring="static", lines="original", kg=20.0)


def composition(lines: str) -> tuple[Segment, ...]:
    """Sections of one line of composition ``lines`` (Table 4), anchor first."""
    key = {"original": "original", "a": "A", "b": "B"}.get(str(lines).lower(), lines)
    if key not in COMPOSITIONS:
        raise ValueError(f"parameter lines={lines!r}: allowed values are original, A, B")
    upper, middle, lower = COMPOSITIONS[key]
    return (Segment(R4S_CHAIN_84MM, lower), Segment(POLYESTER_160MM, middle),
            Segment(R4S_CHAIN_84MM, upper))


@functools.lru_cache(maxsize=8)
def pretension_span(segments: tuple[Segment, ...],
                    height: float = DEPTH - SEMISUB_1500M_FAIRLEAD_DEPTH,
                    pretension: float = SEMISUB_1500M_PRETENSION) -> float:
    """Horizontal fairlead–anchor span X0 [m] at which the fairlead tension is ``pretension``
    [N] for a fairlead ``height`` [m] above the anchor (brentq on the catenary solution)."""
    total = sum(s.length for s in segments)

    def excess(x: float) -> float:
        return solve_multisegment(x, height, list(segments)).tension_fairlead - pretension

    return float(brentq(excess, 0.5 * total, total - 0.05 * height, xtol=1e-6))


def line_angles() -> list[float]:
    """Azimuth of each of the 12 lines [rad], line #1 first (module docstring)."""
    return [math.radians(c + d) for c in GROUP_ANGLES for d in (-LINE_SPACING, 0.0,
                                                                 LINE_SPACING)]


def fairlead_position(angle: float) -> np.ndarray:
    """World position of a fairlead at the design pose [m]: the outer, rounded corner of the
    column in the quadrant of ``angle`` (the point of the fillet facing 45° outwards), at the
    keel depth ``SEMISUB_1500M_FAIRLEAD_DEPTH``."""
    sx, sy = np.sign(math.cos(angle)), np.sign(math.sin(angle))
    r = FILLET / math.sqrt(2.0)
    x = sx * (COLUMN_X / 2 + COLUMN[0] / 2 - FILLET + r)
    y = sy * (COLUMN_Y / 2 + COLUMN[1] / 2 - FILLET + r)
    return np.array([x, y, -SEMISUB_1500M_FAIRLEAD_DEPTH])


def displaced_volume() -> float:
    """∇ at the 19 m draft [m³]: two pontoons and four (equal-area) columns to the surface."""
    return 2 * PONTOON[0] * PONTOON[1] * PONTOON[2] + 4 * COLUMN_AREA * (DRAFT - PONTOON[2])


def catenary_lines(lines: str) -> tuple[CatenaryLine, ...]:
    """The 12 quasi-static lines of a composition, anchors placed for 200 t pretension."""
    segs = composition(lines)
    span = pretension_span(segs)
    out = []
    for k, ang in enumerate(line_angles(), start=1):
        f = fairlead_position(ang)
        anchor = (float(f[0] + span * math.cos(ang)), float(f[1] + span * math.sin(ang)),
                  -DEPTH)
        out.append(CatenaryLine(f"line_{k}", f"fairlead_{k}", anchor, segs))
    return tuple(out)


def mooring_vertical_force(lines: str) -> float:
    """Σ V_fairlead of the 12 lines at the design pose [N] (all lines are alike)."""
    segs = composition(lines)
    r = solve_multisegment(pretension_span(segs), DEPTH - SEMISUB_1500M_FAIRLEAD_DEPTH,
                           list(segs))
    return 12.0 * r.V_fairlead


def platform_mass() -> float:
    """M = ρ∇ − ΣV/g with the original lines [kg] (module docstring)."""
    return RHO_SEAWATER * displaced_volume() - mooring_vertical_force("original") / GRAVITY


def _base_spec(kg: float) -> tuple[mujoco.MjSpec, float]:
    """Spec with Table 1 geometry, mass, CG, inertia and the 12 fairlead sites; returns the
    spec and the CG height in the body frame [m]."""
    spec = mujoco.MjSpec.from_file(str(MODELS_DIR / "semisub_1500m" / "semisub_1500m.xml"))
    z0 = -ORIGIN_DEPTH  # body origin, world z at the design pose
    keel = -DRAFT - z0  # keel in the body frame
    hull = spec.body("hull")
    hull.pos = [0.0, 0.0, z0]
    mass = platform_mass()
    cg = keel + kg
    hull.mass = mass
    hull.ipos = [0.0, 0.0, cg]
    hull.inertia = [mass * ROLL_GYRADIUS**2, mass * PITCH_GYRADIUS**2, mass * YAW_GYRADIUS**2]
    for name, side in (("pontoon_port", 1.0), ("pontoon_starboard", -1.0)):
        g = spec.geom(name)
        g.size = [PONTOON[0] / 2, PONTOON[1] / 2, PONTOON[2] / 2]
        g.pos = [0.0, side * PONTOON_Y / 2, keel + PONTOON[2] / 2]
    for name, sx, sy in (("column_fp", 1, 1), ("column_fs", 1, -1), ("column_ap", -1, 1),
                         ("column_as", -1, -1)):
        g = spec.geom(name)
        g.size = [COLUMN_BOX[0] / 2, COLUMN_BOX[1] / 2, COLUMN[2] / 2]
        g.pos = [sx * COLUMN_X / 2, sy * COLUMN_Y / 2, keel + PONTOON[2] + COLUMN[2] / 2]
    deck = spec.geom("deck")
    deck.size = [DECK[0] / 2, DECK[1] / 2, DECK[2] / 2]
    deck.pos = [0.0, 0.0, keel + DECK_BOTTOM + DECK[2] / 2]
    spec.site("cg").pos = [0.0, 0.0, cg]
    for k, ang in enumerate(line_angles(), start=1):
        f = fairlead_position(ang)
        hull.add_site(name=f"fairlead_{k}", pos=[f[0], f[1], f[2] - z0], size=[0.8, 0, 0],
                      rgba=[0.1, 0.1, 0.1, 1])
    return spec, cg


@register_model("semisub_1500m", PARAMS,
                "deep-water drilling semi-submersible, 12 chain-polyester-chain catenary lines "
                "in 1500 m (seed 004)", SEED["source"])
def build_semisub_1500m(
    mooring: str = "static",
    lines: str = "original",
    kg: float = 20.0,
    mooring_method: str = "table",
    hydrostatics: str = "linear",
    line_segments: float = 24,
    hydrodynamics: str = "strip",
    radiation: str = "state_space",
) -> BuiltModel:
    """Build the platform (see the module docstring for sources and assumptions)."""
    spec, cg = _base_spec(kg)
    for line in catenary_lines(lines):  # anchor sites (visual; the catenary uses the numbers)
        spec.worldbody.add_site(name=f"anchor_{line.name.split('_')[1]}", pos=list(line.anchor),
                                size=[3.0, 0, 0], rgba=[0.2, 0.2, 0.2, 1])
    model = spec.compile()
    hydro = load_spec(MODELS_DIR / "semisub_1500m" / "semisub_1500m.hydro.yaml")
    hydro = hydro.with_settings(hydrostatics=hydrostatics)
    if hydrodynamics == "potential":  # BEM: the members keep Morison drag only
        hydro = replace(hydro, members=tuple(replace(m, Ca=0.0, Ca2=0.0, froude_krylov=False)
                                             for m in hydro.members))
    qs_lines = catenary_lines(lines) if mooring != "none" else ()
    params = {"mooring": mooring, "lines": lines, "kg": kg, "mooring_method": mooring_method,
              "hydrostatics": hydrostatics, "line_segments": int(line_segments),
              "hydrodynamics": hydrodynamics, "radiation": radiation}
    built = finish_model(spec=spec, name="semisub_1500m", params=params, model=model,
                         hydro=hydro,
                         depth=DEPTH, body="hull", motion_point=np.array([0.0, 0.0, cg]),
                         seed=SEED, catenary_lines=qs_lines)
    built.mooring_method = mooring_method
    if hydrodynamics == "potential":
        _add_potential(built, radiation)
    if mooring == "dynamic":
        built = _attach_lumped_lines(built, spec, int(line_segments))
    vol = displaced_volume()
    built.notes += [
        f"displacement at {DRAFT} m draft {RHO_SEAWATER * vol / 1e3:.1f} t "
        f"(Table 1 tonnage {TONNAGE / 1e3:.1f} t)",
        f"mass {platform_mass() / 1e3:.1f} t = displacement − ΣV/g of the original lines",
        f"KG {kg} m (Table 1: {KG_TABLE1} m gives GM_L < 0)",
        f"column section {COLUMN_BOX[0]:.3f} × {COLUMN_BOX[1]:.3f} m box, area "
        f"{COLUMN_AREA:.2f} m² (filleted 17.385 × 15.86 m, r 3.96 m)",
        f"lines {lines}: anchor span {pretension_span(composition(lines)):.1f} m for 200 t",
    ]
    return built


def _add_potential(built: BuiltModel, radiation: str) -> None:
    """The shipped database (hull at the original lines' equilibrium) moved to ``built``'s
    body origin; another line set or KG changes the draft by centimetres, which the
    coefficients neglect."""
    from floatenv.hydrodynamics.bem import equilibrium_pose, shift_reference
    from floatenv.hydrodynamics.shipped import require_shipped

    require_shipped("semisub_1500m")

    p = built.params
    nominal = (p["mooring"] in ("static", "dynamic") and p["lines"] == "original"
               and p["kg"] == 20.0)
    reference = built if nominal else bem_reference()
    database = bem_settings().database(reference)
    built.potential = shift_reference(database, equilibrium_pose(built)[0])
    built.radiation = radiation
    rise = equilibrium_pose(built)[0][2] - equilibrium_pose(reference)[0][2]
    if abs(rise) > 1e-3:
        built.notes.append(f"potential flow: the database is of the original lines' draft; "
                           f"this variant floats {rise:+.3f} m from it (neglected)")


#: Material densities for the line masses [kg/m³] (not in the seed): steel chain, polyester.
STEEL_DENSITY = 7850.0
POLYESTER_DENSITY = 1380.0


def lumped_sections(lines: str) -> list[Segment]:
    """Sections of a composition with masses from the material densities (chain 154 kg/m,
    polyester 16.3 kg/m; :func:`floatenv.mooring.lumped.with_material_density`)."""
    from floatenv.mooring.lumped import with_material_density

    dens = (STEEL_DENSITY, POLYESTER_DENSITY, STEEL_DENSITY)
    return [Segment(with_material_density(s.line_type, d), s.length)
            for s, d in zip(composition(lines), dens, strict=True)]


def section_counts(sections: list[Segment], n_segments: int) -> list[int]:
    """Lumped segments per section: ``n_segments`` split by length, but at least 3 on the
    upper (fairlead) chain, whose sag would otherwise be a single straight chord (its tension
    at the start would then be ≈ 40 % low) [-]."""
    total = sum(s.length for s in sections)
    counts = [max(1, round(n_segments * s.length / total)) for s in sections]
    counts[-1] = max(counts[-1], 3)
    return counts


def _attach_lumped_lines(built: BuiltModel, spec: mujoco.MjSpec, n_segments: int) -> BuiltModel:
    """Rebuild ``built`` with the 12 lines as lumped-mass lines (``mooring=dynamic``).

    The hull starts at the quasi-static equilibrium found with the catenary lines; the nodes
    start on the catenary profile of that pose, so the start is (nearly) at rest. The time step
    is the smallest critical time step of the lines (:func:`floatenv.mooring.lumped.
    critical_timestep`: explicit stability limit × 0.5).
    """
    from floatenv.mooring.lumped import CHAIN_MORISON, ROPE_MORISON, add_lumped_line

    qpos = np.asarray(built.equilibrium_qpos, float)
    hull = spec.body("hull")
    hull.pos = qpos[:3].tolist()
    hull.quat = qpos[3:7].tolist()
    sections = lumped_sections(built.params["lines"])
    spec.option.timestep = 1e-6  # checked below against the lines' critical time step
    counts = section_counts(sections, n_segments)
    specs = []
    for line in built.catenary_lines:
        k = line.name.split("_")[1]
        f = fairlead_position(line_angles()[int(k) - 1])
        f[2] += qpos[2] + ORIGIN_DEPTH  # the hull's equilibrium heave
        specs.append(add_lumped_line(spec, line.name, list(line.anchor), line.fairlead_site,
                                     fairlead_point=f, segments=sections,
                                     n_segments=counts, depth=DEPTH,
                                     morison=[CHAIN_MORISON, ROPE_MORISON, CHAIN_MORISON]))
    dt = min(ln.critical_timestep for ln in specs)
    spec.option.timestep = float(dt)
    model = spec.compile()
    built.model = model
    built.equilibrium_qpos = model.qpos0.copy()
    built.lumped_lines = tuple(specs)
    built.spec = spec
    built.catenary_lines = ()
    built.notes.append(f"dynamic lines: {specs[0].n_segments} lumped segments per line "
                       f"{specs[0].segments_per_section}, time step {dt * 1e3:.3f} ms")
    return built


def fairlead_motion_ratio(lines: str = "original", n_segments: int | tuple[int, ...] = 24,
                          amplitude: float = 6.0, period: float = 11.5, n_periods: int = 8,
                          filter_hz: float = 1.0) -> dict:
    """Seed 004 §"Effects of dynamic loading": one line's fairlead moved x(t) = A sin(2πt/T)
    along the line's plane; dynamic (lumped-mass) against quasi-static fairlead tension.

    The fairlead is a mocap body driven on the prescribed motion (ramped in over two periods);
    the dynamic tension amplitude is half the peak-to-peak of the last three periods after a
    4th-order Butterworth low-pass at ``filter_hz`` [Hz] (removes the axial ringing of the
    discretisation, :mod:`floatenv.mooring.lumped` "Dynamic tension"); the quasi-static
    amplitude is that of the catenary solution over one period of the same motion.

    ``n_segments``: total (split as for ``mooring=dynamic``, :func:`section_counts`) or one
    count per section, anchor first.

    Returns a dict with ``quasi_static_N``, ``dynamic_N``, ``ratio``, ``ratio_raw`` (unfiltered),
    ``mean_dynamic_N``, ``mean_quasi_static_N``, ``timestep_s``, ``segments``.
    """
    from scipy.signal import butter, sosfiltfilt

    from floatenv.mooring.lumped import (
        CHAIN_MORISON,
        ROPE_MORISON,
        LumpedLineModel,
        add_lumped_line,
    )

    sections = lumped_sections(lines)
    z = DEPTH - SEMISUB_1500M_FAIRLEAD_DEPTH
    x0 = pretension_span(composition(lines))
    spec = mujoco.MjSpec()
    spec.option.timestep = 1e-6
    line = add_lumped_line(spec, "forced", [0.0, 0.0, -DEPTH], None,
                           [x0, 0.0, -SEMISUB_1500M_FAIRLEAD_DEPTH], segments=sections,
                           n_segments=section_counts(sections, n_segments)
                           if isinstance(n_segments, int) else list(n_segments),
                           mocap=True, depth=DEPTH,
                           morison=[CHAIN_MORISON, ROPE_MORISON, CHAIN_MORISON])
    from floatenv.native.attach import standalone
    from floatenv.simulation import DEFAULT_BACKEND

    spec.option.timestep = line.critical_timestep
    lm = LumpedLineModel(spec.compile(), line)
    model, data = standalone(spec, "forced_fairlead", [lm], lm.model, DEFAULT_BACKEND)
    omega = 2.0 * math.pi / period
    f0 = np.array([x0, 0.0, -SEMISUB_1500M_FAIRLEAD_DEPTH])
    dt = model.opt.timestep
    rec_t, rec_T = [], []
    for k in range(int(round(n_periods * period / dt))):
        t = (k + 1) * dt
        ramp = min(t / (2 * period), 1.0)
        lm.set_fairlead(data, f0 + [ramp * amplitude * math.sin(omega * t), 0.0, 0.0],
                        [ramp * amplitude * omega * math.cos(omega * t), 0.0, 0.0])
        mujoco.mj_step(model, data)
        if k % 5 == 0:
            rec_t.append(data.time)
            rec_T.append(lm.fairlead_tension(data))
    t, tension = np.array(rec_t), np.array(rec_T)
    fs = 1.0 / float(np.median(np.diff(t)))
    smooth = sosfiltfilt(butter(4, filter_hz, fs=fs, output="sos"), tension)
    last = t > (n_periods - 3) * period
    dyn = 0.5 * float(np.ptp(smooth[last]))
    xs = x0 + amplitude * np.sin(np.linspace(0.0, 2.0 * np.pi, 91))
    qs_t = np.array([solve_multisegment(x, z, list(composition(lines))).tension_fairlead
                     for x in xs])
    qs = 0.5 * float(np.ptp(qs_t))
    segs, guess, qs_series = list(composition(lines)), None, []
    for tk in t:  # the quasi-static line on the same (ramped) motion
        x = x0 + min(tk / (2 * period), 1.0) * amplitude * math.sin(omega * tk)
        r = solve_multisegment(x, z, segs, initial_guess=guess)
        guess = (r.H, r.V_fairlead)
        qs_series.append(r.tension_fairlead)
    return {"quasi_static_N": qs, "dynamic_N": dyn, "ratio": dyn / qs,
            "ratio_raw": 0.5 * float(np.ptp(tension[last])) / qs,
            "mean_dynamic_N": float(tension[last].mean()), "mean_quasi_static_N":
            float(qs_t.mean()), "timestep_s": dt, "segments": list(line.segments_per_section),
            "time_s": t.tolist(), "tension_N": tension.tolist(),
            "tension_filtered_N": smooth.tolist(), "tension_quasi_static_N": qs_series}


def hold_then_release(sim, offsets: dict[str, float], hold_time: float = 30.0) -> None:
    """Displace the platform by ``offsets`` (as :meth:`Simulation.reset`), hold it there for
    ``hold_time`` seconds while dynamic lines settle to the displaced fairleads, then leave it
    at rest at t = 0 — a free-decay release with the lines in equilibrium, instead of a
    platform jumped away from lines still on the undisplaced profile (that jump stretches the
    top segments by metres and kicks the platform).
    """
    if not (np.isfinite(hold_time) and hold_time >= 0.0):
        raise ValueError(f"hold_time must be ≥ 0 s, got {hold_time}")
    sim.reset(offsets)
    model, data = sim.model, sim.data
    body = sim.body_id
    jnt = model.body_jntadr[body]
    qadr, vadr = model.jnt_qposadr[jnt], model.jnt_dofadr[jnt]
    held = data.qpos[qadr:qadr + 7].copy()
    for _ in range(int(round(hold_time / model.opt.timestep))):
        mujoco.mj_step(model, data)
        data.qpos[qadr:qadr + 7] = held
        data.qvel[vadr:vadr + 6] = 0.0
    data.time = 0.0
    data.qvel[vadr:vadr + 6] = 0.0
    mujoco.mj_forward(model, data)
