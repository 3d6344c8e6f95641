//! A discipline linearized in two stages: an expensive first stage whose outputs are sparse in
//! its inputs, and a cheap second stage that reduces them (with the inputs) to dense outputs.
//!
//! A propeller's thrust depends on every station's chord and twist, so colouring its partials
//! needs a pass per station column. Its section loads depend on their own station only, so they
//! colour in a handful of passes, and the integral over the stations is cheap. Linearizing the
//! two stages apart and chaining them (`∂y/∂x = ∂g/∂x + ∂g/∂s · ∂s/∂x`) costs the loads' few
//! passes plus the integral's, instead of the whole model's many.
//!
//! The fused discipline (`full`) keeps the interface: its variables, its pattern, its values and
//! its second derivatives. The stages are matched to it by variable name at construction, and the
//! chained pattern is checked to lie inside the fused one's, so a declared partial that the
//! stages would drop is an error, not a silent zero.

use super::io::Io;
use super::sparsity::Pattern;
use super::traits::{ComputeError, Discipline, Kind};
use crate::component::HessianPattern;
use foldhash::HashMap;

/// Where a second-stage input comes from.
#[derive(Clone, Copy, Debug)]
enum Source {
    /// The fused discipline's input at this flat index.
    Input(usize),
    /// The first stage's output at this flat index (the fused discipline's output at `fused`).
    Stage { first: usize, fused: usize },
}

/// A fused explicit discipline whose linearization runs through two stages.
pub struct Staged {
    full: Box<dyn Discipline>,
    first: Box<dyn Discipline>,
    second: Box<dyn Discipline>,
    /// Per first-stage input: the fused input it reads.
    first_inputs: Vec<usize>,
    /// Per second-stage input: where it reads from.
    second_inputs: Vec<Source>,
    /// Fused entries copied from a first-stage entry: (fused nz, first nz).
    first_copies: Vec<(usize, usize)>,
    /// Fused entries copied from a second-stage entry wrt a fused input: (fused nz, second nz).
    second_copies: Vec<(usize, usize)>,
    /// Chain-rule products added into fused entries: (fused nz, second nz, first nz).
    products: Vec<(usize, usize, usize)>,
    x1: Vec<f64>,
    y1: Vec<f64>,
    x2: Vec<f64>,
    j1: Vec<f64>,
    j2: Vec<f64>,
}

impl std::fmt::Debug for Staged {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Staged")
            .field("first_passes", &self.first.dual_passes())
            .field("second_passes", &self.second.dual_passes())
            .field("products", &self.products.len())
            .finish_non_exhaustive()
    }
}

/// Flat index of element `k` of variable `name` among `vars`, checking the sizes agree.
fn locate(io_vars: &[super::io::Variable], name: &str, size: usize) -> Result<usize, String> {
    let v = io_vars
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("the fused discipline has no variable `{name}`"))?;
    if v.size() != size {
        return Err(format!(
            "`{name}` has {} elements in the fused discipline but {size} in a stage",
            v.size()
        ));
    }
    Ok(v.offset)
}

fn entry_map(p: &Pattern) -> HashMap<(usize, usize), usize> {
    (0..p.nnz())
        .map(|nz| ((p.rows[nz], p.cols[nz]), nz))
        .collect()
}

