"""Every declared variable reads without an error, as importers that sample all of them do
(fmusim, fmi-sim, OMSimulator): after initialization and after a step, in FMI 2.0 and 3.0
Co-Simulation, for every built-in aircraft and several N_V (the default FMU declares the
states of the bo105 with N_V = 10; another configuration reads its own state of the same
name or 0, with one warning)."""

import math

import pytest
from conftest import in_initialization
from fmpy import extract, read_model_description

CONFIGURATIONS = [(a, n) for a in ("bo105", "aw09", "xv15") for n in (0, 10, 12)]

#: The getter of each FMI type, by fmpy's type name.
GETTERS = {
    "Real": "getReal",
    "Integer": "getInteger",
    "Enumeration": "getInteger",
    "Boolean": "getBoolean",
    "String": "getString",
    "Float64": "getFloat64",
    "Int32": "getInt32",
}


@pytest.fixture(scope="module", params=["fmi2", "fmi3"])
def unpacked(request, fmu_path, fmu3_path, tmp_path_factory):
    """(FMI version, model description, unzipped directory)."""
    path = fmu_path if request.param == "fmi2" else fmu3_path
    md = read_model_description(path)
    return request.param, md, extract(path, unzipdir=str(tmp_path_factory.mktemp("every")))


def read_every_variable(f, md):
    """Every variable's value, by name (an FMI error raises)."""
    values = {}
    by_type = {}
    for v in md.modelVariables:
        by_type.setdefault(v.type, []).append(v)
    for kind, variables in by_type.items():
        got = getattr(f, GETTERS[kind])([v.valueReference for v in variables])
        values.update({v.name: x for v, x in zip(variables, got)})
    return values


@pytest.mark.parametrize("aircraft,n_v", CONFIGURATIONS)
def test_every_declared_variable_reads_in_every_configuration(unpacked, aircraft, n_v):
    _, md, unzipped = unpacked
    f = in_initialization(md, unzipped, aircraft, n_v, name="every")
    try:
        during = read_every_variable(f, md)
        f.exitInitializationMode()
        after_init = read_every_variable(f, md)
        f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
        after_step = read_every_variable(f, md)
    finally:
        f.terminate()
        f.freeInstance()
    for values in (during, after_init, after_step):
        assert len(values) == len(md.modelVariables)
        assert values["aircraft"] in (aircraft, aircraft.encode())
        bad = [k for k, x in values.items() if isinstance(x, float) and not math.isfinite(x)]
        assert not bad, f"not finite: {bad}"
    assert after_init["u"] == after_init["state.u"], "the body states are the model's"
