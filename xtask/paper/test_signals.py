"""Unit tests of the study's signal arithmetic (run by pytest with the FMU suite)."""

import numpy as np

import signals


def test_norm_err_definition():
    base = np.array([0.0, 1.0, -2.0, 1.0])
    other = base + np.array([0.0, 0.1, 0.1, -0.2])
    # sum |diff| = 0.4, n = 4, max |base| = 2: 0.4 / 4 / 2 * 100 = 5 %.
    assert abs(signals.norm_err(base, other) - 5.0) < 1e-12
    assert signals.norm_err(base, base) == 0.0


def test_spectrum_recovers_a_sinusoid_amplitude_and_frequency():
    dt = 0.001
    t = np.arange(10000) * dt
    x = 0.3 * np.sin(2 * np.pi * 28.3 * t) + 1.0
    f, amp = signals.amplitude_spectrum(x, dt)
    assert abs(f[np.argmax(amp)] - 28.3) < 0.1
    assert abs(signals.peak_near(f, amp, 28.3, 1.0) - 0.3) < 0.02


def test_low_pass_keeps_slow_and_removes_fast_content():
    dt = 0.001
    t = np.arange(10000) * dt
    slow = np.sin(2 * np.pi * 0.3 * t)
    y = signals.low_pass(slow + 0.5 * np.sin(2 * np.pi * 30 * t), dt, 1.0)
    assert np.max(np.abs(y - slow)) < 0.05


def test_expm_matches_rotation_and_decay():
    w = 3.0
    m = np.array([[0.0, w], [-w, 0.0]])
    e = signals.expm(m * 2.0)
    c, s = np.cos(2 * w), np.sin(2 * w)
    assert np.allclose(e, [[c, s], [-s, c]], atol=1e-12)
    assert np.allclose(signals.expm(np.diag([-50.0, 1.0])), np.diag([np.exp(-50), np.e]), rtol=1e-10, atol=1e-14)


def test_linear_response_of_a_first_order_lag_is_exact():
    # x' = -a x + a u, y = x: the step response 1 - exp(-a t) at the samples.
    a = 2.0
    lin = {"A": [[-a]], "B": [[a]], "C": [[1.0]], "D": [[0.0]]}
    dt = 0.01
    du = np.ones((101, 1))
    y = signals.linear_response(lin, du, dt)[:, 0]
    t = np.arange(101) * dt
    assert np.allclose(y, 1 - np.exp(-a * t), atol=1e-12)