impl Staged {
    /// Chains `first` (reading the fused inputs) and `second` (reading fused inputs and the
    /// first's outputs, by name) behind `full`, which must compute the union of their outputs.
    pub fn new(
        full: Box<dyn Discipline>,
        first: Box<dyn Discipline>,
        second: Box<dyn Discipline>,
    ) -> Result<Self, String> {
        if [&full, &first, &second]
            .iter()
            .any(|d| d.kind() != Kind::Explicit)
        {
            return Err("a staged discipline chains explicit disciplines only".into());
        }
        let (fio, io1, io2): (&Io, &Io, &Io) = (full.io(), first.io(), second.io());
        let mut first_inputs = Vec::with_capacity(io1.input_len());
        for v in io1.inputs() {
            let at = locate(fio.inputs(), &v.name, v.size())?;
            first_inputs.extend(at..at + v.size());
        }
        // each stage's output rows in the fused discipline's rows; every fused row covered once
        let mut covered = vec![false; fio.output_len()];
        let mut rows = [vec![0; io1.output_len()], vec![0; io2.output_len()]];
        for (stage, io) in [io1, io2].into_iter().enumerate() {
            for v in io.outputs() {
                let at = locate(fio.outputs(), &v.name, v.size())?;
                for k in 0..v.size() {
                    if std::mem::replace(&mut covered[at + k], true) {
                        return Err(format!("both stages compute `{}`", v.name));
                    }
                    rows[stage][v.offset + k] = at + k;
                }
            }
        }
        if let Some(k) = covered.iter().position(|c| !c) {
            return Err(format!(
                "fused output element {k} is computed by neither stage"
            ));
        }
        let [first_rows, second_rows] = rows;
        let mut second_inputs = Vec::with_capacity(io2.input_len());
        for v in io2.inputs() {
            if let Some(o) = io1.outputs().iter().find(|o| o.name == v.name) {
                let fused = locate(fio.outputs(), &v.name, v.size())?;
                if o.size() != v.size() {
                    return Err(format!("`{}` differs in size between the stages", v.name));
                }
                second_inputs.extend((0..v.size()).map(|k| Source::Stage {
                    first: o.offset + k,
                    fused: fused + k,
                }));
            } else {
                let at = locate(fio.inputs(), &v.name, v.size())?;
                second_inputs.extend((at..at + v.size()).map(Source::Input));
            }
        }
        // the fused pattern's entries, and the stages' in fused coordinates
        let fused = entry_map(full.pattern());
        let mut first_by_row: Vec<Vec<(usize, usize)>> = vec![Vec::new(); io1.output_len()];
        let (p1, p2) = (first.pattern(), second.pattern());
        for nz in 0..p1.nnz() {
            first_by_row[p1.rows[nz]].push((first_inputs[p1.cols[nz]], nz));
        }
        let at = |row: usize, col: usize| -> Result<usize, String> {
            fused.get(&(row, col)).copied().ok_or_else(|| {
                format!(
                    "the stages give a partial of output element {row} wrt input element {col} \
                     that the fused discipline does not declare"
                )
            })
        };
        let mut first_copies = Vec::new();
        for nz in 0..p1.nnz() {
            first_copies.push((at(first_rows[p1.rows[nz]], first_inputs[p1.cols[nz]])?, nz));
        }
        let (mut second_copies, mut products) = (Vec::new(), Vec::new());
        for nz in 0..p2.nnz() {
            let row = second_rows[p2.rows[nz]];
            match second_inputs[p2.cols[nz]] {
                Source::Input(col) => second_copies.push((at(row, col)?, nz)),
                Source::Stage { first: t, .. } => {
                    for &(col, nz1) in &first_by_row[t] {
                        products.push((at(row, col)?, nz, nz1));
                    }
                }
            }
        }
        let (n1, m1, n2) = (io1.input_len(), io1.output_len(), io2.input_len());
        let (nz1, nz2) = (p1.nnz(), p2.nnz());
        Ok(Self {
            full,
            first,
            second,
            first_inputs,
            second_inputs,
            first_copies,
            second_copies,
            products,
            x1: vec![0.0; n1],
            y1: vec![0.0; m1],
            x2: vec![0.0; n2],
            j1: vec![0.0; nz1],
            j2: vec![0.0; nz2],
        })
    }
}

impl Discipline for Staged {
    fn io(&self) -> &Io {
        self.full.io()
    }

    fn kind(&self) -> Kind {
        Kind::Explicit
    }

    fn pattern(&self) -> &Pattern {
        self.full.pattern()
    }

    fn dual_passes(&self) -> usize {
        self.first.dual_passes() + self.second.dual_passes()
    }

    fn solve(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), ComputeError> {
        self.full.solve(inputs, outputs)
    }

    fn residuals(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        residuals: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.full.residuals(inputs, outputs, residuals)
    }

    fn hessian_pattern(&self) -> Option<&HessianPattern> {
        self.full.hessian_pattern()
    }

    fn restrict_second_order(&mut self, columns: &[bool], rows: &[bool]) {
        self.full.restrict_second_order(columns, rows);
    }

    fn second_order_passes(&self) -> usize {
        self.full.second_order_passes()
    }

    fn weighted_hessian(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        weights: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.full.weighted_hessian(inputs, outputs, weights, values)
    }

