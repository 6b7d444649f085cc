//! Anti-aliased rasterizers for the course's most numerous primitives, writing straight into a
//! tiny-skia pixmap's premultiplied pixels: thin segments (Delaunay and Voronoi edges), filled discs
//! (points) and rings (circumcircles).
//!
//! Why not tiny-skia's own stroker for these: a 1280x800 frame of 20k anti-aliased edges takes it
//! about 17 ms as hairlines and 100 ms at 1.5 px width natively (more in wasm), because every segment
//! goes through the general path pipeline. A segment, a disc and a ring have closed-form distance
//! functions, so their coverage can be computed per pixel directly, visiting only the pixels near
//! the shape. Coverage is the signed distance with a one-pixel linear ramp (`r + 0.5 - d`, clamped),
//! which matches tiny-skia's analytic coverage closely (`tests/raster.rs` compares them).
//! Everything else (polygon and triangle fills, arrow heads) is drawn by tiny-skia.

use tiny_skia::Pixmap;

/// A straight (not premultiplied) colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rgba {
    /// Red, 0-255.
    pub r: u8,
    /// Green, 0-255.
    pub g: u8,
    /// Blue, 0-255.
    pub b: u8,
    /// Alpha, 0-255.
    pub a: u8,
}

impl Rgba {
    /// A colour from its four channels.
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Rgba {
        Rgba { r, g, b, a }
    }

    /// From `0xRRGGBBAA`.
    pub const fn from_u32(v: u32) -> Rgba {
        Rgba::new((v >> 24) as u8, (v >> 16) as u8, (v >> 8) as u8, v as u8)
    }

    /// As `0xRRGGBBAA`.
    pub const fn to_u32(self) -> u32 {
        (self.r as u32) << 24 | (self.g as u32) << 16 | (self.b as u32) << 8 | self.a as u32
    }

    /// The same colour with its alpha multiplied by `k` (0..1).
    pub fn fade(self, k: f32) -> Rgba {
        Rgba { a: (self.a as f32 * k.clamp(0.0, 1.0)).round() as u8, ..self }
    }

    /// tiny-skia's colour type.
    pub fn to_skia(self) -> tiny_skia::Color {
        tiny_skia::Color::from_rgba8(self.r, self.g, self.b, self.a)
    }
}

/// A pixel rectangle `[x0, x1) x [y0, y1)`, the region a rasterizer may write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Clip {
    /// First column.
    pub x0: i32,
    /// First row.
    pub y0: i32,
    /// One past the last column.
    pub x1: i32,
    /// One past the last row.
    pub y1: i32,
}

impl Clip {
    /// The whole pixmap.
    pub fn full(pixmap: &Pixmap) -> Clip {
        Clip { x0: 0, y0: 0, x1: pixmap.width() as i32, y1: pixmap.height() as i32 }
    }

    /// True when no pixel is inside.
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    /// The intersection with another rectangle.
    pub fn intersect(&self, other: &Clip) -> Clip {
        Clip {
            x0: self.x0.max(other.x0),
            y0: self.y0.max(other.y0),
            x1: self.x1.min(other.x1),
            y1: self.y1.min(other.y1),
        }
    }

    /// The smallest rectangle containing both (an empty one is ignored).
    pub fn union(&self, other: &Clip) -> Clip {
        if self.is_empty() {
            return *other;
        }
        if other.is_empty() {
            return *self;
        }
        Clip {
            x0: self.x0.min(other.x0),
            y0: self.y0.min(other.y0),
            x1: self.x1.max(other.x1),
            y1: self.y1.max(other.y1),
        }
    }

    /// The pixels a float box `[x0, x1] x [y0, y1]` touches.
    pub fn around(x0: f32, y0: f32, x1: f32, y1: f32) -> Clip {
        // NaN clamps to the low end: such an item draws nothing anyway.
        let f = |v: f32| {
            if v.is_finite() {
                v.clamp(-1e9, 1e9)
            } else if v > 0.0 {
                1e9
            } else {
                -1e9
            }
        };
        Clip { x0: floor_i32(f(x0)), y0: floor_i32(f(y0)), x1: floor_i32(f(x1)) + 2, y1: floor_i32(f(y1)) + 2 }
    }

