//! Tetrahedral meshes: Medit `.mesh` and TetGen `.node` / `.ele`, read and written.
//!
//! - **Medit** ([`write_medit`], [`read_medit`]): ASCII `.mesh`, `MeshVersionFormatted 2`,
//!   `Dimension 3`, then the sections `Vertices` (`x y z ref`), `Triangles` (`a b c ref`, the
//!   boundary faces), `Tetrahedra` (`a b c d ref`), 1-based, and `End`. Keywords are read in any
//!   case and any layout of whitespace (a count or a value may be on the next line); `#` starts a
//!   comment. The sections `Edges`, `Quadrilaterals`, `Hexahedra`, `Corners`, `Ridges`,
//!   `RequiredVertices`, `RequiredEdges`, `RequiredTriangles`, `Normals`, `Tangents`,
//!   `NormalAtVertices` and `TangentAtVertices` are skipped; anything after `End` is ignored.
//!   References (`ref`) are written as 0 for vertices and 1 for triangles and tetrahedra, and
//!   ignored (but checked to be integers) on reading.
//! - **TetGen** ([`write_tetgen_node`], [`write_tetgen_ele`], [`read_tetgen_node`],
//!   [`read_tetgen_ele`]): `.node` with the header `#points 3 #attributes #markers` and lines
//!   `i x y z [attributes] [marker]`; `.ele` with the header `#tetrahedra 4 #attributes` and lines
//!   `i a b c d [attributes]`. Written 1-based with no attributes; read 0- or 1-based as TetGen
//!   does: the first point's index decides, and the `.ele` ids are read with that of the `.node`.
//!
//! Coordinates are written with Rust's shortest round-trip decimals, so write -> read is exact.
//!
//! # Errors
//!
//! [`Error::Parse`] with the 1-based line and what was expected there: truncated files, numbers
//! that are not numbers (or not finite), ids out of range, counts larger than the rest of the file
//! could hold (checked before any memory is reserved), a dimension other than 3. Never a panic.
//!
//! ```
//! use crustmesh::formats::tetmesh::{read_medit, write_medit};
//! let vertices = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
//! let tets = [0, 1, 2, 3];
//! let text = write_medit(&vertices, &tets, &[0, 2, 1]);
//! assert_eq!(read_medit(&text)?, (vertices.to_vec(), tets.to_vec(), vec![0, 2, 1]));
//! assert!(read_medit("MeshVersionFormatted 2\nDimension 3\nVertices 2\n0 0 0 0\n").is_err());
//! # Ok::<(), crustmesh::Error>(())
//! ```

use super::triangle::{count, data_lines, number, parse_error};
use crate::error::{Error, Result};
use std::fmt::Write as _;

/// Writes a tetrahedral mesh as `format`, numbered from 1: "mesh" (Medit: vertices, boundary
/// triangles, tetrahedra), "node" or "ele" (TetGen's vertices or tetrahedra), after checking the
/// arrays (errors name `mesh.vertices`, `mesh.tetrahedra`, `mesh.boundary`, `format`).
pub fn write(format: &str, vertices: &[f64], tetrahedra: &[u32], boundary: &[u32]) -> Result<String> {
    super::check_mesh_arrays(
        vertices,
        3,
        "mesh.vertices",
        &[(tetrahedra, 4, "mesh.tetrahedra"), (boundary, 3, "mesh.boundary")],
    )?;
    match format {
        "mesh" => Ok(write_medit(vertices, tetrahedra, boundary)),
        "node" => Ok(write_tetgen_node(vertices)),
        "ele" => Ok(write_tetgen_ele(tetrahedra)),
        other => Err(Error::InvalidArgument {
            argument: "format",
            message: format!("{other:?}: expected \"mesh\", \"node\" or \"ele\""),
        }),
    }
}

