"""The FMI 3.0 FMU (Rotorcraft3.fmu, path in $ROTORCRAFT_FMU3): conformance, the same flight as
the FMI 2.0 FMU, its calling-sequence misuse, and the directional derivatives of both FMUs
against central differences of their own outputs and against the CLI's `linearize`."""

import json
import os
import subprocess
import zipfile
from ctypes import POINTER, byref, c_bool, c_double, c_int, c_void_p
from xml.etree import ElementTree
from pathlib import Path

import numpy as np
import pytest
from conftest import KNOT, ROOT, in_initialization
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu
from fmutool_check import assert_fmutool_clean

ERROR = 3
DISCARD = 2

# fmi3Functions.h (FMI 3.0.2): every function of the standard; this binary exports all of them.
FMI3_FUNCTIONS = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode",
    "fmi3Terminate", "fmi3Reset",
    *(f"fmi3{op}{t}" for op in ("Get", "Set") for t in (
        "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
        "UInt64", "Boolean", "String", "Binary", "Clock")),
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies", "fmi3GetFMUState",
    "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal", "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep",
    "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators", "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates", "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition",
    "fmi3GetDoStepDiscardedStatus",
}
INPUTS = ["d_theta0", "d_theta1s", "d_theta1c", "d_theta0tr"]
WIND = ["wind_N", "wind_E", "wind_D"]


@pytest.fixture(scope="session")
def md3(fmu3_path):
    return read_model_description(fmu3_path)


@pytest.fixture(scope="session")
def unzipped3(fmu3_path, tmp_path_factory):
    return extract(fmu3_path, unzipdir=str(tmp_path_factory.mktemp("fmu3")))


class Slave3:
    """An FMU3Slave whose log messages are kept in `messages` as (status, category, text)."""

    def __init__(self, md, unzipped, token=None, name="test3"):
        self.messages = []

        def log(env, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.fmu = FMU3Slave(guid=token or md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(logMessage=log)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}

    def last_error(self):
        errors = [m for m in self.messages if m[0] >= ERROR]
        assert errors, self.messages
        assert errors[-1][1] == "logStatusError"
        return errors[-1][2]

    def initialize(self, **values):
        f = self.fmu
        for name, value in values.items():
            if isinstance(value, str):
                f.setString([self.vr[name]], [value])
            elif isinstance(value, bool):
                f.setBoolean([self.vr[name]], [value])
            elif isinstance(value, int):
                f.setInt32([self.vr[name]], [value])
            else:
                f.setFloat64([self.vr[name]], [float(value)])
        f.enterInitializationMode(startTime=0.0)
        f.exitInitializationMode()


@pytest.fixture
def slave3(md3, unzipped3):
    made = []

    def make(**kwargs):
        s = Slave3(md3, unzipped3, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.fmu.freeInstance()


# --------------------------------------------------------------------------------------------
# Conformance
# --------------------------------------------------------------------------------------------


def test_fmpy_validation_reports_no_problem(fmu3_path):
    assert validate_fmu(fmu3_path) == []


def test_fmutool_check_is_clean(fmu3_path):
    assert_fmutool_clean(fmu3_path, "3.0")


def test_archive_layout_and_interface(fmu3_path, md3, md):
    with zipfile.ZipFile(fmu3_path) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "binaries/x86_64-linux/Rotorcraft3.so",
                "resources/aircraft/bo105.toml", "resources/aircraft/aw09.toml",
                "documentation/index.html"} <= names
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    assert md3.fmiVersion == "3.0"
    cs = root.find("CoSimulation").attrib
    for flag in ["canGetAndSetFMUState", "canSerializeFMUState", "providesDirectionalDerivatives",
                 "providesAdjointDerivatives", "canHandleVariableCommunicationStepSize"]:
        assert cs[flag] == "true", flag
    for flag in ["needsExecutionTool", "hasEventMode", "canBeInstantiatedOnlyOncePerProcess"]:
        assert cs[flag] == "false", flag
    assert md3.guid == md.guid, "one token for both versions' variables"
    # The same variables, value references and starts as the FMI 2.0 description, plus time
    # (the generated states and derivatives included).
    v2 = {v.name: (v.valueReference, v.causality, v.variability, v.start)
          for v in md.modelVariables}
    v3 = {v.name: (v.valueReference, v.causality, v.variability, v.start)
          for v in md3.modelVariables}
    assert v3.pop("time")[:2] == (0, "independent")
    assert v3 == v2
    outputs = {u.variable.name for u in md3.outputs}
    assert outputs == {v.name for v in md3.modelVariables if v.causality == "output"}
    states = {v.name for v in md3.modelVariables if v.name.startswith(("state.", "der(state."))}
    assert states, "the Model Exchange states"
    assert {u.variable.name for u in md3.initialUnknowns} == outputs | states


def test_the_library_exports_exactly_the_fmi3_functions(unzipped3):
    so = Path(unzipped3) / "binaries" / "x86_64-linux" / "Rotorcraft3.so"
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)],
                         capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert symbols == FMI3_FUNCTIONS


