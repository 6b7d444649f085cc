//! Properties of the 3D view that a wrong camera, rasterizer or depth test would break: exact pixel
//! coverage, lighting, depth order, projections, orbit, clipping, back faces, the exploded view,
//! and degenerate input.

use crustmesh_render::view3d::camera::{NEAR_FRACTION, PITCH_MARGIN, ROTATE_PER_PIXEL};
use crustmesh_render::view3d::{BackFaces, Camera3d, Lighting, Renderer3d, Scene3d, SurfaceStyle, TetStyle};
use crustmesh_render::{palette, Rgba, Style};
use std::f64::consts::PI;

const BG: [u8; 4] = [255, 255, 255, 255];
/// A pure headlight: a face seen head-on shows exactly its colour.
const HEADLIGHT: Lighting = Lighting { ambient: 0.25, direction: [0.0, 0.0, 1.0] };

fn renderer() -> Renderer3d {
    let mut r = Renderer3d::new();
    r.set_lighting(HEADLIGHT);
    r
}

fn px(rgba: &[u8], width: u32, x: u32, y: u32) -> [u8; 4] {
    let i = 4 * (y * width + x) as usize;
    [rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]]
}

fn rgb(c: Rgba) -> [u8; 4] {
    [c.r, c.g, c.b, 255]
}

fn count(rgba: &[u8], f: impl Fn([u8; 4]) -> bool) -> usize {
    rgba.chunks_exact(4).filter(|p| f([p[0], p[1], p[2], p[3]])).count()
}

/// The cube `[-h, h]^3 + centre`, twelve triangles oriented outwards.
fn cube(centre: [f64; 3], h: f64) -> (Vec<f64>, Vec<u32>) {
    let mut v = Vec::new();
    for k in 0..8 {
        for (axis, bit) in [(0, 1), (1, 2), (2, 4)] {
            v.push(centre[axis] + if k & bit != 0 { h } else { -h });
        }
    }
    // Each face as a quad (a cycle of corners), split along a diagonal, then oriented outwards.
    let quads = [[0, 2, 6, 4], [1, 3, 7, 5], [0, 1, 5, 4], [2, 3, 7, 6], [0, 1, 3, 2], [4, 5, 7, 6]];
    let mut t = Vec::new();
    for q in quads {
        for tri in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            t.extend(outward(&v, tri, centre));
        }
    }
    (v, t)
}

/// The triangle, reversed if its right-hand normal points towards `inside`.
fn outward(v: &[f64], t: [u32; 3], inside: [f64; 3]) -> [u32; 3] {
    let p = |i: u32| [v[3 * i as usize], v[3 * i as usize + 1], v[3 * i as usize + 2]];
    let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    let d = (0..3).map(|k| n[k] * (a[k] - inside[k])).sum::<f64>();
    if d >= 0.0 {
        t
    } else {
        [t[0], t[2], t[1]]
    }
}

/// A UV sphere of radius 1 (2 lon (lat - 1) triangles, outwards).
fn sphere(lon: usize, lat: usize) -> (Vec<f64>, Vec<u32>) {
    let mut v = vec![0.0, 0.0, 1.0];
    for i in 1..lat {
        let theta = PI * i as f64 / lat as f64;
        for j in 0..lon {
            let phi = 2.0 * PI * j as f64 / lon as f64;
            v.extend_from_slice(&[theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()]);
        }
    }
    v.extend_from_slice(&[0.0, 0.0, -1.0]);
    let ring = |i: usize, j: usize| (1 + (i - 1) * lon + j % lon) as u32;
    let south = (1 + (lat - 1) * lon) as u32;
    let mut t = Vec::new();
    for j in 0..lon {
        t.extend(outward(&v, [0, ring(1, j), ring(1, j + 1)], [0.0; 3]));
        t.extend(outward(&v, [south, ring(lat - 1, j + 1), ring(lat - 1, j)], [0.0; 3]));
    }
    for i in 1..lat - 1 {
        for j in 0..lon {
            let (a, b, c, d) = (ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1));
            t.extend(outward(&v, [a, c, d], [0.0; 3]));
            t.extend(outward(&v, [a, d, b], [0.0; 3]));
        }
    }
    (v, t)
}

/// Looking along -x (the eye on the +x side), z up, orthographic, `size` world units across.
fn ortho_x(size: f64) -> Camera3d {
    Camera3d { target: [0.0; 3], yaw: 0.0, pitch: 0.0, distance: 10.0, fov: 0.0, ortho_size: size }
}

