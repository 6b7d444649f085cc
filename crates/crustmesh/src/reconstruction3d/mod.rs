//! Surface reconstruction (the second half of the reconstruction chapter): [`poles`] of the
//! Voronoi cells of a sample, the [`crust3d`] (Amenta and Bern's power-crust precursor) and the
//! [`cocone`], with their shared [`manifold`] extraction, on samples from [`sampling3d`].

pub mod cocone;
pub mod crust3d;
pub mod manifold;
pub mod poles;
pub mod sampling3d;