# --------------------------------------------------------------------------------------------
# The same flight as FMI 2.0
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("aircraft,n_v", [("bo105", 10), ("aw09", 0)])
def test_a_doublet_through_fmi3_equals_the_fmi2_run(fmu_path, fmu3_path, aircraft, n_v):
    times = [0.0, 0.5, 0.5, 1.0, 1.0, 1.5, 1.5, 3.0]
    values = np.radians([0, 0, 1, 1, -1, -1, 0, 0])
    doublet = np.array(list(zip(times, values)), dtype=[("time", float), ("d_theta1c", float)])
    outputs = ["p", "q", "r", "theta", "phi", "a_z", "beta0", "thrust"]
    runs = [simulate_fmu(path, stop_time=3.0, output_interval=0.01, input=doublet,
                         start_values={"aircraft": aircraft, "N_V": n_v, "V_trim": 60 * KNOT},
                         output=outputs)
            for path in (fmu_path, fmu3_path)]
    r2, r3 = runs
    assert np.array_equal(r2["time"], r3["time"])
    for name in outputs:
        peak = np.abs(r2[name]).max()
        assert np.abs(r3[name] - r2[name]).max() <= 1e-3 * peak, name
    assert np.degrees(np.abs(r2["p"]).max()) > 1.0, "the doublet moves the aircraft"


def test_fmu_states_round_trip_through_serialization(slave3):
    s = slave3()
    s.initialize(N_V=5)
    f, vr = s.fmu, s.vr
    state = f.getFMUState()
    blob = f.serializeFMUState(state)
    f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    q1 = f.getFloat64([vr["q"], vr["time"]])
    f.setFMUState(f.deserializeFMUState(blob))
    assert f.getFloat64([vr["time"]]) == [0.0]
    f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert f.getFloat64([vr["q"], vr["time"]]) == q1
    f.freeFMUState(state)


# --------------------------------------------------------------------------------------------
# Calling-sequence misuse (the FMI 3.0 state table): fmi3Error with a message
# --------------------------------------------------------------------------------------------


def test_do_step_before_initialization(slave3):
    s = slave3()
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert e.value.status == ERROR
    assert "fmi3DoStep: Illegal call sequence: called in state Instantiated" in s.last_error()


def test_initialization_twice_and_exit_without_enter(slave3):
    s = slave3()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    assert "fmi3ExitInitializationMode: Illegal call sequence" in s.last_error()
    s.initialize()
    with pytest.raises(FMICallException):
        s.fmu.enterInitializationMode()
    assert "fmi3EnterInitializationMode: Illegal call sequence" in s.last_error()


def test_event_mode_and_configuration_mode_are_not_offered(slave3):
    s = slave3()
    s.initialize()
    for call, name in [(s.fmu.enterEventMode, "fmi3EnterEventMode"),
                       (s.fmu.enterConfigurationMode, "fmi3EnterConfigurationMode"),
                       (s.fmu.enterStepMode, "fmi3EnterStepMode")]:
        with pytest.raises(FMICallException):
            call()
        assert s.last_error().startswith(f"{name}: not supported"), s.last_error()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)  # still usable


