//! `fmuResourceLocation` (FMI 2.0.4 §2.1.7): a `file:` URI of the unpacked `resources/` folder.
//! Importers write it as `file:/p`, `file://p` (meaning a host-less `file:///p`), `file:///p`
//! or `file://localhost/p`, with or without a trailing slash, percent-encoded.

use std::path::PathBuf;

/// The folder a `file:` URI names, or an error that quotes it.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        match after.find('/') {
            // file:///p, or file://localhost/p
            Some(0) => after,
            Some(i) if &after[..i] == "localhost" => &after[i..],
            None if after == "localhost" => "/",
            // file://p/q written by importers that forget the empty authority
            Some(_) | None => return Ok(PathBuf::from(format!("/{}", decode(after, uri)?))),
        }
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!(
            "fmuResourceLocation \"{uri}\" does not hold an absolute path"
        ));
    }
    Ok(PathBuf::from(decode(path, uri)?))
}

fn decode(s: &str, uri: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" has a bad %-escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let mut s = String::from_utf8(out)
        .map_err(|_| format!("fmuResourceLocation \"{uri}\" is not UTF-8 once decoded"))?;
    while s.len() > 1 && s.ends_with('/') {
        s.pop();
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_form_of_a_file_uri_names_the_same_folder() {
        let want = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:/tmp/my%20fmu/resources",
            "file:/tmp/my%20fmu/resources/",
            "file:///tmp/my%20fmu/resources",
            "file:///tmp/my%20fmu/resources/",
            "file://localhost/tmp/my%20fmu/resources/",
            "file://tmp/my%20fmu/resources",
            "file:///tmp/my fmu/resources",
        ] {
            assert_eq!(resource_path(uri).unwrap(), want, "{uri}");
        }
    }

    #[test]
    fn non_file_uris_and_bad_escapes_are_refused() {
        assert!(resource_path("http://x/y").is_err());
        assert!(resource_path("file:relative/path").is_err());
        assert!(resource_path("file:///a%zz").is_err());
    }
}
