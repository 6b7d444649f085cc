//! Triangle's file formats (`.node`, `.ele`, `.poly`) and plain "x y" point files.
//!
//! Read as Triangle reads them: `#` starts a comment, blank lines are skipped, fields are
//! separated by spaces, tabs or commas, missing header fields take Triangle's defaults, and the
//! numbering starts at whatever the first vertex says (0 or 1). Written as Triangle writes them, so
//! Triangle and Show Me load our files, and round trips are exact (shortest round-trip decimals).
//!
//! ```
//! use crustmesh::formats::triangle::{read_node, write_node};
//! let file = read_node("# a square\n4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n")?;
//! assert_eq!(file.first_index, 1);
//! assert_eq!(file.coords, vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0]);
//! assert!(write_node(&file).starts_with("4  2  0  0\n"));
//! # Ok::<(), crustmesh::Error>(())
//! ```

use crate::error::{Error, Result};
use std::fmt::Write as _;

/// A `.node` file: points, with optional attributes and boundary markers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NodeFile {
    /// x, y per point.
    pub coords: Vec<f64>,
    /// Number of attributes per point.
    pub attributes_per_point: usize,
    /// `attributes_per_point` values per point, flat.
    pub attributes: Vec<f64>,
    /// One boundary marker per point, if the file has them.
    pub markers: Option<Vec<i64>>,
    /// The index of the first point as the file numbers it (0 or 1).
    pub first_index: usize,
}

impl NodeFile {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.coords.len() / 2
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }
}

/// An `.ele` file: triangles as point ids (converted to 0-based), with optional attributes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EleFile {
    /// Three 0-based point ids per triangle (the file's numbering minus `first_index`).
    pub triangles: Vec<u32>,
    /// Number of attributes per triangle.
    pub attributes_per_triangle: usize,
    /// Attribute values, flat.
    pub attributes: Vec<f64>,
    /// The index of the first triangle as the file numbers it.
    pub first_index: usize,
}

/// The data lines of a file: (1-based line number, fields), comments and blank lines removed.
pub(crate) fn data_lines(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(i, line)| {
        let line = line.split('#').next().unwrap_or("");
        let fields: Vec<&str> = line.split(|c: char| c.is_whitespace() || c == ',').filter(|f| !f.is_empty()).collect();
        (!fields.is_empty()).then_some((i + 1, fields))
    })
}

pub(crate) fn parse_error(line: usize, message: impl Into<String>) -> Error {
    Error::Parse { line, message: message.into() }
}

pub(crate) fn number(line: usize, field: &str, what: &str) -> Result<f64> {
    let value: f64 =
        field.parse().map_err(|_| parse_error(line, format!("expected {what} (a number), found {field:?}")))?;
    if !value.is_finite() {
        return Err(parse_error(line, format!("{what} is {field:?}: expected a finite number")));
    }
    Ok(value)
}

pub(crate) fn count(line: usize, field: &str, what: &str) -> Result<usize> {
    field
        .parse::<usize>()
        .map_err(|_| parse_error(line, format!("expected {what} (a non-negative integer), found {field:?}")))
}

fn integer(line: usize, field: &str, what: &str) -> Result<i64> {
    field.parse::<i64>().map_err(|_| parse_error(line, format!("expected {what} (an integer), found {field:?}")))
}

/// Reads a `.node` file. Errors name the line and what was expected there: a malformed header,
/// too few vertex lines (a truncated file), a field that is not a number, a dimension other than 2.
pub fn read_node(text: &str) -> Result<NodeFile> {
    let mut lines = data_lines(text);
    let (header_line, header) = lines
        .next()
        .ok_or_else(|| parse_error(1, "empty file: expected a header `<#vertices> 2 <#attributes> <#markers>`"))?;
    read_node_body(header_line, &header, &mut lines, "vertices")
}

