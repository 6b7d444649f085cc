//! `cargo bench -p crustmesh-render --bench frame`: a 1280x800 frame of the anti-aliased Delaunay
//! edges of 2k, 7k and 50k random points, drawn in full, and the frame after dragging one point
//! (re-triangulation excluded: that is the core's benchmark), with tiny-skia's own stroker drawing
//! the same edges beside it. Median of several runs.

use crustmesh::delaunay::next_halfedge;
use crustmesh_render::{Scene, Style, View};
use std::time::Instant;
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke, Transform};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut r = move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    println!("| points | edges | crustmesh-render full frame (ms) | tiny-skia stroke_path, hairline (ms) | ratio | drag frame (ms) |");
    println!("| ---: | ---: | ---: | ---: | ---: | ---: |");
    for n in [2000usize, 7000, 50000] {
        let mut coords: Vec<f64> = (0..n).flat_map(|_| [r() * 1280.0, r() * 800.0]).collect();
        let t = crustmesh::triangulate(&coords).unwrap();
        let mut scene = Scene::new(1280, 800).unwrap();
        scene.set_view(View::default());
        let edges = scene.layer("edges");
        scene.triangulation_edges(edges, &coords, &t.triangles, &t.halfedges, Style::EDGES).unwrap();
        let runs = 11;
        let ours = median(
            (0..runs)
                .map(|_| {
                    let t0 = Instant::now();
                    scene.render_full();
                    t0.elapsed().as_secs_f64() * 1e3
                })
                .collect(),
        );
        // tiny-skia's stroker on the same edges, one path (width 1: its hairline path).
        let mut pixmap = Pixmap::new(1280, 800).unwrap();
        let mut paint = Paint::default();
        paint.set_color_rgba8(0, 114, 178, 255);
        paint.anti_alias = true;
        let theirs = median(
            (0..runs)
                .map(|_| {
                    let t0 = Instant::now();
                    pixmap.fill(tiny_skia::Color::WHITE);
                    let mut pb = PathBuilder::new();
                    for e in 0..t.triangles.len() {
                        if (t.halfedges[e] as i64) < e as i64 {
                            let (a, b) = (t.triangles[e] as usize, t.triangles[next_halfedge(e)] as usize);
                            pb.move_to(coords[2 * a] as f32, coords[2 * a + 1] as f32);
                            pb.line_to(coords[2 * b] as f32, coords[2 * b + 1] as f32);
                        }
                    }
                    pixmap.stroke_path(
                        &pb.finish().unwrap(),
                        &paint,
                        &Stroke { width: 1.0, ..Default::default() },
                        Transform::identity(),
                        None,
                    );
                    t0.elapsed().as_secs_f64() * 1e3
                })
                .collect(),
        );
        // Drag one point: refill the layer (as the page does) and draw the changed rectangle.
        let drag = median(
            (0..runs)
                .map(|k| {
                    coords[0] += if k % 2 == 0 { 3.0 } else { -2.0 };
                    let t = crustmesh::triangulate(&coords).unwrap();
                    let t0 = Instant::now();
                    scene.clear(edges).unwrap();
                    scene.triangulation_edges(edges, &coords, &t.triangles, &t.halfedges, Style::EDGES).unwrap();
                    scene.render();
                    t0.elapsed().as_secs_f64() * 1e3
                })
                .collect(),
        );
        println!("| {n} | {} | {ours:.1} | {theirs:.1} | {:.2} | {drag:.2} |", scene.len(edges), ours / theirs);
    }
}
