"""User models: MJCF + hydrodynamic sidecar (+ optional Python builder) outside floatenv.

Each test writes a small model into a temporary directory and checks what floatenv makes of
it against an independent value: closed-form heave periods (hydrostatic and tendon
stiffness), the static balance of buoyancy, weight and line tensions, the sidecar's own
numbers, the tutorial platform's published periods (``docs/new_platform.md``).
"""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest
import yaml

import floatenv.models.registry as registry
from floatenv.analysis.decay import free_decay
from floatenv.cli import main
from floatenv.models import BuiltModel, add_model_path, build, register

RHO, G = 1025.0, 9.81
RADIUS = 0.25  # m, the test buoy's column
MASS = 150.0  # kg
TUTORIAL = Path(__file__).resolve().parents[1] / "docs" / "new_platform"

BUOY_XML = """<mujoco model="{name}">
  <option timestep="0.005" integrator="RK4"/>
  <default><geom contype="0" conaffinity="0" density="0"/></default>
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint name="hull"/>
      <inertial pos="0 0 -0.9" mass="{mass}" diaginertia="20 20 6"/>
      <geom name="column" type="cylinder" fromto="0 0 -1.0  0 0 0.5" size="{radius}"/>
    </body>
  </worldbody>
</mujoco>
"""


@pytest.fixture(autouse=True)
def clean_registry(monkeypatch):
    """Each test starts from the bundled models only, with no search path."""
    monkeypatch.delenv(registry.MODEL_PATH_ENV, raising=False)
    registry._load_builtin()
    saved = dict(registry._REGISTRY), list(registry._MODEL_PATH)
    yield
    registry._REGISTRY.clear()
    registry._REGISTRY.update(saved[0])
    registry._MODEL_PATH[:] = saved[1]


def write_model(root: Path, name: str, sidecar: dict, mass: float = MASS,
                builder: str | None = None) -> Path:
    """``root/name/name.xml`` + ``name.hydro.yaml`` (+ ``name.py``); returns the directory."""
    folder = root / name
    folder.mkdir(parents=True)
    (folder / f"{name}.xml").write_text(BUOY_XML.format(name=name, mass=mass, radius=RADIUS))
    base = {"body": "hull", "members": [{"geom": "column", "Cd": 1.0, "Ca": 1.0,
                                         "n_strips": 20}],
            "settings": {"hydrostatics": "linear", "drag": False}, "depth": 5.0}
    (folder / f"{name}.hydro.yaml").write_text(yaml.safe_dump({**base, **sidecar}))
    if builder is not None:
        (folder / f"{name}.py").write_text(textwrap.dedent(builder))
    return folder


def waterplane_stiffness() -> float:
    return RHO * G * math.pi * RADIUS**2


# ------------------------------------------------------------------------------- physics
def test_free_buoy_heave_period_is_the_closed_form(tmp_path):
    """Unmoored, undamped: T = 2π √((M + A) / (ρ g A_w)) with the sidecar's added mass A."""
    added = 20.0
    write_model(tmp_path, "buoy_free", {"plates": [{"geom": "column", "added_mass": added}]})
    add_model_path(tmp_path)
    result = free_decay(build("buoy_free"), "heave", offset=0.02)
    expected = 2 * math.pi * math.sqrt((MASS + added) / waterplane_stiffness())
    assert result.natural_period_s == pytest.approx(expected, rel=5e-3)
    assert abs(result.damping_ratio) < 2e-3


