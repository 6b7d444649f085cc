//! A scene: named layers of primitives in world coordinates, drawn into one pixmap, redrawing only
//! what changed.
//!
//! The page fills layers from whole arrays (all points, all edges of a triangulation) and asks for a
//! frame; the scene compares each layer with what it drew last time (a hash and a device-space box
//! per primitive), marks the 32-pixel tiles the differences touch, redraws those tiles as a few
//! disjoint rectangles ([`Scene::regions`]) and reports their bounding rectangle, so the page copies
//! only those pixels to its canvas. Dragging one point of a 7k point triangulation changes a dozen
//! edges: the frame costs a few small rectangles, not the canvas; and a Voronoi vertex that flies
//! to the far side of the canvas adds a small region there, not the rectangle spanning both.
//!
//! What a frame costs besides drawing is kept in proportion to what changed: a layer untouched
//! since the last frame keeps its list as it is; a layer cleared and refilled with mostly the same
//! items (the page refills every layer every frame) is compared item by item with what it held,
//! and only the replaced items are hashed, boxed and merged into the order; otherwise the whole
//! layer is hashed, boxed and sorted (a counting sort into tiles).
//!
//! Within a layer, fills are drawn first (grouped by colour: adjacent triangles of one colour form a
//! single path, so they show no seams), then lines, circles and arrows, then points; within each of
//! these, items are drawn in an order fixed by their content (the 16-pixel tile their box starts
//! in, then their hash), not by the order they were added, so that a partial redraw blends
//! overlapping items exactly as a full redraw does and every frame is byte-identical to drawing the
//! scene from scratch (fills go through a mask in full frames too, since tiny-skia's masked pipeline
//! rounds differently); the tile order also keeps consecutive items close in the pixmap (cache
//! friendly). Layers are drawn in the order they were created.
//!
//! ```
//! use crustmesh_render::{Scene, Style, View};
//! let mut scene = Scene::new(200, 100).unwrap();
//! scene.set_view(View::default());
//! let edges = scene.layer("edges");
//! scene.segments(edges, &[10.0, 10.0, 190.0, 90.0], &[0, 1], Style::EDGES).unwrap();
//! let dirty = scene.render();
//! assert!(!dirty.is_empty());
//! assert!(scene.render().is_empty(), "nothing changed: nothing to redraw");
//! ```

use crate::raster::{self, Clip, Rgba};
use crate::style::Style;
use crate::view::View;
use crustmesh::delaunay::next_halfedge;
use crustmesh::{Error, Result};
use std::hash::Hasher;
use tiny_skia::{FillRule, Mask, Paint, PathBuilder, Pixmap, Transform};

/// The largest canvas side accepted, in device pixels (a 16k screen at 2x has 15360).
pub const MAX_SIDE: u32 = 16384;

/// One drawable element in world coordinates.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A line segment.
    Segment([f64; 2], [f64; 2]),
    /// A point, drawn as a disc of the style's radius (CSS pixels).
    Disc([f64; 2]),
    /// A circle of a world radius, stroked.
    Circle([f64; 2], f64),
    /// A filled polygon (a triangle, a Voronoi cell).
    Polygon(Box<[[f64; 2]]>),
    /// An arrow from the first point to the second.
    Arrow([f64; 2], [f64; 2]),
}

impl Shape {
    /// A segment with its ends in a fixed order (the smaller x, then y, first): the same edge
    /// given either way round is the same item, hashes the same and draws the same pixels.
    pub fn segment(a: [f64; 2], b: [f64; 2]) -> Shape {
        if (a[0], a[1]) <= (b[0], b[1]) {
            Shape::Segment(a, b)
        } else {
            Shape::Segment(b, a)
        }
    }
}

/// A shape and its style.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// What to draw.
    pub shape: Shape,
    /// How.
    pub style: Style,
}

#[derive(Debug)]
struct Layer {
    name: String,
    visible: bool,
    items: Vec<Item>,
    /// (tile, hash, device box, index) of every item as last drawn, sorted by (tile, hash).
    drawn: Vec<Entry>,
    drawn_visible: bool,
    /// Whether the items may have changed since the last frame (any call through `layer_mut`):
    /// if not, and the view is the same, `drawn` is this frame's list as it stands.
    changed: bool,
    /// The items as last drawn, moved aside by the first `clear` after a frame (valid only then:
    /// `previous_valid`), so that a layer refilled with mostly the same items is compared item by
    /// item instead of re-deriving every box, hash and the order. Its buffer is reused.
    previous: Vec<Item>,
    previous_valid: bool,
    /// The box around the layer's fills as last drawn (empty: none).
    drawn_fills: Clip,
}

/// Named layers drawn into one pixmap; see the [module docs](self).
pub struct Scene {
    pixmap: Pixmap,
    view: View,
    background: Rgba,
    layers: Vec<Layer>,
    /// The view, background and size the pixmap was last drawn with (None: never drawn).
    drawn_state: Option<(View, Rgba)>,
    /// The disjoint rectangles the last frame redrew.
    regions: Vec<Clip>,
}

/// FNV-1a, 64-bit: a fast, deterministic hash of a primitive's bits.
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x100_0000_01b3);
        }
    }
    fn write_u64(&mut self, v: u64) {
        // Word at a time: the same distribution for our purpose, eight times fewer steps.
        self.0 ^= v;
        self.0 = self.0.wrapping_mul(0x100_0000_01b3);
        self.0 ^= self.0 >> 29;
    }
}