    fn linearize(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        for (x, &k) in self.x1.iter_mut().zip(&self.first_inputs) {
            *x = inputs[k];
        }
        // the intermediate values: the fused outputs when given, else the first stage's
        let given = outputs.len() == self.full.io().output_len();
        if !given {
            self.first.solve(&self.x1, &mut self.y1)?;
        }
        for (x, s) in self.x2.iter_mut().zip(&self.second_inputs) {
            *x = match *s {
                Source::Input(k) => inputs[k],
                Source::Stage { fused, .. } if given => outputs[fused],
                Source::Stage { first, .. } => self.y1[first],
            };
        }
        self.first.linearize(&self.x1, &[], &mut self.j1)?;
        self.second.linearize(&self.x2, &[], &mut self.j2)?;
        values.fill(0.0);
        for &(nz, k) in &self.first_copies {
            values[nz] = self.j1[k];
        }
        for &(nz, k) in &self.second_copies {
            values[nz] += self.j2[k];
        }
        for &(nz, k2, k1) in &self.products {
            values[nz] += self.j2[k2] * self.j1[k1];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::{AutoDiff, ExplicitComponent, Inputs, Outputs, Sparsity, VarSpec};
    use crate::scalar::Scalar;

    /// Which part of `s_i = p x_i²`, `y = q Σ s_i + p` a component computes.
    #[derive(Clone, Copy, Debug, PartialEq)]
    enum Part {
        /// Both, from x, p, q (declaring `y` wrt `x` only when the flag is set).
        Fused(bool),
        /// `s` from x and p.
        Square,
        /// `y` from s, p and q.
        Reduce,
    }

    #[derive(Clone, Copy, Debug)]
    struct Model(Part);

    impl ExplicitComponent for Model {
        fn setup(&mut self, io: &mut Io) {
            let scalar = |io: &mut Io, name: &str, v: f64| io.add_input(name, VarSpec::scalar(v));
            match self.0 {
                Part::Fused(full) => {
                    let x = io.add_input("x", VarSpec::vector(3, 1.0));
                    let (p, q) = (scalar(io, "p", 2.0), scalar(io, "q", 3.0));
                    let s = io.add_output("s", VarSpec::vector(3, 0.0));
                    let y = io.add_output("y", VarSpec::scalar(0.0));
                    io.declare_partials(s, x, Sparsity::Diagonal);
                    io.declare_partials(s, p, Sparsity::Dense);
                    if full {
                        io.declare_partials(y, x, Sparsity::Dense);
                    }
                    io.declare_partials(y, p, Sparsity::Dense);
                    io.declare_partials(y, q, Sparsity::Dense);
                }
                Part::Square => {
                    let x = io.add_input("x", VarSpec::vector(3, 1.0));
                    let p = scalar(io, "p", 2.0);
                    let s = io.add_output("s", VarSpec::vector(3, 0.0));
                    io.declare_partials(s, x, Sparsity::Diagonal);
                    io.declare_partials(s, p, Sparsity::Dense);
                }
                Part::Reduce => {
                    let s = io.add_input("s", VarSpec::vector(3, 0.0));
                    let (p, q) = (scalar(io, "p", 2.0), scalar(io, "q", 3.0));
                    let y = io.add_output("y", VarSpec::scalar(0.0));
                    for i in [s, p, q] {
                        io.declare_partials(y, i, Sparsity::Dense);
                    }
                }
            }
        }

        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let v = i.as_slice();
            let out = o.as_mut_slice();
            match self.0 {
                Part::Fused(_) => {
                    let (p, q) = (v[3], v[4]);
                    let mut sum = S::constant(0.0);
                    for k in 0..3 {
                        out[k] = p * v[k] * v[k];
                        sum += out[k];
                    }
                    out[3] = q * sum + p;
                }
                Part::Square => {
                    for k in 0..3 {
                        out[k] = v[3] * v[k] * v[k];
                    }
                }
                Part::Reduce => out[0] = v[4] * (v[0] + v[1] + v[2]) + v[3],
            }
            Ok(())
        }
    }

    fn staged(fused: Part, second: Part) -> Result<Staged, String> {
        Staged::new(
            Box::new(AutoDiff::explicit(Model(fused))?),
            Box::new(AutoDiff::explicit(Model(Part::Square))?),
            Box::new(AutoDiff::explicit(Model(second))?),
        )
    }

    #[test]
    fn the_chained_partials_equal_the_fused_ones() {
        let mut fused = AutoDiff::explicit(Model(Part::Fused(true))).unwrap();
        let mut chained = staged(Part::Fused(true), Part::Reduce).unwrap();
        let x = [0.5, -1.5, 2.0, 1.25, -0.75];
        let mut y = vec![0.0; 4];
        chained.solve(&x, &mut y).unwrap();
        let (mut a, mut b) = (
            vec![0.0; fused.pattern().nnz()],
            vec![0.0; chained.pattern().nnz()],
        );
        fused.linearize(&x, &y, &mut a).unwrap();
        chained.linearize(&x, &y, &mut b).unwrap();
        assert_eq!(a, b);
        // dy/dx_k = 2 q p x_k, through s
        let p = chained.pattern();
        let nz = (0..p.nnz())
            .find(|&k| p.rows[k] == 3 && p.cols[k] == 2)
            .unwrap();
        assert_eq!(b[nz], 2.0 * -0.75 * 1.25 * 2.0);
        // the intermediate values computed when the outputs are not given
        let mut c = b.clone();
        chained.linearize(&x, &[], &mut c).unwrap();
        assert_eq!(b, c);
    }

    #[test]
    fn a_chained_partial_the_fused_pattern_lacks_is_an_error() {
        let e = staged(Part::Fused(false), Part::Reduce).unwrap_err();
        assert!(e.contains("does not declare"), "{e}");
        // a stage output the fused discipline does not have
        let e = Staged::new(
            Box::new(AutoDiff::explicit(Model(Part::Square)).unwrap()),
            Box::new(AutoDiff::explicit(Model(Part::Square)).unwrap()),
            Box::new(AutoDiff::explicit(Model(Part::Reduce)).unwrap()),
        )
        .unwrap_err();
        assert!(e.contains("no variable `y`"), "{e}");
    }
}