def test_sidecar_tendons_add_their_axial_stiffness(tmp_path):
    """Three vertical tendons defined in the sidecar (k = EA/L): the heave period is
    2π √(M / (ρ g A_w + 3 EA/L)), and the MJCF gets the tendons and their sites."""
    ea, length = 4.0e3, 3.8  # N, m: anchors 4.0 m below the fairleads, so the lines are taut
    lines = {"line_types": {}, "lines": [{
        "name": "tether", "kind": "tendon", "azimuths_deg": [0, 120, 240],
        "fairlead": {"radius": RADIUS, "z": -1.0}, "anchor": {"radius": RADIUS},
        "length": length, "EA": ea}]}
    write_model(tmp_path, "buoy_tlp", {"mooring": lines, "depth": 5.0})
    built = register(tmp_path / "buoy_tlp" / "buoy_tlp.xml")
    built = build(built)
    model = built.model
    assert built.lines == ("tether_1", "tether_2", "tether_3")
    for name in built.lines:
        tid = model.tendon(name).id
        assert model.tendon_stiffness[tid] == pytest.approx(ea / length)
        assert model.tendon_lengthspring[tid, 1] == pytest.approx(length)
    fairlead = model.site("tether_2_fairlead")
    assert np.allclose(model.site_pos[fairlead.id],
                       [RADIUS * math.cos(math.radians(120)),
                        RADIUS * math.sin(math.radians(120)), -1.0], atol=1e-9)
    result = free_decay(built, "heave", offset=0.005)
    expected = 2 * math.pi * math.sqrt(MASS / (waterplane_stiffness() + 3 * ea / length))
    assert result.natural_period_s == pytest.approx(expected, rel=1e-2)


def test_multisegment_catenaries_hold_the_static_balance(tmp_path):
    """Two-segment catenary lines from an azimuth pattern: at the equilibrium the buoyancy
    equals the weight plus the lines' vertical pull at the fairleads."""
    mooring = {"line_types": {"chain": {"w": 4.0, "EA": 1.0e5, "mass_per_length": 0.5},
                              "rope": {"w": 0.5, "EA": 2.0e4}},
               "lines": [{"name": "leg", "azimuths_deg": [30, 150, 270],
                          "fairlead": {"radius": RADIUS, "z": -0.6}, "anchor": {"radius": 6.0},
                          "segments": [{"type": "chain", "length": 4.0},
                                       {"type": "rope", "length": 3.5}]}]}
    write_model(tmp_path, "buoy_cat", {"mooring": mooring, "depth": 5.0})
    add_model_path(tmp_path)
    built = build("buoy_cat")
    assert [line.name for line in built.catenary_lines] == ["leg_1", "leg_2", "leg_3"]
    assert [s.length for s in built.catenary_lines[0].segments] == [4.0, 3.5]
    assert built.catenary_lines[2].anchor == pytest.approx((0.0, -6.0, -5.0), abs=1e-12)
    assert built.mooring_method == "direct"

    import mujoco

    from floatenv.mooring.quasistatic import QuasiStaticMooring

    data = mujoco.MjData(built.model)
    built.reset(built.model, data)
    mujoco.mj_kinematics(built.model, data)
    lines = QuasiStaticMooring(built.model, list(built.catenary_lines), "direct")
    pull = lines.forces(data)[:, 2].sum()  # vertical force of the lines on the buoy [N], < 0
    bottom = data.xpos[built.model.body("hull").id][2] - 1.0  # column bottom, world z [m]
    buoyancy = RHO * G * math.pi * RADIUS**2 * (-bottom)
    assert pull < 0
    assert buoyancy == pytest.approx(MASS * G - pull, rel=1e-6)


def test_python_builder_customises_the_spec(tmp_path):
    """``NAME.py`` with PARAMS and customise(): the body mass becomes a parameter, and the free
    heave period follows √(M / (ρ g A_w))."""
    builder = """
        from floatenv.models import Param
        PARAMS = (Param("mass", 150.0, "kg", "body mass", 50.0, 190.0),)

        def customise(spec, hydro, mass):
            spec.body("hull").mass = mass
    """
    write_model(tmp_path, "buoy_py", {}, builder=builder)
    add_model_path(tmp_path)
    entry = registry.get_entry("buoy_py")
    assert "mass" in {p.name for p in entry.params}
    for mass in (100.0, 180.0):
        result = free_decay(build("buoy_py", mass=mass), "heave", offset=0.02)
        expected = 2 * math.pi * math.sqrt(mass / waterplane_stiffness())
        assert result.natural_period_s == pytest.approx(expected, rel=5e-3)
    with pytest.raises(ValueError, match=r"mass=300.*out of range"):
        build("buoy_py", mass=300.0)


