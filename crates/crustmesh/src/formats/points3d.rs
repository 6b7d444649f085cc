//! Point clouds and triangle surfaces in 3D: `.xyz`, `.ply` and `.off` read, `.off`, `.ply` and
//! `.obj` written.
//!
//! - **`.xyz`** ([`read_xyz`]): `x y z` per line; extra columns (normals, colours) are ignored;
//!   `#` starts a comment; blank lines are skipped; fields are separated by spaces, tabs or commas.
//! - **`.ply`** ([`read_ply`]): ASCII, binary little endian and binary big endian. The `vertex`
//!   element's scalar `x`, `y`, `z` properties, of any PLY number type (`char`/`int8` ...
//!   `double`/`float64`); other properties and elements are skipped. Faces are read from the
//!   `face` element's list property `vertex_indices` (or `vertex_index`).
//! - **`.off`** ([`read_off`]): the `OFF` keyword (alone or followed by the counts on its line), the
//!   counts `#vertices #faces [#edges]`, one vertex per line (`x y z`, extra fields such as
//!   colours ignored), one face per line (`k i_1 ... i_k`, extra fields ignored); `#` comments.
//!
//! Faces are returned as triangles: a polygon `i_1 ... i_k` becomes the fan `(i_1, i_j, i_j+1)`,
//! so a file's orientation is kept. Face ids are checked against the number of vertices.
//!
//! Written files use the shortest decimals that read back exactly, so write -> read round trips
//! are exact: [`write_off`], [`write_ply`] (ASCII) and [`write_obj`] (1-based `v` and `f` lines).
//!
//! # Errors
//!
//! Text (`.xyz`, `.off`, the ASCII body of a `.ply`, and every `.ply` header) errors are
//! [`Error::Parse`] with the 1-based line and what was expected there. Errors in a binary `.ply`
//! body are [`Error::InvalidArgument`] with `argument` `"ply"` and a message starting with the byte
//! offset, from the start of the file, of the value that could not be read. Truncated files,
//! wrong counts (too few *or* too many values), non-numbers, non-finite coordinates and binary
//! garbage are errors, never panics; memory is reserved only for what the file can hold, whatever
//! its header claims.
//!
//! ```
//! use crustmesh::formats::points3d::{read_off, write_off};
//! let off = write_off(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0], &[0, 1, 2]);
//! let surface = read_off(&off)?;
//! assert_eq!(surface.triangles, [0, 1, 2]);
//! assert!(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n").is_err()); // truncated: names line 5
//! # Ok::<(), crustmesh::Error>(())
//! ```

use super::triangle::{count, data_lines, number, parse_error};
use crate::error::{Error, Result};
use std::fmt::Write as _;

/// Vertices and triangles read from a file (no triangles for a point cloud).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Surface {
    /// x, y, z per vertex.
    pub vertices: Vec<f64>,
    /// Three 0-based vertex ids per triangle (polygons fan-triangulated), as the file orients them.
    pub triangles: Vec<u32>,
}

impl Surface {
    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.vertices.len() / 3
    }

    /// Whether there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
}

/// The formats [`read`] knows, by file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `x y z` lines.
    Xyz,
    /// Stanford PLY, ASCII or binary.
    Ply,
    /// Geomview OFF.
    Off,
    /// Wavefront OBJ (`v` and `f` lines).
    Obj,
}

impl Format {
    /// The format of a file name's extension (`xyz`, `txt`, `pts`, `ply`, `off`, `obj`, any case),
    /// or `None`.
    pub fn from_path(path: &str) -> Option<Format> {
        let ext = path.rsplit_once('.')?.1.to_ascii_lowercase();
        match ext.as_str() {
            "xyz" | "txt" | "pts" => Some(Format::Xyz),
            "ply" => Some(Format::Ply),
            "off" => Some(Format::Off),
            "obj" => Some(Format::Obj),
            _ => None,
        }
    }
}

/// Reads `bytes` in `format`; text formats must be UTF-8 (an error names the first bad line).
pub fn read(bytes: &[u8], format: Format) -> Result<Surface> {
    match format {
        Format::Ply => read_ply(bytes),
        Format::Xyz => Ok(Surface { vertices: read_xyz(text(bytes, 1)?)?, triangles: Vec::new() }),
        Format::Off => read_off(text(bytes, 1)?),
        Format::Obj => read_obj(text(bytes, 1)?),
    }
}

/// `bytes` as UTF-8, or an error naming the line (counted from `first_line`) of the first bad byte.
fn text(bytes: &[u8], first_line: usize) -> Result<&str> {
    std::str::from_utf8(bytes).map_err(|e| {
        let line = first_line + bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count();
        parse_error(line, format!("not text: invalid UTF-8 at byte {} of the text", e.valid_up_to()))
    })
}

/// Reads an `.xyz` point cloud: x, y, z per point, flat.
pub fn read_xyz(text: &str) -> Result<Vec<f64>> {
    let mut coords = Vec::new();
    for (line, fields) in data_lines(text) {
        if fields.len() < 3 {
            return Err(parse_error(line, format!("expected `x y z` (3 numbers), found {} fields", fields.len())));
        }
        coords.push(number(line, fields[0], "x")?);
        coords.push(number(line, fields[1], "y")?);
        coords.push(number(line, fields[2], "z")?);
    }
    Ok(coords)
}

/// Appends the fan triangulation of one face, checking its ids against `n` vertices.
fn push_face(ids: &[u64], n: usize, triangles: &mut Vec<u32>, at: impl Fn(String) -> Error) -> Result<()> {
    if ids.len() < 3 {
        return Err(at(format!("a face has {} vertices: expected at least 3", ids.len())));
    }
    if let Some(&bad) = ids.iter().find(|&&i| i >= n as u64) {
        return Err(at(format!("vertex id {bad} is out of range: there are {n} vertices")));
    }
    for j in 1..ids.len() - 1 {
        triangles.extend([ids[0] as u32, ids[j] as u32, ids[j + 1] as u32]);
    }
    Ok(())
}

