//! `crustmesh mesh3d IN -o OUT.mesh`: tetrahedra filling the solid a closed surface bounds.
//!
//! The input is a surface file (`.off`, `.ply` or `.obj`; polygons fan-triangulated), checked as a
//! polyhedron (closed, outward-oriented, not self-intersecting: errors name the triangles). The
//! mesh is written as Medit `.mesh` (vertices, boundary triangles, tetrahedra, 1-based) or, with
//! `--format tetgen`, as TetGen's `OUT.node` and `OUT.ele` (names from -o's stem), atomically.
//! Tetrahedra are positively oriented (right-hand rule), the input's vertices keep their numbers.

use crate::output::write_atomically;
use crate::{Arg, ArgReader, Failure};
use crustmesh::formats::points3d::{self, Format};
use crustmesh::formats::tetmesh::{write_medit, write_tetgen_ele, write_tetgen_node};
use crustmesh::mesh3d::{mesh3d, Mesh3d, Mesh3dOptions, TetQuality};
use crustmesh::polyhedron::Polyhedron;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, PartialEq, Eq)]
enum Output {
    Medit,
    TetGen,
}

struct Options {
    input: PathBuf,
    output: PathBuf,
    format: Output,
    /// The flags as written, for error messages about their values.
    flags: Vec<(&'static str, String)>,
    mesh: Mesh3dOptions,
    quiet: bool,
}

fn parse(args: &[String]) -> Result<Options, Failure> {
    let mut input = None;
    let mut output = None;
    let mut format = Output::Medit;
    let mut mesh = Mesh3dOptions::default();
    let mut flags = Vec::new();
    let mut quiet = false;
    let mut a = ArgReader::new(args);
    while let Some(arg) = a.next_arg() {
        match arg {
            Arg::File(file) => {
                ArgReader::one_input(&mut input, file, "mesh3d takes one input file (the output goes after -o)")?
            }
            Arg::Flag(f @ ("-o" | "--output")) => output = Some(PathBuf::from(a.value(f, "a file name")?)),
            Arg::Flag("--format") => {
                format = match a.value("--format", "medit or tetgen")? {
                    "medit" => Output::Medit,
                    "tetgen" => Output::TetGen,
                    other => return Err(Failure::Usage(format!("--format {other:?}: expected medit or tetgen"))),
                }
            }
            Arg::Flag(q) if q.starts_with("-q") => {
                let what = "a radius-edge bound (a number, at least 1)";
                let text = a.attached_or_next(q, "-q", what)?;
                mesh.radius_edge = ArgReader::number(text, "-q", what)?;
                flags.push(("radiusEdge", format!("-q {text}")));
            }
            Arg::Flag(v) if v.starts_with("-a") => {
                let what = "a volume bound (a positive number)";
                let text = a.attached_or_next(v, "-a", what)?;
                mesh.max_volume = ArgReader::number(text, "-a", what)?;
                flags.push(("maxVolume", format!("-a {text}")));
            }
            Arg::Flag("--odt") => mesh.slivers.odt_iterations = a.count("--odt", "a number of ODT iterations")?,
            Arg::Flag("--perturb") => {
                mesh.slivers.perturbation_rounds = a.count("--perturb", "a number of perturbation rounds")?
            }
            Arg::Flag("--exude") => {
                mesh.slivers.exudation_rounds = a.count("--exude", "a number of exudation rounds")?
            }
            Arg::Flag("-S") => mesh.max_steiner = a.count("-S", "a number of Steiner points")?,
            Arg::Flag("--quiet" | "-Q") => quiet = true,
            Arg::Flag(flag) => return Err(ArgReader::unknown(flag)),
        }
    }
    let input = input.ok_or_else(|| Failure::Usage("mesh3d needs an input surface (.off, .ply or .obj)".into()))?;
    let output = output.ok_or_else(|| Failure::Usage("mesh3d needs an output file: -o OUT.mesh".into()))?;
    let ext = output.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if format == Output::Medit && ext != "mesh" {
        return Err(Failure::Usage(format!(
            "-o {}: a Medit file ends in .mesh (or write TetGen's .node and .ele with --format tetgen)",
            output.display()
        )));
    }
    Ok(Options { input, output, format, flags, mesh, quiet })
}

/// The polyhedron in a surface file: read by extension (checked before the file is read), then
/// validated; every error names the file (and the line, or the triangles).
fn read_polyhedron(path: &Path) -> Result<Polyhedron, Failure> {
    let format = Format::from_path(&path.to_string_lossy()).filter(|f| *f != Format::Xyz).ok_or_else(|| {
        Failure::Usage(format!("{}: mesh3d needs a surface file: .off, .ply or .obj", path.display()))
    })?;
    let bytes = std::fs::read(path).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))?;
    let s = points3d::read(&bytes, format).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))?;
    if s.triangles.is_empty() {
        return Err(Failure::Input(format!(
            "{}: no faces in the file ({} vertices): mesh3d needs a closed surface",
            path.display(),
            s.len()
        )));
    }
    Polyhedron::validated(&s.vertices, &s.triangles).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
}

