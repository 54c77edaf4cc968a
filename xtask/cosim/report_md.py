"""report.md of `cargo xtask cosim`, rendered from what the runs wrote: loop.json (the loop,
libcosim, fmpy's SSP) and the campaign's results store (named by campaign/store.json), with
their figures."""

import json
from pathlib import Path

import bounds
import campaign
import campaign_store
import loop_definition as loop

KNOT = loop.KNOT


def _blades(n_v):
    return "real blades" if n_v == 0 else f"N_V = {n_v}"


def _f(x, digits=2):
    if x is None:
        return "-"
    return f"{x:.{digits}f}"


def _nrev_table(rows, n_v):
    lines = ["| speed | output | real blades (dB) | N_V = N (dB) | difference (dB) |",
             "|---|---|---|---|---|"]
    by = {(r["case"]["speed_kt"], r["case"]["n_v"]): r for r in rows}
    for speed in sorted({k[0] for k in by}):
        real, virt = by.get((speed, 0)), by.get((speed, n_v))
        if real is None or virt is None:
            continue
        for name in loop.CONTROLS + ["controls"]:
            key = f"nrev_{name}_db"
            label = "all four (sum)" if name == "controls" else name
            lines.append(f"| {speed:g} kt | {label} | {_f(real[key], 1)} | {_f(virt[key], 1)} |"
                         f" {_f(real[key] - virt[key], 1)} |")
    return lines