def test_a_wrong_type_and_a_fixed_parameter(slave3):
    s = slave3()
    s.initialize()
    with pytest.raises(FMICallException):
        s.fmu.getInt32([s.vr["q"]])
    assert "use fmi3GetFloat64 / fmi3SetFloat64" in s.last_error()
    with pytest.raises(FMICallException):
        s.fmu.getFloat32([s.vr["q"]])
    assert "fmi3GetFloat32: this FMU has no Float32 variables" in s.last_error()
    with pytest.raises(FMICallException):
        s.fmu.setFloat64([s.vr["V_trim"]], [40.0])
    assert "can only be set before fmi3ExitInitializationMode" in s.last_error()
    with pytest.raises(FMICallException):
        s.fmu.setFloat64([s.vr["time"]], [1.0])
    assert "`time` is the independent variable" in s.last_error()


def test_a_wrong_instantiation_token(md3, unzipped3):
    messages = []

    def log(env, status, category, message):
        messages.append(message.decode())

    f = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipped3,
                  modelIdentifier=md3.coSimulation.modelIdentifier, instanceName="bad")
    with pytest.raises(Exception):
        f.instantiate(logMessage=log)
    assert any("instantiationToken" in m and "does not match" in m for m in messages), messages


def test_after_terminate_only_reset_free_and_getters(slave3):
    s = slave3()
    s.initialize()
    s.fmu.terminate()
    with pytest.raises(FMICallException):
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert "called in state Terminated" in s.last_error()
    assert np.isfinite(s.fmu.getFloat64([s.vr["q"]])[0])
    s.fmu.reset()
    s.initialize(N_V=6)
    assert s.fmu.getInt32([s.vr["N_V"]]) == [6]


def test_a_discarded_step_reports_terminate_simulation(slave3):
    s = slave3()
    s.initialize(aircraft="bo105", N_V=8)
    f, vr = s.fmu, s.vr
    # A full collective step far outside the model's envelope: the step is discarded.
    f.setFloat64([vr["d_theta0"]], [0.6])
    t, status = 0.0, None
    for _ in range(400):
        try:
            result = f.doStep(currentCommunicationPoint=t, communicationStepSize=0.05)
        except FMICallException as e:
            status = e.status
            break
        t += 0.05
        assert not result[1], "terminateSimulation only after a discard"
    assert status == DISCARD, "the envelope ends the run"
    status_of = f.dll.fmi3GetDoStepDiscardedStatus  # not wrapped by fmpy
    status_of.argtypes = [c_void_p, POINTER(c_bool), POINTER(c_double)]
    status_of.restype = c_int
    terminate, last = c_bool(False), c_double(-1.0)
    assert status_of(f.component, byref(terminate), byref(last)) == 0
    assert terminate.value and last.value == pytest.approx(t)
    f.terminate()


# --------------------------------------------------------------------------------------------
# Directional derivatives (both FMUs)
# --------------------------------------------------------------------------------------------


def open_fmu(path, aircraft, n_v):
    """An initialized slave of either version at the 60 kt trim: (fmu, vr, md)."""
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f = in_initialization(md, extract(path), aircraft, n_v, name="dd", V_trim=60 * KNOT)
    f.exitInitializationMode()
    if md.fmiVersion == "3.0":
        f.get, f.set = f.getFloat64, f.setFloat64
    else:
        f.get, f.set = f.getReal, f.setReal
    return f, vr, md


def real_outputs(md):
    return [v.name for v in md.modelVariables
            if v.causality == "output" and v.type in ("Real", "Float64")]


def fmu_d_matrix(f, vr, outputs, inputs=INPUTS):
    """D by the FMU's directional derivatives, one unit seed per input."""
    return np.column_stack([
        f.getDirectionalDerivative([vr[o] for o in outputs], [vr[i]], [1.0]) for i in inputs])


