"""The campaign's results store and its faults (issue 26), on a Dask LocalCluster: a worker
killed mid-campaign, a run whose process aborts, a run that hangs, the client interrupted and
resumed, and the refusals. Every test reads the store back run by run and compares each row
with the same case run in this process (the runs are deterministic, so bit for bit).

Short runs (4 s of simulated time, about 0.3 s each); faults are injected with the test-only
switch of xtask/cosim/run_process.py (a JSON file named by $ROTORCRAFT_CAMPAIGN_FAULTS)."""

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "xtask" / "cosim"))
import campaign  # noqa: E402
import campaign_runner  # noqa: E402
import campaign_store  # noqa: E402
import fmpy_master  # noqa: E402
import run_process  # noqa: E402

FMU_DIR = Path(os.environ.get("ROTORCRAFT_FMU", ROOT / "target" / "fmu" / "Rotorcraft.fmu")).parent
COSIM = ROOT / "xtask" / "cosim" / "cosim.py"
RUNS, DURATION = 16, 4.0
# The grid cosim.py makes for --runs 16 --duration 4 (speeds 0 and 60 kt, N_V 0 and 5).
CASES = campaign.grid(RUNS, speeds=(0.0, 60.0), n_vs=(0, 5), duration=DURATION)
TIMEOUT = 30.0  # s per run: far above a run's 0.3 s, also on a loaded machine
HANG_TIMEOUT = 6.0


@pytest.fixture(scope="module")
def fmus():
    return fmpy_master.fmu_paths(FMU_DIR)


@pytest.fixture(scope="module")
def reference(fmus):
    """Each case's row, run in this process."""
    return campaign.run_local(fmus, CASES, progress=False)


@pytest.fixture(scope="module")
def faults(tmp_path_factory):
    """The fault switch's file: write {"abort": [...], "hang": [...]} to inject."""
    path = tmp_path_factory.mktemp("faults") / "faults.json"
    os.environ[run_process.FAULTS_ENV] = str(path)  # before the workers start: they inherit it
    yield path
    del os.environ[run_process.FAULTS_ENV]


@pytest.fixture(scope="module")
def cluster(faults):
    from dask.distributed import LocalCluster

    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                     dashboard_address=None, silence_logs=40)
    yield c
    c.close()


def run_in(store_path, fmus, cluster, faults, inject=None, timeout=TIMEOUT, on_stored=None,
           resume=False):
    """A campaign of CASES on `cluster` into `store_path`, with the faults `inject`."""
    faults.write_text(json.dumps(inject or {}))
    info = campaign_runner.manifest(fmus, CASES, "test")
    store = campaign_store.open_store(store_path, info, resume=resume)
    held = store.ok_run_ids()
    client, _ = campaign_runner.connect(scheduler=cluster.scheduler_address)
    try:
        campaign_runner.send_code(client)
        session = campaign_runner.run(
            store, fmus, CASES, [i for i in range(RUNS) if i not in held], client,
            {"project_version": "test"}, timeout, retries=2, progress=False,
            on_stored=on_stored)
    finally:
        client.close()
    return store, session


def same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a)
                      and math.isnan(b))


def assert_ok_as_in_one_process(row, reference):
    """The stored row is its case, ok, with the statistics of the run in this process."""
    i = row["run_id"]
    assert row["status"] == "ok" and row["message"] is None, row
    expected = reference[i]
    for key, value in expected.items():
        if key != "wall_s":
            assert same(row[key], value), (i, key, row[key], value)
    c = CASES[i]
    assert (row["speed_kt"], row["n_v"], row["seed"], row["duration_s"]) == (
        c.speed_kt, c.n_v, c.seed, c.duration)


def assert_every_run_once(store):
    names = sorted(p.name for p in store.runs_dir.iterdir())
    assert names == [campaign_store.run_file_name(i) for i in range(RUNS)], names
    rows = store.rows()
    assert [r["run_id"] for r in rows] == list(range(RUNS))
    return rows


def test_a_worker_killed_mid_campaign_loses_no_run(fmus, cluster, faults, reference, tmp_path):
    from dask.distributed import Client

    spy = Client(cluster.scheduler_address)
    stored, killed = [], {}

    def kill_a_busy_worker(row):
        stored.append(row["run_id"])
        if killed or len(stored) < 3:
            return
        address, keys = next((w, keys) for w, keys in spy.processing().items() if keys)
        (pid,) = spy.run(os.getpid, workers=[address]).values()
        os.kill(pid, signal.SIGKILL)
        killed.update(pid=pid, stored=len(stored),
                      running=sorted(int(str(k).split("-")[1]) for k in keys))

    try:
        store, session = run_in(tmp_path / "store", fmus, cluster, faults,
                                on_stored=kill_a_busy_worker)
    finally:
        spy.close()
    assert killed and killed["stored"] < RUNS, killed  # mid-campaign
    rows = assert_every_run_once(store)
    for r in rows:
        assert_ok_as_in_one_process(r, reference)
    # What the killed worker was running was run again by another worker.
    for i in killed["running"]:
        assert i not in stored[:killed["stored"]] and rows[i]["worker_pid"] != killed["pid"]
    assert sorted(stored) == list(range(RUNS))  # each stored once
    assert (session["ok"], session["failed"], session["retried"]) == (RUNS, 0, 0)


