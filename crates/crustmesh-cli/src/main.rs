//! `crustmesh`, the native command line: Triangle-style files in and out.
//!
//! ```text
//! crustmesh triangulate FILE.node      writes FILE.1.node and FILE.1.ele (Triangle's formats)
//! crustmesh triangulate POINTS.txt     the same from plain `x y` lines
//! crustmesh crust3d IN.xyz -o OUT.off   a surface through 3D samples (crust or cocone)
//! crustmesh mesh3d IN.off -o OUT.mesh   tetrahedra filling a closed surface (Medit or TetGen files)
//! ```
//! Errors name the file, the line and what was expected; output files are written atomically
//! (a temporary file renamed into place), so a failed run never leaves half a file behind.

mod mesh3d;
mod output;
mod refine;
mod space;

use crustmesh::formats::triangle::{read_ele, read_node, read_xy, write_ele, write_node, NodeFile};
use crustmesh::{Error, Orientation};
use output::{output_base, write_atomically};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "\
crustmesh: Delaunay triangulation, reconstruction and meshing

usage:
  crustmesh triangulate FILE [--json OUT.json] [--png OUT.png [--size WxH]] [--quiet]
      FILE is Triangle's .node format, or plain `x y` lines (any other extension).
      Writes FILE.1.node and FILE.1.ele next to FILE, as Triangle does (counter-clockwise, y up).
      --json OUT.json  also writes {\"triangles\", \"halfedges\", \"hull\"} in Delaunator's order,
                       exactly the arrays the npm package returns for the same points.
      --png OUT.png    draws the triangulation (edges and points, y up) into a PNG picture.
      --size WxH       its size in pixels (default 800x600).
      --quiet          prints nothing on success.
  crustmesh crust POINTS [--nn] [--png OUT.png [--size WxH]] [--quiet]
      Reconstructs curves from samples (.node, or plain `x y` lines) with the crust (or NN-crust,
      --nn) and writes POINTS.1.edge (Triangle's .edge format) and POINTS.1.curves: one component
      per line, `closed` or `open`, then its sample ids in order (numbered like the input), with a
      `# not manifold` comment where a sample has more than two edges.
  crustmesh refine FILE.poly [-q [ANGLE]] [-a [AREA]] [--circumcenters] [-D] [-S N]
                   [--png OUT.png [--size WxH]] [--quiet]
      Meshes the planar straight-line graph of a .poly file (its vertices may be in FILE.node)
      and writes FILE.1.node, FILE.1.ele and FILE.1.poly in Triangle's formats. Without -q, -a
      or -D: the constrained Delaunay triangulation of the domain (holes and the outside removed).
      -q [ANGLE]       Ruppert refinement: no angle below ANGLE degrees (default 20; -q30 works too),
                       except the skinny triangles small input angles leave (Triangle's
                       rule; reported with their corner).
      -a [AREA]        no triangle larger than AREA; alone, the .poly's regional area bounds.
      --circumcenters  insert circumcentres, not off-centres.
      -D               conforming Delaunay: split segments until every triangle is Delaunay.
      -S N             at most N Steiner points (the report says whether that was enough).
      Prints a report: Steiner points, angles reached, an angle histogram, the triangles that
      miss the bound and why. Region attributes are written to FILE.1.ele when the .poly has
      regions.
  crustmesh crust3d IN -o OUT [--cocone [--theta RAD]] [--png OUT.png [--size WxH]] [--quiet]
      Reconstructs a surface through 3D samples with the 3D crust (or the cocone, --cocone).
      IN: .xyz (also .txt, .pts: `x y z` lines), .ply (ASCII or binary), .off or .obj; its
      vertices are the samples (faces are ignored). OUT: .off, .ply (ASCII) or .obj, every sample
      a vertex (numbered as in IN), triangles with outward normals by the right-hand rule.
      Prints samples, triangles, components, boundary loops and whether the surface is closed.
      --theta RAD      the cocone's half-angle around the tangent plane, radians in (0, pi/2)
                       (default pi/8).
      --png OUT.png    also draws the surface, shaded, from a camera fitted to it.
      --size WxH       its size in pixels (default 800x600).
  crustmesh mesh3d IN -o OUT.mesh [--format medit|tetgen] [-q RADIUS_EDGE] [-a MAX_VOLUME]
                   [--odt N] [--perturb N] [--exude N] [-S N] [--quiet]
      Fills the solid bounded by a closed surface (IN: .off, .ply or .obj, outward normals by the
      right-hand rule, not self-intersecting) with tetrahedra: Delaunay refinement (boundary
      recovered by Steiner points), then sliver removal. Writes a Medit .mesh (vertices,
      boundary triangles, tetrahedra; 1-based), or with --format tetgen OUT.node and OUT.ele
      (TetGen's formats, 1-based; names from OUT's stem). Tetrahedra are positively oriented
      (right-hand rule); the surface's vertices keep their numbers, Steiner points follow.
      Prints the counts and the quality after each stage (dihedral angles, radius-edge ratio,
      slivers).
      -q RADIUS_EDGE   largest circumradius / shortest edge of a tetrahedron, at least 1
                       (default 2; -q1.5 works too).
      -a MAX_VOLUME    largest tetrahedron volume (default: none).
      --odt N          ODT smoothing iterations of sliver removal (default 10; 0: none).
      --perturb N      sliver perturbation rounds (default 20; 0: none).
      --exude N        sliver exudation rounds (default 10; 0: none): vertex weights, so the
                       tetrahedra are the regular (weighted Delaunay) ones of the weighted
                       vertices; no vertex moves.
      -S N             at most N Steiner points (the summary says whether that was enough).
  crustmesh check FILE.node FILE.ele
      Reads a mesh in Triangle's formats (counter-clockwise, y up, as Triangle writes it) and
      checks it exactly: halfedge symmetry, orientation, a convex hull, the empty-circumcircle
      property on every interior edge, every distinct point used. Prints the first violation.
  crustmesh --help | --version

exit status: 0 done; 1 a bad input file (nothing written); 2 a usage error; 3 the result is
incomplete (a budget ran out, or 3D boundary recovery stopped): the files are written all the
same and stderr says why in one line.
";

/// What went wrong, and the exit code it deserves: 2 a usage error, 1 a bad input (nothing
/// written), 3 a result that is incomplete (written all the same; the reason in one line).
pub(crate) enum Failure {
    Usage(String),
    Input(String),
    Incomplete(String),
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Usage(message)) => {
            eprintln!("crustmesh: {message}\n\n{USAGE}");
            ExitCode::from(2)
        }
        Err(Failure::Input(message)) => {
            eprintln!("crustmesh: error: {message}");
            ExitCode::from(1)
        }
        Err(Failure::Incomplete(message)) => {
            eprintln!("crustmesh: incomplete: {message}");
            ExitCode::from(3)
        }
    }
}

