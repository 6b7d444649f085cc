//! The view transform: world coordinates to device pixels, with pan, zoom and the device pixel
//! ratio (HiDPI screens).
//!
//! `device = ((x * scale + tx) * dpr, (±y * scale + ty) * dpr)`, the sign of y being `-` for a
//! y-up world (Triangle files, the Rust convention) and `+` for a y-down one (the page, whose world
//! unit is the CSS pixel of an unzoomed canvas).

/// World-to-device transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// CSS pixels per world unit.
    pub scale: f64,
    /// CSS-pixel offset of the world origin, x.
    pub tx: f64,
    /// CSS-pixel offset of the world origin, y.
    pub ty: f64,
    /// Whether world y points up (it is flipped on screen).
    pub y_up: bool,
    /// Device pixels per CSS pixel.
    pub dpr: f64,
}

impl Default for View {
    fn default() -> View {
        View { scale: 1.0, tx: 0.0, ty: 0.0, y_up: false, dpr: 1.0 }
    }
}

impl View {
    /// The view that fits the world box `[xmin, ymin, xmax, ymax]` into a `width` x `height` CSS
    /// pixel canvas with `margin` CSS pixels around it, keeping the aspect ratio.
    pub fn fit(bounds: [f64; 4], width: f64, height: f64, margin: f64, y_up: bool, dpr: f64) -> View {
        let [x0, y0, x1, y1] = bounds;
        let (w, h) = ((x1 - x0).max(f64::MIN_POSITIVE), (y1 - y0).max(f64::MIN_POSITIVE));
        let scale = ((width - 2.0 * margin) / w).min((height - 2.0 * margin) / h);
        let scale = if scale.is_finite() && scale > 0.0 { scale } else { 1.0 };
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let sy = if y_up { -1.0 } else { 1.0 };
        View { scale, tx: 0.5 * width - cx * scale, ty: 0.5 * height - sy * cy * scale, y_up, dpr }
    }

    /// Device pixel position of a world point.
    #[inline]
    pub fn to_device(&self, p: [f64; 2]) -> [f32; 2] {
        let sy = if self.y_up { -1.0 } else { 1.0 };
        [((p[0] * self.scale + self.tx) * self.dpr) as f32, ((sy * p[1] * self.scale + self.ty) * self.dpr) as f32]
    }

    /// Device pixels per world unit.
    pub fn device_scale(&self) -> f64 {
        self.scale * self.dpr
    }

    /// The world point under a CSS-pixel position (for pointer input).
    pub fn to_world(&self, css: [f64; 2]) -> [f64; 2] {
        let sy = if self.y_up { -1.0 } else { 1.0 };
        [(css[0] - self.tx) / self.scale, sy * (css[1] - self.ty) / self.scale]
    }
}
