"""Misuse: each is answered with an error status and a log message naming the problem, and
the Python process goes on."""

import math

import pytest
from conftest import initialize
from fmpy.fmi1 import FMICallException

ERROR = 3


def last_error(s):
    errors = [m for m in s.messages if m[0] >= ERROR]
    assert errors, s.messages
    assert errors[-1][1] == "logStatusError"
    return errors[-1][2]


def test_do_step_before_initialization(slave):
    s = slave()
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert e.value.status == ERROR
    assert "fmi2DoStep: Illegal call sequence" in last_error(s)


def test_a_fixed_parameter_after_initialization(slave, vr):
    s = slave()
    initialize(s, vr)
    with pytest.raises(FMICallException):
        s.fmu.setReal([vr["V_trim"]], [40.0])
    assert "`V_trim` is a fixed parameter" in last_error(s)
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)  # still usable


def test_a_wrong_guid(slave):
    s = slave(guid="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.instantiate()
    message = last_error(s)
    assert "fmuGUID \"{00000000-0000-0000-0000-000000000000}\" does not match" in message


def test_a_nan_input(slave, vr):
    s = slave()
    initialize(s, vr)
    with pytest.raises(FMICallException):
        s.fmu.setReal([vr["d_theta1s"]], [math.nan])
    assert "input `d_theta1s` must be finite" in last_error(s)


def test_n_v_2_for_the_five_bladed_aw09(slave, vr):
    s = slave()
    s.fmu.setString([vr["aircraft"]], ["aw09"])
    s.fmu.setInteger([vr["N_V"]], [2])
    with pytest.raises(FMICallException):
        s.fmu.enterInitializationMode()
    message = last_error(s)
    assert "N_V = 2 is invalid for a 5-bladed rotor" in message, message
    # and between steps
    t = slave()
    initialize(t, vr, aircraft="aw09", N_V=5)
    with pytest.raises(FMICallException):
        t.fmu.setInteger([vr["N_V"]], [2])
    assert "N_V = 2" in last_error(t)


def test_an_unknown_aircraft(slave, vr):
    s = slave()
    s.fmu.setString([vr["aircraft"]], ["no_such_helicopter"])
    with pytest.raises(FMICallException):
        s.fmu.enterInitializationMode()
    message = last_error(s)
    assert "no_such_helicopter" in message and "unknown aircraft" in message, message