#[test]
fn cube_front_face_covers_exactly_its_square() {
    // Orthographic, 100 px per unit: the face x = 0.5 spans pixels 50..150 both ways; the four
    // side faces are edge-on and cover nothing.
    let (v, t) = cube([0.0; 3], 0.5);
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let mut r = renderer();
    let img = r.render(&scene, &ortho_x(2.0), 200, 200).unwrap().to_vec();
    let face = rgb(SurfaceStyle::DEFAULT.color);
    assert_eq!(count(&img, |p| p != BG), 100 * 100);
    for y in 0..200 {
        for x in 0..200 {
            let inside = (50..150).contains(&x) && (50..150).contains(&y);
            assert_eq!(px(&img, 200, x, y), if inside { face } else { BG }, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn faces_facing_the_light_are_brighter() {
    let (v, t) = cube([0.0; 3], 0.5);
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let mut r = renderer();
    let yaw = 0.6;
    let camera = Camera3d { yaw, ..ortho_x(2.0) };
    let img = r.render(&scene, &camera, 200, 200).unwrap().to_vec();
    // Screen right is (-sin yaw, cos yaw, 0): the +x face's centre is at x = 100 - 50 sin(yaw),
    // the +y face's at 100 + 50 cos(yaw).
    let plus_x = px(&img, 200, (100.0 - 50.0 * yaw.sin()) as u32, 100);
    let plus_y = px(&img, 200, (100.0 + 50.0 * yaw.cos()) as u32, 100);
    let base = SurfaceStyle::DEFAULT.color;
    let expect = |cos: f64| ((base.b as f64) * (0.25 + 0.75 * cos) + 0.5) as u8;
    assert_eq!(plus_x[2], expect(yaw.cos()));
    assert_eq!(plus_y[2], expect((0.5 * PI - yaw).cos()));
    assert!(plus_x[2] > plus_y[2] && plus_x[0] > plus_y[0]);
    // Head-on, the face shows its full colour; turning it away darkens it.
    let head_on = r.render(&scene, &ortho_x(2.0), 200, 200).unwrap();
    assert_eq!(px(head_on, 200, 100, 100), rgb(base));
    assert!(plus_x[2] < base.b);
}

#[test]
fn near_triangle_hides_far_one_in_any_order() {
    // Two overlapping squares facing the eye (+x), the near one red at x = 1, the far one green.
    let square = |x: f64, s: f64| vec![x, -s, -s, x, s, -s, x, s, s, x, -s, s];
    let red = 0xD0_20_20_FFu32;
    let green = 0x20_D0_20_FFu32;
    for camera in [ortho_x(4.0), Camera3d { fov: 0.8, ..ortho_x(4.0) }] {
        let mut images = Vec::new();
        for near_first in [true, false] {
            let (mut v, mut cols) = (square(1.0, 0.6), vec![red, red]);
            let far = square(-1.0, 1.0);
            if near_first {
                v.extend(far);
                cols.extend([green, green]);
            } else {
                v = [far, v].concat();
                cols = vec![green, green, red, red];
            }
            let t = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7];
            let mut scene = Scene3d::new();
            scene.surface(&v, &t, &cols, SurfaceStyle { back: BackFaces::LikeFront, ..SurfaceStyle::DEFAULT }).unwrap();
            let mut r = renderer();
            images.push(r.render(&scene, &camera, 160, 160).unwrap().to_vec());
        }
        assert!(images[0] == images[1], "draw order changed the picture");
        let centre = px(&images[0], 160, 80, 80);
        assert!(centre[0] > 150 && centre[1] < 60, "the near square is in front: {centre:?}");
        assert!(count(&images[0], |p| p[1] > 150 && p[0] < 60) > 0, "the far square shows around it");
    }
}

#[test]
fn far_objects_shrink_in_perspective_only() {
    // Two equal squares facing the eye, side by side, one 6 units further away.
    let square = |x: f64, y: f64| vec![x, y - 0.5, -0.5, x, y + 0.5, -0.5, x, y + 0.5, 0.5, x, y - 0.5, 0.5];
    let v = [square(1.0, -1.0), square(-5.0, 1.0)].concat();
    let t = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7];
    let cols = [0xFF0000FF, 0xFF0000FF, 0x0000FFFF, 0x0000FFFF];
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &cols, SurfaceStyle { back: BackFaces::LikeFront, ..SurfaceStyle::DEFAULT }).unwrap();
    let mut r = renderer();
    let reds = |img: &[u8]| count(img, |p| p[0] > 200 && p[2] < 50);
    let blues = |img: &[u8]| count(img, |p| p[2] > 200 && p[0] < 50);
    let img = r.render(&scene, &ortho_x(4.0), 200, 200).unwrap();
    assert_eq!((reds(img), blues(img)), (2500, 2500));
    let img = r.render(&scene, &Camera3d { fov: 0.9, ..ortho_x(4.0) }, 200, 200).unwrap();
    let (near, far) = (reds(img) as f64, blues(img) as f64);
    // Areas go as 1 / depth^2: depths 9 and 15.
    let expected = (9.0f64 / 15.0).powi(2);
    assert!((far / near - expected).abs() < 0.05, "{far} / {near} vs {expected}");
}

#[test]
fn a_full_orbit_gives_the_same_picture() {
    // A sphere and, off the axis of rotation, a cube (so that a quarter turn changes the picture).
    let (v, t) = sphere(40, 20);
    let (cv, ct) = cube([1.5, 0.0, 0.0], 0.4);
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &[], SurfaceStyle { wireframe: Some(Style::EDGES), ..SurfaceStyle::DEFAULT }).unwrap();
    scene.surface(&cv, &ct, &[], SurfaceStyle::DEFAULT).unwrap();
    let mut camera = Camera3d::fit([-1.0; 3], [2.0; 3]);
    let mut r = Renderer3d::new();
    let before = r.render(&scene, &camera, 240, 160).unwrap().to_vec();
    let step = 2.0 * PI / ROTATE_PER_PIXEL / 90.0;
    for _ in 0..90 {
        camera.orbit(step, 0.0);
    }
    let after = r.render(&scene, &camera, 240, 160).unwrap();
    let differ = before.chunks_exact(4).zip(after.chunks_exact(4)).filter(|(a, b)| a != b).count();
    assert!(differ <= 24, "{differ} pixels changed after a full turn");
    // And the orbit did rotate in between.
    camera.orbit(0.25 * step * 90.0, 0.0);
    let quarter = r.render(&scene, &camera, 240, 160).unwrap();
    assert!(before.chunks_exact(4).zip(quarter.chunks_exact(4)).filter(|(a, b)| a != b).count() > 500);
}

