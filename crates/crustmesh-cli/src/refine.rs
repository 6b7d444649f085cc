//! `crustmesh refine FILE.poly`: quality meshing of a PSLG with Triangle's switches and files.
//!
//! Boundary markers follow Triangle: an output segment keeps its input segment's marker, or gets 1
//! when it is unmarked and on the mesh boundary; a vertex keeps a nonzero input marker, else takes
//! the marker of a segment it lies on (Steiner points on segments included), else 0.

use crate::output::{output_base, write_atomically};
use crate::{parse_size, Failure};
use crustmesh::formats::triangle::{read_node, read_poly, write_ele_with_attributes, write_node, write_poly, PolyFile};
use crustmesh::mesh::{Mesh2D, Unfixed};
use crustmesh::ruppert::{conforming, constrained, Refiner};
use crustmesh::RefineOptions;
use std::path::{Path, PathBuf};

struct Args {
    input: PathBuf,
    quality: Option<f64>,
    /// None: no -a; Some(None): -a alone (regional bounds); Some(Some(a)): a global bound too.
    area: Option<Option<f64>>,
    circumcenters: bool,
    conforming: bool,
    max_steiner: usize,
    png: Option<PathBuf>,
    size: (u32, u32),
    quiet: bool,
}

/// A number that may follow a switch, attached (`-q30`) or as the next argument (`-q 30`).
fn optional_number(
    attached: &str,
    it: &mut std::iter::Peekable<std::slice::Iter<'_, String>>,
    flag: &str,
) -> Result<Option<f64>, Failure> {
    let text = if !attached.is_empty() {
        Some(attached.to_string())
    } else if it.peek().is_some_and(|next| next.parse::<f64>().is_ok()) {
        it.next().cloned()
    } else {
        None
    };
    match text {
        None => Ok(None),
        Some(t) => {
            let v: f64 = t.parse().map_err(|_| Failure::Usage(format!("{flag}{t}: expected a number after {flag}")))?;
            if !v.is_finite() {
                return Err(Failure::Usage(format!("{flag} {t}: expected a finite number")));
            }
            Ok(Some(v))
        }
    }
}

fn parse(args: &[String]) -> Result<Args, Failure> {
    let mut a = Args {
        input: PathBuf::new(),
        quality: None,
        area: None,
        circumcenters: false,
        conforming: false,
        max_steiner: RefineOptions::default().max_steiner,
        png: None,
        size: (800, 600),
        quiet: false,
    };
    let mut input = None;
    let mut size = None;
    let mut it = args.iter().peekable();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--circumcenters" => a.circumcenters = true,
            "-D" => a.conforming = true,
            "--quiet" | "-Q" => a.quiet = true,
            "-S" => {
                let n = it.next().ok_or_else(|| Failure::Usage("-S needs a number of Steiner points".into()))?;
                a.max_steiner =
                    n.parse().map_err(|_| Failure::Usage(format!("-S {n}: expected a non-negative integer")))?;
            }
            "--png" => {
                let path = it.next().ok_or_else(|| Failure::Usage("--png needs a file name".into()))?;
                a.png = Some(PathBuf::from(path));
            }
            "--size" => {
                let text = it.next().ok_or_else(|| Failure::Usage("--size needs WIDTHxHEIGHT".into()))?;
                size = Some(parse_size(text)?);
            }
            q if q.starts_with("-q") => {
                let angle = optional_number(&q[2..], &mut it, "-q")?.unwrap_or(20.0);
                if !(0.0..60.0).contains(&angle) {
                    return Err(Failure::Usage(format!("-q {angle}: the angle bound must be in [0, 60) degrees")));
                }
                a.quality = Some(angle);
            }
            area if area.starts_with("-a") => {
                let v = optional_number(&area[2..], &mut it, "-a")?;
                if v.is_some_and(|v| v <= 0.0) {
                    return Err(Failure::Usage("-a: the area bound must be positive".into()));
                }
                a.area = Some(v);
            }
            flag if flag.starts_with('-') && flag.len() > 1 => {
                return Err(Failure::Usage(format!("unknown option {flag:?}")))
            }
            file => {
                if input.replace(PathBuf::from(file)).is_some() {
                    return Err(Failure::Usage("refine takes one input file".into()));
                }
            }
        }
    }
    a.input = input.ok_or_else(|| Failure::Usage("refine needs an input .poly file".into()))?;
    if size.is_some() && a.png.is_none() {
        return Err(Failure::Usage("--size goes with --png".into()));
    }
    if a.conforming && (a.quality.is_some() || a.area.is_some()) {
        return Err(Failure::Usage("-D (conforming Delaunay) does not combine with -q or -a".into()));
    }
    a.size = size.unwrap_or(a.size);
    Ok(a)
}

