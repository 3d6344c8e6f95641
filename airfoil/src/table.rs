//! A polar at one Reynolds number: angle of attack, lift and drag.

use crate::error::{PolarError, Result};

/// One airfoil polar at a fixed Reynolds number (what AirfoilPrep calls a
/// `Polar`): angles of attack in **radians**, strictly increasing, with the
/// lift and drag coefficients at those angles.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarTable {
    alpha: Vec<f64>,
    cl: Vec<f64>,
    cd: Vec<f64>,
}

impl PolarTable {
    /// Checks and stores a polar.
    ///
    /// Errors if the three arrays differ in length, hold fewer than two
    /// points, hold a non-finite number, or if `alpha` is not strictly
    /// increasing.
    pub fn new(alpha: Vec<f64>, cl: Vec<f64>, cd: Vec<f64>) -> Result<Self> {
        if alpha.len() != cl.len() || alpha.len() != cd.len() {
            return Err(PolarError::invalid(format!(
                "alpha, cl and cd must have equal lengths, got {}, {} and {}",
                alpha.len(),
                cl.len(),
                cd.len()
            )));
        }
        if alpha.len() < 2 {
            return Err(PolarError::invalid(format!(
                "a polar needs at least 2 points, got {}",
                alpha.len()
            )));
        }
        for (i, ((&a, &l), &d)) in alpha.iter().zip(&cl).zip(&cd).enumerate() {
            if !(a.is_finite() && l.is_finite() && d.is_finite()) {
                return Err(PolarError::invalid(format!(
                    "non-finite value at point {i}: alpha = {a}, cl = {l}, cd = {d}"
                )));
            }
        }
        if let Some(i) = alpha.windows(2).position(|w| w[1] <= w[0]) {
            return Err(PolarError::invalid(format!(
                "alpha must be strictly increasing, but alpha[{}] = {} follows alpha[{}] = {}",
                i + 1,
                alpha[i + 1],
                i,
                alpha[i]
            )));
        }
        Ok(Self { alpha, cl, cd })
    }

    /// Angles of attack, radians.
    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    /// Lift coefficients.
    pub fn cl(&self) -> &[f64] {
        &self.cl
    }

    /// Drag coefficients.
    pub fn cd(&self) -> &[f64] {
        &self.cd
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.alpha.len()
    }

    /// Always false: a valid table has at least two points.
    pub fn is_empty(&self) -> bool {
        self.alpha.is_empty()
    }
}
