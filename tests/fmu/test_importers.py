"""Independent importers against fmpy, installed by the project (`cargo xtask importers`, which
`cargo xtask test` runs first):

- fmi-sim (crates.io, the rust-fmi project's simulator; binary in $ROTORCRAFT_FMI_SIM):
  every FMI 2.0 FMU of `target/fmu` in Co-Simulation compared with fmpy's `simulate_fmu`; the
  rotorcraft in a configuration other than the packed one, chosen by Integers; the rotorcraft in Model Exchange (fmi-sim's only solver is forward Euler)
  compared with fmpy's Euler at the same step. fmi-sim 0.7.0 cannot load the FMI 3.0
  descriptions (`FMI3_REJECTION`): it runs copies whose Float64 variables lack the attributes
  it does not know (`without_units`), the same binaries;
- ecos (ecospy, PyPI): `ClosedLoop.ssp` as `xtask/cosim/system_files.py` writes it, compared
  with the fmpy master (`xtask/cosim/fmpy_master.py`), the same Jacobi scheme.
"""

import csv
import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT

sys.path.insert(0, str(ROOT / "xtask" / "cosim"))
import fmpy_master  # noqa: E402
import loop_definition as loop  # noqa: E402
import system_files  # noqa: E402

FMI_SIM = Path(os.environ.get("ROTORCRAFT_FMI_SIM", ROOT / "target" / "tools" / "bin" / "fmi-sim"))
FMU_DIR = Path(os.environ.get("ROTORCRAFT_FMU", ROOT / "target" / "fmu" / "Rotorcraft.fmu")).parent
FMUS_2 = ["Rotorcraft.fmu", "Autopilot.fmu", "Turbulence.fmu"]
FMUS_3 = ["Rotorcraft3.fmu", "Autopilot3.fmu", "Turbulence3.fmu"]
# fmi-sim 0.7.0 reads FMI 3.0 descriptions with fmi-schema 0.8.0, whose Float64 variable
# element admits neither unit, displayUnit, quantity nor nominal (FMI 3.0 allows them all on
# a variable) and rejects unknown attributes: it cannot load an FMI 3.0 FMU of this project.
FMI3_REJECTION = 'unknown field "unit" in element "FmiFloat64"'


@pytest.fixture(scope="module")
def fmi_sim():
    assert FMI_SIM.is_file(), (
        f"{FMI_SIM} is missing: `cargo xtask importers` installs it (cargo install fmi-sim)")
    return str(FMI_SIM)


def without_units(fmu, directory):
    """A copy of FMI 3.0 `fmu` whose Float64 variables carry no unit, displayUnit, quantity or
    nominal (what fmi-sim 0.7.0 can read; the binary and everything else unchanged)."""
    copy = Path(directory) / Path(fmu).name
    attribute = re.compile(r'(<Float64 [^>]*?)\s(?:unit|displayUnit|quantity|nominal)="[^"]*"')
    with zipfile.ZipFile(fmu) as z, zipfile.ZipFile(copy, "w", zipfile.ZIP_DEFLATED) as out:
        for info in z.infolist():
            data = z.read(info.filename)
            if info.filename == "modelDescription.xml":
                xml, n = data.decode(), 1
                while n:
                    xml, n = attribute.subn(r"\1", xml)
                data = xml.encode()
            out.writestr(info, data)
    return copy


def fmi_sim_args(fmi_sim, fmu, interface, out, stop, step, interval, init=(), extra=()):
    args = [fmi_sim, "--model", str(fmu), "-o", str(out), interface, *extra,
            "-f", repr(stop), "--step", repr(step), "--output-interval", repr(interval)]
    for name, value in init:
        args += ["--init-values", f"{name}={value}"]
    return args