/// Reads an `.off` file (vertices, and its faces as triangles).
pub fn read_off(text: &str) -> Result<Surface> {
    let mut lines = data_lines(text);
    let last_line = text.lines().count() + 1;
    let (first, fields) = lines.next().ok_or_else(|| parse_error(1, "empty file: expected the keyword `OFF`"))?;
    if fields[0] != "OFF" {
        return Err(parse_error(first, format!("expected the keyword `OFF`, found {:?}", fields[0])));
    }
    let (count_line, counts) = if fields.len() > 1 {
        (first, fields[1..].to_vec())
    } else {
        lines
            .next()
            .ok_or_else(|| parse_error(last_line, "expected `#vertices #faces #edges`, found the end of the file"))?
    };
    if counts.len() < 2 || counts.len() > 3 {
        return Err(parse_error(
            count_line,
            format!("expected `#vertices #faces #edges` (2 or 3 counts), found {} fields", counts.len()),
        ));
    }
    let nv = count(count_line, counts[0], "the number of vertices")?;
    let nf = count(count_line, counts[1], "the number of faces")?;
    if let Some(ne) = counts.get(2) {
        count(count_line, ne, "the number of edges")?;
    }
    if nv > u32::MAX as usize {
        return Err(parse_error(count_line, format!("{nv} vertices: at most {} are supported", u32::MAX)));
    }
    // Each vertex line holds at least 6 bytes ("0 0 0\n"), each face line 8.
    let mut vertices = Vec::with_capacity(3 * nv.min(text.len() / 6));
    for i in 0..nv {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(last_line, format!("expected vertex {} of {nv} (`x y z`), found the end of the file", i + 1))
        })?;
        if fields.len() < 3 {
            return Err(parse_error(
                line,
                format!("expected vertex {} of {nv} (`x y z`), found {} fields", i + 1, fields.len()),
            ));
        }
        for (k, what) in ["x", "y", "z"].iter().enumerate() {
            vertices.push(number(line, fields[k], what)?);
        }
    }
    let mut triangles = Vec::with_capacity(3 * nf.min(text.len() / 8));
    let mut ids = Vec::new();
    for i in 0..nf {
        let (line, fields) = lines.next().ok_or_else(|| {
            parse_error(
                last_line,
                format!("expected face {} of {nf} (`k i_1 ... i_k`), found the end of the file", i + 1),
            )
        })?;
        let k = count(line, fields[0], "the number of vertices of the face")?;
        if fields.len() - 1 < k {
            return Err(parse_error(
                line,
                format!("the face has {k} vertices: expected {k} ids, found {}", fields.len() - 1),
            ));
        }
        ids.clear();
        for f in &fields[1..=k] {
            ids.push(count(line, f, "a vertex id")? as u64);
        }
        push_face(&ids, nv, &mut triangles, |m| parse_error(line, m))?;
    }
    if let Some((line, _)) = lines.next() {
        return Err(parse_error(line, format!("expected the end of the file after {nv} vertices and {nf} faces")));
    }
    Ok(Surface { vertices, triangles })
}

/// A PLY number type.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

#[derive(Debug, Clone)]
enum Property {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Debug, Clone)]
struct Element {
    name: String,
    count: usize,
    /// (name, type) per property.
    properties: Vec<(String, Property)>,
    line: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    Little,
    Big,
}

/// The parsed header: encoding, elements, and the byte offset and line number where the body starts.
struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    body: usize,
    body_line: usize,
}

fn read_header(bytes: &[u8]) -> Result<Header> {
    let mut pos = 0;
    let mut line = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        line += 1;
        let Some(len) = bytes[pos..].iter().position(|&b| b == b'\n') else {
            return Err(parse_error(line, "expected `end_header`, found the end of the file"));
        };
        let raw = &bytes[pos..pos + len];
        pos += len + 1;
        let text = std::str::from_utf8(raw).map_err(|_| parse_error(line, "the header is not text (invalid UTF-8)"))?;
        let fields: Vec<&str> = text.split_whitespace().collect();
        if line == 1 {
            if fields != ["ply"] {
                return Err(parse_error(1, format!("expected the magic word `ply`, found {:?}", text.trim_end())));
            }
            continue;
        }
        match fields.first().copied() {
            None | Some("comment") | Some("obj_info") => {}
            Some("format") => {
                encoding = Some(match fields.get(1).copied() {
                    Some("ascii") => Encoding::Ascii,
                    Some("binary_little_endian") => Encoding::Little,
                    Some("binary_big_endian") => Encoding::Big,
                    other => {
                        return Err(parse_error(
                            line,
                            format!("expected `ascii`, `binary_little_endian` or `binary_big_endian`, found {other:?}"),
                        ))
                    }
                });
            }
            Some("element") => {
                if fields.len() != 3 {
                    return Err(parse_error(line, "expected `element <name> <count>`"));
                }
                let n = count(line, fields[2], "the element count")?;
                elements.push(Element { name: fields[1].to_string(), count: n, properties: Vec::new(), line });
            }
            Some("property") => {
                let element =
                    elements.last_mut().ok_or_else(|| parse_error(line, "a property before any `element` line"))?;
                let ty = |name: &str| {
                    Scalar::parse(name).ok_or_else(|| {
                        parse_error(line, format!("expected a PLY number type (char ... double), found {name:?}"))
                    })
                };
                let property = match fields.as_slice() {
                    ["property", "list", c, i, name] => {
                        (name.to_string(), Property::List { count: ty(c)?, item: ty(i)? })
                    }
                    ["property", t, name] if *t != "list" => (name.to_string(), Property::Scalar(ty(t)?)),
                    _ => {
                        return Err(parse_error(
                            line,
                            "expected `property <type> <name>` or `property list <count type> <item type> <name>`",
                        ))
                    }
                };
                element.properties.push(property);
            }
            Some("end_header") => break,
            Some(other) => return Err(parse_error(line, format!("unknown header line starting with {other:?}"))),
        }
    }
    let encoding = encoding.ok_or_else(|| parse_error(line, "no `format` line before `end_header`"))?;
    Ok(Header { encoding, elements, body: pos, body_line: line + 1 })
}

