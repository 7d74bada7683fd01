"""Command-line interface: ``floatenv {models,decay,rao,simulate,render,validate,bench,train,
evaluate,baseline,bench-env} ...``.

All quantities are SI (m, s, N, rad).  Angles are in degrees only where a user types or reads
them (``--heading``, rotational ``--offset``, ``heading_deg``), and are labelled so.

Exit codes: 0 success; 2 bad input (argparse errors and any ``ValueError`` from the library,
printed as one ``floatenv: error: ...`` line naming the argument and its allowed range on
stderr; also an output that cannot be written, missing memory or a missing extra); 3 the
simulation diverged or crossed one of the model's physical limits (:mod:`floatenv.limits`:
inclination, seabed, deck, line breaking), the reason on stderr; 130 interrupted; 1 only for a
bug (one line; ``FLOATENV_TRACEBACK=1`` shows the traceback).  With ``--json`` stdout holds
exactly one JSON object (non-finite numbers as ``null``) or nothing; progress bars (tqdm, with
an estimate of the remaining time; ``--quiet``: none), warnings and anything else go to stderr.

Every output path is checked before the work starts (a writable directory, the right suffix),
and files are written through a temporary file and a rename: a failed run leaves no partial
file.  Durations are bounded by the memory their samples would take and by
``MAX_PHYSICS_STEPS``.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import math
import os
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from floatenv.hydrodynamics.spec import DOF_NAMES

PROG = "floatenv"
EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
EXIT_INTERNAL = 1  # a bug (reported in one line; never for anything a user typed)
BACKENDS = ("native", "python")  # floatenv.simulation.BACKENDS (not imported: a fast --help)
DEFAULT_BACKEND_TEXT = "$FLOATENV_BACKEND or native"
SEAS = ("still", "regular", "jonswap", "pm", "white")
TRANSLATIONS = DOF_NAMES[:3]
#: commands with a progress bar (``--quiet`` turns it off)
QUIET_COMMANDS = ("simulate", "rao", "render", "train", "evaluate", "baseline", "validate",
                  "bem")
MODEL_PATH_HELP = ("directory of user models (NAME.xml + NAME.hydro.yaml, or NAME/ holding "
                   "them), searched before $FLOATENV_MODEL_PATH; repeatable")
DOF_UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "rad", "pitch": "rad",
             "yaw": "rad"}


# ---------------------------------------------------------------------------------- helpers
def _positive(name: str, value: float | None, unit: str) -> float | None:
    """``value`` unless it is not finite or ≤ 0 (None passes through); ValueError names it."""
    if value is None:
        return None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be > 0 {unit}, got {value:g}")
    return float(value)


def _finite(name: str, value: float | None, unit: str) -> float | None:
    if value is None:
        return None
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number [{unit}], got {value:g}")
    return float(value)


def _in_range(name: str, value: float | None, low: float, high: float, unit: str = "",
              low_open: bool = False) -> float | None:
    """``value`` if finite and in [low, high] (``(low, high]`` with ``low_open``); None passes
    through; ValueError names ``name`` and the range."""
    if value is None:
        return None
    ok = math.isfinite(value) and (low < value if low_open else low <= value) and value <= high
    if not ok:
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
        raise ValueError(f"{name} must be in {interval} {unit}, got {value:g}".replace(" ,", ","))
    return float(value)


def _int_in(name: str, value: int | None, low: int, high: int) -> int | None:
    """``value`` if in [low, high] (None passes through); ValueError names ``name``."""
    if value is None:
        return None
    if not low <= value <= high:
        raise ValueError(f"{name} must be an integer in [{low}, {high}], got {value}")
    return int(value)


#: share of the available memory that one run's stored samples may take
MEMORY_SHARE = 0.25
#: physics steps one command may simulate (about an hour at 30 µs per step)
MAX_PHYSICS_STEPS = 100_000_000
#: seeds of the random wave phases (numpy.random.default_rng accepts any; 32 bits suffice)
MAX_SEA_SEED = 2**32 - 1


def available_memory() -> int:
    """Memory available to this process [bytes]: ``MemAvailable`` of /proc/meminfo, else the
    physical memory, else 4 GiB."""
    with contextlib.suppress(OSError, ValueError):
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    with contextlib.suppress(AttributeError, ValueError, OSError):
        return int(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    return 4 << 30


def check_duration(name: str, value: float | None, dt: float, bytes_per_step: float = 0.0,
                   unit_name: str = "s") -> float | None:
    """``value`` [s] if > 0 and at most the longest run: ``MAX_PHYSICS_STEPS`` steps of ``dt``
    [s], and stored samples (``bytes_per_step`` per physics step) within
    ``MEMORY_SHARE`` of the available memory; ValueError names ``name`` and the bound."""
    if value is None:
        return None
    longest = MAX_PHYSICS_STEPS * dt
    why = f"{MAX_PHYSICS_STEPS:.0e} physics steps of {dt:g} s"
    if bytes_per_step > 0:
        by_memory = MEMORY_SHARE * available_memory() / bytes_per_step * dt
        if by_memory < longest:
            longest = by_memory
            why = (f"its samples would fill more than {MEMORY_SHARE:.0%} of the "
                   f"{available_memory() / 2**30:.1f} GiB of memory available")
    if not (math.isfinite(value) and 0 < value <= longest):
        raise ValueError(f"{name} must be in (0, {longest:.6g}] {unit_name} (longer: {why}), "
                         f"got {value:g}")
    return float(value)


def _sea_seed(value: int | None) -> int | None:
    return _int_in("--seed", value, 0, MAX_SEA_SEED)


def _nearest_existing(path: Path) -> Path:
    probe = path.absolute()
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    return probe


def _check_writable_dir(option: str, given: str, directory: Path) -> None:
    """ValueError unless files can be created in ``directory`` (or, if it does not exist yet,
    in its nearest existing ancestor, where it would be made): tried with a temporary file,
    which also catches read-only and special file systems (``/proc``)."""
    probe = _nearest_existing(directory)
    if not probe.is_dir():
        raise ValueError(f"{option} {given!r}: {str(probe)!r} is a file, not a directory")
    try:
        fd, name = tempfile.mkstemp(dir=probe, prefix=".floatenv-write-test-")
        os.close(fd)
        os.unlink(name)
    except OSError as err:
        raise ValueError(f"{option} {given!r}: cannot write in {str(probe)!r} "
                         f"({err.strerror or err})") from None


def check_output_file(option: str, given: str, suffixes: Sequence[str] = ()) -> Path:
    """The output file ``given`` of ``option``, checked before any work starts: a suffix in
    ``suffixes`` (if any), not a directory, a writable file if it exists, and a directory
    (or one that can be made) where it can be written; ValueError names the option."""
    path = Path(given)
    if not given.strip() or given.endswith(("/", os.sep)):
        raise ValueError(f"{option} must be a file name, got {given!r}")
    if suffixes and path.suffix.lower() not in suffixes:
        raise ValueError(f"{option} must end in {', '.join(suffixes)}, got {given!r}")
    if path.is_dir():
        raise ValueError(f"{option} {given!r} is a directory; give a file name")
    if path.exists() and not os.access(path, os.W_OK):
        raise ValueError(f"{option} {given!r} exists and is not writable")
    _check_writable_dir(option, given, path.parent)
    return path


def check_output_dir(option: str, given: str) -> Path:
    """The output directory ``given`` of ``option``, checked before any work starts (it may
    not exist yet); ValueError names the option."""
    path = Path(given)
    if not given.strip():
        raise ValueError(f"{option} must be a directory name, got {given!r}")
    if path.exists() and not path.is_dir():
        raise ValueError(f"{option} {given!r} is a file, not a directory")
    _check_writable_dir(option, given, path)
    return path


def write_atomically(path: Path, write: Callable[[Path], Any]) -> Any:
    """``write(tmp)`` to a temporary file beside ``path`` (same suffix), then rename it to
    ``path``: a failed or interrupted run leaves no partial file and keeps an old one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
    os.close(fd)
    tmp = Path(name)
    try:
        result = write(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would make the result private
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return result


def parse_param_args(items: Sequence[str] | None) -> dict[str, str]:
    """``["plate_ratio=1.5", ...]`` → ``{"plate_ratio": "1.5"}``; ValueError names ``--param``
    (a malformed entry or a key given twice)."""
    out: dict[str, str] = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        key, value = key.strip(), value.strip()
        if not sep or not key or not value:
            raise ValueError(f"--param expects KEY=VALUE (e.g. --param plate_ratio=1.5), "
                             f"got {item!r}")
        if key in out:
            raise ValueError(f"--param {key} is given twice ({key}={out[key]} and "
                             f"{key}={value}); give each parameter once")
        out[key] = value
    return out


def build_model(args: argparse.Namespace):
    """Build ``args.model`` with the ``--param`` values (validated by the registry)."""
    from floatenv.models import build

    return build(args.model, **parse_param_args(args.param))


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return _jsonable(value.tolist())
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, float) and not math.isfinite(value):
        return None  # JSON has no NaN or infinity: null (undefined, e.g. no oscillation)
    return value


