"""The closed loop (issue 15): Rotorcraft.fmu + Autopilot.fmu + Turbulence.fmu, wired by
xtask/cosim/loop_definition.py, run by the fmpy master and by libcosim from the system files (the Dask campaign:
test_campaign_faults.py). The bounds and their reasons are in xtask/cosim/bounds.py."""

import os
import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "xtask" / "cosim"))
import bounds  # noqa: E402
import fmpy_master  # noqa: E402
import libcosim_runner  # noqa: E402
import loop_definition as loop  # noqa: E402
import metrics  # noqa: E402
import system_files  # noqa: E402

FMU_DIR = Path(os.environ.get("ROTORCRAFT_FMU", ROOT / "target" / "fmu" / "Rotorcraft.fmu")).parent
BLADES = 5  # the AW09's


@pytest.fixture(scope="module")
def fmus():
    paths = {name: FMU_DIR / file for name, file in loop.FMU_FILES.items()}
    missing = [str(p) for p in paths.values() if not p.is_file()]
    assert not missing, f"missing {missing}: run `cargo xtask fmu`"
    return {k: str(v) for k, v in paths.items()}


@pytest.fixture(scope="module")
def master(fmus):
    lp = fmpy_master.Loop(fmus)
    yield lp
    lp.close()


_runs = {}


@pytest.fixture(scope="module")
def run(master):
    """The 60 s run of a case, cached for the module."""

    def get(case):
        if case not in _runs:
            _runs[case] = master.run(case)
        return _runs[case]

    return get


CONDITIONS = [(0.0, 0), (0.0, BLADES), (60.0, 0), (60.0, BLADES)]
IDS = ["hover-real", "hover-NV5", "60kt-real", "60kt-NV5"]


def test_the_rotor_data_are_the_aircraft_file(master):
    blades, omega = master.rotor("aw09")
    assert (blades, omega) == (BLADES, 39.0)
    assert metrics.nrev_hz(blades, omega) == pytest.approx(31.04, abs=0.01)
    # The communication step resolves the N/rev: more than 6 samples a period.
    assert 1.0 / (loop.COMM_STEP * metrics.nrev_hz(blades, omega)) > 6.0


@pytest.mark.parametrize("speed, n_v", CONDITIONS, ids=IDS)
def test_the_closed_loop_holds_attitude_in_moderate_turbulence(run, speed, n_v):
    r = run(loop.Case(speed_kt=speed, n_v=n_v))
    assert r.trim_converged and r.failed_at is None, r.error
    assert r.time[-1] == pytest.approx(60.0)
    s = metrics.summary(r, BLADES, 39.0)
    # The turbulence reached the aircraft: the winds are of the moderate intensity's order.
    wind = np.sqrt(np.mean(np.square(r["turbulence.wind_D"])))
    assert 0.3 * 0.1 * loop.W20_MODERATE < wind < 3.0 * 0.1 * loop.W20_MODERATE
    assert s["rms_phi_deg"] < bounds.ATTITUDE_RMS_DEG, s
    assert s["rms_theta_deg"] < bounds.ATTITUDE_RMS_DEG, s


@pytest.mark.parametrize("speed, n_v", CONDITIONS, ids=IDS)
def test_without_the_autopilot_the_same_run_drifts_away(run, speed, n_v):
    r = run(loop.Case(speed_kt=speed, n_v=n_v, autopilot=False))
    closed = run(loop.Case(speed_kt=speed, n_v=n_v))
    # Same turbulence sequence (same seed), controls held at the trim.
    assert np.all(r["rotorcraft.in.d_theta1s"] == 0.0)
    e = metrics.errors(r)
    worst = max(np.max(np.abs(e["phi"])), np.max(np.abs(e["theta"])))
    assert r.failed_at is not None or worst > bounds.OPEN_LOOP_DEG, (r.failed_at, worst)
    assert np.max(np.abs(closed["autopilot.d_theta1s"])) > 0.0


