"""``oc4_semi`` — the OC4-DeepCwind semi-submersible floating wind platform, full scale.

Source: A. Robertson, J. Jonkman, M. Masciola, H. Song, A. Goupee, A. Coulling & C. Luan (2014),
*Definition of the Semisubmersible Floating System for Phase II of OC4*, NREL/TP-5000-60601
(the standard public floating-wind reference); member joints and drag coefficients as in the
OpenFAST r-test HydroDyn/MoorDyn model of that definition (``5MW_OC4Semi_WSt_WavesWN``).
Files: ``models/oc4_semi/`` (MJCF, sidecar, README with every assumption).

Platform (definition, platform properties): main column D 6.5 m (−20 … +10 m), three offset
columns D 12 m (−14 … +12 m) on base columns D 24 m (−20 … −14 m) at 28.87 m from the centre
line (50 m apart), pontoons and braces D 1.6 m; draft 20 m; platform mass incl. ballast
1.3473·10⁷ kg, CM 13.46 m below SWL, roll/pitch/yaw inertia about the CM 6.827·10⁹,
6.827·10⁹, 1.226·10¹⁰ kg·m²; displaced volume 13 917 m³; 200 m water.

The NREL 5 MW turbine is carried as rigid masses (``turbine=true``, the default, so that decay
periods compare with the published full-system ones): tower 249 718 kg as a uniform rod from
10 to 87.6 m (CM 43.4 m), rotor–nacelle assembly 350 000 kg as a point mass at 89.55 m (the
mass-weighted nacelle/hub/blade CM heights; its 0.3 m fore-aft offset is neglected, so the
platform floats upright).

Mooring (definition, mooring table): 3 catenary lines at 60°, 180°, 300°; fairleads 14 m deep
at 40.868 m radius, anchors 200 m deep at 837.6 m; unstretched length 835.5 m, diameter
0.0766 m, mass 113.35 kg/m (108.63 kg/m in water), EA 753.6 MN; frictionless seabed.
Quasi-static (:class:`~floatenv.mooring.quasistatic.QuasiStaticMooring`).

Heave plates: the base columns carry axial added mass ρD³/3 each (a disc; together 1.42·10⁷ kg
against WAMIT's 1.47·10⁷ kg) and axial drag with ``plate_cd`` (default 4.8) on the disc area.

Hull hydrodynamics (``hydrodynamics``): ``strip`` (default; Morison strips and heave plates, no
radiation damping) or ``potential`` — a Capytaine database (``models/oc4_semi/bem/``) of the
large-volume members, the main column and the three offset columns on their base columns
(:data:`BEM_GEOMS`), meshed as one closed surface with the internal faces removed and a lid in
the column waterplanes: their excitation, A∞ and Cummins radiation memory (``radiation``).  The
pontoons and braces (D 1.6 m, kD ≤ 0.4 below 1.6 rad/s: slender) stay Morison members with
their Froude–Krylov force and strip added mass (Ca = 1) beside the BEM (the split HydroDyn
makes with ``PropPot``; the OC4 reference WAMIT model meshes them too, which 2 m panels cannot
resolve: such meshes failed the Haskind check here).  Every member keeps its Morison drag, the
heave plates their axial drag.  Neglected: the pontoons' and braces' diffraction interaction
with the columns.  The shipped database (1.25 m panels on the columns: 6318 + 1060 lid
panels, 66 min on one core) passes the mesh and physics checks: Haskind within
4.5 % of the peak damping (2 m panels: 7.1 %), A(ω) → A∞ within 2.0 % of the spread
(yaw in the bracket form: its damping is still half its peak at 1.6 rad/s and decays slower
than ω^-1.5, so the grid does not determine its tail; :mod:`floatenv.hydrodynamics.bem_checks`).
"""

from __future__ import annotations

import math
from dataclasses import replace

import mujoco
import numpy as np

from floatenv.constants import GRAVITY, RHO_SEAWATER
from floatenv.hydrodynamics.spec import load_spec
from floatenv.models.common import SEMI_BEM_OMEGAS, finish_model
from floatenv.models.registry import MODELS_DIR, BuiltModel, Param, register_model
from floatenv.mooring.catenary import LineType, Segment
from floatenv.mooring.quasistatic import CatenaryLine