#[test]
fn orbit_follows_the_mouse_and_clamps_the_pitch() {
    let mut camera = Camera3d::fit([-1.0; 3], [1.0; 3]);
    // The point of the unit sphere nearest the eye.
    let front = {
        let e = camera.eye();
        let l = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        [e[0] / l, e[1] / l, e[2] / l]
    };
    let before = camera.project(front, 400, 300).unwrap();
    camera.orbit(10.0, 0.0);
    let right = camera.project(front, 400, 300).unwrap();
    assert!(right[0] > before[0] + 1.0, "dragging right moves the front to the right");
    camera.orbit(-10.0, 10.0);
    let down = camera.project(front, 400, 300).unwrap();
    assert!(down[1] > before[1] + 1.0, "dragging down moves the front down");
    camera.orbit(0.0, 1e9);
    assert_eq!(camera.pitch, 0.5 * PI - PITCH_MARGIN);
    camera.orbit(0.0, -1e9);
    assert_eq!(camera.pitch, -(0.5 * PI - PITCH_MARGIN));
    camera.orbit(f64::NAN, f64::INFINITY);
    assert!(camera.yaw.is_finite() && camera.pitch.is_finite());
    // Straight from below, the picture is still drawn.
    let mut scene = Scene3d::new();
    let (v, t) = cube([0.0; 3], 0.5);
    scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let img = Renderer3d::new().render(&scene, &camera, 100, 100).unwrap().to_vec();
    assert!(count(&img, |p| p != BG) > 100);
}

#[test]
fn zoom_is_multiplicative_and_reversible() {
    let mut camera = Camera3d::fit([-1.0; 3], [1.0; 3]);
    let (d, s) = (camera.distance, camera.ortho_size);
    camera.zoom(100.0);
    assert!(camera.distance > d && camera.ortho_size > s);
    camera.zoom(-100.0);
    assert!((camera.distance - d).abs() < 1e-12 * d && (camera.ortho_size - s).abs() < 1e-12 * s);
    camera.zoom(f64::NAN);
    camera.zoom(1e300);
    assert!(camera.distance.is_finite() && camera.distance > 0.0);
    camera.zoom(-1e300);
    assert!(camera.distance > 0.0);
}

