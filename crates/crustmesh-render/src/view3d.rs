//! The 3D view: an orbit [`Camera3d`], a [`Scene3d`] of points, segments (pole vectors, edges),
//! triangle surfaces and tetrahedra, and a [`Renderer3d`] drawing them with flat Lambert shading
//! and a depth buffer into an RGBA buffer a canvas takes as it is (`putImageData`).
//!
//! ```
//! use crustmesh_render::view3d::{Camera3d, Renderer3d, Scene3d, SurfaceStyle};
//! use crustmesh_render::Style;
//! // A tetrahedron's surface, outward normals by the right-hand rule.
//! let vertices = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
//! let triangles = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];
//! let mut scene = Scene3d::new();
//! scene.surface(&vertices, &triangles, &[], SurfaceStyle::DEFAULT).unwrap();
//! scene.points(&vertices, Style::POINTS).unwrap();
//! let (min, max) = scene.bounds().unwrap();
//! let mut camera = Camera3d::fit(min, max);
//! let mut renderer = Renderer3d::new();
//! camera.orbit(40.0, -10.0); // a mouse drag of (40, -10) pixels
//! camera.zoom(-100.0); // a wheel notch towards the scene
//! let rgba = renderer.render(&scene, &camera, 320, 240).unwrap();
//! assert_eq!(rgba.len(), 320 * 240 * 4);
//! assert_eq!(&renderer.png().unwrap()[1..4], b"PNG");
//! ```
//!
//! # Conventions
//! - World: right-handed, **z up** (see [`camera`] for the orbit angles and the screen frame).
//! - Surfaces: a triangle's front is the side its normal points to, the normal being given by the
//!   right-hand rule (counter-clockwise seen from the front), as outward normals are in the rest
//!   of crustmesh. Back faces are drawn as [`SurfaceStyle::back`] says (by default in another
//!   colour, so that the inside of an open scan, or an inconsistently oriented triangle, shows).
//! - Tetrahedra: drawn closed whatever their orientation (each face's outside is found from the
//!   opposite vertex), so inverted (negative-volume) tetrahedra look like the others.
//! - Sizes (a point's `radius`, a line's `width`) are in the frame's pixels: on a HiDPI screen,
//!   render at device resolution and multiply CSS sizes by `devicePixelRatio`.
//! - Colours are straight `0xRRGGBBAA` (as [`crate::Scene::triangles`] takes them) or [`Rgba`]. The
//!   buffer [`Renderer3d::render`] returns is straight (not premultiplied) RGBA, row by row from
//!   the top.
//!
//! # Guarantees
//! - Depth is resolved per pixel (a z-buffer), so the picture does not depend on the order of the
//!   triangles; the triangles sharing an edge leave no crack between them (see the rasterizer's
//!   note in the source).
//! - Every frame is drawn from scratch; [`Renderer3d`] only keeps its buffers between frames.
//! - No panic for any input: non-finite coordinates skip the primitives using them; a non-finite
//!   camera draws the background only; a zero viewport is an error.
//!
//! # Limitations
//! - Surfaces and tetrahedra are opaque: their colours' alpha is ignored, except that alpha 0 on a
//!   per-triangle or per-tetrahedron colour hides that element. Points and segments are blended
//!   (anti-aliased edges, translucent colours) in drawing order: all surfaces and tetrahedra first,
//!   then the segments, then the points, each in the order added.
//! - Points are screen-space discs and segments screen-space lines of constant pixel size; both are
//!   moved slightly towards the eye (see [`camera::DEPTH_BIAS`]) so that they show on the surface
//!   they lie on, which can let them show through a surface very close in front of them.
//! - Perspective clips at a near plane ([`camera::NEAR_FRACTION`] of the distance); orthographic
//!   views have the eye at infinity and draw everything along the line of sight.
//! - No anti-aliasing of triangle edges (wireframe lines are anti-aliased), no smooth shading, no
//!   transparency sorting.
//!
//! # Errors
//! Adding items: an array whose length does not divide into points or elements, a vertex id out of
//! range or a colour array of the wrong length is an [`Error`] naming the argument and the first bad
//! index. Rendering: a zero width or height, or a side above [`crate::scene::MAX_SIDE`].