fn hash_item(item: &Item) -> u64 {
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let point = |h: &mut Fnv, p: &[f64; 2]| {
        h.write_u64(p[0].to_bits());
        h.write_u64(p[1].to_bits());
    };
    match &item.shape {
        Shape::Segment(a, b) => {
            h.write_u64(1);
            point(&mut h, a);
            point(&mut h, b);
        }
        Shape::Disc(c) => {
            h.write_u64(2);
            point(&mut h, c);
        }
        Shape::Circle(c, r) => {
            h.write_u64(3);
            point(&mut h, c);
            h.write_u64(r.to_bits());
        }
        Shape::Polygon(points) => {
            h.write_u64(4 + ((points.len() as u64) << 8));
            for p in points.iter() {
                point(&mut h, p);
            }
        }
        Shape::Arrow(a, b) => {
            h.write_u64(5);
            point(&mut h, a);
            point(&mut h, b);
        }
    }
    h.write_u64(item.style.color.to_u32() as u64 | (item.style.width.to_bits() as u64) << 32);
    h.write_u64(item.style.radius.to_bits() as u64);
    h.finish()
}

/// The arrow head's length in CSS pixels for a line of `width`.
fn head_length(width: f32) -> f32 {
    (4.0 * width).max(7.0)
}

impl Scene {
    /// A scene drawing into a `width` x `height` device-pixel canvas.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] for a zero size or a side above [`MAX_SIDE`].
    pub fn new(width: u32, height: u32) -> Result<Scene> {
        Ok(Scene {
            pixmap: new_pixmap(width, height)?,
            view: View::default(),
            background: crate::style::palette::BACKGROUND,
            layers: Vec::new(),
            drawn_state: None,
            regions: Vec::new(),
        })
    }

    /// Changes the canvas size (the next frame is drawn in full).
    pub fn resize(&mut self, width: u32, height: u32) -> Result<()> {
        if (width, height) != (self.pixmap.width(), self.pixmap.height()) {
            self.pixmap = new_pixmap(width, height)?;
            self.drawn_state = None;
        }
        Ok(())
    }

    /// Sets the view transform.
    pub fn set_view(&mut self, view: View) {
        self.view = view;
    }

    /// The view transform.
    pub fn view(&self) -> View {
        self.view
    }

    /// Sets the background colour.
    pub fn set_background(&mut self, color: Rgba) {
        self.background = color;
    }

    /// True when the background is opaque: then every pixel is opaque and the pixmap's
    /// premultiplied bytes are already straight RGBA (a canvas can take them without conversion).
    pub fn is_opaque(&self) -> bool {
        self.background.a == 255
    }

    /// The index of the layer called `name`, created on top of the others if it does not exist.
    pub fn layer(&mut self, name: &str) -> usize {
        if let Some(i) = self.layers.iter().position(|l| l.name == name) {
            return i;
        }
        self.layers.push(Layer {
            name: name.to_string(),
            visible: true,
            items: Vec::new(),
            drawn: Vec::new(),
            drawn_visible: false,
            changed: true,
            previous: Vec::new(),
            previous_valid: false,
            drawn_fills: Clip::EMPTY,
        });
        self.layers.len() - 1
    }

    /// The layer, or an error naming it.
    fn layer_at(&mut self, layer: usize) -> Result<&mut Layer> {
        let n = self.layers.len();
        self.layers.get_mut(layer).ok_or_else(|| Error::InvalidArgument {
            argument: "layer",
            message: format!("layer {layer} does not exist (there are {n})"),
        })
    }

    /// The layer, marked as changed (its items are about to be).
    fn layer_mut(&mut self, layer: usize) -> Result<&mut Layer> {
        let l = self.layer_at(layer)?;
        l.changed = true;
        Ok(l)
    }

    /// Removes every item of a layer.
    pub fn clear(&mut self, layer: usize) -> Result<()> {
        let l = self.layer_at(layer)?;
        if !l.changed {
            // The first change since the last frame: keep the drawn items to compare with.
            l.previous.clear();
            std::mem::swap(&mut l.items, &mut l.previous);
            l.previous_valid = true;
        } else {
            l.items.clear();
        }
        l.changed = true;
        Ok(())
    }

    /// Shows or hides a layer.
    pub fn set_visible(&mut self, layer: usize, visible: bool) -> Result<()> {
        // Not a change of the items: the frame compares visibility on its own.
        self.layer_at(layer)?.visible = visible;
        Ok(())
    }

    /// Number of items in a layer.
    pub fn len(&self, layer: usize) -> usize {
        self.layers.get(layer).map_or(0, |l| l.items.len())
    }

    /// Adds one item.
    pub fn push(&mut self, layer: usize, item: Item) -> Result<()> {
        self.layer_mut(layer)?.items.push(item);
        Ok(())
    }

    /// Adds every point of `coords` (x, y pairs) as a disc.
    pub fn points(&mut self, layer: usize, coords: &[f64], style: Style) -> Result<()> {
        let coords = pairs("coords", coords)?;
        let l = self.layer_mut(layer)?;
        l.items.extend(coords.iter().map(|&c| Item { shape: Shape::Disc(c), style }));
        Ok(())
    }