@pytest.mark.parametrize("which", ["fmu_path", "fmu3_path"])
def test_derivatives_equal_central_differences_of_the_outputs(which, request):
    f, vr, md = open_fmu(request.getfixturevalue(which), "bo105", 10)
    outputs = real_outputs(md)
    d = fmu_d_matrix(f, vr, outputs)
    h = 1e-4
    for j, i in enumerate(INPUTS):
        f.set([vr[i]], [h])
        yp = np.array(f.get([vr[o] for o in outputs]))
        f.set([vr[i]], [-h])
        ym = np.array(f.get([vr[o] for o in outputs]))
        f.set([vr[i]], [0.0])
        fd = (yp - ym) / (2 * h)
        scale = np.abs(fd).max()
        assert np.abs(d[:, j] - fd).max() <= 1e-5 * scale, i
    # A seed combines the columns linearly.
    seed = [0.5, -1.0, 0.25, 2.0]
    combined = f.getDirectionalDerivative([vr[o] for o in outputs], [vr[i] for i in INPUTS], seed)
    assert np.allclose(combined, d @ seed, rtol=1e-9, atol=1e-9 * np.abs(d).max())
    f.terminate()
    f.freeInstance()


def test_output_dependencies_in_the_model_structure_match_the_derivatives(fmu3_path):
    for aircraft in ["bo105", "aw09"]:
        f, vr, md = open_fmu(fmu3_path, aircraft, 10)
        names = {v.valueReference: v.name for v in md.modelVariables}
        for u in md.outputs:
            if u.variable.type != "Float64":
                continue
            deps = {names[d.valueReference] for d in (u.dependencies or [])}
            row = fmu_d_matrix(f, vr, [u.variable.name], INPUTS + WIND)[0]
            for i, value in zip(INPUTS + WIND, row):
                if i not in deps:
                    assert value == 0.0, (u.variable.name, i, value)
        f.terminate()
        f.freeInstance()


def adjoint_is_transpose(f, vr, outputs):
    d = fmu_d_matrix(f, vr, outputs)
    w = np.linspace(-1.0, 1.0, len(outputs))
    adj = f.getAdjointDerivative([vr[o] for o in outputs], [vr[i] for i in INPUTS], list(w),
                                 nSensitivity=len(INPUTS))
    assert np.allclose(adj, w @ d, rtol=1e-9, atol=1e-9 * np.abs(w @ d).max())


def test_the_adjoint_derivative_is_the_transpose(fmu3_path):
    f, vr, md = open_fmu(fmu3_path, "aw09", 5)
    adjoint_is_transpose(f, vr, real_outputs(md))
    f.freeInstance()


def cli_linearize(aircraft, n_v):
    cli = Path(os.environ.get("ROTORCRAFT_CLI", ROOT / "target" / "release" / "rotorcraft"))
    assert cli.is_file(), f"{cli} is missing: run `cargo build --release --bin rotorcraft`"
    done = subprocess.run([str(cli), "linearize", "--aircraft", aircraft, "--speed", "60",
                           "--blades", str(n_v), "--method", "classical", "--json"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


@pytest.mark.parametrize("aircraft", ["bo105", "aw09"])
@pytest.mark.parametrize("which", ["fmu_path", "fmu3_path"])
def test_derivatives_match_the_cli_linearization_d(aircraft, which, request):
    lin = cli_linearize(aircraft, 10)
    f, vr, md = open_fmu(request.getfixturevalue(which), aircraft, 10)
    outputs = lin["outputs"]
    d_cli = np.array(lin["D"]).reshape(len(outputs), len(lin["inputs"]))
    assert [f"d_{i}" for i in lin["inputs"]] == INPUTS
    d_fmu = fmu_d_matrix(f, vr, outputs)
    scale = np.maximum(np.abs(d_cli), 1e-9 * np.abs(d_cli).max())
    rel = np.abs(d_fmu - d_cli) / scale
    worst = np.unravel_index(np.argmax(rel), rel.shape)
    assert rel.max() <= 1e-6, (outputs[worst[0]], INPUTS[worst[1]], d_fmu[worst], d_cli[worst])
    f.terminate()
    f.freeInstance()