DEPTH = 200.0  # m
ORIGIN_Z = -12.0  # m, body origin below the surface (MJCF comment)

# platform (definition, "platform structural properties")
PLATFORM_MASS = 1.3473e7  # kg
PLATFORM_CM_Z = -13.46  # m
PLATFORM_INERTIA = (6.827e9, 6.827e9, 1.226e10)  # kg·m² about the CM
DISPLACED_VOLUME = 13917.0  # m³

# NREL 5 MW turbine (Jonkman et al. 2009, NREL/TP-500-38060; OC3/OC4 tower)
TOWER_MASS = 249718.0  # kg
TOWER_BASE, TOWER_TOP = 10.0, 87.6  # m above SWL
RNA_MASS = 350000.0  # kg: hub 56 780 + nacelle 240 000 + blades 3 × 17 740
RNA_Z = 89.55  # m

# mooring (definition, "mooring system properties")
FAIRLEAD_RADIUS = 40.868  # m
FAIRLEAD_DEPTH = 14.0  # m
ANCHOR_RADIUS = 837.6  # m
LINE_LENGTH = 835.5  # m
LINE_DIAMETER = 0.0766  # m
LINE_MASS = 113.35  # kg/m
LINE_WET_MASS = 108.63  # kg/m in water
LINE_EA = 753.6e6  # N
LINE_ANGLES = (60.0, 180.0, 300.0)  # deg

OC4_LINE = LineType("OC4 chain (equivalent)", w=LINE_WET_MASS * GRAVITY, EA=LINE_EA,
                    mass_per_length=LINE_MASS, diameter=LINE_DIAMETER)

#: Published full-system natural periods [s]: OC4 Phase II code comparison, Robertson et al.
#: (2014), "Offshore Code Comparison Collaboration Continuation within IEA Wind Task 30: Phase
#: II results regarding a floating semisubmersible wind system", OMAE2014-24040, Fig. 3
#: (natural frequencies 0.0093, 0.0088, 0.0578, 0.0375, 0.0373 Hz for surge, sway, heave,
#: roll, pitch, as quoted by NREL's forum, forums.nrel.gov/t/1730).
SEED = {
    "source": "Robertson et al. (2014), Definition of the Semisubmersible Floating System for "
              "Phase II of OC4, NREL/TP-5000-60601",
    "natural_periods_source": "Robertson et al. (2014), OC4 Phase II results, OMAE2014-24040, "
                              "Fig. 3 (frequencies as quoted at forums.nrel.gov/t/1730)",
    "natural_periods_s": {"surge": 1 / 0.0093, "sway": 1 / 0.0088, "heave": 1 / 0.0578,
                          "roll": 1 / 0.0375, "pitch": 1 / 0.0373},
    "displaced_volume_m3": DISPLACED_VOLUME,
    "added_mass_wamit_kg": {"surge": 6.49e6, "heave": 1.47e7},
    "mooring_stiffness": {"surge": 7.08e4, "heave": 1.91e4},  # N/m, definition eq. (5-15)
}

PARAMS = (
    Param("mooring", "static", "", "static (3 quasi-static catenary lines) | none",
          choices=("static", "none")),
    Param("turbine", "true", "", "carry the NREL 5 MW tower and rotor-nacelle assembly as "
          "rigid masses (the published decay periods are of the full system)",
          choices=("true", "false")),
    Param("plate_cd", 4.8, "-", "axial drag coefficient of the heave plates (base columns)",
          0.0, 20.0),
    Param("mooring_method", "table", "", "static lines: bicubic table | direct Newton solve",
          choices=("table", "direct")),
    Param("hydrostatics", "linear", "", "linear | nonlinear (instantaneous wetted surface)",
          choices=("linear", "nonlinear")),
    Param("hydrodynamics", "strip", "", "strip (Morison + heave plates) | potential (Capytaine "
          "BEM of the columns + radiation memory, pontoons and braces Morison members; no "
          "database shipped yet: refused with the reason)", choices=("strip", "potential")),
    Param("radiation", "state_space", "", "radiation memory of the potential path: "
          "state_space (fitted) | convolution (ring buffer)",
          choices=("state_space", "convolution")),
)