def test_python_builder_may_register_its_own(tmp_path):
    """A user module with its own ``register_model`` builder (ending in finish_model)."""
    builder = """
        from pathlib import Path
        import mujoco, numpy as np
        from floatenv.hydrodynamics.spec import load_spec
        from floatenv.models import Param, finish_model, register_model

        HERE = Path(__file__).parent

        @register_model("buoy_own", (Param("scale", 1.0, "-", "mass factor", 0.5, 1.2),),
                        "own builder", "test")
        def build(scale=1.0):
            spec = mujoco.MjSpec.from_file(str(HERE / "buoy_own.xml"))
            spec.body("hull").mass = 150.0 * scale
            model = spec.compile()
            hydro = load_spec(HERE / "buoy_own.hydro.yaml")
            return finish_model(name="buoy_own", params={"scale": scale}, model=model,
                                hydro=hydro, depth=5.0, body="hull",
                                motion_point=np.zeros(3), spec=spec)
    """
    folder = write_model(tmp_path, "buoy_own", {}, builder=builder)
    add_model_path(tmp_path)
    built = build("buoy_own", scale=0.8)
    assert isinstance(built, BuiltModel)
    assert built.directory == folder.resolve()
    assert registry.get_entry("buoy_own").summary == "own builder"


# ---------------------------------------------------------------------------- discovery
def test_found_by_name_path_directory_and_environment(tmp_path, monkeypatch):
    folder = write_model(tmp_path, "buoy_find", {})
    with pytest.raises(ValueError, match="unknown model 'buoy_find'.*--model-path"):
        build("buoy_find")
    assert build(folder / "buoy_find.xml").name == "buoy_find"
    registry._REGISTRY.pop("buoy_find")
    assert build(folder / "buoy_find.hydro.yaml").name == "buoy_find"
    registry._REGISTRY.pop("buoy_find")
    assert build(str(folder)).name == "buoy_find"
    registry._REGISTRY.pop("buoy_find")
    monkeypatch.setenv(registry.MODEL_PATH_ENV, str(tmp_path))
    assert "buoy_find" in registry.available_models()
    assert build("buoy_find").directory == folder.resolve()
    assert register(folder) == "buoy_find"  # the same files again: a no-op


def test_flat_layout_and_explicit_name(tmp_path):
    folder = write_model(tmp_path, "buoy_flat", {})
    for f in folder.iterdir():
        f.rename(tmp_path / f.name)
    add_model_path(tmp_path)
    assert build("buoy_flat").name == "buoy_flat"
    other = tmp_path / "copy"
    other.mkdir()
    for suffix in (".xml", ".hydro.yaml"):
        (other / f"buoy_flat{suffix}").write_text((tmp_path / f"buoy_flat{suffix}").read_text())
    with pytest.raises(ValueError, match="taken by the model in"):
        register(other / "buoy_flat.xml")
    assert register(other / "buoy_flat.xml", name="buoy_second") == "buoy_second"


@pytest.mark.parametrize(("sidecar", "message"), [
    ({"depth": None}, r"depth \(water depth \[m\], > 0\) is required"),
    ({"depth": -3}, r"depth must be in"),
    ({"mooring": {"lines": [{"name": "l", "fairlead": [0, 0, -1], "anchor": [3, 0, -5],
                             "segments": [{"type": "wire", "length": 6}]}]}},
     r"mooring\.lines\[0\]\.segments\[0\]\.type must name a mooring\.line_types entry"),
    ({"mooring": {"lines": [{"name": "t", "kind": "tendon", "fairlead": [0, 0, -1],
                             "anchor": [0, 0, -5]}]}}, r"mooring\.lines\[0\]: a new tendon needs"),
    ({"bem": {"omegas": {"start": 2, "stop": 1, "n": 5}}}, r"bem\.omegas needs start < stop"),
    ({"mooring": {"method": "fast", "lines": []}}, r"mooring\.method must be one of"),
    ({"mooring": {"line_types": {"chain": {"w": -4.0, "EA": 1e5}}, "lines": []}},
     r"mooring\.line_types\.chain\.w must be in"),
    ({"mooring": {"line_types": {"chain": {"w": 4.0}}, "lines": []}},
     r"mooring\.line_types\.chain needs w .* and EA"),
    ({"mooring": {"line_types": {"chain": {"w": 4.0, "EA": 1e5, "grade": 3}}, "lines": []}},
     r"mooring\.line_types\.chain"),
    ({"damping": {"ratios": {"heave": 3}}}, r"damping\.ratios\.heave must be in \[0.0, 2.0\]"),
])
def test_bad_sidecar_names_the_field(tmp_path, sidecar, message):
    folder = write_model(tmp_path, "buoy_bad", sidecar)
    with pytest.raises(ValueError, match=message) as err:
        register(folder)
    assert "buoy_bad.hydro.yaml" in str(err.value)


