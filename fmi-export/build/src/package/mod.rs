//! Packing an FMU (feature `package`): reading the model description (FMI 2.0 or 3.0), the
//! FMI 3.0 description from the FMI 2.0 one ([`fmi3`]), the documentation page with its
//! variable table, the exported-symbol check of the binary, the archive layout ([`Archive`])
//! and the zip file itself.

pub mod fmi3;

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// One variable, as the documentation shows it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DocVariable {
    /// `name`.
    pub name: String,
    /// `valueReference`, as written.
    pub value_reference: String,
    /// `causality` (default `local`).
    pub causality: String,
    /// `variability` (default `continuous`).
    pub variability: String,
    /// The type element (`Real`, `Float64`, `Integer`, ...).
    pub kind: String,
    /// The unit, from the variable or its declared type; empty if none.
    pub unit: String,
    /// The display unit, from the variable or its declared type; empty if none.
    pub display_unit: String,
    /// The start value; empty if none.
    pub start: String,
    /// `description`.
    pub description: String,
}

/// What the packaging needs from the model description.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Description {
    /// `modelIdentifier` of `<CoSimulation>`: the name of the binary and of the archive.
    pub model_identifier: String,
    /// `modelName`.
    pub model_name: String,
    /// `description` of `<fmiModelDescription>`.
    pub description: String,
    /// `guid` (FMI 2.0) or `instantiationToken` (FMI 3.0).
    pub guid: String,
    /// The variables, in XML order.
    pub variables: Vec<DocVariable>,
}

fn attr(e: &BytesStart<'_>, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|err| format!("bad attribute: {err}"))?;
        if a.key.as_ref() == key.as_bytes() {
            let v = a
                .unescape_value()
                .map_err(|err| format!("bad value of {key}: {err}"))?;
            return Ok(Some(v.into_owned()));
        }
    }
    Ok(None)
}

/// Read the parts of the model description (FMI 2.0 or the generated FMI 3.0 one) the package
/// and its documentation need (the build script has checked the FMI 2.0 file when the binary
/// was built, see [`crate::model_description`]).
pub fn read_description(xml: &str) -> Result<Description, String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut d = Description::default();
    // SimpleType name -> (unit, displayUnit).
    let mut types: BTreeMap<String, (String, String)> = BTreeMap::new();
    let mut simple_type = String::new();
    let mut path: Vec<Vec<u8>> = Vec::new();
    loop {
        let (e, empty) = match reader.read_event() {
            Ok(Event::Start(e)) => (e, false),
            Ok(Event::Empty(e)) => (e, true),
            Ok(Event::End(_)) => {
                path.pop();
                continue;
            }
            Ok(Event::Eof) => break,
            Ok(_) => continue,
            Err(e) => return Err(format!("not well formed: {e}")),
        };
        let get = |k: &str| attr(&e, k).map(Option::unwrap_or_default);
        let parent = path.last().map(Vec::as_slice).unwrap_or(b"");
        let name = e.name().as_ref().to_vec();
        // An FMI 2.0 <ScalarVariable>'s attributes, or an FMI 3.0 variable element's.
        let new_variable = |d: &mut Description| -> Result<(), String> {
            d.variables.push(DocVariable {
                name: get("name")?,
                value_reference: get("valueReference")?,
                causality: attr(&e, "causality")?.unwrap_or_else(|| "local".into()),
                variability: attr(&e, "variability")?.unwrap_or_else(|| "continuous".into()),
                description: get("description")?,
                ..Default::default()
            });
            Ok(())
        };
        // The type attributes of the last variable.
        let typed = |d: &mut Description, kind: &[u8]| -> Result<(), String> {
            let declared = types
                .get(&get("declaredType")?)
                .cloned()
                .unwrap_or_default();
            let v = d.variables.last_mut().expect("inside a variable");
            v.kind = String::from_utf8_lossy(kind).into_owned();
            v.unit = attr(&e, "unit")?.unwrap_or(declared.0);
            v.display_unit = attr(&e, "displayUnit")?.unwrap_or(declared.1);
            v.start = get("start")?;
            Ok(())
        };
        match (parent, name.as_slice()) {
            (b"", b"fmiModelDescription") => {
                d.model_name = get("modelName")?;
                d.description = get("description")?;
                d.guid = match attr(&e, "guid")? {
                    Some(g) => g,
                    None => get("instantiationToken")?,
                };
            }
            (b"fmiModelDescription", b"CoSimulation") => {
                d.model_identifier = get("modelIdentifier")?
            }
            (b"TypeDefinitions", b"SimpleType") => simple_type = get("name")?,
            (b"SimpleType", b"Real") => {
                types.insert(simple_type.clone(), (get("unit")?, get("displayUnit")?));
            }
            (b"TypeDefinitions", b"Float64Type") => {
                types.insert(get("name")?, (get("unit")?, get("displayUnit")?));
            }
            (b"ModelVariables", b"ScalarVariable") => new_variable(&mut d)?,
            (b"ScalarVariable", kind @ (b"Real" | b"Integer" | b"Boolean" | b"String")) => {
                typed(&mut d, kind)?
            }
            (b"ModelVariables", kind @ (b"Float64" | b"Int32" | b"Boolean" | b"String")) => {
                new_variable(&mut d)?;
                typed(&mut d, kind)?;
            }
            (b"String", b"Start") => {
                if let Some(v) = d.variables.last_mut() {
                    v.start = get("value")?;
                }
            }
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    if d.model_identifier.is_empty() {
        return Err("no <CoSimulation modelIdentifier=...>".into());
    }
    Ok(d)
}

/// `s` with `&`, `<`, `>` and `"` escaped for HTML text and attribute values.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The rows of the variable table of a documentation page.
fn variable_rows(d: &Description) -> String {
    let mut rows = String::new();
    for v in &d.variables {
        let unit = match (v.unit.as_str(), v.display_unit.as_str()) {
            ("", _) => String::new(),
            (u, "") => u.to_string(),
            (u, du) => format!("{u} (display {du})"),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            html_escape(&v.value_reference),
            html_escape(&v.causality),
            html_escape(&v.variability),
            html_escape(&v.kind),
            html_escape(&unit),
            html_escape(&v.start),
            html_escape(&v.description),
        ));
    }
    rows
}

