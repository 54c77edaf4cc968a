//! The inflow against NASA Langley's laser-velocimeter measurements (Elliott et al. 1988, Hoad
//! et al. 1989; data/nasa_inflow/README.md): the isolated rotor of
//! data/nasa_inflow/nasa_langley_4blade.toml trimmed to CT = 0.0064 with zero first-harmonic flapping
//! at the reports' tunnel speeds and shaft angles, real blades, time-averaged induced inflow
//! along the longitudinal (psi = 0, 180 deg) and lateral (90, 270 deg) diameters, for
//! Pitt-Peters and the Peters-He wake with few (M = Q = 4, 15 states) and many (M = Q = 8,
//! 45 states) states. Printed: the RMS differences; asserted: the bound from the measurement
//! scatter (below).

use rotorcraft::analysis::isolated_rotor::{run, TunnelCase, TunnelControls};
use rotorcraft::physics::config::{load_rotors, InflowConfig, InflowModelName};
use rotorcraft::BladeMode;

/// (psi deg, r/R, measured lambda_i positive down, standard deviation) of one test case, from
/// the digitized table: the diameters only, r/R <= 1; the digitization slips (a standard
/// deviation of 0.2, ten times every other, and r/R = 0.286 for 0.86) left out.
fn measured(file: &str) -> Vec<(f64, f64, f64, f64)> {
    let path = format!("{}/data/nasa_inflow/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
            let (psi, r, mean, std) = (v[0], v[1], v[2], v[3]);
            let diameter = [0.0, 90.0, 180.0, 270.0].contains(&psi);
            (diameter && (0.2..=1.0).contains(&r) && std < 0.1).then_some((psi, r, -mean, std))
        })
        .collect()
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0.0), |(s, n), x| (s + x * x, n + 1.0));
    (s / n).sqrt()
}

#[test]
fn inflow_against_the_nasa_langley_measurements() {
    let path = format!(
        "{}/data/nasa_inflow/nasa_langley_4blade.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let rotor = &load_rotors(&path).unwrap()[0];
    let models: [(&str, Option<InflowConfig>); 3] = [
        ("Pitt-Peters", None),
        (
            "Peters-He 4,4",
            Some(InflowConfig {
                model: InflowModelName::PetersHe,
                harmonics: Some(4),
                highest_power: Some(4),
            }),
        ),
        (
            "Peters-He 8,8",
            Some(InflowConfig {
                model: InflowModelName::PetersHe,
                harmonics: Some(8),
                highest_power: Some(8),
            }),
        ),
    ];
    for (file, mu, speed, shaft) in [
        ("mu_015.csv", 0.15, 28.50, -3.00),
        ("mu_023.csv", 0.23, 43.86, -3.04),
        ("mu_35.csv", 0.35, 66.75, -5.70),
    ] {
        let data = measured(file);
        let scatter = rms(data.iter().map(|d| d.3));
        let mut line = format!("mu {mu}: measurement scatter (RMS std) {scatter:.4}");
        let mut best = f64::INFINITY;
        for (name, inflow) in &models {
            let case = TunnelCase {
                airspeed: speed,
                shaft_angle: f64::to_radians(shaft),
                omega: 2113.0 * std::f64::consts::PI / 30.0,
                density: 1.225,
                blades: BladeMode::Real,
                inflow: inflow.clone(),
                controls: TunnelControls::TrimCt(0.0064),
                grid_r: vec![],
                grid_psi: vec![],
            };
            // One grid point at a time (the data's points are not a tensor grid): the same
            // trimmed solution, so solve once with every radius and azimuth and pick.
            let mut radii: Vec<f64> = data.iter().map(|d| d.1).collect();
            radii.sort_by(f64::total_cmp);
            radii.dedup();
            let case = TunnelCase {
                grid_r: radii.clone(),
                grid_psi: [0.0, 90.0, 180.0, 270.0].map(f64::to_radians).to_vec(),
                ..case
            };
            let out = run(rotor, &case).unwrap();
            assert!(
                out.converged && (out.ct - 0.0064).abs() < 1e-8,
                "{name} mu {mu}"
            );
            let model_at = |psi: f64, r: f64| {
                out.inflow
                    .iter()
                    .find(|p| (p.psi_deg - psi).abs() < 1e-9 && (p.r_r - r).abs() < 1e-12)
                    .unwrap()
                    .lambda_i
            };
            let e = rms(data.iter().map(|&(psi, r, m, _)| model_at(psi, r) - m));
            let lon = rms(data
                .iter()
                .filter(|d| d.0 == 0.0 || d.0 == 180.0)
                .map(|&(psi, r, m, _)| model_at(psi, r) - m));
            let lat = rms(data
                .iter()
                .filter(|d| d.0 == 90.0 || d.0 == 270.0)
                .map(|&(psi, r, m, _)| model_at(psi, r) - m));
            line += &format!(
                "; {name}: RMS difference {e:.4} (longitudinal {lon:.4}, lateral {lat:.4})"
            );
            best = best.min(e);
        }
        eprintln!("{line}");
        // The bound from the scatter: the best model's RMS difference within twice the
        // measurements' RMS standard deviation at the same points.
        assert!(best < 2.0 * scatter, "{line}");
    }
}
