//! Bindings of crustmesh-render's 3D view: a `Scene3d` of items, the orbit `Camera3d` and the
//! `Renderer3d` in one object; the page adds items from whole typed arrays, moves the camera with
//! the pointer, and copies each frame's straight RGBA into its canvas.

use crate::js_error;
use crustmesh_render::view3d::{BackFaces, Camera3d, Renderer3d, Scene3d, SurfaceStyle, TetStyle};
use crustmesh_render::{Rgba, Style};
use wasm_bindgen::prelude::*;

/// A 3D scene with its camera and renderer, held in wasm memory.
#[wasm_bindgen]
pub struct RawView3d {
    scene: Scene3d,
    camera: Camera3d,
    renderer: Renderer3d,
    width: u32,
    height: u32,
}

fn style(color: u32, width: f32, radius: f32) -> Result<Style, JsError> {
    Style::checked(color, width, radius).map_err(|e| JsError::new(&e))
}

/// `0` means none for optional colours.
fn optional(color: u32) -> Option<Rgba> {
    (color != 0).then(|| Rgba::from_u32(color))
}

gets!(getter RawView3d {
    /// Width in device pixels.
    width width: u32;
    /// Height in device pixels.
    height height: u32;
});

#[wasm_bindgen]
impl RawView3d {
    /// A view for a canvas of `width` x `height` device pixels.
    #[wasm_bindgen(constructor)]
    pub fn new(width: u32, height: u32) -> RawView3d {
        RawView3d { scene: Scene3d::new(), camera: Camera3d::default(), renderer: Renderer3d::new(), width, height }
    }

    /// Changes the canvas size in device pixels (checked when rendering).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.width = width;
        self.height = height;
    }

    /// Removes every item.
    pub fn clear(&mut self) {
        self.scene.clear();
    }

    /// Shows or hides an item.
    #[wasm_bindgen(js_name = setVisible)]
    pub fn set_visible(&mut self, item: usize, visible: bool) -> Result<(), JsError> {
        self.scene.set_visible(item, visible).map_err(js_error)
    }

    /// Points as discs; returns the item id.
    pub fn points(&mut self, coords: &[f64], color: u32, radius: f32) -> Result<usize, JsError> {
        self.scene.points(coords, style(color, 0.0, radius)?).map_err(js_error)
    }

    /// Segments between points (pairs of ids); returns the item id.
    pub fn segments(&mut self, coords: &[f64], ids: &[u32], color: u32, width: f32) -> Result<usize, JsError> {
        self.scene.segments(coords, ids, style(color, width, 0.0)?).map_err(js_error)
    }

    /// Segments from each origin along its direction times `scale`; returns the item id.
    pub fn vectors(
        &mut self,
        origins: &[f64],
        directions: &[f64],
        scale: f64,
        color: u32,
        width: f32,
    ) -> Result<usize, JsError> {
        if !scale.is_finite() {
            return Err(JsError::new(&format!("scale: {scale} is not a finite number")));
        }
        self.scene.vectors(origins, directions, scale, style(color, width, 0.0)?).map_err(js_error)
    }

    /// A shaded surface: one colour per triangle or none (`color` then), back faces by
    /// `back_mode` (0: lit like the front, 1: in `back`, 2: hidden), edges in `wire` (0: none) of
    /// `wire_width` pixels.
    #[allow(clippy::too_many_arguments)]
    pub fn surface(
        &mut self,
        vertices: &[f64],
        triangles: &[u32],
        colors: &[u32],
        color: u32,
        back_mode: u8,
        back: u32,
        wire: u32,
        wire_width: f32,
    ) -> Result<usize, JsError> {
        let wireframe = optional(wire).map(|c| style(c.to_u32(), wire_width, 0.0)).transpose()?;
        let back = match back_mode {
            0 => BackFaces::LikeFront,
            1 => BackFaces::Color(Rgba::from_u32(back)),
            2 => BackFaces::Hidden,
            m => return Err(JsError::new(&format!("back: mode {m} is not 0, 1 or 2"))),
        };
        let s = SurfaceStyle { color: Rgba::from_u32(color), back, wireframe };
        self.scene.surface(vertices, triangles, colors, s).map_err(js_error)
    }

    /// Tetrahedra, exploded by `explode` (0..1), one colour each or none (`color` then; alpha 0
    /// hides one), edges in `wire` (0: none).
    #[allow(clippy::too_many_arguments)]
    pub fn tetrahedra(
        &mut self,
        vertices: &[f64],
        tetrahedra: &[u32],
        colors: &[u32],
        color: u32,
        explode: f64,
        wire: u32,
        wire_width: f32,
    ) -> Result<usize, JsError> {
        if !explode.is_finite() {
            return Err(JsError::new(&format!("explode: {explode} is not a finite number")));
        }
        let wireframe = optional(wire).map(|c| style(c.to_u32(), wire_width, 0.0)).transpose()?;
        let s = TetStyle { color: Rgba::from_u32(color), explode, wireframe };
        self.scene.tetrahedra(vertices, tetrahedra, colors, s).map_err(js_error)
    }

    /// Frames the visible items (keeping the direction and the lens); false when there is nothing.
    pub fn fit(&mut self) -> bool {
        match self.scene.bounds() {
            Some((min, max)) => {
                self.camera.frame(min, max);
                true
            }
            None => false,
        }
    }

    /// Rotates for a drag of (dx, dy) CSS-independent pixels.
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        self.camera.orbit(dx, dy);
    }

    /// Zooms for a wheel `deltaY`.
    pub fn zoom(&mut self, delta: f64) {
        self.camera.zoom(delta);
    }

    /// Pans for a drag of (dx, dy) device pixels.
    pub fn pan(&mut self, dx: f64, dy: f64) {
        self.camera.pan(dx, dy, self.width.max(1), self.height.max(1));
    }

    /// The camera: target x, y, z, yaw, pitch, distance, fov (0: orthographic), ortho size.
    #[wasm_bindgen(js_name = getCamera)]
    pub fn get_camera(&self) -> Vec<f64> {
        self.camera.to_numbers()
    }

    /// Sets the camera from the eight numbers of `getCamera`.
    #[wasm_bindgen(js_name = setCamera)]
    pub fn set_camera(&mut self, v: &[f64]) -> Result<(), JsError> {
        self.camera = Camera3d::from_numbers(v).map_err(|e| JsError::new(&e))?;
        Ok(())
    }

    /// Background colour, 0xRRGGBBAA.
    #[wasm_bindgen(js_name = setBackground)]
    pub fn set_background(&mut self, color: u32) {
        self.renderer.set_background(Rgba::from_u32(color));
    }

    /// Draws a frame; the pixels are at `pixelsPtr()` (straight RGBA, `4 * width * height` bytes).
    pub fn render(&mut self) -> Result<(), JsError> {
        self.renderer.render(&self.scene, &self.camera, self.width, self.height).map(|_| ()).map_err(js_error)
    }

    /// Address of the last frame's pixels in wasm memory (valid until the next call).
    #[wasm_bindgen(js_name = pixelsPtr)]
    pub fn pixels_ptr(&self) -> usize {
        self.renderer.pixels().as_ptr() as usize
    }

    /// The last frame as a PNG file.
    pub fn png(&self) -> Result<Vec<u8>, JsError> {
        self.renderer.png().map_err(js_error)
    }
}
