//! The light model (`light`, one `#[light_model]` module: the lecture's
//! formulas beside the stable and physically based variants, in
//! `formulas.rs`) and its validated parameters (`lights.rs`: constructors,
//! the Ogre3D table, cones).

mod formulas;
pub(crate) mod lights;

pub use formulas::light;
