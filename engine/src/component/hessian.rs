//! Second derivatives by second-order forward AD, with colouring.
//!
//! The Hessian of row `i` involves only the columns row `i` depends on. With the first-order
//! column colouring (no two columns of one colour share a row), one hyper-dual pass that seeds
//! colour `a` in the first direction and colour `b` in the second yields, in each row's
//! `ε₁ε₂` part, the single entry `∂²rᵢ/∂xⱼ∂xₖ` for the one column `j` of colour `a` and the one
//! column `k` of colour `b` that the row touches. Reading every row separately, not only the
//! weighted sum, keeps the recovery exact. A component with `C` colours costs `C(C+1)/2` passes,
//! whatever its size: a time-vectorized component with two diagonal inputs costs three.

use super::io::Linearity;
use super::sparsity::Pattern;
use foldhash::{HashMap, HashMapExt};

/// Declared second-order structure by partial position (output row, column): the linearity and
/// the column variable's key. Positions not listed are nonlinear.
pub(crate) type SecondOrder = HashMap<(usize, usize), (Linearity, usize)>;

/// Lower-triangle positions (row ≥ column) of second derivatives, in a discipline's column space
/// (inputs, then states).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HessianPattern {
    /// Row (the larger column index) of each entry.
    pub rows: Vec<usize>,
    /// Column (the smaller column index) of each entry.
    pub cols: Vec<usize>,
}

impl HessianPattern {
    /// Number of entries.
    pub fn nnz(&self) -> usize {
        self.rows.len()
    }
}

/// One hyper-dual pass: the colours seeded in each direction and what to read.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Pass {
    /// Colour seeded in ε₁.
    pub first: usize,
    /// Colour seeded in ε₂.
    pub second: usize,
    /// (output row, Hessian entry) pairs to read from `ε₁ε₂`.
    pub reads: Vec<(usize, usize)>,
}

/// The plan of second-order passes for a first-order pattern.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct HessianPlan {
    pub pattern: HessianPattern,
    pub passes: Vec<Pass>,
}

impl HessianPlan {
    /// Plans the passes for `p` (columns coloured), leaving out the pairs that `second` declares
    /// zero.
    pub fn new(p: &Pattern, second: &SecondOrder) -> Self {
        let vanishes = |r: usize, j: usize, k: usize| {
            let a = second.get(&(r, j));
            let b = second.get(&(r, k));
            let constant =
                |x: Option<&(Linearity, usize)>| matches!(x, Some((Linearity::Constant, _)));
            if constant(a) || constant(b) {
                return true;
            }
            matches!((a, b), (Some((Linearity::Linear, va)), Some((Linearity::Linear, vb))) if va == vb)
        };
        let mut row_cols: Vec<Vec<usize>> = vec![Vec::new(); p.nrows];
        for (&r, &c) in p.rows.iter().zip(&p.cols) {
            row_cols[r].push(c);
        }
        let mut index: HashMap<(usize, usize), usize> = HashMap::new();
        let mut pattern = HessianPattern::default();
        let mut by_pair: HashMap<(usize, usize), Vec<(usize, usize)>> = HashMap::new();
        for (r, cols) in row_cols.iter().enumerate() {
            for (a, &j) in cols.iter().enumerate() {
                for &k in &cols[..=a] {
                    if vanishes(r, j, k) {
                        continue;
                    }
                    let (hi, lo) = if j >= k { (j, k) } else { (k, j) };
                    let entry = *index.entry((hi, lo)).or_insert_with(|| {
                        pattern.rows.push(hi);
                        pattern.cols.push(lo);
                        pattern.rows.len() - 1
                    });
                    let (ca, cb) = (p.colour[j], p.colour[k]);
                    let key = if ca <= cb { (ca, cb) } else { (cb, ca) };
                    by_pair.entry(key).or_default().push((r, entry));
                }
            }
        }
        let mut passes: Vec<Pass> = by_pair
            .into_iter()
            .map(|((first, second), reads)| Pass {
                first,
                second,
                reads,
            })
            .collect();
        passes.sort_by_key(|p| (p.first, p.second));
        Self { pattern, passes }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::Sparsity;

    #[test]
    fn diagonal_blocks_need_a_fixed_number_of_passes() {
        // two diagonal inputs of n elements each feeding one n-vector output
        for n in [3, 300] {
            let mut pos = Sparsity::Diagonal.positions(n, n).unwrap();
            pos.extend(
                Sparsity::Diagonal
                    .positions(n, n)
                    .unwrap()
                    .into_iter()
                    .map(|(r, c)| (r, c + n)),
            );
            let plan = HessianPlan::new(&Pattern::new(n, 2 * n, pos), &SecondOrder::default());
            assert_eq!(plan.passes.len(), 3, "n = {n}");
            assert_eq!(plan.pattern.nnz(), 3 * n);
        }
    }
}