/// `documentation/index.html` of an FMU: its name, `intro` (HTML: what it is and
/// how to use it) and the table of its variables.
pub fn documentation_page(d: &Description, intro: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{name}</title>
<style>
body {{ font-family: sans-serif; max-width: 75em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 90%; }}
td, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; text-align: left; }}
pre {{ background: #f4f4f4; padding: 0.8em; }}
</style>
</head>
<body>
<h1>{name}</h1>
{intro}<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        name = html_escape(&d.model_name),
        rows = variable_rows(d),
    )
}

/// The files of the archive: (name in the archive, contents, unix mode).
pub type Entry = (String, Vec<u8>, u32);

/// Write `entries` as a zip: deflate, no zip64, fixed (1980) timestamps.
pub fn write_zip(path: &Path, entries: &[Entry]) -> Result<(), String> {
    let file = std::fs::File::create(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, data, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .large_file(false)
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("{}: cannot write {name}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: cannot finish the archive: {e}", path.display()))?;
    Ok(())
}

/// The dynamic symbols the library defines, by `nm -D --defined-only`; every one must be a
/// function of FMI version `prefix` ("fmi2", "fmi3"). A missing library, or one nm cannot read,
/// is an error; without nm the check is skipped with a message. rustc's cdylib exports only the
/// `#[no_mangle]` entry points (the exact sets are for the FMU's own tests to check).
pub fn check_exports(library: &Path, prefix: &str) -> Result<(), String> {
    if !library.is_file() {
        return Err(format!("{} is missing: build it first", library.display()));
    }
    let out = match Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library)
        .output()
    {
        Ok(o) if o.status.success() => o,
        Ok(o) => {
            return Err(format!(
                "{}: nm cannot read its symbols: {}",
                library.display(),
                String::from_utf8_lossy(&o.stderr).trim()
            ))
        }
        Err(_) => {
            eprintln!("nm not available, exported symbols not checked");
            return Ok(());
        }
    };
    let text = String::from_utf8_lossy(&out.stdout);
    let symbols: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .collect();
    let foreign: Vec<&&str> = symbols.iter().filter(|s| !s.starts_with(prefix)).collect();
    if !foreign.is_empty() {
        return Err(format!(
            "{} exports symbols that are not {prefix} functions: {foreign:?}",
            library.display()
        ));
    }
    eprintln!(
        "{} exports {} {prefix} functions",
        library.display(),
        symbols.len()
    );
    Ok(())
}

/// Write `entries` as `<out_dir>/<model_identifier>.fmu`; the archive's path.
pub fn write_fmu(
    out_dir: &Path,
    model_identifier: &str,
    entries: &[Entry],
) -> Result<PathBuf, String> {
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let fmu = out_dir.join(format!("{model_identifier}.fmu"));
    write_zip(&fmu, entries)?;
    eprintln!("wrote {}", fmu.display());
    Ok(fmu)
}

/// The FMI version of a binary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0.
    V2,
    /// FMI 3.0.
    V3,
}

impl FmiVersion {
    /// The prefix of every function the binary exports: `fmi2` or `fmi3`.
    pub fn prefix(self) -> &'static str {
        match self {
            FmiVersion::V2 => "fmi2",
            FmiVersion::V3 => "fmi3",
        }
    }

    /// The directory under `binaries/` of an x86-64 Linux binary: `linux64` (FMI 2.0) or
    /// `x86_64-linux` (FMI 3.0).
    pub fn linux_platform(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }
}

/// The layout of an FMU archive: `modelDescription.xml` at the root, the binary as
/// `binaries/<platform>/<modelIdentifier>.so`, then `resources/...` and
/// `documentation/index.html` in the order they are added.
#[derive(Debug, Clone)]
pub struct Archive {
    /// The model identifier: the name of the binary in the archive and of the `.fmu`.
    pub model_identifier: String,
    /// The files so far, in archive order.
    pub entries: Vec<Entry>,
}

