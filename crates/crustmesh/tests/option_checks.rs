//! Every options struct's `check()` refuses a bad value with an error naming the option in camelCase
//! (the npm package's name), and the algorithms run that same check.

use crustmesh::cocone::CoconeOptions;
use crustmesh::crust3d::Crust3dOptions;
use crustmesh::fem::SolveOptions;
use crustmesh::mesh3d::{ConformOptions, Mesh3dOptions, SliverOptions};
use crustmesh::optimize::OptimizeOptions;
use crustmesh::ruppert::RefineOptions;
use crustmesh::sampling::SampleOptions;
use crustmesh::smoothing::SmoothOptions;
use crustmesh::structured::StructuredOptions;
use crustmesh::{Error, Pslg};

fn argument(r: crustmesh::Result<()>) -> &'static str {
    match r {
        Err(Error::InvalidArgument { argument, .. }) => argument,
        other => panic!("expected an invalid argument, got {other:?}"),
    }
}

#[test]
fn checks_name_the_option_in_camel_case() {
    let rows: Vec<(crustmesh::Result<()>, &str)> = vec![
        (RefineOptions { min_angle: 61.0, ..Default::default() }.check(), "minAngle"),
        (RefineOptions { max_area: f64::NAN, ..Default::default() }.check(), "maxArea"),
        (SmoothOptions { tolerance: -1.0, ..Default::default() }.check(), "tolerance"),
        (SmoothOptions { collinear_tolerance: 1.0, ..Default::default() }.check(), "collinearTolerance"),
        (SmoothOptions { time_limit_ms: -1.0, ..Default::default() }.check(), "timeLimit"),
        (
            OptimizeOptions { refine: RefineOptions { min_angle: -1.0, ..Default::default() }, ..Default::default() }
                .check(),
            "minAngle",
        ),
        (Mesh3dOptions { radius_edge: 0.5, ..Default::default() }.check(), "radiusEdge"),
        (Mesh3dOptions { max_volume: 0.0, ..Default::default() }.check(), "maxVolume"),
        (Mesh3dOptions { boundary_sliver_angle: 40.0, ..Default::default() }.check(), "boundarySliverAngle"),
        (ConformOptions { encroachment_margin: 0.5, ..Default::default() }.check(), "encroachmentMargin"),
        (ConformOptions { protect_below_degrees: 200.0, ..Default::default() }.check(), "protectBelowDegrees"),
        (SliverOptions { exudation_weight_ratio: 0.5, ..Default::default() }.check(), "exudationWeightRatio"),
        (StructuredOptions { size: f64::INFINITY, ..Default::default() }.check(), "size"),
        (StructuredOptions { max_triangles: 0, ..Default::default() }.check(), "maxTriangles"),
        (SolveOptions { relaxation: 2.0, ..Default::default() }.check(), "relaxation"),
        (SampleOptions { safety: 0.0, ..Default::default() }.check(), "safety"),
        (Crust3dOptions { normal_angle: 0.0, ..Default::default() }.check(), "normalAngle"),
        (CoconeOptions { theta: 2.0, ..Default::default() }.check(), "theta"),
        (CoconeOptions { sharp_angle: 1.0, ..Default::default() }.check(), "sharpAngle"),
    ];
    for (r, name) in rows {
        assert_eq!(argument(r), name);
    }
    // The defaults pass.
    assert!(RefineOptions::default().check().is_ok() && Mesh3dOptions::default().check().is_ok());
    assert!(SmoothOptions::default().check().is_ok() && StructuredOptions::default().check().is_ok());
}

#[test]
fn the_algorithms_run_the_checks() {
    let square = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
    let bad = RefineOptions { min_angle: 60.0, ..Default::default() };
    let e = crustmesh::refine(&square, &bad).unwrap_err();
    assert!(e.to_string().starts_with("minAngle: 60 degrees"), "{e}");
    let bad =
        OptimizeOptions { smooth: SmoothOptions { tolerance: f64::NAN, ..Default::default() }, ..Default::default() };
    assert!(crustmesh::optimize::optimize(&square, &bad).unwrap_err().to_string().starts_with("tolerance: NaN"));
    let cube = crustmesh::polyhedron::cube(1.0);
    let bad = Mesh3dOptions { max_volume: -1.0, ..Default::default() };
    assert!(crustmesh::mesh3d::mesh3d(&cube, &bad).unwrap_err().to_string().starts_with("maxVolume: must be positive"));
}

#[test]
fn the_surface_writer_checks_its_arrays() {
    use crustmesh::formats::points3d::{write, Format};
    let v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    assert!(write(&v, &[0, 1, 2], Format::Off).is_ok());
    let e = write(&v, &[0, 1, 3], Format::Off).unwrap_err().to_string();
    assert_eq!(e, "triangles: vertex id 3 at index 2 is out of range, there are 3 vertices");
    assert!(write(&v[..8], &[], Format::Ply).unwrap_err().to_string().starts_with("vertices: length 8"));
    assert!(write(&[0.0, f64::NAN, 0.0], &[], Format::Obj).unwrap_err().to_string().starts_with("vertices[1] is NaN"));
    assert!(matches!(write(&v, &[], Format::Xyz), Err(Error::InvalidArgument { argument: "format", .. })));
}

#[test]
fn curve_shapes_and_freehand_limits_are_checked() {
    use crustmesh::curve::{Curve, Shape};
    let e = Curve::parametric_checked(Shape::Ellipse { a: 1.0, b: -1.0 }, 100).unwrap_err();
    assert_eq!(e.to_string(), "shape: b = -1 must be a positive number");
    assert!(Curve::parametric_checked(Shape::Rose { a: 1.0, k: 3 }, 100).is_err());
    assert_eq!(
        Curve::parametric_checked(Shape::Ellipse { a: 2.0, b: 1.0 }, 2).unwrap_err().to_string(),
        "n: 2 vertices; between 3 and 1000000"
    );
    let good = Curve::parametric_checked(Shape::Ellipse { a: 2.0, b: 1.0 }, 100).unwrap();
    assert_eq!(good, Curve::parametric(Shape::Ellipse { a: 2.0, b: 1.0 }, 100));
    let stroke = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    assert!(matches!(
        Curve::freehand(&stroke, true, 1001, 100),
        Err(Error::InvalidArgument { argument: "passes", .. })
    ));
    assert!(matches!(Curve::freehand(&stroke, true, 3, 2), Err(Error::InvalidArgument { argument: "n", .. })));
    assert!(Curve::freehand(&stroke, true, 3, 100).is_ok());
}