/// `crustmesh mesh3d IN -o OUT.mesh [--format medit|tetgen] [-q R] [-a V] [--odt N] [--perturb N]
/// [--exude N] [-S N] [--quiet]`.
pub fn run(args: &[String]) -> Result<(), Failure> {
    let o = parse(args)?;
    let poly = read_polyhedron(&o.input)?;
    let m = mesh3d(&poly, &o.mesh).map_err(|e| match e {
        crustmesh::Error::InvalidArgument { argument, message } => {
            match o.flags.iter().find(|(name, _)| *name == argument) {
                Some((_, flag)) => Failure::Usage(format!("{flag}: {message}")),
                None => Failure::Usage(format!("{argument}: {message}")),
            }
        }
        e => Failure::Input(format!("{}: {e}", o.input.display())),
    })?;
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
    };
    let written = match o.format {
        Output::Medit => {
            write(&o.output, write_medit(&m.vertices, &m.tetrahedra, &m.boundary).as_bytes())?;
            o.output.display().to_string()
        }
        Output::TetGen => {
            let (node, ele) = (o.output.with_extension("node"), o.output.with_extension("ele"));
            write(&node, write_tetgen_node(&m.vertices).as_bytes())?;
            write(&ele, write_tetgen_ele(&m.tetrahedra).as_bytes())?;
            format!("{} and {}", node.display(), ele.display())
        }
    };
    if !o.quiet {
        print!("{}", summary(&o.input, &poly, &m, o.mesh.sliver_angle, &written));
    }
    if !m.report.complete {
        return Err(Failure::Incomplete(format!("{}: {} (written to {written})", o.input.display(), incomplete(&m))));
    }
    Ok(())
}

/// What was made: counts, then one line of quality per stage and the final one.
fn summary(input: &Path, poly: &Polyhedron, m: &Mesh3d, sliver_angle: f64, written: &str) -> String {
    let n = m.vertices.len() / 3;
    let r = &m.report;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: {} vertices, {} triangles -> {n} vertices ({} Steiner), {} tetrahedra, {}; wrote {written}",
        input.display(),
        poly.vertex_count(),
        poly.triangle_count(),
        n.saturating_sub(poly.vertex_count()),
        m.tetrahedra.len() / 4,
        if r.complete { "complete".to_string() } else { incomplete(m) },
    );
    let _ = writeln!(
        s,
        "  {:<22} {:>10} {:>13} {:>13} {:>16}  slivers (< {sliver_angle} deg)",
        "stage", "tetrahedra", "min dihedral", "max dihedral", "max radius-edge"
    );
    let line = |s: &mut String, name: &str, q: &TetQuality| {
        let _ = writeln!(
            s,
            "  {:<22} {:>10} {:>13.2} {:>13.2} {:>16.3}  {:>8}",
            name, q.tetrahedra, q.min_dihedral, q.max_dihedral, q.max_radius_edge, q.slivers
        );
    };
    for stage in &r.stages {
        line(&mut s, stage.stage, &stage.quality);
    }
    line(&mut s, "final", &r.quality);
    s
}

/// Why the mesh is incomplete, in a few words.
fn incomplete(m: &Mesh3d) -> String {
    let (c, q) = (&m.report.conform, &m.report.refine);
    let mut why = Vec::new();
    if !c.complete {
        why.push(format!(
            "boundary not fully recovered: {} subsegments, {} subfaces left",
            c.bad_subsegments, c.bad_subfaces
        ));
    }
    if q.bad_left > 0 {
        why.push(format!("{} tetrahedra over the bounds", q.bad_left));
    }
    if why.is_empty() {
        why.push("a budget ran out".into());
    }
    format!("INCOMPLETE ({})", why.join("; "))
}