#[test]
fn fit_frames_the_box_for_any_aspect_and_direction() {
    let (min, max) = ([-3.0, 1.0, 10.0], [5.0, 2.0, 11.0]);
    for (w, h) in [(300, 300), (600, 200), (200, 600)] {
        for yaw in [0.0, 1.0, 2.5, 4.0] {
            for pitch in [-1.2, 0.0, 0.7] {
                for fov in [0.0, 0.5, 1.2] {
                    let mut camera = Camera3d::fit(min, max);
                    (camera.yaw, camera.pitch, camera.fov) = (yaw, pitch, fov);
                    camera.frame(min, max);
                    for k in 0..8 {
                        let p = [
                            if k & 1 != 0 { max[0] } else { min[0] },
                            if k & 2 != 0 { max[1] } else { min[1] },
                            if k & 4 != 0 { max[2] } else { min[2] },
                        ];
                        let s = camera.project(p, w, h).unwrap();
                        assert!(s[0] > 0.0 && s[0] < w as f64 && s[1] > 0.0 && s[1] < h as f64, "{p:?} -> {s:?}");
                    }
                }
            }
        }
    }
    // Degenerate boxes give a usable camera.
    for (a, b) in [([0.0; 3], [0.0; 3]), ([1.0; 3], [0.0; 3]), ([f64::NAN; 3], [1.0; 3])] {
        let c = Camera3d::fit(a, b);
        assert!(c.distance > 0.0 && c.distance.is_finite() && c.target.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn points_behind_the_camera_are_not_drawn() {
    let camera = Camera3d { fov: 1.0, ..ortho_x(2.0) }; // eye at (10, 0, 0) looking at the origin
    let mut r = renderer();
    for (p, drawn) in [([20.0, 0.0, 0.0], false), ([10.0, 0.0, 0.0], false), ([0.0, 0.0, 0.0], true)] {
        let mut scene = Scene3d::new();
        scene.points(&p, Style { radius: 20.0, ..Style::POINTS }).unwrap();
        let img = r.render(&scene, &camera, 100, 100).unwrap();
        assert_eq!(count(img, |q| q != BG) > 0, drawn, "{p:?}");
        assert_eq!(camera.project(p, 100, 100).is_some(), drawn);
    }
    // Just behind and just in front of the near plane.
    let near = 10.0 * NEAR_FRACTION;
    assert!(camera.project([10.0 - 0.5 * near, 0.0, 0.0], 100, 100).is_none());
    assert!(camera.project([10.0 - 2.0 * near, 0.0, 0.0], 100, 100).is_some());
    // A segment from behind the eye to the target is clipped, not lost: it shows as a point.
    let mut scene = Scene3d::new();
    scene.segments(&[30.0, 0.0, 0.0, 0.0, 0.0, 0.0], &[0, 1], Style { width: 3.0, ..Style::EDGES }).unwrap();
    let img = r.render(&scene, &camera, 100, 100).unwrap();
    assert!(px(img, 100, 50, 50) != BG);
}

#[test]
fn back_faces_get_the_back_colour() {
    // One triangle in the plane x = 0, normal +x (towards the eye) and its reverse.
    let v = [0.0, -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 0.0, 1.0];
    let style = SurfaceStyle::DEFAULT;
    let mut r = renderer();
    let back = palette::CIRCLE;
    assert_eq!(style.back, BackFaces::Color(back));
    for (t, expect) in [([0, 1, 2], style.color), ([0, 2, 1], back)] {
        for camera in [ortho_x(3.0), Camera3d { fov: 0.6, ..ortho_x(3.0) }] {
            let mut scene = Scene3d::new();
            scene.surface(&v, &t, &[], style).unwrap();
            assert_eq!(px(r.render(&scene, &camera, 100, 100).unwrap(), 100, 50, 50), rgb(expect));
            // Two-sided: the front colour on both sides.
            let mut scene = Scene3d::new();
            scene.surface(&v, &t, &[], SurfaceStyle { back: BackFaces::LikeFront, ..style }).unwrap();
            assert_eq!(px(r.render(&scene, &camera, 100, 100).unwrap(), 100, 50, 50), rgb(style.color));
            // Culled: only the front shows.
            let mut scene = Scene3d::new();
            scene.surface(&v, &t, &[], SurfaceStyle { back: BackFaces::Hidden, ..style }).unwrap();
            let shown = if t == [0, 1, 2] { rgb(style.color) } else { BG };
            assert_eq!(px(r.render(&scene, &camera, 100, 100).unwrap(), 100, 50, 50), shown);
        }
    }
}

#[test]
fn inside_a_closed_surface_only_back_faces_show() {
    let (v, t) = sphere(32, 16);
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let camera = Camera3d { target: [0.0; 3], yaw: 0.3, pitch: 0.2, distance: 0.3, fov: 1.4, ortho_size: 1.0 };
    let img = Renderer3d::new().render(&scene, &camera, 120, 80).unwrap().to_vec();
    // Every pixel is the inside (orange: red > blue), none is the background or the outside.
    assert_eq!(count(&img, |p| p[0] > p[2]), 120 * 80);
}

#[test]
fn culling_does_not_change_a_closed_surface_seen_from_outside() {
    let (v, t) = sphere(48, 24);
    let mut r = Renderer3d::new();
    for fov in [0.0, 0.8] {
        let mut camera = Camera3d { fov, ..Camera3d::fit([-1.0; 3], [1.0; 3]) };
        for _ in 0..5 {
            camera.orbit(37.0, 11.0);
            let mut images = Vec::new();
            for back in [BackFaces::Color(palette::CIRCLE), BackFaces::Hidden] {
                let mut scene = Scene3d::new();
                let style = SurfaceStyle { back, wireframe: Some(Style::EDGES), ..SurfaceStyle::DEFAULT };
                scene.surface(&v, &t, &[], style).unwrap();
                images.push(r.render(&scene, &camera, 160, 120).unwrap().to_vec());
            }
            assert!(images[0] == images[1]);
        }
    }
}

#[test]
fn a_closed_mesh_has_no_cracks() {
    let (v, t) = sphere(64, 32);
    let mut scene = Scene3d::new();
    scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let mut r = Renderer3d::new();
    for (yaw, pitch) in [(0.0, 0.0), (0.37, 0.81), (2.0, -0.3), (4.1, 1.3)] {
        // Orthographic, 100 px per unit: the silhouette is a circle of radius ~100 px.
        let camera = Camera3d { yaw, pitch, ..ortho_x(2.5) };
        let img = r.render(&scene, &camera, 251, 251).unwrap();
        for y in 0..251u32 {
            for x in 0..251u32 {
                let (dx, dy) = (x as f64 + 0.5 - 125.5, y as f64 + 0.5 - 125.5);
                if dx * dx + dy * dy < 97.0 * 97.0 {
                    assert_ne!(px(img, 251, x, y), BG, "crack at ({x}, {y}) for yaw {yaw}, pitch {pitch}");
                }
            }
        }
    }
}

#[test]
fn hidden_edges_are_hidden_and_visible_ones_show() {
    let (back_v, back_t) = cube([-2.0, 0.0, 0.0], 0.5);
    let (front_v, front_t) = cube([0.0; 3], 0.8);
    let wire = SurfaceStyle {
        wireframe: Some(Style { color: palette::INK, width: 1.5, radius: 0.0 }),
        ..SurfaceStyle::DEFAULT
    };
    let mut r = renderer();
    let camera = Camera3d { fov: 0.7, ..ortho_x(3.0) };
    let mut images = Vec::new();
    for style in [SurfaceStyle::DEFAULT, wire] {
        let mut scene = Scene3d::new();
        scene.surface(&back_v, &back_t, &[], style).unwrap();
        scene.surface(&front_v, &front_t, &[], SurfaceStyle::DEFAULT).unwrap();
        images.push(r.render(&scene, &camera, 150, 150).unwrap().to_vec());
    }
    assert!(images[0] == images[1], "the edges of a hidden cube showed through");
    // The front cube's own edges show on it (the depth bias), e.g. its face diagonal through the centre.
    let mut scene = Scene3d::new();
    scene.surface(&front_v, &front_t, &[], wire).unwrap();
    let img = r.render(&scene, &camera, 150, 150).unwrap();
    let dark = count(img, |p| p[0] < 100 && p[1] < 100 && p[2] < 100);
    assert!(dark > 150, "{dark} edge pixels");
}

#[test]
fn exploded_tetrahedra_do_not_overlap() {
    // Two tetrahedra sharing the face in the plane x = 0, seen along that plane (from +y).
    let v = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.3, 0.3, -1.0, 0.3, 0.3];
    let tets = [0, 1, 2, 3, 0, 2, 1, 4];
    let camera =
        Camera3d { target: [0.0, 0.3, 0.3], yaw: 0.5 * PI, pitch: 0.0, distance: 5.0, fov: 0.0, ortho_size: 3.0 };
    let mut r = renderer();
    let mut mask = |explode: f64, which: usize| -> Vec<bool> {
        let mut colors = [0xFF0000FFu32, 0xFF0000FF];
        colors[1 - which] = 0; // hide the other one
        let mut scene = Scene3d::new();
        scene.tetrahedra(&v, &tets, &colors, TetStyle { explode, wireframe: None, ..TetStyle::DEFAULT }).unwrap();
        r.render(&scene, &camera, 300, 300).unwrap().chunks_exact(4).map(|p| p != BG).collect()
    };
    let columns = |m: &[bool]| {
        let xs: Vec<usize> = m.iter().enumerate().filter(|(_, &b)| b).map(|(i, _)| i % 300).collect();
        (*xs.iter().min().unwrap(), *xs.iter().max().unwrap(), xs.len())
    };
    let (a0, b0) = (mask(0.0, 0), mask(0.0, 1));
    let (a, b) = (mask(0.25, 0), mask(0.25, 1));
    let (ca, cb) = (columns(&a), columns(&b));
    assert!(a.iter().zip(&b).all(|(x, y)| !(x & y)), "exploded tetrahedra overlap");
    // Screen right is -x: tetrahedron 0 (x > 0) is on the left, with a gap of background between.
    assert!(ca.1 + 5 < cb.0, "{ca:?} {cb:?}");
    // Shrunk by 0.75: area by 0.5625.
    for (m, m0) in [(&a, &a0), (&b, &b0)] {
        let ratio = columns(m).2 as f64 / columns(m0).2 as f64;
        assert!((ratio - 0.5625).abs() < 0.03, "area ratio {ratio}");
    }
    // Either orientation draws the same (the faces' outside is found from the opposite vertex).
    let style = TetStyle { wireframe: None, ..TetStyle::DEFAULT };
    let mut scene = Scene3d::new();
    scene.tetrahedra(&v, &[0, 1, 2, 3, 0, 1, 2, 4], &[], style).unwrap();
    let mut flipped = Scene3d::new();
    flipped.tetrahedra(&v, &[1, 0, 2, 3, 1, 0, 2, 4], &[], style).unwrap();
    let one = r.render(&scene, &Camera3d::fit([-1.0; 3], [1.0; 3]), 120, 120).unwrap().to_vec();
    let other = r.render(&flipped, &Camera3d::fit([-1.0; 3], [1.0; 3]), 120, 120).unwrap();
    assert!(count(&one, |p| p != BG) > 200);
    // (Up to rounding: a face's normal computed from another corner can move a channel by one.)
    let off = one
        .chunks_exact(4)
        .zip(other.chunks_exact(4))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
        .count();
    assert!(off <= 4, "the orientation of the tetrahedra changed {off} pixels");
    assert_eq!(count(&one, |p| p != BG), count(other, |p| p != BG));
}

#[test]
fn project_agrees_with_the_picture() {
    let mut camera = Camera3d::fit([-1.0; 3], [1.0; 3]);
    let p = [0.3, -0.4, 0.5];
    for fov in [0.0, 0.9] {
        camera.fov = fov;
        let mut scene = Scene3d::new();
        scene.points(&p, Style { radius: 2.0, ..Style::POINTS }).unwrap();
        let s = camera.project(p, 320, 200).unwrap();
        let img = renderer().render(&scene, &camera, 320, 200).unwrap().to_vec();
        assert_eq!(px(&img, 320, s[0] as u32, s[1] as u32), rgb(palette::POINT));
        assert_eq!(count(&img, |q| q != BG), count(&img, |q| q != BG).min(30));
    }
}

#[test]
fn degenerate_input_does_not_panic() {
    let mut r = Renderer3d::new();
    let camera = Camera3d::default();
    // Empty scene: the background.
    let empty = Scene3d::new();
    assert!(empty.bounds().is_none());
    assert!(r.render(&empty, &camera, 64, 48).unwrap().chunks_exact(4).all(|p| p == BG));
    // Zero or huge viewports are errors.
    assert!(r.render(&empty, &camera, 0, 48).is_err());
    assert!(r.render(&empty, &camera, 64, 0).is_err());
    assert!(r.render(&empty, &camera, 100_000, 1).is_err());
    // NaN and infinite coordinates are skipped.
    let n = f64::NAN;
    let mut scene = Scene3d::new();
    scene.points(&[n, 0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 1.0, 1.0], Style::POINTS).unwrap();
    scene.segments(&[n, 0.0, 0.0, 1.0, 1.0, 1.0], &[0, 1], Style::EDGES).unwrap();
    scene.vectors(&[0.0; 3], &[n, 1.0, 0.0], 1.0, Style::EDGES).unwrap();
    let (mut v, t) = cube([0.0; 3], 0.5);
    v[0] = n;
    scene.surface(&v, &t, &[], SurfaceStyle { wireframe: Some(Style::EDGES), ..SurfaceStyle::DEFAULT }).unwrap();
    scene.tetrahedra(&v, &[0, 1, 2, 3, 4, 5, 6, 7], &[], TetStyle::DEFAULT).unwrap();
    // Degenerate elements: a zero-area triangle, a flat tetrahedron.
    scene.surface(&[0.0; 9], &[0, 1, 2], &[], SurfaceStyle::DEFAULT).unwrap();
    scene
        .tetrahedra(
            &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0],
            &[0, 1, 2, 3],
            &[],
            TetStyle::DEFAULT,
        )
        .unwrap();
    let (min, max) = scene.bounds().unwrap();
    assert!(min.iter().chain(&max).all(|v| v.is_finite()));
    for cam in [
        Camera3d::fit(min, max),
        Camera3d { fov: 0.0, ..Camera3d::fit(min, max) },
        Camera3d { distance: n, ..camera },
        Camera3d { target: [f64::INFINITY; 3], ..camera },
        Camera3d { distance: 0.0, ..camera },
        Camera3d { distance: 1e-300, ..camera },
        Camera3d { fov: 3.2, ..camera },
        Camera3d { fov: -1.0, ortho_size: 0.0, ..camera },
        Camera3d { distance: 1e300, ..camera },
    ] {
        let img = r.render(&scene, &cam, 37, 23).unwrap();
        assert_eq!(img.len(), 37 * 23 * 4);
    }
    // Non-finite styles draw nothing rather than looping forever.
    let mut odd = Scene3d::new();
    odd.points(&[0.0; 3], Style { radius: f32::INFINITY, ..Style::POINTS }).unwrap();
    odd.points(&[0.0; 3], Style { radius: f32::NAN, ..Style::POINTS }).unwrap();
    odd.segments(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], &[0, 1], Style { width: f32::INFINITY, ..Style::EDGES }).unwrap();
    odd.segments(&[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], &[0, 1], Style { width: -1.0, ..Style::EDGES }).unwrap();
    r.render(&odd, &camera, 50, 50).unwrap();
    // The lighting and the background may be anything.
    r.set_lighting(Lighting { ambient: n, direction: [0.0; 3] });
    r.set_background(Rgba::new(0, 0, 0, 0));
    r.render(&scene, &Camera3d::fit(min, max), 40, 40).unwrap();
    assert!(r.png().is_ok());
}

