//! crustmesh-render: golden images per primitive kind, the incremental frames against full redraws,
//! the scanline rasterizers against tiny-skia's own, and bad input.
//!
//! Golden images live in tests/golden; `UPDATE_GOLDEN=1 cargo test -p crustmesh-render` rewrites
//! them (look at the pictures before committing).

use crustmesh_render::{palette, raster, Clip, Item, Rgba, Scene, Shape, State, Style, View};
use std::path::PathBuf;
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Largest allowed difference of one channel of one pixel against its golden image.
const GOLDEN_TOLERANCE: u8 = 3;

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn assert_golden(name: &str, scene: &Scene) {
    let path = golden_dir().join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, scene.png().unwrap()).unwrap();
        return;
    }
    let golden = Pixmap::load_png(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_GOLDEN=1 to create it)", path.display()));
    let got = scene.pixmap();
    assert_eq!((golden.width(), golden.height()), (got.width(), got.height()), "{name}: size");
    let worst = golden.data().iter().zip(got.data()).map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0);
    assert!(worst <= GOLDEN_TOLERANCE, "{name}: a channel differs by {worst} from {}", path.display());
}

fn ring_of(n: usize, cx: f64, cy: f64, r: f64) -> Vec<f64> {
    (0..n)
        .flat_map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// A reproducible stream of numbers in [0, 1) (xorshift64*).
fn xorshift(mut state: u64) -> impl FnMut() -> f64 {
    move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The first pixel where two scenes' pictures differ, with both values, or None.
fn first_difference(a: &Scene, b: &Scene) -> Option<String> {
    let (p, q) = (a.pixmap().data(), b.pixmap().data());
    let k = (0..p.len()).find(|&k| p[k] != q[k])? / 4;
    let w = a.width() as usize;
    Some(format!("pixel ({}, {}): {:?} vs {:?}", k % w, k / w, &p[4 * k..4 * k + 4], &q[4 * k..4 * k + 4]))
}

fn scene(w: u32, h: u32) -> Scene {
    let mut s = Scene::new(w, h).unwrap();
    s.set_view(View::default());
    s
}

#[test]
fn golden_points_and_states() {
    let mut s = scene(160, 60);
    let l = s.layer("points");
    let states = [State::Normal, State::Highlight, State::Muted, State::Selected];
    for (k, state) in states.iter().enumerate() {
        let x = 20.0 + 40.0 * k as f64;
        s.points(l, &[x, 20.0, x + 7.3, 42.6], Style::POINTS.with_state(*state)).unwrap();
    }
    s.render();
    assert_golden("points", &s);
}

#[test]
fn golden_segments_widths_and_angles() {
    let mut s = scene(200, 120);
    let l = s.layer("lines");
    for (k, width) in [0.5f32, 1.0, 1.5, 3.0].iter().enumerate() {
        let cx = 25.0 + 50.0 * k as f64;
        let spokes = ring_of(12, cx, 60.0, 22.0);
        let mut coords = vec![cx, 60.0];
        coords.extend_from_slice(&spokes);
        let ids: Vec<u32> = (1..=12).flat_map(|i| [0, i]).collect();
        s.segments(l, &coords, &ids, Style { width: *width, ..Style::EDGES }).unwrap();
    }
    s.render();
    assert_golden("segments", &s);
}

#[test]
fn golden_circles_polygons_triangles_arrows() {
    let mut s = scene(240, 120);
    let fills = s.layer("fills");
    let cells = ring_of(6, 50.0, 60.0, 40.0);
    s.polygons(fills, &cells, &[0, 6], Some(Style::new(palette::VORONOI.fade(0.25))), Some(Style::VORONOI)).unwrap();
    let tri_coords = [110.0, 100.0, 150.0, 20.0, 190.0, 100.0, 230.0, 20.0];
    s.triangles(fills, &tri_coords, &[0, 1, 2, 1, 3, 2], &[0x0072b2ff, 0xe69f00ff]).unwrap();
    let lines = s.layer("lines");
    s.circles(lines, &[50.0, 60.0, 30.0, 50.0, 60.0, 12.5], Style::CIRCLES).unwrap();
    s.arrows(
        lines,
        &[120.0, 110.0, 220.0, 110.0, 170.0, 60.0, 170.0, 25.0],
        Style { width: 1.5, ..Style::new(palette::INK) },
    )
    .unwrap();
    s.polyline(
        lines,
        &[10.0, 10.0, 30.0, 5.0, 45.0, 14.0],
        false,
        Style { width: 2.0, ..Style::new(palette::HIGHLIGHT) },
    )
    .unwrap();
    s.render();
    assert_golden("shapes", &s);
}

#[test]
fn golden_triangulation_with_zoom_and_hidpi() {
    let coords = ring_of(9, 0.0, 0.0, 1.0).into_iter().chain([0.1, -0.2, -0.3, 0.35]).collect::<Vec<_>>();
    let t = crustmesh::triangulate(&coords).unwrap();
    let mut s = scene(200, 200);
    s.set_view(View::fit([-1.0, -1.0, 1.0, 1.0], 100.0, 100.0, 8.0, true, 2.0));
    let e = s.layer("edges");
    s.triangulation_edges(e, &coords, &t.triangles, &t.halfedges, Style::EDGES).unwrap();
    let p = s.layer("points");
    s.points(p, &coords, Style::POINTS).unwrap();
    s.render();
    assert_golden("triangulation-hidpi", &s);
}

/// Whatever sequence of changes, a frame drawn incrementally is the frame drawn from scratch.
#[test]
fn incremental_frames_equal_full_redraws() {
    let mut rand = xorshift(0x1234_5678_9abc_def0);
    let mut coords: Vec<f64> = (0..120).map(|_| rand() * 300.0).collect();
    let mut live = scene(300, 300);
    let mut dirty_area = 0i64;
    let mut shown_circles: Vec<f64> = Vec::new();
    for step in 0..40 {
        // Move a point, sometimes hide the circles, sometimes add a point.
        let i = (rand() * (coords.len() / 2) as f64) as usize;
        coords[2 * i] += (rand() - 0.5) * 20.0;
        coords[2 * i + 1] += (rand() - 0.5) * 20.0;
        if step % 7 == 3 {
            coords.extend_from_slice(&[rand() * 300.0, rand() * 300.0]);
        }
        let t = crustmesh::triangulate(&coords).unwrap();
        let circles: Vec<f64> = t
            .triangles
            .chunks_exact(3)
            .take(5)
            .flat_map(|tri| {
                let p = |v: u32| [coords[2 * v as usize], coords[2 * v as usize + 1]];
                let c = crustmesh::geometry::circumcircle(p(tri[0]), p(tri[1]), p(tri[2]));
                [c.center[0], c.center[1], c.radius]
            })
            .collect();
        // The circles layer is refilled every third step only: a layer left alone keeps its list.
        if step % 3 == 0 {
            shown_circles = circles;
        }
        let fill = |s: &mut Scene, show_circles: bool, refill_circles: bool| {
            let (c, e, p) = (s.layer("circles"), s.layer("edges"), s.layer("points"));
            if refill_circles {
                s.clear(c).unwrap();
                s.circles(c, &shown_circles, Style::CIRCLES).unwrap();
            }
            for l in [e, p] {
                s.clear(l).unwrap();
            }
            if step % 5 == 2 || step % 5 == 3 {
                s.set_visible(c, show_circles).unwrap();
            }
            s.triangulation_edges(e, &coords, &t.triangles, &t.halfedges, Style::EDGES).unwrap();
            s.points(p, &coords, Style::POINTS).unwrap();
        };
        let show = step % 5 != 2;
        fill(&mut live, show, step % 3 == 0);
        let d = live.render();

        dirty_area += ((d.x1 - d.x0) * (d.y1 - d.y0)) as i64;
        let mut fresh = scene(300, 300);
        fill(&mut fresh, show, true);
        let c = fresh.layer("circles");
        fresh.set_visible(c, show).unwrap();
        fresh.render();
        if let Some(at) = first_difference(&live, &fresh) {
            panic!("step {step}: the incremental frame differs from a full redraw at {at}; dirty {d:?}");
        }
    }
    assert!(dirty_area < 40 * 300 * 300 / 2, "frames redraw less than the whole canvas on average ({dirty_area})");
    assert!(live.render().is_empty(), "an unchanged scene redraws nothing");
}

/// Two changes at opposite corners redraw two small regions, not the rectangle between them, and
/// the frame is still the frame drawn from scratch (the fills, which do not move, drawn through the
/// regions' mask).
#[test]
fn far_apart_changes_redraw_separate_regions() {
    let fill = |s: &mut Scene, dx: f64| {
        let (f, e, p) = (s.layer("fills"), s.layer("edges"), s.layer("points"));
        for l in [f, e, p] {
            s.clear(l).unwrap();
        }
        let pts = [
            20.0 + dx,
            20.0,
            60.0,
            30.0,
            280.0 - dx,
            270.0,
            240.0,
            260.0,
            150.0,
            150.0,
            40.0,
            60.0,
            262.0,
            290.0,
            30.0,
            52.0,
            250.0,
            282.0,
        ];
        s.triangles(f, &pts, &[1, 5, 7, 3, 6, 8], &[0x56b4_e980]).unwrap();
        s.segments(e, &pts, &[0, 1, 2, 3], Style::EDGES).unwrap();
        s.arrows(e, &[pts[0], pts[1], pts[10], pts[11], pts[4], pts[5], pts[6], pts[7]], Style::EDGES).unwrap();
        s.points(p, &pts, Style::POINTS).unwrap();
    };
    let mut live = scene(300, 300);
    fill(&mut live, 0.0);
    live.render();
    fill(&mut live, 6.0);
    let union = live.render();
    let regions = live.regions().to_vec();
    assert!(regions.len() >= 2, "{regions:?}");
    for (i, a) in regions.iter().enumerate() {
        assert!(!a.is_empty());
        assert!(
            a.intersect(&Clip { x0: 100, y0: 100, x1: 200, y1: 200 }).is_empty(),
            "the untouched middle is redrawn: {a:?}"
        );
        for b in &regions[i + 1..] {
            assert!(a.intersect(b).is_empty(), "regions overlap: {a:?} {b:?}");
        }
    }
    let area: i32 = regions.iter().map(|r| (r.x1 - r.x0) * (r.y1 - r.y0)).sum();
    assert!(area < 300 * 300 / 6, "{area} pixels redrawn");
    assert_eq!(union, regions.iter().fold(Clip::EMPTY, |d, r| d.union(r)));
    let mut fresh = scene(300, 300);
    fill(&mut fresh, 6.0);
    fresh.render();
    if let Some(at) = first_difference(&live, &fresh) {
        panic!("the frame differs from a full redraw at {at}; regions {regions:?}");
    }
}

/// The scanline rasterizer stays close to tiny-skia's analytic anti-aliasing: within 2% of its
/// total ink and 8% per pixel for strokes of 2 px and more. At 1 px tiny-skia draws hairlines,
/// which under-ink diagonal lines (about 10% here); ours keep the line's true area, exactly half
/// of the 2 px lines' ink.
#[test]
fn segments_match_tiny_skia_closely() {
    let mut ink_per_width = Vec::new();
    let lines: Vec<[f32; 4]> = (0..24)
        .map(|k| {
            let a = k as f32 * 0.27;
            let (cx, cy) = (40.0 + (k % 6) as f32 * 60.0, 40.0 + (k / 6) as f32 * 60.0);
            [cx - 22.0 * a.cos(), cy - 22.0 * a.sin(), cx + 22.0 * a.cos(), cy + 22.0 * a.sin()]
        })
        .collect();
    for width in [1.0f32, 2.0, 3.5] {
        let mut ours = Pixmap::new(380, 260).unwrap();
        let mut theirs = Pixmap::new(380, 260).unwrap();
        ours.fill(tiny_skia::Color::WHITE);
        theirs.fill(tiny_skia::Color::WHITE);
        let clip = Clip::full(&ours);
        let mut pb = PathBuilder::new();
        for l in &lines {
            raster::segment(&mut ours, clip, [l[0], l[1]], [l[2], l[3]], width, Rgba::new(0, 0, 0, 255));
            pb.move_to(l[0], l[1]);
            pb.line_to(l[2], l[3]);
        }
        let mut paint = Paint::default();
        paint.set_color_rgba8(0, 0, 0, 255);
        paint.anti_alias = true;
        theirs.stroke_path(
            &pb.finish().unwrap(),
            &paint,
            &Stroke { width, ..Default::default() },
            Transform::identity(),
            None,
        );
        // Compare ink (darkness) summed over the picture and per pixel.
        let ink = |p: &Pixmap| p.data().chunks(4).map(|c| 255.0 - c[0] as f64).collect::<Vec<_>>();
        let (a, b) = (ink(&ours), ink(&theirs));
        let (sa, sb): (f64, f64) = (a.iter().sum(), b.iter().sum());
        let mean_diff = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).sum::<f64>() / sb;
        if width >= 2.0 {
            assert!((sa - sb).abs() / sb < 0.02, "width {width}: total ink {sa} vs tiny-skia's {sb}");
            assert!(mean_diff < 0.08, "width {width}: per-pixel difference {mean_diff} of the ink");
        } else {
            assert!(mean_diff < 0.15, "width {width}: per-pixel difference {mean_diff} from tiny-skia's hairlines");
        }
        ink_per_width.push(sa / width as f64);
    }
    for k in 1..ink_per_width.len() {
        let ratio = ink_per_width[k] / ink_per_width[0];
        assert!((ratio - 1.0).abs() < 0.02, "ink grows in proportion to the width: {ink_per_width:?}");
    }
}

#[test]
fn straight_rgba_and_png() {
    let mut s = scene(20, 10);
    s.set_background(Rgba::new(0, 0, 0, 0));
    let l = s.layer("p");
    s.points(l, &[10.0, 5.0], Style { radius: 3.0, ..Style::new(Rgba::new(200, 100, 50, 128)) }).unwrap();
    s.render();
    let rgba = s.straight_rgba(Clip { x0: 0, y0: 0, x1: 20, y1: 10 });
    assert_eq!(rgba.len(), 20 * 10 * 4);
    let centre = &rgba[4 * (5 * 20 + 10)..][..4];
    assert_eq!(centre[3], 128, "half-transparent ink on a transparent background");
    assert!(
        centre[0].abs_diff(200) <= 2 && centre[1].abs_diff(100) <= 2 && centre[2].abs_diff(50) <= 2,
        "demultiplied: {centre:?}"
    );
    let png = s.png().unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let back = Pixmap::decode_png(&png).unwrap();
    assert_eq!(back.data(), s.pixmap().data());
}

#[test]
fn bad_input_is_an_error() {
    assert!(Scene::new(0, 10).is_err());
    assert!(Scene::new(10, 100_000).is_err());
    let mut s = scene(10, 10);
    let l = s.layer("x");
    assert!(s.points(l, &[1.0, 2.0, 3.0], Style::POINTS).is_err());
    assert!(s
        .segments(l, &[0.0, 0.0, 1.0, 1.0], &[0, 2], Style::EDGES)
        .unwrap_err()
        .to_string()
        .contains("ids[1] = 2 is not a point id"));
    assert!(s.triangulation_edges(l, &[0.0, 0.0], &[0, 0, 0], &[-1], Style::EDGES).is_err());
    assert!(s.triangles(l, &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &[0, 1, 2], &[1, 2]).is_err());
    assert!(s.polygons(l, &[0.0, 0.0, 1.0, 0.0], &[0, 5], None, Some(Style::EDGES)).is_err());
    assert!(s.clear(7).is_err());
    // Non-finite coordinates draw nothing and do not panic.
    s.points(l, &[f64::NAN, 1.0, f64::INFINITY, 2.0], Style::POINTS).unwrap();
    s.segments(l, &[f64::NAN, 0.0, 1e300, -1e300], &[0, 1], Style::EDGES).unwrap();
    s.circles(l, &[5.0, 5.0, f64::INFINITY, 5.0, 5.0, -3.0], Style::CIRCLES).unwrap();
    s.render();
}

/// The fuzzer's first finding in the renderer (fuzz/seeds/render/polygon-with-a-nan-corner): a
/// filled triangle with a NaN corner reached tiny-skia's edge list, which panicked. Shapes with a
/// corner that is not a number, or beyond f32 on the device, now draw nothing, as segments and
/// discs already did.
#[test]
fn shapes_with_non_finite_corners_draw_nothing() {
    let mut s = scene(96, 64);
    let l = s.layer("t");
    s.push(
        l,
        Item {
            shape: Shape::Polygon(
                vec![
                    [f64::NAN, 60.436509803921574],
                    [60.436509803921574, 60.436509803921574],
                    [60.57, 15.103019607843137],
                ]
                .into(),
            ),
            style: Style::new(Rgba::new(2, 0, 0, 0)),
        },
    )
    .unwrap();
    s.push(
        l,
        Item {
            shape: Shape::Polygon(vec![[1e300, 2.0], [3.0, 4.0], [50.0, 60.0]].into()),
            style: Style::new(Rgba::new(0, 0, 0, 255)),
        },
    )
    .unwrap();
    s.push(l, Item { shape: Shape::Arrow([1.0, 1.0], [f64::INFINITY, 4.0]), style: Style::EDGES }).unwrap();
    assert!(!s.render().is_empty());
    let white = s.pixmap().data().iter().all(|&v| v == 255);
    assert!(white, "nothing drawn");
}

/// A mesh filled triangle by triangle (four translucent colours, as a lesson replays a mesher):
/// every incremental frame is the frame drawn from scratch. tiny-skia's coverage of a pixel
/// depends slightly on the whole path of its colour, so a triangle added on one side changed
/// pixels of that colour on the other side; a layer whose fills change now has all of them redrawn.
#[test]
fn fills_added_one_by_one_equal_full_redraws() {
    let mut r = xorshift(0x9E37_79B9_7F4A_7C15);
    let coords: Vec<f64> = (0..150).flat_map(|_| [20.0 + r() * 260.0, 20.0 + r() * 160.0]).collect();
    let t = crustmesh::triangulate(&coords).unwrap();
    let n = t.triangles.len() / 3;
    let colors: Vec<u32> = (0..n).map(|k| [0xd55e_0080u32, 0x009e_7380, 0x56b4_e9ff, 0xf0e4_42c0][k % 4]).collect();
    let draw = |s: &mut Scene, step: usize| {
        let (f, e) = (s.layer("fill"), s.layer("edges"));
        s.clear(f).unwrap();
        s.clear(e).unwrap();
        s.triangles(f, &coords, &t.triangles[..3 * step], &colors[..step]).unwrap();
        let ids: Vec<u32> =
            t.triangles[..3 * step].chunks_exact(3).flat_map(|tr| [tr[0], tr[1], tr[1], tr[2], tr[2], tr[0]]).collect();
        s.segments(e, &coords, &ids, Style { color: Rgba::new(0, 0, 0, 140), width: 0.75, radius: 1.0 }).unwrap();
    };
    let mut live = scene(300, 200);
    for step in std::iter::once(n).chain(1..=n).step_by(3) {
        draw(&mut live, step);
        live.render();
        let mut fresh = scene(300, 200);
        draw(&mut fresh, step);
        fresh.render();
        assert!(
            live.pixmap().data() == fresh.pixmap().data(),
            "step {step}: the incremental frame differs from a full redraw"
        );
    }
}

/// The render fuzz target's decoding of its bytes (fuzz/fuzz_targets/render.rs), to replay a
/// finding's input on stable: reads past the end give zeros.
struct FuzzBytes<'a>(&'a [u8], usize);

