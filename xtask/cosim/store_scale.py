#!/usr/bin/env python3
"""How the results store scales: write N copies of a stored run (fsync and rename each, as a
campaign does), then read the ok run ids (what --resume reads) and every row (what the report
reads), in a temporary store under target/:

    target/venv/bin/python xtask/cosim/store_scale.py target/cosim/campaign/store [--rows 10000]
"""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import campaign_store  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("store", help="a store with at least one run (its first row is copied)")
    p.add_argument("--rows", type=int, default=10000)
    a = p.parse_args()
    row = campaign_store.Store(a.store).rows()[0]
    target = Path(__file__).resolve().parents[2] / "target"
    with tempfile.TemporaryDirectory(dir=target) as tmp:
        store = campaign_store.open_store(Path(tmp) / "store", {"definition": {}})
        clock = time.perf_counter()
        for i in range(a.rows):
            store.write_run(dict(row, run_id=i))
        write = time.perf_counter() - clock
        clock = time.perf_counter()
        assert len(store.ok_run_ids()) == a.rows
        ids = time.perf_counter() - clock
        clock = time.perf_counter()
        assert len(store.rows()) == a.rows
        rows = time.perf_counter() - clock
        size = subprocess.run(["du", "-sh", str(store.runs_dir)], capture_output=True,
                              text=True).stdout.split()[0]
    print(f"{a.rows} runs: written in {write:.1f} s ({1000 * write / a.rows:.2f} ms each),"
          f" ok run ids read in {ids:.1f} s, every row in {rows:.1f} s, {size} on disk")


if __name__ == "__main__":
    main()
