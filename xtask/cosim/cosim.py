#!/usr/bin/env python3
"""The closed loop: rotorcraft + autopilot + Dryden turbulence, run by `cargo xtask cosim`.

    cosim.py --fmu-dir target/fmu --out target/cosim             # the loop and report.md
    cosim.py --fmu-dir target/fmu --out target/cosim --campaign [--runs N] [--workers 1,2]
             [--scheduler ADDRESS] [--duration S] [--store PATH | --resume [PATH]]
             [--new-store] [--run-timeout S] [--retries N]       # the Dask campaign

The loop: the AW09 trimmed at 60 kt and in hover, moderate turbulence (W20 = 30 kt), 60 s,
real blades (N_V = 0) against N_V = N = 5, closed by the autopilot, and the same runs open
(the autopilot's outputs not connected). It writes ClosedLoop.ssp and OspSystemStructure.xml,
runs the loop with the fmpy master (the reference), runs the system files with libcosim, tries
fmpy's own SSP simulation, and writes report.md with its PNG figures. The campaign runs seeds
x speeds x N_V on Dask into its results store (run by run, resumable: docs/campaigns.md) and
exports campaign/ (runs.csv, conditions.csv, a figure); report.md then shows it too.
"""

import argparse
import json
import pathlib
import subprocess
import sys
import time
import tomllib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import campaign  # noqa: E402
import campaign_runner  # noqa: E402
import campaign_store  # noqa: E402
import figures  # noqa: E402
import fmpy_master  # noqa: E402
import libcosim_runner  # noqa: E402
import loop_definition as loop  # noqa: E402
import metrics  # noqa: E402
import report_md  # noqa: E402
import system_files  # noqa: E402

SPEEDS = [0.0, 60.0]
LIBCOSIM_DURATION = 10.0  # s
DEFAULT_STORE = "campaign/store"  # under --out: target/cosim/campaign/store


def blade_modes(blades):
    return [0, blades]


def loop_cases(duration, blades):
    return [loop.Case(speed_kt=s, n_v=n, duration=duration) for s in SPEEDS
            for n in blade_modes(blades)]


def gust_cases(duration, blades):
    """No turbulence, a side gust from t = 0: the N/rev the blades themselves put into the
    actuators, without the turbulence's broadband content in the band."""
    return [loop.Case(speed_kt=s, n_v=n, duration=duration, w20=0.0,
                      mean_wind_E=loop.SIDE_GUST) for s in SPEEDS for n in blade_modes(blades)]


def run_libcosim(system, case, fmpy_result):
    """libcosim over `system` for LIBCOSIM_DURATION s: what arrived, and against the fmpy
    master's run of the same case."""
    record = {loop.AUTOPILOT: loop.CONTROLS,
              loop.ROTORCRAFT: loop.CONTROLS + loop.WIND + ["theta", "phi", "q"],
              loop.TURBULENCE: loop.WIND}
    clock = time.perf_counter()
    t, d = libcosim_runner.run(system, LIBCOSIM_DURATION, case.step, record)
    wall = time.perf_counter() - clock
    # The rotorcraft's inputs over step k+1 against what was sent at the end of step k.
    arrived = max(float(np.max(np.abs(d[f"autopilot.{n}"][:-1] - d[f"rotorcraft.{n}"][1:])))
                  for n in loop.CONTROLS)
    wind = max(float(np.max(np.abs(d[f"turbulence.{n}"][:-1] - d[f"rotorcraft.{n}"][1:])))
               for n in loop.WIND)
    k = len(t)
    diff = {n: float(np.max(np.abs(d[f"rotorcraft.{n}"] - fmpy_result[f"rotorcraft.{n}"][1:k + 1])))
            for n in ["theta", "phi", "q"]}
    return {"system": pathlib.Path(system).name, "steps": k, "wall_s": wall,
            "max_control_mismatch": arrived, "max_wind_mismatch": wind,
            "max_diff_from_fmpy": diff,
            "rms_theta_deg": metrics.rms(np.degrees(d["rotorcraft.theta"] - d["rotorcraft.theta"][0])),
            "rms_phi_deg": metrics.rms(np.degrees(d["rotorcraft.phi"] - d["rotorcraft.phi"][0]))}


