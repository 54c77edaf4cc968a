"""Run a system file of the loop with OSP's libcosim (libcosimpy, pinned in requirements).

`run(system, duration, record)` loads `system`, a `.ssp` archive (libcosim's SSP loader) or an
`OspSystemStructure.xml` (its OSP loader), steps it one fixed communication step at a time
(the step of the file) and reads the recorded variables after every step through a last-value
observer: outputs and also inputs, whose value is the one the master set, i.e. what arrived.
"""

from pathlib import Path

import numpy as np


def load(system):
    """The CosimExecution of `system` (.ssp or OspSystemStructure.xml)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    path = Path(system).resolve()
    if path.suffix == ".ssp":
        return CosimExecution.from_ssp_file(str(path))
    return CosimExecution.from_osp_config_file(str(path))


def run(system, duration, step, record):
    """(time s, {"component.name": samples}) at the end of every step up to `duration`.

    `record` maps component (instance) names to Real variable names; an unknown name is an
    error naming it. A time-series observer watches only these variables (libcosim's
    last-value observer would read every variable of every FMU after each step)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    execution = load(system)
    observer = CosimObserver.create_time_series()
    execution.add_observer(observer=observer)
    wanted = []
    for component, names in record.items():
        index = execution.slave_index_from_instance_name(component)
        if index is None:
            raise KeyError(f"{system} has no component `{component}`")
        refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
        for name in names:
            if name not in refs:
                raise KeyError(f"{system}: {component} has no variable `{name}`")
            observer.start_time_series(index, refs[name], CosimVariableType.REAL)
            wanted.append((component, name, index, refs[name]))
    steps = int(round(duration / step))
    if not execution.simulate_until(target_time=int(round(steps * step * 1e9))):
        raise RuntimeError(f"libcosim: {system} failed before {duration} s")
    data, time = {}, None
    for component, name, index, ref in wanted:
        t_ns, step_numbers, values = observer.time_series_real_samples(
            slave_index=index, value_reference=ref, from_step=1, sample_count=steps)
        if len(values) != steps:
            raise RuntimeError(f"libcosim returned {len(values)} samples of {component}.{name},"
                               f" not {steps}")
        data[f"{component}.{name}"] = np.array(values)
        time = np.array(t_ns) * 1e-9
    return time, data
