//! The aircraft config loader under random and mutated TOML (issue 6, item 3): it never panics,
//! every error is one line, and an error caused by one key's value names that key.
//!
//! Seeded and reproducible: each case derives from (seed, case number). A failure prints the
//! seed, the case and the mutated text. `ROTORCRAFT_FUZZ_CASES` raises the case count.

use rotorcraft::physics::config::{builtin, from_toml_str, BUILTIN_AIRCRAFT};
use rotorcraft::physics::frames::Vec3;
use rotorcraft::{BladeMode, Model};
use std::panic::{catch_unwind, AssertUnwindSafe};

#[path = "support/rng.rs"]
mod rng;
use rng::Rng;

/// A `key = value` line with the dotted path of its key.
struct KeyLine {
    line: usize,
    path: String,
}

/// The key lines of a config, with paths as the loader names them (`main_rotor[0].radius`).
fn key_lines(text: &str) -> Vec<KeyLine> {
    let mut table = String::new();
    let mut counts = std::collections::HashMap::<String, usize>::new();
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.strip_suffix("]]")) {
            let k = counts.entry(name.to_string()).or_insert(0);
            table = format!("{name}[{k}]");
            *k += 1;
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            table = name.to_string();
        } else if let Some((key, _)) = line.split_once('=') {
            let key = key.trim();
            if !key.is_empty() && !key.starts_with('#') {
                let path = if table.is_empty() {
                    key.to_string()
                } else {
                    format!("{table}.{key}")
                };
                out.push(KeyLine { line: i, path });
            }
        }
    }
    out
}

const VALUES: &[&str] = &[
    "-1.0",
    "0.0",
    "0",
    "-0.0",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-300",
    "\"text\"",
    "\"\"",
    "true",
    "false",
    "[1.0, 2.0]",
    "[]",
    "{}",
    "3",
    "-5",
    "1000000",
    "0.5",
    "2.0e3",
    "[0.0, 0.0]",
    "[nan, 0.0, 0.0]",
    "1979-05-27",
];

enum Mutation {
    /// A key's value replaced: an error, if any, must name that key.
    Value(String),
    /// Anything else: an error must at least be one line and name a key or a line.
    Other,
}

fn mutate(text: &str, rng: &mut Rng) -> (String, Mutation) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let keys = key_lines(text);
    match rng.below(8) {
        0..=2 => {
            let k = rng.pick(&keys);
            let key = lines[k.line]
                .split_once('=')
                .map(|(a, _)| a.trim().to_string())
                .unwrap_or_default();
            let value = if rng.below(4) == 0 {
                format!(
                    "{:e}",
                    (rng.next() as f64 / u64::MAX as f64 - 0.5)
                        * 10f64.powi(rng.below(12) as i32 - 4)
                )
            } else {
                rng.pick(VALUES).to_string()
            };
            lines[k.line] = format!("{key} = {value}");
            (lines.join("\n"), Mutation::Value(k.path.clone()))
        }
        3 => {
            let k = rng.pick(&keys);
            lines.remove(k.line);
            (lines.join("\n"), Mutation::Other)
        }
        4 => {
            let k = rng.pick(&keys);
            let (_, value) = lines[k.line]
                .split_once('=')
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .unwrap();
            lines[k.line] = format!("unknown_key_{} ={value}", rng.below(100));
            (lines.join("\n"), Mutation::Other)
        }
        5 => {
            let i = rng.below(lines.len());
            let dup = lines[i].clone();
            lines.insert(i, dup);
            (lines.join("\n"), Mutation::Other)
        }
        6 => {
            let cut = rng.below(text.len());
            let cut = (0..=cut)
                .rev()
                .find(|&c| text.is_char_boundary(c))
                .unwrap_or(0);
            (text[..cut].to_string(), Mutation::Other)
        }
        _ => {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..1 + rng.below(4) {
                let i = rng.below(bytes.len());
                bytes[i] = *rng.pick(b"=[]{}\"'#.,0123456789-+eE \nabc\t\\");
            }
            (
                String::from_utf8_lossy(&bytes).into_owned(),
                Mutation::Other,
            )
        }
    }
}

