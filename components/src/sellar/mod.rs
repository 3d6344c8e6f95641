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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::fd_check;
    use solstice_engine::prelude::*;

    /// OpenMDAO's converged MDA at z = (5, 2), x = 1 (openmdao/test_suite SellarDerivatives):
    /// each discipline must reproduce its own output from the other's.
    const Y1: f64 = 25.58830237;
    const Y2: f64 = 12.05848815;

    #[test]
    fn discipline1_reproduces_openmdao_mda() {
        let mut d = AutoDiff::explicit(Discipline1::new(Default::default()).unwrap()).unwrap();
        let x = [5.0, 2.0, 1.0, Y2];
        let mut y = [0.0];
        d.solve(&x, &mut y).unwrap();
        assert!((y[0] - Y1).abs() < 1e-7, "{}", y[0]);
        fd_check(&mut d, &x, 1e-7);
    }

    #[test]
    fn discipline2_reproduces_openmdao_mda() {
        let mut d = AutoDiff::explicit(Discipline2::new(Default::default()).unwrap()).unwrap();
        let x = [5.0, 2.0, Y1];
        let mut y = [0.0];
        d.solve(&x, &mut y).unwrap();
        assert!((y[0] - Y2).abs() < 1e-7, "{}", y[0]);
        fd_check(&mut d, &x, 1e-7);
        // the |y1| guard keeps a negative y1 finite, as OpenMDAO's SellarDis2 does
        d.solve(&[5.0, 2.0, -4.0], &mut y).unwrap();
        assert!((y[0] - 9.0).abs() < 1e-15);
    }
}
