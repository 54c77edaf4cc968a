"""The campaign's results store: a directory of Parquet files, one per run, written as runs finish.

    STORE/campaign.json              what the campaign is (definition, FMU GUIDs): checked on resume
    STORE/runs/run-000042.parquet    run 42: one row (case, status, statistics, wall time, worker)
    STORE/sessions/*.json            one per invocation: workers, runs done, wall time, interrupted

Every file is written under a temporary name (a leading dot) and renamed with `os.replace`, which
is atomic on a POSIX file system: a crash leaves either the old file or the new one, never half of
one, and the reader ignores the dotted names. One file per run makes "every run exactly once" a
property of the names: a rerun (a failed run resumed, or a worker's task that Dask ran twice)
replaces its file. Parquet, not Zarr: a run is a row of mixed types (strings for the status, the
message and the worker, integers, floats), which is what a columnar table holds and what pandas,
polars or DuckDB read from the directory as one dataset; Zarr stores n-dimensional arrays of one
type, so a row would be spread over one array per column and appending rows from many runs means
coordinating chunks.
"""

import json
import os
import time
from pathlib import Path

import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

FORMAT = 1
STATUSES = ("ok", "failed", "timed_out")
# The columns every row has, with their types; the statistics that follow are float64 (bool
# for the flags), and absent (null) in a run that produced none.
FIXED_COLUMNS = {
    "run_id": pa.int64(), "status": pa.string(), "message": pa.string(),
    "attempts": pa.int64(), "worker": pa.string(), "worker_pid": pa.int64(),
    "finished_utc": pa.string(), "wall_s": pa.float64(),
    "aircraft": pa.string(), "speed_kt": pa.float64(), "n_v": pa.int64(), "seed": pa.int64(),
    "duration_s": pa.float64(), "project_version": pa.string(),
    "guid_rotorcraft": pa.string(), "guid_autopilot": pa.string(), "guid_turbulence": pa.string(),
}


class StoreError(Exception):
    """A store that cannot be used: the message is one line naming the path."""


def utc_now():
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def write_atomically(path, data):
    """`data` (bytes) to `path` via a dotted temporary name in the same directory."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _column_type(name, value):
    if name in FIXED_COLUMNS:
        return FIXED_COLUMNS[name]
    if isinstance(value, bool):
        return pa.bool_()
    if value is None or isinstance(value, (int, float)):
        return pa.float64()
    return pa.string()


def row_table(row):
    """One row as a one-row Arrow table with the store's column types."""
    unknown = set(row) - set(FIXED_COLUMNS)
    names = list(FIXED_COLUMNS) + [k for k in row if k in unknown]
    schema = pa.schema([(k, _column_type(k, row.get(k))) for k in names])
    return pa.Table.from_pylist([{k: row.get(k) for k in names}], schema=schema)


def run_file_name(run_id):
    return f"run-{run_id:06d}.parquet"


