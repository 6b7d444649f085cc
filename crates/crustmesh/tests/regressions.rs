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
/// demanded `>=` exactly, failed. The guard measures its range through cosines, the statistics
/// through atan2: they agree to rounding, which is the project's tolerance (1e-9 degrees,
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

/// fuzz target `refine`, NOT FIXED (ROBUSTNESS.md, F10): a hole ring whose segment 9-10 is a few
/// ulps long (vertices 1e-55 apart at coordinates of 1.8e-39). The refiner splits it; each split
/// point is a rounded midpoint, an ulp off the segment's line, which is a fifth of the segment's
/// length, far beyond `check::SEGMENT_TOLERANCE` (1e-9 of the length): `check_mesh` reports "input
/// segment 9 (9-10) is not a chain". Either the refiner should not split subsegments a few ulps
/// long, or the checker's tolerance should include the coordinates' rounding; both change
/// documented behaviour and are left for a decision.
#[test]
#[ignore = "known: subsegments a few ulps long are split, and their split points fail the checker's tolerance"]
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

/// fuzz target `parsers3d` (F12): a `.ply` header listing 69,684,511,646,614 elements of a kind
/// with no properties made both readers loop over them (hours, a hang), though such elements take
/// no bytes and no tokens. They are now skipped at once, and the file reads as what the rest of it
/// holds.
#[test]
fn ply_elements_without_properties_are_skipped_whatever_their_count() {
    use crustmesh::formats::points3d::read_ply;
    let started = std::time::Instant::now();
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
    assert!(started.elapsed() < std::time::Duration::from_secs(5), "no loop over the empty elements");
}