pub mod camera;
mod raster;

pub use camera::Camera3d;

use crate::raster::Rgba;
use crate::scene::MAX_SIDE;
use crate::style::{palette, Style};
use camera::{dot, Projector};
use crustmesh::{Error, Result};
use raster::{Frame, ScreenPoint, Wire};

/// How the back of a surface's triangles is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BackFaces {
    /// In this colour (lit as if its normal were reversed): an open scan's inside shows.
    Color(Rgba),
    /// Like the front (two-sided lighting), per-triangle colours included.
    LikeFront,
    /// Not drawn (culling): for closed surfaces seen from outside, faster and the same picture; a
    /// view from inside, or through a hole, shows what is behind them.
    Hidden,
}

/// How a triangle surface is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceStyle {
    /// Front face colour (when no per-triangle colours are given).
    pub color: Rgba,
    /// How back faces are drawn.
    pub back: BackFaces,
    /// Edges drawn in this style (`color`, `width` in pixels), inside the triangles as they are
    /// filled: exactly the visible parts of the edges show, with no depth bias. Each of the two
    /// triangles at an edge draws half the line, so silhouette and boundary edges show half as
    /// wide.
    pub wireframe: Option<Style>,
}

impl SurfaceStyle {
    /// Sky blue outside, orange inside, no edges.
    pub const DEFAULT: SurfaceStyle =
        SurfaceStyle { color: palette::ACCENT, back: BackFaces::Color(palette::CIRCLE), wireframe: None };
}

impl Default for SurfaceStyle {
    fn default() -> SurfaceStyle {
        SurfaceStyle::DEFAULT
    }
}

/// How tetrahedra are drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TetStyle {
    /// Colour of the tetrahedra without a colour of their own.
    pub color: Rgba,
    /// Exploded view: each tetrahedron is drawn scaled by `1 - explode` about its centroid, which
    /// opens gaps between neighbours (`0`: solid, `0.3`: the inside of a mesh shows). Clamped to
    /// `[0, 1]`.
    pub explode: f64,
    /// Edges of each (shrunk) tetrahedron, drawn inside its visible faces as for
    /// [`SurfaceStyle::wireframe`] (so the outline of a tetrahedron is half as wide as an edge
    /// between two of its visible faces).
    pub wireframe: Option<Style>,
}

impl TetStyle {
    /// Grey, exploded by 0.2, dark edges.
    pub const DEFAULT: TetStyle = TetStyle {
        color: Rgba::new(200, 200, 200, 255),
        explode: 0.2,
        wireframe: Some(Style { color: palette::INK, width: 1.0, radius: 0.0 }),
    };
    /// The colour the course uses for a highlighted tetrahedron (a sliver): vermillion.
    pub const SLIVER: Rgba = palette::POINT;
}

impl Default for TetStyle {
    fn default() -> TetStyle {
        TetStyle::DEFAULT
    }
}

/// The light of a frame: a directional light fixed to the camera plus ambient light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lighting {
    /// Fraction of a colour shown on a face turned away from the light (0..1).
    pub ambient: f64,
    /// Direction towards the light in camera coordinates (x right, y up, z towards the viewer);
    /// need not be unit length.
    pub direction: [f64; 3],
}

impl Lighting {
    /// A headlight from a little above and left of the eye, with ambient 0.25.
    pub const DEFAULT: Lighting = Lighting { ambient: 0.25, direction: [-0.35, 0.45, 1.0] };
}

impl Default for Lighting {
    fn default() -> Lighting {
        Lighting::DEFAULT
    }
}