#: The large-volume members in the BEM mesh (main column, offset columns, base columns); the
#: pontoons and braces stay Morison members under ``hydrodynamics=potential``.
BEM_GEOMS = ("main_column", "upper_column_1", "upper_column_2", "upper_column_3",
             "base_column_1", "base_column_2", "base_column_3")

#: BEM settings of the shipped database (models/oc4_semi/bem/): the semis' frequency grid
#: (SEMI_BEM_OMEGAS), 1.25 m panels on the columns (6318 + 1060 lid panels, 66 min on
#: one core; 2 m panels fail the Haskind check, models/oc4_semi/README.md), 200 m of water
BEM_OMEGAS = SEMI_BEM_OMEGAS  # rad/s (floatenv.models.common)
BEM_RESOLUTION = 1.25  # m


def bem_settings():
    """The shipped database's settings (:class:`floatenv.hydrodynamics.bem.BemSettings`)."""
    from floatenv.hydrodynamics.bem import BemSettings

    return BemSettings(tuple(BEM_OMEGAS), BEM_RESOLUTION, geoms=BEM_GEOMS)


def potential_sidecar(hydro):
    """The strip sidecar for ``hydrodynamics=potential``: the members in the BEM mesh
    (:data:`BEM_GEOMS`) keep their Morison drag only (the database gives their added mass and
    wave excitation), the heave plates their axial drag only; the pontoons and braces keep
    everything."""
    return replace(hydro, members=tuple(replace(m, Ca=0.0, Ca2=0.0, froude_krylov=False)
                                        if m.geom in BEM_GEOMS else m for m in hydro.members),
                   plates=tuple(replace(p, added_mass="none") for p in hydro.plates))


def bem_reference() -> BuiltModel:
    """The model whose equilibrium pose the shipped database is computed at."""
    return build_oc4_semi(hydrodynamics="strip")


def mass_properties(turbine: bool) -> tuple[float, float, np.ndarray]:
    """Total mass [kg], CG height above SWL [m] and inertia about the CG (diagonal) [kg·m²].

    Parallel-axis sum of the platform (definition), the tower (uniform rod, I = m L²/12 about
    its CM for roll and pitch) and the rotor–nacelle assembly (point mass)::

        z_G = Σ m_i z_i / Σ m_i,   I_xx = Σ [I_i + m_i (z_i − z_G)²]
    """
    parts = [(PLATFORM_MASS, PLATFORM_CM_Z, np.array(PLATFORM_INERTIA, float))]
    if turbine:
        length = TOWER_TOP - TOWER_BASE
        rod = TOWER_MASS * length**2 / 12.0
        parts.append((TOWER_MASS, 0.5 * (TOWER_BASE + TOWER_TOP), np.array([rod, rod, 0.0])))
        parts.append((RNA_MASS, RNA_Z, np.zeros(3)))
    mass = sum(m for m, _, _ in parts)
    zg = sum(m * z for m, z, _ in parts) / mass
    inertia = np.zeros(3)
    for m, z, i in parts:
        inertia += i + m * (z - zg) ** 2 * np.array([1.0, 1.0, 0.0])
    return mass, zg, inertia


def catenary_lines() -> tuple[CatenaryLine, ...]:
    """The three quasi-static lines, anchors from the definition's mooring table."""
    out = []
    for k, deg in enumerate(LINE_ANGLES, start=1):
        a = math.radians(deg)
        anchor = (ANCHOR_RADIUS * math.cos(a), ANCHOR_RADIUS * math.sin(a), -DEPTH)
        out.append(CatenaryLine(f"line_{k}", f"fairlead_{k}", anchor,
                                (Segment(OC4_LINE, LINE_LENGTH),)))
    return tuple(out)


