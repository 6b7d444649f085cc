//! 2D meshing: planar straight-line graphs ([`pslg`]), Ruppert's Delaunay refinement
//! ([`ruppert`], with [`off_center`] Steiner points), the triangle [`quality`] measures, Lloyd/CVT
//! and ODT smoothing ([`lloyd`], [`odt`], on [`smoothing`]), refinement followed by smoothing
//! ([`optimize`]), [`structured`] meshes, and the finite-element solver ([`fem`]) that motivates
//! them. Results are a [`mesh::Mesh2D`].

pub mod cells;
pub mod fem;
pub mod lloyd;
pub mod mesh;
pub mod odt;
pub mod off_center;
pub mod optimize;
pub mod pslg;
pub mod quality;
pub mod ruppert;
pub mod smoothing;
pub mod structured;
