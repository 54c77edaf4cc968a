#!/usr/bin/env python3
"""What running each campaign case in a child process (`isolated_run`) costs, against running it
in the calling process (`campaign.run_case`), for the same cases, one after the other:

    target/venv/bin/python xtask/cosim/isolation_overhead.py --fmu-dir target/fmu \\
        [--runs 8] [--duration 20]

Prints the child's start (importing fmpy, extracting the FMUs: paid once per worker, and again
after a crash or a timeout) and the median time of one run both ways.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import campaign  # noqa: E402
import fmpy_master  # noqa: E402
import isolated_run  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu-dir", required=True)
    p.add_argument("--runs", type=int, default=8)
    p.add_argument("--duration", type=float, default=20.0)
    a = p.parse_args()
    fmus = fmpy_master.fmu_paths(a.fmu_dir)
    cases = campaign.grid(a.runs, duration=a.duration)
    campaign.prepare(fmus)  # extracted before the clock, as in a worker's child
    clock = time.perf_counter()
    child = isolated_run.RunProcess(fmus)
    start = time.perf_counter() - clock
    in_process, isolated = [], []
    try:
        for i, c in enumerate(cases):  # in turn, so that a change of the load hits both
            clock = time.perf_counter()
            campaign.run_case(fmus, c)
            in_process.append(time.perf_counter() - clock)
            clock = time.perf_counter()
            outcome = child.run(i, c, timeout=600.0)
            isolated.append(time.perf_counter() - clock)
            assert outcome["status"] == "ok", outcome
    finally:
        child.close()
    a_, b_ = statistics.median(in_process), statistics.median(isolated)
    print(f"{a.runs} runs of {a.duration:g} s: child start {start:.2f} s; one run (median)"
          f" {a_:.3f} s in this process, {b_:.3f} s in the child ({b_ - a_:+.3f} s,"
          f" {100 * (b_ - a_) / a_:+.1f} %)")


if __name__ == "__main__":
    main()
