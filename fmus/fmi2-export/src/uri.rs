//! `fmuResourceLocation` → resource folder.
//!
//! FMI 2.0 passes the location of the unzipped `resources/` folder as a URI (RFC 3986,
//! `file` scheme, RFC 8089). Importers differ in the spelling:
//!
//! | spelling              | seen in                  |
//! |-----------------------|--------------------------|
//! | `file:///p`           | fmpy, libcosim           |
//! | `file:////p`          | OMSimulator              |
//! | `file:/p`             | allowed by the standard  |
//! | `file://localhost/p`  | allowed by the standard  |
//!
//! Rules implemented by [`parse_resource_location`]:
//! - the scheme `file` is matched case-insensitively; any other scheme, a plain path or a
//!   relative reference (`file:p`) is an error;
//! - the authority, if present, must be empty or `localhost` (any case): remote hosts and
//!   UNC shares are errors;
//! - repeated leading slashes of the path collapse to one (`file:////p` → `/p`);
//! - `%XX` escapes are decoded to bytes (either hex case); a malformed escape or a decoded
//!   NUL byte is an error; on Unix the bytes need not be UTF-8, elsewhere they must be;
//! - `?` and `#` are kept as literal path characters (importers build these URIs from
//!   paths and do not add queries or fragments; an unescaped `#` in a folder name then
//!   still works);
//! - trailing slashes are removed (no trailing slash is promised either way), except for
//!   the root `/`;
//! - on Windows `/C:/p` becomes `C:/p`.
//!
//! The caller ([`crate::abi`]) treats a null or empty location as "no resources"
//! (`resource_dir = None`) and an unparsable one as a logged warning plus
//! `resource_dir = None`: the model may not need resources, and refusing to instantiate
//! over a cosmetic URI difference would break otherwise working importers.

use std::fmt;
use std::path::PathBuf;

/// Why a resource location could not be turned into a path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UriError(pub String);

impl fmt::Display for UriError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UriError {}

fn err(uri: &str, why: &str) -> UriError {
    UriError(format!(
        "resource location '{uri}' is not a local file URI: {why}"
    ))
}

/// Parse a `file:` URI into a local folder path (see the module docs for the rules).
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, UriError> {
    let scheme_end = uri.find(':').ok_or_else(|| err(uri, "no scheme"))?;
    if !uri[..scheme_end].eq_ignore_ascii_case("file") {
        return Err(err(uri, "the scheme is not 'file'"));
    }
    let rest = &uri[scheme_end + 1..];
    let path = if let Some(after) = rest.strip_prefix("//") {
        // `file://authority/path`, or `file:////path` (empty authority, path `//path`).
        let (authority, path) = match after.find('/') {
            Some(i) => after.split_at(i),
            None => (after, ""),
        };
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(err(uri, "the host is neither empty nor 'localhost'"));
        }
        if path.is_empty() {
            return Err(err(uri, "the path is empty"));
        }
        path
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(err(uri, "the path is not absolute"));
    };
    // Collapse leading slashes, drop trailing ones.
    let trimmed = path.trim_start_matches('/').trim_end_matches('/');
    let bytes = percent_decode(trimmed).map_err(|why| err(uri, &why))?;
    let mut full = Vec::with_capacity(bytes.len() + 1);
    full.push(b'/');
    full.extend_from_slice(&bytes);
    bytes_to_path(full).map_err(|why| err(uri, &why))
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decode `%XX` escapes.
pub fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hi = b.get(i + 1).copied().and_then(hex);
            let lo = b.get(i + 2).copied().and_then(hex);
            match (hi, lo) {
                (Some(0), Some(0)) => return Err("it contains an escaped NUL (%00)".into()),
                (Some(hi), Some(lo)) => out.push(hi << 4 | lo),
                _ => return Err(format!("malformed percent escape at byte {i}")),
            }
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(unix)]
fn bytes_to_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
}

