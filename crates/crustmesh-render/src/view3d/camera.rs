//! The orbit camera: a point looked at (`target`), a direction to look from (`yaw`, `pitch`), a
//! distance, and a perspective or orthographic lens.
//!
//! World frame: right-handed, **z up**. The eye sits at
//! `target + distance * (cos pitch cos yaw, cos pitch sin yaw, sin pitch)` and looks at `target`;
//! the screen's right is `(-sin yaw, cos yaw, 0)`, so the picture is never rolled. Screen pixels
//! have their origin at the top left corner and y pointing down, pixel `(i, j)` being the square
//! `[i, i + 1] x [j, j + 1]` with its centre at `(i + 0.5, j + 0.5)`.

use std::f64::consts::PI;

/// Radians of yaw or pitch per pixel of mouse drag.
pub const ROTATE_PER_PIXEL: f64 = 0.01;
/// Zoom: the distance (and the orthographic size) is multiplied by `exp(delta * ZOOM_PER_WHEEL_UNIT)`
/// for a wheel event's `deltaY` of `delta` (a mouse wheel notch is about 100 in browsers: ~10%).
pub const ZOOM_PER_WHEEL_UNIT: f64 = 0.001;
/// The pitch stays this far (radians) from straight up or down, where "up on screen" is undefined.
pub const PITCH_MARGIN: f64 = 1e-3;
/// Smallest camera distance and orthographic size [`Camera3d::zoom`] goes to.
pub const MIN_DISTANCE: f64 = 1e-12;
/// Largest camera distance and orthographic size [`Camera3d::zoom`] goes to.
pub const MAX_DISTANCE: f64 = 1e15;
/// Widest perspective field of view (radians, about 170 degrees); wider values are clamped.
pub const MAX_FOV: f64 = 2.967;
/// Perspective only: nothing nearer the eye than `NEAR_FRACTION * distance` is drawn (the near
/// plane; triangles and segments crossing it are clipped).
pub const NEAR_FRACTION: f64 = 1e-3;
/// The yaw [`Camera3d::fit`] starts with: looking from the front (-y) and a little from the right.
pub const DEFAULT_YAW: f64 = -PI / 3.0;
/// The pitch [`Camera3d::fit`] starts with: a little from above.
pub const DEFAULT_PITCH: f64 = 0.4;
/// The perspective field of view [`Camera3d::fit`] starts with (45 degrees).
pub const DEFAULT_FOV: f64 = PI / 4.0;
/// [`Camera3d::fit`] leaves this fraction of the bounding sphere's radius as a margin.
pub const FIT_MARGIN: f64 = 0.1;

/// An orbit camera (see the [module documentation](self) for the frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera3d {
    /// The point looked at, the centre of rotation.
    pub target: [f64; 3],
    /// Azimuth of the eye around the z axis, radians (0: the eye is on the +x side of the target).
    pub yaw: f64,
    /// Elevation of the eye, radians (positive: looking down at the target), in
    /// `[-PI/2 + PITCH_MARGIN, PI/2 - PITCH_MARGIN]` after [`orbit`](Camera3d::orbit).
    pub pitch: f64,
    /// Distance of the eye from the target (world units).
    pub distance: f64,
    /// Perspective field of view across the **shorter** side of the viewport, radians; `0` (or any
    /// value `<= 0`) selects the orthographic projection.
    pub fov: f64,
    /// Orthographic only: the world length shown across the shorter side of the viewport.
    pub ortho_size: f64,
}

impl Default for Camera3d {
    /// The camera of [`Camera3d::fit`] for the cube `[-1, 1]^3`.
    fn default() -> Camera3d {
        Camera3d::fit([-1.0; 3], [1.0; 3])
    }
}

impl Camera3d {
    /// The camera of eight numbers (target x, y, z, yaw, pitch, distance, fov, ortho size), as a
    /// caller keeps it: an error unless all are finite and the distance and ortho size positive.
    pub fn from_numbers(v: &[f64]) -> Result<Camera3d, String> {
        if v.len() != 8 || v.iter().any(|x| !x.is_finite()) {
            return Err(
                "camera: expected 8 finite numbers (target x, y, z, yaw, pitch, distance, fov, orthoSize)".into()
            );
        }
        if v[5] <= 0.0 || v[7] <= 0.0 {
            return Err("camera: distance and orthoSize must be positive".into());
        }
        Ok(Camera3d { target: [v[0], v[1], v[2]], yaw: v[3], pitch: v[4], distance: v[5], fov: v[6], ortho_size: v[7] })
    }

    /// The eight numbers of [`Camera3d::from_numbers`].
    pub fn to_numbers(&self) -> Vec<f64> {
        let t = self.target;
        vec![t[0], t[1], t[2], self.yaw, self.pitch, self.distance, self.fov, self.ortho_size]
    }

