//! Trim wall time: the virtual-blade trim (N_V = N, 2N, 3N) against the periodic trim of the
//! real blades at the same flight conditions, measured in the same run and printed as ratios.
//!
//! `cargo bench --bench trim` (optional argument: repetitions, default 7). Each entry is the
//! median wall time of the repetitions of `analysis::trim::trim` from the default start,
//! straight and level at 300 m. The periodic trim runs twice: as the seed paper does it (phase
//! adjustment) and as plain Newton on the initial state.

use rotorcraft::analysis::condition::{FlightCondition, KNOT};
use rotorcraft::analysis::trim::{trim, TrimOptions, TrimReport};
use rotorcraft::Model;
use std::time::Instant;

const AIRCRAFT: &[(&str, usize)] = &[("bo105", 4), ("aw09", 5)];
const SPEEDS_KT: &[f64] = &[0.0, 60.0, 120.0];

/// Median wall time (s) of `reps` trims, and the last report.
fn time_trim(
    model: &Model,
    c: &FlightCondition,
    options: &TrimOptions,
    reps: usize,
) -> (f64, TrimReport) {
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let clock = Instant::now();
        let r = trim(model, c, options).unwrap_or_else(|e| panic!("trim failed: {e}"));
        times.push(clock.elapsed().as_secs_f64());
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    (times[reps / 2], last.expect("at least one repetition"))
}

fn main() {
    // `cargo bench` passes `--bench`; the first numeric argument is the repetition count.
    let reps = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(7)
        .max(1);
    println!("Trim wall time, median of {reps} (ms), and periodic / virtual ratios");
    println!(
        "{:<6} {:>4} | {:>22} | {:>22} | {:>14} {:>14} {:>14}",
        "",
        "kt",
        "periodic (paper) ms/it",
        "periodic (plain) ms/it",
        "N_V=N ms/x",
        "N_V=2N ms/x",
        "N_V=3N ms/x"
    );
    let plain = TrimOptions {
        phase_adjustment: false,
        ..TrimOptions::default()
    };
    for &(aircraft, n) in AIRCRAFT {
        let real = Model::load(aircraft, 0).expect("built-in aircraft");
        let virtuals: Vec<Model> = [n, 2 * n, 3 * n]
            .iter()
            .map(|&n_v| Model::load(aircraft, n_v).expect("built-in aircraft"))
            .collect();
        for &kt in SPEEDS_KT {
            let c = FlightCondition::level(kt * KNOT, 300.0);
            let (t_paper, r_paper) = time_trim(&real, &c, &TrimOptions::default(), reps);
            let (t_plain, r_plain) = time_trim(&real, &c, &plain, reps);
            let mut row = format!(
                "{aircraft:<6} {kt:>4.0} | {:>14.2} / {:>5} | {:>14.2} / {:>5} |",
                t_paper * 1e3,
                r_paper.iterations,
                t_plain * 1e3,
                r_plain.iterations
            );
            for model in &virtuals {
                let (t, _) = time_trim(model, &c, &TrimOptions::default(), reps);
                row += &format!(" {:>6.3} / {:>5.0}", t * 1e3, t_paper / t);
            }
            println!("{row}");
        }
    }
    println!("x = periodic (paper) time / virtual time, same run.");
}
