//! The course's visual vocabulary: one palette, line widths and highlight states shared by every
//! lesson, so that "a Delaunay edge" or "a highlighted point" looks the same everywhere.
//!
//! The palette is Okabe and Ito's, chosen to stay distinguishable for colour-blind readers.

use crate::raster::Rgba;

/// Named colours of the course.
pub mod palette {
    use crate::raster::Rgba;
    /// Page background.
    pub const BACKGROUND: Rgba = Rgba::new(255, 255, 255, 255);
    /// Text-like ink, hull and boundaries.
    pub const INK: Rgba = Rgba::new(34, 34, 34, 255);
    /// Input points (vermillion).
    pub const POINT: Rgba = Rgba::new(213, 94, 0, 255);
    /// Delaunay edges (blue).
    pub const EDGE: Rgba = Rgba::new(0, 114, 178, 255);
    /// Voronoi cells and edges (bluish green).
    pub const VORONOI: Rgba = Rgba::new(0, 158, 115, 255);
    /// Circumcircles (orange).
    pub const CIRCLE: Rgba = Rgba::new(230, 159, 0, 255);
    /// The thing the lesson is pointing at (reddish purple).
    pub const HIGHLIGHT: Rgba = Rgba::new(204, 121, 167, 255);
    /// Context that should recede (grey).
    pub const MUTED: Rgba = Rgba::new(153, 153, 153, 255);
    /// A second accent (sky blue).
    pub const ACCENT: Rgba = Rgba::new(86, 180, 233, 255);
    /// A third accent (yellow).
    pub const YELLOW: Rgba = Rgba::new(240, 228, 66, 255);
}

/// How an element is emphasised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum State {
    /// As the style says.
    #[default]
    Normal,
    /// Pointed at: the highlight colour, thicker.
    Highlight,
    /// Receding: faded.
    Muted,
    /// Chosen by the user (dragged, selected): thicker and larger.
    Selected,
}

impl State {
    /// From the number the JS side sends (0 normal, 1 highlight, 2 muted, 3 selected).
    pub fn from_u8(v: u8) -> Option<State> {
        Some(match v {
            0 => State::Normal,
            1 => State::Highlight,
            2 => State::Muted,
            3 => State::Selected,
            _ => return None,
        })
    }
}

/// Colour and sizes of an element, in CSS pixels (the renderer multiplies by the device pixel
/// ratio).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Stroke or fill colour.
    pub color: Rgba,
    /// Line width.
    pub width: f32,
    /// Point radius.
    pub radius: f32,
}

impl Style {
    /// A style from a 0xRRGGBBAA colour and sizes given by a caller (the npm package): an error
    /// naming `width` or `radius` when one is not a non-negative number of pixels.
    pub fn checked(color: u32, width: f32, radius: f32) -> Result<Style, String> {
        for (name, v) in [("width", width), ("radius", radius)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name}: {v} is not a non-negative number of pixels"));
            }
        }
        Ok(Style { color: Rgba::from_u32(color), width, radius })
    }

    /// A style of the given colour with the default sizes (1 px lines, 3 px points).
    pub const fn new(color: Rgba) -> Style {
        Style { color, width: 1.0, radius: 3.0 }
    }
    /// Input points.
    pub const POINTS: Style = Style { color: palette::POINT, width: 1.0, radius: 3.0 };
    /// Delaunay edges.
    pub const EDGES: Style = Style { color: palette::EDGE, width: 1.0, radius: 3.0 };
    /// Voronoi edges.
    pub const VORONOI: Style = Style { color: palette::VORONOI, width: 1.25, radius: 3.0 };
    /// Circumcircles.
    pub const CIRCLES: Style = Style { color: Rgba::new(230, 159, 0, 150), width: 1.0, radius: 3.0 };

    /// The style as a state modifies it.
    pub fn with_state(self, state: State) -> Style {
        match state {
            State::Normal => self,
            State::Highlight => Style { color: palette::HIGHLIGHT, width: self.width * 2.0, radius: self.radius * 1.5 },
            State::Muted => Style { color: self.color.fade(0.3), ..self },
            State::Selected => Style { width: self.width * 2.0, radius: self.radius * 1.8, ..self },
        }
    }

    /// With another colour.
    pub fn color(self, color: Rgba) -> Style {
        Style { color, ..self }
    }
}

/// The colour map `name` ("viridis", the only one) at each value (clamped to [0, 1], NaN as 0), as
/// 0xRRGGBBAA with the alpha `round(255 alpha)`; an error naming `name` or `alpha` (in [0, 1]).
pub fn colormap(name: &str, values: &[f64], alpha: f64) -> Result<Vec<u32>, String> {
    if name != "viridis" {
        return Err(format!("name: {name:?}: expected \"viridis\""));
    }
    if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
        return Err(format!("alpha: {alpha}: expected a number in [0, 1]"));
    }
    let a = (255.0 * alpha).round() as u32;
    Ok(values.iter().map(|&t| (viridis(t).to_u32() & 0xffff_ff00) | a).collect())
}

/// A sequential colour map (viridis, sampled) for values in `[0, 1]`, colour-blind safe.
pub fn viridis(t: f64) -> Rgba {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 44, 122),
        (59, 81, 139),
        (44, 113, 142),
        (33, 144, 141),
        (39, 173, 129),
        (92, 200, 99),
        (170, 220, 50),
        (253, 231, 37),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let lerp = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    Rgba::new(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2), 255)
}