    /// An empty rectangle.
    pub const EMPTY: Clip = Clip { x0: 0, y0: 0, x1: 0, y1: 0 };
}

/// `floor` without a library call (x86-64's baseline has no rounding instruction; wasm does).
#[inline]
fn floor_i32(x: f32) -> i32 {
    let i = x as i32;
    if (i as f32) > x {
        i - 1
    } else {
        i
    }
}

/// A colour premultiplied once per primitive, blended per pixel with integer arithmetic.
#[derive(Clone, Copy)]
struct Ink {
    /// Premultiplied channels scaled by 256: r, g, b, a.
    c: [u32; 4],
    /// For an opaque ink: red and blue as the lanes of one word (`r | b << 16`), green and alpha
    /// likewise, so one pixel is blended as two 16-bit lanes at a time.
    rb: u32,
    ga: u32,
}

impl Ink {
    fn new(color: Rgba) -> Ink {
        let a = color.a as u32;
        // Opaque colours (most) are their own premultiplied form: no divisions per primitive.
        let pre = |v: u8| if a == 255 { v as u32 } else { (v as u32 * a + 127) / 255 };
        let c = [pre(color.r), pre(color.g), pre(color.b), a];
        Ink { c, rb: c[0] | c[2] << 16, ga: c[1] | c[3] << 16 }
    }

    /// Source-over at `coverage` (0..1) onto one premultiplied RGBA pixel.
    #[inline(always)]
    fn blend(&self, px: &mut [u8], coverage: f32) {
        self.blend_k(px, ((coverage * 256.0) as u32).min(256));
    }

    /// One row of [`hairline`]'s fast case: the interval starting at `lo` (fixed point), `len`
    /// long, at `span` (of 256) of full strength, on the row starting at pixel `base`, the ink
    /// opaque.
    #[inline(always)]
    fn hairline_cells(&self, pixels: &mut [u8], base: usize, minor: usize, lo: i64, len: i64, span: i64) {
        let [k0, k1, k2] = hairline_coverage(lo, len, span);
        let i = base + (lo >> FRAC) as usize * minor;
        self.blend_cell(cell(pixels, i), k0 as u32);
        self.blend_cell(cell(pixels, i + minor), k1 as u32);
        if k2 > 0 {
            self.blend_cell(cell(pixels, i + 2 * minor), k2 as u32);
        }
    }

    /// This opaque ink over the opaque pixel `d` (RGBA as a little-endian word) at coverage
    /// `k / 256`: per channel `d + (s - d) k / 256` rounded down, written as
    /// `(d (256 - k) + s k) / 256`, two channels per multiply (each lane stays below 2^16); alpha
    /// stays 255.
    #[inline(always)]
    fn over_opaque(&self, d: u32, k: u32) -> u32 {
        let keep = 256 - k;
        let rb = (((d & 0x00ff_00ff) * keep + self.rb * k) >> 8) & 0x00ff_00ff;
        let ga = (((d >> 8) & 0x00ff_00ff) * keep + self.ga * k) & 0xff00_ff00;
        rb | ga
    }

    /// `blend_k` of an opaque ink onto one pixel.
    #[inline(always)]
    fn blend_cell(&self, px: &mut [u8; 4], k: u32) {
        let d = u32::from_le_bytes(*px);
        if d >> 24 == 255 {
            *px = self.over_opaque(d, k).to_le_bytes();
        } else {
            self.blend_k(px, k);
        }
    }

    /// Source-over at coverage `k / 256` (`k` at most 256).
    #[inline(always)]
    fn blend_k(&self, px: &mut [u8], k: u32) {
        let d = u32::from_le_bytes([px[0], px[1], px[2], px[3]]);
        if self.c[3] == 255 && d >> 24 == 255 {
            px.copy_from_slice(&self.over_opaque(d, k).to_le_bytes());
            return;
        }
        if k == 0 {
            return;
        }
        let keep = 256 - ((self.c[3] * k + 128) >> 8);
        let mix = |i: usize, d: u8| ((self.c[i] * k + d as u32 * keep + 128) >> 8).min(255);
        let a = mix(3, px[3]);
        // Channels stay within alpha: a valid premultiplied pixel.
        px[0] = mix(0, px[0]).min(a) as u8;
        px[1] = mix(1, px[1]).min(a) as u8;
        px[2] = mix(2, px[2]).min(a) as u8;
        px[3] = a as u8;
    }
}

