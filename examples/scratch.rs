use rotorcraft::analysis::condition::{FlightCondition, KNOT};
use rotorcraft::analysis::trim::{trim, TrimOptions};
use rotorcraft::Model;
fn main() {
    for ac in ["bo105", "aw09"] {
        let model = Model::load(ac, 0).unwrap();
        for kt in [0.0, 60.0, 120.0] {
            let r = trim(
                &model,
                &FlightCondition::level(kt * KNOT, 0.0),
                &TrimOptions::default(),
            )
            .unwrap();
            println!(
                "{ac} {kt} it {} res {:.1e} {:.1} ms",
                r.iterations,
                r.residual,
                r.wall_time_s * 1e3
            );
        }
    }
}
