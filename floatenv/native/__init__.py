"""The native engine plugin ``floatenv.hydrodynamics`` and its Python host.

The C++ library (sources in ``floatenv/native/src``, built on install by scikit-build-core) is
loaded when ``mujoco`` is imported, through the ``mujoco.plugins`` entry point (the
``floatenv_mujoco_plugin`` shim), so a model file with the plugin opens in any MuJoCo program
of this Python; :func:`load` loads it otherwise.

Two backends evaluate the force terms of a :class:`~floatenv.simulation.Simulation`, both
inside the plugin's passive-force callback:

* ``"native"`` — the C++ terms (the default);
* ``"python"`` — the plugin calls back into Python (:func:`bind`), which runs the reference
  terms of :mod:`floatenv.forcemodel` on the same model and the same ``plugin_state``.

The library also reads a control step's block of physics steps back from MuJoCo's sensor
history (``floatenv_block_history``: :meth:`Simulation.history
<floatenv.simulation.Simulation.history>`), the same arithmetic as the numpy reference
:func:`floatenv.simulation.histories` (``reference=True``), bit for bit, and passes a sound
state after a step call (``floatenv_state_ok``, the fast path of
:meth:`Simulation.check_state <floatenv.simulation.Simulation.check_state>`).

There is no process-wide Python callback: compiling models, other simulations and other
threads are unaffected, and a data that no Simulation owns (a raw copy of a Python-backend
data) gets a clear error instead of zero forces.
"""

from __future__ import annotations

import ctypes
import os
import threading
import weakref
from dataclasses import dataclass, field
from pathlib import Path

import mujoco

PLUGIN_NAME = "floatenv.hydrodynamics"
LIBRARY_NAME = "libfloatenv_hydro.so"
TABLE_VERSION = 1  # floatenv/native/src/plugin.h kTableVersion

OFF, NATIVE, HOST, CLOSED = 0, 1, 2, 4  # modes of a data (plugin.h Mode)
_APPLY, _ADVANCE, _RESET = 0, 1, 2

_lib: ctypes.CDLL | None = None
_lock = threading.Lock()


class NativeUnavailable(RuntimeError):
    """The plugin library is missing or was built for another MuJoCo."""


def library_path() -> Path | None:
    """Where the plugin library is (``FLOATENV_NATIVE_LIBRARY`` overrides), or None."""
    env = os.environ.get("FLOATENV_NATIVE_LIBRARY")
    if env:
        return Path(env)
    here = Path(__file__).resolve().parent
    candidates = [here / LIBRARY_NAME]
    candidates += [Path(p) / LIBRARY_NAME for p in globals().get("__path__", [])]
    for path in candidates:
        if path.is_file():
            return path
    return None


def load() -> ctypes.CDLL:
    """Load (once) and check the plugin library; :class:`NativeUnavailable` explains why not."""
    global _lib
    with _lock:
        if _lib is not None:
            return _lib
        path = library_path()
        if path is None:
            raise NativeUnavailable(
                f"floatenv's native plugin library ({LIBRARY_NAME}) is not installed: "
                "reinstall floatenv with a C++17 compiler and CMake available "
                "(pip install . builds it), or set FLOATENV_NATIVE_LIBRARY")
        lib = ctypes.CDLL(str(path))  # registers the plugin (a second load is a no-op)
        built = lib.floatenv_mujoco_version()
        running = mujoco.mj_version()
        if built != running:
            raise NativeUnavailable(
                f"floatenv's native plugin was built for MuJoCo {built} but MuJoCo {running} "
                f"is running: reinstall floatenv (pip install --force-reinstall .)")
        if lib.floatenv_table_version() != TABLE_VERSION:
            raise NativeUnavailable(f"{path}: table version {lib.floatenv_table_version()}, "
                                    f"this floatenv needs {TABLE_VERSION}: rebuild it")
        lib.floatenv_set_mode.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int]
        lib.floatenv_get_mode.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        lib.floatenv_set_host.argtypes = [_HOST_FN]
        try:
            block_history, state_ok = lib.floatenv_block_history, lib.floatenv_state_ok
        except AttributeError as err:  # a library built from older sources
            raise NativeUnavailable(f"{path} lacks {err}: rebuild it (pip install "
                                    f"--force-reinstall .)") from None
        block_history.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_int] * 2 \
            + [ctypes.c_void_p] * 2
        block_history.restype = ctypes.c_int
        state_ok.argtypes = [ctypes.c_void_p] * 2 + [ctypes.c_int] * 4 + [ctypes.c_void_p] \
            + [ctypes.c_int] * 2
        state_ok.restype = ctypes.c_int
        lib.floatenv_set_host(_host_callback)
        _lib = lib
        return lib


