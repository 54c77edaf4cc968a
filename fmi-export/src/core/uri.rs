//! `fmuResourceLocation` (FMI 2.0: a URI of the unzipped `resources` directory) to a path.
//!
//! File URIs per RFC 8089, with the forms of its Appendix E that importers on Windows pass:
//! a drive letter after the slash (`file:///C:/dir`), the drive letter with `|` instead of `:`
//! (`file:///C|/dir`, E.2.2), the drive letter with no slash (`file:C:/dir`, E.2), and UNC
//! shares as an authority (`file://host/share/dir`, E.3.1) or after four or five slashes
//! (`file:////host/share/dir`, E.3.2). Percent escapes are decoded (RFC 3986 2.1).

use std::path::PathBuf;

/// How a path is spelled on the platform the binary runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathStyle {
    /// Linux and other POSIX systems: `/dir/file`; there are no remote hosts in a path.
    Posix,
    /// Windows: `C:\dir\file`, and UNC shares `\\host\share\file`.
    Windows,
}

impl PathStyle {
    /// The style of the platform this binary was built for.
    pub const NATIVE: PathStyle = if cfg!(windows) {
        PathStyle::Windows
    } else {
        PathStyle::Posix
    };
}

/// The local path of a `file` URI on this platform (see [`file_uri_to_path_in`]).
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    file_uri_to_path_in(uri, PathStyle::NATIVE).map(PathBuf::from)
}

/// The path a `file` URI names on a platform of `style`. A plain absolute path of that platform
/// is accepted as well, since some importers pass one. Errors name the URI and the problem.
///
/// POSIX: `file:///p`, `file:/p`, `file://localhost/p`; a URI with another host is an error.
/// Windows: the drive-letter and UNC forms of the module documentation, `localhost` as the
/// empty host; the result has backslashes (`C:\dir`, `\\host\share\dir`).
pub fn file_uri_to_path_in(uri: &str, style: PathStyle) -> Result<String, String> {
    let Some(rest) = strip_prefix_ignore_case(uri, "file:") else {
        return plain_path(uri, style).ok_or_else(|| {
            format!("fmuResourceLocation \"{uri}\" is not a file URI (expected file:///path)")
        });
    };
    let problem = |what: &str| format!("fmuResourceLocation \"{uri}\" {what}");
    let decode =
        |s: &str| percent_decode(s).map_err(|e| format!("fmuResourceLocation \"{uri}\": {e}"));
    // Split off the authority of `file://authority/path`; `file:/path` and `file:path` have none.
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => {
            let (authority, path) = after.split_at(after.find('/').unwrap_or(after.len()));
            (Some(authority), path)
        }
        None => (None, rest),
    };
    let host = host.filter(|h| !(h.is_empty() || h.eq_ignore_ascii_case("localhost")));
    match style {
        PathStyle::Posix => {
            if let Some(host) = host {
                return Err(problem(&format!(
                    "names the host \"{host}\": only local files are supported"
                )));
            }
            if !path.starts_with('/') {
                return Err(problem("has no absolute path"));
            }
            decode(path)
        }
        PathStyle::Windows => {
            let path = decode(path)?;
            if let Some(host) = host {
                let host = decode(host)?;
                if let Some(drive) = drive_letter(&host) {
                    // `file://C:/dir`: not RFC 8089, but written by some tools; the drive
                    // cannot be a host name (':' and '|' are not allowed in one).
                    return Ok(windows_separators(&format!("{drive}:{path}")));
                }
                return unc(&host, &path).ok_or_else(|| problem("names a host but no share"));
            }
            // `file:////host/share` and `file://///host/share`: UNC after the empty authority.
            if let Some(after) = path.strip_prefix("//") {
                let after = after.strip_prefix('/').unwrap_or(after);
                let (server, share_path) = after.split_at(after.find('/').unwrap_or(after.len()));
                return unc(server, share_path).ok_or_else(|| problem("names a host but no share"));
            }
            let local = path.strip_prefix('/').unwrap_or(&path);
            match drive_letter(local.get(..2).unwrap_or(local)) {
                Some(drive) if local.len() == 2 || local[2..].starts_with('/') => {
                    Ok(windows_separators(&format!("{drive}:{}", &local[2..])))
                }
                _ if path.starts_with('/') => Err(problem(
                    "has no drive letter or share (expected file:///C:/path or file://host/share/path)",
                )),
                _ => Err(problem("has no absolute path")),
            }
        }
    }
}

/// `path` if it is an absolute path of the platform: `/p` (POSIX), `C:\p`, `C:/p` or
/// `\\host\share` (Windows).
fn plain_path(path: &str, style: PathStyle) -> Option<String> {
    let absolute = match style {
        PathStyle::Posix => path.starts_with('/'),
        PathStyle::Windows => {
            path.starts_with(r"\\")
                || (drive_letter(path.get(..2)?).is_some() && path[2..].starts_with(['\\', '/']))
        }
    };
    absolute.then(|| path.to_string())
}

/// The drive letter of `C:` or `C|` (RFC 8089 E.2.2), as written.
fn drive_letter(s: &str) -> Option<char> {
    let mut chars = s.chars();
    match (chars.next(), chars.next(), chars.next()) {
        (Some(d), Some(':' | '|'), None) if d.is_ascii_alphabetic() => Some(d),
        _ => None,
    }
}