def _emit_json(obj: dict) -> None:
    sys.stdout.write(json.dumps(_jsonable(obj), indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


@contextlib.contextmanager
def _stdout_to_stderr(active: bool) -> Iterator[None]:
    """In ``--json`` mode, send everything written to stdout (Python or C level) to stderr."""
    if not active:
        yield
        return
    saved_fd = None
    with contextlib.suppress(AttributeError, OSError, ValueError):
        sys.__stdout__.flush()
        sys.stderr.flush()
        saved_fd = os.dup(1)
        os.dup2(2, 1)
    try:
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        if saved_fd is not None:
            with contextlib.suppress(OSError, ValueError):
                sys.__stdout__.flush()
            os.dup2(saved_fd, 1)
            os.close(saved_fd)


def _format_params(params: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in params.items())


def _add_model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("model", metavar="MODEL",
                   help="model name (see `floatenv models`), or a user model's MODEL.xml, "
                        "MODEL.hydro.yaml or directory (docs/new_platform.md)")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", default=[],
                   help="model parameter, repeatable (ranges and units: `floatenv models`)")


def _add_sea_args(p: argparse.ArgumentParser, required: bool, prefix: str = "") -> None:
    """Sea-state options; ``prefix="wave-"`` gives ``--wave-height``/``--wave-period`` where
    ``--height`` means something else (the image height of ``render``)."""
    p.add_argument("--sea", required=required, choices=SEAS, default=None if required else "still",
                   help="still water, regular wave (--height, --period) or irregular "
                        "spectrum jonswap | pm | white (--hs, --tp)")
    p.add_argument("--hs", type=float, metavar="M", help="significant wave height [m]")
    p.add_argument("--tp", type=float, metavar="S", help="peak period [s]")
    p.add_argument("--gamma", type=float, metavar="G",
                   help="JONSWAP peak-enhancement factor [-] (default 3.3)")
    p.add_argument(f"--{prefix}height", dest="height", type=float, metavar="M",
                   help="regular wave height [m]")
    p.add_argument(f"--{prefix}period", dest="period", type=float, metavar="S",
                   help="regular wave period [s]")
    p.add_argument("--heading", type=float, default=0.0, metavar="DEG",
                   help="wave heading [deg], 0 = along +x (default 0)")
    p.add_argument("--seed", type=int, metavar="N",
                   help=f"random seed of the irregular wave phases, in [0, {MAX_SEA_SEED}] "
                        f"(default 0)")
    p.set_defaults(sea_prefix=prefix)


def _add_json(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true",
                   help="print one JSON object on stdout (SI units) instead of text")


# --------------------------------------------------------------------------------- commands
def cmd_models(args: argparse.Namespace) -> int:
    from floatenv.models import available_models

    models = {}
    for name, entry in sorted(available_models().items()):
        models[name] = {"summary": entry.summary, "source": entry.source,
                        "parameters": {p.name: p.describe() for p in entry.params},
                        "directory": None if entry.directory is None else str(entry.directory)}
    if args.json:
        _emit_json({"models": models})
        return 0
    for name, info in models.items():
        print(f"{name}: {info['summary']}")
        print(f"  source: {info['source']}")
        if info["directory"]:
            print(f"  user model: {info['directory']}")
        print("  parameters (--param KEY=VALUE):")
        for pname, d in info["parameters"].items():
            allowed = (f"one of {', '.join(d['choices'])}" if "choices" in d
                       else f"[{d['range'][0]:g}, {d['range'][1]:g}] {d['unit']}".rstrip())
            print(f"    {pname:<16} default {d['default']!s:<9} {allowed}")
            if d["doc"]:
                print(f"    {'':<16} {d['doc']}")
    return 0


def cmd_decay(args: argparse.Namespace) -> int:
    from floatenv.analysis.decay import default_offset, free_decay

    _positive("--duration", args.duration, "s")
    offset_user = _finite("--offset", args.offset,
                          "m" if args.dof in TRANSLATIONS else "deg")
    if offset_user is not None and offset_user == 0:
        raise ValueError("--offset must be non-zero")
    built = build_model(args)
    # free_decay keeps at most 20 000 samples: the bound is the physics steps
    duration = check_duration("--duration", args.duration, built.model.opt.timestep)
    rotation = args.dof not in TRANSLATIONS
    if offset_user is None:
        offset = default_offset(args.dof, built)
    else:
        offset = math.radians(offset_user) if rotation else offset_user
    _check_release(built, args.dof, offset, "--offset",
                   f"{offset_user:g} {'deg' if rotation else 'm'}" if offset_user else "")
    with _stdout_to_stderr(args.json):
        result = free_decay(built, args.dof, offset, duration)
    record = result.record
    simulated = float(record.time[-1] - record.time[0]) if record is not None else duration
    out = {
        "model": built.name,
        "params": built.params,
        "dof": args.dof,
        "period_s": float(result.period_s),
        "damping_ratio": float(result.damping_ratio),
        "natural_period_s": float(result.natural_period_s),
        "offset": float(offset),
        "duration_s": simulated,
    }
    if args.json:
        _emit_json(out)
        return 0
    shown = (f"{offset:g} m" if not rotation
             else f"{math.degrees(offset):g} deg ({offset:.4g} rad)")
    print(f"{built.name} — free decay in {args.dof}")
    print(f"  params           {_format_params(built.params)}")
    print(f"  release offset   {shown}")
    print(f"  simulated        {simulated:.3f} s")
    print(f"  damped period    {result.period_s:.4f} s")
    print(f"  natural period   {result.natural_period_s:.4f} s")
    print(f"  damping ratio    {result.damping_ratio:.4f}  "
          f"({100 * result.damping_ratio:.2f} % of critical)")
    return 0


def _check_release(built, dof: str, offset: float, option: str, shown: str,
                   deck: bool = True) -> None:
    """ValueError (naming ``option``) if displacing ``built`` by ``offset`` [m or rad] along
    ``dof`` from its equilibrium puts it beyond one of its limits (:mod:`floatenv.limits`;
    ``deck=False``: the seabed and the inclination only, for static offsets)."""
    limits = built.limits
    if limits is None:
        return
    if not deck:
        limits = replace(limits, deck=np.zeros((3, 0)))
    motions = np.zeros((1, 6))
    motions[0, DOF_NAMES.index(dof)] = offset
    _, name, message = limits.first_crossing(motions)
    if name is None:
        return
    what = f"{option} {shown}" if shown else f"the default {option} {offset:g}"
    allowed = ""
    if dof == "heave":
        low = limits.heave_range(deck=deck)[0]
        allowed = f"; allowed heave offsets ≥ {low:.4g} m"
    elif dof in ("roll", "pitch"):
        allowed = f"; allowed {dof} offsets within ±{math.degrees(limits.max_inclination):g} deg"
    raise ValueError(f"{what} along {dof}: {message}{allowed}")


def cmd_rao(args: argparse.Namespace) -> int:
    from floatenv.analysis.rao import rao_frequency_domain, rao_time_domain
    from floatenv.waves import SeaState

    periods = parse_number_list(args.periods, "--periods", "positive periods in s",
                                positive=True, max_count=1000)
    height = _positive("--height", args.height, "m")
    heading_deg = _in_range("--heading", args.heading, -360.0, 360.0, "deg")
    built = build_model(args)
    heading = math.radians(heading_deg)
    for period in periods:  # fail before simulating anything if a wave would break
        try:
            SeaState.regular(height=height, period=float(period), depth=built.depth,
                             heading=heading)
        except ValueError as err:
            raise ValueError(f"--height {height:g} at --periods entry {period:g} s: "
                             f"{err}") from None
    with _stdout_to_stderr(args.json):
        if args.method == "frequency":
            result = rao_frequency_domain(built, periods, heading=heading, height=height)
        else:
            with progress_bar(len(periods), "period", args.quiet, "rao (time domain)") as bar:
                result = rao_time_domain(built, periods, height, heading=heading,
                                         progress=lambda i, n: bar.update(i - bar.n))
    out = {"model": built.name, "params": built.params, **result.as_dict()}
    out["heading_deg"] = heading_deg
    if args.json:
        _emit_json(out)
        return 0
    print(f"{built.name} — RAOs ({out['method']} domain), H = {height:g} m, "
          f"heading {heading_deg:g} deg")
    print(f"  params  {_format_params(built.params)}")
    head = "".join(f"{n:>10}" for n in DOF_NAMES)
    units = "".join(f"{'[' + out['units'][n] + ']':>10}" for n in DOF_NAMES)
    print(f"  {'T [s]':>7}{head}")
    print(f"  {'':>7}{units}")
    for i, period in enumerate(out["periods_s"]):
        row = "".join(f"{out['rao'][n][i]:>10.4f}" for n in DOF_NAMES)
        print(f"  {period:>7.3f}{row}")
    return 0


def _sea_from_args(args: argparse.Namespace, depth: float):
    """SeaState for ``simulate``; ValueError names missing or invalid options."""
    from floatenv.waves import SeaState

    prefix = getattr(args, "sea_prefix", "")
    heading = math.radians(_in_range("--heading", args.heading, -360.0, 360.0, "deg"))
    _sea_seed(args.seed)  # checked even where it is ignored
    kind = args.sea
    if kind == "still":
        unused = [f"--{prefix if n in ('height', 'period') else ''}{n}"
                  for n in ("hs", "tp", "gamma", "height", "period", "seed")
                  if getattr(args, n) is not None]
        if unused:
            print(f"{PROG}: warning: {', '.join(unused)} ignored with --sea still",
                  file=sys.stderr)
        return SeaState.still(depth)
    if kind == "regular":
        missing = [f"--{prefix}{n}" for n in ("height", "period") if getattr(args, n) is None]
        if missing:
            raise ValueError(f"--sea regular needs {' and '.join(missing)} "
                             f"(wave height [m], period [s])")
        height = _positive(f"--{prefix}height", args.height, "m")
        period = _positive(f"--{prefix}period", args.period, "s")
        try:
            return SeaState.regular(height=height, period=period, depth=depth, heading=heading)
        except ValueError as err:
            raise ValueError(f"--{prefix}height {height:g} --{prefix}period {period:g}: "
                             f"{err}") from None
    missing = [f"--{n}" for n in ("hs", "tp") if getattr(args, n) is None]
    if missing:
        raise ValueError(f"--sea {kind} needs {' and '.join(missing)} "
                         f"(significant wave height [m], peak period [s])")
    hs = _positive("--hs", args.hs, "m")
    tp = _positive("--tp", args.tp, "s")
    gamma = 3.3 if args.gamma is None else _in_range("--gamma", args.gamma, 1.0, 10.0, "[-]")
    if args.gamma is not None and kind != "jonswap":
        print(f"{PROG}: warning: --gamma ignored with --sea {kind}", file=sys.stderr)
    seed = 0 if args.seed is None else _sea_seed(args.seed)
    try:
        return SeaState.irregular(kind, hs=hs, tp=tp, depth=depth, gamma=gamma,
                                  heading=heading, seed=seed)
    except ValueError as err:
        raise ValueError(f"--sea {kind} --hs {hs:g} --tp {tp:g}: {err}") from None


def _default_ramp(sea) -> float:
    d = sea.description
    if d.get("kind") == "regular":
        return 4.0 * d["period"]
    if d.get("kind") == "irregular":
        return 4.0 * d["tp"]
    return 0.0


def record_columns(record) -> tuple[list[str], np.ndarray]:
    """CSV header and (T, C) table of a :class:`~floatenv.simulation.Record`."""
    names = ["time_s"]
    names += [f"{n}_{DOF_UNITS[n]}" for n in DOF_NAMES]
    names += [f"{n}_vel_{DOF_UNITS[n]}_s" for n in DOF_NAMES]
    names += ["wave_elevation_m"]
    names += [f"tension_{line}_N" for line in record.line_names]
    table = np.column_stack([record.time, record.motions, record.velocities,
                             record.elevation, record.tensions.reshape(len(record.time), -1)])
    return names, table


def run_with_progress(sim, duration: float, sample: float | None, quiet: bool = False):
    """``sim.run(duration, sample_every=sample)`` in pieces, with a progress bar of the
    simulated time: the same physics steps and samples as one call (each piece ends on a
    sample and the next starts from it)."""
    from floatenv.simulation import Record

    dt = sim.model.opt.timestep
    every = max(1, int(round((sample or dt) / dt)))
    intervals = int(np.floor(duration / dt / every))  # as Simulation.run
    size = max(1, intervals // 200)
    pieces: list[Record] = []
    with progress_bar(intervals, "sample", quiet, "simulate") as bar:
        done = 0
        while done < intervals or not pieces:
            k = min(size, intervals - done)
            rec = sim.run((k * every + 0.5) * dt, sample_every=every * dt) if k else \
                sim.run(0.5 * dt, sample_every=every * dt)
            pieces.append(rec if not pieces else Record(
                rec.time[1:], rec.motions[1:], rec.velocities[1:], rec.tensions[1:],
                rec.elevation[1:], rec.line_names))
            done += k
            bar.update(k)
    first = pieces[0]
    return Record(*(np.concatenate([getattr(p, f) for p in pieces]) for f in
                    ("time", "motions", "velocities", "tensions", "elevation")),
                  first.line_names)


def cmd_simulate(args: argparse.Namespace) -> int:
    from floatenv.simulation import Simulation

    _positive("--duration", args.duration, "s")
    sample = _positive("--sample", args.sample, "s")
    if sample is not None and sample > args.duration:
        raise ValueError(f"--sample must not exceed --duration ({args.duration:g} s), got "
                         f"{sample:g} s")
    if args.ramp is not None and not (math.isfinite(args.ramp) and args.ramp >= 0):
        raise ValueError(f"--ramp must be >= 0 s, got {args.ramp:g}")
    out_path = check_output_file("--out", args.out)
    built = build_model(args)
    dt = built.model.opt.timestep
    every = max(1, int(round((sample or dt) / dt)))
    lines = len(built.lines) + 2 * (len(built.catenary_lines) + len(built.lumped_lines))
    # a sample holds time, 6 motions, 6 velocities, the elevation and the tensions (float64),
    # and the CSV table a copy of it
    duration = check_duration("--duration", args.duration, dt,
                              bytes_per_step=2 * 8 * (14 + lines) / every)
    sea = _sea_from_args(args, built.depth)
    ramp = _default_ramp(sea) if args.ramp is None else float(args.ramp)
    sim = Simulation(built, sea=sea, ramp_time=ramp)
    try:
        record = run_with_progress(sim, duration, sample, args.quiet)
    finally:
        sim.close()
    names, table = record_columns(record)
    write_atomically(out_path, lambda tmp: np.savetxt(
        tmp, table, delimiter=",", header=",".join(names), comments="", fmt="%.9g"))
    print(f"wrote {table.shape[0]} rows x {table.shape[1]} columns to {out_path} "
          f"({built.name}, sea {sea.description.get('kind')}, {record.time[-1]:.3f} s "
          f"simulated, ramp {ramp:g} s)")
    return 0


def _model_or_file(args: argparse.Namespace):
    """(built, sea) for a bundled model, or None for a model file (``--param`` refused)."""
    from floatenv.models.registry import is_model_file

    if args.model.endswith(".xml") and not is_model_file(args.model):
        if args.param:
            raise ValueError("--param applies to bundled models, not to a model file")
        return None
    built = build_model(args)
    return built, _sea_from_args(args, built.depth)


def cmd_export(args: argparse.Namespace) -> int:
    from floatenv.native.export import export
    from floatenv.simulation import Simulation

    out = check_output_file("--out", args.out, (".xml",))
    built = build_model(args)
    sea = _sea_from_args(args, built.depth)
    sim = Simulation(built, sea=sea, ramp_time=_default_ramp(sea))
    try:
        out.parent.mkdir(parents=True, exist_ok=True)  # checked creatable before the work
        export(sim, out)
    finally:
        sim.close()
    print(f"wrote {out} ({built.name}, {len(sim.terms)} force terms, sea "
          f"{sea.description.get('kind')}); open it with `floatenv view {out}` or "
          f"floatenv.native.load_model")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    import mujoco

    from floatenv.native import load_model

    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                 or os.environ.get("WAYLAND_DISPLAY")):
        raise ValueError("floatenv view opens MuJoCo's interactive viewer and needs a display "
                         "(DISPLAY is unset); use `floatenv render` for a headless video")
    import mujoco.viewer

    given = _model_or_file(args)
    if given is None:
        model = load_model(args.model)
    else:
        from floatenv.native.export import model_xml
        from floatenv.simulation import Simulation

        built, sea = given
        sim = Simulation(built, sea=sea, ramp_time=_default_ramp(sea))
        text = model_xml(sim)
        sim.close()
        model = mujoco.MjModel.from_xml_string(text)
        from floatenv.native.export import apply_armature

        apply_armature(model)
    mujoco.viewer.launch(model)
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    import time

    from floatenv.envs import ENV_IDS
    from floatenv.rendering import RenderingError, check_camera, check_video_path, render_frames
    from floatenv.simulation import Simulation

    _positive("--seconds", args.seconds, "s")
    fps = _in_range("--fps", args.fps, 1.0, 120.0, "frames/s")
    speed = _in_range("--speed", args.speed, 1.0, 200.0, "simulated s per video s")
    _int_in("--width", args.width, 16, 7680)
    _int_in("--height", args.image_height, 16, 4320)
    check_video_path(args.out)  # before any simulation: a bad name fails at once
    out = check_output_file("--out", args.out)
    check_camera(args.camera_distance, args.azimuth, args.elevation)
    # frames are kept in memory until they are encoded (two side by side with --compare)
    frame_bytes = 3 * args.width * args.image_height * (2 if args.compare else 1)
    seconds = check_duration("--seconds", args.seconds, speed / fps, bytes_per_step=frame_bytes)
    try:
        if args.model in ENV_IDS or args.model.startswith("floatenv/"):
            return _render_env(args, seconds)
        if speed != 1.0:
            raise ValueError("--speed (time lapse) needs an environment id (floatenv/...); a "
                             "model's video is in real time")
        if args.policy or args.compare:
            raise ValueError("--policy and --compare need an environment id (floatenv/...), "
                             "not a model name")
        built = build_model(args)
        sea = _sea_from_args(args, built.depth)
        sim = Simulation(built, sea=sea, ramp_time=_default_ramp(sea))
        start = time.perf_counter()
        try:
            with _progress_bar(int(np.ceil(seconds * args.fps)), "frame", args.quiet) as bar:
                frames = render_frames(sim, seconds, args.fps, args.width, args.image_height,
                                       progress=lambda i, n: bar.update(1),
                                       camera_distance=args.camera_distance,
                                       azimuth=args.azimuth, elevation=args.elevation,
                                       panel=args.panel)
        finally:
            sim.close()
        elapsed = time.perf_counter() - start
        _write_video(frames, out, args.fps)
    except RenderingError as err:  # no OpenGL, or the encoder failed: exit 2 with its message
        raise ValueError(str(err)) from err
    _print_video(frames, args.fps, out, elapsed, "")
    return 0


def _write_video(frames: list, out: Path, fps: float) -> None:
    """Encode ``frames`` to ``out`` through a temporary file of the same kind: the file
    appears only once :func:`floatenv.rendering.write_video` has counted the frames in it."""
    from floatenv.rendering import write_video

    write_atomically(out, lambda tmp: write_video(frames, tmp, fps))


def _print_video(frames: list, fps: float, path: Path, elapsed: float, what: str) -> None:
    """The success line, only once the file holds the frames (``write_video`` checks)."""
    h, w = frames[0].shape[:2]
    print(f"wrote {len(frames)} frames ({w}×{h}, {fps:g} fps){what} to {path}; rendered "
          f"{len(frames) / max(elapsed, 1e-9):.1f} frames/s ({elapsed:.1f} s with the "
          f"simulation)")


def _render_env(args: argparse.Namespace, seconds: float) -> int:
    """``floatenv render ENV_ID [--policy PATH|BASELINE] [--compare PATH|BASELINE]``: an
    episode of the environment (two controllers side by side with ``--compare``)."""
    import time

    from floatenv.envs.video import render_env

    start = time.perf_counter()
    with _progress_bar(int(np.ceil(seconds * args.fps / args.speed)), "frame",
                       args.quiet) as bar:
        frames, summary = render_env(
            args.model, seconds, args.fps, args.width, args.image_height, policy=args.policy,
            speed=args.speed,
            seed=args.seed or 0, env_kwargs=_env_kwargs(args),
            progress=lambda i, n: bar.update(i - bar.n), compare=args.compare,
            camera_distance=args.camera_distance, azimuth=args.azimuth,
            elevation=args.elevation, panel=args.panel,
            log=lambda m: print(m, file=sys.stderr))
    elapsed = time.perf_counter() - start
    out = Path(args.out)
    _write_video(frames, out, args.fps)
    what = f" of {args.model} ({summary['policy']}"
    what += f" | {summary['compare']})" if summary["compare"] else ")"
    _print_video(frames, args.fps, out, elapsed, what)
    return 0


def _env_kwargs(args: argparse.Namespace) -> dict:
    """Environment keyword arguments from ``--model NAME`` and ``--param KEY=VALUE``."""
    out: dict = {}
    if getattr(args, "env_model", None):
        out["model"] = args.env_model
    params = parse_param_args(getattr(args, "param", None))
    if params:
        out["model_params"] = params
    return out


def progress_bar(total: int, unit: str, quiet: bool = False, desc: str | None = None):
    """A tqdm progress bar with elapsed time and an estimate of the remaining time, on stderr
    (stdout stays clean for ``--json``); ``quiet``: none."""
    from tqdm import tqdm

    return tqdm(total=total, unit=unit, desc=desc, file=sys.stderr, disable=quiet,
                dynamic_ncols=True)


def _progress_bar(total: int, label: str, quiet: bool = False):
    return progress_bar(total, label, quiet)


def cmd_train(args: argparse.Namespace) -> int:
    from floatenv.training import train

    check_output_dir("--out", args.out)
    # stable-baselines3's progress bar (rich: elapsed and remaining time) goes to stderr
    with _stdout_to_stderr(True):
        summary = train(args.env_id, args.timesteps, args.n_envs, args.out, seed=args.seed,
                        config=args.config, resume=args.resume, env_kwargs=_env_kwargs(args),
                        progress_bar=not (args.no_progress or args.quiet),
                        checkpoint_every=args.checkpoint_every,
                        validation_episodes=args.validation_episodes,
                        log=lambda m: print(m, file=sys.stderr), threads=args.threads,
                        workers=args.workers)
    if args.json:
        _emit_json(summary)
        return 0
    print(f"trained {summary['env_id']} for {summary['timesteps']} timesteps in "
          f"{summary['seconds']:.0f} s ({summary['env_steps_per_s']:.0f} env steps/s): "
          f"{summary['policy']} (+ {summary['vecnormalize']})")
    return 0


def _print_evaluation(result: dict) -> None:
    lo, hi = result["cost_ci95"]
    print(f"{result['env_id']} — {result['policy']}: {result['episodes']} episodes, seed "
          f"{result['seed']}")
    print(f"  cost         {result['cost_mean']:.4g}   95 % CI [{lo:.4g}, {hi:.4g}]")
    print(f"  heave RMS    {result['heave_rms_m']:.4g} m")
    print(f"  pitch RMS    {result['pitch_rms_rad']:.4g} rad")
    print(f"  energy       {result['energy_J']:.4g} J")
    print(f"  terminated   {result['terminated_episodes']} episodes")


def cmd_evaluate(args: argparse.Namespace) -> int:
    from floatenv.training import evaluate

    with _stdout_to_stderr(args.json), \
            _progress_bar(args.episodes, "episode", args.quiet) as bar:
        result = evaluate(args.env_id, args.policy, args.episodes, args.seed,
                          env_kwargs=_env_kwargs(args),
                          progress=lambda i, n: bar.update(i - bar.n))
    if args.json:
        _emit_json(result)
    else:
        _print_evaluation(result)
    return 0


def cmd_baseline(args: argparse.Namespace) -> int:
    from floatenv.training import evaluate_baseline

    if args.fixed is not None and not Path(args.fixed).is_file():
        check_output_file("--fixed", args.fixed, (".json",))  # created: checked before
    with _stdout_to_stderr(args.json), \
            _progress_bar(args.episodes, "episode", args.quiet) as bar:
        result = evaluate_baseline(args.env_id, args.kind, args.episodes, args.seed,
                                   env_kwargs=_env_kwargs(args), fixed_path=args.fixed,
                                   progress=lambda i, n: bar.update(i - bar.n),
                                   log=lambda m: print(m, file=sys.stderr))
    if args.json:
        _emit_json(result)
    else:
        _print_evaluation(result)
    return 0


def cmd_bench_env(args: argparse.Namespace) -> int:
    from floatenv.envs.bench import bench_env

    seconds = _in_range("--seconds", _positive("--seconds", args.seconds, "s"), 0.0, 3600.0,
                        "s", low_open=True)
    _int_in("--n-envs", args.n_envs, 1, 64)
    _int_in("--threads", args.threads, 1, 64)
    _int_in("--workers", args.workers, 1, args.n_envs)
    with _stdout_to_stderr(args.json):
        result = bench_env(args.env_id, seconds=seconds, env_kwargs=_env_kwargs(args),
                           num_envs=args.n_envs, threads=args.threads, workers=args.workers)
    if args.json:
        _emit_json(result)
        return 0
    print(f"{result['env_id']} ({result['model']}, control step {result['control_dt_s']:g} s "
          f"= {result['substeps']} physics steps of {result['physics_dt_s']:g} s, "
          f"{result['backend']} backend)")
    if result["num_envs"] > 1 or result["threads"] > 1:
        print(f"  vector env of {result['num_envs']} on {result['threads']} threads "
              f"({result['workers']} process(es)), steps of all sub-environments")
    print(f"  environment  {result['env_steps_per_s']:10.1f} steps/s "
          f"({result['simulated_seconds_per_s']:.0f}x real time)")
    print(f"  Hopper-v5    {result['reference_steps_per_s']:10.1f} steps/s")
    print(f"  ratio        {result['ratio']:10.4f}")
    return 0


def _add_env_args(p: argparse.ArgumentParser) -> None:
    from floatenv.envs import ENV_IDS

    p.add_argument("env_id", metavar="ENV_ID",
                   help="environment id: " + ", ".join(ENV_IDS))
    p.add_argument("--model", dest="env_model", metavar="NAME",
                   help="run the environment on another model with a design for it "
                        "(e.g. spar_heaveplate)")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", default=[],
                   help="model parameter, repeatable")