#[cfg(not(unix))]
fn bytes_to_path(bytes: Vec<u8>) -> Result<PathBuf, String> {
    let s = String::from_utf8(bytes).map_err(|_| "the decoded path is not UTF-8".to_string())?;
    #[cfg(windows)]
    {
        let b = s.as_bytes();
        if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && b[2] == b':' {
            return Ok(PathBuf::from(&s[1..]));
        }
    }
    Ok(PathBuf::from(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(uri: &str) -> PathBuf {
        parse_resource_location(uri).unwrap_or_else(|e| panic!("{uri}: {e}"))
    }

    #[test]
    fn the_four_spellings_agree() {
        for uri in [
            "file:///tmp/fmu/resources",
            "file:////tmp/fmu/resources",
            "file:/tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "file://LOCALHOST/tmp/fmu/resources",
            "FILE:///tmp/fmu/resources",
            "File:/tmp/fmu/resources",
        ] {
            assert_eq!(ok(uri), PathBuf::from("/tmp/fmu/resources"), "{uri}");
        }
    }

    #[test]
    fn trailing_slashes_are_dropped() {
        assert_eq!(ok("file:///tmp/r/"), PathBuf::from("/tmp/r"));
        assert_eq!(ok("file:///tmp/r//"), PathBuf::from("/tmp/r"));
        assert_eq!(ok("file:/tmp/r/"), PathBuf::from("/tmp/r"));
        assert_eq!(ok("file://localhost/tmp/r/"), PathBuf::from("/tmp/r"));
    }

    #[test]
    fn root_stays_root() {
        assert_eq!(ok("file:///"), PathBuf::from("/"));
        assert_eq!(ok("file:/"), PathBuf::from("/"));
        assert_eq!(ok("file://localhost/"), PathBuf::from("/"));
    }

    #[test]
    fn percent_escapes_are_decoded() {
        assert_eq!(ok("file:///tmp/a%20b/res"), PathBuf::from("/tmp/a b/res"));
        assert_eq!(ok("file:///tmp/%7e%7E"), PathBuf::from("/tmp/~~"));
        assert_eq!(ok("file:///tmp/100%25"), PathBuf::from("/tmp/100%"));
        assert_eq!(ok("file:///tmp/a%23b%3Fc"), PathBuf::from("/tmp/a#b?c"));
        // UTF-8 encoded non-ASCII (é = C3 A9).
        assert_eq!(ok("file:///tmp/caf%C3%A9"), PathBuf::from("/tmp/café"));
        // Unescaped non-ASCII passes through.
        assert_eq!(ok("file:///tmp/café"), PathBuf::from("/tmp/café"));
        // An escaped slash is a slash once decoded.
        assert_eq!(ok("file:///tmp%2Fx"), PathBuf::from("/tmp/x"));
    }

    #[test]
    fn literal_query_and_fragment_characters_are_kept() {
        assert_eq!(ok("file:///tmp/a#b"), PathBuf::from("/tmp/a#b"));
        assert_eq!(ok("file:///tmp/a?b"), PathBuf::from("/tmp/a?b"));
    }

    #[cfg(unix)]
    #[test]
    fn non_utf8_bytes_are_allowed_on_unix() {
        use std::os::unix::ffi::OsStrExt;
        let p = ok("file:///tmp/%FF");
        assert_eq!(p.as_os_str().as_bytes(), b"/tmp/\xff");
    }

    #[test]
    fn malformed_locations_are_errors() {
        for uri in [
            "",
            "/tmp/plain/path",
            "tmp/relative",
            "http://example.com/r",
            "file:relative/path",
            "file:",
            "file://",
            "file://localhost",
            "file://server/share/r",
            "file:///tmp/%",
            "file:///tmp/%4",
            "file:///tmp/%zz",
            "file:///tmp/%4g",
            "file:///tmp/%00x",
            "C:\\fmu\\resources",
        ] {
            assert!(parse_resource_location(uri).is_err(), "{uri} should fail");
        }
    }

    #[test]
    fn error_messages_name_the_uri() {
        let e = parse_resource_location("http://x/y").unwrap_err();
        assert!(e.to_string().contains("http://x/y"), "{e}");
    }

    #[test]
    fn percent_decode_unit() {
        assert_eq!(percent_decode("a%41%62").unwrap(), b"aAb");
        assert_eq!(percent_decode("").unwrap(), b"");
        assert!(percent_decode("%").is_err());
        assert!(percent_decode("%%41").is_err());
    }
}