/// Reads the vertex section of a `.node` (or `.poly`) file given its header line.
pub(crate) fn read_node_body<'a>(
    header_line: usize,
    header: &[&str],
    lines: &mut impl Iterator<Item = (usize, Vec<&'a str>)>,
    what: &str,
) -> Result<NodeFile> {
    let n = count(header_line, header[0], &format!("the number of {what}"))?;
    let dim = match header.get(1) {
        Some(f) => count(header_line, f, "the dimension")?,
        None => 2,
    };
    if dim != 2 {
        return Err(parse_error(header_line, format!("dimension is {dim}: only 2 is supported")));
    }
    let n_attr = match header.get(2) {
        Some(f) => count(header_line, f, "the number of attributes")?,
        None => 0,
    };
    let has_markers = match header.get(3) {
        Some(f) => match count(header_line, f, "the number of boundary markers (0 or 1)")? {
            0 => false,
            1 => true,
            m => return Err(parse_error(header_line, format!("number of boundary markers is {m}: expected 0 or 1"))),
        },
        None => false,
    };
    let mut file = NodeFile {
        coords: Vec::with_capacity(2 * n.min(1 << 24)),
        attributes_per_point: n_attr,
        attributes: Vec::new(),
        markers: has_markers.then(Vec::new),
        first_index: 0,
    };
    let mut last_line = header_line;
    for k in 0..n {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(last_line + 1, format!("the file ends after {k} of {n} {what}: expected `<index> <x> <y>`"))
        })?;
        last_line = line;
        // In u128: the header's attribute count can be as large as usize::MAX (fuzzing found
        // `3 + n_attr` overflowing, a panic).
        let needed = 3 + n_attr as u128;
        if (fields.len() as u128) < needed {
            return Err(parse_error(
                line,
                format!("expected `<index> <x> <y>`{} ({needed} fields), found {}", attr_hint(n_attr), fields.len()),
            ));
        }
        let index = count(line, fields[0], "the vertex index")?;
        if k == 0 {
            if index > 1 {
                return Err(parse_error(line, format!("the first vertex is numbered {index}: expected 0 or 1")));
            }
            file.first_index = index;
        }
        file.coords.push(number(line, fields[1], "x")?);
        file.coords.push(number(line, fields[2], "y")?);
        for a in 0..n_attr {
            file.attributes.push(number(line, fields[3 + a], "an attribute")?);
        }
        if let Some(markers) = file.markers.as_mut() {
            let marker = match fields.get(3 + n_attr) {
                Some(f) => integer(line, f, "the boundary marker")?,
                None => 0,
            };
            markers.push(marker);
        }
    }
    Ok(file)
}

fn attr_hint(n_attr: usize) -> &'static str {
    if n_attr > 0 {
        " and the attributes"
    } else {
        ""
    }
}

/// Reads plain point lines, `x y` per line (comments and blank lines allowed).
pub fn read_xy(text: &str) -> Result<Vec<f64>> {
    let mut coords = Vec::new();
    for (line, fields) in data_lines(text) {
        if fields.len() != 2 {
            return Err(parse_error(line, format!("expected `x y` (2 numbers), found {} fields", fields.len())));
        }
        coords.push(number(line, fields[0], "x")?);
        coords.push(number(line, fields[1], "y")?);
    }
    Ok(coords)
}