def test_a_run_whose_process_aborts_is_failed_after_the_retries(fmus, cluster, faults,
                                                                 reference, tmp_path):
    store, session = run_in(tmp_path / "store", fmus, cluster, faults, inject={"abort": [5]})
    rows = assert_every_run_once(store)
    crashed = rows[5]
    assert crashed["status"] == "failed" and crashed["attempts"] == 3, crashed
    assert "SIGABRT" in crashed["message"] and "3 attempts" in crashed["message"], crashed
    assert crashed.get("rms_phi_deg") is None  # no statistics for a run without a result
    for r in rows[:5] + rows[6:]:
        assert_ok_as_in_one_process(r, reference)
    assert (session["ok"], session["failed"], session["retried"]) == (RUNS - 1, 1, 2)


def test_a_hanging_run_is_timed_out(fmus, cluster, faults, reference, tmp_path):
    store, session = run_in(tmp_path / "store", fmus, cluster, faults, inject={"hang": [9]},
                            timeout=HANG_TIMEOUT)
    rows = assert_every_run_once(store)
    hung = rows[9]
    assert hung["status"] == "timed_out" and hung["attempts"] == 1, hung
    assert hung["message"] == f"no result within {HANG_TIMEOUT:g} s"
    assert hung["wall_s"] >= HANG_TIMEOUT
    for r in rows[:9] + rows[10:]:
        assert_ok_as_in_one_process(r, reference)
    assert (session["ok"], session["timed_out"], session["retried"]) == (RUNS - 1, 1, 0)


