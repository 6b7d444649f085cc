//! Bindings of crustmesh-render's `Scene`: the page fills layers from whole typed arrays and asks
//! for frames; pixels come back as straight RGBA of the redrawn rectangle only.

use crate::js_error;
use crustmesh_render::{Clip, Rgba, Scene, State, Style, View};
use wasm_bindgen::prelude::*;
use wasm_bindgen::Clamped;

/// A scene of layers, drawn by tiny-skia into a pixmap held in wasm memory.
#[wasm_bindgen]
pub struct RawScene {
    scene: Scene,
}

fn style(color: u32, width: f32, radius: f32, state: u8) -> Result<Style, JsError> {
    let state =
        State::from_u8(state).ok_or_else(|| JsError::new(&format!("state: {state} is not a highlight state (0-3)")))?;
    Ok(Style::checked(color, width, radius).map_err(|e| JsError::new(&e))?.with_state(state))
}

fn rect(c: Clip) -> Vec<i32> {
    if c.is_empty() {
        vec![0, 0, 0, 0]
    } else {
        vec![c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0]
    }
}

#[wasm_bindgen]
impl RawScene {
    /// A scene for a canvas of `width` x `height` device pixels.
    #[wasm_bindgen(constructor)]
    pub fn new(width: u32, height: u32) -> Result<RawScene, JsError> {
        Ok(RawScene { scene: Scene::new(width, height).map_err(js_error)? })
    }

