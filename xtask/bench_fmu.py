"""The FMU side of `cargo xtask bench-fmu`: the co-simulation through fmpy.

python bench_fmu.py FMU AIRCRAFT DURATION COMM_STEP INTERNAL_STEP N_V...

Per N_V: instantiate, set the parameters, initialize (the trim at 60 kt, 1000 ft; timed), then
DURATION s of fmi2DoStep at COMM_STEP, each followed by fmi2GetReal of every output (timed),
as fmpy's simulate_fmu records them. Then, for the cost of the interface alone, the same number
of fmi2GetReal calls of every output with no step in between (the outputs are computed once,
so this is ctypes, fmpy and the FFI layer). Prints one line per N_V:
`fmpy N_V INIT_S LOOP_S STEPS GET_S`.
"""

import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def main(argv):
    fmu, aircraft, duration, h, dt, *n_vs = argv
    duration, h, dt = float(duration), float(h), float(dt)
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables
               if v.causality == "output" and v.type == "Real"]
    unzipped = extract(fmu)
    steps = round(duration / h)
    for n_v in n_vs:
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
        clock = time.perf_counter()
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=duration)
        slave.setString([vr["aircraft"]], [aircraft])
        slave.setInteger([vr["N_V"]], [int(n_v)])
        slave.setReal([vr["V_trim"], vr["h_trim"], vr["step_size_internal"]],
                      [60 * 1852 / 3600, 1000 * 0.3048, dt])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        init_s = time.perf_counter() - clock
        t = 0.0
        clock = time.perf_counter()
        for k in range(steps):
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t = (k + 1) * h
            slave.getReal(outputs)
        loop_s = time.perf_counter() - clock
        clock = time.perf_counter()
        for _ in range(steps):
            slave.getReal(outputs)
        get_s = time.perf_counter() - clock
        slave.terminate()
        slave.freeInstance()
        print(f"fmpy {n_v} {init_s:.6f} {loop_s:.6f} {steps} {get_s:.6f}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
