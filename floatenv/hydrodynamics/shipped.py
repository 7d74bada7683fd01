"""The BEM databases shipped with the bundled models: the hull each is computed for, its
settings, and how to regenerate them.

``python -m floatenv.hydrodynamics.shipped [MODEL ...]`` recomputes the databases (all by
default; each run checks the mesh and the physics, :func:`floatenv.hydrodynamics.bem.run_bem`)
and replaces the files in ``models/<name>/bem/``.  The tests load every shipped database with
:func:`shipped_database` and check its mesh and physics again (``tests/test_shipped_bem.py``).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

MODELS = ("deepcwind_spar", "oc3_hywind", "oc4_semi", "otec_spar", "semisub_1500m",
          "spar_heaveplate", "swath_usv")
"""Models with a shipped potential-flow database (each checked by tests/test_shipped_bem.py)."""

PENDING: dict[str, str] = {}
"""Models whose potential flow is built (:func:`source`) but not shipped: why."""


def source(name: str) -> tuple[Callable[[], Any], Callable[[], Any]]:
    """(factory of the built model the database is computed for, its
    :class:`~floatenv.hydrodynamics.bem.BemSettings`) of a bundled model."""
    from floatenv.models import (
        deepcwind_spar,
        oc3_hywind,
        oc4_semi,
        otec_spar,
        semisub_1500m,
        spar_heaveplate,
        swath_usv,
    )
    from floatenv.models.registry import build

    table: dict[str, tuple[Callable[[], Any], Callable[[], Any]]] = {
        "deepcwind_spar": (lambda: build("deepcwind_spar", hydrodynamics="strip"),
                           deepcwind_spar.bem_settings),
        "oc3_hywind": (oc3_hywind.bem_reference, oc3_hywind.bem_settings),
        "otec_spar": (lambda: otec_spar.bem_hull(1.0), otec_spar.bem_settings),
        "spar_heaveplate": (lambda: build("spar_heaveplate", hydrodynamics="strip"),
                            spar_heaveplate.bem_settings),
        "swath_usv": (swath_usv.bem_reference, swath_usv.bem_settings),
        "oc4_semi": (oc4_semi.bem_reference, oc4_semi.bem_settings),
        "semisub_1500m": (semisub_1500m.bem_reference, semisub_1500m.bem_settings),
    }
    if name not in table:
        raise ValueError(f"no BEM database settings for model {name!r}; models with them: "
                         f"{', '.join(table)}")
    return table[name]


def database_path(name: str) -> Path:
    """The file of ``name``'s shipped database (its key for the current settings)."""
    from floatenv.hydrodynamics.bem import database_key
    from floatenv.models.registry import MODELS_DIR

    factory, settings = source(name)
    s = settings()
    key = database_key(factory(), s.omegas, s.headings, s.resolution, s.geoms,
                       tapers=s.tapers, depth=s.depth, lid=s.lid)
    return MODELS_DIR / name / "bem" / f"{key}.nc"


def require_shipped(name: str) -> None:
    """ValueError naming the parameter if ``name``'s potential flow has no shipped database
    that passes the checks (:data:`PENDING`): building it would be a BEM run of half an hour
    that then fails a check."""
    if name in PENDING and not database_path(name).exists():
        raise ValueError(f"parameter hydrodynamics=potential of model {name}: no BEM database "
                         f"is shipped ({PENDING[name]}); allowed: hydrodynamics=strip")


def shipped_database(name: str) -> tuple[Any, Any, Any]:
    """(built model, settings, dataset) of ``name``'s shipped database; FileNotFoundError if
    the file for the current geometry and settings is missing (no BEM is run)."""
    from floatenv.hydrodynamics.bem import load_database

    factory, settings = source(name)
    path = database_path(name)
    if not path.exists():
        raise FileNotFoundError(f"model {name}: no shipped BEM database {path} for the current "
                                f"geometry and settings: regenerate it with python -m "
                                f"floatenv.hydrodynamics.shipped {name}")
    return factory(), settings(), load_database(path)


def regenerate(name: str, progress: bool = True) -> Path:
    """Recompute ``name``'s database, remove the files of earlier settings, return the path."""
    factory, settings = source(name)
    path = database_path(name)
    settings().database(factory(), force=True, progress=progress,
                        cache_dir=path.parent)
    for old in path.parent.glob("*.nc"):
        if old != path:
            old.unlink()
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", default=list(MODELS), help="models (default all)")
    args = parser.parse_args(argv)
    for name in args.models:
        path = regenerate(name)
        print(f"{name}: {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
