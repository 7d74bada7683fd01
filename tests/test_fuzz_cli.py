"""Property-based fuzz of the command-line interface (hypothesis; issue 17).

At least 1 000 generated argument vectors run ``floatenv.cli.main`` in-process (stdout and
stderr captured, the working directory a scratch one, the global settings a command may change
restored after each).  The properties, for every vector:

- no Python traceback (and no "internal error": a bug reported in one line);
- exit code 0, 2 or 3 only (2: one ``error:`` line naming the problem; 3: the reason);
- with ``--json``, stdout is either one valid JSON object or empty;
- no NaN in any output (stdout, and the files a command wrote).

Arguments are cheap where they run work (small models, durations of a few seconds); the
commands that are expensive however short their arguments (render, train, evaluate, baseline,
bench, bench-env, validate, bem, view) get at least one invalid argument, so that they must
fail fast and cleanly.  Examples hypothesis found are kept as regular tests at the end.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import re
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from floatenv.cli import main

CHEAP_MODELS = ["spar_heaveplate", "swath_usv", "deepcwind_spar", "oc4_semi"]
FAST_MODELS = ["spar_heaveplate", "swath_usv", "deepcwind_spar"]  # the runs, not only builds
FUZZ = settings(deadline=None, derandomize=True, database=None, print_blob=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.filter_too_much])
NAN = re.compile(r"(?<![A-Za-z_])nan(?![A-Za-z_])", re.IGNORECASE)

BAD_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "1e300", "-1e300", "abc", "", "1e-300", "1,2",
               "0x10", "--", "-0"]
BAD_INTS = ["-1", "0", "1.5", "abc", "", "99999999999999999999", "-5", "1e3"]


@contextlib.contextmanager
def isolated(workdir: Path):
    """Run a command in ``workdir`` with the process-wide settings it may change restored:
    the backend default and its environment variable, MUJOCO_GL, the model search path."""
    import floatenv.simulation as simulation
    from floatenv.models import registry

    env = {k: os.environ.get(k) for k in ("FLOATENV_BACKEND", "MUJOCO_GL",
                                          getattr(registry, "MODEL_PATH_ENV", "_"))}
    backend = simulation.DEFAULT_BACKEND
    path = list(getattr(registry, "_MODEL_PATH", []))
    cwd = os.getcwd()
    os.chdir(workdir)
    try:
        yield
    finally:
        os.chdir(cwd)
        simulation.DEFAULT_BACKEND = backend
        for key, value in env.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
        if hasattr(registry, "_MODEL_PATH"):
            registry._MODEL_PATH[:] = path


def run_cli(argv: list[str]) -> tuple[int, str, str, list[Path]]:
    """``main(argv)`` in a scratch directory: (exit code, stdout, stderr, files written)."""
    with tempfile.TemporaryDirectory(prefix="floatenv-fuzz-") as tmp:
        out, err = io.StringIO(), io.StringIO()
        with isolated(Path(tmp)), contextlib.redirect_stdout(out), \
                contextlib.redirect_stderr(err):
            try:
                rc = main(argv)
            except SystemExit as exc:  # main returns codes; a raise would be a bug too
                rc = exc.code if isinstance(exc.code, int) else -1
        files = {p: p.read_text(errors="replace") for p in Path(tmp).rglob("*")
                 if p.is_file() and p.suffix in (".csv", ".json", ".xml", ".md")}
    return rc, out.getvalue(), err.getvalue(), files


def check_properties(argv: list[str], rc: int, out: str, err: str, files: dict) -> None:
    """The fuzz properties of the module docstring."""
    context = f"argv={argv!r}\nrc={rc}\nstdout={out[:2000]!r}\nstderr={err[-2000:]!r}"
    assert "Traceback" not in err and "Traceback" not in out, context
    assert "internal error" not in err, context
    assert rc in (0, 2, 3), context
    if rc == 2:
        assert "error:" in err, context
    if rc == 3:
        assert "physical limit" in err or "diverged" in err, context
    if "--json" in argv and out.strip():
        data = json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in JSON\n{context}"))
        assert isinstance(data, dict), context
    if "--json" in argv and rc != 0:
        assert out.strip() == "", context
    assert not NAN.search(out), context
    for path, text in files.items():
        assert not NAN.search(text), f"NaN in {path.name}\n{context}"


def fuzz(argv: list[str], record: bool = True) -> None:
    rc, out, err, files = run_cli(argv)
    if record:
        event(f"{argv[0] if argv else '-'} exit {rc}")
    check_properties(argv, rc, out, err, files)


# ---------------------------------------------------------------------------- strategies
# Every command is generated twice: with good values only (the run does its work and must
# succeed, or end with a physical limit), and with bad values mixed in (it must fail cleanly).
def number(good: list[str], bad: bool) -> st.SearchStrategy[str]:
    if not bad:
        return st.sampled_from(good)
    return st.one_of(st.sampled_from(good), st.sampled_from(BAD_NUMBERS),
                     st.floats(allow_nan=True, allow_infinity=True).map(repr))


def integer(good: list[str], bad: bool) -> st.SearchStrategy[str]:
    if not bad:
        return st.sampled_from(good)
    return st.one_of(st.sampled_from(good), st.sampled_from(BAD_INTS),
                     st.integers(-2**40, 2**40).map(str))


def number_list(good: list[str], bad: bool) -> st.SearchStrategy[str]:
    lists = st.lists(st.sampled_from(good), min_size=1, max_size=4).map(",".join)
    if not bad:
        return lists
    item = st.one_of(st.sampled_from(good), st.sampled_from(["", " ", "x", "nan", "-1", "0"]))
    return st.one_of(lists, st.lists(item, min_size=0, max_size=4).map(",".join))


def choice(good: list[str], bad_values: list[str], bad: bool) -> st.SearchStrategy[str]:
    return st.sampled_from(good + bad_values if bad else good)


def options(table: dict[str, st.SearchStrategy[list[str]]]) -> st.SearchStrategy[list[str]]:
    """Any subset of ``table``'s options (each an argv fragment), in any order, with an
    occasional repeat."""
    names = sorted(table)
    return st.lists(st.sampled_from(names), max_size=len(names) + 1).flatmap(
        lambda chosen: st.tuples(*(table[n] for n in chosen)) if chosen else st.just(()),
    ).map(lambda parts: [token for part in parts for token in part])


def flag(name: str) -> st.SearchStrategy[list[str]]:
    return st.just([name])


def opt(name: str, values: st.SearchStrategy[str]) -> st.SearchStrategy[list[str]]:
    return values.map(lambda v: [f"{name}={v}"] if v.startswith("-") else [name, v])


def command(name: str, positional: st.SearchStrategy[list[str]], table: dict,
            required: tuple[str, ...], bad: bool):
    """``name``, its positional arguments, its ``required`` options (with bad values, each
    dropped now and then) and any subset of the others."""
    def one(r):
        return st.one_of(table[r], table[r], table[r], st.just([])) if bad else table[r]

    needed = st.tuples(*(one(r) for r in required)) if required else st.just(())
    rest = {k: v for k, v in table.items() if k not in required}
    return st.tuples(positional, needed, options(rest)).map(
        lambda t: [name, *t[0], *(tok for part in t[1] for tok in part), *t[2]])


def model(bad: bool, models: list[str] = CHEAP_MODELS) -> st.SearchStrategy[list[str]]:
    return choice(models, ["nonexistent", "", "models", "../x.xml", "floatenv/x"],
                  bad).map(lambda m: [m])


def params(bad: bool) -> st.SearchStrategy[str]:
    # parameters of spar_heaveplate (others refuse them: exit 2 naming the parameter)
    return choice(["plate_ratio=1.5", "plate_ratio=1.2", "damping=none", "damping=drag",
                   "damping=measured", "hydrostatics=nonlinear"],
                  ["plate_ratio=3", "nonsense=1", "plate_ratio", "=", "free=true"], bad)


def sea_options(bad: bool) -> dict:
    return {
        "--sea": opt("--sea", choice(["still", "regular", "jonswap", "pm", "white"], ["storm"],
                                     bad)),
        "--hs": opt("--hs", number(["0.01", "0.05", "0.1", "1", "5", "17.3"], bad)),
        "--tp": opt("--tp", number(["1", "1.6", "2.5", "10", "16.1"], bad)),
        "--height": opt("--height", number(["0.01", "0.05", "0.08", "0.87", "5"], bad)),
        "--period": opt("--period", number(["1", "1.5", "2", "10"], bad)),
        "--gamma": opt("--gamma", number(["1", "3.3", "7"], bad)),
        "--heading": opt("--heading", number(["0", "30", "-90", "400"], bad)),
        "--seed": opt("--seed", integer(["0", "1", "7", "4294967295"], bad)),
    }


def common(bad: bool) -> dict:
    return {"--param": opt("--param", params(bad)), "--json": flag("--json"),
            "--backend": opt("--backend", choice(["native", "python"], ["cuda"], bad))}


def cheap_commands(bad: bool) -> st.SearchStrategy[list[str]]:
    decay = command("decay", model(bad, FAST_MODELS), {
        **common(bad),
        "--dof": opt("--dof", choice(["surge", "heave", "pitch", "roll", "yaw"], ["spin"], bad)),
        "--offset": opt("--offset", number(["0.01", "-0.02", "2", "40", "-0.3", "0.5"], bad)),
        "--duration": opt("--duration", number(["0.2", "0.5", "1", "2"], bad))},
        ("--dof", "--duration"), bad)
    rao = command("rao", model(bad, FAST_MODELS), {
        **common(bad),
        "--periods": opt("--periods", number_list(["1", "1.5", "2.25", "3", "10"], bad)),
        "--height": opt("--height", number(["0.01", "0.08", "1", "3"], bad)),
        "--heading": opt("--heading", number(["0", "45", "-360"], bad)),
        "--method": opt("--method", choice(["frequency"], ["time", "bogus"], bad))},
        ("--periods", "--height", "--method"), bad)
    simulate = command("simulate", model(bad, FAST_MODELS), {
        **common(bad), **sea_options(bad),
        "--duration": opt("--duration", number(["0.05", "0.2", "0.5", "1"], bad)),
        "--out": opt("--out", choice(["x.csv", "sub/x.csv", "out.txt"],
                                     ["/proc/x.csv", ".", "", "x.csv/y.csv"], bad)),
        "--sample": opt("--sample", number(["0.01", "0.05"], bad)),
        "--ramp": opt("--ramp", number(["0", "0.5", "4"], bad)),
        "--quiet": flag("--quiet")}, ("--sea", "--duration", "--out"), bad)
    mooring = command("mooring", model(bad), {
        **common(bad),
        "--direction": opt("--direction", choice(["surge", "sway", "heave"], ["pitch"], bad)),
        "--offsets": opt("--offsets", number_list(["-5", "-0.1", "0", "0.1", "5", "50"], bad))},
        ("--direction", "--offsets"), bad)
    export = command("export", model(bad), {
        **common(bad), **sea_options(bad),
        "--out": opt("--out", choice(["m.xml", "d/m.xml"], ["m.txt", "/proc/m.xml", ""], bad))},
        ("--out",), bad)
    models = command("models", st.just([]), {"--json": flag("--json")}, (), bad)
    return st.one_of(decay, rao, simulate, simulate, mooring, export, models)


CHEAP = st.one_of(cheap_commands(False), cheap_commands(True))

ENV_ID = st.sampled_from(["floatenv/SparBallast-v0", "floatenv/SemiTension-v0",
                          "floatenv/Nope-v0", "SparBallast"])
#: (option, bad values): one of these is always in an expensive command's vector
EXPENSIVE_BAD = {
    "render": [("--seconds", BAD_NUMBERS), ("--fps", ["nan", "0", "500", "-3"]),
               ("--width", ["0", "-5", "100000"]), ("--out", ["r.txt", "/proc/r.mp4", "."]),
               ("--azimuth", ["720", "nan"]), ("--camera-distance", ["-1", "inf"])],
    "train": [("--timesteps", ["0", "-4"]), ("--n-envs", ["0", "65"]),
              ("--checkpoint-every", ["-5", "0"]), ("--config", ["missing.yml", "."]),
              ("--seed", ["-1", "999999999999"]), ("--validation-episodes", ["-1"]),
              ("--threads", ["0"]), ("--workers", ["0", "3"])],
    "evaluate": [("--episodes", ["0", "-1"]), ("--seed", ["-1"]),
                 ("--policy", ["missing.zip", "."])],
    "baseline": [("--episodes", ["0", "-3"]), ("--seed", ["-1"]),
                 ("--kind", ["magic"]), ("--fixed", ["/proc/f.json"])],
    "bench": [("--seconds", ["0", "nan", "1e9", "-2"])],
    "bench-env": [("--seconds", ["0", "nan", "1e9"]), ("--n-envs", ["0", "1000"]),
                  ("--workers", ["0", "5"])],
    "validate": [("--out", ["/proc/v", "/dev/null", ""])],
    "bem": [("--omegas", ["1:2", "2:1:5", "0:1:3", "1:2:1e9", "a:b:c"]),
            ("--resolution", ["0", "-1", "1e9", "1e-9"]), ("--headings", ["0,,30", ""]),
            ("--cache-dir", ["/proc/b"])],
    # argparse-level only: a valid vector would open MuJoCo's viewer where there is a display
    "view": [("--sea", ["storm"]), ("--backend", ["cuda"]), ("--heading", ["x"])],
}
EXPENSIVE_EXTRA = {
    "render": ["--seconds", "0.1", "--fps", "5", "--width", "32", "--height", "32",
               "--out", "r.mp4", "--quiet"],
    "train": ["--timesteps", "1", "--out", "t", "--validation-episodes", "0", "--quiet"],
    "evaluate": ["--policy", "agents/SparBallast/policy.zip", "--episodes", "1", "--quiet"],
    "baseline": ["--kind", "passive", "--episodes", "1", "--quiet"],
    "bench": ["--seconds", "0.5"], "bench-env": ["--seconds", "0.5"],
    "validate": ["--quick", "--quiet"], "bem": ["--quiet"], "view": [],
}


@st.composite
def expensive(draw) -> list[str]:
    name = draw(st.sampled_from(sorted(EXPENSIVE_BAD)))
    env = name in ("train", "evaluate", "baseline", "bench-env")
    head = [name] if name == "validate" else \
        [name, draw(ENV_ID if env or (name == "render" and draw(st.booleans()))
                    else model(True).map(lambda m: m[0]))]
    argv = head + list(EXPENSIVE_EXTRA[name])
    option, bad = draw(st.sampled_from(EXPENSIVE_BAD[name]))
    value = draw(st.sampled_from(bad))
    argv += [f"{option}={value}"] if value.startswith("-") else [option, value]
    if draw(st.booleans()):
        argv.append("--json")
    return argv


VOCABULARY = ["models", "decay", "rao", "simulate", "render", "train", "mooring", "export",
              "--json", "--param", "--sea", "--hs", "--duration", "--out", "--dof", "-h",
              "--periods", "--height", "spar_heaveplate", "nan", "-1", "1e300", "x.csv", "",
              "--", "=", "heave", "still", "--help", "--version", "\x00", "ü", "--quiet"]


# --------------------------------------------------------------------------------- tests
@settings(FUZZ, max_examples=400)
@given(CHEAP)
def test_fuzz_cheap_commands(argv):
    fuzz(argv)


@settings(FUZZ, max_examples=250)
@given(expensive())
def test_fuzz_expensive_commands_fail_fast(argv):
    fuzz(argv)


@settings(FUZZ, max_examples=350)
@given(st.lists(st.one_of(st.sampled_from(VOCABULARY), st.text(max_size=8)), max_size=8))
def test_fuzz_random_tokens(argv):
    fuzz(argv)


# ------------------------------------------------------------- failing examples, kept
@pytest.mark.parametrize("argv", [
    ["decay", "spar_heaveplate", "--dof", "heave", "--duration", "1e300"],
    # Python 3.11's argparse turns "--x=--" into an empty list (was a TypeError, exit 1)
    ["decay", "spar_heaveplate", "--dof", "surge", "--duration=--"],
    ["decay", "spar_heaveplate", "--dof", "surge", "--param=--"],
    # export into a directory that does not exist yet (was exit 2 from the rename)
    ["export", "spar_heaveplate", "--out", "d/m.xml"],
])
def test_kept_examples(argv):
    fuzz(argv, record=False)


def test_kept_export_into_new_directory_writes_it():
    rc, _, err, files = run_cli(["export", "spar_heaveplate", "--out", "d/m.xml"])
    assert rc == 0, err
    assert [p.name for p in files] == ["m.xml"] and "<mujoco" in next(iter(files.values()))


def test_nan_detector_is_not_fooled_by_words():
    assert not NAN.search("financial nano banana")
    assert NAN.search("cost nan") and NAN.search("NaN,1") and math.isnan(float("nan"))
