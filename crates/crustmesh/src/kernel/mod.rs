//! The numeric kernel under every algorithm: exact predicates, the arithmetic they are built
//! from, the floating-point constructions, and the spatial orders and searches.
//!
//! The rule: every orientation, in-circle, in-sphere and power decision in crustmesh is one of
//! [`predicates`] or [`power`], and each error-free transformation is written once, in
//! [`expansion`]. Constructions ([`geometry`]) are floating point and decide nothing.
//!
//! - [`predicates`]: orient2d, incircle, orient3d, insphere (exact signs, Shewchuk's adaptive
//!   arithmetic through the `robust` crate, with faster filtered stages), the symbolically
//!   perturbed insphere, and the coordinate range in which they are exact.
//! - [`power`]: the power test of weighted points (regular triangulations).
//! - [`expansion`]: two-sum, two-product, nonoverlapping expansions, double-word arithmetic.
//! - [`geometry`]: circumcentres in 2D and 3D, vector helpers, portable trigonometry.
//! - [`order`]: Hilbert curves and the BRIO insertion order, in 2D and 3D.
//! - [`kdtree`]: nearest-neighbour queries.

pub mod expansion;
pub mod geometry;
pub mod kdtree;
pub mod order;
pub mod power;
pub mod predicates;
