"""rotorcraft: nonlinear helicopter flight mechanics (individual-blade flapping, discrete
rotating virtual blades) from Python, over the Rust model.

    import rotorcraft
    bo105 = rotorcraft.Aircraft.builtin("bo105")
    t = rotorcraft.trim(bo105, speed_kt=80, blades=4)
    lin = rotorcraft.linearize(bo105, speed_kt=80, blades=4, reduce="rigid-body")
    sys = lin.to_statespace()            # python-control, optional
    run = rotorcraft.simulate(bo105, t, duration=5.0, dt=0.01, outputs=["q", "theta"])

Units: speeds in kt, altitudes in m, angles in deg (arguments and dicts named ``*_deg``),
rates in deg/s; arrays and outputs SI (rad, m/s, N, W). Errors: ``RotorcraftError``, a
``ValueError`` carrying the one-line message the ``rotorcraft`` CLI prints.
See docs/python.md.
"""

from ._rotorcraft import (
    OUTPUTS,
    Aircraft,
    Linear,
    RotorcraftError,
    Simulation,
    Sweep,
    Trim,
    linearize,
    simulate,
    sweep,
    trim,
)

__all__ = [
    "OUTPUTS",
    "Aircraft",
    "Linear",
    "RotorcraftError",
    "Simulation",
    "Sweep",
    "Trim",
    "linearize",
    "simulate",
    "sweep",
    "trim",
]
