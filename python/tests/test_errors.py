"""Bad input raises rotorcraft.RotorcraftError (a ValueError) with the CLI's one-line message
naming the argument and the limit; a Rust panic arrives as the same exception."""

import math

import numpy as np
import pytest

import rotorcraft
from rotorcraft import RotorcraftError


def raised(f, *args, **kwargs):
    with pytest.raises(RotorcraftError) as e:
        f(*args, **kwargs)
    return str(e.value)


def test_the_error_class_is_a_value_error():
    assert issubclass(RotorcraftError, ValueError)


def test_an_unknown_aircraft_gives_the_clis_message(cli_error):
    cli = cli_error("trim", "--aircraft", "bo106", "--blades", "4", "--speed", "60")
    assert raised(rotorcraft.trim, "bo106", speed_kt=60, blades=4) == cli
    assert "bo105" in cli and "unknown aircraft" in cli
    msg = raised(rotorcraft.Aircraft.builtin, "bo106")
    assert msg.startswith("bo106: unknown aircraft") and "bo105, aw09, xv15" in msg
    assert "no such file" in raised(rotorcraft.Aircraft.from_file, "/nonexistent/x.toml")


def test_n_v_below_n_gives_the_clis_message(cli_error):
    cli = cli_error("trim", "--aircraft", "bo105", "--blades", "2", "--speed", "60")
    assert raised(rotorcraft.trim, "bo105", speed_kt=60, blades=2) == cli
    assert "2" in cli and "4" in cli, cli
    assert "`seven`" in raised(rotorcraft.trim, "bo105", speed_kt=60, blades="seven")
    assert "negative" in raised(rotorcraft.trim, "bo105", speed_kt=60, blades=-1)


def test_a_speed_outside_the_envelope_gives_the_clis_message(cli_error):
    cli = cli_error("trim", "--aircraft", "bo105", "--blades", "4", "--speed", "300")
    assert raised(rotorcraft.trim, "bo105", speed_kt=300, blades=4) == cli
    assert "300 kt" in cli and "0 .. 160 kt" in cli
    assert "0 .. 160 kt" in raised(rotorcraft.trim, "bo105", speed_kt=-5, blades=4)
    msg = raised(rotorcraft.sweep, "bo105", [60, 200], blades=4, progress=False)
    assert "200 kt" in msg and "0 .. 160 kt" in msg


def test_an_altitude_outside_the_range_names_it(cli_error):
    cli = cli_error("trim", "--aircraft", "bo105", "--blades", "4", "--speed", "60",
                    "--altitude", "40000")
    msg = raised(rotorcraft.trim, "bo105", speed_kt=60, altitude_m=40000 * 0.3048, blades=4)
    assert msg == cli and "8000" in msg


def test_a_nan_argument_is_named():
    assert (raised(rotorcraft.trim, "bo105", speed_kt=math.nan, blades=4)
            == "speed_kt must be a finite number, got NaN")
    assert (raised(rotorcraft.trim, "bo105", speed_kt=60, gamma_deg=math.inf, blades=4)
            == "gamma_deg must be a finite number, got inf")
    assert "nacelle_deg" in raised(rotorcraft.trim, "xv15", speed_kt=60, nacelle_deg=math.nan)
    assert "altitudes_m" in raised(rotorcraft.sweep, "bo105", [60], [math.nan], blades=4,
                                   progress=False)


def test_a_nacelle_angle_for_a_helicopter_is_refused(cli_error):
    cli = cli_error("trim", "--aircraft", "bo105", "--blades", "4", "--speed", "60",
                    "--nacelle", "45")
    msg = raised(rotorcraft.trim, "bo105", speed_kt=60, blades=4, nacelle_deg=45)
    assert msg == cli.replace("--nacelle", "nacelle_deg")


def test_presets_methods_and_reductions_are_checked():
    assert "not one of" in raised(rotorcraft.trim, "bo105", speed_kt=60, preset="hover")
    msg = raised(rotorcraft.trim, "bo105", speed_kt=60, blades=4, preset="level", gamma_deg=3)
    assert "gamma_deg = 3" in msg
    assert "finite-horizon" in raised(rotorcraft.linearize, "bo105", 60, blades=4, method="x")
    assert "rigid-body" in raised(rotorcraft.linearize, "bo105", 60, blades=4, reduce="x")
    assert "speed_kt is required" in raised(rotorcraft.linearize, "bo105", blades=4)


@pytest.fixture(scope="module")
def hover():
    return rotorcraft.trim("bo105", speed_kt=0, blades=4)


def test_simulate_checks_the_shapes_and_values_of_its_inputs(hover):
    sim = rotorcraft.simulate
    msg = raised(sim, "bo105", hover, 1.0, 0.1, inputs=np.zeros((9, 4)))
    assert "(9, 4)" in msg and "(10, 4)" in msg
    msg = raised(sim, "bo105", hover, 1.0, 0.1, inputs=np.zeros((10, 3)))
    assert "(10, 3)" in msg and "(10, 4)" in msg
    assert "1 dimension" in raised(sim, "bo105", hover, 1.0, 0.1, inputs=np.zeros(40))
    bad = np.zeros((10, 4))
    bad[3, 2] = np.nan
    assert raised(sim, "bo105", hover, 1.0, 0.1, inputs=bad) == (
        "inputs[3, 2] must be a finite number, got NaN")
    assert "expected 4" in raised(sim, "bo105", hover, 1.0, 0.1, inputs=lambda t: [0, 0])
    assert "whole number" in raised(sim, "bo105", hover, 1.05, 0.1)
    assert "dt must be" in raised(sim, "bo105", hover, 1.0, 0.0)
    assert "dt must be" in raised(sim, "bo105", hover, 1.0, math.nan)
    assert "`qq` is not an output" in raised(sim, "bo105", hover, 1.0, 0.1, outputs=["qq"])
    assert "not `aw09`" in raised(sim, "aw09", hover, 1.0, 0.1)


def test_a_rust_panic_is_an_exception_not_an_abort():
    from rotorcraft import _rotorcraft

    with pytest.raises(RotorcraftError) as e:
        _rotorcraft._panic("boom")
    assert str(e.value) == "internal error (a Rust panic): boom"
    # The interpreter goes on.
    assert rotorcraft.trim("bo105", speed_kt=20, blades=4).converged
