"""Every shipped BEM database (:mod:`floatenv.hydrodynamics.shipped`) is present under the key
of the current geometry and settings, and passes the mesh checks
(:mod:`floatenv.hydrodynamics.mesh_checks`: watertight, volumes, duplicates, internal faces,
hydrostatics against floatenv's) and the physics checks
(:mod:`floatenv.hydrodynamics.bem_checks`: long-wave heave, Haskind, A → A∞) again.  No BEM
is solved here: a missing file fails with the command that regenerates it.  A failed check
raises an error naming the model and the check."""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr

pytest.importorskip("capytaine", reason="capytaine (optional 'bem' extra) not installed")

from floatenv.hydrodynamics import bem, bem_checks, mesh_checks, shipped  # noqa: E402
from floatenv.models.registry import MODELS_DIR  # noqa: E402

MODELS = shipped.MODELS


@pytest.fixture(scope="module", params=MODELS)
def database(request):
    """(name, built model, settings, dataset) of one shipped database."""
    name = request.param
    built, settings, ds = shipped.shipped_database(name)
    return name, built, settings, ds


def test_database_is_stored_under_its_key(database):
    name, _, _, ds = database
    assert ds.attrs["key"] == shipped.database_path(name).stem, name
    assert ds.attrs["model"] == name


def test_physics_checks(database):
    """Long-wave heave, Haskind (full circle of headings: every shipped grid has one) and
    A(ω) → A∞; DatabaseCheckError names the model and the check."""
    name, _, _, ds = database
    report = bem_checks.check_database(ds, name)
    assert not report["haskind"].get("skipped"), f"model {name}: Haskind not evaluated"
    assert report["haskind"]["band_points"] > 0
    assert not report["long_wave_heave"].get("skipped"), f"model {name}: no long-wave check"
    stored = json.loads(ds.attrs["physics_checks"])
    assert all(stored[c]["ok"] for c in bem_checks.CHECKS), name


def test_mesh_checks(database):
    """The hull is meshed again as run_bem meshes it (no solve) and checked; the panel count
    is the database's, so the file was computed on this mesh."""
    name, built, s, ds = database
    body = bem.hull_mesh(built, s.geoms, s.resolution, s.tapers, lid=s.lid,
                         omega_max=float(max(s.omegas)), depth=s.depth)
    mesh_checks.check_mesh(built, body, body.floatenv_surface,
                           bem.hull_parts(built, s.geoms, s.tapers), s.resolution, s.geoms)
    assert int(body.mesh.nb_faces) == int(ds.attrs["n_panels"]), name
    lid = 0 if body.lid_mesh is None else int(body.lid_mesh.nb_faces)
    assert lid == int(ds.attrs["n_lid_panels"]), name


def test_checks_read_the_file_as_written():
    """database_report on the netCDF opened directly (complex parts on their own axis) gives
    what it gives on the loaded database (it raised IndexError before)."""
    name = "spar_heaveplate"  # the smallest file: the reading is the same for all
    _, _, ds = shipped.shipped_database(name)
    with xr.open_dataset(shipped.database_path(name)) as raw:
        direct = bem_checks.database_report(raw.load())
    loaded = bem_checks.database_report(ds)
    for check in bem_checks.CHECKS:
        assert direct[check]["ok"] == loaded[check]["ok"]
        assert direct[check].get("error", 0.0) == pytest.approx(loaded[check].get("error", 0.0))


def test_no_database_without_a_key():
    """Every netCDF under models/*/bem/ is the current database of a shipped model (no stale
    file of an earlier mesh or settings, no failed run left behind)."""
    current = {shipped.database_path(name) for name in MODELS}
    stale = sorted(str(p.relative_to(MODELS_DIR)) for p in MODELS_DIR.glob("*/bem/*.nc")
                   if p not in current)
    assert not stale, f"databases no key uses: {stale}"


def test_heading_grid_resolves_the_energetic_band(database):
    """The Haskind band stops where the heading grid no longer resolves |X(β)|² (2kR < N − 2),
    never before the waves of the model's seas: the check covers at least the lower 40 % of
    the grid."""
    name, _, _, ds = database
    resolved = bem_checks.headings_resolve(ds)
    assert resolved is not None and resolved[: int(np.ceil(0.4 * resolved.size))].all(), name


def test_potential_flow_without_a_shipped_database_is_refused(monkeypatch, tmp_path):
    """A model whose database is pending (none passes the checks; none is pending today, so
    oc4_semi stands in, its file taken away): one line naming the parameter and the allowed
    value, not a BEM run of an hour that then fails a check."""
    from floatenv.models import build

    monkeypatch.setitem(shipped.PENDING, "oc4_semi", "its database fails a check")
    monkeypatch.setattr(shipped, "database_path", lambda name: tmp_path / f"{name}.nc")
    with pytest.raises(ValueError, match=r"parameter hydrodynamics=potential of model oc4_semi"
                                         r": no BEM database is shipped \(its database fails a "
                                         r"check\); allowed: hydrodynamics=strip"):
        build("oc4_semi", hydrodynamics="potential")


def test_missing_shipped_database_is_an_error_in_the_tests(spar_measured):
    """FLOATENV_BEM_CACHE_ONLY (set by conftest): a key with no file under models/ raises at
    once instead of solving (the 452 s swath_usv recomputation of issue 16)."""
    with pytest.raises(RuntimeError, match="model spar_heaveplate: no BEM database .* "
                                           "FLOATENV_BEM_CACHE_ONLY"):
        bem.bem_database(spar_measured, [1.0, 2.0], progress=False)