/// Reads an `.ele` file; ids are converted to 0-based using `node_first_index` (the numbering of
/// the `.node` file the triangles refer to) and checked against `n_points`.
pub fn read_ele(text: &str, node_first_index: usize, n_points: usize) -> Result<EleFile> {
    let mut lines = data_lines(text);
    let (hl, header) = lines.next().ok_or_else(|| {
        parse_error(1, "empty file: expected a header `<#triangles> <nodes per triangle> <#attributes>`")
    })?;
    let n = count(hl, header[0], "the number of triangles")?;
    let corners = match header.get(1) {
        Some(f) => count(hl, f, "the nodes per triangle")?,
        None => 3,
    };
    if corners != 3 {
        return Err(parse_error(hl, format!("{corners} nodes per triangle: only 3 is supported")));
    }
    let n_attr = match header.get(2) {
        Some(f) => count(hl, f, "the number of attributes")?,
        None => 0,
    };
    let mut file = EleFile { attributes_per_triangle: n_attr, ..Default::default() };
    let mut last_line = hl;
    for k in 0..n {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(
                last_line + 1,
                format!("the file ends after {k} of {n} triangles: expected `<index> <a> <b> <c>`"),
            )
        })?;
        last_line = line;
        // In u128, as for the vertices: `4 + n_attr` overflowed for a huge attribute count.
        let needed = 4 + n_attr as u128;
        if (fields.len() as u128) < needed {
            return Err(parse_error(
                line,
                format!(
                    "expected `<index> <a> <b> <c>`{} ({needed} fields), found {}",
                    attr_hint(n_attr),
                    fields.len()
                ),
            ));
        }
        let index = count(line, fields[0], "the triangle index")?;
        if k == 0 {
            file.first_index = index;
        }
        for f in &fields[1..4] {
            let id = count(line, f, "a vertex id")?;
            if id < node_first_index || id - node_first_index >= n_points {
                return Err(parse_error(line, format!("vertex {id} does not exist (the .node file numbers {n_points} vertices from {node_first_index})")));
            }
            file.triangles.push((id - node_first_index) as u32);
        }
        for a in 0..n_attr {
            file.attributes.push(number(line, fields[4 + a], "an attribute")?);
        }
    }
    Ok(file)
}

/// Writes a 2D mesh as Triangle's `format`, numbered from 1 as Triangle numbers its output:
/// "node" (the vertices), "ele" (the triangles) or "poly" (vertices, segments and hole seeds),
/// after checking the arrays (errors name `mesh.vertices`, `mesh.triangles`, `mesh.segments`,
/// `format`).
pub fn write(format: &str, vertices: &[f64], triangles: &[u32], segments: &[u32], holes: &[f64]) -> Result<String> {
    super::check_mesh_arrays(
        vertices,
        2,
        "mesh.vertices",
        &[(triangles, 3, "mesh.triangles"), (segments, 2, "mesh.segments")],
    )?;
    let nodes = NodeFile { coords: vertices.to_vec(), first_index: 1, ..Default::default() };
    match format {
        "node" => Ok(write_node(&nodes)),
        "ele" => Ok(write_ele(triangles, 1)),
        "poly" => Ok(write_poly(&PolyFile {
            nodes,
            segments: segments.to_vec(),
            holes: holes.to_vec(),
            ..Default::default()
        })),
        other => Err(Error::InvalidArgument {
            argument: "format",
            message: format!("{other:?}: expected \"node\", \"ele\" or \"poly\""),
        }),
    }
}

/// Writes a `.node` file as Triangle does: header, then `<index> <x> <y> [attributes] [marker]`.
pub fn write_node(file: &NodeFile) -> String {
    let n = file.len();
    let mut out = String::with_capacity(32 * n + 32);
    let _ = writeln!(out, "{}  2  {}  {}", n, file.attributes_per_point, u8::from(file.markers.is_some()));
    for i in 0..n {
        let _ = write!(out, "{}  {}  {}", i + file.first_index, file.coords[2 * i], file.coords[2 * i + 1]);
        for a in 0..file.attributes_per_point {
            let _ = write!(out, "  {}", file.attributes[i * file.attributes_per_point + a]);
        }
        if let Some(markers) = &file.markers {
            let _ = write!(out, "  {}", markers[i]);
        }
        out.push('\n');
    }
    out.push_str("# Generated by crustmesh\n");
    out
}

/// Writes an `.ele` file of 0-based `triangles`, numbered from `first_index` (as Triangle keeps the
/// numbering of its input).
pub fn write_ele(triangles: &[u32], first_index: usize) -> String {
    let n = triangles.len() / 3;
    let mut out = String::with_capacity(24 * n + 32);
    let _ = writeln!(out, "{n}  3  0");
    for (t, tri) in triangles.chunks_exact(3).enumerate() {
        let b = first_index as u64;
        let _ =
            writeln!(out, "{}  {}  {}  {}", t + first_index, tri[0] as u64 + b, tri[1] as u64 + b, tri[2] as u64 + b);
    }
    out.push_str("# Generated by crustmesh\n");
    out
}