#[derive(Debug, Clone)]
enum Item {
    Points {
        coords: Vec<f64>,
        style: Style,
    },
    Segments {
        /// Six numbers per segment: its two ends.
        ends: Vec<f64>,
        style: Style,
    },
    Surface {
        vertices: Vec<f64>,
        triangles: Vec<u32>,
        colors: Vec<Rgba>,
        style: SurfaceStyle,
    },
    Tetrahedra {
        vertices: Vec<f64>,
        tetrahedra: Vec<u32>,
        colors: Vec<Rgba>,
        style: TetStyle,
    },
}

/// What a 3D frame shows: items in world coordinates, drawn in the order described in the
/// [module documentation](self). Each `add` method returns the item's id, for
/// [`set_visible`](Scene3d::set_visible).
#[derive(Debug, Clone, Default)]
pub struct Scene3d {
    items: Vec<(Item, bool)>,
}

impl Scene3d {
    /// An empty scene.
    pub fn new() -> Scene3d {
        Scene3d::default()
    }

    /// Number of items.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True when there is no item.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Removes every item.
    pub fn clear(&mut self) {
        self.items.clear();
    }

    /// Shows or hides an item.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for an id that no `add` returned.
    pub fn set_visible(&mut self, item: usize, visible: bool) -> Result<()> {
        let count = self.items.len();
        let entry = self.items.get_mut(item).ok_or_else(|| Error::InvalidArgument {
            argument: "item",
            message: format!("{item} is not an item id (the scene has {count} items)"),
        })?;
        entry.1 = visible;
        Ok(())
    }

    fn add(&mut self, item: Item) -> usize {
        self.items.push((item, true));
        self.items.len() - 1
    }

    /// Points (`x, y, z` each) as discs of `style.radius` pixels in `style.color`: samples, poles.
    pub fn points(&mut self, coords: &[f64], style: Style) -> Result<usize> {
        check_coords("coords", coords)?;
        Ok(self.add(Item::Points { coords: coords.to_vec(), style }))
    }

    /// Segments between points of `coords` (`x, y, z` each), two ids per segment in `ids`, as lines
    /// of `style.width` pixels: edges, sample-to-pole segments.
    pub fn segments(&mut self, coords: &[f64], ids: &[u32], style: Style) -> Result<usize> {
        check_coords("coords", coords)?;
        check_ids("segments", ids, 2, coords.len() / 3)?;
        let ends = ids.iter().flat_map(|&i| coords[3 * i as usize..3 * i as usize + 3].iter().copied()).collect();
        Ok(self.add(Item::Segments { ends, style }))
    }

    /// Vectors drawn as segments from each origin `o` to `o + scale * d`, `d` the matching
    /// direction: pole vectors, normals (`x, y, z` each in both arrays).
    pub fn vectors(&mut self, origins: &[f64], directions: &[f64], scale: f64, style: Style) -> Result<usize> {
        check_coords("origins", origins)?;
        check_coords("directions", directions)?;
        if origins.len() != directions.len() {
            return Err(Error::InvalidArgument {
                argument: "directions",
                message: format!("{} directions for {} origins", directions.len() / 3, origins.len() / 3),
            });
        }
        let mut ends = Vec::with_capacity(2 * origins.len());
        for (o, d) in origins.chunks_exact(3).zip(directions.chunks_exact(3)) {
            ends.extend_from_slice(o);
            ends.extend((0..3).map(|k| o[k] + scale * d[k]));
        }
        Ok(self.add(Item::Segments { ends, style }))
    }

    /// A triangle surface: `vertices` (`x, y, z` each), three vertex ids per triangle in
    /// `triangles`, and either no colour (`&[]`: `style.color` for all) or one `0xRRGGBBAA` per
    /// triangle (alpha 0 hides the triangle). Flat shaded; back faces as `style.back` says.
    pub fn surface(
        &mut self,
        vertices: &[f64],
        triangles: &[u32],
        colors: &[u32],
        style: SurfaceStyle,
    ) -> Result<usize> {
        check_coords("vertices", vertices)?;
        check_ids("triangles", triangles, 3, vertices.len() / 3)?;
        let colors = check_colors(colors, triangles.len() / 3, "triangles")?;
        Ok(self.add(Item::Surface { vertices: vertices.to_vec(), triangles: triangles.to_vec(), colors, style }))
    }