fn read_text(path: &Path) -> Result<String, Failure> {
    let bytes = std::fs::read(path).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))?;
    String::from_utf8(bytes).map_err(|e| {
        Failure::Input(format!(
            "{}: not a text file (invalid UTF-8 at byte {})",
            path.display(),
            e.utf8_error().valid_up_to()
        ))
    })
}

fn in_file(path: &Path, e: crustmesh::Error) -> Failure {
    Failure::Input(format!("{}: {e}", path.display()))
}

/// Reads FILE.poly, and FILE.node when the .poly lists no vertices.
fn read_input(path: &Path) -> Result<PolyFile, Failure> {
    let text = read_text(path)?;
    match read_poly(&text, None) {
        Ok(poly) => Ok(poly),
        Err(crustmesh::Error::Parse { message, .. }) if message.contains("must come from a .node file") => {
            let node_path = path.with_extension("node");
            let nodes = read_node(&read_text(&node_path)?).map_err(|e| in_file(&node_path, e))?;
            read_poly(&text, Some(nodes)).map_err(|e| in_file(path, e))
        }
        Err(e) => Err(in_file(path, e)),
    }
}

pub fn run(args: &[String]) -> Result<(), Failure> {
    let args = parse(args)?;
    let poly = read_input(&args.input)?;
    let mut pslg = poly.pslg();
    // Triangle applies regional area bounds only with -a.
    if args.area.is_none() {
        for r in pslg.regions.chunks_exact_mut(4) {
            r[3] = -1.0;
        }
    }
    let in_file = |e: crustmesh::Error| Failure::Input(format!("{}: {e}", args.input.display()));
    let (mesh, mode) = if args.conforming {
        (conforming(&pslg, args.max_steiner).map_err(in_file)?, "conforming Delaunay".to_string())
    } else if args.quality.is_none() && args.area.is_none() {
        (constrained(&pslg).map_err(in_file)?, "constrained Delaunay".to_string())
    } else {
        let options = RefineOptions {
            min_angle: args.quality.unwrap_or(0.0),
            max_area: args.area.flatten().unwrap_or(0.0),
            off_centers: !args.circumcenters,
            max_steiner: args.max_steiner,
            ..Default::default()
        };
        let what = format!(
            "refined{}{} ({})",
            args.quality.map_or(String::new(), |q| format!(" to {q} degrees")),
            args.area.flatten().map_or(String::new(), |a| format!(", area <= {a}")),
            if args.circumcenters { "circumcentres" } else { "off-centres" }
        );
        let mut r = Refiner::new(&pslg, options).map_err(in_file)?;
        r.run();
        (r.mesh(), what)
    };

    let (node, poly_out, attributes_per_triangle) = output_files(&poly, &mesh);
    let base = output_base(&args.input);
    let (node_path, ele_path, poly_path) =
        (base.with_extension("node"), base.with_extension("ele"), base.with_extension("poly"));
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
    };
    write(&node_path, write_node(&node).as_bytes())?;
    write(
        &ele_path,
        write_ele_with_attributes(
            &mesh.triangles,
            &mesh.triangle_attributes,
            attributes_per_triangle,
            node.first_index,
        )
        .as_bytes(),
    )?;
    write(&poly_path, write_poly(&poly_out).as_bytes())?;
    if let Some(png_path) = &args.png {
        let (w, h) = args.size;
        let png = crustmesh_render::picture::mesh_png(&mesh, w, h, true)
            .map_err(|e| Failure::Input(format!("{}: {e}", png_path.display())))?;
        write(png_path, &png)?;
    }
    if !args.quiet {
        print!("{}", report(&args.input, &poly, &mesh, &mode, args.quality));
        println!("wrote {}, {} and {}", node_path.display(), ele_path.display(), poly_path.display());
    }
    if !mesh.stats.complete {
        return Err(Failure::Incomplete(format!(
            "{}: the Steiner budget (-S {}) ran out; {} triangles miss the bounds (written to {})",
            args.input.display(),
            args.max_steiner,
            mesh.stats.unfixed.len(),
            ele_path.display()
        )));
    }
    Ok(())
}

