//! Regression tests from the fuzz targets (fuzz/README.md, ROBUSTNESS.md): each holds the
//! minimized input of one finding, named after what it caught.

use crustmesh::check::{check_mesh, check_triangulation};
use crustmesh::ruppert::{Encroachment, Order};
use crustmesh::{Pslg, RefineOptions};

/// fuzz target `triangulate`: three collinear points whose x offsets from the first point round to
/// the same value (8 + 3.9e-34 = 8 = 8 - 0): the collinear hull dropped point 2 as a duplicate.
#[test]
fn collinear_hull_keeps_points_whose_offsets_round_equal() {
    let coords = [-8.0, -8.0, 3.852094987644636e-34, -8.0, 0.0, -8.0];
    let t = crustmesh::triangulate(&coords).unwrap();
    check_triangulation(&coords, &t).unwrap();
    assert_eq!(t.hull, vec![0, 2, 1]);
    // The same along a vertical line, and with -0 and 0 as one point (the smaller index kept).
    let vertical = [5.0, -8.0, 5.0, 3.852094987644636e-34, 5.0, 0.0, 5.0, -0.0];
    let t = crustmesh::triangulate(&vertical).unwrap();
    check_triangulation(&vertical, &t).unwrap();
    assert_eq!(t.hull, vec![0, 2, 1]);
}

/// fuzz target `refine`: a triangle whose corner 0 has an isolated input vertex 2 ulps away, on
/// the other segment through it. The refinement is right; `check_mesh` was not: its greedy walk
/// along segment 0-1 met a tie (the distances to the far end rounding equal), stepped onto the
/// other segment's chain (within tolerance of segment 0-1 near the corner) and reported "not a
/// chain". The checker now searches (depth first) instead of walking.
#[test]
fn check_mesh_finds_chains_past_a_vertex_two_ulps_off_a_corner() {
    let pslg = Pslg {
        vertices: vec![-7.0, -7.000000000000002, 23.0, 13.0, -7.0, 22.999999999999993, -7.0, -7.0],
        segments: vec![0, 1, 1, 2, 2, 0],
        holes: vec![],
        regions: vec![-4.0, -4.0, 0.0, 0.0],
    };
    let valid = pslg.validated().unwrap();
    let mesh = crustmesh::conforming(&pslg, 2000).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    let options = RefineOptions {
        min_angle: 22.666666666666664,
        off_centers: false,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
        max_steiner: 2000,
        ..Default::default()
    };
    check_mesh(&valid, &crustmesh::refine(&pslg, &options).unwrap()).unwrap();
}

/// fuzz target `refine`: isolated input vertices outside the domain within 5e-15 of segment 1-2
/// (less than the rounding of its split points, about 3.6e-15 at |x| = 23). A rounded split point
/// landed beyond one of them, the chain passed on its other side and it ended up inside the
/// domain: "boundary edge 4-728 is not a segment". A split point is now refused (the subsegment left
/// as too short) when the apex of the triangle on its side lies in the sliver a, m, b (exact orient2d).
#[test]
fn split_points_do_not_pass_vertices_next_to_a_segment() {
    let pslg = Pslg::new(
        vec![
            2.0,
            4.0,
            -8.000000000000002,
            -8.0,
            23.0,
            22.999999999999996,
            23.0,
            23.0,
            23.0,
            22.99999999999999,
            -8.0,
            -8.0,
            -7.0,
            -7.0,
        ],
        vec![0, 1, 1, 2, 2, 3, 3, 0],
    );
    let valid = pslg.validated().unwrap();
    check_mesh(&valid, &crustmesh::constrained(&pslg).unwrap()).unwrap();
    let mesh = crustmesh::conforming(&pslg, 2000).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    // (About 750 splits remain: vertex 5 is 2 ulps from vertex 1, so the subsegments at vertex 1
    // are split down to the ulps, until the "too short to split" rule stops them.)
    let options = RefineOptions {
        min_angle: 22.666666666666664,
        off_centers: false,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
        max_steiner: 2000,
        ..Default::default()
    };
    check_mesh(&valid, &crustmesh::refine(&pslg, &options).unwrap()).unwrap();
    check_mesh(&valid, &crustmesh::refine(&pslg, &RefineOptions { max_steiner: 2000, ..Default::default() }).unwrap())
        .unwrap();
}