def test_missing_files_and_bundled_names_are_refused(tmp_path):
    folder = write_model(tmp_path, "spar_heaveplate", {})
    with pytest.raises(ValueError, match="taken by a bundled model"):
        register(folder)
    (tmp_path / "lonely.xml").write_text(BUOY_XML.format(name="x", mass=1, radius=RADIUS))
    with pytest.raises(ValueError, match=r"no hydrodynamic sidecar .*lonely\.hydro\.yaml"):
        register(tmp_path / "lonely.xml")
    with pytest.raises(ValueError, match="--model-path .*: not a directory"):
        add_model_path(tmp_path / "nowhere")


# ---------------------------------------------------------------------------------- CLI
def test_cli_runs_a_user_model_by_name_and_by_file(tmp_path, capsys):
    write_model(tmp_path, "buoy_cli", {"damping": {"ratios": {"heave": 0.05}}})
    assert main(["--model-path", str(tmp_path), "decay", "buoy_cli", "--dof", "heave",
                 "--json"]) == 0
    by_name = json.loads(capsys.readouterr().out)
    assert by_name["damping_ratio"] == pytest.approx(0.05, abs=2e-3)
    registry._REGISTRY.pop("buoy_cli")
    xml = str(tmp_path / "buoy_cli" / "buoy_cli.xml")
    assert main(["decay", xml, "--dof", "heave", "--json"]) == 0
    by_file = json.loads(capsys.readouterr().out)
    assert by_file["period_s"] == pytest.approx(by_name["period_s"], rel=1e-12)
    assert main(["models", "--json", "--model-path", str(tmp_path)]) == 0
    listed = json.loads(capsys.readouterr().out)["models"]["buoy_cli"]
    assert listed["directory"] == str((tmp_path / "buoy_cli").resolve())
    assert set(listed["parameters"]) >= {"hydrostatics", "hydrodynamics"}


