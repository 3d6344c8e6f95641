//! Sparse LU with the symbolic factorization computed once and reused.
//!
//! A thin wrapper over faer: the pattern is fixed at construction (coordinate form, duplicates
//! summed), the symbolic LU is made on the first factorization, and each later factorization is
//! numeric only. The same factors solve with the matrix and with its transpose (forward and
//! adjoint derivatives).

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use faer::MatMut;

/// A square sparse matrix pattern with reusable LU factors.
#[derive(Debug)]
pub struct SparseLu {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    symbolic_lu: Option<SymbolicLu<usize>>,
    lu: Option<Lu<usize, f64>>,
    /// Numeric factorizations done.
    pub factorizations: usize,
}

impl SparseLu {
    /// A pattern of an `n × n` matrix with nonzeros at `(rows[k], cols[k])`.
    pub fn new(n: usize, rows: &[usize], cols: &[usize]) -> Result<Self, String> {
        let pairs: Vec<Pair<usize, usize>> = rows
            .iter()
            .zip(cols)
            .map(|(&r, &c)| Pair::new(r, c))
            .collect();
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| format!("bad sparse pattern: {e:?}"))?;
        Ok(Self {
            n,
            symbolic,
            argsort,
            symbolic_lu: None,
            lu: None,
            factorizations: 0,
        })
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Factors the matrix with `values` in the order of the pattern given at construction.
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        if values.iter().any(|v| !v.is_finite()) {
            return Err("the matrix has non-finite entries".into());
        }
        let mat = SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, values)
            .map_err(|e| format!("cannot assemble the sparse matrix: {e:?}"))?;
        if self.symbolic_lu.is_none() {
            self.symbolic_lu = Some(
                SymbolicLu::try_new(mat.symbolic())
                    .map_err(|e| format!("symbolic LU failed: {e:?}"))?,
            );
        }
        let symbolic = self.symbolic_lu.clone().expect("set above");
        let lu = Lu::try_new_with_symbolic(symbolic, mat.as_ref())
            .map_err(|e| format!("the matrix is singular ({e:?})"))?;
        self.lu = Some(lu);
        self.factorizations += 1;
        Ok(())
    }

    fn check(&self, rhs: &[f64]) -> Result<&Lu<usize, f64>, String> {
        if rhs.len() != self.n {
            return Err(format!(
                "right-hand side of {} for a {} matrix",
                rhs.len(),
                self.n
            ));
        }
        self.lu
            .as_ref()
            .ok_or_else(|| "no factorization yet".to_string())
    }

    /// Solves `A x = b` in place.
    pub fn solve(&self, rhs: &mut [f64]) -> Result<(), String> {
        let lu = self.check(rhs)?;
        lu.solve_in_place(MatMut::from_column_major_slice_mut(rhs, self.n, 1));
        finite(rhs)
    }

    /// Solves `Aᵀ x = b` in place.
    pub fn solve_transpose(&self, rhs: &mut [f64]) -> Result<(), String> {
        let lu = self.check(rhs)?;
        lu.solve_transpose_in_place(MatMut::from_column_major_slice_mut(rhs, self.n, 1));
        finite(rhs)
    }
}

fn finite(x: &[f64]) -> Result<(), String> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err("the linear solve gave non-finite values (singular matrix)".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_and_transposes_with_reused_symbolic() {
        // A = [[4, 1, 0], [0, 3, 2], [1, 0, 5]] with a duplicate entry summed (2 + 2 = 4 at (0,0))
        let rows = [0, 0, 0, 1, 1, 2, 2];
        let cols = [0, 0, 1, 1, 2, 0, 2];
        let mut lu = SparseLu::new(3, &rows, &cols).unwrap();
        for scale in [1.0, 2.0] {
            let vals: Vec<f64> = [2.0, 2.0, 1.0, 3.0, 2.0, 1.0, 5.0]
                .iter()
                .map(|v| v * scale)
                .collect();
            lu.factor(&vals).unwrap();
            let x = [1.0, -2.0, 0.5];
            let a = [[4.0, 1.0, 0.0], [0.0, 3.0, 2.0], [1.0, 0.0, 5.0]];
            let mut b: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| a[i][j] * scale * x[j]).sum())
                .collect();
            lu.solve(&mut b).unwrap();
            let mut bt: Vec<f64> = (0..3)
                .map(|j| (0..3).map(|i| a[i][j] * scale * x[i]).sum())
                .collect();
            lu.solve_transpose(&mut bt).unwrap();
            for k in 0..3 {
                assert!((b[k] - x[k]).abs() < 1e-13);
                assert!((bt[k] - x[k]).abs() < 1e-13);
            }
        }
        assert_eq!(lu.factorizations, 2);
    }
}