impl FuzzBytes<'_> {
    fn u8(&mut self) -> u8 {
        let v = self.0.get(self.1).copied().unwrap_or(0);
        self.1 += 1;
        v
    }
    fn left(&self) -> usize {
        self.0.len().saturating_sub(self.1)
    }
    fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    fn unit(&mut self) -> f64 {
        self.u8() as f64 / 255.0
    }
    fn coordinate(&mut self) -> f64 {
        match self.u8() % 16 {
            0 => f64::NAN,
            1 => 1e300 * if self.bool() { 1.0 } else { -1.0 },
            2 => (self.u8() as f64 - 128.0) * 40.0,
            _ => (self.u8() as f64) * 0.4 - 5.0 + self.unit() * 0.37,
        }
    }
    fn point(&mut self) -> [f64; 2] {
        [self.coordinate(), self.coordinate()]
    }
    fn item(&mut self) -> Item {
        let shape = match self.u8() % 6 {
            0 | 1 => Shape::segment(self.point(), self.point()),
            2 => Shape::Disc(self.point()),
            3 => Shape::Circle(self.point(), self.unit() * 30.0),
            4 => Shape::Polygon(vec![self.point(), self.point(), self.point()].into_boxed_slice()),
            _ => Shape::Arrow(self.point(), self.point()),
        };
        let widths: [f32; 6] = [1.0, 1.0, 0.5, 1.5, 2.5, 4.0];
        let color = Rgba::new(self.u8(), self.u8(), self.u8(), if self.bool() { 255 } else { self.u8() });
        let style =
            Style { color, width: widths[self.u8() as usize % widths.len()], radius: 1.0 + self.unit() as f32 * 4.0 };
        Item { shape, style }
    }
}

