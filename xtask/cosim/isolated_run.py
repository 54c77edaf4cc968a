"""The campaign's Dask task: one run in a separate process (`run_process.py`), with a timeout.

A run's FMUs live in a child process of the worker, kept between runs (the FMUs are extracted
once), one per worker thread. If the child dies (an FMU's abort(), a segfault), the task
returns "crashed" and the next run starts a new child; if it gives no answer within the
timeout, the child is killed and the task returns "timed_out". So neither a crashing nor a
hanging FMU takes the worker with it, and a timeout can be enforced at all (a Python thread of
a Dask worker cannot be stopped). The child runs in its own session: a Ctrl-C at the terminal
reaches the client and the workers, not the runs.
"""

import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import asdict
from pathlib import Path

READY_TIMEOUT_S = 300.0  # the child's start: importing fmpy, extracting the three FMUs

_processes = {}  # per worker process: (thread, FMU paths) -> RunProcess


class RunProcess:
    """A child process running cases on request (protocol in `run_process.py`)."""

    def __init__(self, fmus):
        self.directory = tempfile.mkdtemp(prefix="rotorcraft-run-")
        self.log_path = Path(self.directory) / "stderr.log"
        code = str(Path(__file__).resolve().parent)  # this folder, or the workers' code zip
        env = dict(os.environ, TMPDIR=self.directory,
                   PYTHONPATH=os.pathsep.join([code, os.environ.get("PYTHONPATH", "")]))
        with open(self.log_path, "wb") as log:
            self.process = subprocess.Popen(
                [sys.executable, "-c", "import run_process; run_process.main()",
                 json.dumps(fmus)],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=log, env=env,
                start_new_session=True, bufsize=0)
        self._buffer = b""
        try:
            self._reply(READY_TIMEOUT_S)  # {"ready": pid}
        except EOFError:
            message = self.death()
            self.close()
            raise EOFError(f"{message} before it was ready") from None
        except TimeoutError:
            self.close()
            raise TimeoutError(f"the run's process was not ready within {READY_TIMEOUT_S:g} s")

    def _reply(self, timeout):
        """The next reply; EOFError if the child died, TimeoutError after `timeout` s."""
        fd = self.process.stdout.fileno()
        deadline = time.monotonic() + timeout
        while b"\n" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError
            readable, _, _ = select.select([fd], [], [], remaining)
            if readable:
                chunk = os.read(fd, 1 << 16)
                if not chunk:
                    raise EOFError
                self._buffer += chunk
        line, _, self._buffer = self._buffer.partition(b"\n")
        return json.loads(line)

    def run(self, run_id, case, timeout):
        """{"status": "ok", "row": ...} or {"status": "failed" | "crashed" | "timed_out",
        "message": ...}."""
        try:
            self.process.stdin.write((json.dumps({"run_id": run_id, "case": asdict(case)})
                                      + "\n").encode())
            reply = self._reply(timeout)
        except TimeoutError:
            return {"status": "timed_out", "message": f"no result within {timeout:g} s"}
        except (EOFError, BrokenPipeError):
            return {"status": "crashed", "message": self.death()}
        if "error" in reply:
            return {"status": "failed", "message": reply["error"]}
        return {"status": "ok", "row": reply["row"]}

    def death(self):
        """What became of the dead child: its signal or exit code and its last stderr line."""
        try:
            code = self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:  # closed its output but lives on
            self.process.kill()
            code = self.process.wait()
        cause = (f"killed by {signal.Signals(-code).name}" if code < 0
                 else f"exited with code {code}")
        last = [line for line in self.log_path.read_text(errors="replace").splitlines() if line]
        return f"the run's process was {cause}" + (f" ({last[-1][:200]})" if last else "")

    def close(self):
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait()
        self.process.stdin.close()
        self.process.stdout.close()
        shutil.rmtree(self.directory, ignore_errors=True)


def _worker():
    """(address, pid) of the Dask worker running this task ("local" outside Dask)."""
    try:
        from distributed import get_worker

        return get_worker().address, os.getpid()
    except (ImportError, ValueError):
        return "local", os.getpid()


def run_isolated(fmus, run_id, case, timeout):
    """The Dask task: one run in this worker's child process; the outcome (see
    `RunProcess.run`) with the worker, the child's pid and the wall time of the request."""
    key = (threading.get_ident(), tuple(sorted(fmus.items())))
    clock = time.perf_counter()
    process = _processes.get(key)
    if process is None:
        try:
            process = _processes[key] = RunProcess(fmus)
        except (EOFError, TimeoutError) as e:
            outcome = {"status": "crashed", "message": str(e)}
    if process is not None:
        clock = time.perf_counter()
        outcome = process.run(run_id, case, timeout)
        if outcome["status"] in ("crashed", "timed_out"):
            process.close()
            del _processes[key]
    outcome["wall_s"] = time.perf_counter() - clock
    outcome["worker"], outcome["worker_pid"] = _worker()
    return outcome
