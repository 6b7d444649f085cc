//! Depth-tested rasterizers into a straight RGBA buffer with an `f32` depth buffer: flat
//! triangles, anti-aliased discs and lines.
//!
//! Depth is stored as *nearness* (larger is nearer; see `Projector::project`), which is affine in
//! screen space in both projections, so it is interpolated linearly across a triangle or a line.
//!
//! Triangles are filled by spans: per row, the interval of pixel centres inside all three edges,
//! each edge's crossing computed from `A x + B y + C` with `A, B, C` taken from the edge's two
//! endpoints only. The two triangles sharing an edge compute bitwise the same crossing (swapping
//! the endpoints negates `A`, `B` and `C` exactly), so a closed mesh has no cracks and no pixel is
//! left out between neighbours (a pixel centre exactly on the edge goes to both).

/// The pixel and depth buffers of a frame.
#[derive(Debug, Default)]
pub(crate) struct Frame {
    pub width: usize,
    pub height: usize,
    pub rgba: Vec<u8>,
    pub depth: Vec<f32>,
}

/// Edges drawn inside a triangle as it is filled ("solid wireframe"): each pixel of the triangle
/// within `half` a line width of an edge's line is mixed towards `color`, with a one-pixel ramp.
/// The two triangles sharing an edge each draw their half of the line, so it is depth-correct
/// with no bias, and costs a few additions per pixel.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wire {
    /// Straight colour (its alpha is in `alpha`).
    pub color: [u8; 4],
    /// Opacity, with the fade of lines thinner than a pixel.
    pub alpha: f32,
    /// Half the line width, pixels.
    pub half: f64,
    /// Which edges to draw: `p0 p1`, `p1 p2`, `p2 p0`.
    pub edges: [bool; 3],
}

impl Wire {
    /// The wire of a line style (`None` if invisible), all three edges on.
    pub fn new(color: [u8; 4], width: f64) -> Option<Wire> {
        if color[3] == 0 || width.is_nan() || width <= 0.0 {
            return None;
        }
        let (width, fade) = if width < 1.0 { (1.0, width) } else { (width.min(1e4), 1.0) };
        Some(Wire { color, alpha: color[3] as f32 / 255.0 * fade as f32, half: 0.5 * width, edges: [true; 3] })
    }
}

/// A triangle vertex on screen: `[x, y, nearness]`.
pub(crate) type ScreenPoint = [f64; 3];

/// Triangles with twice their screen area below this (pixels squared) cover no pixel centre
/// reliably and are skipped.
const MIN_DOUBLE_AREA: f64 = 1e-12;
/// Lines up to this width (pixels) are drawn by scanlines with butt ends, wider ones by their
/// distance function with round ends.
const THIN_LINE: f64 = 3.0;

impl Frame {
    /// Resizes (reusing the allocations) and clears to `background`, the depth to "infinitely far".
    pub fn clear(&mut self, width: usize, height: usize, background: [u8; 4]) {
        self.width = width;
        self.height = height;
        let n = width * height;
        self.rgba.clear();
        self.rgba.reserve(4 * n);
        if background == [0; 4] {
            self.rgba.resize(4 * n, 0);
        } else {
            for _ in 0..n {
                self.rgba.extend_from_slice(&background);
            }
        }
        self.depth.clear();
        self.depth.resize(n, f32::NEG_INFINITY);
    }