#[test]
fn bad_arrays_are_errors_naming_the_argument() {
    let mut scene = Scene3d::new();
    let v = [0.0; 9];
    let msg = |e: crustmesh::Error| e.to_string();
    assert!(msg(scene.points(&[0.0; 4], Style::POINTS).unwrap_err()).starts_with("coords"));
    assert!(msg(scene.segments(&v, &[0, 1, 2], Style::EDGES).unwrap_err()).starts_with("segments"));
    assert!(msg(scene.segments(&v, &[0, 3], Style::EDGES).unwrap_err()).contains("index 1 is vertex 3"));
    assert!(msg(scene.surface(&v, &[0, 1], &[], SurfaceStyle::DEFAULT).unwrap_err()).starts_with("triangles"));
    assert!(msg(scene.surface(&v, &[0, 1, 9], &[], SurfaceStyle::DEFAULT).unwrap_err()).contains("index 2 is vertex 9"));
    assert!(msg(scene.surface(&v, &[0, 1, 2], &[1, 2], SurfaceStyle::DEFAULT).unwrap_err()).starts_with("colors"));
    assert!(msg(scene.tetrahedra(&v, &[0, 1, 2], &[], TetStyle::DEFAULT).unwrap_err()).starts_with("tetrahedra"));
    assert!(msg(scene.tetrahedra(&v, &[0, 1, 2, 5], &[], TetStyle::DEFAULT).unwrap_err()).contains("vertex 5"));
    assert!(msg(scene.vectors(&v, &[0.0; 6], 1.0, Style::EDGES).unwrap_err()).starts_with("directions"));
    assert!(scene.is_empty(), "a rejected item is not added");
    assert!(scene.set_visible(0, false).is_err());
    let id = scene.points(&v, Style::POINTS).unwrap();
    scene.set_visible(id, false).unwrap();
    assert!(scene.bounds().is_none(), "hidden items do not count in the bounds");
}

