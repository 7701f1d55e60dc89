//! The local directory named by a `file:` resource URI (FMI 2.0 fmuResourceLocation).

use std::path::PathBuf;

/// Decodes `%XX` escapes of a URI path.
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut index = 0;
    while index < bytes.len() {
        if bytes[index] == b'%' {
            let escape = text
                .get(index + 1..index + 3)
                .and_then(|hex| u8::from_str_radix(hex, 16).ok())
                .ok_or_else(|| format!("bad percent escape at byte {index} of {text:?}"))?;
            decoded.push(escape);
            index += 3;
        } else {
            decoded.push(bytes[index]);
            index += 1;
        }
    }
    String::from_utf8(decoded).map_err(|_| format!("{text:?} is not UTF-8 once decoded"))
}

/// The local directory of a `file:` resource URI: `file:///dir`, `file://localhost/dir` or
/// `file:/dir`, with percent-encoding; a trailing slash is accepted.
pub fn resource_directory(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    let path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        let slash = authority_and_path
            .find('/')
            .unwrap_or(authority_and_path.len());
        let (host, path) = authority_and_path.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location {uri:?} names a remote host {host:?}"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location {uri:?} has no absolute path"));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_of_every_form() {
        let expected = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(resource_directory(uri).unwrap(), expected, "{uri}");
        }
        assert!(resource_directory("http://host/x").is_err());
        assert!(resource_directory("file://server/x").is_err());
        assert!(resource_directory("file:///bad%2").is_err());
    }
}