    /// A perspective camera framing the box `[min, max]` (its bounding sphere, whatever the
    /// direction and the viewport's aspect), from [`DEFAULT_YAW`] and [`DEFAULT_PITCH`].
    /// Non-finite or inverted bounds frame the cube `[-1, 1]^3`; a box of zero size, a unit sphere
    /// around it.
    pub fn fit(min: [f64; 3], max: [f64; 3]) -> Camera3d {
        let mut c = Camera3d {
            target: [0.0; 3],
            yaw: DEFAULT_YAW,
            pitch: DEFAULT_PITCH,
            distance: 1.0,
            fov: DEFAULT_FOV,
            ortho_size: 1.0,
        };
        c.frame(min, max);
        c
    }

    /// Re-centres on the box `[min, max]` and sets the distance (and the orthographic size) to
    /// frame it, keeping the direction and the lens.
    pub fn frame(&mut self, min: [f64; 3], max: [f64; 3]) {
        let ok = (0..3).all(|k| min[k].is_finite() && max[k].is_finite() && min[k] <= max[k]);
        let (min, max) = if ok { (min, max) } else { ([-1.0; 3], [1.0; 3]) };
        let centre = [0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1]), 0.5 * (min[2] + max[2])];
        let half = [0.5 * (max[0] - min[0]), 0.5 * (max[1] - min[1]), 0.5 * (max[2] - min[2])];
        let mut radius = (half[0] * half[0] + half[1] * half[1] + half[2] * half[2]).sqrt();
        if !(radius > 0.0 && radius.is_finite()) {
            radius = 1.0;
        }
        let radius = radius * (1.0 + FIT_MARGIN);
        self.target = centre;
        let fov = if self.fov > 0.0 { self.fov.min(MAX_FOV) } else { DEFAULT_FOV };
        self.distance = (radius / (0.5 * fov).sin()).clamp(MIN_DISTANCE, MAX_DISTANCE);
        self.ortho_size = (2.0 * radius).clamp(MIN_DISTANCE, MAX_DISTANCE);
    }

    /// True when the projection is orthographic (`fov <= 0`).
    pub fn is_orthographic(&self) -> bool {
        self.fov <= 0.0
    }

    /// Rotates around the target for a mouse drag of `(dx, dy)` pixels (screen y down): the scene
    /// follows the mouse (dragging right turns the front of the scene to the right, dragging down
    /// tilts its top towards the viewer). The pitch is clamped short of the poles; the yaw is kept
    /// in `[0, 2 PI)`. Non-finite input is ignored.
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        if dx.is_finite() {
            self.yaw = (self.yaw - dx * ROTATE_PER_PIXEL).rem_euclid(2.0 * PI);
        }
        if dy.is_finite() {
            let limit = 0.5 * PI - PITCH_MARGIN;
            self.pitch = (self.pitch + dy * ROTATE_PER_PIXEL).clamp(-limit, limit);
        }
    }

    /// Zooms for a wheel event's `deltaY` (positive: away, as scrolling down does in browsers):
    /// the distance and the orthographic size are multiplied by `exp(delta * ZOOM_PER_WHEEL_UNIT)`,
    /// within [`MIN_DISTANCE`]..[`MAX_DISTANCE`]. Non-finite input is ignored.
    pub fn zoom(&mut self, delta: f64) {
        if !delta.is_finite() {
            return;
        }
        let f = (delta * ZOOM_PER_WHEEL_UNIT).clamp(-50.0, 50.0).exp();
        self.distance = (self.distance * f).clamp(MIN_DISTANCE, MAX_DISTANCE);
        self.ortho_size = (self.ortho_size * f).clamp(MIN_DISTANCE, MAX_DISTANCE);
    }

    /// Moves the target in the screen plane so that a point at the target's depth follows a drag
    /// of `(dx, dy)` pixels in a `width` x `height` viewport. Non-finite input is ignored.
    pub fn pan(&mut self, dx: f64, dy: f64, width: u32, height: u32) {
        let side = width.min(height) as f64;
        if !(dx.is_finite() && dy.is_finite()) || side <= 0.0 {
            return;
        }
        let per_pixel = if self.is_orthographic() {
            self.ortho_size / side
        } else {
            2.0 * self.distance * (0.5 * self.fov.min(MAX_FOV)).tan() / side
        };
        let (right, up, _) = self.basis();
        for k in 0..3 {
            self.target[k] += per_pixel * (-dx * right[k] + dy * up[k]);
        }
    }

    /// The eye's position.
    pub fn eye(&self) -> [f64; 3] {
        let (_, _, forward) = self.basis();
        [
            self.target[0] - self.distance * forward[0],
            self.target[1] - self.distance * forward[1],
            self.target[2] - self.distance * forward[2],
        ]
    }

    /// The camera's unit vectors in world coordinates: screen right, screen up, and the viewing
    /// direction (from the eye towards the target).
    pub fn basis(&self) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let forward = [-cp * cy, -cp * sy, -sp];
        let right = [-sy, cy, 0.0];
        // up = right x forward
        let up = [
            right[1] * forward[2] - right[2] * forward[1],
            right[2] * forward[0] - right[0] * forward[2],
            right[0] * forward[1] - right[1] * forward[0],
        ];
        (right, up, forward)
    }

    /// Where the world point `p` lands in a `width` x `height` viewport: `[x, y, depth]`, x and y in
    /// pixels (origin top left, y down), `depth` the distance in front of the eye along the viewing
    /// direction. `None` for a non-finite point or camera, and in perspective for a point not in
    /// front of the near plane (see [`NEAR_FRACTION`]). In orthographic projection every finite
    /// point projects (the eye is at infinity; `depth` may be negative).
    pub fn project(&self, p: [f64; 3], width: u32, height: u32) -> Option<[f64; 3]> {
        let proj = Projector::new(self, width, height)?;
        let v = proj.view_of(p);
        let s = proj.project(v)?;
        Some([s[0], s[1], v[2]])
    }
}