def test_cli_unknown_model_is_one_line(capsys):
    assert main(["decay", "no_such_model", "--dof", "heave"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--model-path" in err and "Traceback" not in err


# ---------------------------------------------------------------------------------- BEM
def test_bem_database_is_cached_beside_the_model_and_used(tmp_path, capsys, monkeypatch):
    """`floatenv bem` with no options takes the sidecar's bem: settings, caches the database
    in the model's bem/, and the model (potential flow by default with a bem: block) loads
    it with no builder code and no recomputation."""
    pytest.importorskip("capytaine")
    bem_block = {"omegas": {"start": 2.0, "stop": 30.0, "n": 6}, "resolution": 0.15}
    folder = write_model(tmp_path, "buoy_bem", {"bem": bem_block})
    assert main(["--model-path", str(tmp_path), "bem", "buoy_bem", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["omega_rad_s"] == [2.0, 30.0, 6] and result["resolution_m"] == 0.15
    cached = folder / "bem" / f"{result['key']}.nc"
    assert cached.is_file()

    import floatenv.hydrodynamics.bem as bem

    def no_solver(*args, **kwargs):
        raise AssertionError("the cached database must be used, not recomputed")

    monkeypatch.setattr(bem, "run_bem", no_solver)
    built = build("buoy_bem")
    assert built.params["hydrodynamics"] == "potential"
    assert built.potential.attrs["key"] == result["key"]
    # the strip members no longer add mass or wave forces: the database does
    assert all(m.Ca == 0.0 and not m.froude_krylov for m in built.hydro.members)
    # with no settings in the sidecar the model finds the cached database by its geometry
    registry._REGISTRY.pop("buoy_bem")
    sidecar = folder / "buoy_bem.hydro.yaml"
    data = yaml.safe_load(sidecar.read_text())
    data["bem"] = {}
    sidecar.write_text(yaml.safe_dump(data))
    assert build("buoy_bem").potential.attrs["key"] == result["key"]


# ----------------------------------------------------------------------------- tutorial
def _tutorial() -> BuiltModel:
    add_model_path(TUTORIAL)
    return build("volturnus_s")


def test_tutorial_mass_properties_are_the_particulars():
    """The MJCF's <inertial> holds what docs/new_platform/particulars.py computes."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("particulars", TUTORIAL / "particulars.py")
    particulars = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(particulars)
    expected = particulars.system()
    model = _tutorial().model
    bid = model.body("platform").id
    assert model.body_mass[bid] == pytest.approx(expected["mass_kg"], rel=1e-5)
    assert model.body_ipos[bid][2] == pytest.approx(expected["cm_z_m"], abs=1e-4)
    inertia = sorted(model.body_inertia[bid])
    want = sorted([expected["ixx_kgm2"], expected["iyy_kgm2"], expected["izz_kgm2"]])
    assert inertia == pytest.approx(want, rel=1e-4)


def test_tutorial_hull_displaces_the_published_volume():
    """At the design pose (body frame = world) the hull's members below z = 0 displace the
    definition's 20 206 m³: the cylinders' wet length times their area, the boxes whole."""
    import mujoco

    built = _tutorial()
    model = built.model
    volume = 0.0
    for name in built.hydro.hydrostatics_geoms:
        geom = model.geom(name)
        size = geom.size
        if geom.type[0] == mujoco.mjtGeom.mjGEOM_CYLINDER:  # vertical columns
            bottom, top = geom.pos[2] - size[1], geom.pos[2] + size[1]
            volume += math.pi * size[0] ** 2 * (min(top, 0.0) - bottom)
        else:  # submerged pontoons
            assert geom.pos[2] + size[2] < 0
            volume += 8 * size[0] * size[1] * size[2]
    assert volume == pytest.approx(built.seed["displaced_volume_m3"], rel=2e-4)


@pytest.mark.parametrize(("dof", "tolerance"), [("heave", 0.07), ("pitch", 0.05)])
def test_tutorial_decay_meets_the_published_periods(dof, tolerance):
    """Strip theory, nothing fitted: within a few per cent of the definition's periods (the
    tutorial's table gives the numbers and the reasons for the differences)."""
    built = _tutorial()
    result = free_decay(built, dof)
    published = built.seed["natural_periods_s"][dof]
    assert result.natural_period_s == pytest.approx(published, rel=tolerance)


@pytest.mark.slow
@pytest.mark.parametrize(("dof", "tolerance"), [("heave", 0.04), ("pitch", 0.02),
                                                ("surge", 0.04), ("yaw", 0.02)])
def test_tutorial_potential_flow_decay(dof, tolerance):
    """With the BEM database `floatenv bem` cached in docs/new_platform/bem/ (used without any
    builder code): every period within a few per cent of the definition's."""
    pytest.importorskip("xarray")
    import floatenv.hydrodynamics.bem as bem
    from floatenv.hydrodynamics.spec import BemSpec
    from floatenv.models.common import _cached_settings

    strip = _tutorial()
    if _cached_settings(strip, BemSpec(), TUTORIAL / "bem", bem) is None:
        pytest.skip("no BEM database of this hull in docs/new_platform/bem (floatenv bem)")
    built = build("volturnus_s", hydrodynamics="potential")
    result = free_decay(built, dof)
    published = built.seed["natural_periods_s"][dof]
    assert result.natural_period_s == pytest.approx(published, rel=tolerance)