/// A `.poly` file: a planar straight-line graph with Triangle's extras (markers, regions).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PolyFile {
    /// The vertices: those the file lists, or (when it lists none) those of the `.node` file given
    /// to [`read_poly`].
    pub nodes: NodeFile,
    /// Pairs of 0-based vertex ids.
    pub segments: Vec<u32>,
    /// One boundary marker per segment, if the file has them.
    pub segment_markers: Option<Vec<i64>>,
    /// x, y per hole seed.
    pub holes: Vec<f64>,
    /// x, y, attribute, maximum area per region (a negative or zero area: no bound).
    pub regions: Vec<f64>,
    /// Whether the vertices came from a separate `.node` file (the `.poly` said 0 vertices).
    pub nodes_elsewhere: bool,
}

impl PolyFile {
    /// The PSLG it describes.
    pub fn pslg(&self) -> crate::meshing::pslg::Pslg {
        crate::meshing::pslg::Pslg {
            vertices: self.nodes.coords.clone(),
            segments: self.segments.clone(),
            holes: self.holes.clone(),
            regions: self.regions.clone(),
        }
    }
}

/// Reads a `.poly` file. When its vertex section says 0 vertices, they are taken from `nodes` (the
/// companion `.node` file; an error names the problem if it is missing). Segment ids are checked
/// against the vertices and converted to 0-based; the hole and region sections may be absent.
pub fn read_poly(text: &str, nodes: Option<NodeFile>) -> Result<PolyFile> {
    let mut lines = data_lines(text);
    let (hl, header) = lines
        .next()
        .ok_or_else(|| parse_error(1, "empty file: expected a header `<#vertices> 2 <#attributes> <#markers>`"))?;
    let listed = read_node_body(hl, &header, &mut lines, "vertices")?;
    let nodes_elsewhere = listed.is_empty();
    let nodes = if nodes_elsewhere {
        nodes.ok_or_else(|| {
            parse_error(hl, "the .poly file lists 0 vertices, so they must come from a .node file, and none was given")
        })?
    } else {
        listed
    };
    let n = nodes.len();
    let mut poly = PolyFile { nodes, nodes_elsewhere, ..Default::default() };
    let Some((sl, header)) = lines.next() else {
        return Err(parse_error(hl + n + 1, "the file ends before the segments: expected `<#segments> <#markers>`"));
    };
    let n_segments = count(sl, header[0], "the number of segments")?;
    let has_markers = match header.get(1) {
        Some(f) => count(sl, f, "the number of segment markers (0 or 1)")? != 0,
        None => false,
    };
    if has_markers {
        poly.segment_markers = Some(Vec::with_capacity(n_segments.min(1 << 24)));
    }
    let first = poly.nodes.first_index;
    let mut last = sl;
    for k in 0..n_segments {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(
                last + 1,
                format!("the file ends after {k} of {n_segments} segments: expected `<index> <a> <b>`"),
            )
        })?;
        last = line;
        if fields.len() < 3 {
            return Err(parse_error(
                line,
                format!("expected `<index> <a> <b> [marker]` (3 fields), found {}", fields.len()),
            ));
        }
        for f in &fields[1..3] {
            let id = count(line, f, "a vertex id")?;
            if id < first || id - first >= n {
                return Err(parse_error(
                    line,
                    format!("vertex {id} does not exist (the vertices are numbered {first} to {})", n + first - 1),
                ));
            }
            poly.segments.push((id - first) as u32);
        }
        if let Some(markers) = poly.segment_markers.as_mut() {
            markers.push(match fields.get(3) {
                Some(f) => integer(line, f, "the boundary marker")?,
                None => 0,
            });
        }
    }
    // Holes (optional at the end of the file).
    let Some((hl, header)) = lines.next() else { return Ok(poly) };
    let n_holes = count(hl, header[0], "the number of holes")?;
    let mut last = hl;
    for k in 0..n_holes {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(last + 1, format!("the file ends after {k} of {n_holes} holes: expected `<index> <x> <y>`"))
        })?;
        last = line;
        if fields.len() < 3 {
            return Err(parse_error(line, format!("expected `<index> <x> <y>` (3 fields), found {}", fields.len())));
        }
        poly.holes.push(number(line, fields[1], "x")?);
        poly.holes.push(number(line, fields[2], "y")?);
    }
    // Regional attributes and area constraints (optional).
    let Some((rl, header)) = lines.next() else { return Ok(poly) };
    let n_regions = count(rl, header[0], "the number of regions")?;
    let mut last = rl;
    for k in 0..n_regions {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(
                last + 1,
                format!(
                    "the file ends after {k} of {n_regions} regions: expected `<index> <x> <y> <attribute> <max area>`"
                ),
            )
        })?;
        last = line;
        if fields.len() < 3 {
            return Err(parse_error(
                line,
                format!("expected `<index> <x> <y> <attribute> <max area>` (5 fields), found {}", fields.len()),
            ));
        }
        poly.regions.push(number(line, fields[1], "x")?);
        poly.regions.push(number(line, fields[2], "y")?);
        poly.regions.push(match fields.get(3) {
            Some(f) => number(line, f, "the regional attribute")?,
            None => 0.0,
        });
        poly.regions.push(match fields.get(4) {
            Some(f) => number(line, f, "the maximum area")?,
            None => -1.0,
        });
    }
    Ok(poly)
}