/// Writes a Medit `.mesh` file: vertices (x, y, z each), boundary triangles (three ids each, may
/// be empty) and tetrahedra (four ids each), 0-based in memory, 1-based in the file.
pub fn write_medit(vertices: &[f64], tetrahedra: &[u32], boundary: &[u32]) -> String {
    let mut s = String::from("MeshVersionFormatted 2\nDimension 3\n");
    let _ = writeln!(s, "Vertices\n{}", vertices.len() / 3);
    for p in vertices.chunks_exact(3) {
        let _ = writeln!(s, "{} {} {} 0", p[0], p[1], p[2]);
    }
    if boundary.len() >= 3 {
        let _ = writeln!(s, "Triangles\n{}", boundary.len() / 3);
        for t in boundary.chunks_exact(3) {
            let _ = writeln!(s, "{} {} {} 1", t[0] as u64 + 1, t[1] as u64 + 1, t[2] as u64 + 1);
        }
    }
    let _ = writeln!(s, "Tetrahedra\n{}", tetrahedra.len() / 4);
    for t in tetrahedra.chunks_exact(4) {
        let _ = writeln!(s, "{} {} {} {} 1", t[0] as u64 + 1, t[1] as u64 + 1, t[2] as u64 + 1, t[3] as u64 + 1);
    }
    s.push_str("End\n");
    s
}

/// The sections [`read_medit`] skips, with the number of fields per entry.
const SKIPPED: [(&str, usize); 12] = [
    ("edges", 3),
    ("quadrilaterals", 5),
    ("hexahedra", 9),
    ("corners", 1),
    ("ridges", 1),
    ("requiredvertices", 1),
    ("requirededges", 1),
    ("requiredtriangles", 1),
    ("normals", 3),
    ("tangents", 3),
    ("normalatvertices", 2),
    ("tangentatvertices", 2),
];

/// The tokens of a text, with their 1-based lines; `#` starts a comment.
fn tokens(text: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        out.extend(line.split_whitespace().map(|t| (i + 1, t)));
    }
    out
}