@register_model("oc4_semi", PARAMS,
                "OC4-DeepCwind semi-submersible (NREL 5 MW), 3 catenary lines in 200 m",
                SEED["source"])
def build_oc4_semi(mooring: str = "static", turbine: str = "true", plate_cd: float = 4.8,
                   mooring_method: str = "table", hydrostatics: str = "linear",
                   hydrodynamics: str = "strip", radiation: str = "state_space") -> BuiltModel:
    """Build the OC4-DeepCwind platform (see the module docstring)."""
    with_turbine = turbine == "true"
    spec = mujoco.MjSpec.from_file(str(MODELS_DIR / "oc4_semi" / "oc4_semi.xml"))
    mass, zg, inertia = mass_properties(with_turbine)
    body = spec.body("platform")
    body.pos = [0.0, 0.0, ORIGIN_Z]
    body.mass = mass
    body.ipos = [0.0, 0.0, zg - ORIGIN_Z]
    body.inertia = inertia.tolist()
    spec.site("cg").pos = [0.0, 0.0, zg - ORIGIN_Z]
    for k, deg in enumerate(LINE_ANGLES, start=1):
        a = math.radians(deg)
        spec.site(f"fairlead_{k}").pos = [FAIRLEAD_RADIUS * math.cos(a),
                                          FAIRLEAD_RADIUS * math.sin(a),
                                          -FAIRLEAD_DEPTH - ORIGIN_Z]
    if not with_turbine:
        for name in ("tower", "nacelle"):
            spec.delete(spec.geom(name))
    for line in catenary_lines():
        spec.worldbody.add_site(name=f"anchor_{line.name.split('_')[1]}", pos=list(line.anchor),
                                size=[2.0, 0, 0], rgba=[0.2, 0.2, 0.2, 1])
    model = spec.compile()
    hydro = load_spec(MODELS_DIR / "oc4_semi" / "oc4_semi.hydro.yaml")
    hydro = hydro.with_settings(hydrostatics=hydrostatics)
    plates = tuple(type(p)(**{**p.__dict__, "Cd": float(plate_cd)}) for p in hydro.plates)
    hydro = type(hydro)(**{**hydro.__dict__, "plates": plates})
    if hydrodynamics == "potential":
        hydro = potential_sidecar(hydro)
    params = {"mooring": mooring, "turbine": turbine, "plate_cd": plate_cd,
              "mooring_method": mooring_method, "hydrostatics": hydrostatics,
              "hydrodynamics": hydrodynamics, "radiation": radiation}
    built = finish_model(
        spec=spec, name="oc4_semi",
        params=params,
        model=model, hydro=hydro, depth=DEPTH, body="platform",
        motion_point=np.array([0.0, 0.0, zg - ORIGIN_Z]), seed=SEED,
        catenary_lines=catenary_lines() if mooring == "static" else ())
    built.mooring_method = mooring_method
    if hydrodynamics == "potential":
        from floatenv.hydrodynamics.bem import equilibrium_pose, shift_reference
        from floatenv.hydrodynamics.shipped import require_shipped

        require_shipped("oc4_semi")
        # one database, of the moored platform with its turbine; another variant floats at
        # another draft, which the coefficients neglect (they are moved to its body origin)
        reference = built if (mooring, turbine) == ("static", "true") else bem_reference()
        database = bem_settings().database(reference)
        built.potential = shift_reference(database, equilibrium_pose(built)[0])
        built.radiation = radiation
        rise = equilibrium_pose(built)[0][2] - equilibrium_pose(reference)[0][2]
        if abs(rise) > 1e-3:
            built.notes.append(f"potential flow: the database is of the moored platform with "
                               f"its turbine; this variant floats {rise:+.2f} m from it "
                               f"(neglected)")
    built.notes += [
        f"mass {mass:.6g} kg, CG {zg:.3f} m above SWL"
        + (" (platform + rigid NREL 5 MW tower and RNA)" if with_turbine else " (platform)"),
        f"displaced volume {DISPLACED_VOLUME} m³ (definition) = "
        f"{RHO_SEAWATER * DISPLACED_VOLUME:.6g} kg of sea water",
    ]
    return built
