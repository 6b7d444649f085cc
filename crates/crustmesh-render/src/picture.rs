//! Ready-made pictures for the command line: a triangulation with its points, fitted to the canvas.

use crate::scene::Scene;
use crate::style::Style;
use crate::view::View;
use crustmesh::{Result, Triangulation};

/// The bounding box of flat x, y coordinates (`[0, 0, 1, 1]` when there are none).
pub fn bounds(coords: &[f64]) -> [f64; 4] {
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for p in coords.chunks_exact(2) {
        b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
    }
    if b[0] > b[2] {
        [0.0, 0.0, 1.0, 1.0]
    } else {
        b
    }
}

/// A scene showing the triangulation's edges and points, fitted into `width` x `height` pixels
/// (`y_up`: the coordinates are mathematical, as in Triangle's files).
pub fn triangulation_scene(coords: &[f64], t: &Triangulation, width: u32, height: u32, y_up: bool) -> Result<Scene> {
    let mut scene = Scene::new(width, height)?;
    scene.set_view(View::fit(bounds(coords), width as f64, height as f64, 12.0, y_up, 1.0));
    let edges = scene.layer("edges");
    scene.triangulation_edges(edges, coords, &t.triangles, &t.halfedges, Style::EDGES)?;
    if t.is_empty() {
        // Collinear input: the line through the points.
        let mut line = Vec::with_capacity(2 * t.hull.len());
        for &i in &t.hull {
            line.extend_from_slice(&coords[2 * i as usize..2 * i as usize + 2]);
        }
        scene.polyline(edges, &line, false, Style::EDGES)?;
    }
    let points = scene.layer("points");
    let radius = if coords.len() > 20_000 { 1.0 } else { 2.5 };
    scene.points(points, coords, Style { radius, ..Style::POINTS })?;
    scene.render();
    Ok(scene)
}

/// [`triangulation_scene`] encoded as a PNG file.
pub fn triangulation_png(coords: &[f64], t: &Triangulation, width: u32, height: u32, y_up: bool) -> Result<Vec<u8>> {
    triangulation_scene(coords, t, width, height, y_up)?.png()
}

/// A reconstruction: the samples and the edges between them (pairs of ids), fitted to the canvas.
pub fn reconstruction_png(coords: &[f64], edges: &[u32], width: u32, height: u32, y_up: bool) -> Result<Vec<u8>> {
    let mut scene = Scene::new(width, height)?;
    scene.set_view(View::fit(bounds(coords), width as f64, height as f64, 12.0, y_up, 1.0));
    let e = scene.layer("edges");
    scene.segments(e, coords, edges, Style { width: 1.5, ..Style::EDGES })?;
    let p = scene.layer("points");
    let radius = if coords.len() > 20_000 { 1.0 } else { 2.5 };
    scene.points(p, coords, Style { radius, ..Style::POINTS })?;
    scene.render();
    scene.png()
}

/// A 2D mesh: its triangles' edges, the edges on input segments drawn thicker, and the vertices,
/// fitted to the canvas.
pub fn mesh_png(mesh: &crustmesh::Mesh2D, width: u32, height: u32, y_up: bool) -> Result<Vec<u8>> {
    let mut scene = Scene::new(width, height)?;
    scene.set_view(View::fit(bounds(&mesh.vertices), width as f64, height as f64, 12.0, y_up, 1.0));
    let mut edges: Vec<u32> = Vec::with_capacity(3 * mesh.triangles.len());
    for t in mesh.triangles.chunks_exact(3) {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            // Each interior edge appears twice, once each way: keep one (boundary edges are
            // segments, drawn below).
            if a < b {
                edges.extend_from_slice(&[a, b]);
            }
        }
    }
    let e = scene.layer("edges");
    scene.segments(e, &mesh.vertices, &edges, Style { width: 1.0, ..Style::EDGES })?;
    let s = scene.layer("segments");
    scene.segments(s, &mesh.vertices, &mesh.segments, Style { width: 2.5, ..Style::EDGES })?;
    let p = scene.layer("points");
    let radius = if mesh.vertices.len() > 20_000 { 0.8 } else { 1.8 };
    scene.points(p, &mesh.vertices, Style { radius, ..Style::POINTS })?;
    scene.render();
    scene.png()
}
