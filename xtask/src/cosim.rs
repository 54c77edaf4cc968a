//! `cargo xtask cosim`: the closed loop of the rotorcraft, autopilot and turbulence FMUs
//! (issue 15).
//!
//! Packs the FMUs (`cargo xtask fmu`: Rotorcraft.fmu, Autopilot.fmu, Turbulence.fmu in
//! `target/fmu`), makes the Python environment and runs `xtask/cosim/cosim.py`, which writes
//! `target/cosim/report.md` with its figures, `ClosedLoop.ssp` and `OspSystemStructure.xml`.
//! With `--campaign` it runs the Dask Monte Carlo instead, into its results store (by default
//! `target/cosim/campaign/store`, resumable with `--resume`; docs/campaigns.md), and exports
//! `target/cosim/campaign/` (the report then shows it too).

use crate::{fmu, python, run, Ctx};

/// Where the report goes, relative to the workspace root.
pub const OUT_DIR: &str = "target/cosim";
/// The FMUs the loop needs, in `target/fmu`.
pub const FMUS: [&str; 3] = ["Rotorcraft.fmu", "Autopilot.fmu", "Turbulence.fmu"];

/// The options of `cargo xtask cosim`, checked here so that a typo fails before the build.
#[derive(Debug, PartialEq)]
pub struct Options {
    pub campaign: bool,
    /// Arguments for cosim.py after `--fmu-dir` and `--out`.
    pub forwarded: Vec<String>,
}

/// The campaign's options: those that take a value, then the flags.
const CAMPAIGN_VALUES: [&str; 7] = [
    "--runs",
    "--workers",
    "--scheduler",
    "--store",
    "--run-timeout",
    "--retries",
    "--connect-timeout",
];
const CAMPAIGN_FLAGS: [&str; 2] = ["--resume", "--new-store"];

/// `[--campaign [--runs N] [--workers N[,N...]] [--scheduler ADDRESS] [--store PATH |
/// --resume [PATH]] [--new-store] [--run-timeout S] [--retries N] [--connect-timeout S]]
/// [--duration S]`.
pub fn parse(args: &[String]) -> Result<Options, String> {
    let mut campaign = false;
    let mut forwarded = Vec::new();
    let mut it = args.iter().peekable();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--campaign" | "--new-store" => {
                campaign |= a == "--campaign";
                forwarded.push(a.clone());
            }
            "--resume" => {
                // The store is optional: `--resume` alone continues the default store.
                forwarded.push(a.clone());
                if let Some(path) = it.next_if(|v| !v.starts_with("--")) {
                    forwarded.push(path.clone());
                }
            }
            v if CAMPAIGN_VALUES.contains(&v) || v == "--duration" => {
                let value = it
                    .next()
                    .ok_or_else(|| format!("cosim: `{a}` needs a value"))?;
                check_value(a, value)?;
                forwarded.push(a.clone());
                forwarded.push(value.clone());
            }
            other => {
                return Err(format!(
                    "cosim: unknown argument `{other}` (expected --campaign, --runs N, \
                     --workers N, --scheduler ADDRESS, --store PATH, --resume [PATH], \
                     --new-store, --run-timeout S, --retries N, --connect-timeout S, \
                     --duration S)"
                ))
            }
        }
    }
    if !campaign {
        if let Some(a) = forwarded
            .iter()
            .find(|a| CAMPAIGN_VALUES.contains(&a.as_str()) || CAMPAIGN_FLAGS.contains(&a.as_str()))
        {
            return Err(format!("cosim: `{a}` needs --campaign"));
        }
    }
    Ok(Options {
        campaign,
        forwarded,
    })
}