#[test]
fn hidden_items_and_png_round_trip() {
    let (v, t) = cube([0.0; 3], 0.5);
    let mut scene = Scene3d::new();
    let id = scene.surface(&v, &t, &[], SurfaceStyle::DEFAULT).unwrap();
    let camera = Camera3d::fit([-0.5; 3], [0.5; 3]);
    let mut r = Renderer3d::new();
    let shown = r.render(&scene, &camera, 90, 60).unwrap().to_vec();
    assert!(count(&shown, |p| p != BG) > 500);
    let png = r.png().unwrap();
    let decoded = tiny_skia::Pixmap::decode_png(&png).unwrap();
    assert_eq!((decoded.width(), decoded.height()), (90, 60));
    assert!(decoded.data() == &shown[..]);
    scene.set_visible(id, false).unwrap();
    assert!(r.render(&scene, &camera, 90, 60).unwrap().chunks_exact(4).all(|p| p == BG));
    assert_eq!(crustmesh_render::view3d::png(&scene, &camera, 90, 60).unwrap()[1..4], *b"PNG");
    assert!(Renderer3d::new().png().is_err(), "no frame yet");
}

#[test]
fn a_ground_plane_through_the_near_plane_fills_below_the_horizon() {
    // A 200 x 200 square at z = 0, its far corners 100 units away, its near ones behind the eye:
    // its triangles are clipped at the near plane. Looking down by `pitch`, the horizon is
    // `scale * tan(pitch)` above the centre (the plane's far edge a little below it).
    let v = [-100.0, -100.0, 0.0, 100.0, -100.0, 0.0, 100.0, 100.0, 0.0, -100.0, 100.0, 0.0];
    let t = [0, 1, 2, 0, 2, 3];
    let wire = Style { color: palette::INK, width: 1.0, radius: 0.0 };
    for yaw in [0.0, 0.7, 2.0, 3.5] {
        let pitch = 0.2;
        let camera = Camera3d { target: [0.0, 0.0, 1.0], yaw, pitch, distance: 1.0, fov: 1.0, ortho_size: 1.0 };
        let mut images = Vec::new();
        for wireframe in [None, Some(wire)] {
            let mut scene = Scene3d::new();
            scene.surface(&v, &t, &[], SurfaceStyle { wireframe, ..SurfaceStyle::DEFAULT }).unwrap();
            images.push(renderer().render(&scene, &camera, 200, 200).unwrap().to_vec());
        }
        let horizon = 100.0 - 100.0 / 0.5f64.tan() * pitch.tan();
        let front = rgb(SurfaceStyle::DEFAULT.color);
        for y in 0..200u32 {
            for x in 0..200u32 {
                let p = px(&images[0], 200, x, y);
                if (y as f64) < horizon - 2.0 {
                    assert_eq!(p, BG, "sky at ({x}, {y}), yaw {yaw}");
                } else if (y as f64) > horizon + 8.0 {
                    // Lit from the eye at an angle: a darker shade of the front colour.
                    assert!(p != BG && p[2] > p[0] && p[2] <= front[2], "ground at ({x}, {y}), yaw {yaw}: {p:?}");
                }
            }
        }
        // The diagonal (0, 2) gets a wire; the cut at the near plane does not: the bottom row
        // keeps the plane's colour except where the diagonal crosses it.
        let changed = (0..200).filter(|&x| px(&images[0], 200, x, 199) != px(&images[1], 200, x, 199)).count();
        assert!(changed <= 4, "{changed} pixels of the bottom row changed by the wireframe, yaw {yaw}");
        assert!(images[0] != images[1], "the diagonal shows");
    }
}