/// Draws the segment `from`-`to` (device pixels) of the given `width`, with butt ends.
///
/// Scanline area coverage: along the major axis (rows for steep segments, columns for shallow ones)
/// the segment covers, in each row, an interval of the minor axis `width / cos(angle)` long centred
/// on the line; each pixel gets the length of its overlap with that interval (a box filter across
/// the line), times the fraction of the row the segment spans (at its two ends). Per row this is an
/// increment and two or three pixels, which is what makes twenty thousand edges cheap. Lines thinner
/// than one pixel are drawn one pixel wide with their alpha scaled by the width, as tiny-skia
/// draws hairlines.
pub fn segment(pixmap: &mut Pixmap, clip: Clip, from: [f32; 2], to: [f32; 2], width: f32, color: Rgba) {
    let ([x0, y0], [x1, y1]) = (from, to);
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite())
        || color.a == 0
        || width.is_nan()
        || width <= 0.0
    {
        return;
    }
    let clip = clip.intersect(&Clip::full(pixmap));
    if clip.is_empty() {
        return;
    }
    let (w, fade) = if width < 1.0 { (1.0, width) } else { (width, 1.0) };
    let (dx, dy) = (x1 - x0, y1 - y0);
    let steep = dy.abs() >= dx.abs();
    // Work in (major, minor) coordinates, major increasing.
    let (a0, b0, a1, b1) = if steep { (y0, x0, y1, x1) } else { (x0, y0, x1, y1) };
    let (a0, b0, a1, b1) = if a0 <= a1 { (a0, b0, a1, b1) } else { (a1, b1, a0, b0) };
    let major_len = a1 - a0;
    let stride = pixmap.width() as usize;
    let pixels = pixmap.data_mut();
    if major_len < 1e-6 {
        // A dot (both ends in one place): a square of the line's width.
        let h = 0.5 * w;
        let ink = Ink::new(color.fade(fade));
        let b = Clip::around(x0 - h, y0 - h, x0 + h, y0 + h).intersect(&clip);
        for y in b.y0..b.y1 {
            for x in b.x0..b.x1 {
                let cov = overlap(x as f32, x0 - h, x0 + h) * overlap(y as f32, y0 - h, y0 + h);
                ink.blend(&mut pixels[4 * (y as usize * stride + x as usize)..][..4], cov);
            }
        }
        return;
    }
    if w == 1.0 {
        hairline(pixels, stride, clip, steep, [a0, b0, a1, b1], fade, Ink::new(color));
        return;
    }
    let slope = (b1 - b0) / major_len;
    let half = 0.5 * w * (1.0 + slope * slope).sqrt();
    let (lo_major, hi_major, lo_minor, hi_minor) =
        if steep { (clip.y0, clip.y1, clip.x0, clip.x1) } else { (clip.x0, clip.x1, clip.y0, clip.y1) };
    let first = floor_i32(a0).max(lo_major);
    let last = (floor_i32(a1) + 1).min(hi_major);
    let ink = Ink::new(color);
    // Byte offsets of one step along the major and the minor axis.
    let (step_major, step_minor) = if steep { (4 * stride, 4) } else { (4, 4 * stride) };
    let mut put = |m: i32, n: i32, coverage: f32| {
        if n >= lo_minor && n < hi_minor {
            let i = m as usize * step_major + n as usize * step_minor;
            ink.blend(&mut pixels[i..i + 4], coverage);
        }
    };
    // One row (column): the interval [lo, hi] of the minor axis, at `span` of full strength.
    let mut row = |m: i32, lo: f32, hi: f32, span: f32| {
        let (n0, n1) = (floor_i32(lo), floor_i32(hi));
        if n0 == n1 {
            put(m, n0, (hi - lo) * span);
        } else {
            // The pixel the interval starts in, those it covers fully, the one it ends in.
            put(m, n0, (n0 as f32 + 1.0 - lo) * span);
            for n in n0 + 1..n1 {
                put(m, n, span);
            }
            put(m, n1, (hi - n1 as f32) * span);
        }
    };
    // The two end rows cover part of their row; the rows between are whole. (The centre is computed
    // per row rather than accumulated, so that a clipped redraw computes exactly the same pixels.)
    let (end0, end1) = (floor_i32(a0), floor_i32(a1));
    let centre_at = |mf: f32| b0 + ((mf + 0.5).clamp(a0, a1) - a0) * slope;
    for m in [end0, end1] {
        if m < first || m >= last || (m == end1 && end1 == end0) {
            continue;
        }
        let mf = m as f32;
        let span = (a1.min(mf + 1.0) - a0.max(mf)).clamp(0.0, 1.0) * fade;
        let c = centre_at(mf);
        row(m, c - half, c + half, span);
    }
    let (inner0, inner1) = ((end0 + 1).max(first), end1.min(last));
    let start = b0 + (0.5 - a0) * slope;
    for m in inner0..inner1 {
        let c = start + m as f32 * slope;
        row(m, c - half, c + half, fade);
    }
}

