//! The Sellar test problem's two disciplines (Sellar, Batill and Renaud, "Response surface based,
//! concurrent subspace optimization for multidisciplinary system design", AIAA 96-0714), in the
//! form OpenMDAO's test suite uses:
//!
//! ```text
//! y1 = z1² + z2 + x − 0.2·y2
//! y2 = √|y1| + z1 + z2
//! ```

mod discipline1;
mod discipline2;

pub use discipline1::{Discipline1, Discipline1Options};
pub use discipline2::{Discipline2, Discipline2Options};