/// Replays a render fuzz input (the target's edits on a 96 x 64 scene of three layers) and checks
/// after every edit that the incremental frame is byte for byte a full redraw of the same content.
fn replay_render_fuzz_input(data: &[u8]) -> usize {
    const W: u32 = 96;
    const H: u32 = 64;
    let mut b = FuzzBytes(data, 0);
    let mut live = scene(W, H);
    let layers: Vec<usize> = ["a", "b", "c"].iter().map(|n| live.layer(n)).collect();
    let mut content: Vec<Vec<Item>> = vec![Vec::new(); 3];
    let mut visible = [true; 3];
    let mut view = View::default();
    let mut frames = 0;
    for _ in 0..12 {
        if b.left() == 0 {
            break;
        }
        let l = b.u8() as usize % 3;
        match b.u8() % 6 {
            0 | 1 => {
                content[l] = (0..1 + b.u8() % 12).map(|_| b.item()).collect();
                live.clear(layers[l]).unwrap();
                for it in &content[l] {
                    live.push(layers[l], it.clone()).unwrap();
                }
            }
            2 => {
                if !content[l].is_empty() {
                    let k = b.u8() as usize % content[l].len();
                    content[l][k] = b.item();
                }
                live.clear(layers[l]).unwrap();
                for it in &content[l] {
                    live.push(layers[l], it.clone()).unwrap();
                }
            }
            3 => {
                let it = b.item();
                content[l].push(it.clone());
                live.push(layers[l], it).unwrap();
            }
            4 => {
                visible[l] = !visible[l];
                live.set_visible(layers[l], visible[l]).unwrap();
            }
            _ => {
                view = View {
                    scale: 0.5 + b.unit() * 2.0,
                    tx: b.coordinate().clamp(-50.0, 50.0),
                    ty: b.unit() * 10.0,
                    y_up: b.bool(),
                    dpr: 1.0,
                };
                if !view.tx.is_finite() {
                    view.tx = 0.0;
                }
                live.set_view(view);
            }
        }
        live.render();
        let mut fresh = Scene::new(W, H).unwrap();
        fresh.set_view(view);
        for (k, items) in content.iter().enumerate() {
            let id = fresh.layer(["a", "b", "c"][k]);
            for it in items {
                fresh.push(id, it.clone()).unwrap();
            }
            fresh.set_visible(id, visible[k]).unwrap();
        }
        fresh.render();
        frames += 1;
        if let Some(d) = first_difference(&live, &fresh) {
            panic!("frame {frames}: the incremental frame differs from a full redraw at {d}; {content:?}");
        }
    }
    frames
}

/// ROBUSTNESS.md F18 (the render fuzz target; its seed
/// `fuzz/seeds/render/fill-of-a-colour-partly-in-a-region`): translucent fills of one colour, a
/// layer hidden, and a redrawn region whose fill path held only the polygons of that colour touching
/// the region, where the full frame's path held all of them; tiny-skia's coverage of a pixel depends
/// slightly on the rest of the path, so one pixel came out a level lighter (226 against 227). A
/// colour with a polygon in a region now has all its polygons in the region's path; with only the
/// region's visible polygons in it, this test fails at that pixel.
#[test]
fn a_regions_fill_path_holds_every_polygon_of_its_colour() {
    let seed = include_bytes!("../../../fuzz/seeds/render/fill-of-a-colour-partly-in-a-region");
    let frames = replay_render_fuzz_input(seed);
    assert!(frames >= 2, "the input's edits were replayed ({frames} frames)");
}