/// fuzz target `optimize`: Lloyd with sliding vertices and the angle guard, on a refined
/// quadrilateral whose smallest angle is the input corner at vertex 0 (15.8 degrees). The two
/// vertices next to the corner slide along its segments, so the corner angle is recomputed from
/// rounded positions: `stats.min_angle` went down by 4e-15 degrees, and the fuzz target, which
/// demanded `>=` exactly, failed. The guard and the statistics measure angles by different
/// formulas: they agree to rounding, which is the project's tolerance (1e-9 degrees,
/// tests/optimize.rs) and now the target's.
#[test]
fn sliding_next_to_a_small_corner_keeps_the_angle_floor_up_to_rounding() {
    use crustmesh::smoothing::{Boundary, SmoothOptions};
    let pslg = Pslg::new(vec![-8.0, -7.0, 14.0, 6.0, 14.0, 14.0, 12.0, 14.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
    let mesh =
        crustmesh::refine(&pslg, &RefineOptions { min_angle: 30.0, max_steiner: 300, ..Default::default() }).unwrap();
    let valid = pslg.validated().unwrap();
    for iterations in 1..=2 {
        let options = SmoothOptions {
            iterations,
            tolerance: 0.0,
            boundary: Boundary::Slide,
            keep_angle_range: true,
            ..Default::default()
        };
        for (smoothed, _) in
            [crustmesh::lloyd::lloyd(&mesh, &options).unwrap(), crustmesh::odt::odt(&mesh, &options).unwrap()]
        {
            check_mesh(&valid, &smoothed).unwrap();
            assert!(smoothed.stats.min_angle >= mesh.stats.min_angle - 1e-9);
            assert!(smoothed.stats.max_angle <= mesh.stats.max_angle + 1e-9);
        }
    }
}

/// Triangle's readers: a header whose attribute count is near usize::MAX made `3 + n_attr`
/// (`.node`, `.poly` vertices) and `4 + n_attr` (`.ele`) overflow: a panic (debug) or an index out
/// of bounds (release) instead of an error naming the line. Found reading the code while writing
/// the `parsers` target, confirmed by running these inputs through it; the target's seeds now
/// hold them.
#[test]
fn huge_attribute_counts_are_parse_errors_not_overflows() {
    use crustmesh::formats::triangle::{read_ele, read_node, read_poly};
    for text in ["1 2 18446744073709551615 0\n0 0 0\n", "1 2 18446744073709551613 1\n0 0 0 7\n"] {
        let e = read_node(text).unwrap_err().to_string();
        assert!(e.contains("line 2"), "{e}");
        assert!(read_poly(&format!("{text}0 0\n"), None).is_err());
    }
    for text in ["1 3 18446744073709551615\n0 0 1 2\n", "1 3 18446744073709551612\n0 0 1 2 5\n"] {
        let e = read_ele(text, 0, 3).unwrap_err().to_string();
        assert!(e.contains("line 2"), "{e}");
    }
    // No points, any attribute count: a valid (empty) file.
    assert!(read_node("0 2 18446744073709551615 0\n").unwrap().is_empty());
}

/// fuzz target `refine`: a polygon with a hole at coordinates about 1e-29. Split points between
/// vertices on either side of x = 0 or y = 0 can get a coordinate of about 1e-45, below the exact predicates' range: spade refused the vertex after the split had removed
/// the subsegment's constraint, so the segment was lost ("boundary edge 1-13 is not a segment") and
/// the refinement stopped early. Such a split point is now refused before anything changes (the
/// subsegment is left, as one too short to split), and such a Steiner point skips its triangle
/// (reported `NoPlace`). (Setting the coordinate to zero instead was tried first: at coordinates of
/// 1e-40, next to the range's end, that moved split points off their segments, which fuzzing found
/// as the next test's failure.)
#[test]
fn split_points_with_coordinates_below_the_predicates_range_are_not_inserted() {
    let pslg = Pslg::new(
        vec![
            -7.000000000000002e-30,
            0.0,
            -3.0000000000000017e-30,
            -3.0000000000000006e-30,
            9.000000000000001e-30,
            0.0,
            2.2999999999999994e-29,
            -8e-30,
            2.3000000000000002e-29,
            4e-30,
            2.3000000000000002e-29,
            2.3000000000000002e-29,
            -2.4166666666666673e-30,
            1.4166666666666669e-30,
            5.833333333333329e-31,
            -8.333333333333333e-31,
            9.583333333333334e-30,
            1.4166666666666669e-30,
            2.008333333333333e-29,
            -4.583333333333333e-30,
            2.0083333333333335e-29,
            4.4166666666666675e-30,
            2.0083333333333335e-29,
            1.866666666666667e-29,
            -3.0000000000000003e-30,
            -8e-30,
        ],
        vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 6],
    );
    let valid = pslg.validated().unwrap();
    let mesh = crustmesh::conforming(&pslg, 2000).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    let options = RefineOptions {
        min_angle: 22.666666666666664,
        max_area: 6.35e-60,
        off_centers: false,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
        max_steiner: 2000,
        ..Default::default()
    };
    let mesh = crustmesh::refine(&pslg, &options).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    // The same shape at scale 1 was always fine: the failure was the scale.
    let unit = Pslg::new(pslg.vertices.iter().map(|x| x * 1e30).collect(), pslg.segments.clone());
    check_mesh(&unit.validated().unwrap(), &crustmesh::conforming(&unit, 2000).unwrap()).unwrap();
}

/// fuzz target `triangulate`: copies (-0, y) and (0, y) of one point, with (0, y') for y' < y also
/// in the input. The duplicates' ids were grouped after a sort by `total_cmp`, which puts -0 before
/// 0 and so (0, y') between the two copies: they fell into two groups and the merged vertex got
/// neither copy's id ("point 1 (and 1 copies) is used by 0 vertices"). The sort now treats -0 as 0, and so does the
/// checker's own grouping (it had the same flaw).
#[test]
fn duplicates_at_minus_zero_and_zero_keep_one_id_when_sorted_apart() {
    let coords = [-0.0, -8e-30, 0.0, -2.944495945798943e47, 0.0, -8e-30, 20.0, 20.0, -8e-30, 20.0];
    let t = crustmesh::triangulate(&coords).unwrap();
    check_triangulation(&coords, &t).unwrap();
    assert!(t.triangles.contains(&0) && !t.triangles.contains(&2), "{:?}", t.triangles);
    // Either order of the copies.
    let swapped = [0.0, -8e-30, 0.0, -2.944495945798943e47, -0.0, -8e-30, 20.0, 20.0, -8e-30, 20.0];
    let t = crustmesh::triangulate(&swapped).unwrap();
    check_triangulation(&swapped, &t).unwrap();
}

/// fuzz target `structured`: the advancing front on a polygon whose outer ring has two vertices
/// 7e-15 apart (3, 4) and whose hole, the ring shrunk, two 4e-15 apart (8, 9), with h about a third
/// of the diagonal. The front grew the triangle (9, 8, 14), new vertex 14 within 6e-15 of 8 and 9,
/// and the closing constrained triangulation emitted it again as (8, 14, 9): "directed edge 8-14
/// used twice". The closure kept each triangle whose rounded centroid was inside the remaining
/// loops, and a sliver's rounded centroid can lie outside the sliver. It now decides once per group
/// of triangles connected across non-loop edges, by the centroid of the group's largest triangle.
#[test]
fn advancing_front_emits_each_triangle_once_next_to_nearly_coincident_vertices() {
    use crustmesh::structured::{structured_mesh, StructuredKind, StructuredOptions};
    let coords = [
        9.0,
        7.0,
        1.0,
        0.0,
        10.0,
        0.0,
        23.0,
        22.999999999999993,
        23.0,
        23.0,
        9.525,
        7.449999999999999,
        2.5250000000000004,
        1.3249999999999993,
        10.4,
        1.3249999999999993,
        21.775,
        21.449999999999996,
        21.775,
        21.45,
    ];
    let shape = Pslg::polygon(&coords, &[5]).unwrap();
    let size = 22f64.hypot(23.0) / 3.0;
    let mesh =
        structured_mesh(&shape, StructuredKind::AdvancingFront, &StructuredOptions { size, max_triangles: 20_000 })
            .unwrap();
    let mut directed: Vec<(u32, u32)> =
        mesh.triangles.chunks_exact(3).flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]).collect();
    directed.sort_unstable();
    let before = directed.len();
    directed.dedup();
    assert_eq!(directed.len(), before, "a directed edge is used twice: {:?}", mesh.triangles);
}

