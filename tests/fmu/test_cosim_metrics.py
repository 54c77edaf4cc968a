"""The arithmetic of xtask/cosim (no FMU): Welch spectra, N/rev band power, errors against the
trimmed track, the campaign grid and its statistics."""

import math
import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "xtask" / "cosim"))
import campaign  # noqa: E402
import fmpy_master  # noqa: E402
import loop_definition as loop  # noqa: E402
import metrics  # noqa: E402

FS = 200.0


def test_a_sine_puts_its_mean_square_in_its_band():
    t = np.arange(int(60 * FS)) / FS
    a, f0 = 0.3, 31.04
    f, p = metrics.welch(a * np.sin(2 * np.pi * f0 * t + 0.4), FS)
    assert f[1] - f[0] == pytest.approx(0.25)
    assert metrics.band_power(f, p, f0) == pytest.approx(a * a / 2, rel=2e-3)
    # 3 Hz (12 bins) away only the Hann sidelobes (falling 18 dB per octave: below -60 dB),
    # and an empty band is the floor, not -inf.
    assert metrics.band_power(f, p, f0 - 3.0) < 1e-6 * a * a
    assert metrics.db(0.0) == metrics.DB_FLOOR
    assert metrics.db(a * a / 2) == pytest.approx(10 * math.log10(0.045))


def test_a_large_slow_signal_does_not_leak_into_the_n_per_rev_band():
    # The gust response is slow and degrees large; the N/rev band must not see it (a dynamic
    # range of 120 dB is needed to measure the virtual blades' N/rev band).
    t = np.arange(int(60 * FS)) / FS
    f, p = metrics.welch(np.sin(2 * np.pi * 0.37 * t) + 0.5 * t / 60, FS)
    assert metrics.band_power(f, p, 31.04) < 1e-12


def test_the_spectrum_of_white_noise_integrates_to_its_variance():
    x = np.random.default_rng(3).normal(0.0, 2.0, int(600 * FS))
    f, p = metrics.welch(x, FS)
    assert np.sum(p) * (f[1] - f[0]) == pytest.approx(4.0, rel=0.02)
    assert np.mean(p[10:-10]) == pytest.approx(4.0 / (FS / 2), rel=0.02)  # flat, one-sided


def test_a_constant_is_removed_and_a_short_record_refused():
    f, p = metrics.welch(np.full(int(8 * FS), 5.0), FS)
    assert np.all(p < 1e-25)
    with pytest.raises(ValueError, match="fewer than one segment"):
        metrics.welch(np.zeros(10), FS)


def _result(case, **signals):
    n = len(next(iter(signals.values())))
    base = {f"rotorcraft.{k}": np.zeros(n) for k in ["phi", "theta", "psi", "x_N", "y_E", "h"]}
    base.update({f"rotorcraft.{k}": v for k, v in signals.items()})
    return fmpy_master.Result(case=case, time=np.arange(n) * case.step, signals=base,
                              wall_time_s=0.0, trim_converged=True)


def test_errors_are_against_the_trimmed_track_and_heading():
    case = loop.Case(speed_kt=60.0, step=0.5)
    t = np.arange(5) * 0.5
    v = 60 * loop.KNOT
    psi0 = math.radians(30.0)
    # On the track, 1 m right of it, and the heading across +-180 deg.
    x = v * t * math.cos(psi0) - 1.0 * math.sin(psi0)
    y = v * t * math.sin(psi0) + 1.0 * math.cos(psi0)
    x[0], y[0] = 0.0, 0.0
    psi = np.array([psi0, psi0 + 0.1, psi0, psi0, psi0])
    e = metrics.errors(_result(case, x_N=x, y_E=y, psi=psi))
    assert e["along"][1:] == pytest.approx(0.0, abs=1e-9)
    assert e["across"][1:] == pytest.approx(1.0)
    assert e["psi"][1] == pytest.approx(math.degrees(0.1))
    wrapped = metrics.errors(_result(case, psi=np.radians([179.0, -179.0, 179.0, 179.0, 179.0])))
    assert wrapped["psi"][1] == pytest.approx(2.0)


def test_the_grid_cycles_the_conditions_before_the_seeds():
    cases = campaign.grid(10, speeds=(0.0, 60.0), n_vs=(0, 5), duration=8.0)
    assert [(c.speed_kt, c.n_v, c.seed) for c in cases[:5]] == [
        (0.0, 0, 1), (0.0, 5, 1), (60.0, 0, 1), (60.0, 5, 1), (0.0, 0, 2)]
    assert len(cases) == 10 and all(c.duration == 8.0 for c in cases)


def test_statistics_give_mean_and_worst_per_condition():
    rows = [{"aircraft": "aw09", "speed_kt": 60.0, "n_v": 0, "seed": s, "failed_at": None,
             "rms_theta_deg": v} for s, v in [(1, 1.0), (2, 3.0), (3, 2.0)]]
    rows.append({"aircraft": "aw09", "speed_kt": 0.0, "n_v": 0, "seed": 1, "failed_at": 4.0,
                 "rms_theta_deg": 9.0})
    stats = campaign.statistics(rows)
    assert [(s["speed_kt"], s["runs"], s["stopped"]) for s in stats] == [(0.0, 1, 1), (60.0, 3, 0)]
    assert stats[1]["rms_theta_deg_mean"] == pytest.approx(2.0)
    assert (stats[1]["rms_theta_deg_worst"], stats[1]["rms_theta_deg_worst_seed"]) == (3.0, 2)


def test_statistics_of_store_rows_leave_out_the_runs_without_a_result():
    ok = {"aircraft": "aw09", "speed_kt": 60.0, "n_v": 0, "failed_at": None, "status": "ok"}
    rows = [dict(ok, seed=1, rms_theta_deg=1.0), dict(ok, seed=2, rms_theta_deg=None),
            dict(ok, seed=3, rms_theta_deg=3.0),
            dict(ok, seed=4, status="failed", failed_at=None, rms_theta_deg=None),
            dict(ok, seed=5, status="timed_out", rms_theta_deg=None)]
    (s,) = campaign.statistics(rows)
    assert (s["runs"], s["stopped"], s["failed"], s["timed_out"]) == (3, 0, 1, 1)
    assert s["rms_theta_deg_mean"] == 2.0
    assert (s["rms_theta_deg_worst"], s["rms_theta_deg_worst_seed"]) == (3.0, 3)
