//! crustmesh-render: pictures of triangulations, Voronoi diagrams, curves and meshes, drawn with
//! tiny-skia, for the course page (through wasm) and the command line (PNG files).
//!
//! A [`Scene`] holds named layers of primitives in world coordinates; a [`View`] maps them to
//! device pixels (pan, zoom, device pixel ratio); [`Style`] and [`style::palette`] are the course's
//! shared visual vocabulary. Frames redraw only what changed (see [`scene`]).
//!
//! [`view3d`] is the 3D view: an orbit camera, flat-shaded surfaces and tetrahedra with a depth
//! buffer, points and pole vectors, drawn into a straight RGBA buffer for a canvas.
//!
//! ```
//! use crustmesh_render::{picture, Style};
//! let coords = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
//! let t = crustmesh::triangulate(&coords).unwrap();
//! let png = picture::triangulation_png(&coords, &t, 320, 240, true).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod picture;
pub mod raster;
pub mod scene;
pub mod style;
pub mod view;
pub mod view3d;

pub use raster::{Clip, Rgba};
pub use scene::{Item, Scene, Shape};
pub use style::{palette, State, Style};
pub use view::View;