def cmd_validate(args: argparse.Namespace) -> int:
    try:
        from floatenv.analysis.report import write_report
    except ImportError as exc:
        print(f"{PROG}: error: the validation report is not available ({exc})", file=sys.stderr)
        return EXIT_BAD_INPUT
    out_dir = check_output_dir("--out", args.out)
    with progress_bar(0, "case", args.quiet, "validate") as bar:
        def progress(done: int, total: int, label: str) -> None:
            bar.total = total
            bar.set_postfix_str(label, refresh=False)
            bar.update(done - bar.n)

        path = write_report(out_dir, quick=args.quick, progress=progress)
    if path is None:
        found = sorted(out_dir.glob("*.md"), key=lambda p: p.stat().st_mtime)
        path = found[-1] if found else out_dir
    print(path)
    return 0


def parse_number_list(text: str, option: str, what: str, positive: bool = False,
                      max_count: int = 10_000) -> np.ndarray:
    """``"0.75,1.0,1.25"`` → array; ValueError names ``option`` and the rule (an empty entry,
    as in ``1,,2`` or ``1,2,``, is refused, not dropped).

    ``what`` describes one entry with its unit (e.g. "positive periods in s").
    """
    rule = f"{option} must be a comma-separated list of {what}, got {text!r}"
    entries = text.split(",")
    empty = [i for i, v in enumerate(entries, 1) if not v.strip()]
    if empty:
        raise ValueError(f"{rule}: entry {empty[0]} is empty")
    try:
        values = np.array([float(v) for v in entries])
    except ValueError:
        raise ValueError(rule) from None
    if not np.all(np.isfinite(values)) or (positive and np.any(values <= 0)):
        raise ValueError(rule)
    if values.size > max_count:
        raise ValueError(f"{option} must have at most {max_count} entries, got {values.size}")
    return values