/// fuzz target `refine` (F10): a hole ring whose segment 9-10 is a few ulps long (vertices 1e-55
/// apart at coordinates of 1.8e-39). Its split points are rounded to the coordinates' grid, an ulp
/// off the segment's line: a fifth of the segment's length, far beyond `check::SEGMENT_TOLERANCE`
/// (1e-9 of the length), and `check_mesh` reported "input segment 9 (9-10) is not a chain". The
/// checker's tolerance now includes the coordinates' rounding (`check::SEGMENT_ROUNDING_ULPS`), and
/// split points are constructed from the input segment's ends, one rounding off its line.
#[test]
fn segments_a_few_ulps_long_stay_chains_after_splitting() {
    let coords = vec![
        -8e-40,
        1e-40,
        1e-40,
        1e-40,
        2.2999999999999998e-39,
        -7e-40,
        2.3000000000000007e-39,
        2.3000000000000004e-39,
        2.2999999999999988e-39,
        2.2999999999999998e-39,
        1e-40,
        2.3000000000000004e-39,
        -1.0625000000000004e-40,
        4.625e-40,
        4.5625e-40,
        4.625e-40,
        1.8312499999999997e-39,
        -3.7499999999999946e-41,
        1.8312500000000003e-39,
        1.8375e-39,
        1.8312499999999994e-39,
        1.8374999999999998e-39,
        4.5625e-40,
        1.8375e-39,
    ];
    let pslg = Pslg::polygon(&coords, &[6]).unwrap();
    let valid = pslg.validated().unwrap();
    let options = RefineOptions {
        min_angle: 11.466666666666667,
        off_centers: false,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
        max_steiner: 2000,
        ..Default::default()
    };
    check_mesh(&valid, &crustmesh::refine(&pslg, &options).unwrap()).unwrap();
    check_mesh(&valid, &crustmesh::refine(&pslg, &RefineOptions { max_steiner: 2000, ..Default::default() }).unwrap())
        .unwrap();
    check_mesh(&valid, &crustmesh::conforming(&pslg, 2000).unwrap()).unwrap();
    check_mesh(&valid, &crustmesh::ruppert::triangulate_polygon(&coords, &[6]).unwrap()).unwrap();
}