    /// Adds segments between points: `ids` holds pairs of point indices into `coords`.
    pub fn segments(&mut self, layer: usize, coords: &[f64], ids: &[u32], style: Style) -> Result<()> {
        let points = pairs("coords", coords)?;
        if ids.len() % 2 != 0 {
            return Err(Error::InvalidArgument {
                argument: "ids",
                message: format!("length {} is not a multiple of 2", ids.len()),
            });
        }
        check_ids("ids", ids, points.len())?;
        let l = self.layer_mut(layer)?;
        l.items.extend(
            ids.chunks_exact(2)
                .map(|e| Item { shape: Shape::segment(points[e[0] as usize], points[e[1] as usize]), style }),
        );
        Ok(())
    }

    /// Adds every edge of a triangulation once (Delaunator's data model: an edge is drawn from the
    /// halfedge with the larger id, or from its only halfedge on the hull).
    pub fn triangulation_edges(
        &mut self,
        layer: usize,
        coords: &[f64],
        triangles: &[u32],
        halfedges: &[i32],
        style: Style,
    ) -> Result<()> {
        let points = pairs("coords", coords)?;
        if triangles.len() % 3 != 0 || halfedges.len() != triangles.len() {
            return Err(Error::InvalidArgument {
                argument: "triangles",
                message: format!(
                    "{} triangle entries and {} halfedges: expected a multiple of 3 and equal lengths",
                    triangles.len(),
                    halfedges.len()
                ),
            });
        }
        check_ids("triangles", triangles, points.len())?;
        let l = self.layer_mut(layer)?;
        for e in 0..triangles.len() {
            if (halfedges[e] as i64) < e as i64 {
                let (a, b) = (triangles[e] as usize, triangles[next_halfedge(e)] as usize);
                l.items.push(Item { shape: Shape::segment(points[a], points[b]), style });
            }
        }
        Ok(())
    }

    /// Adds filled triangles, one colour each (`colors` has one `0xRRGGBBAA` per triangle, or a
    /// single colour for all).
    pub fn triangles(&mut self, layer: usize, coords: &[f64], triangles: &[u32], colors: &[u32]) -> Result<()> {
        let points = pairs("coords", coords)?;
        if triangles.len() % 3 != 0 {
            return Err(Error::InvalidArgument {
                argument: "triangles",
                message: format!("length {} is not a multiple of 3", triangles.len()),
            });
        }
        check_ids("triangles", triangles, points.len())?;
        let n = triangles.len() / 3;
        if colors.len() != n && colors.len() != 1 {
            return Err(Error::InvalidArgument {
                argument: "colors",
                message: format!("{} colours for {n} triangles: expected {n} or 1", colors.len()),
            });
        }
        let l = self.layer_mut(layer)?;
        for (t, tri) in triangles.chunks_exact(3).enumerate() {
            let color = Rgba::from_u32(colors[if colors.len() == 1 { 0 } else { t }]);
            let shape = Shape::Polygon(tri.iter().map(|&v| points[v as usize]).collect());
            l.items.push(Item { shape, style: Style::new(color) });
        }
        Ok(())
    }

    /// Adds circles: `circles` holds x, y, radius (world units) per circle.
    pub fn circles(&mut self, layer: usize, circles: &[f64], style: Style) -> Result<()> {
        if circles.len() % 3 != 0 {
            return Err(Error::InvalidArgument {
                argument: "circles",
                message: format!("length {} is not a multiple of 3 (x, y, r per circle)", circles.len()),
            });
        }
        let l = self.layer_mut(layer)?;
        l.items.extend(circles.chunks_exact(3).map(|c| Item { shape: Shape::Circle([c[0], c[1]], c[2]), style }));
        Ok(())
    }

    /// Adds polygons (Voronoi cells): polygon `i` has the corners `offsets[i]..offsets[i + 1]` of
    /// `coords`. `fill` fills them, `stroke` draws their sides; either may be absent.
    pub fn polygons(
        &mut self,
        layer: usize,
        coords: &[f64],
        offsets: &[u32],
        fill: Option<Style>,
        stroke: Option<Style>,
    ) -> Result<()> {
        let points = pairs("coords", coords)?;
        if offsets.windows(2).any(|w| w[0] > w[1]) || offsets.last().is_some_and(|&o| o as usize > points.len()) {
            return Err(Error::InvalidArgument {
                argument: "offsets",
                message: "offsets must be non-decreasing and at most the number of corners".into(),
            });
        }
        let l = self.layer_mut(layer)?;
        for w in offsets.windows(2) {
            let ring = &points[w[0] as usize..w[1] as usize];
            if ring.len() < 2 {
                continue;
            }
            if let Some(style) = fill {
                l.items.push(Item { shape: Shape::Polygon(ring.into()), style });
            }
            if let Some(style) = stroke {
                for k in 0..ring.len() {
                    l.items.push(Item { shape: Shape::segment(ring[k], ring[(k + 1) % ring.len()]), style });
                }
            }
        }
        Ok(())
    }

    /// Adds a polyline through `coords`, closed back to its start if `closed`.
    pub fn polyline(&mut self, layer: usize, coords: &[f64], closed: bool, style: Style) -> Result<()> {
        let points = pairs("coords", coords)?;
        let l = self.layer_mut(layer)?;
        for w in points.windows(2) {
            l.items.push(Item { shape: Shape::segment(w[0], w[1]), style });
        }
        if closed && points.len() > 2 {
            l.items.push(Item { shape: Shape::segment(points[points.len() - 1], points[0]), style });
        }
        Ok(())
    }

