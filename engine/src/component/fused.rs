//! First and second derivatives from the same passes.
//!
//! An interior point asks at every iterate for the constraints' Jacobian and then for the
//! Lagrangian's Hessian at the same point, and a second-order pass carries first derivatives
//! too: the one vector pass of a component that asks for it
//! ([`super::ExplicitComponent::hessian_in_one_pass`]) seeds colour `a` in lane `a`, and row
//! `i`'s first-order part in that lane is `∂rᵢ/∂xⱼ` for the one column `j` of colour `a` that
//! row `i` touches. So a linearization that is told a Hessian will follow
//! (`Discipline::fuse_second_order`) can run that pass instead of the first-order ones, read
//! the partials from its first-order part, and keep every row's unweighted second
//! derivatives. The Hessian's call at the same inputs then only weighs them, and no
//! first-order pass runs at all.
//!
//! That holds only where the second-order colouring separates, in every row that has a
//! partial to read, the columns that were seeded. It is planned on the restricted
//! second-order passes (a constant table input, an output nobody weighs), so it is checked:
//! every partial the first-order passes would compute must be in a seeded column whose colour
//! no other seeded column shares in that row. Where that fails, [`FusedReads::new`] says
//! `None` and the two kinds of pass stay apart.
//!
//! The second derivatives are kept in the plan's read order, and weighed in that order, so the
//! Hessian is the same bits as the one computed at its own call.
//!
//! The hyper-dual passes (one per pair of colours) are left apart. They would save only their
//! first-order passes, the cheapest part, and on the cold SRHALE horizon
//! (`problems/srhale/path_horizon.yaml`) their partials' different rounding (num-dual's
//! quotient rule groups `inv·inv` differently on each type) took the solve from 107 to 130
//! iterations.

use super::hessian::Pass;
use super::sparsity::Pattern;
use foldhash::{HashMap, HashMapExt};

/// Where each partial is read from the second-order passes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FusedReads {
    /// (nonzero, colour): the partial is row `rows[nz]`'s first-order part in lane `colour`.
    pub by_colour: Vec<(usize, usize)>,
    /// Second derivatives the passes read in all, one per (pass, read).
    pub seconds: usize,
}

impl FusedReads {
    /// Plans the reads of the nonzeros listed in `reads` (the first-order passes' reads, by
    /// colour) from one vector pass seeding `seeds` (columns per colour, one lane each) and
    /// read as `passes` say; `None` when some partial cannot be read from it.
    pub fn new(
        pattern: &Pattern,
        reads: &[Vec<usize>],
        seeds: &[Vec<usize>],
        passes: &[Pass],
    ) -> Option<Self> {
        if passes.is_empty() {
            return None;
        }
        let mut colour_of = vec![None; pattern.ncols];
        for (k, columns) in seeds.iter().enumerate() {
            for &c in columns {
                colour_of[c] = Some(k);
            }
        }
        // per (row, colour), the seeded column met there, or a conflict
        let mut met: HashMap<(usize, usize), Option<usize>> = HashMap::new();
        for (&r, &c) in pattern.rows.iter().zip(&pattern.cols) {
            if let Some(k) = colour_of[c] {
                met.entry((r, k))
                    .and_modify(|seen| {
                        if *seen != Some(c) {
                            *seen = None;
                        }
                    })
                    .or_insert(Some(c));
            }
        }
        let mut by_colour = Vec::new();
        for &nz in reads.iter().flatten() {
            let (r, c) = (pattern.rows[nz], pattern.cols[nz]);
            let k = colour_of[c]?;
            if met.get(&(r, k)) != Some(&Some(c)) {
                return None;
            }
            by_colour.push((nz, k));
        }
        let seconds = passes.iter().map(|p| p.reads.len()).sum();
        Some(Self { by_colour, seconds })
    }
}

