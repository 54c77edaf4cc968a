"""rotorcraft.simulate against the packaged FMU flying the same cyclic doublet through fmpy
(the same communication step, the FMU's automatic RK4 sub-steps): the same time histories
within the integrator's round-off."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import rotorcraft

KNOT = 1852.0 / 3600.0
DT, DURATION = 0.01, 3.0
OUTPUTS = ["q", "theta", "u", "w", "beta1c", "theta1s", "power"]


def doublet(t):
    """d_theta1s, rad: +1 deg over [0.5, 1), -1 deg over [1, 1.5)."""
    return np.radians(1.0) * ((0.5 <= t) & (t < 1.0)) - np.radians(1.0) * ((1.0 <= t) & (t < 1.5))


def fmu_run(fmu_path, tmp_path, n_v, speed_kt):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path, unzipdir=str(tmp_path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sim")
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    f.setString([vr["aircraft"]], ["bo105"])
    f.setInteger([vr["N_V"]], [n_v])
    f.setReal([vr["V_trim"]], [speed_kt * KNOT])
    f.enterInitializationMode()
    f.exitInitializationMode()
    refs = [vr[n] for n in OUTPUTS]
    steps = round(DURATION / DT)
    y = [f.getReal(refs)]
    for k in range(steps):
        f.setReal([vr["d_theta1s"]], [float(doublet(k * DT))])
        f.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        y.append(f.getReal(refs))
    f.terminate()
    f.freeInstance()
    return np.array(y)


@pytest.mark.parametrize("n_v", [10, 0])
def test_the_doublet_is_the_fmus(fmu_path, tmp_path, n_v):
    t0 = rotorcraft.trim("bo105", speed_kt=60, blades=n_v)
    steps = round(DURATION / DT)
    du = np.zeros((steps, 4))
    du[:, 1] = doublet(np.arange(steps) * DT)
    run = rotorcraft.simulate("bo105", t0, DURATION, DT, inputs=du, outputs=OUTPUTS)
    fmu = fmu_run(fmu_path, tmp_path, n_v, 60)
    assert run.y.shape == fmu.shape == (steps + 1, len(OUTPUTS))
    assert run.y.dtype == np.float64 and run.t.shape == (steps + 1,)
    scale = np.abs(fmu).max(axis=0) + 1e-12
    err = (np.abs(run.y - fmu) / scale).max(axis=0)
    assert (err < 1e-9).all(), dict(zip(OUTPUTS, err))
    # Physics: the positive half tilts the disc back, the nose pitches up first.
    q = np.degrees(run.y[:, 0])
    t = run.t
    assert np.abs(q[t <= 0.5]).max() < 0.05
    first = np.argmax(np.abs(q) > 0.5)
    assert 0.5 <= t[first] < 1.0 and q[first] > 0
    assert np.allclose(run.y[1:, OUTPUTS.index("theta1s")] - run.u[:, 1], 0, atol=1e-15)


def test_a_callable_gives_what_the_array_gives():
    t0 = rotorcraft.trim("bo105", speed_kt=60, blades=4)
    steps = 100
    du = np.zeros((steps, 4))
    du[:, 1] = doublet(np.arange(steps) * DT)
    a = rotorcraft.simulate("bo105", t0, 1.0, DT, inputs=du)
    b = rotorcraft.simulate("bo105", t0, 1.0, DT, inputs=lambda t: [0, doublet(t), 0, 0])
    assert np.array_equal(a.y, b.y) and np.array_equal(a.x, b.x)
    assert a.outputs == rotorcraft.OUTPUTS and a.y.shape == (steps + 1, len(rotorcraft.OUTPUTS))
    assert a.x.shape == (steps + 1, len(t0.state_names)) and a.states == t0.state_names
    assert a.u.shape == (steps, 4)


def test_no_inputs_stays_in_trim():
    t0 = rotorcraft.trim("bo105", speed_kt=80, blades=4)
    run = rotorcraft.simulate("bo105", t0, 2.0, 0.02, outputs=["p", "q", "r", "V_T"])
    assert np.degrees(np.abs(run.y[:, :3])).max() < 0.01
    assert np.allclose(run.y[:, 3], 80 * KNOT, rtol=1e-6)