/// Writes a `.poly` file as Triangle does. With `nodes_elsewhere` the vertex section says 0
/// vertices (they are in the companion `.node` file, as Triangle's `FILE.1.poly` does).
pub fn write_poly(file: &PolyFile) -> String {
    let mut out = String::new();
    let first = file.nodes.first_index;
    if file.nodes_elsewhere {
        let _ = writeln!(out, "0  2  {}  {}", file.nodes.attributes_per_point, u8::from(file.nodes.markers.is_some()));
    } else {
        let node = write_node(&file.nodes);
        out.push_str(node.trim_end_matches("# Generated by crustmesh\n"));
    }
    let n = file.segments.len() / 2;
    let _ = writeln!(out, "{n}  {}", u8::from(file.segment_markers.is_some()));
    for (k, s) in file.segments.chunks_exact(2).enumerate() {
        let _ = write!(out, "{}  {}  {}", k + first, s[0] as usize + first, s[1] as usize + first);
        if let Some(m) = &file.segment_markers {
            let _ = write!(out, "  {}", m[k]);
        }
        out.push('\n');
    }
    let _ = writeln!(out, "{}", file.holes.len() / 2);
    for (k, h) in file.holes.chunks_exact(2).enumerate() {
        let _ = writeln!(out, "{}  {}  {}", k + first, h[0], h[1]);
    }
    if !file.regions.is_empty() {
        let _ = writeln!(out, "{}", file.regions.len() / 4);
        for (k, r) in file.regions.chunks_exact(4).enumerate() {
            let _ = writeln!(out, "{}  {}  {}  {}  {}", k + first, r[0], r[1], r[2], r[3]);
        }
    }
    out.push_str("# Generated by crustmesh\n");
    out
}