def test_real_blades_feed_n_per_rev_into_the_actuators_40_db_above_virtual_blades(run):
    # 60 kt, no turbulence, a side gust from t = 0: both modes fly the same low-frequency
    # response; the real blades' N/rev hub loads reach the sensed rates and the autopilot's
    # outputs, the virtual blades' (N_V = N) do not. (In turbulence the band also holds the
    # Dryden forms' own content, see report.md.)
    gust = dict(speed_kt=60.0, w20=0.0, mean_wind_E=loop.SIDE_GUST)
    real = metrics.summary(run(loop.Case(n_v=0, **gust)), BLADES, 39.0)
    virtual = metrics.summary(run(loop.Case(n_v=BLADES, **gust)), BLADES, 39.0)
    assert real["max_phi_deg"] > 0.2 and virtual["max_phi_deg"] > 0.2, "the gust moves both"
    assert real["nrev_controls_db"] > -150.0, "the real blades' N/rev is above round-off"
    assert real["nrev_controls_db"] - virtual["nrev_controls_db"] >= bounds.NREV_SEPARATION_DB
    for name in ["d_theta1s", "d_theta1c"]:
        assert real[f"nrev_{name}_db"] - virtual[f"nrev_{name}_db"] >= bounds.NREV_SEPARATION_DB


def test_the_altitude_hold_adds_no_line_to_the_controls_in_hover(run):
    # The altitude hold damps with the rotorcraft's climb rate h_dot. V_T sin(gamma), which
    # it used before, is noise in hover (gamma of a ground speed near 0 swings +/-90 deg) and
    # put a 6 Hz line on every control: in the band 6.2 +- 0.5 Hz d_theta0 -7 dB, the cyclics
    # -40 and -51 dB, d_theta0tr -31 dB, where the run without the hold has -75, -75, -62 dB.
    on = run(loop.Case(speed_kt=0.0, n_v=BLADES))
    off = run(loop.Case(speed_kt=0.0, n_v=BLADES, altitude_hold=False))
    assert (loop.ROTORCRAFT, "h_dot", loop.AUTOPILOT, "h_dot") in loop.connections()
    s_on, s_off = (metrics.summary(r, BLADES, 39.0) for r in (on, off))
    assert s_on["onerev_d_theta0_db"] < -50.0, s_on["onerev_d_theta0_db"]
    for name in loop.CONTROLS[1:]:
        assert s_on[f"onerev_{name}_db"] - s_off[f"onerev_{name}_db"] < 3.0, name
    # h_dot is the climb rate of the altitude record, V_T sin(gamma) in hover is not.
    assert s_on["rms_hdot_estimate_error_m_s"] < 0.05 * s_on["rms_hdot_m_s"], s_on
    assert s_on["rms_v_sin_gamma_error_m_s"] > s_on["rms_hdot_m_s"], s_on


def test_the_master_delivers_what_the_autopilot_commands(run):
    r = run(loop.Case(speed_kt=60.0, n_v=0))
    for name in loop.CONTROLS:
        assert np.array_equal(r[f"autopilot.{name}"], r[f"rotorcraft.in.{name}"]), name
    for name in loop.WIND:
        assert np.array_equal(r[f"turbulence.{name}"], r[f"rotorcraft.in.{name}"]), name


