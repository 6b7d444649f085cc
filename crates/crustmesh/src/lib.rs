//! crustmesh: Delaunay triangulation and its two great applications, reconstruction (from points to
//! shape) and meshing (from shape to good triangles).
//!
//! This crate is the pure geometry: no wasm, no graphics, no unsafe code. The 2D Delaunay kernel is
//! spade's; every orientation and in-circle decision is exact ([`predicates`]).
//!
//! Modules follow the course: [`delaunay`] and [`voronoi`]; for reconstruction [`curve`],
//! [`medial_axis`], [`lfs`], [`sampling`] (epsilon-samples), [`crust`] and [`nn_crust`], whose
//! results are a [`Reconstruction`]; in 3D [`delaunay3d`], [`poles`], [`crust3d`] and [`cocone`]
//! with their shared [`manifold`] extraction, on samples from [`sampling3d`] or files
//! ([`formats::points3d`]); 3D meshing of [`polyhedron`] domains starts in [`mesh3d`] (conforming
//! boundary recovery over the incremental [`delaunay3d::Delaunay3d`]).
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
pub mod cocone;
pub mod crust;
pub mod crust3d;
pub mod curve;
pub mod delaunay;
pub mod delaunay3d;
pub mod error;
pub mod fem;
pub mod formats;
pub mod geometry;
pub mod kdtree;
pub mod lfs;
pub mod lloyd;
pub mod manifold;
pub mod medial_axis;
pub mod mesh;
pub mod mesh3d;
pub mod nn_crust;
pub mod odt;
pub mod off_center;
pub mod optimize;
pub mod poles;
pub mod polyhedron;
pub mod predicates;
pub mod pslg;
pub mod quality;
pub mod reconstruction;
pub mod ruppert;
pub mod sampling;
pub mod sampling3d;
pub mod smoothing;
pub mod structured;
pub mod voronoi;

pub use crust::{crust, crust_stages, crust_with_delaunay};
pub use curve::Curve;
pub use delaunay::{triangulate, Orientation, Triangulation};
pub use error::{Error, Result};
pub use mesh::{Mesh2D, MeshStats};
pub use nn_crust::nn_crust;
pub use pslg::Pslg;
pub use reconstruction::Reconstruction;
pub use ruppert::{conforming, constrained, refine, RefineOptions, Refiner};
pub use voronoi::{voronoi, Voronoi};