/// Writes an `.ele` file with `attributes_per_triangle` attributes per triangle (Triangle's
/// regional attributes).
pub fn write_ele_with_attributes(
    triangles: &[u32],
    attributes: &[f64],
    attributes_per_triangle: usize,
    first_index: usize,
) -> String {
    if attributes_per_triangle == 0 {
        return write_ele(triangles, first_index);
    }
    let n = triangles.len() / 3;
    let mut out = String::with_capacity(40 * n + 32);
    let _ = writeln!(out, "{n}  3  {attributes_per_triangle}");
    let b = first_index as u64;
    for (t, tri) in triangles.chunks_exact(3).enumerate() {
        let _ = write!(out, "{}  {}  {}  {}", t + first_index, tri[0] as u64 + b, tri[1] as u64 + b, tri[2] as u64 + b);
        for a in &attributes[t * attributes_per_triangle..(t + 1) * attributes_per_triangle] {
            let _ = write!(out, "  {a}");
        }
        out.push('\n');
    }
    out.push_str("# Generated by crustmesh\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn node_round_trip_is_exact() {
        let file = NodeFile {
            coords: vec![0.1, -2.5e-7, 1e300, 3.0, 0.30000000000000004, 5.0],
            attributes_per_point: 1,
            attributes: vec![1.0, 2.5, -3.0],
            markers: Some(vec![0, 1, 7]),
            first_index: 1,
        };
        assert_eq!(read_node(&write_node(&file)).unwrap(), file);
    }

    #[test]
    fn errors_name_the_line() {
        let e = read_node("3 2 0 0\n0 0 0\n1 1 0\n").unwrap_err();
        assert!(matches!(e, Error::Parse { line: 4, .. }), "{e}");
        assert!(e.to_string().contains("ends after 2 of 3"), "{e}");
        let e = read_node("# c\n2 2 0 0\n0 0 0\n1 x 0\n").unwrap_err();
        assert_eq!(e, Error::Parse { line: 4, message: "expected x (a number), found \"x\"".into() });
        let e = read_node("2 3 0 0\n").unwrap_err();
        assert!(e.to_string().contains("dimension is 3"), "{e}");
        let e = read_node("").unwrap_err();
        assert!(e.to_string().contains("empty file"), "{e}");
        let e = read_xy("0 0\n1 2 3\n").unwrap_err();
        assert!(matches!(e, Error::Parse { line: 2, .. }), "{e}");
        let e = read_xy("0 nan\n").unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
        let e = read_ele("1 3 0\n1 1 2 9\n", 1, 3).unwrap_err();
        assert!(e.to_string().contains("vertex 9 does not exist"), "{e}");
    }

    #[test]
    fn defaults_comments_and_commas() {
        let file = read_node("3 # no more header\n0 0, 0\n1\t1 0 # trailing\n\n2 0 1\n").unwrap();
        assert_eq!(file.coords, vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
        assert_eq!(file.first_index, 0);
        assert!(file.markers.is_none());
    }

    #[test]
    fn poly_round_trip_and_errors() {
        let text = "# a square with a hole\n8 2 0 1\n1 0 0 1\n2 4 0 1\n3 4 4 1\n4 0 4 1\n5 1 1 0\n6 3 1 0\n7 3 3 0\n8 1 3 0\n\
                    8 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n1\n1 2 2\n1\n1 0.5 0.5 7 0.1\n";
        let poly = read_poly(text, None).unwrap();
        assert_eq!(poly.nodes.len(), 8);
        assert_eq!(poly.segments[..4], [0, 1, 1, 2]);
        assert_eq!(poly.segment_markers.as_ref().unwrap()[..5], [5, 5, 5, 5, 0]);
        assert_eq!(poly.holes, vec![2.0, 2.0]);
        assert_eq!(poly.regions, vec![0.5, 0.5, 7.0, 0.1]);
        assert_eq!(read_poly(&write_poly(&poly), None).unwrap(), poly);
        // Vertices in a separate .node file.
        let split = PolyFile { nodes_elsewhere: true, ..poly.clone() };
        let written = write_poly(&split);
        assert!(written.starts_with("0  2  0  1\n"));
        assert_eq!(read_poly(&written, Some(poly.nodes.clone())).unwrap(), split);
        let e = read_poly(&written, None).unwrap_err();
        assert!(e.to_string().contains("must come from a .node file"), "{e}");
        let e = read_poly("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 3\n", None).unwrap_err();
        assert!(e.to_string().contains("vertex 3 does not exist"), "{e}");
        let e = read_poly("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n", None).unwrap_err();
        assert!(e.to_string().contains("ends after 1 of 2 segments"), "{e}");
    }
}
