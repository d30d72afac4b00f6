"""Shared helpers of the wingrock pytest suite: the repository's fixtures and the CLI binary
whose ``--json`` output the package must reproduce."""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
FIXTURES = REPO / "fixtures"


def small_delta(alphas, extra=""):
    """A small, fast unsteady case of the 80-deg delta on the fixtures' rig (2 x 2 panels, coarse
    steps, a short wake): `alphas` the angles of attack in deg, `extra` TOML appended (keys of
    `[unsteady]` first, then other tables)."""
    listed = ", ".join(str(float(a)) for a in alphas)
    return f"""name = "small delta"
[geometry]
planform = "delta"
sweep_deg = 80.0
root_chord = 1.0
moment_ref_x = 0.6
[lattice]
n_span = 2
n_chord = 2
[mass]
Ixx = 2.7e-4
[flight]
speed = 50.0
density = 0.002377
alpha_deg = [{listed}]
[unsteady]
time_step = 0.25
wake_length = 1.0
{extra}"""


def cli_binary() -> pathlib.Path:
    """The `wingrock` binary: $WINGROCK_BIN (scripts/test-all sets it), else the release build."""
    path = pathlib.Path(os.environ.get("WINGROCK_BIN", REPO / "target" / "release" / "wingrock"))
    if not path.is_file():
        pytest.fail(f"no wingrock binary at {path}: run `cargo build --release -p wingrock-cli` or set WINGROCK_BIN")
    return path


def cli_json(*args, cwd=None):
    """`wingrock ARGS --json`, parsed."""
    out = subprocess.run(
        [str(cli_binary()), *map(str, args), "--json"],
        capture_output=True,
        text=True,
        cwd=cwd,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def same(py, js, at="result"):
    """Assert that a package result equals the CLI's parsed JSON: the same keys in the same
    order, lists as lists, numpy arrays where the JSON has float arrays (null as NaN), and every
    number bit for bit (both sides read the same shortest-repr text, so no tolerance)."""
    if isinstance(js, dict):
        assert isinstance(py, dict), f"{at}: {type(py)} is not a dict"
        assert list(py.keys()) == list(js.keys()), f"{at}: keys {list(py)} != {list(js)}"
        for k in js:
            same(py[k], js[k], f"{at}.{k}")
    elif isinstance(js, list):
        floats = any(isinstance(x, float) for x in js) and all(x is None or isinstance(x, float) for x in js)
        # the documented rule: a JSON array of numbers with a float in it is a float64 array
        assert isinstance(py, np.ndarray) == floats, f"{at}: {type(py).__name__} for {js[:3]}..."
        if floats:
            assert py.dtype == np.float64, f"{at}: dtype {py.dtype}"
            assert py.shape == (len(js),), f"{at}: shape {py.shape} != ({len(js)},)"
            for i, (a, b) in enumerate(zip(py.tolist(), js)):
                if b is None:
                    assert math.isnan(a), f"{at}[{i}]: {a} for null"
                else:
                    assert a == b, f"{at}[{i}]: {a!r} != {b!r}"
        else:
            assert isinstance(py, list), f"{at}: {type(py)} is not a list"
            assert len(py) == len(js), f"{at}: length {len(py)} != {len(js)}"
            for i, (a, b) in enumerate(zip(py, js)):
                same(a, b, f"{at}[{i}]")
    else:
        assert type(py) is type(js), f"{at}: {type(py).__name__} {py!r} != {type(js).__name__} {js!r}"
        assert py == js, f"{at}: {py!r} != {js!r}"