    /// Tetrahedra: `vertices` (`x, y, z` each), four vertex ids per tetrahedron in `tetrahedra`
    /// (either orientation), and either no colour (`&[]`: `style.color` for all) or one
    /// `0xRRGGBBAA` per tetrahedron (alpha 0 hides it: e.g. show the slivers only, in
    /// [`TetStyle::SLIVER`]). Drawn exploded by `style.explode`.
    pub fn tetrahedra(
        &mut self,
        vertices: &[f64],
        tetrahedra: &[u32],
        colors: &[u32],
        style: TetStyle,
    ) -> Result<usize> {
        check_coords("vertices", vertices)?;
        if tetrahedra.len() % 4 != 0 {
            return Err(Error::InvalidArgument {
                argument: "tetrahedra",
                message: format!(
                    "length {} is not a multiple of 4 (expected four vertex ids per tetrahedron)",
                    tetrahedra.len()
                ),
            });
        }
        check_ids("tetrahedra", tetrahedra, 4, vertices.len() / 3)?;
        let colors = check_colors(colors, tetrahedra.len() / 4, "tetrahedra")?;
        Ok(self.add(Item::Tetrahedra { vertices: vertices.to_vec(), tetrahedra: tetrahedra.to_vec(), colors, style }))
    }

    /// The box `(min, max)` around the finite coordinates of the visible items (every vertex given,
    /// used or not); `None` when there is none. Feed it to [`Camera3d::fit`].
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for (item, visible) in &self.items {
            if !visible {
                continue;
            }
            let coords = match item {
                Item::Points { coords, .. } => coords,
                Item::Segments { ends, .. } => ends,
                Item::Surface { vertices, .. } | Item::Tetrahedra { vertices, .. } => vertices,
            };
            for p in coords.chunks_exact(3) {
                if p.iter().all(|v| v.is_finite()) {
                    for k in 0..3 {
                        min[k] = min[k].min(p[k]);
                        max[k] = max[k].max(p[k]);
                    }
                }
            }
        }
        (min[0] <= max[0]).then_some((min, max))
    }
}

fn check_coords(argument: &'static str, coords: &[f64]) -> Result<()> {
    if coords.len() % 3 != 0 {
        return Err(Error::OddLength { argument, len: coords.len(), dim: 3 });
    }
    Ok(())
}

fn check_ids(argument: &'static str, ids: &[u32], per: usize, vertex_count: usize) -> Result<()> {
    if ids.len() % per != 0 {
        return Err(Error::OddLength { argument, len: ids.len(), dim: per });
    }
    if let Some((i, &id)) = ids.iter().enumerate().find(|&(_, &id)| id as usize >= vertex_count) {
        return Err(Error::InvalidArgument {
            argument,
            message: format!("index {i} is vertex {id}, but there are only {vertex_count} vertices"),
        });
    }
    Ok(())
}

fn check_colors(colors: &[u32], count: usize, what: &str) -> Result<Vec<Rgba>> {
    if !colors.is_empty() && colors.len() != count {
        return Err(Error::InvalidArgument {
            argument: "colors",
            message: format!("{} colours for {count} {what} (give none or one each)", colors.len()),
        });
    }
    Ok(colors.iter().map(|&c| Rgba::from_u32(c)).collect())
}

/// Draws [`Scene3d`]s, keeping its pixel and depth buffers from one frame to the next.
#[derive(Debug)]
pub struct Renderer3d {
    frame: Frame,
    background: Rgba,
    lighting: Lighting,
    /// Per surface vertex: its screen position and nearness, `None` when it does not project.
    screen: Vec<Option<ScreenPoint>>,
    /// Per surface vertex: view coordinates (for clipping at the near plane).
    view: Vec<[f64; 3]>,
    /// Tetrahedra by the depth of their centroid, nearest first.
    order: Vec<(f64, u32)>,
}

impl Default for Renderer3d {
    fn default() -> Renderer3d {
        Renderer3d::new()
    }
}