/// The output .node (with markers) and .poly (segments with markers, holes, regions), and the
/// number of attributes per triangle.
fn output_files(input: &PolyFile, mesh: &Mesh2D) -> (crustmesh::formats::triangle::NodeFile, PolyFile, usize) {
    let n = mesh.vertices.len() / 2;
    // Mesh boundary edges: used by one triangle only. The triangles are consistently oriented, so
    // an edge a-b is on the boundary when exactly one of a -> b and b -> a is a triangle's edge;
    // the directed edges out of each vertex, in compressed rows (no hashing: the files of a
    // million-triangle mesh are written in a fraction of the meshing time).
    let mut start = vec![0usize; n + 1];
    for &v in &mesh.triangles {
        start[v as usize + 1] += 1;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut heads = vec![0u32; mesh.triangles.len()];
    for t in mesh.triangles.chunks_exact(3) {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            heads[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
    }
    let edge = |a: u32, b: u32| heads[start[a as usize]..start[a as usize + 1]].contains(&b);
    let input_markers = input.segment_markers.as_deref();
    let mut segment_markers = Vec::with_capacity(mesh.segments.len() / 2);
    for (k, s) in mesh.segments.chunks_exact(2).enumerate() {
        let source = mesh.segment_sources.get(k).copied().unwrap_or(u32::MAX);
        let marker = input_markers.and_then(|m| m.get(source as usize)).copied().unwrap_or(0);
        let boundary = edge(s[0], s[1]) != edge(s[1], s[0]);
        segment_markers.push(if marker != 0 { marker } else { i64::from(boundary) });
    }
    let mut markers = vec![0i64; n];
    if let Some(m) = &input.nodes.markers {
        markers[..m.len()].copy_from_slice(m);
    }
    for (k, s) in mesh.segments.chunks_exact(2).enumerate() {
        for &v in s {
            if markers[v as usize] == 0 {
                markers[v as usize] = segment_markers[k];
            }
        }
    }
    let per_point = input.nodes.attributes_per_point;
    let mut attributes = input.nodes.attributes.clone();
    // Steiner points get zero attributes (Triangle interpolates them; crustmesh does not).
    attributes.resize(n * per_point, 0.0);
    let node = crustmesh::formats::triangle::NodeFile {
        coords: mesh.vertices.clone(),
        attributes_per_point: per_point,
        attributes,
        markers: Some(markers),
        first_index: input.nodes.first_index,
    };
    let poly = PolyFile {
        nodes: crustmesh::formats::triangle::NodeFile { markers: Some(Vec::new()), ..node.clone() },
        segments: mesh.segments.clone(),
        segment_markers: Some(segment_markers),
        holes: input.holes.clone(),
        regions: input.regions.clone(),
        nodes_elsewhere: true,
    };
    (node, poly, usize::from(!input.regions.is_empty()))
}

/// The report printed after meshing.
fn report(path: &Path, poly: &PolyFile, mesh: &Mesh2D, mode: &str, quality: Option<f64>) -> String {
    use std::fmt::Write as _;
    let s = &mesh.stats;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} vertices, {} segments, {} holes, {} regions",
        path.display(),
        poly.nodes.len(),
        poly.segments.len() / 2,
        poly.holes.len() / 2,
        poly.regions.len() / 4
    );
    let _ = writeln!(
        out,
        "{mode}: {} triangles, {} vertices; {} Steiner points ({} on segments), {} candidates rejected",
        mesh.triangles.len() / 3,
        mesh.vertices.len() / 2,
        s.steiner_points,
        s.segment_splits,
        s.rejected
    );
    let _ = writeln!(
        out,
        "angles: smallest {:.3}, largest {:.3} degrees; {}",
        s.min_angle,
        s.max_angle,
        if s.complete { "complete" } else { "NOT complete: the Steiner budget (-S) ran out" }
    );
    let mut line = String::from("histogram (angles per 10 degrees):");
    for bin in 0..18 {
        let count: u32 = s.angle_histogram[10 * bin..10 * bin + 10].iter().sum();
        let _ = write!(line, " {}-{}: {count}", 10 * bin, 10 * bin + 10);
        if bin < 17 {
            line.push(',');
        }
    }
    let _ = writeln!(out, "{line}");
    if let Some(q) = quality {
        if s.unfixed.is_empty() {
            let _ = writeln!(out, "every triangle meets the {q} degree bound");
        } else {
            let count = |r: Unfixed| s.unfixed.iter().filter(|u| u.1 == r).count();
            let ids: Vec<String> =
                s.unfixed.iter().take(20).map(|u| (u.0 as usize + poly.nodes.first_index).to_string()).collect();
            let _ = writeln!(
                out,
                "{} triangles below {q} degrees: {} next to small input angles (left on purpose), {} for the budget, {} with no place for a point; triangles {}{}",
                s.unfixed.len(),
                count(Unfixed::SmallInputAngle),
                count(Unfixed::Budget),
                count(Unfixed::NoPlace),
                ids.join(" "),
                if s.unfixed.len() > 20 { " ..." } else { "" }
            );
        }
    }
    out
}