    /// Changes the canvas size in device pixels.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), JsError> {
        self.scene.resize(width, height).map_err(js_error)
    }

    /// World to device: `((x * scale + tx) * dpr, (±y * scale + ty) * dpr)`.
    #[wasm_bindgen(js_name = setView)]
    pub fn set_view(&mut self, scale: f64, tx: f64, ty: f64, y_up: bool, dpr: f64) -> Result<(), JsError> {
        if !(scale.is_finite() && scale > 0.0 && tx.is_finite() && ty.is_finite() && dpr.is_finite() && dpr > 0.0) {
            return Err(JsError::new("view: scale and dpr must be positive and finite, tx and ty finite"));
        }
        self.scene.set_view(View { scale, tx, ty, y_up, dpr });
        Ok(())
    }

    /// Background colour, 0xRRGGBBAA.
    #[wasm_bindgen(js_name = setBackground)]
    pub fn set_background(&mut self, color: u32) {
        self.scene.set_background(Rgba::from_u32(color));
    }

    /// The index of a named layer (created on top if new).
    pub fn layer(&mut self, name: &str) -> usize {
        self.scene.layer(name)
    }

    /// Empties a layer.
    pub fn clear(&mut self, layer: usize) -> Result<(), JsError> {
        self.scene.clear(layer).map_err(js_error)
    }

    /// Shows or hides a layer.
    #[wasm_bindgen(js_name = setVisible)]
    pub fn set_visible(&mut self, layer: usize, visible: bool) -> Result<(), JsError> {
        self.scene.set_visible(layer, visible).map_err(js_error)
    }

    /// Points as discs.
    pub fn points(&mut self, layer: usize, coords: &[f64], color: u32, radius: f32, state: u8) -> Result<(), JsError> {
        self.scene.points(layer, coords, style(color, 1.0, radius, state)?).map_err(js_error)
    }

    /// Segments between points given by pairs of ids.
    pub fn segments(
        &mut self,
        layer: usize,
        coords: &[f64],
        ids: &[u32],
        color: u32,
        width: f32,
        state: u8,
    ) -> Result<(), JsError> {
        self.scene.segments(layer, coords, ids, style(color, width, 3.0, state)?).map_err(js_error)
    }

    /// Every edge of a triangulation once.
    #[wasm_bindgen(js_name = triangulationEdges)]
    #[allow(clippy::too_many_arguments)] // flat typed arguments: no object crosses the boundary
    pub fn triangulation_edges(
        &mut self,
        layer: usize,
        coords: &[f64],
        triangles: &[u32],
        halfedges: &[i32],
        color: u32,
        width: f32,
        state: u8,
    ) -> Result<(), JsError> {
        self.scene
            .triangulation_edges(layer, coords, triangles, halfedges, style(color, width, 3.0, state)?)
            .map_err(js_error)
    }

    /// Filled triangles, one colour each (or one for all).
    pub fn triangles(
        &mut self,
        layer: usize,
        coords: &[f64],
        triangles: &[u32],
        colors: &[u32],
    ) -> Result<(), JsError> {
        self.scene.triangles(layer, coords, triangles, colors).map_err(js_error)
    }

    /// Circles: x, y, radius per circle.
    pub fn circles(&mut self, layer: usize, circles: &[f64], color: u32, width: f32, state: u8) -> Result<(), JsError> {
        self.scene.circles(layer, circles, style(color, width, 3.0, state)?).map_err(js_error)
    }

    /// Polygons by offsets; `fill` / `stroke` of 0 mean none.
    pub fn polygons(
        &mut self,
        layer: usize,
        coords: &[f64],
        offsets: &[u32],
        fill: u32,
        stroke: u32,
        width: f32,
    ) -> Result<(), JsError> {
        let fill = (fill != 0).then(|| Style::new(Rgba::from_u32(fill)));
        let stroke = if stroke != 0 { Some(style(stroke, width, 3.0, 0)?) } else { None };
        self.scene.polygons(layer, coords, offsets, fill, stroke).map_err(js_error)
    }

    /// A polyline, closed or not.
    pub fn polyline(
        &mut self,
        layer: usize,
        coords: &[f64],
        closed: bool,
        color: u32,
        width: f32,
        state: u8,
    ) -> Result<(), JsError> {
        self.scene.polyline(layer, coords, closed, style(color, width, 3.0, state)?).map_err(js_error)
    }

    /// Arrows: x0, y0, x1, y1 per arrow.
    pub fn arrows(&mut self, layer: usize, coords: &[f64], color: u32, width: f32, state: u8) -> Result<(), JsError> {
        self.scene.arrows(layer, coords, style(color, width, 3.0, state)?).map_err(js_error)
    }

    /// Draws what changed; returns the redrawn rectangle `[x, y, width, height]` (all 0: none).
    pub fn render(&mut self) -> Vec<i32> {
        rect(self.scene.render())
    }

    /// The disjoint rectangles the last render redrew, x, y, width, height each.
    pub fn regions(&self) -> Vec<i32> {
        self.scene.regions().iter().flat_map(|&c| rect(c)).collect()
    }

    /// Redraws everything; returns the whole canvas rectangle.
    #[wasm_bindgen(js_name = renderFull)]
    pub fn render_full(&mut self) -> Vec<i32> {
        rect(self.scene.render_full())
    }

    /// Straight RGBA of a rectangle (clipped to the canvas), rows top to bottom: an `ImageData`'s
    /// data.
    pub fn rgba(&self, x: i32, y: i32, width: i32, height: i32) -> Clamped<Vec<u8>> {
        let clip = Clip { x0: x, y0: y, x1: x.saturating_add(width.max(0)), y1: y.saturating_add(height.max(0)) };
        Clamped(self.scene.straight_rgba(clip))
    }

    /// Where the pixmap's bytes start in the module's memory, for a zero-copy `ImageData` view (the
    /// bytes are straight RGBA when `opaque()`: on an opaque background nothing is translucent).
    #[wasm_bindgen(js_name = pixelsPtr)]
    pub fn pixels_ptr(&self) -> usize {
        self.scene.pixmap().data().as_ptr() as usize
    }

    /// True when the background is opaque, so the pixmap's premultiplied bytes equal straight RGBA.
    pub fn opaque(&self) -> bool {
        self.scene.is_opaque()
    }

    /// The canvas as a PNG file.
    pub fn png(&self) -> Result<Vec<u8>, JsError> {
        self.scene.png().map_err(js_error)
    }

    /// Width in device pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.scene.width()
    }

    /// Height in device pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.scene.height()
    }
}

/// The course palette as 0xRRGGBBAA: background, ink, point, edge, voronoi, circle, highlight,
/// muted, accent, yellow.
#[wasm_bindgen]
pub fn palette() -> Vec<u32> {
    use crustmesh_render::palette as p;
    [p::BACKGROUND, p::INK, p::POINT, p::EDGE, p::VORONOI, p::CIRCLE, p::HIGHLIGHT, p::MUTED, p::ACCENT, p::YELLOW]
        .iter()
        .map(|c| c.to_u32())
        .collect()
}