def _loop_section(d):
    lines = []
    n_v = d["blades"]
    hov = d["hover_no_altitude_hold"]
    hover_on = next(r for r in d["closed"]
                    if r["case"]["speed_kt"] == 0 and r["case"]["n_v"] == n_v)
    lines += [
        "## The loop",
        "",
        "Rotorcraft.fmu (AW09, trimmed by the FMU at initialization), Autopilot.fmu (rate",
        "damping, attitude, heading and altitude hold; default gains) and Turbulence.fmu (Dryden,",
        "MIL-HDBK-1797 low-altitude forms), wired as in `xtask/cosim/loop_definition.py`:",
        "",
        "```",
        "Turbulence --wind_N wind_E wind_D--> Rotorcraft --p q r phi theta psi h V_T gamma u v"
        " x_N y_E h_dot--> Autopilot",
        "Autopilot --d_theta0 d_theta1s d_theta1c d_theta0tr--> Rotorcraft --V_T h psi--> "
        "Turbulence (V h psi)",
        "```",
        "",
        f"- Trim at h = {d['altitude']:.0f} m (about {d['altitude'] / 0.3048:.0f} ft), moderate "
        f"turbulence W20 = {d['w20'] / KNOT:.0f} kt (sigma_w = {0.1 * d['w20']:.2f} m/s), seed 1,"
        f" {d['duration']:.0f} s per run.",
        f"- Communication step {d['step'] * 1e3:.0f} ms for every component (fixed-step Jacobi"
        f" master): the AW09's N/rev is N Omega / 2 pi = {d['nrev_hz']:.1f} Hz (N = {n_v},"
        f" Omega = {d['omega']:.1f} rad/s), sampled {1 / (d['step'] * d['nrev_hz']):.1f} times a"
        " period, below the Nyquist frequency"
        f" {0.5 / d['step']:.0f} Hz.",
        "- Errors are against the trim (the autopilot's captured references); position against"
        " the trimmed straight track; controls are the autopilot's outputs (increments to the"
        " trim).",
        "",
        "### Closed loop (fmpy master)",
        "",
        "| condition | RMS phi / theta / psi (deg) | max phi / theta (deg) | RMS along / across /"
        " height (m) | RMS d_theta0 / 1s / 1c / 0tr (deg) | wall (s) |",
        "|---|---|---|---|---|---|",
    ]
    for r in d["closed"]:
        c = r["case"]
        lines.append(
            f"| {c['speed_kt']:g} kt, {_blades(c['n_v'])} | {_f(r['rms_phi_deg'])} / "
            f"{_f(r['rms_theta_deg'])} / {_f(r['rms_psi_deg'])} | {_f(r['max_phi_deg'])} / "
            f"{_f(r['max_theta_deg'])} | {_f(r['rms_along_m'], 1)} / {_f(r['rms_across_m'], 1)} /"
            f" {_f(r['rms_height_m'], 2)} | {_f(r['rms_d_theta0_deg'], 3)} / "
            f"{_f(r['rms_d_theta1s_deg'], 3)} / {_f(r['rms_d_theta1c_deg'], 3)} / "
            f"{_f(r['rms_d_theta0tr_deg'], 3)} | {_f(r['wall_s'], 1)} |")
    lines += [
        "",
        "The altitude hold damps with the rotorcraft's climb rate `h_dot` (-d(z_D)/dt, from"
        " the state); against the dh/dt of the altitude record, RMS:"
        + "; ".join(f" {r['case']['speed_kt']:g} kt, {_blades(r['case']['n_v'])}: error "
                    f"{_f(r.get('rms_hdot_estimate_error_m_s'), 3)} m/s of a true"
                    f" {_f(r.get('rms_hdot_m_s'))} m/s (V_T sin(gamma): error"
                    f" {_f(r.get('rms_v_sin_gamma_error_m_s'))} m/s)" for r in d["closed"])
        + ". V_T sin(gamma), which the loop used before, is noise in hover: the ground speed"
        " is near 0, gamma swings between -90 and +90 deg and V_T is the gusts' airspeed; it"
        " put a line at about 6 Hz with its harmonics on the controls (before the change, in the band"
        " 6.2 +- 0.5 Hz, hover, N_V = N: d_theta0 -7, d_theta1s -40, d_theta1c -51,"
        " d_theta0tr -31 dB). With h_dot the same hover run (N_V = N) has, in that band, "
        + ", ".join(f"{n} {_f(hover_on.get(f'onerev_{n}_db'), 0)} dB" for n in loop.CONTROLS)
        + "; with `enable_altitude` = false, "
        + ", ".join(f"{n} {_f(hov.get(f'onerev_{n}_db'), 0)} dB" for n in loop.CONTROLS[1:])
        + f", and RMS phi / theta errors of {_f(hov['rms_phi_deg'])} /"
        f" {_f(hov['rms_theta_deg'])} deg. (The 6.2 Hz band is the 1/rev, but the virtual"
        " blades have none: the line was the loop's.)",
        "",
        f"Bound (tests/fmu/test_cosim.py): RMS pitch and roll errors below "
        f"{bounds.ATTITUDE_RMS_DEG:g} deg, the gust angle sigma_w / V of moderate turbulence at"
        " 60 kt (2.9 deg; reasoning in `xtask/cosim/bounds.py`).",
        "",
        "![attitude errors](attitude_errors.png)",
        "",
        "![position errors](position_errors.png)",
        "",
        "![control activity](controls.png)",
        "",
        "### Without the autopilot",
        "",
        "The same runs with the autopilot's outputs not connected (controls held at the trim):",
        "",
        "| condition | outcome | max phi / theta (deg) over the run |",
        "|---|---|---|",
    ]
    for r in d["open"]:
        c = r["case"]
        outcome = (f"left the envelope at {r['failed_at']:.2f} s" if r["failed_at"] is not None
                   else f"ran {r['duration']:.0f} s")
        lines.append(f"| {c['speed_kt']:g} kt, {_blades(c['n_v'])} | {outcome} | "
                     f"{_f(r['max_phi_deg'], 1)} / {_f(r['max_theta_deg'], 1)} |")
    lines += [
        "",
        f"Threshold: beyond {bounds.OPEN_LOOP_DEG:g} deg in pitch or roll, or the run stopped by"
        " the envelope.",
        "",
        "![open loop](open_loop_attitude.png)",
        "",
        "### N/rev content of the autopilot's outputs",
        "",
        f"Power in the band {d['nrev_hz']:.1f} +- 1 Hz of the Welch spectrum (Hann, 4 s"
        " segments, 50 % overlap, the whole 60 s), dB re 1 deg^2.",
        "",
        "In moderate turbulence (the runs above):",
        "",
    ]
    lines += _nrev_table(d["closed"], n_v)
    lines += [
        "",
        "![spectra in turbulence](spectra.png)",
        "",
        "The band also holds the turbulence's own content: the Dryden v and w forms fall only as"
        " 1/f above V/L (the u form as 1/f^2), and the gust is applied uniformly over the"
        " aircraft, so gust wavelengths of about 1 m (31 Hz at 60 kt), far below the rotor"
        " diameter (11 m), still reach the blades and the sensed rates. What the real blades"
        " add at N/rev is measured against that floor.",
        "",
        f"Without turbulence (W20 = 0), a {loop.SIDE_GUST:g} m/s side gust from t = 0 on the"
        " aircraft trimmed in calm air (the same low-frequency response in both modes, no"
        " broadband content): the N/rev the blades themselves feed into the actuators.",
        "",
    ]
    lines += _nrev_table(d["gust"], n_v)
    lines += [
        "",
        "![spectra without turbulence](spectra_gust.png)",
        "",
        f"Required (tests/fmu/test_cosim.py): at least {bounds.NREV_SEPARATION_DB:g} dB between"
        " the modes in all four outputs together at 60 kt in the side gust. In hover the rotor"
        " is axisymmetric in its own downwash and the real blades' N/rev hub loads nearly"
        " vanish, so there is little for either mode to show.",
        "",
    ]
    return lines


