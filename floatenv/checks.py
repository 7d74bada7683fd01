"""Checks of user input shared by the model sidecars, environments, options and configs."""

from __future__ import annotations

from collections.abc import Iterable


def reject_unknown(where: str, given: Iterable, allowed: Iterable) -> None:
    """ValueError naming ``where``, the keys of ``given`` that are not in ``allowed``, and the
    allowed keys (in their given order; sets sorted)."""
    allowed = sorted(allowed) if isinstance(allowed, (set, frozenset)) else list(allowed)
    unknown = sorted(set(map(str, given)) - set(map(str, allowed)))
    if unknown:
        raise ValueError(f"{where.rstrip(':')}: unknown key(s) {', '.join(unknown)}; allowed: "
                         f"{', '.join(map(str, allowed))}")
