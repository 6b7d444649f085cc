//! File formats read and written by the CLI and the course page.
//!
//! Every reader reports errors with the 1-based line number and what was expected there.

pub mod points3d;
pub mod tetmesh;
pub mod triangle;