/// Reads a Medit `.mesh` file: `(vertices, tetrahedra, boundary triangles)`, 0-based.
pub fn read_medit(text: &str) -> Result<(Vec<f64>, Vec<u32>, Vec<u32>)> {
    let toks = tokens(text);
    let end_line = text.lines().count() + 1;
    let mut at = 0;
    // The next token, or an error naming what was expected at the end of the file.
    let next = |at: &mut usize, what: &str| -> Result<(usize, &str)> {
        let t = toks
            .get(*at)
            .copied()
            .ok_or_else(|| parse_error(end_line, format!("expected {what}, found the end of the file")))?;
        *at += 1;
        Ok(t)
    };
    let mut version = false;
    let mut dimension = false;
    let mut vertices: Option<Vec<f64>> = None;
    let mut tets: Vec<(usize, [u64; 4])> = Vec::new();
    let mut tris: Vec<(usize, [u64; 3])> = Vec::new();
    while at < toks.len() {
        let (line, word) = toks[at];
        at += 1;
        let key = word.to_ascii_lowercase();
        match key.as_str() {
            "end" => break,
            "meshversionformatted" => {
                let (l, v) = next(&mut at, "the version after MeshVersionFormatted")?;
                if !matches!(v, "1" | "2") {
                    return Err(parse_error(l, format!("expected MeshVersionFormatted 1 or 2, found {v:?}")));
                }
                version = true;
            }
            "dimension" => {
                let (l, d) = next(&mut at, "the dimension after Dimension")?;
                if d != "3" {
                    return Err(parse_error(l, format!("expected Dimension 3, found {d:?}")));
                }
                dimension = true;
            }
            _ => {
                let fields = match key.as_str() {
                    "vertices" => 4,
                    "triangles" => 4,
                    "tetrahedra" => 5,
                    other => match SKIPPED.iter().find(|(name, _)| *name == other) {
                        Some(&(_, k)) => k,
                        None => {
                            return Err(parse_error(line, format!("unknown keyword {word:?}")));
                        }
                    },
                };
                if !dimension {
                    return Err(parse_error(line, format!("{word} before `Dimension 3`")));
                }
                let (cl, c) = next(&mut at, &format!("the number of entries after {word}"))?;
                let n = count(cl, c, &format!("the number of {word}"))?;
                let remaining = toks.len() - at;
                if n > remaining / fields {
                    return Err(parse_error(
                        cl,
                        format!(
                            "{word}: {n} entries of {fields} fields announced, but only {remaining} fields remain in the \
                             file (a truncated file or a bad count)"
                        ),
                    ));
                }
                let entries = &toks[at..at + n * fields];
                at += n * fields;
                match key.as_str() {
                    "vertices" => {
                        if vertices.is_some() {
                            return Err(parse_error(line, "a second Vertices section"));
                        }
                        let mut v = Vec::with_capacity(3 * n);
                        for e in entries.chunks_exact(4) {
                            for (k, what) in ["x", "y", "z"].iter().enumerate() {
                                v.push(number(e[k].0, e[k].1, what)?);
                            }
                            reference(e[3])?;
                        }
                        vertices = Some(v);
                    }
                    "triangles" => {
                        for e in entries.chunks_exact(4) {
                            tris.push((e[0].0, [id(e[0])?, id(e[1])?, id(e[2])?]));
                            reference(e[3])?;
                        }
                    }
                    "tetrahedra" => {
                        for e in entries.chunks_exact(5) {
                            tets.push((e[0].0, [id(e[0])?, id(e[1])?, id(e[2])?, id(e[3])?]));
                            reference(e[4])?;
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    if !version {
        return Err(parse_error(toks.first().map_or(1, |t| t.0), "expected `MeshVersionFormatted 2` first"));
    }
    let vertices = vertices.unwrap_or_default();
    let n = vertices.len() as u64 / 3;
    let check = |line: usize, ids: &[u64], out: &mut Vec<u32>| -> Result<()> {
        for &i in ids {
            if i == 0 || i > n {
                return Err(parse_error(line, format!("vertex id {i} is out of range: the ids go from 1 to {n}")));
            }
            out.push((i - 1) as u32);
        }
        Ok(())
    };
    let mut tetrahedra = Vec::with_capacity(4 * tets.len());
    for (line, t) in &tets {
        check(*line, t, &mut tetrahedra)?;
    }
    let mut boundary = Vec::with_capacity(3 * tris.len());
    for (line, t) in &tris {
        check(*line, t, &mut boundary)?;
    }
    Ok((vertices, tetrahedra, boundary))
}

fn id((line, field): (usize, &str)) -> Result<u64> {
    field
        .parse::<u64>()
        .map_err(|_| parse_error(line, format!("expected a vertex id (a positive integer), found {field:?}")))
}

fn reference((line, field): (usize, &str)) -> Result<()> {
    field
        .parse::<i64>()
        .map(|_| ())
        .map_err(|_| parse_error(line, format!("expected a reference (an integer), found {field:?}")))
}

/// Writes a TetGen `.node` file (header `n 3 0 0`, 1-based).
pub fn write_tetgen_node(vertices: &[f64]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{} 3 0 0", vertices.len() / 3);
    for (i, p) in vertices.chunks_exact(3).enumerate() {
        let _ = writeln!(s, "{} {} {} {}", i + 1, p[0], p[1], p[2]);
    }
    s
}

/// Writes a TetGen `.ele` file (header `n 4 0`, 1-based, for a `.node` file written 1-based).
pub fn write_tetgen_ele(tetrahedra: &[u32]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{} 4 0", tetrahedra.len() / 4);
    for (i, t) in tetrahedra.chunks_exact(4).enumerate() {
        let _ =
            writeln!(s, "{} {} {} {} {}", i + 1, t[0] as u64 + 1, t[1] as u64 + 1, t[2] as u64 + 1, t[3] as u64 + 1);
    }
    s
}

/// Reads a TetGen `.node` file: the vertices (x, y, z each) and the index of the first point (0
/// or 1), which the `.ele` ids are relative to. Attributes and markers are skipped.
pub fn read_tetgen_node(text: &str) -> Result<(Vec<f64>, usize)> {
    let lines: Vec<(usize, Vec<&str>)> = data_lines(text).collect();
    let Some((hl, header)) = lines.first() else {
        return Err(parse_error(1, "empty file: expected `#points 3 #attributes #markers`"));
    };
    let hl = *hl;
    let n = count(hl, header[0], "the number of points")?;
    let dim = header.get(1).map_or(Ok(3), |d| count(hl, d, "the dimension"))?;
    if dim != 3 {
        return Err(parse_error(hl, format!("dimension {dim}: expected 3")));
    }
    let attributes = header.get(2).map_or(Ok(0), |a| count(hl, a, "the number of attributes"))?;
    let markers = header.get(3).map_or(Ok(0), |m| count(hl, m, "the number of boundary markers"))?;
    if markers > 1 {
        return Err(parse_error(hl, format!("{markers} boundary markers: expected 0 or 1")));
    }
    if n > lines.len() - 1 {
        return Err(parse_error(
            hl,
            format!(
                "{n} points announced, but only {} lines follow (a truncated file or a bad count)",
                lines.len() - 1
            ),
        ));
    }
    let fields = 4usize.saturating_add(attributes).saturating_add(markers);
    let mut vertices = Vec::with_capacity(3 * n);
    let mut first = 0;
    for (k, (line, f)) in lines[1..=n].iter().enumerate() {
        if f.len() < fields {
            return Err(parse_error(
                *line,
                format!(
                    "expected point {} of {n} (`i x y z` and {} more), found {} fields",
                    k + 1,
                    fields - 4,
                    f.len()
                ),
            ));
        }
        let i = count(*line, f[0], "the point index")?;
        if k == 0 {
            if i > 1 {
                return Err(parse_error(*line, format!("the first point index is {i}: expected 0 or 1")));
            }
            first = i;
        } else if i != first + k {
            return Err(parse_error(*line, format!("point index {i}: expected {}", first + k)));
        }
        for (j, what) in ["x", "y", "z"].iter().enumerate() {
            vertices.push(number(*line, f[j + 1], what)?);
        }
    }
    if let Some((line, _)) = lines.get(n + 1) {
        return Err(parse_error(*line, format!("expected the end of the file after {n} points")));
    }
    Ok((vertices, first))
}

/// Reads a TetGen `.ele` file of linear tetrahedra, with vertex ids relative to `first_index`
/// (that of the `.node` file, 0 or 1) and checked against `n_vertices`; returns 0-based ids.
pub fn read_tetgen_ele(text: &str, first_index: usize, n_vertices: usize) -> Result<Vec<u32>> {
    let lines: Vec<(usize, Vec<&str>)> = data_lines(text).collect();
    let Some((hl, header)) = lines.first() else {
        return Err(parse_error(1, "empty file: expected `#tetrahedra 4 #attributes`"));
    };
    let hl = *hl;
    let n = count(hl, header[0], "the number of tetrahedra")?;
    let corners = header.get(1).map_or(Ok(4), |c| count(hl, c, "the number of nodes per tetrahedron"))?;
    if corners != 4 {
        return Err(parse_error(hl, format!("{corners} nodes per tetrahedron: only linear tetrahedra (4) are read")));
    }
    let attributes = header.get(2).map_or(Ok(0), |a| count(hl, a, "the number of attributes"))?;
    if n > lines.len() - 1 {
        return Err(parse_error(
            hl,
            format!(
                "{n} tetrahedra announced, but only {} lines follow (a truncated file or a bad count)",
                lines.len() - 1
            ),
        ));
    }
    let fields = 5usize.saturating_add(attributes);
    let mut tets = Vec::with_capacity(4 * n);
    let mut first = 0;
    for (k, (line, f)) in lines[1..=n].iter().enumerate() {
        if f.len() < fields {
            return Err(parse_error(
                *line,
                format!(
                    "expected tetrahedron {} of {n} (`i a b c d` and {} more), found {} fields",
                    k + 1,
                    fields - 5,
                    f.len()
                ),
            ));
        }
        let i = count(*line, f[0], "the tetrahedron index")?;
        if k == 0 {
            if i > 1 {
                return Err(parse_error(*line, format!("the first tetrahedron index is {i}: expected 0 or 1")));
            }
            first = i;
        } else if i != first + k {
            return Err(parse_error(*line, format!("tetrahedron index {i}: expected {}", first + k)));
        }
        for field in &f[1..5] {
            let v = count(*line, field, "a vertex id")?;
            if v < first_index || v - first_index >= n_vertices {
                return Err(parse_error(
                    *line,
                    format!(
                        "vertex id {v} is out of range: the ids go from {first_index} to {}",
                        (n_vertices + first_index) as i64 - 1
                    ),
                ));
            }
            tets.push((v - first_index) as u32);
        }
    }
    if let Some((line, _)) = lines.get(n + 1) {
        return Err(parse_error(*line, format!("expected the end of the file after {n} tetrahedra")));
    }
    Ok(tets)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    fn line_of(e: Error) -> usize {
        match e {
            Error::Parse { line, .. } => line,
            other => panic!("not a parse error: {other}"),
        }
    }

    /// Two tetrahedra sharing a face, with awkward coordinates.
    fn mesh() -> (Vec<f64>, Vec<u32>, Vec<u32>) {
        let vertices =
            vec![0.1, -0.0, 1e-300, 1.0 / 3.0, 2.5e17, -7.25, 0.0, 1.0, 0.0, 0.2, 0.3, 0.7, -1.0, -2.0, -3.0];
        let tets = vec![0, 1, 2, 3, 1, 0, 2, 4];
        let boundary = vec![0, 2, 1, 1, 2, 3, 4, 0, 1];
        (vertices, tets, boundary)
    }

    #[test]
    fn medit_round_trip_is_exact() {
        let (v, t, b) = mesh();
        let text = write_medit(&v, &t, &b);
        assert!(text.starts_with("MeshVersionFormatted 2\nDimension 3\nVertices\n5\n"));
        assert!(text.ends_with("End\n"));
        let (v2, t2, b2) = read_medit(&text).unwrap();
        assert_eq!(
            v2.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!((t2, b2), (t.clone(), b));
        // No boundary: no Triangles section.
        let text = write_medit(&v, &t, &[]);
        assert!(!text.contains("Triangles"));
        assert_eq!(read_medit(&text).unwrap(), (v, t, vec![]));
    }

    #[test]
    fn medit_layout_and_case() {
        let text = "# a comment\nmeshversionformatted\n1\nDIMENSION 3\nvertices 4 0 0 0 0\n1 0 0 0 0 1 0 0\n\
                    0 0 1 0 # inline comment\n Corners 1 1\nEdges 1 1 2 0\ntetrahedra\n1\n1 2 3 4 7\nend\ngarbage after end";
        let (v, t, b) = read_medit(text).unwrap();
        assert_eq!(v, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(t, [0, 1, 2, 3]);
        assert!(b.is_empty());
    }

    #[test]
    fn medit_errors_name_the_line() {
        let head = "MeshVersionFormatted 2\nDimension 3\n";
        let verts = "Vertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
        // Truncated everywhere: errors, never panics.
        let (v, t, b) = mesh();
        let full = write_medit(&v, &t, &b);
        for cut in 0..full.len() {
            let _ = read_medit(&full[..cut]);
        }
        assert!(read_medit(&full[..full.len() - 10]).is_err());
        // Bad numbers and ids, with their lines.
        assert_eq!(line_of(read_medit(&format!("{head}Vertices\n1\n0 x 0 0\n")).unwrap_err()), 5);
        assert_eq!(line_of(read_medit(&format!("{head}Vertices\n1\n0 nan 0 0\n")).unwrap_err()), 5);
        assert_eq!(line_of(read_medit(&format!("{head}Vertices\n1\n0 0 0 0.5\n")).unwrap_err()), 5);
        assert_eq!(line_of(read_medit(&format!("{head}{verts}Tetrahedra\n1\n1 2 3 5 0\nEnd\n")).unwrap_err()), 11);
        assert_eq!(line_of(read_medit(&format!("{head}{verts}Tetrahedra\n1\n0 1 2 3 0\nEnd\n")).unwrap_err()), 11);
        assert_eq!(line_of(read_medit(&format!("{head}{verts}Tetrahedra\n1\n1 2 -3 4 0\nEnd\n")).unwrap_err()), 11);
        assert_eq!(line_of(read_medit(&format!("{head}{verts}Triangles\n1\n1 2 9 1\nEnd\n")).unwrap_err()), 11);
        let e = read_medit(&format!("{head}{verts}Tetrahedra\n1\n1 2 3 5 0\nEnd\n")).unwrap_err();
        assert!(e.to_string().contains("vertex id 5 is out of range"), "{e}");
        // Header problems.
        assert_eq!(line_of(read_medit("MeshVersionFormatted 2\nDimension 2\n").unwrap_err()), 2);
        assert_eq!(line_of(read_medit("MeshVersionFormatted 7\n").unwrap_err()), 1);
        assert_eq!(line_of(read_medit("Dimension 3\nVertices 0\nEnd\n").unwrap_err()), 1);
        assert_eq!(line_of(read_medit("MeshVersionFormatted 2\nVertices 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_medit(&format!("{head}Prisms 0\n")).unwrap_err()), 3);
        assert_eq!(line_of(read_medit(&format!("{head}Vertices\n")).unwrap_err()), 4);
        // Truncated sections name the count's line.
        let e = read_medit(&format!("{head}Vertices\n4\n0 0 0 0\n")).unwrap_err();
        assert!(e.to_string().starts_with("line 4: Vertices: 4 entries"), "{e}");
        // Huge counts: rejected at once, no allocation.
        assert_eq!(line_of(read_medit(&format!("{head}Vertices 18446744073709551615\n0 0 0 0\n")).unwrap_err()), 3);
        assert_eq!(line_of(read_medit(&format!("{head}Vertices 99999999999999999999999\n")).unwrap_err()), 3);
        assert_eq!(line_of(read_medit(&format!("{head}{verts}Tetrahedra 4000000000\n1 2 3 4 0\n")).unwrap_err()), 9);
        // Garbage.
        let mut state = 0x1234_5678_9abc_def0u64;
        let mut noise = String::new();
        for _ in 0..2000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            noise.push(b"0123456789 \n#-.eEVvTtxX"[(state >> 40) as usize % 23] as char);
        }
        for len in (0..noise.len()).step_by(37) {
            let _ = read_medit(&format!("{head}{}", &noise[..len]));
            let _ = read_tetgen_node(&noise[..len]);
            let _ = read_tetgen_ele(&noise[..len], 1, 10);
        }
    }

    #[test]
    fn tetgen_round_trip_is_exact() {
        let (v, t, _) = mesh();
        let node = write_tetgen_node(&v);
        assert!(node.starts_with("5 3 0 0\n1 "));
        let ele = write_tetgen_ele(&t);
        assert!(ele.starts_with("2 4 0\n1 1 2 3 4\n"));
        let (v2, first) = read_tetgen_node(&node).unwrap();
        assert_eq!(first, 1);
        assert_eq!(
            v2.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!(read_tetgen_ele(&ele, first, v2.len() / 3).unwrap(), t);
    }

    #[test]
    fn tetgen_zero_based_attributes_and_markers() {
        let node = "# points\n4 3 1 1\n0 0 0 0 9.5 1\n1 1 0 0 9.5 1\n2 0 1 0 9.5 0\n3 0 0 1 9.5 1\n";
        let (v, first) = read_tetgen_node(node).unwrap();
        assert_eq!(first, 0);
        assert_eq!(v, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
        let ele = "1 4 1\n0 3 2 1 0 7.0\n";
        assert_eq!(read_tetgen_ele(ele, 0, 4).unwrap(), [3, 2, 1, 0]);
        // A 1-based id 4 is in range only for a 1-based node file.
        assert!(read_tetgen_ele("1 4\n1 1 2 3 4\n", 1, 4).is_ok());
        assert_eq!(line_of(read_tetgen_ele("1 4\n1 1 2 3 4\n", 0, 4).unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_ele("1 4\n1 0 1 2 3\n", 1, 4).unwrap_err()), 2);
    }

    #[test]
    fn tetgen_errors_name_the_line() {
        assert_eq!(line_of(read_tetgen_node("").unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_node("2 2 0 0\n1 0 0\n2 1 1\n").unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_node("2 3 0 0\n1 0 0 0\n").unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_node("2 3 0 0\n1 0 0 0\n2 0 0\n").unwrap_err()), 3);
        assert_eq!(line_of(read_tetgen_node("2 3 0 0\n1 0 0 0\n3 0 0 0\n").unwrap_err()), 3);
        assert_eq!(line_of(read_tetgen_node("2 3 0 0\n5 0 0 0\n6 0 0 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_node("1 3 0 0\n1 0 inf 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_node("1 3 0 0\n1 0 0 0\n2 0 0 0\n").unwrap_err()), 3);
        assert_eq!(line_of(read_tetgen_node("1 3 2 0\n1 0 0 0 5\n").unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_node("18446744073709551615 3 0 0\n1 0 0 0\n").unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_node("1 3 18446744073709551615 1\n1 0 0 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_ele("", 1, 4).unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_ele("1 10 0\n1 1 2 3 4 5 6 7 8 9 10\n", 1, 10).unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_ele("2 4 0\n1 1 2 3 4\n", 1, 4).unwrap_err()), 1);
        assert_eq!(line_of(read_tetgen_ele("1 4 0\n1 1 2 3\n", 1, 4).unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_ele("1 4 0\n1 1 2 x 4\n", 1, 4).unwrap_err()), 2);
        assert_eq!(line_of(read_tetgen_ele("4000000000 4 0\n1 1 2 3 4\n", 1, 4).unwrap_err()), 1);
    }
}