impl Archive {
    /// An archive of the description `xml` and the x86-64 Linux binary `library` of FMI
    /// version `version`, after [`check_exports`] on it; `source` names the description in
    /// errors.
    pub fn new(
        xml: &str,
        source: &str,
        library: &Path,
        version: FmiVersion,
    ) -> Result<Archive, String> {
        let d = read_description(xml).map_err(|e| format!("{source}: {e}"))?;
        check_exports(library, version.prefix())?;
        let binary = std::fs::read(library)
            .map_err(|e| format!("cannot read {}: {e}", library.display()))?;
        Ok(Archive {
            entries: vec![
                (
                    "modelDescription.xml".into(),
                    xml.as_bytes().to_vec(),
                    0o644,
                ),
                (
                    format!(
                        "binaries/{}/{}.so",
                        version.linux_platform(),
                        d.model_identifier
                    ),
                    binary,
                    0o755,
                ),
            ],
            model_identifier: d.model_identifier,
        })
    }

    /// Add the binary of another platform, `binaries/<folder>/<file>` (e.g. `win64`,
    /// `Model.dll`), after the binaries already in the archive. Its exported functions are the
    /// caller's to check: [`check_exports`] reads only the build machine's own format.
    pub fn binary(mut self, folder: &str, file: &str, data: Vec<u8>) -> Archive {
        let at = self
            .entries
            .iter()
            .rposition(|(name, _, _)| name.starts_with("binaries/"))
            .map_or(self.entries.len(), |i| i + 1);
        self.entries
            .insert(at, (format!("binaries/{folder}/{file}"), data, 0o755));
        self
    }

    /// Add `resources/<path>`.
    pub fn resource(mut self, path: &str, data: Vec<u8>) -> Archive {
        self.entries
            .push((format!("resources/{path}"), data, 0o644));
        self
    }

    /// Add `documentation/index.html` (e.g. from [`documentation_page`]).
    pub fn documentation(mut self, html: String) -> Archive {
        self.entries
            .push(("documentation/index.html".into(), html.into_bytes(), 0o644));
        self
    }

    /// Write `<out_dir>/<modelIdentifier>.fmu`; its path.
    pub fn write(&self, out_dir: &Path) -> Result<PathBuf, String> {
        write_fmu(out_dir, &self.model_identifier, &self.entries)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_library_that_is_missing_or_not_one_is_an_error() {
        let dir = std::env::temp_dir().join(format!("fmi-export-nm-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let missing = dir.join("libnone.so");
        let e = check_exports(&missing, "fmi2").unwrap_err();
        assert!(e.contains("is missing"), "{e}");
        let text = dir.join("libtext.so");
        std::fs::write(&text, "not an ELF file").unwrap();
        if Command::new("nm").arg("--version").output().is_ok() {
            let e = Archive::new("<x/>", "x.xml", &text, FmiVersion::V2).unwrap_err();
            assert!(e.contains("no <CoSimulation"), "the description first: {e}");
            let e = check_exports(&text, "fmi2").unwrap_err();
            assert!(e.contains("nm cannot read its symbols"), "{e}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The check rejects a real shared library with other symbols: this process's libc.
    #[test]
    fn a_library_with_other_symbols_is_rejected() {
        let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
        let libc = maps
            .lines()
            .filter_map(|l| l.split_whitespace().nth(5))
            .find(|p| p.contains("libc.so"))
            .expect("a dynamically linked test binary maps libc");
        if Command::new("nm").arg("--version").output().is_ok() {
            let e = check_exports(Path::new(libc), "fmi2").unwrap_err();
            assert!(
                e.contains("exports symbols that are not fmi2 functions"),
                "{e}"
            );
            assert!(e.contains("\"malloc@@GLIBC"), "{e}");
        }
    }

    #[test]
    fn the_zip_is_deflated_without_zip64() {
        let dir = std::env::temp_dir().join(format!("xtask-zip-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.fmu");
        let big = vec![b'a'; 100_000];
        write_zip(
            &path,
            &[
                ("a/b.txt".into(), big.clone(), 0o644),
                ("c".into(), b"x".to_vec(), 0o755),
            ],
        )
        .unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.len() < 10_000, "deflated: {} bytes", bytes.len());
        // Neither a zip64 end-of-central-directory record nor its locator.
        for sig in [[0x50, 0x4b, 0x06, 0x06], [0x50, 0x4b, 0x06, 0x07]] {
            assert!(
                !bytes.windows(4).any(|w| w == sig),
                "zip64 signature {sig:x?}"
            );
        }
        let mut archive = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        let f = archive.by_name("a/b.txt").unwrap();
        assert_eq!(f.compression(), CompressionMethod::Deflated);
        assert_eq!(f.size(), big.len() as u64);
        drop(f);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
