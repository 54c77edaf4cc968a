//! `cargo xtask bench-python`: the cost of the Python interfaces in one run
//! (`xtask/bench_python.py`): real-time factors of a 60 s flight at a 0.01 s step through
//! `rotorcraft.simulate` (the package, `python/`), through the FMU driven by fmpy's FMU2Slave
//! (every output read each step) and through JSBSim's Python loop (its ah1s); and the FMU's
//! `fmi2GetReal` of every output right after a step, raw ctypes, in microseconds. With
//! `--before FMU` the same getReal measurement of another build of the FMU, side by side.

use crate::{fmu, run, Ctx};

pub fn run_bench(ctx: &Ctx) -> Result<(), String> {
    let before = match ctx.extra_args.as_slice() {
        [] => None,
        [flag, path] if flag == "--before" => Some(path.clone()),
        other => {
            return Err(format!(
                "bench-python takes [--before FMU], got `{}`",
                other.join(" ")
            ))
        }
    };
    let fmu = fmu::package(ctx)?;
    let (python, _) = crate::wheel::install(ctx)?;
    let fmu = fmu.to_string_lossy().into_owned();
    let mut args = vec!["xtask/bench_python.py", fmu.as_str()];
    if let Some(b) = &before {
        args.push(b);
    }
    run(ctx, &python, &args)
}