def test_the_ssp_archive_is_ssp_1_0_with_the_loop(fmus, tmp_path):
    from fmpy.ssp.ssd import read_ssd

    case = loop.Case(speed_kt=60.0, n_v=0)
    ssp = system_files.write_ssp(fmus, case, tmp_path / "ClosedLoop.ssp")
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    assert names == {"SystemStructure.ssd", "resources/Rotorcraft.fmu",
                     "resources/Autopilot.fmu", "resources/Turbulence.fmu"}
    read_ssd(str(ssp), validate=True)  # raises on a schema violation (SSP 1.0 XSDs)
    ns = system_files.NS
    wires = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
              c.get("endConnector")) for c in root.iter(f"{{{ns['ssd']}}}Connection")}
    assert wires == set(loop.connections(True))
    params = {}
    for comp in root.iter(f"{{{ns['ssd']}}}Component"):
        for p in comp.iter(f"{{{ns['ssv']}}}Parameter"):
            (value,) = list(p)
            params[(comp.get("name"), p.get("name"))] = (value.tag.split("}")[1], value.get("value"))
    assert params[("rotorcraft", "aircraft_type")] == ("Integer", "2")  # aw09, no String
    assert all(kind != "String" for kind, _ in params.values())
    sets = {s.get("name") for s in root.iter(f"{{{ns['ssv']}}}ParameterSet")}
    assert sets == {system_files.PARAMETER_SET}, "one name: ecos applies one set name per run"
    oms = root.find(f"{{{ns['ssd']}}}System/{{{ns['ssd']}}}Annotations/{{{ns['ssc']}}}Annotation")
    assert oms.get("type") == "org.openmodelica"
    master = oms.find(f".//{{{ns['oms']}}}FixedStepMaster")
    assert float(master.get("stepSize")) == loop.COMM_STEP
    assert params[("rotorcraft", "N_V")] == ("Integer", "0")
    assert float(params[("rotorcraft", "V_trim")][1]) == pytest.approx(60 * loop.KNOT)
    assert params[("turbulence", "seed")] == ("Integer", "1")
    assert float(params[("turbulence", "W20")][1]) == pytest.approx(30 * loop.KNOT)
    step = root.find(f".//{{{ns['osp']}}}FixedStepAlgorithm").get("baseStepSize")
    assert float(step) == loop.COMM_STEP


def test_a_wire_to_a_missing_variable_is_an_error_naming_it(fmus, monkeypatch):
    wires = loop.connections(True) + [(loop.ROTORCRAFT, "no_such_output", loop.AUTOPILOT, "p")]
    monkeypatch.setattr(loop, "connections", lambda autopilot=True: wires)
    with pytest.raises(ValueError, match="no output `no_such_output`"):
        system_files.ssd_tree(fmus, loop.Case())


@pytest.mark.parametrize("kind", ["ssp", "osp"])
def test_libcosim_runs_the_system_file_and_the_values_arrive(fmus, master, tmp_path, kind):
    case = loop.Case(speed_kt=60.0, n_v=BLADES, duration=10.0)
    if kind == "ssp":
        system = system_files.write_ssp(fmus, case, tmp_path / "ClosedLoop.ssp")
    else:
        system = system_files.write_osp(fmus, case, tmp_path)
    record = {loop.AUTOPILOT: loop.CONTROLS, loop.TURBULENCE: loop.WIND,
              loop.ROTORCRAFT: loop.CONTROLS + loop.WIND + ["phi", "theta", "V_T"]}
    t, d = libcosim_runner.run(system, 10.0, case.step, record)
    assert len(t) == 2000 and t[-1] == pytest.approx(10.0)
    # What the rotorcraft holds as its inputs over each step (read back from it) is, bit for
    # bit, what the autopilot and the turbulence put out at the end of the step before
    # (libcosim's fixed-step algorithm: outputs read after a step, set before the next).
    for name in loop.CONTROLS:
        assert np.array_equal(d[f"autopilot.{name}"][:-1], d[f"rotorcraft.{name}"][1:]), name
        assert np.max(np.abs(d[f"autopilot.{name}"])) > 0.0, name
    for name in loop.WIND:
        assert np.array_equal(d[f"turbulence.{name}"][:-1], d[f"rotorcraft.{name}"][1:]), name
    # The same algorithm as the fmpy master (initialization passes, Jacobi steps): the same
    # trajectory within 1e-6 (rad, m/s). Not bit for bit: the two first differ by about 1e-10
    # in the autopilot's outputs after a few steps (measured 2e-8 rad in phi after 10 s).
    ref = master.run(case)
    for name in ["phi", "theta", "V_T"]:
        assert np.max(np.abs(d[f"rotorcraft.{name}"] - ref[f"rotorcraft.{name}"][1:])) < 1e-6
    for name in loop.CONTROLS:
        assert np.max(np.abs(d[f"autopilot.{name}"] - ref[f"autopilot.{name}"][1:])) < 1e-6
    # The loop is closed in libcosim too: the AW09 stays at its 60 kt trim.
    assert np.all(np.abs(np.degrees(d["rotorcraft.theta"] - d["rotorcraft.theta"][0])) < 10.0)
    assert np.all(np.abs(d["rotorcraft.V_T"] - 60 * loop.KNOT) < 5.0)