def try_fmpy_ssp(ssp, case):
    """fmpy's own SSP master (fmpy.ssp.simulation.simulate_ssp) on the archive: what it does,
    as it is (it ignores the SSD's parameter bindings) and with the bindings passed to it as
    its `parameter_set` (names prefixed by the component)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(str(ssp), validate=True)
    note = {"schema_valid": True, "components": [c.name for c in ssd.system.elements]}
    bound = ParameterSet(name="bindings", parameters=[])
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                bound.parameters += [Parameter(name=f"{c.name}.{p.name}", type=p.type,
                                               value=p.value) for p in ps.parameters]
    for key, parameter_set in [("plain", None), ("bindings", bound)]:
        try:
            r = simulate_ssp(str(ssp), stop_time=1.0, step_size=case.step,
                             parameter_set=parameter_set)
            names = r.dtype.names
            note[key] = {"ran": True, "rows": len(r),
                         "V_T_end": float(r["rotorcraft.V_T"][-1])
                         if "rotorcraft.V_T" in names else None}
        except Exception as e:  # report what fmpy does with the file
            note[key] = {"ran": False, "error": f"{type(e).__name__}: {e}"}
    return note


def run_loop(fmus, out, duration):
    lp = fmpy_master.Loop(fmus)
    try:
        blades, omega = lp.rotor("aw09")
        cases = loop_cases(duration, blades)
        main_case = cases[[c.speed_kt for c in cases].index(60.0)]  # 60 kt, real blades
        ssp = system_files.write_ssp(fmus, main_case, out / system_files.SSP_NAME)
        osp = system_files.write_osp(fmus, main_case, out)
        print(f"wrote {ssp} and {osp}", flush=True)
        closed, open_ = [], []
        for c in cases:
            for case, bucket in [(c, closed), (c.with_(autopilot=False), open_)]:
                r = lp.run(case)
                bucket.append(r)
                print(f"  {case.label()}: {r.wall_time_s:.1f} s"
                      + (f", failed at {r.failed_at:.2f} s" if r.failed_at is not None else ""),
                      flush=True)
        gusts = []
        for case in gust_cases(duration, blades):
            r = lp.run(case)
            gusts.append(r)
            print(f"  {case.label()}: {r.wall_time_s:.1f} s", flush=True)
        # Hover, N_V = N, altitude hold off: where the hover line of the controls comes from.
        no_alt = lp.run(loop.Case(speed_kt=0.0, n_v=blades, duration=duration,
                                  altitude_hold=False))
        nrev = metrics.nrev_hz(blades, omega)
        figures.errors(closed, out / "attitude_errors.png", ["phi", "theta", "psi"],
                       ["deg"] * 3, "Attitude errors, closed loop, moderate turbulence")
        figures.errors(closed, out / "position_errors.png", ["along", "across", "height"],
                       ["m"] * 3, "Position errors, closed loop (against the trimmed track)")
        figures.errors(open_, out / "open_loop_attitude.png", ["phi", "theta", "psi"],
                       ["deg"] * 3, "Attitude errors without the autopilot (same turbulence)")
        figures.controls(closed, out / "controls.png")
        figures.spectra(closed, out / "spectra.png", nrev,
                        "moderate turbulence (W20 = 30 kt)")
        figures.spectra(gusts, out / "spectra_gust.png", nrev,
                        f"no turbulence, {loop.SIDE_GUST:g} m/s side gust at t = 0")
        fmpy_60 = closed[cases.index(main_case)]
        libcosim = []
        for system in [ssp, osp]:
            try:
                libcosim.append(run_libcosim(system, main_case, fmpy_60))
            except Exception as e:
                libcosim.append({"system": system.name, "error": f"{type(e).__name__}: {e}"})
        data = {
            "blades": blades, "omega": omega, "nrev_hz": nrev, "step": loop.COMM_STEP,
            "duration": duration, "w20": loop.W20_MODERATE, "altitude": loop.TRIM_ALTITUDE,
            "closed": [dict(case=r.case.__dict__, **metrics.summary(r, blades, omega),
                            wall_s=r.wall_time_s) for r in closed],
            "open": [dict(case=r.case.__dict__, **metrics.summary(r, blades, omega),
                          wall_s=r.wall_time_s, error=r.error) for r in open_],
            "gust": [dict(case=r.case.__dict__, **metrics.summary(r, blades, omega),
                          wall_s=r.wall_time_s) for r in gusts],
            "hover_no_altitude_hold": dict(case=no_alt.case.__dict__,
                                           **metrics.summary(no_alt, blades, omega)),
            "libcosim": libcosim,
            "fmpy_ssp": try_fmpy_ssp(ssp, main_case),
        }
    finally:
        lp.close()
    with open(out / "loop.json", "w") as f:
        json.dump(data, f, indent=1)


def project_version():
    """The workspace's version and, where git knows it, the commit: "0.1.0 (3fc84cc)"."""
    root = HERE.parents[1]
    with open(root / "Cargo.toml", "rb") as f:
        version = tomllib.load(f)["package"]["version"]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    return f"{version} ({commit})" if commit else version


