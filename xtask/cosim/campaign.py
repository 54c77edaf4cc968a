"""The Monte Carlo's cases and what is made of their results: the grid of seeds x speeds x N_V,
one run (`run_case`, in whichever process calls it), the statistics per condition and the CSV
exports. How the runs are distributed and stored: `campaign_runner.py` (Dask, retries,
progress), `isolated_run.py` (one run in a child process, with a timeout), `campaign_store.py`
(the Parquet store).

`run_local` runs the cases in this process, one after the other: the reference the Dask
results must equal (the runs are deterministic: fixed step, seeded turbulence).
"""

import csv
import math
from pathlib import Path

import loop_definition as loop

STAT_KEYS = ["rms_phi_deg", "rms_theta_deg", "rms_psi_deg", "rms_attitude_deg",
             "max_phi_deg", "max_theta_deg", "rms_height_m",
             "rms_d_theta0_deg", "rms_d_theta1s_deg", "rms_d_theta1c_deg", "rms_d_theta0tr_deg",
             "nrev_controls_db"]

_loops = {}  # per process: the extracted FMUs, by their paths


def grid(runs, speeds=(0.0, 60.0), n_vs=(0, 5), duration=60.0, aircraft="aw09"):
    """`runs` cases over seeds x speeds x N_V: conditions in turn, seeds 1, 2, ... ."""
    conditions = [(s, n) for s in speeds for n in n_vs]
    cases = []
    seed = 0
    while len(cases) < runs:
        seed += 1
        for speed, n_v in conditions:
            if len(cases) < runs:
                cases.append(loop.Case(aircraft=aircraft, speed_kt=float(speed), n_v=int(n_v),
                                       seed=seed, duration=float(duration)))
    return cases


def prepare(fmus):
    """The loop of these FMUs in this process, extracted at the first call."""
    import fmpy_master

    key = tuple(sorted(fmus.items()))
    if key not in _loops:
        _loops[key] = fmpy_master.Loop(fmus)
    return _loops[key]


def run_case(fmus, case):
    """One run (in whichever process calls it): the case's fields and its statistics."""
    import metrics

    lp = prepare(fmus)
    result = lp.run(case)
    blades, omega = lp.rotor(case.aircraft)
    row = {"aircraft": case.aircraft, "speed_kt": case.speed_kt, "n_v": case.n_v,
           "seed": case.seed, "duration_s": case.duration, "wall_s": result.wall_time_s}
    row.update(metrics.summary(result, blades, omega))
    return row


def run_local(fmus, cases, progress=True):
    """The same runs in this process, in order."""
    from tqdm import tqdm

    return [run_case(fmus, c) for c in tqdm(cases, disable=not progress, desc="runs")]


def statistics(rows):
    """Per condition (aircraft, speed, N_V): the runs with a result ("runs"; a store row's
    status "ok", or no status), those of them the envelope stopped ("stopped": a doStep
    failed), the runs without a result ("failed", "timed_out": store statuses), and for each
    statistic over the runs with a result the mean, the worst (largest) value and its seed."""
    groups = {}
    for r in rows:
        groups.setdefault((r["aircraft"], r["speed_kt"], r["n_v"]), []).append(r)
    out = []
    for (aircraft, speed, n_v), group in sorted(groups.items()):
        rs = [r for r in group if r.get("status", "ok") == "ok"]
        entry = {"aircraft": aircraft, "speed_kt": speed, "n_v": n_v, "runs": len(rs),
                 "stopped": sum(r["failed_at"] is not None for r in rs),
                 "failed": sum(r.get("status") == "failed" for r in group),
                 "timed_out": sum(r.get("status") == "timed_out" for r in group)}
        for k in STAT_KEYS:
            pairs = [(r[k], r["seed"]) for r in rs if r.get(k) is not None]
            if not pairs:
                continue
            worst = max(pairs, key=lambda p: p[0])
            entry[f"{k}_mean"] = math.fsum(v for v, _ in pairs) / len(pairs)
            entry[f"{k}_worst"], entry[f"{k}_worst_seed"] = worst
        out.append(entry)
    return out


def write_tables(rows, stats, directory):
    """Exports of the store: runs.csv (one row per run) and conditions.csv (the statistics)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    for name, table in [("runs.csv", rows), ("conditions.csv", stats)]:
        keys = list(dict.fromkeys(k for r in table for k in r))
        with open(directory / name, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(table)