/// fuzz target `refine` (F11): two rings, the inner a scaled copy of the outer, whose segments 3-4
/// and 14-15 run 3e-16 apart over most of their length (vertex 15 lies that close to segment 3-4).
/// A split point of one, rounded, landed beyond the other; the subsegments to it could not be
/// added as constraints and a chain lost a link ("input segment 3 (3-4) is not a chain of mesh
/// segments"). A split point now has to lie on its subsegment or inside a triangle beside it
/// (located with exact predicates), or the subsegment is left unsplit.
#[test]
fn split_points_of_segments_a_rounding_apart_stay_on_their_own_side() {
    let pslg = Pslg {
        vertices: vec![
            -2.0,
            10.0,
            3.0,
            9.0,
            1.0,
            4.0,
            3.0,
            4.0,
            -8.0,
            -8.0,
            4.0,
            3.0,
            9.0,
            1.0,
            20.0,
            3.0,
            20.0,
            20.0,
            23.0,
            23.000000000000004,
            4.0,
            23.000000000000004,
            -0.875,
            9.795454545454545,
            3.5,
            8.920454545454545,
            1.75,
            4.545454545454545,
            3.5,
            4.545454545454545,
            -6.125,
            -5.954545454545455,
            4.375,
            3.670454545454545,
            8.75,
            1.920454545454545,
            18.375,
            3.670454545454545,
            18.375,
            18.545454545454547,
            21.0,
            21.170454545454547,
            4.375,
            21.170454545454547,
            4.0,
            -5.0,
            4.0,
            11.0,
            3.0,
            3.0,
        ],
        segments: vec![
            0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 0, 11, 12, 12, 13, 13, 14, 14, 15, 15, 16,
            16, 17, 17, 18, 18, 19, 19, 20, 20, 21, 21, 11,
        ],
        holes: vec![],
        regions: vec![],
    };
    chains_hold_without_angle_bound_with_defaults_and_conforming(&pslg);
}
/// The F11 inputs' checks: the options the fuzzer decoded (no angle bound: only encroached
/// subsegments are split), the defaults, and a conforming triangulation, each under the exact mesh
/// checker.
fn chains_hold_without_angle_bound_with_defaults_and_conforming(pslg: &Pslg) {
    let valid = pslg.validated().unwrap();
    let options = RefineOptions {
        min_angle: 0.0,
        off_centers: false,
        encroachment: Encroachment::Circle,
        order: Order::WorstFirst,
        max_steiner: 2000,
        ..Default::default()
    };
    check_mesh(&valid, &crustmesh::refine(pslg, &options).unwrap()).unwrap();
    let quality = crustmesh::refine(pslg, &RefineOptions { max_steiner: 2000, ..Default::default() }).unwrap();
    check_mesh(&valid, &quality).unwrap();
    check_mesh(&valid, &crustmesh::conforming(pslg, 2000).unwrap()).unwrap();
}