#[test]
fn the_near_plane_cut_gets_no_wire() {
    // The eye half a near distance above a large ground triangle, looking horizontally: the ground
    // crosses the near plane at `scale * 0.5` below the centre (row ~191.5), below which nothing is
    // drawn. The triangle's own edges are all far away, so a wireframe must not change any pixel
    // below the horizon region.
    let v = [-100.0, -100.0, 0.0, 300.0, -100.0, 0.0, -100.0, 300.0, 0.0];
    let near = NEAR_FRACTION;
    let camera =
        Camera3d { target: [0.0, 0.0, 0.5 * near], yaw: 0.4, pitch: 0.0, distance: 1.0, fov: 1.0, ortho_size: 1.0 };
    let cut = 100.0 + 0.5 * 100.0 / 0.5f64.tan();
    let mut images = Vec::new();
    for wireframe in [None, Some(Style { color: palette::INK, width: 2.0, radius: 0.0 })] {
        let mut scene = Scene3d::new();
        scene.surface(&v, &[0, 1, 2], &[], SurfaceStyle { wireframe, ..SurfaceStyle::DEFAULT }).unwrap();
        images.push(renderer().render(&scene, &camera, 200, 200).unwrap().to_vec());
    }
    for y in 110..200u32 {
        for x in 0..200u32 {
            let p = px(&images[0], 200, x, y);
            if (y as f64) < cut - 1.5 {
                assert_ne!(p, BG, "ground at ({x}, {y})");
            } else if (y as f64) > cut + 1.0 {
                assert_eq!(p, BG, "nearer than the near plane at ({x}, {y})");
            }
            assert_eq!(p, px(&images[1], 200, x, y), "a wire at ({x}, {y})");
        }
    }
}

