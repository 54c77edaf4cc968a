"""FMU states: get, set and serialize reproduce a run exactly, also in a fresh instance and
through fmpy's simulate_fmu(fmu_state=...)."""

import numpy as np
from conftest import initialize
from fmpy import simulate_fmu

OUTPUTS = ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "h", "a_z", "beta0", "power"]


def run(s, vr, t0, t1, h=0.01):
    vrs = [vr[n] for n in OUTPUTS]
    t, rows = t0, []
    for k in range(round((t1 - t0) / h)):
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t = t0 + (k + 1) * h
        rows.append(s.fmu.getReal(vrs))
    return np.array(rows)


def test_save_run_restore_run_again(slave, vr, fmu_path):
    s = slave()
    initialize(s, vr, N_V=0)
    s.fmu.setReal([vr["d_theta0"]], [np.radians(0.5)])
    run(s, vr, 0.0, 5.0)
    state = s.fmu.getFMUstate()
    serialized = s.fmu.serializeFMUstate(state)
    first = run(s, vr, 5.0, 10.0)
    assert np.ptp(first[:, 3]) > 0, "the collective input makes it move"

    s.fmu.setFMUstate(state)
    again = run(s, vr, 5.0, 10.0)
    assert np.array_equal(first, again)
    s.fmu.freeFMUstate(state)

    fresh = slave(name="fresh")
    restored = fresh.fmu.deSerializeFMUstate(serialized)
    fresh.fmu.setFMUstate(restored)
    fresh.fmu.freeFMUstate(restored)
    assert np.array_equal(run(fresh, vr, 5.0, 10.0), first)

    # fmpy instantiates, sets the state before any initialization, and steps on.
    r = simulate_fmu(fmu_path, start_time=5.0, stop_time=10.0, output_interval=0.01,
                     fmu_state=bytes(serialized), output=OUTPUTS)
    assert abs(r["time"][-1] - 10.0) < 1e-9
    # Its step sizes are differences of its time grid: equal to round-off, not bit for bit.
    assert np.allclose([r[n][-1] for n in OUTPUTS], first[-1], rtol=1e-9, atol=1e-12)


def test_a_damaged_state_is_rejected_with_the_reason(slave, vr):
    s = slave()
    initialize(s, vr)
    state = s.fmu.getFMUstate()
    good = bytes(s.fmu.serializeFMUstate(state))
    for damaged, reason in [(good[:-3], "bytes"), (b"X" + good[1:], "magic"),
                            (good[:8] + b"\x63" + good[9:], "version 99")]:
        try:
            s.fmu.deSerializeFMUstate(damaged)
        except Exception:
            pass
        else:
            raise AssertionError(f"accepted a state damaged in its {reason}")
        assert reason in s.messages[-1][2], s.messages[-1]
    s.fmu.freeFMUstate(state)
