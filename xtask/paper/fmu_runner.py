"""Drive Rotorcraft.fmu through fmpy's FMI 2.0 co-simulation API, as an importer would.

One `Rotorcraft` object extracts the FMU once; `run` instantiates, sets the parameters, trims
(fmi2ExitInitializationMode), steps with piecewise-constant inputs and returns the outputs.
"""

import shutil
import time
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

KNOT = 1852.0 / 3600.0


@dataclass
class Run:
    """Outputs sampled at every communication point (t = 0 included), SI units."""

    time: np.ndarray
    outputs: dict
    wall_time_s: float
    trim_converged: bool
    trim_residual: float
    steps: int
    parameters: dict = field(default_factory=dict)

    def __getitem__(self, name):
        return self.outputs[name]


class Rotorcraft:
    """The packaged FMU, extracted once."""

    def __init__(self, fmu_path):
        self.path = str(fmu_path)
        self.directory = extract(self.path)
        self.description = read_model_description(self.directory)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.vr = {name: v.valueReference for name, v in self.variables.items()}
        self.output_names = [v.name for v in self.description.modelVariables if v.causality == "output"]

    def close(self):
        shutil.rmtree(self.directory, ignore_errors=True)

    def run(self, aircraft, n_v, speed_kt, duration, comm_step, inputs=None, outputs=None,
            step_internal=0.001, altitude_m=300.0, trim=True):
        """Simulate `duration` s from a trim at `speed_kt` with N_V = `n_v` (0: real blades).

        `inputs(t)` returns a dict of input increments (rad) held over the step that starts at t.
        The wall time covers the stepping loop only (not instantiation and trim).
        """
        outputs = outputs or self.output_names
        fmu = FMU2Slave(guid=self.description.guid, unzipDirectory=self.directory,
                        modelIdentifier=self.description.coSimulation.modelIdentifier,
                        instanceName="study")
        fmu.instantiate()
        try:
            fmu.setupExperiment(startTime=0.0, stopTime=duration)
            parameters = {"N_V": n_v, "V_trim": speed_kt * KNOT, "h_trim": altitude_m,
                          "step_size_internal": step_internal}
            fmu.setString([self.vr["aircraft"]], [aircraft])
            fmu.setBoolean([self.vr["trim"]], [trim])
            fmu.setInteger([self.vr["N_V"]], [n_v])
            fmu.setReal([self.vr["V_trim"], self.vr["h_trim"], self.vr["step_size_internal"]],
                        [speed_kt * KNOT, altitude_m, step_internal])
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            converged = fmu.getBoolean([self.vr["trim_converged"]])[0]
            residual = fmu.getReal([self.vr["trim_residual"]])[0]
            out_vrs = [self.vr[n] for n in outputs]
            steps = int(round(duration / comm_step))
            data = np.empty((steps + 1, len(outputs)))
            data[0] = fmu.getReal(out_vrs)
            input_names = None
            clock = time.perf_counter()
            for k in range(steps):
                t = k * comm_step
                if inputs is not None:
                    values = inputs(t)
                    if input_names is None:
                        input_names = list(values)
                        in_vrs = [self.vr[n] for n in input_names]
                    fmu.setReal(in_vrs, [values[n] for n in input_names])
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=comm_step)
                data[k + 1] = fmu.getReal(out_vrs)
            wall = time.perf_counter() - clock
            fmu.terminate()
        finally:
            fmu.freeInstance()
        return Run(time=np.arange(steps + 1) * comm_step,
                   outputs={n: data[:, i] for i, n in enumerate(outputs)},
                   wall_time_s=wall, trim_converged=bool(converged), trim_residual=residual,
                   steps=steps, parameters=parameters)


def doublet(name, amplitude, start, width):
    """Input function: +amplitude on [start, start + width), -amplitude on the next width."""

    def signal(t):
        t = t + 1e-9  # communication points are sums of floats
        if start <= t < start + width:
            return {name: amplitude}
        if start + width <= t < start + 2 * width:
            return {name: -amplitude}
        return {name: 0.0}

    return signal