def cmd_mooring(args: argparse.Namespace) -> int:
    from floatenv.analysis.mooring import restoring_curve

    offsets = parse_number_list(args.offsets, "--offsets", "finite offsets in m")
    built = build_model(args)
    for x in offsets:  # statics: the hull may be pushed under, but not into the seabed
        _check_release(built, args.direction, float(x), "--offsets", f"entry {x:g} m",
                       deck=False)
    with _stdout_to_stderr(args.json):
        curve = restoring_curve(built, args.direction, offsets)
    result = {"model": built.name, "params": built.params, **curve}
    if args.json:
        _emit_json(result)
        return 0
    print(f"{built.name} — mooring restoring force along {args.direction} "
          f"({_format_params(built.params)})")
    names = list(curve["fairlead_tension_N"])
    print(f"  {'offset [m]':>11} {'force [N]':>14} " + " ".join(f"{n[:14]:>14}" for n in names))
    for i, x in enumerate(curve["offsets_m"]):
        tensions = " ".join(f"{curve['fairlead_tension_N'][n][i]:14.5g}" for n in names)
        print(f"  {x:11.4g} {curve['restoring_force_N'][i]:14.6g} {tensions}")
    print("  (line columns: fairlead tension [N])")
    return 0


def _omega_range(text: str) -> np.ndarray:
    """``"START:STOP:N"`` → N frequencies [rad/s]; ValueError names ``--omegas``."""
    rule = (f"--omegas must be START:STOP:N in rad/s (0 < START < STOP, 2 ≤ N ≤ 1000), "
            f"got {text!r}")
    try:
        start, stop, count = (v.strip() for v in text.split(":"))
        start, stop, n = float(start), float(stop), int(count)
    except ValueError:
        raise ValueError(rule) from None
    if not (2 <= n <= 1000 and math.isfinite(start) and math.isfinite(stop)
            and 0 < start < stop):
        raise ValueError(rule)
    return np.linspace(start, stop, n)