/// Where the vertex coordinates and face ids are in the elements.
struct Layout {
    /// Index of the vertex element, and the property positions of x, y, z.
    vertex: Option<(usize, [usize; 3])>,
    /// Index of the face element, and the position of its id list.
    face: Option<(usize, usize)>,
}

fn layout(header: &Header) -> Result<Layout> {
    let mut vertex = None;
    let mut face = None;
    for (e, element) in header.elements.iter().enumerate() {
        if element.name == "vertex" && vertex.is_none() {
            let mut xyz = [usize::MAX; 3];
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                match element.properties.iter().position(|(name, _)| name == axis) {
                    Some(p) if matches!(element.properties[p].1, Property::Scalar(_)) => xyz[k] = p,
                    Some(_) => {
                        return Err(parse_error(
                            element.line,
                            format!("vertex property {axis} is a list: expected a number"),
                        ))
                    }
                    None => {
                        return Err(parse_error(element.line, format!("the vertex element has no property {axis}")))
                    }
                }
            }
            if element.count > u32::MAX as usize {
                return Err(parse_error(
                    element.line,
                    format!("{} vertices: at most {} are supported", element.count, u32::MAX),
                ));
            }
            vertex = Some((e, xyz));
        } else if element.name == "face" && face.is_none() {
            if let Some(p) = element.properties.iter().position(|(name, property)| {
                (name == "vertex_indices" || name == "vertex_index") && matches!(property, Property::List { .. })
            }) {
                face = Some((e, p));
            }
        }
    }
    if let (Some((v, _)), Some((f, _))) = (vertex, face) {
        if f < v {
            return Err(parse_error(header.elements[f].line, "the face element comes before the vertex element"));
        }
    }
    Ok(Layout { vertex, face })
}

/// Reads a `.ply` file, ASCII or binary: the vertex coordinates, and the faces as triangles.
pub fn read_ply(bytes: &[u8]) -> Result<Surface> {
    let header = read_header(bytes)?;
    let layout = layout(&header)?;
    match header.encoding {
        Encoding::Ascii => read_ply_ascii(bytes, &header, &layout),
        Encoding::Little | Encoding::Big => read_ply_binary(bytes, &header, &layout),
    }
}

/// The tokens of the ASCII body with their line numbers.
struct Tokens<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    current: std::str::SplitWhitespace<'a>,
    line: usize,
    first_line: usize,
    last_line: usize,
}

impl<'a> Tokens<'a> {
    fn next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            if let Some(t) = self.current.next() {
                return Some((self.line, t));
            }
            let (i, l) = self.lines.next()?;
            self.line = self.first_line + i;
            self.current = l.split_whitespace();
        }
    }
}

fn ascii_integer(line: usize, field: &str, what: &str) -> Result<u64> {
    field
        .parse::<u64>()
        .map_err(|_| parse_error(line, format!("expected {what} (a non-negative integer), found {field:?}")))
}

fn read_ply_ascii(bytes: &[u8], header: &Header, layout: &Layout) -> Result<Surface> {
    let body = text(&bytes[header.body..], header.body_line)?;
    let last_line = header.body_line + body.lines().count();
    let mut tokens = Tokens {
        lines: body.lines().enumerate(),
        current: "".split_whitespace(),
        line: header.body_line,
        first_line: header.body_line,
        last_line,
    };
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut n_vertices = 0;
    let mut ids = Vec::new();
    for (e, element) in header.elements.iter().enumerate() {
        let is_vertex = layout.vertex.is_some_and(|(v, _)| v == e);
        let is_face = layout.face.is_some_and(|(f, _)| f == e);
        if is_vertex {
            // Each vertex takes at least two bytes per property.
            vertices.reserve(3 * element.count.min(body.len() / 2));
            n_vertices = element.count;
        }
        if element.properties.is_empty() {
            // No tokens to read, however many the header lists (see the binary reader).
            continue;
        }
        for i in 0..element.count {
            let mut xyz = [0.0; 3];
            for (p, (name, property)) in element.properties.iter().enumerate() {
                let mut take = |what: &str| {
                    tokens.next().ok_or_else(|| {
                        parse_error(
                            tokens.last_line,
                            format!(
                                "expected {what} of {} {} of {}, found the end of the file",
                                element.name,
                                i + 1,
                                element.count
                            ),
                        )
                    })
                };
                match property {
                    Property::Scalar(_) => {
                        let (line, t) = take(&format!("property {name}"))?;
                        let v = number(line, t, &format!("{} {} property {name}", element.name, i + 1))?;
                        if let Some((_, axes)) = layout.vertex.filter(|_| is_vertex) {
                            if let Some(k) = axes.iter().position(|&a| a == p) {
                                xyz[k] = v;
                            }
                        }
                    }
                    Property::List { .. } => {
                        let (line, t) = take(&format!("the length of list {name}"))?;
                        let k = ascii_integer(line, t, &format!("the length of list {name}"))?;
                        let wanted = is_face && layout.face.is_some_and(|(_, l)| l == p);
                        ids.clear();
                        for _ in 0..k {
                            let (line, t) = take(&format!("an item of list {name}"))?;
                            if wanted {
                                ids.push(ascii_integer(line, t, "a vertex id")?);
                            } else {
                                number(line, t, &format!("an item of list {name}"))?;
                            }
                        }
                        if wanted {
                            push_face(&ids, n_vertices, &mut triangles, |m| parse_error(line, m))?;
                        }
                    }
                }
            }
            if is_vertex {
                vertices.extend(xyz);
            }
        }
    }
    if let Some((line, t)) = tokens.next() {
        return Err(parse_error(
            line,
            format!("expected the end of the file after the elements the header lists, found {t:?}"),
        ));
    }
    Ok(Surface { vertices, triangles })
}