    /// Adds arrows: `coords` holds x0, y0, x1, y1 per arrow (pointing at x1, y1).
    pub fn arrows(&mut self, layer: usize, coords: &[f64], style: Style) -> Result<()> {
        if coords.len() % 4 != 0 {
            return Err(Error::InvalidArgument {
                argument: "coords",
                message: format!("length {} is not a multiple of 4 (x0, y0, x1, y1 per arrow)", coords.len()),
            });
        }
        let l = self.layer_mut(layer)?;
        l.items.extend(coords.chunks_exact(4).map(|c| Item { shape: Shape::Arrow([c[0], c[1]], [c[2], c[3]]), style }));
        Ok(())
    }

    /// The device-pixel box an item may touch.
    fn device_box(v: &View, item: &Item) -> Clip {
        let dpr = v.dpr as f32;
        let line = 0.5 * item.style.width * dpr + 1.5;
        let boxed = |points: &[[f64; 2]], pad: f32| {
            let (mut x0, mut y0, mut x1, mut y1) = (f32::INFINITY, f32::INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY);
            for p in points {
                let [x, y] = v.to_device(*p);
                x0 = x0.min(x);
                y0 = y0.min(y);
                x1 = x1.max(x);
                y1 = y1.max(y);
            }
            Clip::around(x0 - pad, y0 - pad, x1 + pad, y1 + pad)
        };
        match &item.shape {
            Shape::Segment(a, b) => boxed(&[*a, *b], line),
            Shape::Disc(c) => boxed(&[*c], item.style.radius * dpr + 1.5),
            Shape::Circle(c, r) => boxed(&[*c], (*r * v.device_scale()) as f32 + line),
            Shape::Polygon(points) => boxed(points, 1.5),
            Shape::Arrow(a, b) => boxed(&[*a, *b], line + head_length(item.style.width) * dpr),
        }
    }

    /// Draws what changed since the last frame and returns the device-pixel rectangle that was
    /// redrawn (empty when nothing changed; the smallest rectangle around the redrawn regions, when
    /// there are several). The first frame, and any frame after the view, the background or the
    /// size changed, is drawn in full.
    ///
    /// What changed is gathered on a grid of 32-pixel tiles: every item that appeared or went away
    /// marks the tiles its box covers, and the marked tiles are redrawn as a few rectangles (runs of
    /// tiles per tile row, merged down the rows). A dragged point whose Voronoi vertex flies to the
    /// far side of the canvas redraws two small regions, not the rectangle spanning both.
    pub fn render(&mut self) -> Clip {
        self.frame(false)
    }

    /// Draws a frame; `force` redraws every pixel.
    fn frame(&mut self, force: bool) -> Clip {
        let full = Clip::full(&self.pixmap);
        let state = (self.view, self.background);
        let same_state = self.drawn_state == Some(state);
        let redraw_all = force || !same_state;
        let mut dirty = DirtyTiles::new(full);
        if redraw_all {
            dirty.mark(&full);
        }
        // Per layer, (tile, hash, device box, item index) sorted by (tile, hash): the diff's input
        // and the drawing order. A layer untouched since the last frame, under the same view, keeps
        // its list (the static parts of a picture cost nothing to account for).
        let order = TileOrder::new(full);
        let view = self.view;
        let mut now: Vec<Vec<Entry>> = Vec::with_capacity(self.layers.len());
        for l in &mut self.layers {
            let unchanged = same_state && !l.changed;
            let mut any_change = false;
            let positional = if !unchanged && same_state && l.previous_valid {
                refilled(l, &view, &order, |b| {
                    if !redraw_all && l_visible_both(l) {
                        dirty.mark(b);
                        any_change = true;
                    }
                })
            } else {
                None
            };
            let compared = positional.is_some();
            let list = if unchanged {
                std::mem::take(&mut l.drawn)
            } else if let Some(list) = positional {
                list
            } else {
                let mut list: Vec<Entry> = l
                    .items
                    .iter()
                    .enumerate()
                    .map(|(i, item)| {
                        let b = Scene::device_box(&view, item);
                        (order.tile_of(&b), hash_item(item), b, i as u32)
                    })
                    .collect();
                order.sort(&mut list);
                list
            };
            if !redraw_all {
                let shown_before = l.drawn_visible;
                if l.visible != shown_before {
                    // Appearing: what it shows now; disappearing: what it showed (the same list
                    // when its items are untouched, `drawn` having been taken).
                    let shown = if l.visible || unchanged { &list } else { &l.drawn };
                    shown.iter().for_each(|e| dirty.mark(&e.2));
                } else if l.visible && l.changed && !compared {
                    diff_boxes(&l.drawn, &list, |b| {
                        dirty.mark(b);
                        any_change = true;
                    });
                }
            }
            // tiny-skia's coverage of a pixel depends slightly on the whole path it fills (one
            // path per colour), not only on the polygons over the pixel: when a layer with fills
            // changes, everything its fills cover, before and after, is redrawn.
            let fills = if unchanged {
                l.drawn_fills
            } else {
                list.iter()
                    .filter(|e| matches!(l.items[e.3 as usize].shape, Shape::Polygon(_)))
                    .fold(Clip::EMPTY, |d, e| d.union(&e.2))
            };
            if any_change {
                dirty.mark(&fills);
                dirty.mark(&l.drawn_fills);
            }
            l.drawn_fills = fills;
            now.push(list);
        }
        let regions = dirty.regions();
        self.draw_regions(&regions, &dirty, &now);
        for (l, list) in self.layers.iter_mut().zip(now) {
            l.drawn = list;
            l.drawn_visible = l.visible;
            l.changed = false;
            l.previous_valid = false;
        }
        self.drawn_state = Some(state);
        let union = regions.iter().fold(Clip::EMPTY, |d, r| d.union(r));
        self.regions = regions;
        union
    }