def run_fmi_sim(fmi_sim, fmu, interface, out, stop, step, interval, init=(), extra=()):
    """fmi-sim's result as {column: samples} (String variables as lists of str); a non-zero
    exit fails naming its stderr."""
    strings = {v.name for v in read_model_description(str(fmu)).modelVariables
               if v.type == "String"}
    args = fmi_sim_args(fmi_sim, fmu, interface, out, stop, step, interval, init, extra)
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, f"{' '.join(args)}: exit {p.returncode}\n{p.stderr[-3000:]}"
    with open(out, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    columns = {}
    for i, name in enumerate(h.strip() for h in rows[0]):
        cells = [r[i].strip() for r in rows[1:]]
        columns[name] = cells if name in strings else np.array(
            [float(c == "true") if c in ("true", "false") else float(c) for c in cells])
    return columns


def real_outputs(path):
    md = read_model_description(str(path))
    return [v.name for v in md.modelVariables
            if v.causality == "output" and v.type in ("Real", "Float64")]


def compare(got, want, names, label):
    """The largest difference of the common samples over the outputs `names`; asserts the
    same time grid."""
    assert np.allclose(got["time"], want["time"], rtol=0, atol=1e-12), label
    worst = 0.0
    for name in names:
        a, b = got[name], want[name]
        scale = max(1.0, float(np.max(np.abs(b))))
        worst = max(worst, float(np.max(np.abs(a - b))) / scale)
    return worst


@pytest.mark.parametrize("name", FMUS_2 + FMUS_3)
def test_fmi_sim_runs_every_fmu_in_co_simulation_as_fmpy_does(fmi_sim, name, tmp_path):
    """FMI 3.0: fmi-sim runs the copy `without_units`, fmpy the FMU itself."""
    fmu = FMU_DIR / name
    assert fmu.is_file(), f"{fmu} is missing: run `cargo xtask fmu`"
    stop, h = 0.5, 0.01
    readable = without_units(fmu, tmp_path) if name in FMUS_3 else fmu
    got = run_fmi_sim(fmi_sim, readable, "co-simulation", tmp_path / "out.csv", stop, h, h)
    outputs = real_outputs(fmu)
    want = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=h,
                        output_interval=h, output=outputs)
    n = min(len(got["time"]), len(want))
    got = {k: v[:n] for k, v in got.items()}
    want = {k: want[k][:n] for k in ["time"] + outputs}
    worst = compare(got, want, outputs, name)
    print(f"{name}: fmi-sim CS vs fmpy, {n} samples, largest relative difference {worst:.1e}")
    # Measured: rotorcraft 1e-16, autopilot 0, turbulence 5e-12 (its filters take the step
    # size fmi-sim computes from its time grid).
    assert worst <= 1e-10, (name, worst)


@pytest.mark.parametrize("name", FMUS_3)
def test_fmi_sim_0_7_cannot_load_an_fmi3_fmu_with_units(fmi_sim, name, tmp_path):
    """A limit of the tool, asserted so that a fixed fmi-sim shows here (then run the FMI 3.0
    FMUs themselves above, not their copies `without_units`)."""
    fmu = FMU_DIR / name
    p = subprocess.run(fmi_sim_args(fmi_sim, fmu, "co-simulation", tmp_path / "out.csv",
                                    0.1, 0.01, 0.01), capture_output=True, text=True, timeout=60)
    assert p.returncode != 0 and FMI3_REJECTION in p.stderr, p.stderr[-2000:]