/// A reader of big- or little-endian values that names byte offsets in its errors.
struct Binary<'a> {
    bytes: &'a [u8],
    pos: usize,
    big: bool,
}

fn binary_error(offset: usize, message: impl core::fmt::Display) -> Error {
    Error::InvalidArgument { argument: "ply", message: format!("byte offset {offset}: {message}") }
}

impl Binary<'_> {
    fn take<const N: usize>(&mut self, what: &dyn Fn() -> String) -> Result<[u8; N]> {
        let Some(chunk) = self.bytes.get(self.pos..self.pos + N) else {
            return Err(binary_error(
                self.pos,
                format!("expected {} ({N} bytes), found the end of the file ({} bytes)", what(), self.bytes.len()),
            ));
        };
        self.pos += N;
        let mut out = [0u8; N];
        out.copy_from_slice(chunk);
        if self.big {
            out.reverse();
        }
        Ok(out)
    }

    /// A value of type `ty` as f64 (exact for every PLY type).
    fn value(&mut self, ty: Scalar, what: &dyn Fn() -> String) -> Result<f64> {
        Ok(match ty {
            Scalar::I8 => i8::from_le_bytes(self.take::<1>(what)?) as f64,
            Scalar::U8 => u8::from_le_bytes(self.take::<1>(what)?) as f64,
            Scalar::I16 => i16::from_le_bytes(self.take::<2>(what)?) as f64,
            Scalar::U16 => u16::from_le_bytes(self.take::<2>(what)?) as f64,
            Scalar::I32 => i32::from_le_bytes(self.take::<4>(what)?) as f64,
            Scalar::U32 => u32::from_le_bytes(self.take::<4>(what)?) as f64,
            Scalar::F32 => f32::from_le_bytes(self.take::<4>(what)?) as f64,
            Scalar::F64 => f64::from_le_bytes(self.take::<8>(what)?),
        })
    }

    /// A non-negative integer value (a list length or a vertex id).
    fn integer(&mut self, ty: Scalar, what: &dyn Fn() -> String) -> Result<u64> {
        let at = self.pos;
        let v = self.value(ty, what)?;
        if !(v >= 0.0 && v.fract() == 0.0 && v < 2f64.powi(53)) {
            return Err(binary_error(at, format!("expected {} (a non-negative integer), found {v}", what())));
        }
        Ok(v as u64)
    }
}

fn read_ply_binary(bytes: &[u8], header: &Header, layout: &Layout) -> Result<Surface> {
    let mut r = Binary { bytes, pos: header.body, big: header.encoding == Encoding::Big };
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut n_vertices = 0;
    let mut ids = Vec::new();
    for (e, element) in header.elements.iter().enumerate() {
        let is_vertex = layout.vertex.is_some_and(|(v, _)| v == e);
        let is_face = layout.face.is_some_and(|(f, _)| f == e);
        // An element of scalars only has a fixed size: check that the file holds it all.
        let mut fixed = 0usize;
        let mut least = 0usize;
        for (_, property) in &element.properties {
            match property {
                Property::Scalar(s) => {
                    fixed += s.size();
                    least += s.size();
                }
                Property::List { count, .. } => {
                    fixed = usize::MAX / 2;
                    least += count.size();
                }
            }
        }
        let remaining = bytes.len() - r.pos;
        let fits = matches!(element.count.checked_mul(fixed), Some(need) if need <= remaining);
        if fixed < usize::MAX / 2 && !fits {
            return Err(binary_error(
                r.pos,
                format!(
                    "the header lists {} {} elements of {fixed} bytes, but only {remaining} bytes remain",
                    element.count, element.name
                ),
            ));
        }
        if is_vertex {
            vertices.reserve(3 * element.count.min(remaining / least.max(1)));
            n_vertices = element.count;
        }
        if element.properties.is_empty() {
            // Elements without properties take no bytes: however many the header lists (found by
            // fuzzing: 7e13 of them made the loop below run for hours), there is nothing to read.
            continue;
        }
        for i in 0..element.count {
            let mut xyz = [0.0; 3];
            for (p, (name, property)) in element.properties.iter().enumerate() {
                match *property {
                    Property::Scalar(ty) => {
                        let at = r.pos;
                        let v = r.value(ty, &|| {
                            format!("property {name} of {} {} of {}", element.name, i + 1, element.count)
                        })?;
                        if let Some((_, axes)) = layout.vertex.filter(|_| is_vertex) {
                            if let Some(k) = axes.iter().position(|&a| a == p) {
                                if !v.is_finite() {
                                    return Err(binary_error(
                                        at,
                                        format!("vertex {} coordinate {name} is {v}: expected a finite number", i + 1),
                                    ));
                                }
                                xyz[k] = v;
                            }
                        }
                    }
                    Property::List { count, item } => {
                        let k =
                            r.integer(count, &|| format!("the length of list {name} of {} {}", element.name, i + 1))?;
                        let wanted = is_face && layout.face.is_some_and(|(_, l)| l == p);
                        let at = r.pos;
                        let size = (k as u128) * item.size() as u128;
                        if size > (bytes.len() - r.pos) as u128 {
                            return Err(binary_error(
                                r.pos,
                                format!(
                                    "list {name} of {} {} has {k} items, more than the rest of the file holds",
                                    element.name,
                                    i + 1
                                ),
                            ));
                        }
                        ids.clear();
                        for _ in 0..k {
                            if wanted {
                                ids.push(r.integer(item, &|| format!("a vertex id of face {}", i + 1))?);
                            } else {
                                r.value(item, &|| format!("an item of list {name}"))?;
                            }
                        }
                        if wanted {
                            push_face(&ids, n_vertices, &mut triangles, |m| {
                                binary_error(at, format!("face {}: {m}", i + 1))
                            })?;
                        }
                    }
                }
            }
            if is_vertex {
                vertices.extend(xyz);
            }
        }
    }
    let rest = &bytes[r.pos..];
    if rest.iter().any(|b| !b.is_ascii_whitespace()) {
        return Err(binary_error(
            r.pos,
            format!(
                "expected the end of the file after the elements the header lists, found {} more bytes",
                rest.len()
            ),
        ));
    }
    Ok(Surface { vertices, triangles })
}