#[test]
fn lines_and_discs_cover_their_area() {
    // Black on white, orthographic at 100 px per unit: a segment from screen (50, 100) to
    // (150, 100); the ink summed over the pixels is the shape's area (anti-aliasing conserves it).
    let black = Rgba::new(0, 0, 0, 255);
    let ink = |img: &[u8]| img.chunks_exact(4).map(|p| (255 - p[0]) as f64 / 255.0).sum::<f64>();
    let mut r = renderer();
    let camera = ortho_x(2.0);
    let ends = [0.0, -0.5, 0.0, 0.0, 0.5, 0.0];
    for (width, expected) in [(0.5, 50.0), (2.0, 200.0), (3.0, 300.0), (6.0, 600.0 + PI * 9.0)] {
        let mut scene = Scene3d::new();
        scene.segments(&ends, &[0, 1], Style { color: black, width, radius: 0.0 }).unwrap();
        let got = ink(r.render(&scene, &camera, 200, 200).unwrap());
        assert!((got - expected).abs() < 0.02 * expected, "width {width}: {got} vs {expected}");
    }
    // A diagonal one: length times width.
    let mut scene = Scene3d::new();
    scene
        .segments(&[0.0, -0.5, -0.3, 0.0, 0.4, 0.5], &[0, 1], Style { color: black, width: 2.0, radius: 0.0 })
        .unwrap();
    let got = ink(r.render(&scene, &camera, 200, 200).unwrap());
    let expected = 2.0 * 100.0 * (0.9f64 * 0.9 + 0.8 * 0.8).sqrt();
    assert!((got - expected).abs() < 0.03 * expected, "diagonal: {got} vs {expected}");
    for radius in [1.5f32, 5.0, 12.0] {
        let mut scene = Scene3d::new();
        scene.points(&[0.0, 0.013, -0.021], Style { color: black, width: 1.0, radius }).unwrap();
        let got = ink(r.render(&scene, &camera, 200, 200).unwrap());
        let expected = PI * (radius as f64).powi(2);
        // The one-pixel distance ramp overestimates small discs a little (as `raster::disc` in 2D).
        let tolerance = 0.02 + 0.05 / radius as f64;
        assert!((got - expected).abs() < tolerance * expected, "disc {radius}: {got} vs {expected}");
    }
}
