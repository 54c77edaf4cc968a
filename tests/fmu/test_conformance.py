"""The packaged FMU against the standard and against other importers."""

import subprocess
import zipfile
from pathlib import Path

import numpy as np
from fmpy.validation import validate_fmu
from fmutool_check import assert_fmutool_clean

FMI2_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
    # Model Exchange
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates",
    "fmi2GetDerivatives", "fmi2GetEventIndicators", "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
}


def test_fmpy_validation_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_fmutool_check_is_clean(fmu_path):
    assert_fmutool_clean(fmu_path, "2.0")


def test_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "binaries/linux64/Rotorcraft.so",
                "resources/aircraft/bo105.toml", "resources/aircraft/aw09.toml",
                "resources/aircraft/tables/naca23012_hart2.c81",
                "resources/aircraft/tables/README.md",
                "documentation/index.html"} <= names
        assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())
        html = z.read("documentation/index.html").decode()
    for name in ["N_V", "d_theta1s", "trim_residual", "M_hub_z"]:
        assert f"<code>{name}</code>" in html
    assert "rad/s (display deg/s)" in html


def test_the_library_exports_exactly_the_fmi2_functions(unzipped):
    so = Path(unzipped) / "binaries" / "linux64" / "Rotorcraft.so"
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)],
                         capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in out.splitlines() if line.strip()}
    assert symbols == FMI2_FUNCTIONS


def test_libcosim_runs_it_for_10_s(fmu_path, vr):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(0.01e9))
    index = execution.add_local_slave(
        local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="heli"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    assert execution.simulate_until(target_time=int(10e9))
    status = execution.status()
    assert status.current_time == int(10e9)
    assert status.error_code == 0
    u, q, h = observer.last_real_values(slave_index=index,
                                        variable_references=[vr["u"], vr["q"], vr["h"]])
    assert 25 < u < 35 and np.isfinite(q) and np.isfinite(h)
    assert observer.last_boolean_values(slave_index=index,
                                        variable_references=[vr["trim_converged"]]) == [True]