/// fuzz target `refine` (F11, first input): two "triangles" a few ulps wide along y = x, one inside
/// the other, and two free vertices: "input segment 4 (4-5) is not a chain (stuck at 38)". The
/// same family as the rings of `split_points_of_segments_a_rounding_apart_stay_on_their_own_side`.
#[test]
fn nested_slivers_along_a_diagonal_keep_their_chains() {
    let pslg = Pslg::new(
        vec![
            -8.0,
            -7.999999999999999,
            19.00000000000001,
            19.00000000000001,
            22.999999999999996,
            23.00000000000001,
            1.6666666666666679,
            1.6666666666666714,
            15.166666666666673,
            15.166666666666675,
            17.166666666666664,
            17.166666666666675,
            4.0,
            6.0,
            1.0,
            10.0,
        ],
        vec![0, 1, 1, 2, 2, 0, 3, 4, 4, 5, 5, 3],
    );
    chains_hold_without_angle_bound_with_defaults_and_conforming(&pslg);
}

/// fuzz target `refine` (F13, found while mending F11): a quadrilateral whose right side bends by
/// an ulp at vertex 1 (x = 23.00000000000001 between two vertices at x = 23) and ends in a segment
/// 1e-14 long. Subsegments there cannot all be split (their rounded split points would pass
/// vertices), and a circumcentre that encroached only such subsegments was inserted anyway: it
/// landed on one, spade split it, and the faces beyond took the inside label ("boundary edge
/// 65-115 is not a segment"). Such a circumcentre is now left, and its triangle reported.
#[test]
fn circumcentres_that_encroach_only_unsplittable_subsegments_are_left() {
    let pslg = Pslg {
        vertices: vec![23.0, 1.0, 23.00000000000001, 2.0, 23.0, 22.99999999999999, 23.0, 23.0, 2.0, 23.0],
        segments: vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 0],
        holes: vec![],
        regions: vec![],
    };
    let valid = pslg.validated().unwrap();
    for encroachment in [Encroachment::Circle, Encroachment::Lens] {
        for order in [Order::ShortestEdgeFirst, Order::WorstFirst] {
            let options = RefineOptions {
                min_angle: 34.0,
                off_centers: false,
                encroachment,
                order,
                max_steiner: 2000,
                ..Default::default()
            };
            let mesh = crustmesh::refine(&pslg, &options).unwrap();
            check_mesh(&valid, &mesh).unwrap();
            // The domain's area, to rounding: no triangle outside, none missing.
            let area = 0.5 * 21.0 * 22.0;
            assert!((mesh.area() - area).abs() <= 1e-9 * area, "area {} against {area}", mesh.area());
        }
    }
}