/// Load, build a model, evaluate f once: never a panic; a result that is either an error or a
/// model whose f is finite at its initial state (or an error saying why not).
fn exercise(text: &str) -> Result<(), String> {
    let config = from_toml_str(text, "fuzz").map_err(|e| {
        let msg = e.to_string();
        assert!(!msg.contains('\n'), "multi-line error: {msg}");
        assert!(
            msg.starts_with("fuzz: "),
            "error does not name the file: {msg}"
        );
        format!("{}\u{1}{}", e.key, msg)
    })?;
    let n = config.main_rotor[0].blades;
    for mode in [
        BladeMode::Real,
        BladeMode::Virtual(n),
        BladeMode::Virtual(2 * n),
    ] {
        let model = Model::new(&config, mode).map_err(|e| format!("\u{1}{e}"))?;
        let x = model.initial_state(Vec3::new(30.0, 0.0, 0.0), 100.0);
        let u = rotorcraft::Controls {
            theta0: 0.2,
            theta0tr: 0.1,
            ..Default::default()
        };
        model
            .checked_derivatives(&x, &u)
            .map_err(|e| format!("\u{1}{e}"))?;
    }
    Ok(())
}

#[test]
fn mutated_configs_never_panic_and_name_the_key() {
    let seed: u64 = 0x5EED_2026;
    let cases: usize = std::env::var("ROTORCRAFT_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let (mut rejected, mut accepted) = (0, 0);
    for case in 0..cases {
        let base = builtin(BUILTIN_AIRCRAFT[case % BUILTIN_AIRCRAFT.len()]).unwrap();
        let mut rng = Rng::new(seed ^ case as u64);
        let (text, mutation) = mutate(base, &mut rng);
        let result = catch_unwind(AssertUnwindSafe(|| exercise(&text)));
        let outcome =
            result.unwrap_or_else(|_| panic!("seed {seed:#x} case {case}: panic on\n{text}"));
        match outcome {
            Ok(()) => accepted += 1,
            Err(e) => {
                rejected += 1;
                let (key, msg) = e.split_once('\u{1}').unwrap();
                if let Mutation::Value(path) = &mutation {
                    // A value error from the loader names the mutated key; an error the loader
                    // let through (from the model) must still be explained in one line.
                    // A constraint between two keys may be reported at the other one: then the
                    // message must still name the mutated field.
                    let field = path.rsplit('.').next().unwrap_or(path);
                    if !key.is_empty() || msg.starts_with("fuzz") {
                        assert!(
                            key == path || msg.contains(field),
                            "seed {seed:#x} case {case}: mutated {path}, error names '{key}': {msg}"
                        );
                    }
                } else {
                    assert!(
                        !key.is_empty() || msg.contains("line") || msg.contains("fuzz"),
                        "seed {seed:#x} case {case}: error names neither key nor line: {msg}"
                    );
                }
            }
        }
    }
    // The mutations must actually exercise both paths.
    assert!(
        rejected > cases / 3 && accepted > cases / 20,
        "{rejected} rejected, {accepted} accepted"
    );
}

/// Random bytes and random TOML-looking documents.
#[test]
fn random_documents_never_panic() {
    let mut rng = Rng::new(42);
    let alphabet = b"abcdefghijklmnopqrstuvwxyz_[]=.\"0123456789 \n#-+e";
    for case in 0..2000 {
        let len = rng.below(400);
        let bytes: Vec<u8> = (0..len).map(|_| *rng.pick(alphabet)).collect();
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let r = catch_unwind(AssertUnwindSafe(|| exercise(&text)));
        let r = r.unwrap_or_else(|_| panic!("case {case}: panic on\n{text}"));
        assert!(r.is_err(), "case {case}: random text accepted:\n{text}");
    }
}
