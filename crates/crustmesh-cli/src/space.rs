//! `crustmesh crust3d IN -o OUT`: a surface through 3D samples with the 3D crust or the cocone.
//!
//! The input's vertices are the samples (`.xyz`/`.txt`/`.pts` point clouds, `.ply`, `.off` and
//! `.obj`; an input's faces are ignored). The surface is written by the output's extension (`.off`,
//! `.ply` ASCII or `.obj`), with every sample as a vertex (numbered as in the input), triangles with
//! outward normals by the right-hand rule; atomically, so a failed run leaves no file.

use crate::output::write_atomically;
use crate::{parse_size, Failure};
use crustmesh::cocone::{cocone, CoconeOptions};
use crustmesh::crust3d::{crust3d, Crust3dOptions};
use crustmesh::formats::points3d::{self, Format};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, PartialEq, Eq)]
enum Output {
    Off,
    Ply,
    Obj,
}

struct Args {
    input: PathBuf,
    output: PathBuf,
    format: Output,
    cocone: bool,
    theta: Option<f64>,
    png: Option<PathBuf>,
    size: (u32, u32),
    quiet: bool,
}

fn extension(path: &Path) -> String {
    path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default()
}

fn parse(args: &[String]) -> Result<Args, Failure> {
    let mut input = None;
    let mut output = None;
    let mut cocone = false;
    let mut theta = None;
    let mut png = None;
    let mut size = None;
    let mut quiet = false;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "-o" | "--output" => {
                let path = it.next().ok_or_else(|| Failure::Usage(format!("{arg} needs a file name")))?;
                output = Some(PathBuf::from(path));
            }
            "--cocone" => cocone = true,
            "--theta" => {
                let text = it.next().ok_or_else(|| Failure::Usage("--theta needs an angle in radians".into()))?;
                let v: f64 = text
                    .parse()
                    .map_err(|_| Failure::Usage(format!("--theta {text:?}: expected an angle in radians")))?;
                theta = Some(v);
            }
            "--png" => {
                let path = it.next().ok_or_else(|| Failure::Usage("--png needs a file name".into()))?;
                png = Some(PathBuf::from(path));
            }
            "--size" => {
                let text = it.next().ok_or_else(|| Failure::Usage("--size needs WIDTHxHEIGHT".into()))?;
                size = Some(parse_size(text)?);
            }
            "--quiet" | "-Q" => quiet = true,
            flag if flag.starts_with('-') && flag.len() > 1 => {
                return Err(Failure::Usage(format!("unknown option {flag:?}")))
            }
            file => {
                if input.replace(PathBuf::from(file)).is_some() {
                    return Err(Failure::Usage("crust3d takes one input file (the output goes after -o)".into()));
                }
            }
        }
    }
    let input = input.ok_or_else(|| Failure::Usage("crust3d needs an input file".into()))?;
    let output = output.ok_or_else(|| Failure::Usage("crust3d needs an output file: -o OUT.off|.ply|.obj".into()))?;
    let format = match extension(&output).as_str() {
        "off" => Output::Off,
        "ply" => Output::Ply,
        "obj" => Output::Obj,
        _ => {
            return Err(Failure::Usage(format!(
                "-o {}: the output's extension must be .off, .ply or .obj",
                output.display()
            )))
        }
    };
    if theta.is_some() && !cocone {
        return Err(Failure::Usage("--theta goes with --cocone".into()));
    }
    if size.is_some() && png.is_none() {
        return Err(Failure::Usage("--size goes with --png".into()));
    }
    Ok(Args { input, output, format, cocone, theta, png, size: size.unwrap_or((800, 600)), quiet })
}

/// The samples of a point-cloud or surface file, by extension (checked before the file is read).
fn read_samples(path: &Path) -> Result<Vec<f64>, Failure> {
    let format = Format::from_path(&path.to_string_lossy()).ok_or_else(|| {
        Failure::Usage(format!(
            "{}: unknown input format: expected .xyz (.txt, .pts), .ply, .off or .obj",
            path.display()
        ))
    })?;
    let bytes = std::fs::read(path).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))?;
    let surface = points3d::read(&bytes, format).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))?;
    if surface.vertices.is_empty() {
        return Err(Failure::Input(format!("{}: no points in the file", path.display())));
    }
    Ok(surface.vertices)
}

/// `crustmesh crust3d IN -o OUT [--cocone] [--theta RAD] [--png OUT.png [--size WxH]] [--quiet]`.
pub fn run(args: &[String]) -> Result<(), Failure> {
    let args = parse(args)?;
    let coords = read_samples(&args.input)?;
    let in_file = |e: crustmesh::Error| Failure::Input(format!("{}: {e}", args.input.display()));
    let r = if args.cocone {
        let mut o = CoconeOptions::default();
        if let Some(theta) = args.theta {
            o.theta = theta;
        }
        cocone(&coords, &o).map_err(|e| match e {
            crustmesh::Error::InvalidArgument { argument: "theta", message } => {
                Failure::Usage(format!("--theta: {message}"))
            }
            e => in_file(e),
        })?
    } else {
        crust3d(&coords, &Crust3dOptions::default()).map_err(in_file)?
    };
    let (vertices, triangles) = (&r.surface.vertices, &r.surface.triangles);
    let text = match args.format {
        Output::Off => points3d::write_off(vertices, triangles),
        Output::Ply => points3d::write_ply(vertices, triangles),
        Output::Obj => points3d::write_obj(vertices, triangles),
    };
    let write = |path: &Path, bytes: &[u8]| {
        write_atomically(path, bytes).map_err(|e| Failure::Input(format!("{}: {e}", path.display())))
    };
    // The picture first: if it fails, no surface file is left either.
    let png = match &args.png {
        Some(png_path) => Some((png_path, surface_png(vertices, triangles, args.size, png_path)?)),
        None => None,
    };
    write(&args.output, text.as_bytes())?;
    if let Some((png_path, bytes)) = png {
        write(png_path, &bytes)?;
    }
    if !args.quiet {
        let report = &r.report;
        let state = if report.is_closed_manifold() {
            match report.genus() {
                Some(g) => format!("closed (genus {g})"),
                None => "closed".to_string(),
            }
        } else if report.is_oriented_manifold() {
            "not closed".to_string()
        } else {
            "not closed, not manifold".to_string()
        };
        println!(
            "{}: {} samples ({} unused), {} triangles, {} components, {} boundary loops, {state} [{}]; wrote {}",
            args.input.display(),
            coords.len() / 3,
            r.unused.len(),
            triangles.len() / 3,
            report.components,
            report.boundary_loops.len(),
            if args.cocone { "cocone" } else { "crust" },
            args.output.display()
        );
    }
    Ok(())
}

/// A shaded view of the surface (and its samples) from the fitted camera, as a PNG file.
fn surface_png(vertices: &[f64], triangles: &[u32], size: (u32, u32), path: &Path) -> Result<Vec<u8>, Failure> {
    use crustmesh_render::view3d::{png, Camera3d, Scene3d, SurfaceStyle};
    let failed = |e: crustmesh::Error| Failure::Input(format!("{}: {e}", path.display()));
    let mut scene = Scene3d::new();
    scene.surface(vertices, triangles, &[], SurfaceStyle::DEFAULT).map_err(failed)?;
    let camera = match scene.bounds() {
        Some((min, max)) => Camera3d::fit(min, max),
        None => Camera3d::default(),
    };
    png(&scene, &camera, size.0, size.1).map_err(failed)
}