/// Pixel `i` of RGBA bytes, as one 4-byte cell (a single load and store).
#[inline(always)]
fn cell(pixels: &mut [u8], i: usize) -> &mut [u8; 4] {
    let bytes: &mut [u8] = &mut pixels[4 * i..4 * i + 4];
    bytes.try_into().expect("four bytes")
}

/// Fraction bits of the hairline rasterizer's fixed-point minor coordinates.
const FRAC: u32 = 16;
const ONE: i64 = 1 << FRAC;

/// A one-pixel-wide segment (`segment`'s common case), in (major, minor) coordinates with the major
/// increasing, drawn as `segment` describes but with the rows in fixed point: each row's interval
/// starts at `lo(m) = lo(m0) + (m - m0) S` (16 fraction bits, the same for every row whatever the
/// clip, so a clipped redraw computes the same pixels) and is `len = sqrt(1 + slope^2)` long, between
/// 1 and 1.42 pixels, so it touches two or three pixels whose coverages are `1 - frac(lo)`,
/// `min(rest, 1)` and what remains. Integer arithmetic and no per-pixel branch but the clip test,
/// skipped when the whole segment is inside the clip: about half the work of the float rows.
fn hairline(pixels: &mut [u8], stride: usize, clip: Clip, steep: bool, seg: [f32; 4], fade: f32, ink: Ink) {
    let [a0, b0, a1, b1] = seg.map(f64::from);
    let slope = (b1 - b0) / (a1 - a0);
    let half = 0.5 * (1.0 + slope * slope).sqrt();
    let len = fixed(2.0 * half).max(ONE);
    let (lo_major, hi_major, lo_minor, hi_minor) =
        if steep { (clip.y0, clip.y1, clip.x0, clip.x1) } else { (clip.x0, clip.x1, clip.y0, clip.y1) };
    let (end0, end1) = (floor_i32(seg[0]), floor_i32(seg[2]));
    let (first, last) = (end0.max(lo_major), (end1 + 1).min(hi_major));
    if first >= last {
        return;
    }
    let (step_major, step_minor) = if steep { (4 * stride, 4) } else { (4, 4 * stride) };
    // Whether every row's pixels are inside the clip (with a pixel to spare for rounding).
    let (reach_lo, reach_hi) = (floor_i32((b0.min(b1) - half) as f32) - 1, floor_i32((b0.max(b1) + half) as f32) + 2);
    let inside = reach_lo >= lo_minor && reach_hi < hi_minor;
    let fade_k = fixed_span(fade as f64);
    let row = |pixels: &mut [u8], m: i32, lo: i64, span: i64| {
        let n0 = (lo >> FRAC) as i32;
        let ks = hairline_coverage(lo, len, span);
        let base = m as usize * step_major;
        for (j, &k) in ks.iter().enumerate() {
            let n = n0 + j as i32;
            if k > 0 && (inside || (n >= lo_minor && n < hi_minor)) {
                let i = base + n as usize * step_minor;
                ink.blend_k(&mut pixels[i..i + 4], k as u32);
            }
        }
    };
    let fast = inside && ink.c[3] == 255;
    // The end rows: the part of the row the segment spans, the centre clamped to the segment.
    for m in [end0, end1] {
        if m < first || m >= last || (m == end1 && end1 == end0) {
            continue;
        }
        let mf = m as f64;
        let span = (a1.min(mf + 1.0) - a0.max(mf)).clamp(0.0, 1.0) * fade as f64;
        let c = b0 + ((mf + 0.5).clamp(a0, a1) - a0) * slope;
        if fast {
            ink.hairline_cells(
                pixels,
                m as usize * step_major / 4,
                step_minor / 4,
                fixed(c - half),
                len,
                fixed_span(span),
            );
        } else {
            row(pixels, m, fixed(c - half), fixed_span(span));
        }
    }
    // The rows between, from the first row's interval in steps of the slope.
    let (inner0, inner1) = ((end0 + 1).max(first), end1.min(last));
    if inner0 < inner1 {
        let m0 = end0 + 1;
        let lo0 = fixed(b0 + (m0 as f64 + 0.5 - a0) * slope - half);
        let step = fixed(slope);
        if fast {
            // The common case: an opaque ink, every pixel inside the clip, the interval stepped
            // by addition (the same integers as `lo0 + (m - m0) step`).
            let (cell_major, cell_minor) = (step_major / 4, step_minor / 4);
            let mut lo = lo0 + (inner0 - m0) as i64 * step;
            let mut base = inner0 as usize * cell_major;
            for _ in inner0..inner1 {
                ink.hairline_cells(pixels, base, cell_minor, lo, len, fade_k);
                lo += step;
                base += cell_major;
            }
        } else {
            for m in inner0..inner1 {
                row(pixels, m, lo0 + (m - m0) as i64 * step, fade_k);
            }
        }
    }
}