/// The faces of a tetrahedron `[a, b, c, d]` by vertex position, each with the opposite vertex last.
const TET_FACES: [[usize; 4]; 4] = [[1, 2, 3, 0], [0, 3, 2, 1], [0, 1, 3, 2], [0, 2, 1, 3]];

impl Renderer3d {
    /// A renderer with the course's white background and the [`Lighting::DEFAULT`] light.
    pub fn new() -> Renderer3d {
        Renderer3d {
            frame: Frame::default(),
            background: palette::BACKGROUND,
            lighting: Lighting::DEFAULT,
            screen: Vec::new(),
            view: Vec::new(),
            order: Vec::new(),
        }
    }

    /// Sets the background colour (straight RGBA; alpha below 255 gives a translucent canvas).
    pub fn set_background(&mut self, color: Rgba) {
        self.background = color;
    }

    /// Sets the light.
    pub fn set_lighting(&mut self, lighting: Lighting) {
        self.lighting = lighting;
    }

    /// Width of the last frame, pixels (0 before the first).
    pub fn width(&self) -> u32 {
        self.frame.width as u32
    }

    /// Height of the last frame, pixels (0 before the first).
    pub fn height(&self) -> u32 {
        self.frame.height as u32
    }

    /// The last frame: straight RGBA, `4 * width * height` bytes, rows from the top.
    pub fn pixels(&self) -> &[u8] {
        &self.frame.rgba
    }

    /// Draws `scene` seen by `camera` into a `width` x `height` frame and returns its pixels
    /// (straight RGBA, rows from the top, ready for `new ImageData(...)` and `putImageData`).
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a zero side or one above [`MAX_SIDE`].
    pub fn render(&mut self, scene: &Scene3d, camera: &Camera3d, width: u32, height: u32) -> Result<&[u8]> {
        for (argument, side) in [("width", width), ("height", height)] {
            if side == 0 || side > MAX_SIDE {
                return Err(Error::InvalidArgument {
                    argument,
                    message: format!("{side} pixels; a side must be between 1 and {MAX_SIDE}"),
                });
            }
        }
        let bg = self.background;
        self.frame.clear(width as usize, height as usize, [bg.r, bg.g, bg.b, bg.a]);
        let Some(proj) = Projector::new(camera, width, height) else {
            return Ok(&self.frame.rgba);
        };
        let light = self.light_in_world(&proj);
        let visible = || scene.items.iter().filter(|(_, v)| *v).map(|(item, _)| item);
        for item in visible() {
            match item {
                Item::Surface { vertices, triangles, colors, style, .. } => {
                    self.surface(&proj, light, vertices, triangles, colors, style)
                }
                Item::Tetrahedra { vertices, tetrahedra, colors, style } => {
                    self.tetrahedra(&proj, light, vertices, tetrahedra, colors, style)
                }
                _ => {}
            }
        }
        for item in visible() {
            if let Item::Segments { ends, style } = item {
                for e in ends.chunks_exact(6) {
                    self.world_line(&proj, [e[0], e[1], e[2]], [e[3], e[4], e[5]], style);
                }
            }
        }
        for item in visible() {
            if let Item::Points { coords, style } = item {
                let radius = style.radius as f64;
                let c = style.color;
                for p in coords.chunks_exact(3) {
                    if let Some(s) = proj.project(proj.view_of([p[0], p[1], p[2]])) {
                        self.frame.disc(s[0], s[1], proj.bias(s[2], radius), radius, [c.r, c.g, c.b, c.a]);
                    }
                }
            }
        }
        Ok(&self.frame.rgba)
    }