def cosim(out, *args, env=None):
    return subprocess.Popen(
        [sys.executable, str(COSIM), "--fmu-dir", str(FMU_DIR), "--out", str(out),
         "--campaign", "--runs", str(RUNS), "--duration", f"{DURATION:g}", "--workers", "2",
         *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def test_an_interrupted_campaign_resumes_with_no_run_lost_or_twice(reference, faults,
                                                                   tmp_path):
    store_path, out = tmp_path / "store", tmp_path / "out"
    # The last run hangs, so the campaign is still running when it is interrupted.
    faults.write_text(json.dumps({"hang": [RUNS - 1]}))
    client = cosim(out, "--store", str(store_path))
    runs = store_path / "runs"
    deadline = time.monotonic() + 120
    while len(list(runs.glob("run-*.parquet"))) < 4 and time.monotonic() < deadline:
        assert client.poll() is None, client.communicate()
        time.sleep(0.05)
    client.send_signal(signal.SIGINT)
    stdout, stderr = client.communicate(timeout=60)
    assert client.returncode == 130, stderr
    last = stderr.strip().splitlines()[-1]
    assert last.startswith("cosim: interrupted: ") and f"--resume {store_path}" in last, last
    before = campaign_store.Store(store_path).rows()
    assert 4 <= len(before) < RUNS
    for r in before:
        assert_ok_as_in_one_process(r, reference)
    faults.write_text("{}")
    resumed = cosim(out, "--resume", str(store_path))
    stdout, stderr = resumed.communicate(timeout=300)
    assert resumed.returncode == 0, stderr
    store = campaign_store.Store(store_path)
    rows = assert_every_run_once(store)
    for r in rows:
        assert_ok_as_in_one_process(r, reference)
    # The resumed session ran exactly the runs not stored before (none twice).
    first, second = store.sessions()
    assert first["interrupted"] and not second["interrupted"]
    assert second["runs_to_do"] == second["ok"] == RUNS - len(before)
    # Unchanged where they were: the runs stored before the interruption were not run again.
    for r in before:
        assert rows[r["run_id"]]["finished_utc"] == r["finished_utc"]
        assert rows[r["run_id"]]["worker_pid"] == r["worker_pid"]
    again = cosim(out, "--resume", str(store_path))
    stdout, stderr = again.communicate(timeout=300)
    assert again.returncode == 0, stderr
    assert f"all {RUNS} runs are held as ok in {store_path}: nothing to run" in stdout
    assert len(store.sessions()) == 2


def with_guid(fmu, guid, path):
    """A copy of `fmu` whose modelDescription.xml declares another GUID."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                start = text.index('guid="') + len('guid="')
                data = (text[:start] + guid + text[text.index('"', start):]).encode()
            dst.writestr(item, data)
    return str(path)


def a_stored_store(path, info):
    store = campaign_store.open_store(path, info)
    store.write_run({"run_id": 0, "status": "failed", "message": "test", "aircraft": "aw09"})
    return store


def test_resume_refuses_another_campaign_and_new_store_replaces_it(fmus, tmp_path):
    info = campaign_runner.manifest(fmus, CASES, "test")
    store = a_stored_store(tmp_path / "store", info)
    # Resumed with the same definition: accepted, the run still there.
    assert campaign_store.open_store(store.path, info, resume=True).run_files()
    other = dict(fmus, turbulence=with_guid(fmus["turbulence"], "{0-other}",
                                            tmp_path / "Turbulence.fmu"))
    for changed, named in [
        (campaign_runner.manifest(other, CASES, "test"),
         "guid_turbulence: {be3f864c"),
        (campaign_runner.manifest(fmus, campaign.grid(RUNS, duration=8.0), "test"),
         "durations_s: [4.0] there, [8.0] here"),
    ]:
        with pytest.raises(campaign_store.StoreError) as e:
            campaign_store.open_store(store.path, changed, resume=True)
        message = str(e.value)
        assert "\n" not in message and str(store.path) in message and named in message, message
        assert "--new-store" in message
    with pytest.raises(campaign_store.StoreError, match="already holds a campaign: --resume"):
        campaign_store.open_store(store.path, info)  # not resumed: its runs are not replaced
    replaced = campaign_store.open_store(store.path, changed, new_store=True)
    assert replaced.run_files() == [] and not replaced.manifest_path.exists()


def test_a_store_that_cannot_be_written_is_refused_before_any_run(fmus, tmp_path):
    info = campaign_runner.manifest(fmus, CASES, "test")
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    for path, named in [(blocker, "it is a file"), (blocker / "store", "Not a directory")]:
        with pytest.raises(campaign_store.StoreError) as e:
            campaign_store.open_store(path, info)
        assert str(path) in str(e.value) and named in str(e.value), str(e.value)
    (tmp_path / "user-files").mkdir()
    (tmp_path / "user-files" / "notes.txt").write_text("mine")
    with pytest.raises(campaign_store.StoreError, match="holds no campaign store"):
        campaign_store.open_store(tmp_path / "user-files", info, new_store=True)


def test_a_scheduler_that_does_not_answer_is_one_line_before_any_run(tmp_path):
    address = "tcp://127.0.0.1:9"  # the discard port: nothing listens
    clock = time.monotonic()
    client = cosim(tmp_path / "out", "--scheduler", address, "--connect-timeout", "2",
                   "--store", str(tmp_path / "store"))
    stdout, stderr = client.communicate(timeout=120)
    assert client.returncode == 2
    assert stderr.strip() == f"cosim: no Dask scheduler answers at {address} within 2 s"
    assert time.monotonic() - clock < 60
    assert not (tmp_path / "store" / "campaign.json").exists()  # nothing was started


def test_a_half_written_run_file_does_not_break_the_reader(fmus, tmp_path):
    store = a_stored_store(tmp_path / "store", campaign_runner.manifest(fmus, CASES, "test"))
    tmp = store.runs_dir / f".{campaign_store.run_file_name(1)}.123.tmp"
    tmp.write_bytes(b"PAR1 half a file")  # what a crash between write and rename leaves
    assert [r["run_id"] for r in store.rows()] == [0]
    campaign_store.open_store(store.path, campaign_runner.manifest(fmus, CASES, "test"),
                              resume=True)
    assert not tmp.exists()
    shutil.rmtree(store.path)


def test_a_rerun_is_compared_with_the_held_row_on_the_results_only():
    held = {"run_id": 3, "status": "ok", "worker": "tcp://a", "wall_s": 0.3, "seed": 2,
            "rms_phi_deg": 0.25, "nrev_controls_db": float("nan")}
    again = dict(held, worker="tcp://b", wall_s=0.5, finished_utc="later", attempts=2)
    assert campaign_runner.same_result(held, again)  # execution details and NaN == NaN
    assert not campaign_runner.same_result(held, dict(again, rms_phi_deg=0.25000000000000006))
    assert not campaign_runner.same_result(held, dict(again, seed=3))


def test_the_report_is_computed_from_the_store(tmp_path):
    import report_md

    store = campaign_store.open_store(tmp_path / "store", {"definition": {}})
    case = {"aircraft": "aw09", "speed_kt": 60.0, "n_v": 0, "duration_s": 4.0, "attempts": 1,
            "failed_at": None}
    store.write_run(dict(case, run_id=0, status="ok", seed=1, rms_phi_deg=0.5))
    store.write_run(dict(case, run_id=1, status="failed", seed=2, attempts=3,
                         message="the run's process was killed by SIGABRT (3 attempts)"))
    store.write_run(dict(case, run_id=2, status="timed_out", seed=3,
                         message="no result within 6 s"))
    text = "\n".join(report_md._campaign_section(store, tmp_path / "no.png"))
    assert "(1 ok, 1 failed, 1 timed out;" in text
    assert "| 60 kt, real blades | 1 | 0 / 1 / 1 | 0.50 / 0.50 |" in text
    assert ("| 1 | 60 kt, real blades, seed 2 | failed | 3 | the run's process was killed by"
            " SIGABRT (3 attempts) |") in text
    assert "| 2 | 60 kt, real blades, seed 3 | timed_out | 1 | no result within 6 s |" in text