fn run(args: &[String]) -> Result<(), Failure> {
    match args.first().map(String::as_str) {
        None => Err(Failure::Usage("no command given".into())),
        Some("--help" | "-h" | "help") => {
            print!("{USAGE}");
            Ok(())
        }
        Some("--version" | "-V") => {
            println!("crustmesh {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        Some("triangulate") => triangulate(&args[1..]),
        Some("check") => check(&args[1..]),
        Some("crust") => crust(&args[1..]),
        Some("refine") => refine::run(&args[1..]),
        Some("crust3d") => space::run(&args[1..]),
        Some("mesh3d") => mesh3d::run(&args[1..]),
        Some(other) => Err(Failure::Usage(format!("unknown command {other:?}"))),
    }
}

struct TriangulateArgs {
    input: PathBuf,
    json: Option<PathBuf>,
    png: Option<PathBuf>,
    size: (u32, u32),
    quiet: bool,
    nn: bool,
}

/// Parses `WxH` (for example `800x600`).
pub(crate) fn parse_size(text: &str) -> Result<(u32, u32), Failure> {
    let bad = || Failure::Usage(format!("--size {text:?}: expected WIDTHxHEIGHT in pixels, for example 800x600"));
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 || w > crustmesh_render::scene::MAX_SIDE || h > crustmesh_render::scene::MAX_SIDE {
        return Err(Failure::Usage(format!(
            "--size {text}: each side must be between 1 and {}",
            crustmesh_render::scene::MAX_SIDE
        )));
    }
    Ok((w, h))
}

/// One argument of a command line: a flag (`-q`, `--png`; a lone `-` is a file) or a file.
pub(crate) enum Arg<'a> {
    Flag(&'a str),
    File(&'a str),
}

/// A command's arguments read in order, with the values flags take: the commands' parsers share
/// it, so a missing or malformed value is reported the same way everywhere.
pub(crate) struct ArgReader<'a> {
    it: std::slice::Iter<'a, String>,
}

impl<'a> ArgReader<'a> {
    pub(crate) fn new(args: &'a [String]) -> Self {
        ArgReader { it: args.iter() }
    }

    /// The next argument, or `None` at the end.
    pub(crate) fn next_arg(&mut self) -> Option<Arg<'a>> {
        let arg = self.it.next()?.as_str();
        Some(if arg.starts_with('-') && arg.len() > 1 { Arg::Flag(arg) } else { Arg::File(arg) })
    }

    /// The value after `flag` (`--png OUT.png`): the next argument, whatever it looks like.
    pub(crate) fn value(&mut self, flag: &str, what: &str) -> Result<&'a str, Failure> {
        self.it.next().map(String::as_str).ok_or_else(|| Failure::Usage(format!("{flag} needs {what}")))
    }

    /// The value of a short flag, attached (`-q1.5`, `arg` starting with `prefix`) or next (`-q 1.5`).
    pub(crate) fn attached_or_next(&mut self, arg: &'a str, prefix: &str, what: &str) -> Result<&'a str, Failure> {
        match arg.strip_prefix(prefix) {
            Some(rest) if !rest.is_empty() => Ok(rest),
            _ => self.value(prefix, what),
        }
    }

    /// A number given to `flag` (NaN and infinities parse; the option's own check judges them).
    pub(crate) fn number(text: &str, flag: &str, what: &str) -> Result<f64, Failure> {
        text.parse().map_err(|_| Failure::Usage(format!("{flag} {text:?}: expected {what}")))
    }

    /// A non-negative integer after `flag`.
    pub(crate) fn count(&mut self, flag: &str, what: &str) -> Result<usize, Failure> {
        let text = self.value(flag, what)?;
        text.parse().map_err(|_| Failure::Usage(format!("{flag} {text:?}: expected {what} (a non-negative integer)")))
    }

    /// The error of a flag the command does not know.
    pub(crate) fn unknown(flag: &str) -> Failure {
        Failure::Usage(format!("unknown option {flag:?}"))
    }

    /// Records the one input file; a second one is the usage error `message`.
    pub(crate) fn one_input(slot: &mut Option<PathBuf>, file: &str, message: &str) -> Result<(), Failure> {
        match slot.replace(PathBuf::from(file)) {
            Some(_) => Err(Failure::Usage(message.into())),
            None => Ok(()),
        }
    }
}

fn parse_triangulate_args(args: &[String], command: &str) -> Result<TriangulateArgs, Failure> {
    let mut input = None;
    let mut json = None;
    let mut png = None;
    let mut size = None;
    let mut quiet = false;
    let mut nn = false;
    let mut a = ArgReader::new(args);
    while let Some(arg) = a.next_arg() {
        match arg {
            Arg::Flag("--nn") if command == "crust" => nn = true,
            Arg::Flag("--json") if command == "triangulate" => {
                json = Some(PathBuf::from(a.value("--json", "a file name")?))
            }
            Arg::Flag("--png") => png = Some(PathBuf::from(a.value("--png", "a file name")?)),
            Arg::Flag("--size") => size = Some(parse_size(a.value("--size", "WIDTHxHEIGHT")?)?),
            Arg::Flag("--quiet" | "-Q") => quiet = true,
            Arg::Flag(flag) => return Err(ArgReader::unknown(flag)),
            Arg::File(file) => ArgReader::one_input(&mut input, file, &format!("{command} takes one input file"))?,
        }
    }
    let input = input.ok_or_else(|| Failure::Usage(format!("{command} needs an input file")))?;
    if size.is_some() && png.is_none() {
        return Err(Failure::Usage("--size goes with --png".into()));
    }
    Ok(TriangulateArgs { input, json, png, size: size.unwrap_or((800, 600)), quiet, nn })
}

/// Reads a text file; binary garbage is "not a text file" with the first bad byte.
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

/// Reads a point file: Triangle's `.node` by extension, plain `x y` lines otherwise.
fn read_points(path: &Path) -> Result<NodeFile, Failure> {
    let text = read_text(path)?;
    let in_file = |e: Error| Failure::Input(format!("{}: {e}", path.display()));
    if path.extension().is_some_and(|e| e == "node") {
        read_node(&text).map_err(in_file)
    } else {
        let coords = read_xy(&text).map_err(in_file)?;
        Ok(NodeFile { coords, first_index: 0, ..Default::default() })
    }
}

fn triangulate(args: &[String]) -> Result<(), Failure> {
    let args = parse_triangulate_args(args, "triangulate")?;
    let mut file = read_points(&args.input)?;
    let in_file = |e: Error| Failure::Input(format!("{}: {e}", args.input.display()));
    let t = crustmesh::triangulate(&file.coords).map_err(in_file)?;

    // Boundary markers as Triangle writes them: hull vertices without a marker get 1.
    let mut markers = file.markers.take().unwrap_or_else(|| vec![0; file.len()]);
    if !t.is_empty() {
        for &h in &t.hull {
            if markers[h as usize] == 0 {
                markers[h as usize] = 1;
            }
        }
    }
    file.markers = Some(markers);

    let base = output_base(&args.input);
    let node_path = base.with_extension("node");
    let ele_path = base.with_extension("ele");
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
    };
    write(&node_path, write_node(&file).as_bytes())?;
    write(&ele_path, write_ele(&t.triangles, file.first_index).as_bytes())?;
    if let Some(json_path) = &args.json {
        let mut js = t.clone();
        js.reverse_orientation();
        debug_assert_eq!(js.orientation(), Orientation::Clockwise);
        write(json_path, output::triangulation_json(&js).as_bytes())?;
    }
    if let Some(png_path) = &args.png {
        let (w, h) = args.size;
        let png = crustmesh_render::picture::triangulation_png(&file.coords, &t, w, h, true)
            .map_err(|e| Failure::Input(format!("{}: {e}", png_path.display())))?;
        write(png_path, &png)?;
    }
    if !args.quiet {
        let distinct = t.triangles.iter().chain(t.hull.iter()).collect::<std::collections::BTreeSet<_>>().len();
        println!(
            "{}: {} points ({} distinct), {} triangles, hull of {}; wrote {} and {}",
            args.input.display(),
            file.len(),
            distinct,
            t.len(),
            t.hull.len(),
            node_path.display(),
            ele_path.display()
        );
    }
    Ok(())
}