    /// The last frame as a PNG file.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] before the first frame.
    pub fn png(&self) -> Result<Vec<u8>> {
        let err = |message: String| Error::InvalidArgument { argument: "png", message };
        let size = tiny_skia::IntSize::from_wh(self.width(), self.height())
            .ok_or_else(|| err("no frame has been rendered".into()))?;
        // tiny-skia stores premultiplied pixels.
        let mut data = self.frame.rgba.clone();
        for px in data.chunks_exact_mut(4) {
            let a = px[3] as u32;
            if a != 255 {
                for c in &mut px[..3] {
                    *c = ((*c as u32 * a + 127) / 255) as u8;
                }
            }
        }
        let pixmap = tiny_skia::Pixmap::from_vec(data, size).ok_or_else(|| err("bad frame size".into()))?;
        pixmap.encode_png().map_err(|e| err(e.to_string()))
    }

    /// The unit direction towards the light in world coordinates (the default light's for a zero
    /// or non-finite direction).
    fn light_in_world(&self, proj: &Projector) -> [f64; 3] {
        let world = |d: [f64; 3]| {
            // Scaled by its largest component first, so that no magnitude under- or overflows.
            let m = d[0].abs().max(d[1].abs()).max(d[2].abs());
            let d = [d[0] / m, d[1] / m, d[2] / m];
            let l = [
                d[0] * proj.right[0] + d[1] * proj.up[0] - d[2] * proj.forward[0],
                d[0] * proj.right[1] + d[1] * proj.up[1] - d[2] * proj.forward[1],
                d[0] * proj.right[2] + d[1] * proj.up[2] - d[2] * proj.forward[2],
            ];
            let len = dot(l, l).sqrt();
            (len > 0.0 && len.is_finite()).then(|| [l[0] / len, l[1] / len, l[2] / len])
        };
        world(self.lighting.direction).or_else(|| world(Lighting::DEFAULT.direction)).unwrap_or([0.0, 0.0, 1.0])
    }

    /// The shaded colour of a face with unit normal `n` (pointing to the side seen).
    fn shade(&self, color: Rgba, n: [f64; 3], light: [f64; 3]) -> [u8; 4] {
        let ambient = if self.lighting.ambient.is_finite() { self.lighting.ambient.clamp(0.0, 1.0) } else { 0.25 };
        let k = ambient + (1.0 - ambient) * dot(n, light).max(0.0);
        let f = |c: u8| (c as f64 * k + 0.5).min(255.0) as u8;
        [f(color.r), f(color.g), f(color.b), 255]
    }

    fn surface(
        &mut self,
        proj: &Projector,
        light: [f64; 3],
        vertices: &[f64],
        triangles: &[u32],
        colors: &[Rgba],
        style: &SurfaceStyle,
    ) {
        self.view.clear();
        self.screen.clear();
        let wire = style.wireframe.and_then(wire_of);
        for p in vertices.chunks_exact(3) {
            let v = proj.view_of([p[0], p[1], p[2]]);
            self.view.push(v);
            self.screen.push(proj.project(v));
        }
        for (t, ids) in triangles.chunks_exact(3).enumerate() {
            let color = colors.get(t).copied().unwrap_or(style.color);
            if color.a == 0 {
                continue;
            }
            let (i0, i1, i2) = (ids[0] as usize, ids[1] as usize, ids[2] as usize);
            let w = [vertex(vertices, ids[0]), vertex(vertices, ids[1]), vertex(vertices, ids[2])];
            let Some((n, front)) = facing(proj, w[0], normal(w[0], w[1], w[2])) else { continue };
            let rgba = match (front, style.back) {
                (true, _) => self.shade(color, n, light),
                (false, BackFaces::LikeFront) => self.shade(color, neg(n), light),
                (false, BackFaces::Color(back)) => self.shade(back, neg(n), light),
                (false, BackFaces::Hidden) => continue,
            };
            match (self.screen[i0], self.screen[i1], self.screen[i2]) {
                (Some(a), Some(b), Some(c)) => self.frame.triangle([a, b, c], rgba, wire.as_ref()),
                _ => {
                    let v = [self.view[i0], self.view[i1], self.view[i2]];
                    clipped_triangle(&mut self.frame, proj, v, rgba, wire.as_ref());
                }
            }
        }
    }