    /// Fills the triangle with the opaque `color`, where it is nearer than what is there, with its
    /// `wire` edges drawn inside it.
    pub fn triangle(&mut self, p: [ScreenPoint; 3], color: [u8; 4], wire: Option<&Wire>) {
        let [p0, p1, p2] = p;
        let area2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
        if area2.is_nan() || area2.abs() <= MIN_DOUBLE_AREA {
            return;
        }
        // Edge functions, positive inside.
        let sign = if area2 > 0.0 { 1.0 } else { -1.0 };
        let edge = |a: ScreenPoint, b: ScreenPoint| {
            let (ea, eb, ec) = (a[1] - b[1], b[0] - a[0], a[0] * b[1] - a[1] * b[0]);
            // For (p0, p1) the third vertex's value is area2: the sign makes inside positive.
            // The crossing of row y is at x = -(b y + c) / a, computed as (b y + c) * (-1 / a):
            // still exactly negated for the edge taken the other way round.
            let (a, b, c) = (sign * ea, sign * eb, sign * ec);
            (a, b, c, if a != 0.0 { -1.0 / a } else { 0.0 })
        };
        let edges = [edge(p0, p1), edge(p1, p2), edge(p2, p0)];
        // Nearness plane.
        let dndx = ((p1[2] - p0[2]) * (p2[1] - p0[1]) - (p2[2] - p0[2]) * (p1[1] - p0[1])) / area2;
        let dndy = ((p2[2] - p0[2]) * (p1[0] - p0[0]) - (p1[2] - p0[2]) * (p2[0] - p0[0])) / area2;
        if !(dndx.is_finite() && dndy.is_finite()) {
            return;
        }
        let ymin = p0[1].min(p1[1]).min(p2[1]);
        let ymax = p0[1].max(p1[1]).max(p2[1]);
        let (row0, row1) = (pixel_from(ymin, self.height), pixel_to(ymax, self.height));
        let w = self.width;
        let wf = w as f64;
        for row in row0..row1 {
            let yc = row as f64 + 0.5;
            let (mut lo, mut hi) = (-0.5f64, wf + 0.5);
            for &(a, b, c, minus_inv_a) in &edges {
                let rest = b * yc + c;
                if a > 0.0 {
                    lo = lo.max(rest * minus_inv_a);
                } else if a < 0.0 {
                    hi = hi.min(rest * minus_inv_a);
                } else if rest < 0.0 {
                    hi = lo - 1.0;
                }
            }
            if lo.is_nan() || hi.is_nan() || lo > hi {
                continue;
            }
            let start = ceil(lo - 0.5).max(0.0) as usize;
            let end = (floor(hi - 0.5) + 1.0).clamp(0.0, wf) as usize;
            if start >= end {
                continue;
            }
            let xs = start as f64 + 0.5;
            let mut n = p0[2] + dndx * (xs - p0[0]) + dndy * (yc - p0[1]);
            let base = row * w;
            let depth = &mut self.depth[base + start..base + end];
            let px = &mut self.rgba[4 * (base + start)..4 * (base + end)];
            let Some(wire) = wire else {
                for (d, p) in depth.iter_mut().zip(px.chunks_exact_mut(4)) {
                    let nf = n as f32;
                    if nf > *d {
                        *d = nf;
                        p.copy_from_slice(&color);
                    }
                    n += dndx;
                }
                continue;
            };
            // Distances (pixels) of the pixel centre to the three edges' lines, stepped along the row.
            let mut dist = [0.0f64; 3];
            let mut step = [0.0f64; 3];
            for k in 0..3 {
                let (a, b, c, _) = edges[k];
                let inv_len = 1.0 / (a * a + b * b).sqrt();
                if wire.edges[k] && inv_len.is_finite() {
                    dist[k] = (a * xs + b * yc + c) * inv_len;
                    step[k] = a * inv_len;
                } else {
                    dist[k] = f64::INFINITY;
                }
            }
            let reach = wire.half + 0.5;
            for (d, p) in depth.iter_mut().zip(px.chunks_exact_mut(4)) {
                let nf = n as f32;
                if nf > *d {
                    *d = nf;
                    let near = dist[0].min(dist[1]).min(dist[2]);
                    let coverage = (reach - near).min(1.0) as f32 * wire.alpha;
                    if coverage > 0.0 {
                        for k in 0..3 {
                            let (f, e) = (color[k] as f32, wire.color[k] as f32);
                            p[k] = (f + (e - f) * coverage + 0.5) as u8;
                        }
                        p[3] = 255;
                    } else {
                        p.copy_from_slice(&color);
                    }
                }
                n += dndx;
                dist[0] += step[0];
                dist[1] += step[1];
                dist[2] += step[2];
            }
        }
    }