fn check(args: &[String]) -> Result<(), Failure> {
    let [node_path, ele_path] = args else {
        return Err(Failure::Usage("check takes FILE.node FILE.ele".into()));
    };
    let (node_path, ele_path) = (Path::new(node_path), Path::new(ele_path));
    let node = read_points(node_path)?;
    let text = read_text(ele_path)?;
    let ele = read_ele(&text, node.first_index, node.len())
        .map_err(|e| Failure::Input(format!("{}: {e}", ele_path.display())))?;
    let n_triangles = ele.triangles.len() / 3;
    let t = crustmesh::Triangulation::from_triangles(node.len(), ele.triangles, Orientation::CounterClockwise)
        .map_err(|e| Failure::Input(format!("{}: {e}", ele_path.display())))?;
    crustmesh::check::check_triangulation(&node.coords, &t)
        .map_err(|e| Failure::Input(format!("{}: not a Delaunay triangulation: {e}", ele_path.display())))?;
    println!(
        "{}: a Delaunay triangulation of {} points: {} triangles, hull of {}",
        ele_path.display(),
        node.len(),
        n_triangles,
        t.hull.len()
    );
    Ok(())
}

fn crust(args: &[String]) -> Result<(), Failure> {
    let args = parse_triangulate_args(args, "crust")?;
    let file = read_points(&args.input)?;
    let in_file = |e: Error| Failure::Input(format!("{}: {e}", args.input.display()));
    let r =
        if args.nn { crustmesh::nn_crust(&file.coords) } else { crustmesh::crust(&file.coords) }.map_err(in_file)?;
    let base = output_base(&args.input);
    let (edge_path, curves_path) = (base.with_extension("edge"), base.with_extension("curves"));
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
    };
    write(&edge_path, output::edge_file(&r.edges, file.first_index).as_bytes())?;
    write(&curves_path, output::curves_file(&r, file.first_index).as_bytes())?;
    if let Some(png_path) = &args.png {
        let (w, h) = args.size;
        let png = crustmesh_render::picture::reconstruction_png(&file.coords, &r.edges, w, h, true)
            .map_err(|e| Failure::Input(format!("{}: {e}", png_path.display())))?;
        write(png_path, &png)?;
    }
    if !args.quiet {
        let closed = r.closed.iter().filter(|&&c| c).count();
        let broken = r.manifold.iter().filter(|&&m| !m).count();
        println!(
            "{}: {} samples, {} edges, {} curves ({closed} closed, {broken} not manifold); wrote {} and {}",
            args.input.display(),
            file.len(),
            r.edge_count(),
            r.curves.len(),
            edge_path.display(),
            curves_path.display()
        );
    }
    Ok(())
}