/// Appends a line per vertex (`x y z`) and a line per triangle (its ids plus `base`), each line
/// starting with its prefix (`[vertex, triangle]`): the lists of `.off`, ASCII `.ply` and `.obj`.
fn push_lists(out: &mut String, vertices: &[f64], triangles: &[u32], prefix: [&str; 2], base: u64) {
    for p in vertices.chunks_exact(3) {
        let _ = writeln!(out, "{}{} {} {}", prefix[0], p[0], p[1], p[2]);
    }
    for t in triangles.chunks_exact(3) {
        let _ = writeln!(out, "{}{} {} {}", prefix[1], t[0] as u64 + base, t[1] as u64 + base, t[2] as u64 + base);
    }
}

/// Writes a surface as `format` (`Off`, `Ply` in ASCII, or `Obj`) after checking it: `vertices`
/// x, y, z each and finite, `triangles` three ids each, every id a vertex.
///
/// # Errors
/// [`Error::OddLength`], [`Error::NonFinite`] naming `vertices` or `triangles`;
/// [`Error::InvalidArgument`] naming `triangles` for an id that is not a vertex, `format` for
/// [`Format::Xyz`] (a point format: no triangles).
pub fn write(vertices: &[f64], triangles: &[u32], format: Format) -> Result<String> {
    if vertices.len() % 3 != 0 {
        return Err(Error::OddLength { argument: "vertices", len: vertices.len(), dim: 3 });
    }
    if triangles.len() % 3 != 0 {
        return Err(Error::OddLength { argument: "triangles", len: triangles.len(), dim: 3 });
    }
    if let Some(index) = vertices.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite { argument: "vertices", index, value: vertices[index] });
    }
    let n = vertices.len() / 3;
    if let Some(k) = triangles.iter().position(|&v| v as usize >= n) {
        return Err(Error::InvalidArgument {
            argument: "triangles",
            message: format!("vertex id {} at index {k} is out of range, there are {n} vertices", triangles[k]),
        });
    }
    match format {
        Format::Off => Ok(write_off(vertices, triangles)),
        Format::Ply => Ok(write_ply(vertices, triangles)),
        Format::Obj => Ok(write_obj(vertices, triangles)),
        Format::Xyz => Err(Error::InvalidArgument {
            argument: "format",
            message: "xyz holds points only: expected off, ply or obj to write a surface".into(),
        }),
    }
}

/// Writes an `.off` file of `vertices` (x, y, z each) and `triangles` (three 0-based ids each).
pub fn write_off(vertices: &[f64], triangles: &[u32]) -> String {
    let (nv, nt) = (vertices.len() / 3, triangles.len() / 3);
    let mut out = String::with_capacity(24 * nv + 16 * nt + 32);
    let _ = writeln!(out, "OFF\n# Generated by crustmesh\n{nv} {nt} 0");
    push_lists(&mut out, vertices, triangles, ["", "3 "], 0);
    out
}

/// Writes an ASCII `.ply` file: double coordinates, and faces as `vertex_indices` lists.
pub fn write_ply(vertices: &[f64], triangles: &[u32]) -> String {
    let (nv, nt) = (vertices.len() / 3, triangles.len() / 3);
    let mut out = String::with_capacity(24 * nv + 16 * nt + 256);
    let _ = write!(
        out,
        "ply\nformat ascii 1.0\ncomment Generated by crustmesh\nelement vertex {nv}\nproperty double x\n\
         property double y\nproperty double z\nelement face {nt}\nproperty list uchar uint vertex_indices\nend_header\n"
    );
    push_lists(&mut out, vertices, triangles, ["", "3 "], 0);
    out
}

/// Writes a Wavefront `.obj` file: `v x y z` lines, then `f a b c` lines with 1-based ids.
pub fn write_obj(vertices: &[f64], triangles: &[u32]) -> String {
    let (nv, nt) = (vertices.len() / 3, triangles.len() / 3);
    let mut out = String::with_capacity(24 * nv + 16 * nt + 32);
    out.push_str("# Generated by crustmesh\n");
    push_lists(&mut out, vertices, triangles, ["v ", "f "], 1);
    out
}