    /// The disjoint rectangles the last [`render`](Self::render) redrew (their bounding rectangle
    /// is what it returned): what a canvas needs copied.
    pub fn regions(&self) -> &[Clip] {
        &self.regions
    }

    /// Redraws the whole canvas now (what a frame costs without dirty regions; for benchmarks).
    pub fn render_full(&mut self) -> Clip {
        self.frame(true)
    }

    /// Redraws the disjoint `regions` (of `tiles`' grid): every item touching one is drawn clipped
    /// to each region it touches, in the drawing order, so each pixel sees exactly the items a full
    /// redraw blends into it, in the same order.
    fn draw_regions(&mut self, regions: &[Clip], tiles: &DirtyTiles, order: &[Vec<Entry>]) {
        if regions.is_empty() {
            return;
        }
        for r in regions {
            raster::fill_rect(&mut self.pixmap, *r, self.background);
        }
        let dpr = self.view.dpr as f32;
        let full = Clip::full(&self.pixmap);
        let whole = regions.len() == 1 && regions[0] == full;
        // The region each tile belongs to, and the regions a box touches.
        let mut owner = vec![u32::MAX; tiles.cols * tiles.rows];
        if !whole {
            for (k, r) in regions.iter().enumerate() {
                let (c0, c1, r0, r1) = tiles.span(r);
                for row in r0..r1 {
                    owner[row * tiles.cols + c0..row * tiles.cols + c1].fill(k as u32);
                }
            }
        }
        let touched = |b: &Clip, out: &mut Vec<u32>| {
            out.clear();
            if whole {
                if !b.intersect(&full).is_empty() {
                    out.push(0);
                }
                return;
            }
            let (c0, c1, r0, r1) = tiles.span(b);
            for row in r0..r1 {
                for &o in &owner[row * tiles.cols + c0..row * tiles.cols + c1] {
                    if o != u32::MAX && !out.contains(&o) && !b.intersect(&regions[o as usize]).is_empty() {
                        out.push(o);
                    }
                }
            }
        };
        // tiny-skia draws fills and arrow heads; a mask keeps them inside the regions. It is as
        // large as the canvas, so it is made only when the regions have something to fill; a full
        // redraw uses one too, since tiny-skia's masked pipeline rounds differently from its plain
        // one and a partial frame must be the full frame.
        let mut hit = Vec::new();
        let mut needs_mask = false;
        {
            'layers: for (l, list) in self.layers.iter().zip(order) {
                if !l.visible {
                    continue;
                }
                for e in list {
                    if matches!(l.items[e.3 as usize].shape, Shape::Polygon(_) | Shape::Arrow(..)) {
                        touched(&e.2, &mut hit);
                        if !hit.is_empty() {
                            needs_mask = true;
                            break 'layers;
                        }
                    }
                }
            }
        }
        let mask = if needs_mask { rect_mask(&self.pixmap, regions) } else { None };
        let view = self.view;
        for (l, list) in self.layers.iter().zip(order) {
            if !l.visible {
                continue;
            }
            // The items touching a region, with the regions they touch (`hits[from..to]`).
            let mut visible: Vec<(&Item, usize, usize)> = Vec::new();
            let mut hits: Vec<u32> = Vec::new();
            for e in list {
                touched(&e.2, &mut hit);
                if !hit.is_empty() {
                    visible.push((&l.items[e.3 as usize], hits.len(), hits.len() + hit.len()));
                    hits.extend_from_slice(&hit);
                }
            }
            // Fills, grouped by colour into one path each. A colour with a polygon in a region has
            // all its polygons in the path, not only those touching a region: tiny-skia's coverage
            // of a pixel depends a little on the rest of the path (the fuzzer found pixels one
            // level apart), and a region must get the full frame's pixels.
            let mut colors: Vec<Rgba> = Vec::new();
            for (item, ..) in &visible {
                if matches!(item.shape, Shape::Polygon(_)) && !colors.contains(&item.style.color) {
                    colors.push(item.style.color);
                }
            }
            let mut fills: Vec<(Rgba, PathBuilder)> = Vec::new();
            let polygons: &[Entry] = if colors.is_empty() { &[] } else { list };
            for item in polygons.iter().map(|e| &l.items[e.3 as usize]) {
                if !colors.contains(&item.style.color) {
                    continue;
                }
                if let Shape::Polygon(points) = &item.shape {
                    // A corner off every number (NaN, or beyond f32 on the device) draws nothing, as
                    // for the other shapes; tiny-skia would take it into its edge list.
                    if !points.iter().all(|p| view.to_device(*p).iter().all(|v| v.is_finite())) {
                        continue;
                    }
                    let slot = match fills.iter().position(|(c, _)| *c == item.style.color) {
                        Some(i) => i,
                        None => {
                            fills.push((item.style.color, PathBuilder::new()));
                            fills.len() - 1
                        }
                    };
                    let pb = &mut fills[slot].1;
                    for (k, p) in points.iter().enumerate() {
                        let [x, y] = view.to_device(*p);
                        if k == 0 {
                            pb.move_to(x, y);
                        } else {
                            pb.line_to(x, y);
                        }
                    }
                    pb.close();
                }
            }
            for (color, pb) in fills {
                if let Some(path) = pb.finish() {
                    let mut paint = Paint::default();
                    paint.set_color(color.to_skia());
                    paint.anti_alias = true;
                    self.pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), mask.as_ref());
                }
            }
            // Lines, circles and arrows, in order.
            for &(item, from, to) in &visible {
                let s = &item.style;
                let clips = hits[from..to].iter().map(|&k| regions[k as usize]);
                match &item.shape {
                    Shape::Segment(a, b) => {
                        let (a, b) = (view.to_device(*a), view.to_device(*b));
                        for clip in clips {
                            raster::segment(&mut self.pixmap, clip, a, b, s.width * dpr, s.color);
                        }
                    }
                    Shape::Circle(c, r) => {
                        let [x, y] = view.to_device(*c);
                        let r = (*r * view.device_scale()) as f32;
                        for clip in clips {
                            raster::ring(&mut self.pixmap, clip, x, y, r, s.width * dpr, s.color);
                        }
                    }
                    Shape::Arrow(a, b) => draw_arrow(
                        &mut self.pixmap,
                        &clips.collect::<Vec<_>>(),
                        mask.as_ref(),
                        view.to_device(*a),
                        view.to_device(*b),
                        s,
                        dpr,
                    ),
                    Shape::Disc(_) | Shape::Polygon(_) => {}
                }
            }
            // Points on top.
            for &(item, from, to) in &visible {
                if let Shape::Disc(c) = &item.shape {
                    let [x, y] = view.to_device(*c);
                    for &k in &hits[from..to] {
                        raster::disc(
                            &mut self.pixmap,
                            regions[k as usize],
                            x,
                            y,
                            item.style.radius * dpr,
                            item.style.color,
                        );
                    }
                }
            }
        }
    }

    /// The pixmap (premultiplied RGBA).
    pub fn pixmap(&self) -> &Pixmap {
        &self.pixmap
    }

    /// Width in device pixels.
    pub fn width(&self) -> u32 {
        self.pixmap.width()
    }

    /// Height in device pixels.
    pub fn height(&self) -> u32 {
        self.pixmap.height()
    }

    /// The pixels of a rectangle as straight (not premultiplied) RGBA rows, what a canvas
    /// `ImageData` takes. The rectangle is clipped to the canvas.
    pub fn straight_rgba(&self, rect: Clip) -> Vec<u8> {
        let rect = rect.intersect(&Clip::full(&self.pixmap));
        if rect.is_empty() {
            return Vec::new();
        }
        let stride = self.pixmap.width() as usize;
        let data = self.pixmap.data();
        let mut out = Vec::with_capacity(((rect.x1 - rect.x0) * (rect.y1 - rect.y0) * 4) as usize);
        for y in rect.y0..rect.y1 {
            let row = &data[4 * (y as usize * stride + rect.x0 as usize)..4 * (y as usize * stride + rect.x1 as usize)];
            out.extend_from_slice(row);
        }
        demultiply(&mut out);
        out
    }

    /// The whole canvas as a PNG file.
    pub fn png(&self) -> Result<Vec<u8>> {
        self.pixmap.encode_png().map_err(|e| Error::InvalidArgument { argument: "png", message: e.to_string() })
    }
}