/// The UNC path `\\server\share\...` of `server` and `/share/...`, if both are there.
fn unc(server: &str, share_path: &str) -> Option<String> {
    let share = share_path.strip_prefix('/')?;
    (!server.is_empty() && !share.is_empty() && !share.starts_with('/'))
        .then(|| windows_separators(&format!(r"\\{server}\{share}")))
}

fn windows_separators(path: &str) -> String {
    path.replace('/', "\\")
}

fn strip_prefix_ignore_case<'a>(s: &'a str, prefix: &str) -> Option<&'a str> {
    let head = s.get(..prefix.len())?;
    head.eq_ignore_ascii_case(prefix)
        .then(|| &s[prefix.len()..])
}

/// Decode `%XX` escapes; the result must be UTF-8.
fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .filter(|h| h.bytes().all(|b| b.is_ascii_hexdigit()))
                .ok_or_else(|| format!("bad percent escape at byte {i}"))?;
            out.push(u8::from_str_radix(hex, 16).expect("two hex digits"));
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the decoded path is not UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::PathStyle::{Posix, Windows};
    use super::*;

    fn assert_forms(style: PathStyle, expected: &str, uris: &[&str]) {
        for uri in uris {
            assert_eq!(
                file_uri_to_path_in(uri, style).as_deref(),
                Ok(expected),
                "{uri} ({style:?})"
            );
        }
    }

    #[test]
    fn posix_file_uri_forms() {
        assert_forms(
            Posix,
            "/tmp/fmu/resources",
            &[
                "file:///tmp/fmu/resources",
                "file:/tmp/fmu/resources",
                "file://localhost/tmp/fmu/resources",
                "FILE:///tmp/fmu/resources",
                "file://LOCALHOST/tmp/fmu/resources",
                "/tmp/fmu/resources",
            ],
        );
        // A drive letter is an ordinary directory name on POSIX.
        assert_forms(Posix, "/C:/fmu", &["file:///C:/fmu"]);
    }

    #[test]
    fn windows_drive_letter_forms() {
        assert_forms(
            Windows,
            r"C:\Users\me\fmu\resources",
            &[
                "file:///C:/Users/me/fmu/resources",
                "file:/C:/Users/me/fmu/resources",
                "file://localhost/C:/Users/me/fmu/resources",
                "file:C:/Users/me/fmu/resources",
                "file:///C|/Users/me/fmu/resources",
                "file://C:/Users/me/fmu/resources",
                r"C:\Users\me\fmu\resources",
            ],
        );
        assert_forms(Windows, r"C:/x", &["C:/x"]);
        assert_forms(Windows, r"d:\", &["file:///d:/"]);
        assert_forms(Windows, r"d:", &["file:///d:"]);
    }

    #[test]
    fn windows_unc_forms() {
        assert_forms(
            Windows,
            r"\\server\share\fmu\resources",
            &[
                "file://server/share/fmu/resources",
                "file:////server/share/fmu/resources",
                "file://///server/share/fmu/resources",
                r"\\server\share\fmu\resources",
            ],
        );
    }

    #[test]
    fn percent_escapes_are_decoded() {
        assert_forms(
            Posix,
            "/tmp/my dir/été/resources/",
            &["file:///tmp/my%20dir/%C3%A9t%C3%A9/resources/"],
        );
        assert_forms(
            Windows,
            r"C:\Program Files\été\resources",
            &[
                "file:///C:/Program%20Files/%C3%A9t%C3%A9/resources",
                "file:///C%3A/Program%20Files/%C3%A9t%C3%A9/resources",
                "file:///C%7C/Program%20Files/%C3%A9t%C3%A9/resources",
            ],
        );
        assert_forms(Windows, r"\\my server\share", &["file://my%20server/share"]);
    }

    #[test]
    fn native_style_is_the_build_platform() {
        let expected = if cfg!(windows) { r"C:\r" } else { "/C:/r" };
        assert_eq!(
            file_uri_to_path("file:///C:/r").unwrap(),
            PathBuf::from(expected)
        );
    }

    #[test]
    fn bad_uris_are_errors_naming_the_uri_and_the_problem() {
        for (style, uri, problem) in [
            (Posix, "http://example.org/r", "not a file URI"),
            (Windows, "http://example.org/r", "not a file URI"),
            (Posix, "relative/dir", "not a file URI"),
            (Windows, r"relative\dir", "not a file URI"),
            (Windows, "C:relative", "not a file URI"),
            (Posix, "file://server/share/r", "host \"server\""),
            (Posix, "file:///tmp/%zz", "percent"),
            (Windows, "file:///C:/%zz", "percent"),
            (Windows, "file:///C:/%FF", "UTF-8"),
            (Posix, "file:relative", "absolute"),
            (Windows, "file:relative", "absolute"),
            (Windows, "file:///Users/me", "drive letter"),
            (Windows, "file:///CC:/x", "drive letter"),
            (Windows, "file://server", "no share"),
            (Windows, "file://server/", "no share"),
            (Windows, "file:////server", "no share"),
        ] {
            let e = file_uri_to_path_in(uri, style).unwrap_err();
            assert!(
                e.contains(problem) && e.contains(uri),
                "{uri} ({style:?}): {e}"
            );
        }
    }
}