def campaign_sessions(store, fmus, cases, info, worker_counts, a, resuming):
    """One session per worker count (or one on the scheduler). The first runs what the store
    does not hold as ok; without --resume each further count runs every case again, to
    measure the scaling (replacing each row by an equal one, checked)."""
    identity = {"project_version": info["project_version"],
                **{k: v for k, v in info["definition"].items() if k.startswith("guid_")}}
    timeout = a.run_timeout if a.run_timeout is not None else 60.0 + 2.0 * a.duration
    for index, workers in enumerate(worker_counts):
        held = store.ok_run_ids()
        todo = [i for i in range(len(cases)) if (index > 0 and not resuming) or i not in held]
        if not todo:
            print(f"  all {len(cases)} runs are held as ok in {store.path}: nothing to run",
                  flush=True)
            continue
        clock = time.perf_counter()
        client, cluster = campaign_runner.connect(workers, a.scheduler, a.connect_timeout)
        try:
            campaign_runner.send_code(client)
            s = campaign_runner.run(store, fmus, cases, todo, client, identity, timeout,
                                    retries=a.retries, startup_s=time.perf_counter() - clock)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        print(f"  {len(todo)} runs on {s['workers']} worker{'s' if s['workers'] != 1 else ''}:"
              f" {s['runs_wall_s']:.1f} s"
              f" (+{s['startup_s']:.1f} s start): {s['ok']} ok, {s['failed']} failed,"
              f" {s['timed_out']} timed out, {s['retried']} retried"
              + (f", {s['reran_differing']} differ from the held rows"
                 if s["reran_differing"] else ""), flush=True)


def run_campaign(fmus, out, a, worker_counts):
    """The campaign into its store (--store, --resume), then the exports and the figure
    from the store. A bad store or scheduler stops it with a one-line error before any run."""
    cases = campaign.grid(a.runs, speeds=SPEEDS, n_vs=(0, 5), duration=a.duration)
    info = campaign_runner.manifest(fmus, cases, project_version())
    resuming = a.resume is not None
    path = pathlib.Path(a.resume or a.store or out / DEFAULT_STORE)
    store = campaign_store.open_store(path, info, resume=resuming, new_store=a.new_store)
    print(f"campaign store {store.path}: {len(cases)} runs", flush=True)
    try:
        campaign_sessions(store, fmus, cases, info, worker_counts, a, resuming)
    except KeyboardInterrupt:
        raise campaign_runner.Interrupted(
            f"interrupted: {len(store.run_files())} of {len(cases)} runs are stored in"
            f" {store.path}; --resume {store.path} runs the rest") from None
    directory = out / "campaign"
    rows = store.rows()
    stats = campaign.statistics(rows)
    campaign.write_tables(rows, stats, directory)
    if any(s["runs"] for s in stats):
        figures.campaign([s for s in stats if s["runs"]], directory / "campaign.png")
    (directory / "store.json").write_text(json.dumps({"store": str(store.path)}) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu-dir", required=True, help="folder with the three FMUs")
    p.add_argument("--out", required=True, help="output folder (report.md, figures, systems)")
    p.add_argument("--duration", type=float, default=60.0, help="s per run (default 60)")
    p.add_argument("--campaign", action="store_true", help="run the Dask campaign")
    p.add_argument("--runs", type=int, default=40, help="campaign runs (default 40)")
    p.add_argument("--workers", default="2",
                   help="LocalCluster worker counts, comma-separated, one campaign each "
                        "(default 2; e.g. 1,2 to measure the scaling)")
    p.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    stores = p.add_mutually_exclusive_group()
    stores.add_argument("--store", default=None,
                        help=f"the campaign's results store (default OUT/{DEFAULT_STORE}); "
                             "an existing store is refused: --resume or --new-store")
    stores.add_argument("--resume", nargs="?", const="", default=None, metavar="STORE",
                        help="continue the campaign in STORE (default OUT/"
                             f"{DEFAULT_STORE}), starting it if new: runs held as ok are "
                             "skipped; another campaign's store is refused")
    p.add_argument("--new-store", action="store_true",
                   help="replace the store's runs (another campaign's, or to start again)")
    p.add_argument("--run-timeout", type=float, default=None,
                   help="s a run may take before it is stored as timed out (default "
                        "60 + 2 x duration)")
    p.add_argument("--retries", type=int, default=2,
                   help="times a run whose process crashed is run again (default 2)")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="s to wait for --scheduler to answer (default 10)")
    a = p.parse_args()
    out = pathlib.Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    fmus = fmpy_master.fmu_paths(a.fmu_dir)
    if a.campaign:
        try:
            workers = [int(w) for w in a.workers.split(",")]
        except ValueError:
            p.error(f"--workers {a.workers!r}: expected counts like 2 or 1,2")
        if a.runs < 1 or any(w < 1 for w in workers):
            p.error("--runs and --workers must be at least 1")
        if a.resume == "":
            a.resume = str(out / DEFAULT_STORE)
        try:
            run_campaign(fmus, out, a, workers if a.scheduler is None else [None])
        except campaign_runner.Interrupted as e:
            print(f"cosim: {e}", file=sys.stderr)
            sys.exit(130)
        except (campaign_runner.CampaignError, campaign_store.StoreError) as e:
            print(f"cosim: {e}", file=sys.stderr)
            sys.exit(2)
    else:
        run_loop(fmus, out, a.duration)
    report = report_md.render(out)
    print(f"wrote {report}")


if __name__ == "__main__":
    main()