/// Turns premultiplied RGBA into straight RGBA in place; opaque pixels (the common case on an
/// opaque background) are left as they are.
pub fn demultiply(rgba: &mut [u8]) {
    for px in rgba.chunks_exact_mut(4) {
        let a = px[3];
        if a != 255 && a != 0 {
            let f = 255.0 / a as f32;
            for c in &mut px[..3] {
                *c = ((*c as f32 * f) + 0.5).min(255.0) as u8;
            }
        }
    }
}

fn new_pixmap(width: u32, height: u32) -> Result<Pixmap> {
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(Error::InvalidArgument {
            argument: "size",
            message: format!("{width} x {height} device pixels: each side must be between 1 and {MAX_SIDE}"),
        });
    }
    Pixmap::new(width, height).ok_or_else(|| Error::InvalidArgument {
        argument: "size",
        message: format!("cannot allocate {width} x {height} pixels"),
    })
}

fn pairs(argument: &'static str, coords: &[f64]) -> Result<Vec<[f64; 2]>> {
    if coords.len() % 2 != 0 {
        return Err(Error::OddLength { argument, len: coords.len(), dim: 2 });
    }
    Ok(coords.chunks_exact(2).map(|c| [c[0], c[1]]).collect())
}

fn check_ids(argument: &'static str, ids: &[u32], n: usize) -> Result<()> {
    match ids.iter().position(|&i| i as usize >= n) {
        Some(k) => Err(Error::InvalidArgument {
            argument,
            message: format!("{argument}[{k}] = {} is not a point id (there are {n} points)", ids[k]),
        }),
        None => Ok(()),
    }
}

/// (tile, hash, device box, item index): one item as a frame sees it.
type Entry = (u64, u64, Clip, u32);