def cmd_bem(args: argparse.Namespace) -> int:
    try:
        from floatenv.hydrodynamics.bem import bem_database, database_key
    except ImportError as exc:
        print(f"{PROG}: error: the BEM path needs the 'bem' extra "
              f"(pip install 'floatenv[bem]'): {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.cache_dir is not None:
        check_output_dir("--cache-dir", args.cache_dir)
    _positive("--resolution", args.resolution, "m")
    headings_deg = None if args.headings is None else parse_number_list(
        args.headings, "--headings", "finite headings in deg", max_count=72)
    omegas = None if args.omegas is None else _omega_range(args.omegas)
    built = build_model(args)
    # scale of the hull: the cube root of its displaced volume [m]
    from floatenv.simulation import Simulation

    sim = Simulation(built)
    volume = float(sim.hydro.w0[2] / (sim.hydro.settings.rho * sim.hydro.settings.g))
    sim.close()
    size = volume ** (1 / 3)
    shipped = built.potential  # a model that uses potential flow: default to its settings
    preset = dict(built.bem_settings)  # a user model's sidecar may fix them (its bem: block)
    options: dict[str, Any] = {"geoms": None}
    from floatenv.hydrodynamics import shipped as shipped_dbs

    if built.name in (*shipped_dbs.MODELS, *shipped_dbs.PENDING):
        # a bundled model: the hull, mesh options and grid of its shipped database, so that
        # `floatenv bem MODEL` finds (or reproduces) that file
        factory, settings_of = shipped_dbs.source(built.name)
        settings = settings_of()
        options = settings.options()
        if not args.param:
            built = factory()
        preset = {"omegas": settings.omegas, "headings": settings.headings,
                  "resolution": settings.resolution, **preset}
    if omegas is not None:
        pass
    elif "omegas" in preset:
        omegas = np.asarray(preset["omegas"], float)
    elif shipped is not None:
        omegas = np.asarray(shipped["omega"].values, float)
        omegas = omegas[np.isfinite(omegas)]
    else:
        omegas = np.linspace(0.1, 6.0, 40) * np.sqrt(9.81 / size)
    if args.resolution is not None:
        # panels grow as (L / resolution)²: below L/30 the solver's dense matrices take GBs
        resolution = _in_range("--resolution", args.resolution, size / 30, size, "m (L/30 to "
                               f"L, L = displaced volume^(1/3) = {size:.4g} m)")
    elif "resolution" in preset:
        resolution = float(preset["resolution"])
    elif shipped is not None:
        resolution = float(json.loads(shipped.attrs["settings"])["resolution_m"])
    else:
        resolution = size / 8
    if headings_deg is None and "headings" in preset:
        headings = np.asarray(preset["headings"], float)
    elif headings_deg is None and shipped is not None:
        headings = np.asarray(shipped["wave_direction"].values, float)
    else:
        headings = np.radians(headings_deg if headings_deg is not None else [0.0])
    key = database_key(built, omegas, headings, resolution, options["geoms"],
                       **{k: v for k, v in options.items() if k != "geoms"})
    from floatenv.models.registry import bem_cache_dir

    # beside a user model; never into an installed package's tree
    cache_dir = Path(args.cache_dir) if args.cache_dir else bem_cache_dir(built, key)
    ds = bem_database(built, omegas, headings, resolution, cache_dir=cache_dir,
                      force=args.force, progress=not args.quiet, **options)
    result = {"model": built.name, "params": built.params, "key": key,
              "n_panels": int(ds.attrs.get("n_panels", 0)),
              "omega_rad_s": [float(omegas[0]), float(omegas[-1]), len(omegas)],
              "resolution_m": resolution, "solve_seconds": ds.attrs.get("solve_seconds")}
    if args.json:
        _emit_json(result)
    else:
        print(f"{built.name}: BEM database {key[:12]}… ({result['n_panels']} panels, "
              f"{len(omegas)} frequencies {omegas[0]:.3g}–{omegas[-1]:.3g} rad/s, "
              f"panel size {resolution:.3g} m) in {cache_dir}/")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from floatenv.bench import bench_model, default_sea

    seconds = _in_range("--seconds", _positive("--seconds", args.seconds, "s"), 0.0, 3600.0,
                        "s", low_open=True)
    built = build_model(args)
    with _stdout_to_stderr(args.json):
        result = bench_model(built, seconds=seconds, sea=default_sea(built, args.sea),
                             backend=args.backend)
    if args.json:
        _emit_json(result)
        return 0
    sea = result["sea"]
    print(f"{built.name} — physics steps per second (dt = {result['timestep_s']:g} s, "
          f"{result['integrator']}, {result['backend']} backend, median of "
          f"{result['rounds']} rounds)")
    print(f"  params       {_format_params(built.params)}")
    print(f"  sea          {', '.join(f'{k}={v:.4g}' if isinstance(v, float) else f'{k}={v}' for k, v in sea.items())}")  # noqa: E501
    print(f"  bare MuJoCo  {result['steps_per_s_bare']:12.0f} steps/s")
    print(f"  with hydro   {result['steps_per_s_hydro']:12.0f} steps/s   "
          f"({result['realtime_factor_hydro']:.1f}x real time)")
    print(f"  ratio        {result['ratio']:12.3f}   (hydro / bare)")
    return 0


# ---------------------------------------------------------------------------------- parser
def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Simulate moored floating platforms in waves (MuJoCo). All quantities SI; "
                    "angles in degrees where labelled [deg].",
        epilog="Exit codes: 0 ok, 2 bad input, 3 simulation diverged or crossed a physical "
               "limit of the model.")
    parser.add_argument("--model-path", dest="model_path_global", action="append", default=[],
                        metavar="DIR", help=MODEL_PATH_HELP)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("models", help="list the models (bundled and user) and their parameters",
                       description="List bundled models: summary, source, parameters "
                                   "(default, unit, allowed range or choices).")
    _add_json(p)
    p.set_defaults(func=cmd_models)

    p = sub.add_parser("decay", help="free-decay test: period and damping ratio",
                       description="Release the platform from an offset in still water and "
                                   "measure the damped period and damping ratio "
                                   "(logarithmic decrement).")
    _add_model_args(p)
    p.add_argument("--dof", required=True, choices=DOF_NAMES,
                   help="degree of freedom to release")
    p.add_argument("--offset", type=float, metavar="X",
                   help="initial displacement: [m] for surge/sway/heave, [deg] for "
                        "roll/pitch/yaw (default: 2 %% of the depth, max 2 m, or 2.86 deg); "
                        "JSON reports it in m or rad")
    p.add_argument("--duration", type=float, metavar="S",
                   help="simulated time [s] (default: 15 natural periods)")
    _add_json(p)
    p.set_defaults(func=cmd_decay)

    p = sub.add_parser("rao", help="response amplitude operators in regular waves",
                       description="RAOs at the motion point (CG): translations [m/m], "
                                   "rotations [rad/m], phases [rad] relative to the wave "
                                   "elevation at the origin.")
    _add_model_args(p)
    p.add_argument("--periods", required=True, metavar="T1,T2,...",
                   help="comma-separated wave periods [s]")
    p.add_argument("--height", required=True, type=float, metavar="H",
                   help="wave height [m] (crest to trough, > 0)")
    p.add_argument("--heading", type=float, default=0.0, metavar="DEG",
                   help="wave heading [deg], 0 = along +x (default 0)")
    p.add_argument("--method", choices=("time", "frequency"), default="time",
                   help="time: regular-wave simulations (progress bar on stderr); "
                        "frequency: linear solver (fast). Default: time")
    _add_json(p)
    p.set_defaults(func=cmd_rao)

    p = sub.add_parser("simulate", help="simulate a sea state and write a CSV time series",
                       description="Simulate the platform in a sea state and write motions "
                                   "[m, rad], velocities [m/s, rad/s], wave elevation at the "
                                   "origin [m] and mooring tensions [N] to a CSV file.")
    _add_model_args(p)
    _add_sea_args(p, required=True)
    p.add_argument("--duration", required=True, type=float, metavar="S",
                   help="simulated time [s]")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="output CSV file")
    p.add_argument("--sample", type=float, metavar="S",
                   help="output interval [s] (default: every physics step)")
    p.add_argument("--ramp", type=float, metavar="S",
                   help="waves grow from zero over this time [s] (default: 4 wave periods "
                        "or 4 Tp; 0 in still water)")
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("export", help="write the model with its plugin as a standalone MJCF",
                       description="Write the platform as a Simulation has it — the engine "
                                   "plugin floatenv.hydrodynamics with every term's tables, "
                                   "the sea state, the equilibrium pose — as one MJCF file "
                                   "(open it with `floatenv view FILE.xml` or "
                                   "floatenv.native.load_model).")
    _add_model_args(p)
    _add_sea_args(p, required=False)
    p.add_argument("--out", required=True, metavar="FILE.xml", help="output MJCF file")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("view", help="MuJoCo's interactive viewer on a model or model file",
                       description="Open MuJoCo's interactive viewer (needs a display) on a "
                                   "bundled model in a sea state, or on a file written by "
                                   "`floatenv export`, with its hydrodynamics.")
    p.add_argument("model", metavar="MODEL|FILE.xml",
                   help="bundled model name (see `floatenv models`) or model file")
    p.add_argument("--param", action="append", metavar="KEY=VALUE", default=[],
                   help="model parameter (repeatable)")
    _add_sea_args(p, required=False)
    p.set_defaults(func=cmd_view)

    p = sub.add_parser("render", help="headless video of the platform in a sea state",
                       description="Render the platform, its mooring lines along their "
                                   "shapes, its ballast tanks or winches and the translucent "
                                   "moving sea surface with MuJoCo's renderer (EGL without a "
                                   "display) to an MP4 or GIF, with a camera following the "
                                   "platform and a panel of heave, pitch and the actions; an "
                                   "environment id runs a controller (two side by side with "
                                   "--compare).")
    _add_model_args(p)
    _add_sea_args(p, required=False, prefix="wave-")
    p.add_argument("--seconds", type=float, default=10.0, metavar="S",
                   help="simulated time [s] (default 10)")
    p.add_argument("--out", required=True, metavar="FILE.mp4", help="output video (.mp4, .gif)")
    p.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    p.add_argument("--speed", type=float, default=1.0, metavar="X",
                   help="time lapse of an environment's episode: X simulated seconds per "
                        "second of video, in [1, 200] (default 1: real time; e.g. 30 shows a "
                        "30-minute v1 episode in a minute)")
    p.add_argument("--width", type=int, default=640, help="image width [px] (default 640)")
    p.add_argument("--height", dest="image_height", type=int, default=360,
                   help="image height [px] (default 360)")
    p.add_argument("--policy", metavar="PATH|BASELINE",
                   help="with an environment id as MODEL: the controller, a trained policy "
                        "(policy.zip or its directory) or a baseline (passive, best-fixed, "
                        "feedback, oracle-static, oracle-tracking); default: idle actuators; "
                        "--seed S shows held-out evaluation episode S")
    p.add_argument("--compare", metavar="PATH|BASELINE",
                   help="with an environment id as MODEL: a second controller on the same "
                        "episode, side by side (the video is twice --width wide)")
    p.add_argument("--model", dest="env_model", metavar="NAME",
                   help="with an environment id as MODEL: run it on this model instead")
    p.add_argument("--camera-distance", type=float, metavar="M",
                   help="camera distance from the platform [m] (default: fit the platform)")
    p.add_argument("--azimuth", type=float, metavar="DEG",
                   help="camera azimuth [deg] in [-360, 360] (default 120)")
    p.add_argument("--elevation", type=float, metavar="DEG",
                   help="camera elevation [deg] in [-90, 90], negative looks down "
                        "(default -25, steeper if needed to stay above the water)")
    p.add_argument("--panel", action=argparse.BooleanOptionalAction, default=None,
                   help="side panel of heave [m], pitch [deg] and the actions (default: on "
                        "when --width is at least 320 px)")
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("train", help="train PPO or SAC on an environment (stable-baselines3)",
                       description="PPO (default) or SAC (config key algorithm: sac), "
                                   "optionally as a residual on the tuned feedback controller "
                                   "(prior: feedback), on the batched vector env with "
                                   "VecNormalize (saved with the policy), TensorBoard logs, "
                                   "checkpoints and resume; hyperparameters from an "
                                   "rl-zoo-style YAML.")
    _add_env_args(p)
    p.add_argument("--timesteps", type=int, required=True, metavar="N",
                   help="total control steps (all environment copies)")
    p.add_argument("--n-envs", type=int, default=2, metavar="K",
                   help="environment copies, stepped together on MuJoCo's thread pool "
                        "(default 2)")
    p.add_argument("--threads", type=int, default=None, metavar="T",
                   help="threads stepping their physics (default min(n-envs, 2))")
    p.add_argument("--workers", type=int, default=1, metavar="W",
                   help="processes the environment copies are split over, each with its "
                        "share of the threads (default 1; the results do not depend on it)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--seed", type=int, default=0, metavar="S",
                   help="training seed (default 0; < 999999000, below the evaluation seeds)")
    p.add_argument("--config", metavar="FILE.yml",
                   help="rl-zoo-style hyperparameters {ENV_ID: {...}} (default: built in)")
    p.add_argument("--resume", action="store_true",
                   help="continue from the newest checkpoint in DIR/checkpoints")
    p.add_argument("--checkpoint-every", type=int, default=10000, metavar="N",
                   help="checkpoint interval [timesteps] (default 10000)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--validation-episodes", type=int, default=10, metavar="N",
                   help="after training, evaluate every checkpoint on N validation episodes "
                        "beside passive, best-fixed and feedback (validation_curve.png; "
                        "default 10, 0: skip)")
    _add_json(p)
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("evaluate", help="evaluate a trained policy on held-out episodes",
                       description="Run a trained policy (deterministic actions) on episodes "
                                   "with seeds 1e9 + S + k, disjoint from training; mean cost "
                                   "with a 95 %% confidence interval and physical metrics.")
    _add_env_args(p)
    p.add_argument("--policy", required=True, metavar="PATH", help="policy.zip (or its dir)")
    p.add_argument("--episodes", type=int, default=30, metavar="N", help="(default 30)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="(default 0)")
    _add_json(p)
    p.set_defaults(func=cmd_evaluate)

    from floatenv.control.baselines import BASELINES

    p = sub.add_parser("baseline", help="evaluate a baseline controller on held-out episodes",
                       description="passive | best-fixed (scipy-optimised static setting, "
                                   "saved in agents/ENV/best_fixed.json) | feedback | "
                                   "oracle-static (best static setting per episode) | "
                                   "oracle-tracking (that setting reached at the pumps' or "
                                   "winches' rate from the best-fixed start).")
    _add_env_args(p)
    p.add_argument("--kind", required=True, choices=BASELINES, help="baseline")
    p.add_argument("--episodes", type=int, default=30, metavar="N", help="(default 30)")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="(default 0)")
    p.add_argument("--fixed", metavar="FILE.json",
                   help="best-fixed record to use or create (default agents/ENV/best_fixed.json)")
    _add_json(p)
    p.set_defaults(func=cmd_baseline)

    p = sub.add_parser("bench-env", help="environment steps per second vs Hopper-v5",
                       description="Control steps per second of the environment and of "
                                   "Gymnasium's Hopper-v5 in alternating blocks of one run.")
    _add_env_args(p)
    p.add_argument("--seconds", type=float, default=6.0, metavar="S",
                   help="total wall-clock time of the timing [s] (default 6)")
    p.add_argument("--n-envs", type=int, default=1, metavar="N",
                   help="time the vector env of N sub-environments (default 1: one env)")
    p.add_argument("--threads", type=int, default=None, metavar="K",
                   help="mujoco.batch threads of the vector env (default: all cores)")
    p.add_argument("--workers", type=int, default=1, metavar="W",
                   help="processes the vector env's rows are split over (default 1)")
    _add_json(p)
    p.set_defaults(func=cmd_bench_env)

    p = sub.add_parser("validate", help="write the validation report",
                       description="Run the validation cases against the source documents "
                                   "and write a markdown report.")
    p.add_argument("--out", default="reports/validation", metavar="DIR",
                   help="output directory (default: reports/validation)")
    p.add_argument("--quick", action="store_true", help="fewer, shorter cases")
    p.set_defaults(func=cmd_validate)

    from floatenv.bench import BENCH_SEAS

    p = sub.add_parser("mooring", help="static restoring force and line tensions vs offset",
                       description="Displace the platform (no rotation) along surge, sway or "
                                   "heave and report the mooring force on it [N] and each "
                                   "line's fairlead and anchor tension [N]; no hydrodynamics.")
    _add_model_args(p)
    p.add_argument("--direction", required=True, choices=("surge", "sway", "heave"),
                   help="offset direction")
    p.add_argument("--offsets", required=True, metavar="X1,X2,...",
                   help="comma-separated offsets from the equilibrium [m]")
    _add_json(p)
    p.set_defaults(func=cmd_mooring)

    p = sub.add_parser("bem", help="build (or load) the model's BEM database with Capytaine",
                       description="Panel the hull from the MJCF geoms and solve radiation "
                                   "and diffraction with Capytaine; the netCDF database is "
                                   "cached under models/MODEL/bem/ by a hash of geometry and "
                                   "settings (needs the 'bem' extra).")
    _add_model_args(p)
    p.add_argument("--omegas", metavar="START:STOP:N",
                   help="wave frequencies [rad/s] (default: the model's shipped database's, "
                        "else 40 from 0.1 to 6 × √(g/L), L = displaced volume^(1/3))")
    p.add_argument("--headings", metavar="DEG,...",
                   help="wave headings [deg] (default 0, or the model's shipped database's)")
    p.add_argument("--resolution", type=float, metavar="M",
                   help="target panel size [m] (default L/8)")
    p.add_argument("--force", action="store_true", help="recompute even if cached")
    p.add_argument("--cache-dir", metavar="DIR", help="where databases are kept "
                   "(default: beside a user model; models/MODEL/bem/ in a checkout)")
    _add_json(p)
    p.set_defaults(func=cmd_bem)

    p = sub.add_parser("bench", help="physics steps per second with and without hydrodynamics",
                       description="Step the same compiled model without the hydrodynamic "
                                   "callback (bare MuJoCo) and with it, in alternating "
                                   "blocks; report the medians.")
    _add_model_args(p)
    p.add_argument("--seconds", type=float, default=6.0, metavar="S",
                   help="total wall-clock time of the timing [s] (default 6)")
    p.add_argument("--sea", choices=BENCH_SEAS, default="jonswap",
                   help="sea of the hydro case: JONSWAP Hs = min(0.03 depth, 5 m), "
                        "Tp = 1.2 x heave period, 100 components (default); regular H = Hs, "
                        "T = Tp; or still water")
    _add_json(p)
    p.set_defaults(func=cmd_bench)
    for name, command in sub.choices.items():
        command.add_argument("--model-path", action="append", default=argparse.SUPPRESS,
                             metavar="DIR", help=MODEL_PATH_HELP)
        if name in QUIET_COMMANDS:
            command.add_argument("--quiet", action="store_true",
                                 help="no progress bar (it goes to stderr, with an estimate "
                                      "of the remaining time)")
        if name != "models":
            command.add_argument("--backend", choices=BACKENDS, default=None,
                                 help="force terms: the native plugin or the Python reference "
                                      f"(default {DEFAULT_BACKEND_TEXT})")
    return parser


