"""rotorcraft.trim and rotorcraft.Aircraft against the CLI's `trim --json`."""

import numpy as np
import pytest
from conftest import FOOT, assert_same

import rotorcraft


def test_the_trim_is_the_clis_trim(cli_json):
    bo105 = rotorcraft.Aircraft.builtin("bo105")
    t = rotorcraft.trim(bo105, speed_kt=80, altitude_m=1000 * FOOT, blades=4)
    cli = cli_json("trim", "--aircraft", "bo105", "--blades", "4", "--speed", "80",
                   "--altitude", "1000")
    assert_same(t.to_dict(), cli)
    # The attributes are the dict's.
    assert t.converged and t.method == "virtual" and t.n_v == 4
    assert t.iterations == cli["iterations"]
    assert_same(t.controls_deg, cli["controls_deg"])
    assert_same(t.attitude_deg, cli["attitude_deg"])
    assert_same(t.flapping_deg, cli["flapping_deg"])
    assert t.power_kw == pytest.approx(cli["power_kw"], rel=1e-12)
    assert t.state_names == cli["state_names"]
    assert t.state.dtype == np.float64 and t.state.shape == (len(t.state_names),)
    assert np.allclose(t.state, cli["state"], rtol=1e-12, atol=1e-15)
    # Physics: at 80 kt the Bo105 flies nose down with forward cyclic and some 300 kW.
    assert t.attitude_deg["theta"] < 0 and t.controls_deg["theta1s"] < 0
    assert 150 < t.power_kw < 500
    assert t.outputs["V_T"] == pytest.approx(80 * 1852 / 3600, rel=1e-6)


def test_real_blades_a_climb_and_a_string_aircraft(cli_json):
    t = rotorcraft.trim("aw09", speed_kt=60, blades="real", preset="climb", gamma_deg=3)
    cli = cli_json("trim", "--aircraft", "aw09", "--blades", "real", "--speed", "60",
                   "--gamma", "3")
    assert_same(t.to_dict(), cli)
    assert t.method == "periodic" and t.periodicity_error is not None
    assert t.outputs["gamma"] == pytest.approx(np.radians(3), abs=1e-6)


def test_the_aircraft_data_are_readable():
    a = rotorcraft.Aircraft.builtin("BO105")
    assert a.name == "bo105" and "bo105" in rotorcraft.Aircraft.builtins()
    rotor = a.rotors[0]
    assert rotor["blades"] == 4 and 4.5 < rotor["radius"] < 5.5 and rotor["omega"] > 40
    assert a.mass["mass"] > 1000 and a.mass["iyy"] > 0
    assert a.tail_rotor is not None and a.tail_rotor["blades"] == 2
    assert not a.has_nacelles and a.max_speed_kt == pytest.approx(160, abs=0.5)
    assert rotorcraft.Aircraft.builtin("xv15").has_nacelles


def test_an_aircraft_from_a_file(tmp_path, cli_json):
    from conftest import ROOT

    path = tmp_path / "copy.toml"
    path.write_text((ROOT / "aircraft" / "bo105.toml").read_text())
    a = rotorcraft.Aircraft.from_file(path)
    assert a.source == str(path)
    t = rotorcraft.trim(a, speed_kt=40, blades=4)
    cli = cli_json("trim", "--aircraft", str(path), "--blades", "4", "--speed", "40")
    assert_same(t.to_dict(), cli)


def test_a_tiltrotor_trims_at_a_nacelle_angle(cli_json):
    t = rotorcraft.trim("xv15", speed_kt=120, blades="real", nacelle_deg=60)
    cli = cli_json("trim", "--aircraft", "xv15", "--blades", "real", "--speed", "120",
                   "--nacelle", "60")
    assert_same(t.to_dict(), cli)