/// The first key of the drawing order: the 16-pixel tile (row-major) an item's box starts in,
/// tiles off the canvas clamped to a border of tiles around it (any order fixed by the content
/// serves; this one keeps the keys few, so that items sort by counting them into their tiles, and
/// the tiles small, so that few items share one and need sorting by hash).
struct TileOrder {
    cols: i32,
    rows: i32,
}

/// The side of a drawing-order tile, in device pixels.
const ORDER_TILE: i32 = 16;

impl TileOrder {
    fn new(canvas: Clip) -> TileOrder {
        TileOrder {
            cols: (canvas.x1 + ORDER_TILE - 1) / ORDER_TILE + 2,
            rows: (canvas.y1 + ORDER_TILE - 1) / ORDER_TILE + 2,
        }
    }

    fn tile_of(&self, b: &Clip) -> u64 {
        let t = |v: i32, n: i32| (v.div_euclid(ORDER_TILE) + 1).clamp(0, n - 1);
        (t(b.y0, self.rows) * self.cols + t(b.x0, self.cols)) as u64
    }

    /// Sorts by (tile, hash): a counting sort into the tiles, then each tile's few items by hash.
    fn sort(&self, list: &mut Vec<Entry>) {
        let tiles = (self.cols * self.rows) as usize;
        let mut start = vec![0u32; tiles + 1];
        for e in list.iter() {
            start[e.0 as usize + 1] += 1;
        }
        for k in 0..tiles {
            start[k + 1] += start[k];
        }
        // The permutation, then the entries in its order (no placeholder entries to write first).
        let mut at = start.clone();
        let mut perm = vec![0u32; list.len()];
        for (i, e) in list.iter().enumerate() {
            let slot = &mut at[e.0 as usize];
            perm[*slot as usize] = i as u32;
            *slot += 1;
        }
        for k in 0..tiles {
            let run = &mut perm[start[k] as usize..start[k + 1] as usize];
            if run.len() > 1 {
                run.sort_unstable_by_key(|&i| list[i as usize].1);
            }
        }
        *list = perm.iter().map(|&i| list[i as usize]).collect();
    }
}

/// Whether a layer is shown now and was shown in the last frame (its changes then need drawing;
/// a layer appearing or disappearing is redrawn whole).
fn l_visible_both(l: &Layer) -> bool {
    l.visible && l.drawn_visible
}

/// The drawing list of a layer refilled since the last frame, from the last frame's list, when its
/// items are the drawn ones (`previous`) with a few replaced at the same positions: the entries of
/// the unchanged items are kept, those of the replaced ones derived afresh and merged in, and
/// `changed` gets the boxes of the entries that differ between the replaced ones' old and new
/// entries. None (nothing called) when the counts differ or more than one item in eight changed:
/// then the whole list is derived again.
fn refilled(l: &Layer, view: &View, order: &TileOrder, changed: impl FnMut(&Clip)) -> Option<Vec<Entry>> {
    let n = l.items.len();
    if l.previous.len() != n || l.drawn.len() != n {
        return None;
    }
    let mut replaced = Vec::new();
    for (i, (a, b)) in l.items.iter().zip(&l.previous).enumerate() {
        if a != b {
            replaced.push(i as u32);
            if replaced.len() * 8 > n {
                return None;
            }
        }
    }
    if replaced.is_empty() {
        return Some(l.drawn.clone());
    }
    let mut is_replaced = vec![false; n];
    for &i in &replaced {
        is_replaced[i as usize] = true;
    }
    let mut fresh: Vec<Entry> = replaced
        .iter()
        .map(|&i| {
            let item = &l.items[i as usize];
            let b = Scene::device_box(view, item);
            (order.tile_of(&b), hash_item(item), b, i)
        })
        .collect();
    fresh.sort_unstable_by_key(|e| (e.0, e.1));
    let mut list = Vec::with_capacity(n);
    let mut gone = Vec::with_capacity(replaced.len());
    let mut f = fresh.iter().peekable();
    for e in &l.drawn {
        if is_replaced[e.3 as usize] {
            gone.push(*e);
            continue;
        }
        while let Some(x) = f.next_if(|x| (x.0, x.1) < (e.0, e.1)) {
            list.push(*x);
        }
        list.push(*e);
    }
    list.extend(f);
    // Items that only moved to other positions (a list shifted by one insertion) are no change:
    // the old and new entries of the replaced positions are compared as multisets, as a full diff
    // would.
    diff_boxes(&gone, &fresh, changed);
    Some(list)
}

/// Calls `changed` with the box of every entry present in one sorted list and not the other (a
/// multiset difference by tile and hash).
fn diff_boxes(old: &[Entry], new: &[Entry], mut changed: impl FnMut(&Clip)) {
    let (mut i, mut j) = (0, 0);
    while i < old.len() || j < new.len() {
        let (ko, kn) = (old.get(i).map(|e| (e.0, e.1)), new.get(j).map(|e| (e.0, e.1)));
        match (ko, kn) {
            (Some(a), Some(b)) if a == b => {
                i += 1;
                j += 1;
            }
            (Some(a), Some(b)) if a < b => {
                changed(&old[i].2);
                i += 1;
            }
            (Some(_), None) => {
                changed(&old[i].2);
                i += 1;
            }
            _ => {
                changed(&new[j].2);
                j += 1;
            }
        }
    }
}

/// The side of a dirty tile, in device pixels.
const DIRTY_TILE: i32 = 32;
/// More regions than this are redrawn as their bounding rectangle (each is a copy to the canvas).
const MAX_REGIONS: usize = 64;