def _select_backend(args: argparse.Namespace) -> None:
    """Make ``--backend`` every Simulation's default (environment workers inherit it)."""
    backend = getattr(args, "backend", None)
    if backend:
        import floatenv.simulation as simulation

        simulation.DEFAULT_BACKEND = backend
        os.environ["FLOATENV_BACKEND"] = backend


def _select_model_path(args: argparse.Namespace) -> None:
    """Put the ``--model-path`` directories on the user-model search path (and in
    ``$FLOATENV_MODEL_PATH``, for environment worker processes)."""
    dirs = list(args.model_path_global) + list(getattr(args, "model_path", []))
    if dirs:
        from floatenv.models.registry import MODEL_PATH_ENV, add_model_path, model_path

        add_model_path(*dirs)
        os.environ[MODEL_PATH_ENV] = os.pathsep.join(str(d) for d in model_path())


def _check_parsed(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """ValueError for a value argparse let through without a value: Python 3.11 turns
    ``--duration=--`` into an empty list instead of an error."""
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for action in sub.choices[args.command]._actions:
        value = getattr(args, action.dest, None)
        values = (value or []) if isinstance(action, argparse._AppendAction) else [value]
        if action.nargs is None and action.option_strings \
                and any(isinstance(v, list) for v in values):
            raise ValueError(f"argument {action.option_strings[0]}: expected one value, got "
                             f"'--'")


@functools.lru_cache(maxsize=1)
def _parser() -> argparse.ArgumentParser:
    """The parser, built once per process (parse_args leaves it unchanged; in-process callers
    such as the fuzz tests run many commands)."""
    return build_parser()


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: ``sys.argv[1:]``); return the exit code."""
    from floatenv.simulation import LimitExceeded, SimulationDiverged

    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, or argparse's own error (already printed)
        return exc.code if isinstance(exc.code, int) else EXIT_BAD_INPUT
    try:
        _check_parsed(parser, args)
        _select_model_path(args)
        _select_backend(args)
        return int(args.func(args) or 0)
    except ValueError as exc:
        print(f"{PROG}: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except LimitExceeded as exc:
        print(f"{PROG}: error: physical limit '{exc.limit}' crossed: {_one_line(exc)}",
              file=sys.stderr)
        return EXIT_DIVERGED
    except SimulationDiverged as exc:
        print(f"{PROG}: error: simulation diverged: {_one_line(exc)}", file=sys.stderr)
        return EXIT_DIVERGED
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `floatenv models | head`
        with contextlib.suppress(OSError):
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115
        return 0
    except MemoryError:
        print(f"{PROG}: error: not enough memory for this run (shorter durations, fewer "
              f"frames or a coarser resolution need less)", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as exc:  # a file the run reads or writes (disk full, permissions, ...)
        where = f" {exc.filename!r}" if getattr(exc, "filename", None) else ""
        print(f"{PROG}: error:{where} {exc.strerror or _one_line(exc)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as exc:  # a bug: one line, not a traceback (FLOATENV_TRACEBACK=1 shows it)
        if os.environ.get("FLOATENV_TRACEBACK"):
            raise
        print(f"{PROG}: internal error: {type(exc).__name__}: {_one_line(exc)} (please report "
              f"it; FLOATENV_TRACEBACK=1 shows the traceback)", file=sys.stderr)
        return EXIT_INTERNAL


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


if __name__ == "__main__":
    sys.exit(main())
