"""Fixtures of the package suite: the release CLI ($ROTORCRAFT_CLI) whose JSON and database the
package must reproduce, and the packaged FMU ($ROTORCRAFT_FMU) whose doublet simulate must
reproduce. `cargo xtask test` builds both, installs the wheel and runs this suite."""

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FOOT = 0.3048


@pytest.fixture(scope="session")
def cli_path():
    path = Path(os.environ.get("ROTORCRAFT_CLI", ROOT / "target" / "release" / "rotorcraft"))
    assert path.is_file(), f"{path} is missing: cargo build --release --bin rotorcraft"
    return str(path)


@pytest.fixture(scope="session")
def fmu_path():
    path = Path(os.environ.get("ROTORCRAFT_FMU", ROOT / "target" / "fmu" / "Rotorcraft.fmu"))
    assert path.is_file(), f"{path} is missing: run `cargo xtask fmu` first"
    return str(path)


@pytest.fixture(scope="session")
def cli(cli_path):
    """Run the CLI: (exit code, stdout, stderr)."""

    def run(*args):
        p = subprocess.run([cli_path, *map(str, args)], capture_output=True, text=True,
                           timeout=600)
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    def run(*args):
        code, out, err = cli(*args, "--json")
        assert code == 0, err
        return json.loads(out)

    return run


@pytest.fixture(scope="session")
def cli_error(cli):
    """The CLI's one-line error for these arguments (without the `rotorcraft: error: `)."""

    def run(*args):
        code, _, err = cli(*args)
        assert code == 1, (code, err)
        line = err.strip()
        prefix = "rotorcraft: error: "
        assert line.startswith(prefix) and "\n" not in line, line
        return line[len(prefix):]

    return run


def assert_same(a, b, path="", rel=1e-12, skip=("wall_time_s",)):
    """Equal to round-off: numbers to `rel` (relative, of the larger magnitude, and 1e-15
    absolute), the rest exactly, recursively; keys in `skip` (timings) not compared."""
    if isinstance(a, dict):
        assert isinstance(b, dict), path
        assert set(a) == set(b), (path, set(a) ^ set(b))
        for k in a:
            if k not in skip:
                assert_same(a[k], b[k], f"{path}.{k}", rel, skip)
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]", rel, skip)
    elif isinstance(a, float) or isinstance(b, float):
        if a is None or b is None:
            assert a is b, (path, a, b)
        elif math.isnan(a) or math.isnan(b):
            assert math.isnan(a) and math.isnan(b), (path, a, b)
        else:
            assert abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-15, (path, a, b)
    else:
        assert a == b, (path, a, b)


def assert_arrays_same(a, b, name, rel=1e-12):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (name, a.shape, b.shape)
    if a.dtype.kind == "f":
        assert np.allclose(a, b, rtol=rel, atol=1e-15, equal_nan=True), name
    else:
        assert (a == b).all(), name
