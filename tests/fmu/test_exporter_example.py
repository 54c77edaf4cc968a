"""The example FMU of the exporter crate (fmi-export/examples/mass-spring-damper, packed by
`cargo xtask fmu` into target/fmu/MassSpringDamper.fmu): fmpy validates it, and its simulation
is the closed-form response of m x'' + c x' + k x = F."""

import numpy as np
import pytest
import os
import subprocess
import zipfile
from pathlib import Path

from conftest import ROOT
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from test_conformance import FMI2_FUNCTIONS

# Beside the rotorcraft's FMU ($ROTORCRAFT_FMU), where `cargo xtask fmu` packs every FMU.
FMU = Path(os.environ.get("ROTORCRAFT_FMU", ROOT / "target" / "fmu" / "Rotorcraft.fmu")).parent \
    / "MassSpringDamper.fmu"


@pytest.fixture(scope="module")
def fmu():
    assert FMU.is_file(), f"{FMU} is missing: run `cargo xtask fmu`"
    return str(FMU)


def test_fmpy_validation_reports_no_problem(fmu):
    assert validate_fmu(fmu) == []


def test_the_description_is_the_examples(fmu):
    md = read_model_description(fmu)
    assert md.coSimulation.modelIdentifier == "MassSpringDamper"
    assert [v.name for v in md.modelVariables] == ["m", "k", "c", "x0", "v0", "F", "x", "v"]


def test_its_binary_exports_exactly_the_fmi2_functions(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        so = tmp_path / "MassSpringDamper.so"
        so.write_bytes(z.read("binaries/linux64/MassSpringDamper.so"))
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)],
                         capture_output=True, text=True, check=True).stdout
    assert {line.split()[-1] for line in out.splitlines() if line.strip()} == FMI2_FUNCTIONS


def test_the_free_response_is_the_damped_oscillation(fmu):
    m, k, c, x0 = 2.0, 50.0, 1.0, 0.05
    r = simulate_fmu(fmu, stop_time=5.0, output_interval=0.01,
                     start_values={"m": m, "k": k, "c": c, "x0": x0}, output=["x", "v"])
    t = r["time"]
    wn = np.sqrt(k / m)
    zeta = c / (2 * m * wn)
    wd = wn * np.sqrt(1 - zeta**2)
    e = np.exp(-zeta * wn * t)
    x = x0 * e * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t))
    v = -x0 * e * wn**2 / wd * np.sin(wd * t)
    assert np.max(np.abs(r["x"] - x)) < 1e-9
    assert np.max(np.abs(r["v"] - v)) < 1e-8
    # The period is 2 pi / omega_d: the zero crossings of x are half a period apart.
    crossings = t[1:][np.diff(np.sign(r["x"])) != 0]
    assert np.allclose(np.diff(crossings), np.pi / wd, atol=0.011)


def test_a_constant_force_gives_the_static_deflection(fmu):
    k = 20.0
    inputs = np.array([(0.0, 3.0), (30.0, 3.0)], dtype=[("time", float), ("F", float)])
    r = simulate_fmu(fmu, stop_time=30.0, output_interval=0.1,
                     start_values={"k": k, "c": 10.0, "x0": 0.0}, input=inputs, output=["x"])
    assert abs(r["x"][-1] - 3.0 / k) < 1e-9
    assert np.all(r["x"] >= 0.0), "the force pushes along +x"