    /// A disc of `radius` pixels at nearness `n` (constant), anti-aliased; `color` is straight.
    pub fn disc(&mut self, cx: f64, cy: f64, n: f64, radius: f64, color: [u8; 4]) {
        if !(cx.is_finite() && cy.is_finite() && n.is_finite() && radius > 0.0 && radius < 1e6) {
            return;
        }
        let reach = radius + 0.5;
        let (x0, x1) = (pixel_from(cx - reach, self.width), pixel_to(cx + reach, self.width));
        let (y0, y1) = (pixel_from(cy - reach, self.height), pixel_to(cy + reach, self.height));
        let nf = n as f32;
        for y in y0..y1 {
            let dy = y as f64 + 0.5 - cy;
            for x in x0..x1 {
                let dx = x as f64 + 0.5 - cx;
                let coverage = (reach - (dx * dx + dy * dy).sqrt()).min(1.0);
                if coverage > 0.0 {
                    self.plot(y * self.width + x, nf, coverage as f32, color);
                }
            }
        }
    }

    /// A line from `a` to `b` (`[x, y, nearness]`), `width` pixels wide with round ends,
    /// anti-aliased (coverage ramps over one pixel at the border), depth interpolated along it.
    pub fn line(&mut self, a: ScreenPoint, b: ScreenPoint, width: f64, color: [u8; 4]) {
        let finite = a.iter().chain(b.iter()).all(|v| v.is_finite());
        if !finite || width.is_nan() || width <= 0.0 || width >= 1e6 {
            return;
        }
        // Thin lines are drawn one pixel wide and faded, as hairlines.
        let (w, fade) = if width < 1.0 { (1.0, width as f32) } else { (width, 1.0) };
        if w <= THIN_LINE {
            self.thin_line(a, b, w, fade, color);
            return;
        }
        let half = 0.5 * w;
        let reach = half + 0.5;
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let inv_len2 = if len2 > 1e-12 { 1.0 / len2 } else { 0.0 };
        let ymin = a[1].min(b[1]) - reach;
        let ymax = a[1].max(b[1]) + reach;
        let (row0, row1) = (pixel_from(ymin, self.height), pixel_to(ymax, self.height));
        for row in row0..row1 {
            let yc = row as f64 + 0.5;
            // The segment's points within `reach` of this row, widened by `reach`: a superset of
            // the pixels the line touches in the row.
            let (xl, xr) = if dy.abs() > 1e-12 {
                let t0 = ((yc - reach - a[1]) / dy).clamp(0.0, 1.0);
                let t1 = ((yc + reach - a[1]) / dy).clamp(0.0, 1.0);
                let (u, v) = (a[0] + t0 * dx, a[0] + t1 * dx);
                (u.min(v) - reach, u.max(v) + reach)
            } else {
                (a[0].min(b[0]) - reach, a[0].max(b[0]) + reach)
            };
            let (x0, x1) = (pixel_from(xl, self.width), pixel_to(xr, self.width));
            for x in x0..x1 {
                let xc = x as f64 + 0.5;
                let t = (((xc - a[0]) * dx + (yc - a[1]) * dy) * inv_len2).clamp(0.0, 1.0);
                let (ex, ey) = (xc - a[0] - t * dx, yc - a[1] - t * dy);
                let coverage = (reach - (ex * ex + ey * ey).sqrt()).min(1.0);
                if coverage > 0.0 {
                    let n = a[2] + t * (b[2] - a[2]);
                    self.plot(row * self.width + x, n as f32, coverage as f32 * fade, color);
                }
            }
        }
    }