/// Reads the `.obj` files [`write_obj`] writes (and simple others): `v x y z [w]` and `f` lines
/// (`f a b c ...`, `a/t/n` references allowed, negative ids relative to the end); other lines
/// ignored. Faces are fan-triangulated.
pub fn read_obj(text: &str) -> Result<Surface> {
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut ids = Vec::new();
    for (line, raw) in text.lines().enumerate() {
        let line = line + 1;
        let raw = raw.split('#').next().unwrap_or("");
        let mut fields = raw.split_whitespace();
        match fields.next() {
            Some("v") => {
                let f: Vec<&str> = fields.collect();
                if f.len() < 3 {
                    return Err(parse_error(line, format!("expected `v x y z`, found {} numbers", f.len())));
                }
                for (k, what) in ["x", "y", "z"].iter().enumerate() {
                    vertices.push(number(line, f[k], what)?);
                }
            }
            Some("f") => {
                let n = vertices.len() / 3;
                ids.clear();
                for f in fields {
                    let first = f.split('/').next().unwrap_or("");
                    let id: i64 = first
                        .parse()
                        .map_err(|_| parse_error(line, format!("expected a vertex id (an integer), found {f:?}")))?;
                    let id = match id {
                        0 => return Err(parse_error(line, "vertex id 0: OBJ ids start at 1")),
                        i if i > 0 => i as u64 - 1,
                        i => match (n as i64).checked_add(i) {
                            Some(j) if j >= 0 => j as u64,
                            _ => {
                                return Err(parse_error(line, format!("vertex id {i} reaches before the first vertex")))
                            }
                        },
                    };
                    ids.push(id);
                }
                push_face(&ids, n, &mut triangles, |m| parse_error(line, m))?;
            }
            _ => {}
        }
    }
    Ok(Surface { vertices, triangles })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary_ply(vertices: &[f64], triangles: &[u32], big: bool) -> Vec<u8> {
        let (nv, nt) = (vertices.len() / 3, triangles.len() / 3);
        let format = if big { "binary_big_endian" } else { "binary_little_endian" };
        let mut out = format!(
            "ply\nformat {format} 1.0\nelement vertex {nv}\nproperty float x\nproperty double y\n\
             property int z\nproperty uchar red\nelement face {nt}\nproperty list uchar int vertex_indices\nend_header\n"
        )
        .into_bytes();
        for p in vertices.chunks_exact(3) {
            let (x, y, z) = (p[0] as f32, p[1], p[2] as i32);
            if big {
                out.extend(x.to_be_bytes());
                out.extend(y.to_be_bytes());
                out.extend(z.to_be_bytes());
            } else {
                out.extend(x.to_le_bytes());
                out.extend(y.to_le_bytes());
                out.extend(z.to_le_bytes());
            }
            out.push(200);
        }
        for t in triangles.chunks_exact(3) {
            out.push(3);
            for &i in t {
                out.extend(if big { (i as i32).to_be_bytes() } else { (i as i32).to_le_bytes() });
            }
        }
        out
    }

    fn tetrahedron() -> (Vec<f64>, Vec<u32>) {
        (vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3])
    }

    fn awkward() -> Vec<f64> {
        vec![0.1, -1e-300, 1.0 / 3.0, 123456.789e200, -0.0, 2f64.powi(-1074), 7.0, 8.5, -9.25]
    }

    fn line_of(e: Error) -> usize {
        match e {
            Error::Parse { line, .. } => line,
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    fn offset_of(e: Error) -> usize {
        match e {
            Error::InvalidArgument { argument: "ply", message } => {
                let rest = message.strip_prefix("byte offset ").unwrap_or_else(|| panic!("{message}"));
                rest.split(':').next().unwrap().parse().unwrap()
            }
            other => panic!("expected a binary error, got {other:?}"),
        }
    }

    #[test]
    fn round_trips_are_exact() {
        let (_, triangles) = tetrahedron();
        let v = [awkward(), vec![1.0, 2.0, 3.0]].concat();
        let off = read_off(&write_off(&v, &triangles)).unwrap();
        assert_eq!((off.vertices.as_slice(), off.triangles.as_slice()), (v.as_slice(), triangles.as_slice()));
        let ply = read_ply(write_ply(&v, &triangles).as_bytes()).unwrap();
        assert_eq!((ply.vertices.as_slice(), ply.triangles.as_slice()), (v.as_slice(), triangles.as_slice()));
        let obj = read_obj(&write_obj(&v, &triangles)).unwrap();
        assert_eq!((obj.vertices.as_slice(), obj.triangles.as_slice()), (v.as_slice(), triangles.as_slice()));
        // -0.0 keeps its sign.
        assert!(off.vertices[4].is_sign_negative() && ply.vertices[4].is_sign_negative());
        // Empty surfaces.
        assert_eq!(read_off(&write_off(&[], &[])).unwrap(), Surface::default());
        assert_eq!(read_ply(write_ply(&[], &[]).as_bytes()).unwrap(), Surface::default());
        assert_eq!(read_obj(&write_obj(&[], &[])).unwrap(), Surface::default());
    }

    #[test]
    fn binary_ply_both_endiannesses() {
        let (v, t) = tetrahedron();
        let v: Vec<f64> = v.iter().map(|x| x * 3.0 - 1.0).collect();
        for big in [false, true] {
            let bytes = binary_ply(&v, &t, big);
            let s = read_ply(&bytes).unwrap();
            assert_eq!(s.vertices, v);
            assert_eq!(s.triangles, t);
            assert_eq!(read(&bytes, Format::Ply).unwrap(), s);
        }
        // Each type: 0.5 as float and double; -3 as char, short, int; 200 as uchar ushort uint.
        for (ty, le, be, want) in [
            ("float", 0.5f32.to_le_bytes().to_vec(), 0.5f32.to_be_bytes().to_vec(), 0.5),
            ("double", 0.5f64.to_le_bytes().to_vec(), 0.5f64.to_be_bytes().to_vec(), 0.5),
            ("char", vec![0xfd], vec![0xfd], -3.0),
            ("int16", (-3i16).to_le_bytes().to_vec(), (-3i16).to_be_bytes().to_vec(), -3.0),
            ("int", (-3i32).to_le_bytes().to_vec(), (-3i32).to_be_bytes().to_vec(), -3.0),
            ("uchar", vec![200], vec![200], 200.0),
            ("ushort", 200u16.to_le_bytes().to_vec(), 200u16.to_be_bytes().to_vec(), 200.0),
            ("uint32", 200u32.to_le_bytes().to_vec(), 200u32.to_be_bytes().to_vec(), 200.0),
        ] {
            for (format, value) in [("binary_little_endian", &le), ("binary_big_endian", &be)] {
                let mut bytes = format!(
                    "ply\nformat {format} 1.0\nelement vertex 1\nproperty {ty} x\nproperty {ty} y\nproperty {ty} z\nend_header\n"
                )
                .into_bytes();
                for _ in 0..3 {
                    bytes.extend(value.iter());
                }
                assert_eq!(read_ply(&bytes).unwrap().vertices, [want; 3], "{ty} {format}");
            }
        }
    }

    #[test]
    fn ply_ascii_with_extras_and_polygons() {
        let text = "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info x\r\nelement vertex 4\r\n\
                    property float nx\r\nproperty float z\r\nproperty float y\r\nproperty float x\r\n\
                    element edge 1\r\nproperty int a\r\nproperty int b\r\n\
                    element face 1\r\nproperty uchar flags\r\nproperty list uchar int vertex_index\r\nend_header\r\n\
                    9 1 2 3\r\n9 4 5 6\r\n9 7 8 9\r\n9 10 11 12\r\n0 1\r\n5 4 0 1 2 3\r\n";
        let s = read_ply(text.as_bytes()).unwrap();
        assert_eq!(s.vertices, [3.0, 2.0, 1.0, 6.0, 5.0, 4.0, 9.0, 8.0, 7.0, 12.0, 11.0, 10.0]);
        assert_eq!(s.triangles, [0, 1, 2, 0, 2, 3]);
        // A point cloud: no faces.
        let cloud = "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\nend_header\n1 2 3\n4 5 6\n";
        assert_eq!(
            read_ply(cloud.as_bytes()).unwrap(),
            Surface { vertices: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0], triangles: vec![] }
        );
    }

    #[test]
    fn xyz_and_off_details() {
        assert_eq!(
            read_xyz("# scan\n1 2 3 0 0 1\n\n4,5,6\n7\t8\t9 # tail\n").unwrap(),
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
        assert_eq!(read_xyz("").unwrap(), Vec::<f64>::new());
        let off = read_off("OFF 4 2 0\n0 0 0\n1 0 0 255 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 0.5 0.5 0.5\n3 0 1 2\n").unwrap();
        assert_eq!(off.triangles, [0, 1, 2, 0, 2, 3, 0, 1, 2]);
        assert_eq!(read(b"1 2 3\n", Format::Xyz).unwrap().vertices, [1.0, 2.0, 3.0]);
        assert_eq!(Format::from_path("a/b.PLY"), Some(Format::Ply));
        assert_eq!(Format::from_path("bunny.xyz"), Some(Format::Xyz));
        assert_eq!(Format::from_path("mesh.off"), Some(Format::Off));
        assert_eq!(Format::from_path("mesh"), None);
    }

    #[test]
    fn text_errors_name_the_line() {
        // xyz: too few fields, a non-number, a non-finite value, invalid UTF-8.
        assert_eq!(line_of(read_xyz("1 2 3\n4 5\n").unwrap_err()), 2);
        assert_eq!(line_of(read_xyz("1 2 3\n\n4 five 6\n").unwrap_err()), 3);
        assert_eq!(line_of(read_xyz("1 2 inf\n").unwrap_err()), 1);
        assert_eq!(line_of(read_xyz("1 2 1e999\n").unwrap_err()), 1);
        assert_eq!(line_of(read(b"1 2 3\n4 5 \xff\n", Format::Xyz).unwrap_err()), 2);
        // off: keyword, counts, truncated, too many lines, bad ids, short faces.
        assert_eq!(line_of(read_off("").unwrap_err()), 1);
        assert_eq!(line_of(read_off("PLY\n").unwrap_err()), 1);
        assert_eq!(line_of(read_off("OFF\n3 x 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_off("OFF\n-3 1 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_off("OFF\n99999999999999999999999 1 0\n").unwrap_err()), 2);
        let e = read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n").unwrap_err();
        assert_eq!(line_of(e.clone()), 5);
        assert!(e.to_string().contains("vertex 3 of 3"), "{e}");
        assert_eq!(line_of(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n").unwrap_err()), 6);
        assert_eq!(line_of(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").unwrap_err()), 6);
        assert_eq!(line_of(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n").unwrap_err()), 6);
        assert_eq!(line_of(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").unwrap_err()), 6);
        assert_eq!(line_of(read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n").unwrap_err()), 7);
        assert_eq!(line_of(read_off("OFF\n3 0 0\n0 0 0\n1 0 nan\n0 1 0\n").unwrap_err()), 4);
        // A huge count in a tiny file: an error, not an allocation.
        assert_eq!(line_of(read_off("OFF\n18446744073709551615 0 0\n0 0 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_off("OFF\n1 1000000000000 0\n0 0 0\n").unwrap_err()), 4);
        // ply header and ascii body.
        assert_eq!(line_of(read_ply(b"").unwrap_err()), 1);
        assert_eq!(line_of(read_ply(b"plx\nformat ascii 1.0\nend_header\n").unwrap_err()), 1);
        assert_eq!(line_of(read_ply(b"ply\nformat ascii 1.0\nelement vertex 1\n").unwrap_err()), 4);
        assert_eq!(line_of(read_ply(b"ply\nformat utf16 1.0\nend_header\n").unwrap_err()), 2);
        assert_eq!(line_of(read_ply(b"ply\nformat ascii 1.0\nelement vertex many\nend_header\n").unwrap_err()), 3);
        assert_eq!(
            line_of(read_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n").unwrap_err()),
            4
        );
        assert_eq!(line_of(read_ply(b"ply\nformat ascii 1.0\nproperty float x\nend_header\n").unwrap_err()), 3);
        assert_eq!(
            line_of(
                read_ply(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n")
                    .unwrap_err()
            ),
            3
        );
        assert_eq!(line_of(read_ply(b"ply\nelement vertex 0\nend_header\n").unwrap_err()), 3);
        assert_eq!(line_of(read_ply(b"ply\nformat ascii 1.0\nbogus\nend_header\n").unwrap_err()), 3);
        let head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n\
                    element face 1\nproperty list uchar int vertex_indices\nend_header\n";
        let ok = format!("{head}0 0 0\n1 0 0\n3 0 1 1\n");
        assert_eq!(read_ply(ok.as_bytes()).unwrap().triangles, [0, 1, 1]);
        assert_eq!(line_of(read_ply(format!("{head}0 0 0\n1 0\n").as_bytes()).unwrap_err()), 12);
        assert_eq!(line_of(read_ply(format!("{head}0 0 0\n1 0 x\n3 0 1 1\n").as_bytes()).unwrap_err()), 11);
        assert_eq!(line_of(read_ply(format!("{head}0 0 0\n1 0 0\n3 0 1 2\n").as_bytes()).unwrap_err()), 12);
        assert_eq!(line_of(read_ply(format!("{head}0 0 0\n1 0 0\n-3 0 1 2\n").as_bytes()).unwrap_err()), 12);
        assert_eq!(line_of(read_ply(format!("{head}0 0 0\n1 0 0\n3 0 1 1\n7\n").as_bytes()).unwrap_err()), 13);
        let e = read_ply(format!("{head}0 0 0\n1 0 0\n3 0 1 1\n7\n").as_bytes()).unwrap_err();
        assert!(e.to_string().starts_with("line 13: expected the end of the file"), "{e}");
        let huge = "ply\nformat ascii 1.0\nelement vertex 999999999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n";
        assert_eq!(line_of(read_ply(huge.as_bytes()).unwrap_err()), 3);
        let huge = "ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n";
        assert_eq!(line_of(read_ply(huge.as_bytes()).unwrap_err()), 9);
        assert_eq!(line_of(read_ply(&[head.as_bytes(), b"0 0 0\n\xff"].concat()).unwrap_err()), 11);
        // obj
        assert_eq!(line_of(read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").unwrap_err()), 4);
        assert_eq!(line_of(read_obj("v 0 0 0\nv 1 0\n").unwrap_err()), 2);
        assert_eq!(line_of(read_obj("v 0 0 0\nf 0 1 1\n").unwrap_err()), 2);
        assert_eq!(
            read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3/1/1 -2/2/1 -1/3/1\n").unwrap().triangles,
            [0, 1, 2]
        );
    }

    #[test]
    fn binary_errors_name_the_offset() {
        let (v, t) = tetrahedron();
        let good = binary_ply(&v, &t, false);
        let body = good.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
        // Truncated anywhere: an error, and inside the vertex block the check of the block size.
        for cut in 0..good.len() {
            let e = read_ply(&good[..cut]).unwrap_err();
            if cut >= body {
                let at = offset_of(e);
                assert!(at >= body && at <= cut, "cut {cut}: offset {at}");
            }
        }
        let vertex_bytes = 4 * 17;
        assert_eq!(offset_of(read_ply(&good[..body + 10]).unwrap_err()), body);
        // Cut inside the faces: the offset of the first missing value.
        let faces = body + vertex_bytes;
        assert_eq!(offset_of(read_ply(&good[..faces + 3]).unwrap_err()), faces + 1);
        // A bad vertex id, at its offset.
        let mut bad = good.clone();
        bad[faces + 1..faces + 5].copy_from_slice(&7i32.to_le_bytes());
        assert_eq!(offset_of(read_ply(&bad).unwrap_err()), faces + 1);
        let mut bad = good.clone();
        bad[faces + 1..faces + 5].copy_from_slice(&(-1i32).to_le_bytes());
        assert_eq!(offset_of(read_ply(&bad).unwrap_err()), faces + 1);
        // A list length larger than the file.
        let mut bad = good.clone();
        bad[faces] = 255;
        assert_eq!(offset_of(read_ply(&bad).unwrap_err()), faces + 1);
        // A NaN coordinate.
        let mut bad = good.clone();
        bad[body..body + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        assert_eq!(offset_of(read_ply(&bad).unwrap_err()), body);
        // Trailing garbage.
        let mut bad = good.clone();
        bad.extend([1, 2, 3]);
        assert_eq!(offset_of(read_ply(&bad).unwrap_err()), good.len());
        // A header count far beyond the file.
        let huge = b"ply\nformat binary_big_endian 1.0\nelement vertex 4000000000\nproperty double x\nproperty double y\nproperty double z\nend_header\n\0\0\0";
        let e = read_ply(huge).unwrap_err();
        assert!(e.to_string().contains("only 3 bytes remain"), "{e}");
        let huge = b"ply\nformat binary_big_endian 1.0\nelement vertex 18446744073709551615\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
        assert!(read_ply(huge).is_err());
        let huge = b"ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty double x\nproperty double y\nproperty double z\nelement face 18446744073709551615\nproperty list uint uint vertex_indices\nend_header\n\xff\xff\xff\xff";
        assert!(offset_of(read_ply(huge).unwrap_err()) > 0);
        // Garbage: every prefix of a pseudo-random byte string, and random bodies after a header.
        let mut state = 0x1234_5678_9abc_def0u64;
        let mut noise = Vec::new();
        for _ in 0..4096 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            noise.push((state >> 24) as u8);
        }
        for len in (0..noise.len()).step_by(97) {
            assert!(read_ply(&noise[..len]).is_err());
            let mut file = good[..body].to_vec();
            file.extend(&noise[..len]);
            let _ = read_ply(&file);
            let _ = read(&noise[..len], Format::Off);
            let _ = read(&noise[..len], Format::Xyz);
        }
    }

    #[test]
    fn reads_the_shared_scans() {
        // The repository's copies of the scans (web/data/points3d/README.md).
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/data/points3d/");
        for (name, count) in [("bunny.xyz", 5295), ("horse.xyz", 5014)] {
            let bytes = std::fs::read(format!("{root}{name}")).unwrap_or_else(|e| panic!("{root}{name}: {e}"));
            let s = read(&bytes, Format::from_path(name).unwrap()).unwrap();
            assert_eq!(s.len(), count, "{name}");
            assert!(s.triangles.is_empty());
            assert!(s.vertices.iter().all(|x| x.is_finite() && x.abs() <= 1.5), "{name}");
            // And through the writers and back.
            assert_eq!(read_off(&write_off(&s.vertices, &[])).unwrap().vertices, s.vertices);
            assert_eq!(read_ply(write_ply(&s.vertices, &[]).as_bytes()).unwrap().vertices, s.vertices);
        }
    }
}