def test_fmi_sim_flies_another_configuration_chosen_by_integers(fmi_sim, tmp_path):
    """The aw09 with real blades (the FMU declares the bo105's N_V = 10 states), chosen by the
    Integer aircraft_type, as fmpy flies it told the String aircraft. (fmi-sim 0.7.0 records
    the outputs only, `--print-all` included: test_every_variable.py reads every variable.)"""
    fmu = FMU_DIR / "Rotorcraft.fmu"
    got = run_fmi_sim(fmi_sim, fmu, "co-simulation", tmp_path / "aw09.csv", 0.05, 0.01, 0.01,
                      init=[("aircraft_type", 2), ("N_V", 0)])
    outputs = real_outputs(fmu)
    assert set(outputs) <= set(got), sorted(set(outputs) - set(got))
    want = simulate_fmu(str(fmu), stop_time=0.05, step_size=0.01, output_interval=0.01,
                        start_values={"aircraft": "aw09", "N_V": 0}, output=outputs)
    n = min(len(got["time"]), len(want))
    worst = compare({k: v[:n] for k, v in got.items()},
                    {k: want[k][:n] for k in ["time"] + outputs}, outputs, "aw09")
    assert worst <= 1e-12, worst


@pytest.mark.parametrize("name", ["Rotorcraft.fmu", "Rotorcraft3.fmu"])
def test_fmi_sim_runs_the_rotorcraft_in_model_exchange_as_fmpy_does(fmi_sim, name, tmp_path):
    """Forward Euler at 1e-3 s over 0.2 s in both (fmi-sim has no other solver); FMI 3.0 as
    in Co-Simulation."""
    fmu = FMU_DIR / name
    stop, h, interval = 0.2, 1e-3, 0.01
    readable = without_units(fmu, tmp_path) if name in FMUS_3 else fmu
    got = run_fmi_sim(fmi_sim, readable, "model-exchange", tmp_path / "me.csv", stop, h, interval)
    names = ["u", "w", "q", "theta", "thrust", "beta0"]
    want = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="Euler", step_size=h,
                        stop_time=stop, output_interval=interval, output=names)
    common = [t for t in np.round(want["time"], 9) if t in set(np.round(got["time"], 9))]
    assert len(common) >= 20, (got["time"][:5], want["time"][:5])
    pick = lambda r, t: np.isin(np.round(r["time"], 9), common)  # noqa: E731
    a = {k: v[pick(got, got["time"])] for k, v in got.items()}
    b = {k: want[k][pick(want, want["time"])] for k in ["time"] + names}
    worst = compare(a, b, names, name)
    print(f"{name}: fmi-sim ME (Euler) vs fmpy Euler, largest relative difference {worst:.1e}")
    assert worst <= 1e-9, (name, worst)


def test_ecos_runs_the_ssp_as_written_as_the_fmpy_master_does(tmp_path):
    from ecospy import EcosSimulation

    fmus = fmpy_master.fmu_paths(FMU_DIR)
    case = loop.Case(speed_kt=60.0, n_v=5, duration=2.0)
    ssp = system_files.write_ssp(fmus, case, tmp_path / system_files.SSP_NAME)
    # States only: ecos sets the inputs of the next step before the values are read here, so
    # an output with direct feedthrough of the wind (V_T, alpha) reads the next step's.
    names = ["phi", "theta", "q", "u", "h"]
    steps = int(round(case.duration / case.step))
    got = {n: [] for n in names}
    with EcosSimulation(ssp_path=str(ssp), step_size=case.step) as sim:  # a str, not a Path
        # ecos applies the ParameterSets of one name: every component's has this one.
        sim.init(parameter_set=system_files.PARAMETER_SET)
        assert sim.get_integer("rotorcraft::aircraft_type") == 2, "the bindings were applied"
        assert sim.get_integer("rotorcraft::N_V") == 5
        for _ in range(steps):
            sim.step()
            for n in names:
                got[n].append(sim.get_real(f"rotorcraft::{n}"))
        sim.terminate()
    master = fmpy_master.Loop(fmus)
    try:
        ref = master.run(case)
    finally:
        master.close()
    worst = max(float(np.max(np.abs(np.array(got[n]) - ref[f"rotorcraft.{n}"][1:])))
                for n in names)
    print(f"ecos vs the fmpy master, {steps} steps: largest difference {worst:.1e} (SI)")
    assert worst <= 1e-12, worst  # measured: 0, bit for bit
