//! Output naming (Triangle's FILE.1.node convention), atomic writes, and JSON for the npm side.

use crustmesh::Triangulation;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The stem Triangle gives its output: `sq.node` -> `sq.1`, `sq.1.node` -> `sq.2`, `pts.txt` ->
/// `pts.1`. The caller adds the extension.
pub fn output_base(input: &Path) -> PathBuf {
    let stem = input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let next = match stem.rsplit_once('.') {
        Some((head, n)) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
            format!("{head}.{}", n.parse::<u64>().map_or(1, |v| v + 1))
        }
        _ => format!("{stem}.1"),
    };
    // `with_extension` on the result must not eat the iteration number: keep a dummy extension.
    input.with_file_name(format!("{next}.out"))
}

/// Writes `bytes` to a temporary file beside `path`, then renames it into place, so readers never
/// see half a file and a failed run leaves the old file (or none).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// `{"triangles": [...], "halfedges": [...], "hull": [...]}`.
pub fn triangulation_json(t: &Triangulation) -> String {
    fn list<T: std::fmt::Display>(out: &mut String, name: &str, values: &[T]) {
        let _ = write!(out, "\"{name}\":[");
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            let _ = write!(out, "{v}");
        }
        out.push(']');
    }
    let mut out = String::with_capacity(8 * (t.triangles.len() * 2 + t.hull.len()) + 64);
    out.push('{');
    list(&mut out, "triangles", &t.triangles);
    out.push(',');
    list(&mut out, "halfedges", &t.halfedges);
    out.push(',');
    list(&mut out, "hull", &t.hull);
    out.push_str("}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_output_names() {
        let node = |p: &str| output_base(Path::new(p)).with_extension("node");
        assert_eq!(node("dir/sq.node"), PathBuf::from("dir/sq.1.node"));
        assert_eq!(node("sq.1.node"), PathBuf::from("sq.2.node"));
        assert_eq!(node("points.txt"), PathBuf::from("points.1.node"));
        assert_eq!(node("a.b.node"), PathBuf::from("a.b.1.node"));
    }
}