/// A camera prepared for one viewport: the world-to-view transform and the projection.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Projector {
    pub eye: [f64; 3],
    pub right: [f64; 3],
    pub up: [f64; 3],
    pub forward: [f64; 3],
    pub perspective: bool,
    /// Perspective: pixels per unit of `x / depth`; orthographic: pixels per world unit.
    pub scale: f64,
    pub cx: f64,
    pub cy: f64,
    /// Perspective: the near plane's depth.
    pub near: f64,
    /// A world length of the scene's scale (distance or orthographic size), for depth biases.
    pub extent: f64,
}

impl Projector {
    /// `None` when the camera has a non-finite or non-positive parameter, or the viewport is empty.
    pub fn new(camera: &Camera3d, width: u32, height: u32) -> Option<Projector> {
        let finite = camera.target.iter().all(|v| v.is_finite())
            && camera.yaw.is_finite()
            && camera.pitch.is_finite()
            && camera.distance.is_finite()
            && camera.fov.is_finite();
        if !finite || camera.distance <= 0.0 || width == 0 || height == 0 {
            return None;
        }
        let perspective = !camera.is_orthographic();
        let side = width.min(height) as f64;
        let scale = if perspective {
            0.5 * side / (0.5 * camera.fov.min(MAX_FOV)).tan()
        } else {
            if !(camera.ortho_size > 0.0 && camera.ortho_size.is_finite()) {
                return None;
            }
            side / camera.ortho_size
        };
        let (right, up, forward) = camera.basis();
        Some(Projector {
            eye: camera.eye(),
            right,
            up,
            forward,
            perspective,
            scale,
            cx: 0.5 * width as f64,
            cy: 0.5 * height as f64,
            near: camera.distance * NEAR_FRACTION,
            extent: if perspective { camera.distance } else { camera.ortho_size },
        })
    }

    /// World to view coordinates: `[right, up, depth]`.
    #[inline]
    pub fn view_of(&self, p: [f64; 3]) -> [f64; 3] {
        let d = [p[0] - self.eye[0], p[1] - self.eye[1], p[2] - self.eye[2]];
        [dot(d, self.right), dot(d, self.up), dot(d, self.forward)]
    }

    /// True when the view-coordinate point is in front of the near plane (perspective; NaN is not).
    #[inline]
    pub fn in_front(&self, v: [f64; 3]) -> bool {
        v[2] >= self.near
    }

    /// View coordinates to `[x, y, nearness]` in pixels, nearness growing towards the eye and affine
    /// in screen space (perspective `1 / depth`, orthographic `-depth`); `None` behind the near
    /// plane (perspective) or for non-finite input.
    #[inline]
    pub fn project(&self, v: [f64; 3]) -> Option<[f64; 3]> {
        let s = if self.perspective {
            if !self.in_front(v) {
                return None;
            }
            let inv = 1.0 / v[2];
            [self.cx + self.scale * v[0] * inv, self.cy - self.scale * v[1] * inv, inv]
        } else {
            [self.cx + self.scale * v[0], self.cy - self.scale * v[1], -v[2]]
        };
        if s[0].is_finite() && s[1].is_finite() && s[2].is_finite() {
            Some(s)
        } else {
            None
        }
    }

    /// The nearness of a primitive `radius_px` pixels thick, moved towards the eye by that
    /// thickness (and a little more) so that lines and points lying on a surface win the depth
    /// test against it. Perspective: `1 / depth` scaled by a constant factor; orthographic: shifted
    /// by a constant. Either way it stays affine in screen space.
    #[inline]
    pub fn bias(&self, nearness: f64, radius_px: f64) -> f64 {
        if self.perspective {
            let k = 1.0 - DEPTH_BIAS - radius_px / self.scale;
            nearness / k.max(0.1)
        } else {
            nearness + radius_px / self.scale + DEPTH_BIAS * self.extent
        }
    }
}

/// Lines and points are moved this fraction of the depth (perspective) or of the orthographic size
/// towards the eye, on top of their own thickness, so that edges drawn on a surface stay visible.
pub const DEPTH_BIAS: f64 = 2e-3;

#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