/// Adds `Σᵢ wᵢ ∂²rᵢ` into `values` from the second derivatives kept in the passes' read
/// order.
pub(crate) fn weigh(passes: &[Pass], seconds: &[f64], weights: &[f64], values: &mut [f64]) {
    let reads = passes.iter().flat_map(|p| &p.reads);
    for (&(row, entry), &second) in reads.zip(seconds) {
        values[entry] += weights[row] * second;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::autodiff::ExplicitKind;
    use crate::component::hessian::{HessianPlan, SecondOrder};
    use crate::component::{
        AutoDiff, ComputeError, Discipline, ExplicitComponent, Input, Inputs, Io, Output, Outputs,
        Sparsity, VarSpec,
    };
    use crate::scalar::Scalar;

    /// Two rows over three columns: row 0 reads columns 0 and 1, row 1 columns 1 and 2.
    fn pattern() -> Pattern {
        Pattern::new(2, 3, vec![(0, 0), (0, 1), (1, 1), (1, 2)])
    }

    fn first_order_reads(p: &Pattern) -> Vec<Vec<usize>> {
        let mut reads = vec![Vec::new(); p.colours];
        for (nz, &c) in p.cols.iter().enumerate() {
            reads[p.colour[c]].push(nz);
        }
        reads
    }

    /// The columns with an entry, per colour (as the adapter seeds them).
    fn seeds(p: &Pattern) -> Vec<Vec<usize>> {
        let mut seeds = vec![Vec::new(); p.colours];
        for (c, &k) in p.colour.iter().enumerate() {
            if p.cols.contains(&c) {
                seeds[k].push(c);
            }
        }
        seeds
    }

    #[test]
    fn every_partial_is_read_once_from_a_seeding_pass() {
        let p = pattern();
        let plan = HessianPlan::new(&p, &SecondOrder::default());
        let reads = first_order_reads(&p);
        let fused = FusedReads::new(&p, &reads, &seeds(&p), &plan.passes).unwrap();
        let mut read: Vec<usize> = fused.by_colour.iter().map(|&(nz, _)| nz).collect();
        read.sort_unstable();
        assert_eq!(read, [0, 1, 2, 3]);
        // each partial is read in its own column's colour
        for &(nz, k) in &fused.by_colour {
            assert_eq!(p.colour[p.cols[nz]], k);
        }
        assert_eq!(
            fused.seconds,
            plan.passes.iter().map(|p| p.reads.len()).sum::<usize>()
        );
    }

    #[test]
    fn a_colouring_of_fewer_rows_is_refused() {
        // coloured on row 1 alone, columns 0 and 1 share a colour, but row 0 touches both
        let p = pattern();
        let sub = Pattern::new(2, 3, vec![(1, 1), (1, 2)]);
        let plan = HessianPlan::new(&sub, &SecondOrder::default());
        let mut sub_seeds = seeds(&sub);
        // column 0 has no entry in `sub`; seeding it with column 1's colour is the conflict
        sub_seeds[sub.colour[1]].push(0);
        let reads = first_order_reads(&p);
        assert_eq!(FusedReads::new(&p, &reads, &sub_seeds, &plan.passes), None);
        // without column 0 seeded at all, its partial cannot be read either
        assert_eq!(
            FusedReads::new(&p, &reads, &seeds(&sub), &plan.passes),
            None
        );
    }

    #[test]
    fn the_kept_seconds_are_weighed_in_read_order() {
        let p = pattern();
        let plan = HessianPlan::new(&p, &SecondOrder::default());
        let n: usize = plan.passes.iter().map(|p| p.reads.len()).sum();
        let seconds: Vec<f64> = (1..=n).map(|k| k as f64).collect();
        let mut values = vec![0.0; plan.pattern.nnz()];
        weigh(&plan.passes, &seconds, &[2.0, 3.0], &mut values);
        let mut expected = vec![0.0; plan.pattern.nnz()];
        let mut k = 0;
        for pass in &plan.passes {
            for &(row, entry) in &pass.reads {
                k += 1;
                expected[entry] += [2.0, 3.0][row] * k as f64;
            }
        }
        assert_eq!(values, expected);
    }

    /// y = a·b² + sin(a)·c/b and z = 3c over `n` nodes, its Hessian in one pass.
    struct Nodes {
        n: usize,
        h: Option<([Input; 3], [Output; 2])>,
    }

    impl ExplicitComponent for Nodes {
        fn setup(&mut self, io: &mut Io) {
            let x = ["a", "b", "c"].map(|v| io.add_input(v, VarSpec::vector(self.n, 1.0)));
            let y = io.add_output("y", VarSpec::vector(self.n, 0.0));
            let z = io.add_output("z", VarSpec::vector(self.n, 0.0));
            for h in x {
                io.declare_partials(y, h, Sparsity::Diagonal);
            }
            io.declare_constant_partials(z, x[2], Sparsity::Diagonal);
            self.h = Some((x, [y, z]));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let ([a, b, c], [y, z]) = self.h.unwrap();
            for k in 0..self.n {
                let (a, b, c) = (i[a][k], i[b][k], i[c][k]);
                o[y][k] = a * b * b + a.sin() * c / b;
                o[z][k] = c * 3.0;
            }
            Ok(())
        }
        fn hessian_in_one_pass(&self) -> bool {
            true
        }
    }

    fn nodes(n: usize) -> AutoDiff<Nodes, ExplicitKind> {
        AutoDiff::explicit(Nodes { n, h: None }).unwrap()
    }

    fn partials(d: &mut dyn Discipline, x: &[f64]) -> Vec<f64> {
        let mut v = vec![f64::NAN; d.pattern().nnz()];
        d.linearize(x, &[], &mut v).unwrap();
        v
    }

    fn hessian(d: &mut dyn Discipline, x: &[f64], w: &[f64]) -> Vec<f64> {
        let mut v = vec![f64::NAN; d.hessian_pattern().unwrap().nnz()];
        d.weighted_hessian(x, &[], w, &mut v).unwrap();
        v
    }

    #[test]
    fn a_fused_linearization_gives_the_partials_and_then_the_same_hessian() {
        let n = 5;
        let (mut fused, mut apart) = (nodes(n), nodes(n));
        fused.fuse_second_order(true);
        let at = |s: f64| -> Vec<f64> { (0..3 * n).map(|k| 0.3 + s * k as f64).collect() };
        let (x1, x2) = (at(0.11), at(0.07));
        let w: Vec<f64> = (0..2 * n).map(|k| 1.0 - 0.3 * k as f64).collect();
        // the first linearization takes the first-order passes (they find the constant
        // partials); the second is fused
        assert_eq!(partials(&mut fused, &x1), partials(&mut apart, &x1));
        assert!(!fused.keeps_second_order());
        let (p, q) = (partials(&mut fused, &x2), partials(&mut apart, &x2));
        assert!(fused.keeps_second_order());
        // the same partials up to rounding: num-dual's quotient rule groups its terms
        // differently on the two number types
        for (a, b) in p.iter().zip(&q) {
            assert!((a - b).abs() <= 1e-14 * b.abs().max(1.0), "{a} vs {b}");
        }
        // against the derivatives by hand: ∂y/∂a = b² + c·cos a/b, ∂y/∂b = 2ab − c·sin a/b²,
        // ∂y/∂c = sin a/b, and z's constant ∂z/∂c = 3
        let pattern = fused.pattern().clone();
        for (nz, &got) in p.iter().enumerate() {
            let (row, col) = (pattern.rows[nz], pattern.cols[nz]);
            let k = row % n;
            let (a, b, c) = (x2[k], x2[n + k], x2[2 * n + k]);
            let exact = match (row / n, col / n) {
                (0, 0) => b * b + c * a.cos() / b,
                (0, 1) => 2.0 * a * b - c * a.sin() / (b * b),
                (0, 2) => a.sin() / b,
                (1, 2) => 3.0,
                other => unreachable!("{other:?} is not in the pattern"),
            };
            assert!(
                (got - exact).abs() <= 1e-14 * exact.abs().max(1.0),
                "{got} vs {exact}"
            );
        }
        // the Hessian at the same inputs only weighs what was kept: the same bits as the one
        // computed at its own call; at other inputs it is computed
        assert_eq!(hessian(&mut fused, &x2, &w), hessian(&mut apart, &x2, &w));
        assert_eq!(hessian(&mut fused, &x1, &w), hessian(&mut apart, &x1, &w));
        // turned off, nothing is kept
        fused.fuse_second_order(false);
        partials(&mut fused, &x1);
        assert!(!fused.keeps_second_order());
    }

    /// y = a²c, z = b², u = ab: coloured over the rows y and z alone, a and b share a colour,
    /// which row u would mix.
    struct Mixing {
        h: Option<([Input; 3], [Output; 3])>,
    }

    impl ExplicitComponent for Mixing {
        fn setup(&mut self, io: &mut Io) {
            let x = ["a", "b", "c"].map(|v| io.add_input(v, VarSpec::scalar(1.0)));
            let y = ["y", "z", "u"].map(|v| io.add_output(v, VarSpec::scalar(0.0)));
            io.declare_partials(y[0], x[0], Sparsity::Dense);
            io.declare_partials(y[0], x[2], Sparsity::Dense);
            io.declare_partials(y[1], x[1], Sparsity::Dense);
            io.declare_partials(y[2], x[0], Sparsity::Dense);
            io.declare_partials(y[2], x[1], Sparsity::Dense);
            self.h = Some((x, y));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let ([a, b, c], [y, z, u]) = self.h.unwrap();
            let (a, b, c) = (i.scalar(a), i.scalar(b), i.scalar(c));
            o.set(y, a * a * c);
            o.set(z, b * b);
            o.set(u, a * b);
            Ok(())
        }
        fn hessian_in_one_pass(&self) -> bool {
            true
        }
    }

    #[test]
    fn a_row_the_second_order_colouring_would_mix_keeps_the_passes_apart() {
        let mut d = AutoDiff::explicit(Mixing { h: None }).unwrap();
        d.restrict_second_order(&[], &[true, true, false]);
        d.fuse_second_order(true);
        let x = [1.5, -2.0, 0.5];
        partials(&mut d, &x);
        let v = partials(&mut d, &x);
        assert!(!d.keeps_second_order());
        let p = d.pattern().clone();
        let exact = |r: usize, c: usize| match (r, c) {
            (0, 0) => 2.0 * x[0] * x[2],
            (0, 2) => x[0] * x[0],
            (1, 1) => 2.0 * x[1],
            (2, 0) => x[1],
            (2, 1) => x[0],
            _ => unreachable!("not in the pattern"),
        };
        for (nz, got) in v.iter().enumerate() {
            assert_eq!(*got, exact(p.rows[nz], p.cols[nz]));
        }
        // with every row weighed, the colouring separates them and the pass is fused
        d.restrict_second_order(&[], &[]);
        partials(&mut d, &x);
        assert!(d.keeps_second_order());
    }
}
