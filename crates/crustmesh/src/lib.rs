//! crustmesh: Delaunay triangulation and its two great applications, reconstruction (from points to
//! shape) and meshing (from shape to good triangles).
//!
//! This crate is the pure geometry: no wasm, no graphics, no unsafe code. The 2D Delaunay kernel is
//! spade's; every orientation and in-circle decision is exact ([`predicates`]).
//!
//! ```
//! let coords = [0.0, 0.0, 2.0, 0.0, 1.0, 2.0, 1.0, 0.5];
//! let t = crustmesh::triangulate(&coords)?;
//! assert_eq!(t.len(), 3);
//! let cells = crustmesh::voronoi(&coords, &t, [-1.0, -1.0, 3.0, 3.0])?;
//! assert_eq!(cells.cell(3).len(), 3); // the inner point's cell is a triangle
//! # Ok::<(), crustmesh::Error>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod check;
pub mod delaunay;
pub mod error;
pub mod formats;
pub mod geometry;
pub mod predicates;
pub mod voronoi;

pub use delaunay::{triangulate, Orientation, Triangulation};
pub use error::{Error, Result};
pub use voronoi::{voronoi, Voronoi};
