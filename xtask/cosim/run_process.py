"""The process that runs a Dask worker's closed-loop cases, one at a time (started by
`isolated_run.RunProcess`): an FMU that crashes or hangs takes down this process, not the worker.

Protocol, one JSON object a line: argv[1] is the FMU paths {component: path}; it extracts them
and prints {"ready": pid}; then for each request {"run_id": i, "case": {...}} read from stdin it
prints {"row": {...}} (campaign.run_case's row) or {"error": "..."} (the run raised). It ends
at the end of stdin (its worker closed the pipe) or within a second of its worker's death.
Anything else written to stdout (by the FMUs or the libraries) is sent to stderr, so the
replies stay parseable.

Test-only fault switch: $ROTORCRAFT_CAMPAIGN_FAULTS names a JSON file {"abort": [run ids],
"hang": [run ids]}, read before each run: the named runs call os.abort() (as a crashing FMU
would) or never return. Without the variable (or the file) nothing is injected.
"""

import json
import os
import shutil
import sys
import threading
import time
from pathlib import Path

FAULTS_ENV = "ROTORCRAFT_CAMPAIGN_FAULTS"


def injected_fault(run_id):
    """'abort', 'hang' or None for this run (see the module's docstring)."""
    path = os.environ.get(FAULTS_ENV)
    if not path:
        return None
    try:
        faults = json.loads(Path(path).read_text())
    except FileNotFoundError:
        return None
    return next((kind for kind in ("abort", "hang") if run_id in faults.get(kind, [])), None)


def serve(fmus, requests, replies):
    import campaign
    import loop_definition as loop

    campaign.prepare(fmus)
    replies.write(json.dumps({"ready": os.getpid()}) + "\n")
    replies.flush()
    for line in requests:
        request = json.loads(line)
        fault = injected_fault(request["run_id"])
        if fault == "abort":
            os.abort()
        while fault == "hang":
            time.sleep(3600)
        try:
            reply = {"row": campaign.run_case(fmus, loop.Case(**request["case"]))}
        except Exception as e:  # the run's own error, reported as its result
            reply = {"error": f"{type(e).__name__}: {e}"}
        replies.write(json.dumps(reply) + "\n")
        replies.flush()


def remove_scratch():
    """The directory the worker's RunProcess made for this process (the extracted FMUs, the
    log): removed by this process when its worker is gone or no longer needs it."""
    scratch = os.environ.get("TMPDIR", "")
    if Path(scratch).name.startswith("rotorcraft-run-"):
        shutil.rmtree(scratch, ignore_errors=True)


def exit_with_parent(poll_s=1.0):
    """End this process within `poll_s` of its worker's end, also when it is busy with a run or
    hangs (a worker killed with SIGKILL cannot stop its children)."""
    parent = os.getppid()

    def watch():
        while os.getppid() == parent:
            time.sleep(poll_s)
        remove_scratch()
        os._exit(3)

    threading.Thread(target=watch, daemon=True).start()


def main():
    exit_with_parent()
    replies = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    try:
        serve(json.loads(sys.argv[1]), sys.stdin, replies)
    except BrokenPipeError:  # the worker died during the run: nobody waits for the reply
        remove_scratch()
        os._exit(0)
    remove_scratch()  # the worker closed the pipe: it is ending


if __name__ == "__main__":
    main()
