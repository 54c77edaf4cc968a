"""Signal arithmetic of the study: NormErr, spectra, the response of a linear model."""

import numpy as np


def norm_err(base, other):
    """DESIGN.md 8.3: sum|y_base - y| / nSamples / max|y_base| * 100 (percent)."""
    base = np.asarray(base)
    other = np.asarray(other)
    scale = np.max(np.abs(base))
    if scale == 0.0:
        return 0.0
    return float(np.sum(np.abs(base - other)) / base.size / scale * 100.0)


def amplitude_spectrum(signal, dt):
    """One-sided amplitude spectrum of the mean-removed signal with a Hann window (amplitude
    of a sinusoid preserved). Returns (frequencies in Hz, amplitudes)."""
    x = np.asarray(signal) - np.mean(signal)
    window = np.hanning(x.size)
    spectrum = np.fft.rfft(x * window)
    freq = np.fft.rfftfreq(x.size, dt)
    return freq, 2.0 * np.abs(spectrum) / np.sum(window)


def peak_near(freq, amp, f0, half_width):
    """Largest amplitude within f0 +- half_width."""
    band = (freq >= f0 - half_width) & (freq <= f0 + half_width)
    return float(np.max(amp[band])) if np.any(band) else float("nan")


def low_pass(signal, dt, cutoff_hz):
    """Ideal low-pass by FFT truncation (the signal's mean kept)."""
    spectrum = np.fft.rfft(signal)
    freq = np.fft.rfftfreq(len(signal), dt)
    spectrum[freq > cutoff_hz] = 0.0
    return np.fft.irfft(spectrum, n=len(signal))


def expm(m):
    """Matrix exponential by scaling and squaring with a 12-term Taylor series."""
    norm = np.linalg.norm(m, 1)
    squarings = max(0, int(np.ceil(np.log2(norm))) + 1) if norm > 0.5 else 0
    a = m / 2.0**squarings
    result = np.eye(m.shape[0])
    term = np.eye(m.shape[0])
    for k in range(1, 13):
        term = term @ a / k
        result = result + term
    for _ in range(squarings):
        result = result @ result
    return result


def linear_response(lin, du, dt):
    """Output increments C dx + D du of the linear model `lin` (the CLI's JSON) for input
    increments du (samples x inputs; du[k] held over [t_k, t_k+1): exact zero-order hold).
    Sample k is taken as an FMU importer reads it: after the step to t_k, with the input of the
    step that led there still applied."""
    a = np.array(lin["A"])
    b = np.array(lin["B"])
    c = np.array(lin["C"])
    d = np.array(lin["D"])
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n] = a * dt
    block[:n, n:] = b * dt
    phi = expm(block)
    ad, bd = phi[:n, :n], phi[:n, n:]
    x = np.zeros(n)
    ys = np.empty((du.shape[0], c.shape[0]))
    for k in range(du.shape[0]):
        ys[k] = c @ x + (d @ du[k - 1] if k > 0 else 0.0)
        x = ad @ x + bd @ du[k]
    return ys
