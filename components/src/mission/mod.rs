//! Mission analyses over a trajectory's nodes: what the design disciplines take from a flown
//! path.

mod bins;

pub use bins::{VtBins, VtBinsOptions};