/// fuzz target `optimize` (F7): a domain at coordinates about 2e-8 with vertices 1e-20 apart,
/// refined to a smallest angle of 1.8e-7 degrees (1.5e-5 degrees since split points are built on
/// their input segments). The angle guard of Lloyd and ODT measured angles by their cosines, which
/// round to 1 below about 1e-6 degrees and resolve 1e-5 degrees to a few parts in a thousand, so
/// Lloyd lowered that floor to 1.55e-7 degrees. The guard now measures angles by atan2 (see also
/// the unit test `smoothing::tests::the_guard_resolves_angles_that_cosines_cannot`); here the
/// floor holds to a relative 1e-9. The finding's refined mesh (20 degrees, 300 Steiner points)
/// no longer has such a floor since the shells cover right angles (7.9e-4 degrees): the guard is
/// tested on the domain's constrained Delaunay triangulation, whose floor is below 1e-4 degrees.
#[test]
fn the_angle_guard_holds_floors_below_a_millionth_of_a_degree() {
    use crustmesh::smoothing::{Boundary, Density, SmoothOptions};
    let pslg = Pslg {
        vertices: vec![
            -8e-9,
            -6.000000000000001e-9,
            -8e-9,
            -7.0000000000000015e-9,
            -8e-9,
            -8e-9,
            2.1000000000000003e-8,
            -4.000000000000001e-9,
            2.3e-8,
            2.2999999999999988e-8,
            2.3e-8,
            2.3e-8,
            -8e-9,
            1.8000000000000002e-8,
            0.0,
            1e-8,
            -4.906249999999999e-9,
            -2.9687500000000014e-9,
            -4.906249999999999e-9,
            -3.7187500000000015e-9,
            -4.906249999999999e-9,
            -4.46875e-9,
            1.684375e-8,
            -1.4687500000000012e-9,
            1.8343750000000002e-8,
            1.878124999999999e-8,
            1.8343750000000002e-8,
            1.878125e-8,
            -4.906249999999999e-9,
            1.503125e-8,
            1.0937500000000003e-9,
            9.03125e-9,
        ],
        segments: vec![
            0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 0, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15, 8,
        ],
        holes: vec![],
        regions: vec![],
    };
    let valid = pslg.validated().unwrap();
    let mesh = crustmesh::ruppert::constrained(&pslg).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    assert!(mesh.stats.min_angle < 1e-4, "the case needs a floor below 1e-4 degrees: {}", mesh.stats.min_angle);
    let options = SmoothOptions {
        iterations: 4,
        tolerance: 0.0,
        boundary: Boundary::Fixed,
        keep_angle_range: true,
        density: Density::MeshSize,
        ..Default::default()
    };
    for (name, (smooth, _)) in [
        ("lloyd", crustmesh::lloyd::lloyd(&mesh, &options).unwrap()),
        ("odt", crustmesh::odt::odt(&mesh, &options).unwrap()),
    ] {
        check_mesh(&valid, &smooth).unwrap();
        // Relative to the floor itself: the statistics and the guard round differently.
        let floor = mesh.stats.min_angle;
        assert!(
            smooth.stats.min_angle >= floor * (1.0 - 1e-9),
            "{name}: smallest angle {floor} -> {}",
            smooth.stats.min_angle
        );
        assert!(smooth.stats.max_angle <= mesh.stats.max_angle + 1e-9, "{name}: largest angle went up");
    }
}

/// fuzz target `optimize` (F14): ODT with sliding vertices on a refined domain between two rings
/// (the inner a hole, each with a segment an ulp long at a corner). In the second iteration two
/// vertices came to the same position one after the other in the re-triangulation's insertion
/// order; spade merged them (returning the last vertex, which the check for merges missed), every
/// later vertex id was off by one, and the smoothed mesh had clockwise triangles ("triangle 27
/// ([203, 91, 217]) is not counter-clockwise"). Merged positions are now detected by the vertex
/// count, and such an iteration's moves are not taken.
#[test]
fn smoothing_detects_two_vertices_moved_onto_one_point() {
    use crustmesh::smoothing::{Boundary, Density, SmoothOptions};
    let pslg = Pslg {
        vertices: vec![
            -8.0,
            -7.0,
            -8.0,
            -8.0,
            -6.0,
            -8.0,
            23.0,
            0.0,
            23.0,
            19.0,
            23.0,
            23.0,
            23.0,
            23.000000000000004,
            -5.75,
            -5.375,
            -5.75,
            -6.25,
            -4.0,
            -6.25,
            21.375,
            0.75,
            21.375,
            17.375,
            21.375,
            20.875,
            21.375,
            20.875000000000004,
        ],
        segments: vec![0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 0, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 7],
        holes: vec![11.499999999999996, 3.5],
        regions: vec![],
    };
    let valid = pslg.validated().unwrap();
    let refine = RefineOptions { min_angle: 29.647058823529413, max_steiner: 300, ..Default::default() };
    let mesh = crustmesh::refine(&pslg, &refine).unwrap();
    check_mesh(&valid, &mesh).unwrap();
    for iterations in 1..=4 {
        let options = SmoothOptions {
            iterations,
            tolerance: 0.0,
            boundary: Boundary::Slide,
            keep_angle_range: false,
            density: Density::Uniform,
            ..Default::default()
        };
        let (odt, _) = crustmesh::odt::odt(&mesh, &options).unwrap();
        check_mesh(&valid, &odt).unwrap_or_else(|e| panic!("odt, {iterations} iterations: {e}"));
        let (lloyd, _) = crustmesh::lloyd::lloyd(&mesh, &options).unwrap();
        check_mesh(&valid, &lloyd).unwrap_or_else(|e| panic!("lloyd, {iterations} iterations: {e}"));
    }
}