def _systems_section(d):
    lines = [
        "## System files",
        "",
        "- `ClosedLoop.ssp`: SSP 1.0 (SystemStructure.ssd + resources/*.fmu) of the 60 kt,"
        " real-blade case; connectors of every FMU input and output, the parameters as inline"
        " ParameterBindings, the 5 ms step as the OSP FixedStepAlgorithm annotation. It"
        " validates against the SSP 1.0 schema (fmpy's copy of the XSDs).",
        "- `OspSystemStructure.xml`: the same system in libcosim's OSP format (FMUs by absolute"
        " path).",
        "",
        "libcosim (libcosimpy 0.0.6) over both, "
        f"{d['libcosim'][0].get('steps', 0) * d['step']:.0f} s:",
        "",
        "The rotorcraft's inputs as libcosim reports them after step k + 1 (the values it held over"
        " that step) against the autopilot's and the turbulence's outputs after step k (what"
        " libcosim transferred):",
        "",
        "| file | steps | max abs(autopilot out - rotorcraft in) | max abs(turbulence out -"
        " rotorcraft in) | max abs difference from the fmpy master: theta / phi (rad), q (rad/s)"
        " | RMS theta / phi error (deg) | wall (s) |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in d["libcosim"]:
        if "error" in r:
            lines.append(f"| {r['system']} | failed: {r['error']} | | | | | |")
            continue
        diff = r["max_diff_from_fmpy"]
        lines.append(
            f"| {r['system']} | {r['steps']} | {r['max_control_mismatch']:.1e} | "
            f"{r['max_wind_mismatch']:.1e} | {diff['theta']:.1e} / {diff['phi']:.1e} / "
            f"{diff['q']:.1e} | {_f(r['rms_theta_deg'])} / {_f(r['rms_phi_deg'])} | "
            f"{_f(r['wall_s'], 1)} |")
    f = d["fmpy_ssp"]
    lines += ["", "fmpy's SSP support (`fmpy.ssp.simulation.simulate_ssp`, FMPy 0.3.32) reads and"
              " schema-validates the archive (components " + ", ".join(f["components"]) + ")."]
    plain, bound = f["plain"], f["bindings"]
    if plain["ran"]:
        v = plain["V_T_end"]
        lines[-1] += (f" As it is, it runs 1 s ({plain['rows']} rows) but applies none of the"
                      " SSD's parameter bindings: the rotorcraft runs with its defaults (bo105"
                      " at 60 kt, N_V = 10" + (f", V_T = {v:.2f} m/s at 1 s" if v is not None else "")
                      + "), the autopilot captures its references before the rotorcraft's"
                      " outputs are propagated (no initialization pass), the inputs start at 0.")
    else:
        lines[-1] += f" As it is, it fails: `{plain['error']}`."
    if bound["ran"]:
        lines[-1] += f" With the bindings passed as its parameter set it runs ({bound['rows']} rows)."
    else:
        lines[-1] += (" With the bindings passed as its parameter set it fails: "
                      f"`{bound['error']}` (docs/importers.md: what fmpy does with the file)."
                      " So fmpy's SSP master does not run this loop; the script master above"
                      " and libcosim do.")
    lines.append("")
    return lines


def throughput(sessions):
    """Per worker count (and scheduler kind): runs stored, their wall time, start-up, from the
    store's sessions that ran anything; the per-run and per-hour figures."""
    by = {}
    for s in sessions:
        runs = s["ok"] + s["failed"] + s["timed_out"]
        if runs == 0:
            continue
        t = by.setdefault(s["workers"], {"workers": s["workers"], "runs": 0, "runs_wall_s": 0.0,
                                         "startup_s": [], "sessions": 0})
        t["runs"] += runs
        t["runs_wall_s"] += s["runs_wall_s"]
        t["startup_s"].append(s["startup_s"] or 0.0)
        t["sessions"] += 1
    out = []
    for w, t in sorted(by.items()):
        t["per_run_s"] = t["runs_wall_s"] / t["runs"]
        t["runs_per_hour"] = 3600.0 / t["per_run_s"]
        t["startup_s"] = max(t["startup_s"])
        out.append(t)
    return out


def _campaign_section(store, figure):
    rows = store.rows()
    stats = campaign.statistics(rows)
    timings = throughput(store.sessions())
    statuses = {k: sum(r["status"] == k for r in rows) for k in ("ok", "failed", "timed_out")}
    durations = sorted({r["duration_s"] for r in rows})
    lines = [
        "## Monte Carlo on Dask",
        "",
        f"{len(rows)} runs of {', '.join(f'{d:g}' for d in durations)} s (seeds x speeds x"
        " N_V), one Dask task each, each in a child process of its worker"
        f" (`xtask/cosim/campaign_runner.py`), from the store `{store.path}`"
        f" ({statuses['ok']} ok, {statuses['failed']} failed, {statuses['timed_out']} timed"
        " out; docs/campaigns.md).",
        "",
        "| condition | runs | stopped / failed / timed out | RMS phi mean / worst (deg) | RMS"
        " theta mean / worst (deg) | max phi / theta worst (deg) | RMS d_theta1s / 1c mean"
        " (deg) | N/rev controls mean / worst (dB) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for s in stats:
        lines.append(
            f"| {s['speed_kt']:g} kt, {_blades(s['n_v'])} | {s['runs']} | {s['stopped']} /"
            f" {s['failed']} / {s['timed_out']} | "
            f"{_f(s.get('rms_phi_deg_mean'))} / {_f(s.get('rms_phi_deg_worst'))} | "
            f"{_f(s.get('rms_theta_deg_mean'))} / {_f(s.get('rms_theta_deg_worst'))} | "
            f"{_f(s.get('max_phi_deg_worst'), 1)} / {_f(s.get('max_theta_deg_worst'), 1)} | "
            f"{_f(s.get('rms_d_theta1s_deg_mean'), 3)} / "
            f"{_f(s.get('rms_d_theta1c_deg_mean'), 3)} | "
            f"{_f(s.get('nrev_controls_db_mean'), 1)} / "
            f"{_f(s.get('nrev_controls_db_worst'), 1)} |")
    lines += ["", "Stopped: the run ended when a doStep failed (the envelope); failed and timed"
              " out: no result (the cause is in the store's `message`).", ""]
    without = [r for r in rows if r["status"] != "ok"]
    if without:
        lines += [f"Runs without a result ({len(without)}"
                  + (", the first 20" if len(without) > 20 else "") + "):", "",
                  "| run | case | status | attempts | message |", "|---|---|---|---|---|"]
        lines += [f"| {r['run_id']} | {r['speed_kt']:g} kt, {_blades(r['n_v'])}, seed"
                  f" {r['seed']} | {r['status']} | {r['attempts']} |"
                  f" {(r['message'] or '').replace('|', '/')} |" for r in without[:20]]
        lines.append("")
    if figure.is_file():
        lines += ["![campaign](campaign/campaign.png)", ""]
    if timings:
        lines += [
            "Wall time against workers (this 2-core machine, shared; LocalCluster of"
            " single-threaded worker processes; start-up = cluster start and code upload; the"
            " store's sessions):",
            "",
            "| workers | runs | start-up (s) | runs (s) | per run (s) | runs per hour |"
            f" speed-up (against {timings[0]['workers']}) | 10,000 runs (h) |",
            "|---|---|---|---|---|---|---|---|",
        ]
        base = timings[0]
        for t in timings:
            lines.append(
                f"| {t['workers']} | {t['runs']} | {_f(t['startup_s'], 1)} | "
                f"{_f(t['runs_wall_s'], 1)} | {_f(t['per_run_s'], 3)} | "
                f"{t['runs_per_hour']:.0f} | "
                f"{_f(base['per_run_s'] / t['per_run_s'], 2)} | "
                f"{_f(10000 * t['per_run_s'] / 3600, 2)} |")
        per_worker_s = base["per_run_s"] * base["workers"]
        hours = 10000 * per_worker_s / 3600
        lines += [
            "",
            f"One run costs {per_worker_s:.2f} s of one worker; 10,000 such runs are"
            f" {hours:.1f} worker-hours: on N workers of this kind about {hours:.1f} / N hours"
            f" plus the start-up (e.g. {hours / 32:.2f} h on 32, {hours / 128:.2f} h on 128"
            " workers) while the scheduler's per-task overhead (milliseconds) stays far below"
            " a run.",
            "",
        ]
    return lines


def render(out):
    out = Path(out)
    lines = ["# Closed-loop co-simulation (cargo xtask cosim)", "",
             "Every figure below is what this run measured.", ""]
    loop_json = out / "loop.json"
    if loop_json.is_file():
        d = json.loads(loop_json.read_text())
        lines += _loop_section(d) + _systems_section(d)
    else:
        lines += ["(The loop has not been run: `cargo xtask cosim`.)", ""]
    pointer = out / "campaign" / "store.json"
    store = (campaign_store.Store(json.loads(pointer.read_text())["store"])
             if pointer.is_file() else None)
    if store is not None and store.manifest_path.is_file():
        lines += _campaign_section(store, out / "campaign" / "campaign.png")
    else:
        lines += ["(No campaign yet: `cargo xtask cosim --campaign`.)", ""]
    path = out / "report.md"
    path.write_text("\n".join(lines))
    return path