fn check_value(flag: &str, value: &str) -> Result<(), String> {
    let positive_int = |v: &str| v.parse::<u32>().is_ok_and(|n| n >= 1);
    let positive_s = |v: &str| v.parse::<f64>().is_ok_and(|s| s.is_finite() && s > 0.0);
    let ok = match flag {
        "--runs" => positive_int(value),
        "--workers" => value.split(',').all(positive_int),
        "--duration" => value
            .parse::<f64>()
            .is_ok_and(|d| d.is_finite() && d >= 4.0),
        "--run-timeout" | "--connect-timeout" => positive_s(value),
        "--retries" => value.parse::<u32>().is_ok(),
        _ => !value.is_empty() && !value.starts_with("--"),
    };
    if ok {
        Ok(())
    } else {
        let limit = match flag {
            "--runs" => "an integer >= 1",
            "--workers" => "integers >= 1, comma-separated",
            "--duration" => "seconds >= 4 (one spectrum segment)",
            "--run-timeout" | "--connect-timeout" => "seconds > 0",
            "--retries" => "an integer >= 0",
            "--store" => "a path",
            _ => "an address",
        };
        Err(format!("cosim: `{flag} {value}`: expected {limit}"))
    }
}

pub fn run_cosim(ctx: &Ctx) -> Result<(), String> {
    let options = parse(&ctx.extra_args)?;
    fmu::package(ctx)?;
    let dir = ctx.root.join("target").join("fmu");
    for f in FMUS {
        if !dir.join(f).is_file() {
            return Err(format!(
                "{} is missing after `cargo xtask fmu`",
                dir.join(f).display()
            ));
        }
    }
    let python = python::ensure_venv(ctx)?.into_os_string();
    let out = ctx.root.join(OUT_DIR);
    let (dir, out) = (dir.display().to_string(), out.display().to_string());
    let mut args = vec!["xtask/cosim/cosim.py", "--fmu-dir", &dir, "--out", &out];
    args.extend(options.forwarded.iter().map(String::as_str));
    run(ctx, &python, &args)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resume_takes_an_optional_store() {
        let o = parse(&args(&["--campaign", "--resume", "--runs", "4"])).unwrap();
        assert_eq!(
            o.forwarded,
            args(&["--campaign", "--resume", "--runs", "4"])
        );
        let o = parse(&args(&["--campaign", "--resume", "/s", "--new-store"])).unwrap();
        assert_eq!(
            o.forwarded,
            args(&["--campaign", "--resume", "/s", "--new-store"])
        );
        let o = parse(&args(&["--campaign", "--store", "/s", "--retries", "0"])).unwrap();
        assert_eq!(
            o.forwarded,
            args(&["--campaign", "--store", "/s", "--retries", "0"])
        );
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn the_loop_takes_no_campaign_options() {
        assert_eq!(
            parse(&[]).unwrap(),
            Options {
                campaign: false,
                forwarded: vec![]
            }
        );
        let e = parse(&args(&["--runs", "10"])).unwrap_err();
        assert!(e.contains("`--runs` needs --campaign"), "{e}");
    }

    #[test]
    fn campaign_options_are_forwarded_and_checked() {
        let o = parse(&args(&["--campaign", "--runs", "20", "--workers", "1,2"])).unwrap();
        assert!(o.campaign);
        assert_eq!(
            o.forwarded,
            args(&["--campaign", "--runs", "20", "--workers", "1,2"])
        );
        for (bad, names) in [
            (vec!["--campaign", "--runs", "0"], "--runs 0"),
            (vec!["--campaign", "--workers", "1,x"], "--workers 1,x"),
            (vec!["--duration", "1"], "--duration 1"),
            (vec!["--campaign", "--runs"], "`--runs` needs a value"),
            (vec!["--seeds", "3"], "unknown argument `--seeds`"),
            (vec!["--campaign", "--retries", "-1"], "--retries -1"),
            (vec!["--campaign", "--run-timeout", "0"], "--run-timeout 0"),
            (
                vec!["--campaign", "--store", "--resume"],
                "--store --resume",
            ),
            (vec!["--resume"], "`--resume` needs --campaign"),
            (vec!["--new-store"], "`--new-store` needs --campaign"),
        ] {
            let e = parse(&args(&bad)).unwrap_err();
            assert!(e.contains(names), "{e}");
        }
    }
}