/// fuzz target `triangulate` (F15): the Voronoi cells of four distinct points (24 with copies) in
/// a box one ulp wide at -8. Only the box's corners are representable inside it, so the cells'
/// corners round onto them and their areas added up to half the box's: the target demanded 1e-9
/// of the box's area, which rounding cannot give at that scale. The target, not the library: it now
/// allows each cell an ulp of the coordinates times the box's perimeter, beside 1e-9 of the area.
/// What holds at every scale is checked here: every corner inside the box, no negative cell, and
/// the total within that rounding bound.
#[test]
fn voronoi_cells_in_a_box_one_ulp_wide_stay_inside_and_add_up_to_rounding() {
    let (a, b, c) = (-8.0, -8.000000000000005, -8.000000000000002);
    let mut coords = vec![a, a, a, a, a, a, a, a, a, b];
    for _ in 0..18 {
        coords.extend([b, b]);
    }
    coords.extend([b, c]);
    assert_eq!(coords.len(), 48);
    let t = crustmesh::triangulate(&coords).unwrap();
    check_triangulation(&coords, &t).unwrap();
    let bounds = [-8.000000000000004, -8.000000000000004, -8.000000000000002, -8.000000000000002];
    let v = crustmesh::voronoi(&coords, &t, bounds).unwrap();
    let (w, h) = (bounds[2] - bounds[0], bounds[3] - bounds[1]);
    let sign = if v.orientation() == crustmesh::Orientation::Clockwise { -1.0 } else { 1.0 };
    let mut total = 0.0;
    for i in 0..v.len() {
        let cell = v.cell(i);
        let mut twice = 0.0;
        for k in 0..cell.len() {
            let (p, q) = (cell[k], cell[(k + 1) % cell.len()]);
            assert!(p[0] >= bounds[0] && p[0] <= bounds[2] && p[1] >= bounds[1] && p[1] <= bounds[3], "{p:?}");
            twice += (p[0] - bounds[0]) * (q[1] - bounds[1]) - (q[0] - bounds[0]) * (p[1] - bounds[1]);
        }
        assert!(sign * twice >= 0.0, "cell {i} has a negative area");
        total += 0.5 * sign * twice;
    }
    let rounding = 4.0 * f64::EPSILON * 8.000000000000004 * 2.0 * (w + h);
    assert!((total - w * h).abs() <= 1e-9 * w * h + rounding * v.len() as f64, "{total} against {}", w * h);
}

/// fuzz target `parsers3d` (F12): a `.ply` header listing 69,684,511,646,614 elements of a kind
/// with no properties made both readers loop over them (hours, a hang), though such elements take
/// no bytes and no tokens. They are now skipped at once, and the file reads as what the rest of it
/// holds (a reader that looped over them again would not return from this test).
#[test]
fn ply_elements_without_properties_are_skipped_whatever_their_count() {
    use crustmesh::formats::points3d::read_ply;
    for format in ["ascii", "binary_little_endian", "binary_big_endian"] {
        let mut file = format!(
            "ply\nformat {format} 1.0\nelement nothing 69684511646614\nelement vertex 1\nproperty float x\n\
             property float y\nproperty float z\nend_header\n"
        )
        .into_bytes();
        match format {
            "ascii" => file.extend(b"1 2 3\n"),
            "binary_little_endian" => [1f32, 2.0, 3.0].iter().for_each(|v| file.extend(v.to_le_bytes())),
            _ => [1f32, 2.0, 3.0].iter().for_each(|v| file.extend(v.to_be_bytes())),
        }
        let surface = read_ply(&file).unwrap_or_else(|e| panic!("{format}: {e}"));
        assert_eq!(surface.vertices, [1.0, 2.0, 3.0], "{format}");
    }
}