/// The coverages (of 256, times `span` of 256) of the two or three pixels a hairline row's interval
/// touches: it starts at `lo` and is `len` long (fixed point, `len` between 1 and 2 pixels), so the
/// first pixel gets `1 - frac(lo)`, the second `min(rest, 1)`, the third what remains (often 0).
/// Both of `hairline`'s row loops use it, so a clipped row and a fast one give the same pixels.
#[inline(always)]
fn hairline_coverage(lo: i64, len: i64, span: i64) -> [i64; 3] {
    let c0 = ONE - (lo & (ONE - 1));
    let rest = len - c0;
    let c1 = rest.min(ONE);
    let c2 = rest - c1;
    [(c0 * span) >> FRAC, (c1 * span) >> FRAC, (c2 * span) >> FRAC]
}

/// `x` in 16-bit fixed point, rounded.
#[inline]
fn fixed(x: f64) -> i64 {
    (x * ONE as f64 + 0.5).floor() as i64
}

/// A coverage fraction (0..1) as 0..=256, the blend's scale.
#[inline]
fn fixed_span(x: f64) -> i64 {
    (x.clamp(0.0, 1.0) * 256.0 + 0.5) as i64
}

/// Length of the overlap of the pixel `[n, n + 1]` with `[lo, hi]`.
#[inline]
fn overlap(n: f32, lo: f32, hi: f32) -> f32 {
    (hi.min(n + 1.0) - lo.max(n)).clamp(0.0, 1.0)
}

