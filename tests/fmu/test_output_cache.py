"""The outputs are computed at the end of each fmi2DoStep and read from that cache: a read right
after a step gives the outputs of the new state; setting an input to a new value recomputes
them (a direct feed-through output moves by exactly the increment), setting it back gives the
step's outputs bit for bit, and setting the same value again keeps them."""

import numpy as np
from conftest import initialize


def test_reads_after_a_step_follow_the_state_and_the_inputs(slave, vr):
    s = slave()
    initialize(s, vr, N_V=10)
    f = s.fmu
    names = ["q", "theta", "u", "theta1s", "power", "a_z"]
    refs = [vr[n] for n in names]
    f.setReal([vr["d_theta1s"]], [np.radians(1.0)])
    before = f.getReal(refs)
    for k in range(20):
        f.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
    after = np.array(f.getReal(refs))
    # The state moved: the nose pitches up under aft cyclic.
    assert after[names.index("q")] > before[names.index("q")] + 1e-3
    f.setReal([vr["d_theta1s"]], [np.radians(1.0)])
    assert np.array_equal(f.getReal(refs), after), "the same value keeps the outputs"
    f.setReal([vr["d_theta1s"]], [np.radians(2.0)])
    moved = np.array(f.getReal(refs))
    step = moved[names.index("theta1s")] - after[names.index("theta1s")]
    assert abs(step - np.radians(1.0)) < 1e-15
    assert moved[names.index("q")] == after[names.index("q")], "q is a state: no feed-through"
    assert moved[names.index("power")] != after[names.index("power")]
    f.setReal([vr["d_theta1s"]], [np.radians(1.0)])
    assert np.array_equal(f.getReal(refs), after), "back to the step's outputs, bit for bit"