def available() -> bool:
    try:
        load()
    except NativeUnavailable:
        return False
    return True


# ------------------------------------------------------------------------------ host
@dataclass
class _Binding:
    model: mujoco.MjModel
    data: weakref.ReferenceType
    terms: list
    error: BaseException | None = field(default=None)


_bound: dict[int, _Binding] = {}


def _dispatch(model_ptr: int, data_ptr: int, stage: int) -> int:
    binding = _bound.get(data_ptr)
    data = binding.data() if binding is not None else None
    if data is None or binding.model._address != model_ptr:
        return 2
    model = binding.model
    try:
        if stage == _APPLY:
            for term in binding.terms:
                term.apply(model, data)
        elif stage == _ADVANCE:
            for term in binding.terms:
                term.advance(model, data)
        else:
            for term in binding.terms:
                term.reset(data)
    except BaseException as err:  # noqa: BLE001 - re-raised by raise_pending
        binding.error = err
        return 1
    return 0


_HOST_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int)
_host_callback = _HOST_FN(_dispatch)


def set_mode(model: mujoco.MjModel, data: mujoco.MjData, mode: int) -> None:
    """Set the backend mode of ``data``: NATIVE, HOST, NATIVE | HOST, OFF (no forces: bare
    MuJoCo, for benchmarks) or CLOSED."""
    if load().floatenv_set_mode(model._address, data._address, int(mode)) != 0:
        raise ValueError("this model has no floatenv.hydrodynamics plugin instance")


def get_mode(model: mujoco.MjModel, data: mujoco.MjData) -> int:
    return int(load().floatenv_get_mode(model._address, data._address))


def bind(model: mujoco.MjModel, data: mujoco.MjData, terms: list, native: bool) -> None:
    """Evaluate ``terms`` (Python force models) on ``data`` through the host callback;
    ``native``: the C++ terms run as well (then ``terms`` are only the Python-only ones)."""
    key = data._address
    _bound[key] = _Binding(model, weakref.ref(data), list(terms))
    weakref.finalize(data, _bound.pop, key, None)
    mode = (NATIVE if native else 0) | (HOST if terms or not native else 0)
    set_mode(model, data, mode)


def unbind(model: mujoco.MjModel, data: mujoco.MjData, closed: bool = True) -> None:
    """Detach ``data``; ``closed``: it refuses to step from now on."""
    _bound.pop(data._address, None)
    set_mode(model, data, CLOSED if closed else NATIVE)


def raise_pending(data: mujoco.MjData, error: BaseException | None = None) -> None:
    """Re-raise the exception a Python term raised inside MuJoCo (``error``: MuJoCo's)."""
    binding = _bound.get(data._address)
    if binding is not None and binding.error is not None:
        err, binding.error = binding.error, None
        raise err from error
    if error is not None:
        raise error


def load_model(path) -> mujoco.MjModel:
    """A floatenv model file (``floatenv export``) compiled, its per-DOF added mass applied
    (:func:`floatenv.native.export.load_model`)."""
    from floatenv.native.export import load_model as _load_model

    return _load_model(path)