/// A filled disc of `radius` at `(cx, cy)`, with an optional outline ring of `outline_width`.
pub fn disc(pixmap: &mut Pixmap, clip: Clip, cx: f32, cy: f32, radius: f32, color: Rgba) {
    if !(cx.is_finite() && cy.is_finite() && radius > 0.0) || color.a == 0 {
        return;
    }
    let stride = pixmap.width() as usize;
    let clip = clip.intersect(&Clip::full(pixmap));
    let reach = radius + 0.5;
    let b = Clip::around(cx - reach, cy - reach, cx + reach, cy + reach).intersect(&clip);
    let pixels = pixmap.data_mut();
    let ink = Ink::new(color);
    for y in b.y0..b.y1 {
        let py = y as f32 + 0.5 - cy;
        for x in b.x0..b.x1 {
            let px = x as f32 + 0.5 - cx;
            let coverage = (radius + 0.5 - (px * px + py * py).sqrt()).clamp(0.0, 1.0);
            if coverage > 0.0 {
                ink.blend(&mut pixels[4 * (y as usize * stride + x as usize)..][..4], coverage);
            }
        }
    }
}

/// A circle's outline: the ring of `width` around radius `radius`.
pub fn ring(pixmap: &mut Pixmap, clip: Clip, cx: f32, cy: f32, radius: f32, width: f32, color: Rgba) {
    if !(cx.is_finite() && cy.is_finite() && radius.is_finite() && radius > 0.0) || color.a == 0 {
        return;
    }
    let stride = pixmap.width() as usize;
    let clip = clip.intersect(&Clip::full(pixmap));
    let (reach, fade, full) =
        if width < 1.0 { (1.0, width.max(0.0), 0.5) } else { (0.5 * width + 0.5, 1.0, 0.5 * width) };
    let outer = radius + reach;
    let b = Clip::around(cx - outer, cy - outer, cx + outer, cy + outer).intersect(&clip);
    if b.is_empty() {
        return;
    }
    let inner = (radius - reach).max(0.0);
    let pixels = pixmap.data_mut();
    let ink = Ink::new(color);
    for y in b.y0..b.y1 {
        let py = y as f32 + 0.5 - cy;
        let o2 = outer * outer - py * py;
        if o2 < 0.0 {
            continue;
        }
        let ox = o2.sqrt();
        let i2 = inner * inner - py * py;
        let ix = if i2 > 0.0 { i2.sqrt() } else { 0.0 };
        let from = ((cx - ox).floor() as i32).max(b.x0);
        let to = ((cx + ox).ceil() as i32 + 1).min(b.x1);
        // Pixels whose centres are well inside the inner radius get no coverage: skip them.
        let (skip_from, skip_to) =
            if ix > 2.0 { ((cx - ix).ceil() as i32 + 1, (cx + ix).floor() as i32 - 1) } else { (i32::MAX, i32::MAX) };
        let mut x = from;
        while x < to {
            if x >= skip_from && x < skip_to {
                x = skip_to;
                continue;
            }
            let px = x as f32 + 0.5 - cx;
            let d = ((px * px + py * py).sqrt() - radius).abs();
            let coverage = (full + 0.5 - d).clamp(0.0, 1.0) * fade;
            if coverage > 0.0 {
                ink.blend(&mut pixels[4 * (y as usize * stride + x as usize)..][..4], coverage);
            }
            x += 1;
        }
    }
}

/// Fills a rectangle with an opaque or transparent colour (replacing, not blending).
pub fn fill_rect(pixmap: &mut Pixmap, clip: Clip, color: Rgba) {
    let stride = pixmap.width() as usize;
    let clip = clip.intersect(&Clip::full(pixmap));
    let premultiplied = tiny_skia::ColorU8::from_rgba(color.r, color.g, color.b, color.a).premultiply();
    let [r, g, b, a] = [premultiplied.red(), premultiplied.green(), premultiplied.blue(), premultiplied.alpha()];
    if r == g && g == b && b == a {
        // White, transparent: one byte repeated, which fills as plain memory (wasm's memory.fill).
        let bytes = pixmap.data_mut();
        for y in clip.y0..clip.y1 {
            let row = 4 * y as usize * stride;
            bytes[row + 4 * clip.x0 as usize..row + 4 * clip.x1 as usize].fill(r);
        }
        return;
    }
    let pixels = pixmap.pixels_mut();
    for y in clip.y0..clip.y1 {
        let row = y as usize * stride;
        pixels[row + clip.x0 as usize..row + clip.x1 as usize].fill(premultiplied);
    }
}