/// fuzz target `mesh3d` (F16; its seed `fuzz/seeds/mesh3d/nearly-flat-box-volume`): an octahedron
/// whose vertex (-1, 0, 0) moved to the grid point (1, 0, 0) and then 3 ulps back is nearly flat
/// (volume 2.6e-16 for coordinates of order 1). The mesh's volume, a sum of tetrahedron volumes each
/// off by a few ulps of L^3, came out 2.2e-16: outside the target's tolerance of 1e-9 of the volume,
/// inside the rounding of the sum, which the target now adds (16 eps (tetrahedra + 1) (2 L)^3).
/// Every other check of the target passes on it: positive tetrahedra, regular (here Delaunay) for
/// the weights, input vertices kept.
#[test]
fn a_nearly_flat_polyhedron_keeps_its_volume_up_to_the_rounding_of_the_sum() {
    use crustmesh::delaunay3d::orient3d;
    use crustmesh::mesh3d::exudation::check_regular;
    use crustmesh::mesh3d::{mesh3d, Mesh3dOptions, SliverOptions};
    use crustmesh::polyhedron::octahedron;
    let mut poly = octahedron(1.0);
    poly.vertices[3] = 1.0 - 3.0 * f64::EPSILON / 2.0; // three ulps below 1
    let want = poly.volume();
    assert_eq!(want, 2.590520390792032e-16, "the finding's polyhedron");
    // The seed's options: radius-edge 1.5, no Steiner budget, one pass, no sliver stages, no
    // subface splitting, no merging of coplanar triangles.
    let mut o = Mesh3dOptions {
        radius_edge: 1.5,
        max_volume: f64::INFINITY,
        max_steiner: 0,
        max_passes: 1,
        sliver_angle: 15.0,
        boundary_sliver_angle: 10.0,
        slivers: SliverOptions {
            odt_iterations: 0,
            perturbation_rounds: 0,
            exudation_rounds: 0,
            target_angle: 15.0,
            ..SliverOptions::default()
        },
        ..Mesh3dOptions::default()
    };
    o.conform.split_encroached_subfaces = false;
    o.conform.merge_coplanar = false;
    o.conform.protect_below_degrees = 90.0;
    o.conform.encroachment_margin = 1e-10;
    let m = mesh3d(&poly, &o).unwrap();
    assert!(m.report.conform.complete, "the boundary conformed");
    assert_eq!(m.vertices, poly.vertices, "no Steiner point, input vertices kept bit for bit");
    let p = |i: u32| {
        let i = 3 * i as usize;
        [m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]]
    };
    for t in m.tetrahedra.chunks_exact(4) {
        assert!(orient3d(p(t[0]), p(t[1]), p(t[2]), p(t[3])) > 0.0, "tetrahedron {t:?} not positive");
    }
    check_regular(&m.vertices, &m.tetrahedra, &m.weights).unwrap();
    let vol = m.report.quality.total_volume;
    let extent = poly.vertices.iter().fold(0.0f64, |a, &x| a.max(x.abs()));
    let rounding = 16.0 * f64::EPSILON * (m.tetrahedra.len() / 4 + 1) as f64 * (2.0 * extent).powi(3);
    eprintln!("volume {vol:e} against {want:e}, rounding bound {rounding:e}, {} tetrahedra", m.tetrahedra.len() / 4);
    assert!((vol - want).abs() <= 1e-9 * want + rounding, "volume {vol} against {want}");
}

/// `check_regular` on arrays that do not fit together (weights short of the vertices, an id past
/// them, a coordinate list not in triples): a message naming the array, never an index panic.
#[test]
fn check_regular_names_arrays_that_do_not_fit() {
    use crustmesh::mesh3d::exudation::check_regular;
    let vertices = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let tet = [0u32, 1, 2, 3];
    check_regular(&vertices, &tet, &[0.0; 4]).unwrap();
    let short = check_regular(&vertices, &tet, &[0.0; 3]).unwrap_err();
    assert!(short.starts_with("weights:"), "{short}");
    let past = check_regular(&vertices, &[0, 1, 2, 4], &[0.0; 4]).unwrap_err();
    assert!(past.contains("tetrahedra[3]"), "{past}");
    let odd = check_regular(&vertices[..11], &tet, &[0.0; 3]).unwrap_err();
    assert!(odd.starts_with("vertices:"), "{odd}");
}