    /// A thin line by scanlines along its major axis (butt ends): in each row (column) the line
    /// covers an interval of the minor axis `w / cos(angle)` long, and each of its two or three
    /// pixels gets its overlap with it (a box filter across the line), as `crate::raster::segment`
    /// draws in 2D.
    fn thin_line(&mut self, a: ScreenPoint, b: ScreenPoint, w: f64, fade: f32, color: [u8; 4]) {
        let steep = (b[1] - a[1]).abs() >= (b[0] - a[0]).abs();
        // (major, minor, nearness), major increasing.
        let (p, q) = if steep { ([a[1], a[0], a[2]], [b[1], b[0], b[2]]) } else { (a, b) };
        let (p, q) = if p[0] <= q[0] { (p, q) } else { (q, p) };
        let len = q[0] - p[0];
        if len < 1e-9 {
            self.disc(a[0], a[1], a[2].max(b[2]), 0.5 * w, color);
            return;
        }
        let slope = (q[1] - p[1]) / len;
        let dn = (q[2] - p[2]) / len;
        let half = 0.5 * w * (1.0 + slope * slope).sqrt();
        let (major_n, minor_n) = if steep { (self.height, self.width) } else { (self.width, self.height) };
        let first = floor(p[0]).clamp(0.0, major_n as f64) as usize;
        let last = (floor(q[0]) + 1.0).clamp(0.0, major_n as f64) as usize;
        let (step_major, step_minor) = if steep { (self.width, 1) } else { (1, self.width) };
        for m in first..last {
            let mf = m as f64;
            let span = (q[0].min(mf + 1.0) - p[0].max(mf)).clamp(0.0, 1.0) as f32 * fade;
            if span <= 0.0 {
                continue;
            }
            let t = (mf + 0.5).clamp(p[0], q[0]) - p[0];
            let (c, n) = (p[1] + t * slope, (p[2] + t * dn) as f32);
            let (lo, hi) = (c - half, c + half);
            let k0 = floor(lo).clamp(0.0, minor_n as f64) as usize;
            let k1 = (floor(hi) + 1.0).clamp(0.0, minor_n as f64) as usize;
            for k in k0..k1 {
                let kf = k as f64;
                let coverage = (hi.min(kf + 1.0) - lo.max(kf)).clamp(0.0, 1.0) as f32 * span;
                self.plot(m * step_major + k * step_minor, n, coverage, color);
            }
        }
    }

    /// Blends `color` at `coverage` into pixel `i` if `n` is at least as near as what is there;
    /// the depth is written where the coverage is at least one half.
    #[inline]
    fn plot(&mut self, i: usize, n: f32, coverage: f32, color: [u8; 4]) {
        if n < self.depth[i] {
            return;
        }
        if coverage >= 0.5 {
            self.depth[i] = n;
        }
        blend(&mut self.rgba[4 * i..4 * i + 4], color, coverage);
    }
}

/// Straight-alpha "over": `color` at alpha times `coverage` over the pixel.
#[inline]
pub(crate) fn blend(px: &mut [u8], color: [u8; 4], coverage: f32) {
    let sa = color[3] as f32 * (1.0 / 255.0) * coverage;
    if sa >= 254.5 / 255.0 {
        px.copy_from_slice(&[color[0], color[1], color[2], 255]);
        return;
    }
    if sa <= 0.0 {
        return;
    }
    if px[3] == 255 {
        // Over an opaque pixel (the usual case): a plain mix.
        for k in 0..3 {
            px[k] = (px[k] as f32 + (color[k] as f32 - px[k] as f32) * sa + 0.5) as u8;
        }
        return;
    }
    let da = px[3] as f32 * (1.0 / 255.0);
    let keep = da * (1.0 - sa);
    let oa = sa + keep;
    if oa <= 0.0 {
        return;
    }
    let inv = 1.0 / oa;
    for k in 0..3 {
        px[k] = ((color[k] as f32 * sa + px[k] as f32 * keep) * inv + 0.5).min(255.0) as u8;
    }
    px[3] = (oa * 255.0 + 0.5).min(255.0) as u8;
}

/// The first pixel whose centre is at or after `v`, clamped to `[0, n]`.
#[inline]
fn pixel_from(v: f64, n: usize) -> usize {
    if v.is_nan() {
        return n;
    }
    ceil(v - 0.5).clamp(0.0, n as f64) as usize
}

/// One past the last pixel whose centre is at or before `v`, clamped to `[0, n]`.
#[inline]
fn pixel_to(v: f64, n: usize) -> usize {
    if v.is_nan() {
        return 0;
    }
    (floor(v - 0.5) + 1.0).clamp(0.0, n as f64) as usize
}

/// `v.floor()` without a libm call on targets without a rounding instruction (baseline x86-64);
/// exact for |v| < 2^52, and the callers clamp to pixel ranges, so larger values only need to stay
/// large. NaN gives 0.
#[inline]
fn floor(v: f64) -> f64 {
    let t = v.clamp(-4.0e15, 4.0e15) as i64 as f64;
    if t > v {
        t - 1.0
    } else {
        t
    }
}

/// `v.ceil()`, as [`floor`].
#[inline]
fn ceil(v: f64) -> f64 {
    -floor(-v)
}