    fn tetrahedra(
        &mut self,
        proj: &Projector,
        light: [f64; 3],
        vertices: &[f64],
        tetrahedra: &[u32],
        colors: &[Rgba],
        style: &TetStyle,
    ) {
        let wire = style.wireframe.and_then(wire_of);
        // Front to back: where tetrahedra hide each other (the inside of a mesh), most pixels of
        // the hidden ones then fail the depth test without being written.
        let mut order = std::mem::take(&mut self.order);
        order.clear();
        for (t, ids) in tetrahedra.chunks_exact(4).enumerate() {
            if colors.get(t).is_some_and(|c| c.a == 0) {
                continue;
            }
            let mut depth = 0.0;
            for &i in ids {
                depth += proj.view_of(vertex(vertices, i))[2];
            }
            order.push((depth, t as u32));
        }
        order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        for &(_, t) in &order {
            let t = t as usize;
            let ids = &tetrahedra[4 * t..4 * t + 4];
            let color = colors.get(t).copied().unwrap_or(style.color);
            let Some(w) = shrunk_tet(vertices, ids, style.explode) else { continue };
            let v = w.map(|p| proj.view_of(p));
            let s = v.map(|p| proj.project(p));
            for [a, b, c, opposite] in TET_FACES {
                let raw = normal(w[a], w[b], w[c]);
                let inside = dot(raw, sub(w[opposite], w[a]));
                // Outward: away from the opposite vertex.
                let raw = if inside > 0.0 { neg(raw) } else { raw };
                let Some((n, front)) = facing(proj, w[a], raw) else { continue };
                // A closed tetrahedron hides its back faces; a flat one is seen from both sides.
                if !front && inside != 0.0 {
                    continue;
                }
                let rgba = self.shade(color, if front { n } else { neg(n) }, light);
                match (s[a], s[b], s[c]) {
                    (Some(pa), Some(pb), Some(pc)) => self.frame.triangle([pa, pb, pc], rgba, wire.as_ref()),
                    _ => clipped_triangle(&mut self.frame, proj, [v[a], v[b], v[c]], rgba, wire.as_ref()),
                }
            }
        }
        self.order = order;
    }

    /// A segment between two world points, clipped at the near plane, slightly biased towards the
    /// eye.
    fn world_line(&mut self, proj: &Projector, a: [f64; 3], b: [f64; 3], style: &Style) {
        let c = style.color;
        let width = style.width as f64;
        if c.a == 0 || width.is_nan() || width <= 0.0 {
            return;
        }
        let (mut va, mut vb) = (proj.view_of(a), proj.view_of(b));
        if proj.perspective {
            if !proj.in_front(va) && !proj.in_front(vb) {
                return;
            }
            if !proj.in_front(va) {
                va = on_near_plane(vb, va, proj.near);
            } else if !proj.in_front(vb) {
                vb = on_near_plane(va, vb, proj.near);
            }
        }
        let (Some(mut sa), Some(mut sb)) = (proj.project(va), proj.project(vb)) else { return };
        sa[2] = proj.bias(sa[2], 0.5 * width);
        sb[2] = proj.bias(sb[2], 0.5 * width);
        self.frame.line(sa, sb, width, [c.r, c.g, c.b, c.a]);
    }
}

/// Renders one frame of `scene` and encodes it as a PNG file (for the command line).
///
/// # Errors
/// As [`Renderer3d::render`].
pub fn png(scene: &Scene3d, camera: &Camera3d, width: u32, height: u32) -> Result<Vec<u8>> {
    let mut renderer = Renderer3d::new();
    renderer.render(scene, camera, width, height)?;
    renderer.png()
}

#[inline]
fn vertex(vertices: &[f64], id: u32) -> [f64; 3] {
    let i = 3 * id as usize;
    [vertices[i], vertices[i + 1], vertices[i + 2]]
}

#[inline]
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn neg(a: [f64; 3]) -> [f64; 3] {
    [-a[0], -a[1], -a[2]]
}