class Store:
    """An opened store (see `open_store`)."""

    def __init__(self, path, new_manifest=None):
        self.path = Path(path)
        self.runs_dir = self.path / "runs"
        self.sessions_dir = self.path / "sessions"
        self._new_manifest = new_manifest  # written with the first run or session

    def _write_manifest(self):
        self.runs_dir.mkdir(exist_ok=True)
        self.sessions_dir.mkdir(exist_ok=True)
        if self._new_manifest is not None:
            manifest = dict(self._new_manifest, format=FORMAT, created_utc=utc_now())
            write_atomically(self.manifest_path, json.dumps(manifest, indent=1).encode())
            self._new_manifest = None

    @property
    def manifest_path(self):
        return self.path / "campaign.json"

    def manifest(self):
        return json.loads(self.manifest_path.read_text())

    def write_run(self, row):
        """Store one finished run (replacing an earlier record of the same run_id)."""
        if row["status"] not in STATUSES:
            raise ValueError(f"status {row['status']!r} is not one of {STATUSES}")
        self._write_manifest()
        sink = pa.BufferOutputStream()
        pq.write_table(row_table(row), sink)
        write_atomically(self.runs_dir / run_file_name(row["run_id"]), sink.getvalue().to_pybytes())

    def run_files(self):
        return sorted(self.runs_dir.glob("run-*.parquet"))

    def rows(self):
        """Every stored run as a dict, by run_id (columns a row lacks are None)."""
        files = self.run_files()
        if not files:
            return []
        tables = [pq.read_table(f) for f in files]
        return pa.concat_tables(tables, promote_options="default").to_pylist()

    def row(self, run_id):
        """The stored row of one run."""
        return pq.read_table(self.runs_dir / run_file_name(run_id)).to_pylist()[0]

    def ok_run_ids(self):
        """The run_ids held as ok: two columns every file has, read as one dataset (threaded;
        3 times faster than file by file)."""
        files = [str(f) for f in self.run_files()]
        if not files:
            return set()
        table = ds.dataset(files, format="parquet").to_table(columns=["run_id", "status"])
        return {r["run_id"] for r in table.to_pylist() if r["status"] == "ok"}

    def write_session(self, session):
        self._write_manifest()
        name = f"session-{session['started_utc'].replace(':', '')}-{os.getpid()}.json"
        write_atomically(self.sessions_dir / name, json.dumps(session, indent=1).encode())

    def sessions(self):
        return [json.loads(f.read_text()) for f in sorted(self.sessions_dir.glob("session-*.json"))]


def _differences(held, wanted):
    """'key: X there, Y here' for the definition entries that differ."""
    out = []
    for k in sorted(set(held) | set(wanted)):
        if held.get(k) != wanted.get(k):
            out.append(f"{k}: {held.get(k)} there, {wanted.get(k)} here")
    return out


def _check_writable(path):
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / f".probe.{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise StoreError(f"cannot write the store {path}: {e.strerror or e}") from None


def _remove_store_files(store):
    """Delete what a store consists of (and nothing else the directory may hold)."""
    for directory, pattern in [(store.runs_dir, "*.parquet"), (store.runs_dir, ".*.tmp"),
                               (store.sessions_dir, "*.json"), (store.sessions_dir, ".*.tmp")]:
        for f in directory.glob(pattern):
            f.unlink()
    for directory in [store.runs_dir, store.sessions_dir]:
        if directory.is_dir():
            directory.rmdir()
    store.manifest_path.unlink(missing_ok=True)


def open_store(path, manifest, resume=False, new_store=False):
    """The store at `path` for the campaign `manifest` ({"definition": ..., ...}), checked
    before any run starts.

    A new path (or an empty directory) starts the store. An existing store is continued with
    `resume` when its definition is the same (else refused, naming what differs), replaced with
    `new_store`, and refused otherwise (its runs are not overwritten by accident). A new
    store's campaign.json is written with its first run or session: a campaign that stops
    before (e.g. no scheduler answers) leaves no store behind to refuse the next attempt."""
    path = Path(path).resolve()
    store = Store(path)
    if path.exists() and not path.is_dir():
        raise StoreError(f"cannot write the store {path}: it is a file, not a directory")
    held = store.manifest_path.is_file()
    if path.is_dir() and not held and any(path.iterdir()):
        raise StoreError(f"{path} is not empty and holds no campaign store (no campaign.json)")
    _check_writable(path)
    if held:
        try:
            old = store.manifest()
        except (OSError, ValueError) as e:
            raise StoreError(f"{store.manifest_path} cannot be read: {e}") from None
        differences = _differences(old.get("definition", {}), manifest["definition"])
        if new_store:
            _remove_store_files(store)
            held = False
        elif not resume:
            raise StoreError(f"{path} already holds a campaign: --resume {path} continues it,"
                             " --new-store replaces it")
        elif differences:
            raise StoreError(f"{path} holds another campaign ({'; '.join(differences[:2])});"
                             " --new-store replaces it")
    for directory in [store.runs_dir, store.sessions_dir]:
        for tmp in directory.glob(".*.tmp"):  # left by a crash between write and rename
            tmp.unlink()
    if not held:
        store._new_manifest = manifest
    return store