/// The tiles of the canvas that must be redrawn.
struct DirtyTiles {
    canvas: Clip,
    cols: usize,
    rows: usize,
    marked: Vec<bool>,
}

impl DirtyTiles {
    fn new(canvas: Clip) -> DirtyTiles {
        let cols = ((canvas.x1 + DIRTY_TILE - 1) / DIRTY_TILE) as usize;
        let rows = ((canvas.y1 + DIRTY_TILE - 1) / DIRTY_TILE) as usize;
        DirtyTiles { canvas, cols, rows, marked: vec![false; cols * rows] }
    }

    /// The tile columns `c0..c1` and rows `r0..r1` a box touches on the canvas (empty ranges when
    /// it is off the canvas).
    fn span(&self, b: &Clip) -> (usize, usize, usize, usize) {
        let b = b.intersect(&self.canvas);
        if b.is_empty() {
            return (0, 0, 0, 0);
        }
        let t = |v: i32| (v / DIRTY_TILE) as usize;
        (t(b.x0), t(b.x1 - 1) + 1, t(b.y0), t(b.y1 - 1) + 1)
    }

    /// Marks the tiles a box touches (the part on the canvas).
    fn mark(&mut self, b: &Clip) {
        let (c0, c1, r0, r1) = self.span(b);
        for r in r0..r1 {
            self.marked[r * self.cols + c0..r * self.cols + c1].fill(true);
        }
    }

    /// Disjoint rectangles covering the marked tiles: the runs of marked tiles of each row, a run
    /// continuing the same run of the row above extending its rectangle; their bounding rectangle
    /// when there would be more than [`MAX_REGIONS`].
    fn regions(&self) -> Vec<Clip> {
        // (first column, end column, first row): rectangles still open at the previous row.
        let mut open: Vec<(usize, usize, usize)> = Vec::new();
        let mut done: Vec<(usize, usize, usize, usize)> = Vec::new();
        for r in 0..self.rows {
            let row = &self.marked[r * self.cols..(r + 1) * self.cols];
            let mut runs = Vec::new();
            let mut c = 0;
            while c < self.cols {
                if row[c] {
                    let start = c;
                    while c < self.cols && row[c] {
                        c += 1;
                    }
                    runs.push((start, c));
                } else {
                    c += 1;
                }
            }
            let mut next = Vec::with_capacity(runs.len());
            for &(c0, c1, r0) in &open {
                if runs.contains(&(c0, c1)) {
                    next.push((c0, c1, r0));
                } else {
                    done.push((c0, c1, r0, r));
                }
            }
            for &(c0, c1) in &runs {
                if !next.iter().any(|&(a, b, _)| (a, b) == (c0, c1)) {
                    next.push((c0, c1, r));
                }
            }
            open = next;
        }
        done.extend(open.into_iter().map(|(c0, c1, r0)| (c0, c1, r0, self.rows)));
        let px = |c: usize| c as i32 * DIRTY_TILE;
        let regions: Vec<Clip> = done
            .into_iter()
            .map(|(c0, c1, r0, r1)| Clip { x0: px(c0), y0: px(r0), x1: px(c1), y1: px(r1) }.intersect(&self.canvas))
            .collect();
        if regions.len() > MAX_REGIONS {
            vec![regions.iter().fold(Clip::EMPTY, |d, r| d.union(r))]
        } else {
            regions
        }
    }
}

/// A mask letting tiny-skia draw only inside the regions (None only if allocation fails, in which
/// case fills are drawn unclipped: a cosmetic fault, never a panic).
fn rect_mask(pixmap: &Pixmap, regions: &[Clip]) -> Option<Mask> {
    let (w, h) = (pixmap.width(), pixmap.height());
    let mut mask = Mask::new(w, h)?;
    let data = mask.data_mut();
    for clip in regions {
        for y in clip.y0..clip.y1 {
            let row = y as usize * w as usize;
            data[row + clip.x0 as usize..row + clip.x1 as usize].fill(255);
        }
    }
    Some(mask)
}

/// An arrow: its shaft clipped to each of `clips`, its head (a tiny-skia fill) once through `mask`.
fn draw_arrow(
    pixmap: &mut Pixmap,
    clips: &[Clip],
    mask: Option<&Mask>,
    a: [f32; 2],
    b: [f32; 2],
    style: &Style,
    dpr: f32,
) {
    if !a.iter().chain(&b).all(|v| v.is_finite()) {
        return;
    }
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    if len.is_nan() || len <= 0.0 {
        return;
    }
    let head = (head_length(style.width) * dpr).min(0.5 * len);
    let (ux, uy) = (dx / len, dy / len);
    let base = [b[0] - ux * head, b[1] - uy * head];
    for &clip in clips {
        raster::segment(pixmap, clip, a, base, style.width * dpr, style.color);
    }
    let half = 0.45 * head;
    let mut pb = PathBuilder::new();
    pb.move_to(b[0], b[1]);
    pb.line_to(base[0] - uy * half, base[1] + ux * half);
    pb.line_to(base[0] + uy * half, base[1] - ux * half);
    pb.close();
    if let Some(path) = pb.finish() {
        let mut paint = Paint::default();
        paint.set_color(style.color.to_skia());
        paint.anti_alias = true;
        pixmap.fill_path(&path, &paint, FillRule::Winding, Transform::identity(), mask);
    }
}
