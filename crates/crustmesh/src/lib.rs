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

pub mod delaunay;
pub mod delaunay3d;
pub mod error;
pub mod formats;
pub mod kernel;
pub mod meshing;
pub mod meshing3d;
pub mod options;
pub mod reconstruction;
pub mod reconstruction3d;

// The module paths of earlier releases, each the same module as its home by chapter.
pub use delaunay::{check, voronoi};
pub use kernel::{geometry, kdtree, predicates};
pub use meshing::{fem, lloyd, mesh, odt, off_center, optimize, pslg, quality, ruppert, smoothing, structured};
pub use meshing3d::{mesh3d, polyhedron};
pub use reconstruction::{crust, curve, lfs, medial_axis, nn_crust, sampling};
pub use reconstruction3d::{cocone, crust3d, manifold, poles, sampling3d};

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
