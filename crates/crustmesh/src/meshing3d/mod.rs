//! 3D meshing: [`polyhedron`] domains and their tetrahedral meshes ([`mesh3d`]: boundary
//! recovery, Delaunay refinement, sliver removal).

pub mod mesh3d;
pub mod polyhedron;