/// The (unnormalized) normal of the triangle by the right-hand rule.
#[inline]
fn normal(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let (u, v) = (sub(b, a), sub(c, a));
    [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
}

/// The unit normal and whether the face's front (the side it points to) faces the eye; `None` for
/// a degenerate or non-finite face.
#[inline]
fn facing(proj: &Projector, a: [f64; 3], n: [f64; 3]) -> Option<([f64; 3], bool)> {
    let len = dot(n, n).sqrt();
    if !(len > 0.0 && len.is_finite()) {
        return None;
    }
    let n = [n[0] / len, n[1] / len, n[2] / len];
    let front = if proj.perspective { dot(n, sub(proj.eye, a)) > 0.0 } else { dot(n, proj.forward) < 0.0 };
    Some((n, front))
}

/// The tetrahedron's four corners, moved towards its centroid for the exploded view; `None` when
/// one is not finite.
fn shrunk_tet(vertices: &[f64], ids: &[u32], explode: f64) -> Option<[[f64; 3]; 4]> {
    let w = [vertex(vertices, ids[0]), vertex(vertices, ids[1]), vertex(vertices, ids[2]), vertex(vertices, ids[3])];
    if !w.iter().flatten().all(|v| v.is_finite()) {
        return None;
    }
    let k = if explode.is_finite() { 1.0 - explode.clamp(0.0, 1.0) } else { 1.0 };
    let mut c = [0.0; 3];
    for p in &w {
        for j in 0..3 {
            c[j] += 0.25 * p[j];
        }
    }
    Some(w.map(|p| [c[0] + k * (p[0] - c[0]), c[1] + k * (p[1] - c[1]), c[2] + k * (p[2] - c[2])]))
}

/// The point of segment `inside`-`outside` (view coordinates) on the near plane.
#[inline]
fn on_near_plane(inside: [f64; 3], outside: [f64; 3], near: f64) -> [f64; 3] {
    let t = (inside[2] - near) / (inside[2] - outside[2]);
    [inside[0] + t * (outside[0] - inside[0]), inside[1] + t * (outside[1] - inside[1]), near]
}

/// The wire of a line style.
fn wire_of(style: Style) -> Option<Wire> {
    let c = style.color;
    Wire::new([c.r, c.g, c.b, c.a], style.width as f64)
}

/// A triangle (view coordinates) with a vertex that does not project: clipped at the near plane in
/// perspective, skipped otherwise (non-finite). Only the parts of its own edges get a wire.
fn clipped_triangle(frame: &mut Frame, proj: &Projector, v: [[f64; 3]; 3], rgba: [u8; 4], wire: Option<&Wire>) {
    if !proj.perspective || !v.iter().flatten().all(|x| x.is_finite()) {
        return;
    }
    // Sutherland-Hodgman against depth >= near: at most four vertices; `own[k]`: the polygon edge
    // from vertex k to the next is part of an edge of the triangle (not the cut).
    let mut poly = [[0.0; 3]; 4];
    let mut own = [false; 4];
    let mut n = 0;
    for k in 0..3 {
        let (p, q) = (v[k], v[(k + 1) % 3]);
        let (p_in, q_in) = (proj.in_front(p), proj.in_front(q));
        if p_in && n < 4 {
            (poly[n], own[n]) = (p, true);
            n += 1;
        }
        if p_in != q_in && n < 4 {
            poly[n] = if p_in { on_near_plane(p, q, proj.near) } else { on_near_plane(q, p, proj.near) };
            // Leaving: the cut follows; entering: the rest of this edge follows.
            own[n] = !p_in;
            n += 1;
        }
    }
    let mut s = [[0.0; 3]; 4];
    for k in 0..n {
        match proj.project(poly[k]) {
            Some(p) => s[k] = p,
            None => return,
        }
    }
    // A fan from vertex 0; its diagonals get no wire.
    for k in 2..n {
        let w = wire.map(|w| Wire { edges: [k == 2 && own[0], own[k - 1], k == n - 1 && own[n - 1]], ..*w });
        frame.triangle([s[0], s[k - 1], s[k]], rgba, w.as_ref());
    }
}
