//! The blanket adapter from a generic component to the erased [`Discipline`].
//!
//! It evaluates in `f64` and linearizes by seeding `Dual64` numbers, one pass per column colour of
//! the declared sparsity ([`Pattern`]). The dual buffers are allocated once, at construction, and
//! reused on every linearization. An implicit component's states are found by a damped Newton
//! iteration on its own residuals, with the Jacobian from the same dual passes.

use super::fused::{self, FusedReads};
use super::hessian::{HessianPattern, HessianPlan, SecondOrder};
use super::io::{Inputs, Io, Linearity, Outputs, PartialWrt};
use super::sparsity::{Pattern, Sparsity};
use super::traits::{ComputeError, Discipline, ExplicitComponent, ImplicitComponent, Kind};
use super::wide_pass::{self, Seeding};
use nalgebra::{Const, U1};
use nalgebra::{DMatrix, DVector};
use num_dual::{Derivative, Dual64, DualSVec64, HyperDual64};
use std::marker::PhantomData;

/// Marker: the wrapped component is explicit.
#[derive(Debug)]
pub struct ExplicitKind;
/// Marker: the wrapped component is implicit.
#[derive(Debug)]
pub struct ImplicitKind;

/// The first-order passes: the colour count, the columns seeded and the nonzeros read per colour.
type FirstOrderPasses = (usize, Vec<Vec<usize>>, Vec<Vec<usize>>);

/// A generic component made into an object-safe [`Discipline`] with AD partials.
#[derive(Debug)]
pub struct AutoDiff<C, K> {
    component: C,
    io: Io,
    pattern: Pattern,
    /// Colours of the first-order passes: the pattern's, or fewer over the active columns
    /// after `restrict_first_order`.
    colours: usize,
    /// Columns to seed, per colour.
    seeds: Vec<Vec<usize>>,
    /// Nonzero indices to read, per colour.
    reads: Vec<Vec<usize>>,
    /// Nonzeros in columns held constant (`restrict_first_order`): written as zero, not computed.
    inactive: Vec<usize>,
    /// The whole pattern's colour count, seeds and reads, to go back to.
    whole: FirstOrderPasses,
    /// The columns that move (all, unless `restrict_first_order` said otherwise).
    moving: Vec<bool>,
    /// The columns whose every partial is declared constant.
    constant: Vec<bool>,
    /// The constant columns' partials among the moving ones, once computed: later
    /// linearizations write them and seed only the other columns.
    kept: Option<Vec<(usize, f64)>>,
    dual_in: Vec<Dual64>,
    dual_states: Vec<Dual64>,
    dual_out: Vec<Dual64>,
    /// The second-order passes, planned on first use: a model that restricts them (the
    /// monolithic driver) never pays for the plan over the whole pattern.
    plan: std::sync::OnceLock<HessianPlan>,
    /// Columns to seed per colour of the second-order passes (the first-order colouring, or a
    /// finer one over the active columns after `restrict_second_order`).
    hyper_seeds: Vec<Vec<usize>>,
    /// The declared linearity of each partial, for replanning the second-order passes.
    second: SecondOrder,
    hyper_in: Vec<HyperDual64>,
    hyper_states: Vec<HyperDual64>,
    hyper_out: Vec<HyperDual64>,
    lane_in: Vec<DualSVec64<LANES>>,
    lane_out: Vec<DualSVec64<LANES>>,
    /// Whether linearizations keep their second derivatives (`fuse_second_order`).
    fuse: bool,
    /// Where the partials are read from the second-order passes, planned at the first fused
    /// linearization; `Some(None)` when they cannot be.
    fused: Option<Option<FusedReads>>,
    /// The second derivatives the last fused linearization kept, in the plan's read order.
    seconds: Vec<f64>,
    /// The inputs they were computed at; `None` when there are none for the current plan.
    seconds_at: Option<Vec<f64>>,
    _kind: PhantomData<K>,
}

/// Colours seeded together in one vector-dual pass of an explicit linearization. Work that does
/// not depend on the seeds (table lookups, branch decisions, a root's bracketing in `f64`) is done
/// once for eight colours instead of once per colour.
const LANES: usize = 8;

/// Colours above which an explicit linearization takes the vector-dual passes (below it the
/// scalar duals' lighter arithmetic wins).
const LANE_THRESHOLD: usize = 2;

impl<C: ExplicitComponent> AutoDiff<C, ExplicitKind> {
    /// Runs the component's `setup` and prepares its pattern and buffers.
    pub fn explicit(component: C) -> Result<Self, String> {
        Self::explicit_on(component, 1)
    }

    /// As [`AutoDiff::explicit`], for a component vectorized over `nodes` time nodes.
    pub fn explicit_on(mut component: C, nodes: usize) -> Result<Self, String> {
        let mut io = Io::with_nodes(nodes);
        component.setup(&mut io);
        Self::prepared(component, io, false)
    }
}

impl<C: ImplicitComponent> AutoDiff<C, ImplicitKind> {
    /// Runs the component's `setup` and prepares its pattern and buffers.
    pub fn implicit(component: C) -> Result<Self, String> {
        Self::implicit_on(component, 1)
    }

    /// As [`AutoDiff::implicit`], for a component vectorized over `nodes` time nodes.
    pub fn implicit_on(mut component: C, nodes: usize) -> Result<Self, String> {
        let mut io = Io::with_nodes(nodes);
        component.setup(&mut io);
        Self::prepared(component, io, true)
    }
}

impl<C, K> AutoDiff<C, K> {
    fn prepared(component: C, io: Io, implicit: bool) -> Result<Self, String> {
        if !io.errors().is_empty() {
            return Err(io.errors().join("; "));
        }
        if implicit && io.outputs().is_empty() {
            return Err("an implicit component needs at least one state".into());
        }
        let (pattern, second) = build_pattern(&io, implicit)?;
        let seeds = seeds_of(&pattern);
        let mut reads = vec![Vec::new(); pattern.colours];
        for (nz, &c) in pattern.cols.iter().enumerate() {
            reads[pattern.colour[c]].push(nz);
        }
        let whole = (pattern.colours, seeds.clone(), reads.clone());
        let moving = vec![true; pattern.ncols];
        let mut constant = vec![false; pattern.ncols];
        let mut varying = vec![false; pattern.ncols];
        for (&r, &c) in pattern.rows.iter().zip(&pattern.cols) {
            match second.get(&(r, c)) {
                Some((Linearity::Constant, _)) => constant[c] = true,
                _ => varying[c] = true,
            }
        }
        for (k, v) in constant.iter_mut().zip(&varying) {
            *k &= !v;
        }
        let (n_in, n_out) = (io.input_len(), io.output_len());
        let plan = std::sync::OnceLock::new();
        let hyper_seeds = seeds.clone();
        let zero = HyperDual64::from(0.0);
        Ok(Self {
            plan,
            hyper_seeds,
            second,
            hyper_in: vec![zero; n_in],
            hyper_states: vec![zero; if implicit { n_out } else { 0 }],
            hyper_out: vec![zero; n_out],
            component,
            io,
            colours: pattern.colours,
            pattern,
            seeds,
            reads,
            inactive: Vec::new(),
            whole,
            moving,
            constant,
            kept: None,
            dual_in: vec![Dual64::from(0.0); n_in],
            dual_states: vec![Dual64::from(0.0); if implicit { n_out } else { 0 }],
            dual_out: vec![Dual64::from(0.0); n_out],
            // only explicit components take the vector-dual passes
            lane_in: vec![DualSVec64::from_re(0.0); if implicit { 0 } else { n_in }],
            lane_out: vec![DualSVec64::from_re(0.0); if implicit { 0 } else { n_out }],
            fuse: false,
            fused: None,
            seconds: Vec::new(),
            seconds_at: None,
            _kind: PhantomData,
        })
    }

    /// The second-order passes (planned over the whole pattern unless restricted).
    fn plan(&self) -> &HessianPlan {
        self.plan
            .get_or_init(|| HessianPlan::new(&self.pattern, &self.second))
    }

    /// The wrapped component.
    pub fn component(&self) -> &C {
        &self.component
    }

    /// Replans the second-order passes over the pattern's entries in the marked columns and
    /// rows only, recoloured: a constant table input of a vectorized component, or an output
    /// nobody weighs, then costs no passes.
    fn restrict_plan(&mut self, columns: &[bool], rows: &[bool]) {
        let p = &self.pattern;
        let col = |c: usize| columns.get(c).copied().unwrap_or(true);
        let row = |r: usize| rows.get(r).copied().unwrap_or(true);
        let positions: Vec<(usize, usize)> = p
            .rows
            .iter()
            .zip(&p.cols)
            .filter(|&(&r, &c)| row(r) && col(c))
            .map(|(&r, &c)| (r, c))
            .collect();
        let sub = Pattern::new(p.nrows, p.ncols, positions);
        self.plan = std::sync::OnceLock::from(HessianPlan::new(&sub, &self.second));
        self.hyper_seeds = seeds_of(&sub);
        self.forget_fused();
    }

    /// Drops the fused reads and the kept second derivatives: the passes they were planned
    /// on have changed.
    fn forget_fused(&mut self) {
        self.fused = None;
        self.seconds_at = None;
    }

    /// Marks the columns that move and replans the first-order passes over them. The entries
    /// of the other columns are written as zero: the caller holds those columns constant, so
    /// their partials would be computed and never read.
    fn restrict_first(&mut self, columns: &[bool]) {
        self.moving = (0..self.pattern.ncols)
            .map(|c| columns.get(c).copied().unwrap_or(true))
            .collect();
        self.kept = None;
        self.forget_fused();
        let moving = self.moving.clone();
        self.plan_first(&moving);
        self.inactive = (0..self.pattern.nnz())
            .filter(|&nz| !self.moving[self.pattern.cols[nz]])
            .collect();
    }

    /// Plans the first-order passes to seed the marked columns only (the whole pattern's passes
    /// when every column with an entry is marked).
    fn plan_first(&mut self, seeded: &[bool]) {
        let p = &self.pattern;
        if p.cols.iter().all(|&c| seeded[c]) {
            (self.colours, self.seeds, self.reads) = self.whole.clone();
            return;
        }
        let positions: Vec<(usize, usize)> = p
            .rows
            .iter()
            .zip(&p.cols)
            .filter(|&(_, &c)| seeded[c])
            .map(|(&r, &c)| (r, c))
            .collect();
        let sub = Pattern::new(p.nrows, p.ncols, positions);
        let mut reads = vec![Vec::new(); sub.colours];
        for (nz, &c) in p.cols.iter().enumerate() {
            if seeded[c] {
                reads[sub.colour[c]].push(nz);
            }
        }
        self.seeds = seeds_of(&sub);
        self.reads = reads;
        self.colours = sub.colours;
    }

    /// Before the passes: the held columns' entries as zero, the kept constant ones.
    fn write_known(&self, values: &mut [f64]) {
        for &nz in &self.inactive {
            values[nz] = 0.0;
        }
        for &(nz, v) in self.kept.iter().flatten() {
            values[nz] = v;
        }
    }

    /// After the first passes: keeps the constant columns' partials and replans the passes
    /// without them.
    fn keep_constants(&mut self, values: &[f64]) {
        if self.kept.is_some() {
            return;
        }
        let (p, moving, constant) = (&self.pattern, &self.moving, &self.constant);
        let kept: Vec<(usize, f64)> = (0..p.nnz())
            .filter(|&nz| moving[p.cols[nz]] && constant[p.cols[nz]])
            .map(|nz| (nz, values[nz]))
            .collect();
        let any = !kept.is_empty();
        self.kept = Some(kept);
        if any {
            let seeded: Vec<bool> = moving.iter().zip(constant).map(|(m, c)| *m && !c).collect();
            self.plan_first(&seeded);
            self.forget_fused();
        }
    }

    fn check_finite(&self, values: &[f64], what: &str) -> Result<(), ComputeError> {
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            let var = self
                .io
                .outputs()
                .iter()
                .find(|v| k >= v.offset && k < v.offset + v.size())
                .map(|v| v.name.as_str())
                .unwrap_or("?");
            return Err(ComputeError::new(format!(
                "{what} `{var}` is {} (element {k})",
                values[k]
            )));
        }
        Ok(())
    }

    /// Loads real parts into the dual buffers and seeds colour `k`.
    fn seed(&mut self, inputs: &[f64], states: &[f64], k: usize) {
        let n_in = self.dual_in.len();
        for (d, &v) in self.dual_in.iter_mut().zip(inputs) {
            *d = Dual64::new(v, 0.0);
        }
        for (d, &v) in self.dual_states.iter_mut().zip(states) {
            *d = Dual64::new(v, 0.0);
        }
        for &c in &self.seeds[k] {
            if c < n_in {
                self.dual_in[c].eps = 1.0;
            } else {
                self.dual_states[c - n_in].eps = 1.0;
            }
        }
    }

    /// Loads real parts into the hyper-dual buffers and seeds pass `k`'s two colours.
    fn seed_hyper(&mut self, inputs: &[f64], states: &[f64], k: usize) {
        let n_in = self.hyper_in.len();
        for (d, &v) in self.hyper_in.iter_mut().zip(inputs) {
            *d = HyperDual64::from(v);
        }
        for (d, &v) in self.hyper_states.iter_mut().zip(states) {
            *d = HyperDual64::from(v);
        }
        let pass = &self.plan().passes[k];
        for (colour, first) in [(pass.first, true), (pass.second, false)] {
            for &c in &self.hyper_seeds[colour] {
                let d = if c < n_in {
                    &mut self.hyper_in[c]
                } else {
                    &mut self.hyper_states[c - n_in]
                };
                if first {
                    d.eps1 = 1.0;
                } else {
                    d.eps2 = 1.0;
                }
            }
        }
    }

    fn harvest_hyper(&self, k: usize, weights: &[f64], values: &mut [f64]) {
        for &(row, entry) in &self.plan().passes[k].reads {
            values[entry] += weights[row] * self.hyper_out[row].eps1eps2;
        }
    }

    /// Loads real parts into the vector-dual buffers and seeds colours `first..first + LANES`,
    /// colour `first + j` on lane `j`.
    fn seed_lanes(&mut self, inputs: &[f64], first: usize) {
        for (d, &v) in self.lane_in.iter_mut().zip(inputs) {
            *d = DualSVec64::from_re(v);
        }
        for j in 0..LANES.min(self.colours - first) {
            for &c in &self.seeds[first + j] {
                self.lane_in[c].eps = Derivative::derivative_generic(Const::<LANES>, U1, j);
            }
        }
    }

    fn harvest_lanes(&self, first: usize, values: &mut [f64]) {
        for j in 0..LANES.min(self.colours - first) {
            for &nz in &self.reads[first + j] {
                let eps = &self.lane_out[self.pattern.rows[nz]].eps;
                values[nz] = eps.0.as_ref().map_or(0.0, |d| d[j]);
            }
        }
    }

    fn harvest(&self, k: usize, values: &mut [f64]) {
        for &nz in &self.reads[k] {
            values[nz] = self.dual_out[self.pattern.rows[nz]].eps;
        }
    }
}

/// The columns to seed for each colour of `p` (those with at least one entry).
fn seeds_of(p: &Pattern) -> Vec<Vec<usize>> {
    let mut seeds = vec![Vec::new(); p.colours];
    let mut has_entry = vec![false; p.ncols];
    for &c in &p.cols {
        has_entry[c] = true;
    }
    for (c, &k) in p.colour.iter().enumerate() {
        if has_entry[c] {
            seeds[k].push(c);
        }
    }
    seeds
}

/// The partials' pattern and, per position, what is known of its second derivatives (with the
/// column variable's key: input `j` is `j`, state `j` is `inputs + j`).
fn build_pattern(io: &Io, implicit: bool) -> Result<(Pattern, SecondOrder), String> {
    let n_in = io.input_len();
    let n_vars = io.inputs().len();
    let mut positions = Vec::new();
    let mut second = SecondOrder::default();
    let mut add = |of: usize,
                   wrt: PartialWrt,
                   sparsity: &Sparsity,
                   linearity: Linearity|
     -> Result<(), String> {
        let out = io
            .outputs()
            .get(of)
            .ok_or_else(|| format!("partials declared of unknown output #{of}"))?;
        let (var, col0, key) = match wrt {
            PartialWrt::Input(j) => (io.inputs().get(j), 0, j),
            PartialWrt::Output(j) => (io.outputs().get(j), n_in, n_vars + j),
        };
        let var = var.ok_or("partials declared with respect to an unknown variable")?;
        let block = sparsity
            .positions(out.size(), var.size())
            .map_err(|e| format!("partials of `{}` wrt `{}`: {e}", out.name, var.name))?;
        for (r, c) in block {
            let at = (out.offset + r, col0 + var.offset + c);
            positions.push(at);
            if linearity != Linearity::Nonlinear {
                second.insert(at, (linearity, key));
            }
        }
        Ok(())
    };
    // no declarations means dense, unless the component is piecewise constant: it has none
    if io.partials().is_empty() && !io.is_piecewise_constant() {
        for of in 0..io.outputs().len() {
            for j in 0..io.inputs().len() {
                add(
                    of,
                    PartialWrt::Input(j),
                    &Sparsity::Dense,
                    Linearity::Nonlinear,
                )?;
            }
            if implicit {
                for j in 0..io.outputs().len() {
                    add(
                        of,
                        PartialWrt::Output(j),
                        &Sparsity::Dense,
                        Linearity::Nonlinear,
                    )?;
                }
            }
        }
    } else {
        for p in io.partials() {
            if !implicit && matches!(p.wrt, PartialWrt::Output(_)) {
                return Err("an explicit component cannot declare partials wrt its outputs".into());
            }
            add(p.of, p.wrt, &p.sparsity, p.linearity)?;
        }
    }
    let ncols = n_in + if implicit { io.output_len() } else { 0 };
    Ok((Pattern::new(io.output_len(), ncols, positions), second))
}

impl<C: ExplicitComponent> Discipline for AutoDiff<C, ExplicitKind> {
    fn io(&self) -> &Io {
        &self.io
    }

    fn kind(&self) -> Kind {
        Kind::Explicit
    }

    fn pattern(&self) -> &Pattern {
        &self.pattern
    }

    fn solve(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), ComputeError> {
        self.component
            .compute(&Inputs::new(inputs), &mut Outputs::new(outputs))?;
        self.check_finite(outputs, "output")
    }

    fn residuals(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        residuals: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.solve(inputs, residuals)?;
        for (r, &y) in residuals.iter_mut().zip(outputs) {
            *r = y - *r;
        }
        Ok(())
    }

    fn linearize(
        &mut self,
        inputs: &[f64],
        _outputs: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        if let Some(done) = self.linearize_fused(inputs, values) {
            return done;
        }
        self.write_known(values);
        if self.colours > LANE_THRESHOLD {
            let seeding = Seeding {
                inputs,
                n_out: self.lane_out.len(),
                seeds: &self.seeds,
            };
            // three to seven colours: one pass of exactly that width; else eight lanes a pass
            let wide = wide_pass::linearize(
                &self.component,
                &seeding,
                &self.reads,
                &self.pattern.rows,
                values,
            );
            match wide {
                Some(done) => done?,
                None => {
                    for first in (0..self.colours).step_by(LANES) {
                        self.seed_lanes(inputs, first);
                        self.component.compute(
                            &Inputs::new(&self.lane_in),
                            &mut Outputs::new(&mut self.lane_out),
                        )?;
                        self.harvest_lanes(first, values);
                    }
                }
            }
        } else {
            for k in 0..self.colours {
                self.seed(inputs, &[], k);
                self.component.compute(
                    &Inputs::new(&self.dual_in),
                    &mut Outputs::new(&mut self.dual_out),
                )?;
                self.harvest(k, values);
            }
        }
        check_partials_finite(values)?;
        self.keep_constants(values);
        Ok(())
    }

    fn dual_passes(&self) -> usize {
        match self.colours {
            c if c > LANE_THRESHOLD => c.div_ceil(LANES),
            c => c,
        }
    }

    fn hessian_pattern(&self) -> Option<&HessianPattern> {
        Some(&self.plan().pattern)
    }

    fn restrict_first_order(&mut self, columns: &[bool]) {
        self.restrict_first(columns);
    }

    fn restrict_second_order(&mut self, columns: &[bool], rows: &[bool]) {
        self.restrict_plan(columns, rows);
    }

    fn fuse_second_order(&mut self, on: bool) {
        self.fuse = on;
        if !on {
            self.forget_fused();
            self.seconds = Vec::new();
        }
    }

    fn second_order_passes(&self) -> usize {
        self.plan().passes.len()
    }

    fn weighted_hessian(
        &mut self,
        inputs: &[f64],
        _outputs: &[f64],
        weights: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        values.fill(0.0);
        if self.seconds_at.as_deref() == Some(inputs) {
            fused::weigh(&self.plan().passes, &self.seconds, weights, values);
            return check_partials_finite(values);
        }
        let plan = self.plan();
        if plan.passes.len() > 1 && self.component.hessian_in_one_pass() {
            let seeding = Seeding {
                inputs,
                n_out: self.hyper_out.len(),
                seeds: &self.hyper_seeds,
            };
            let vector = wide_pass::weighted_hessian(
                &self.component,
                &seeding,
                &plan.passes,
                weights,
                values,
            );
            if let Some(done) = vector {
                done?;
                return check_partials_finite(values);
            }
        }
        for k in 0..self.plan().passes.len() {
            self.seed_hyper(inputs, &[], k);
            self.component.compute(
                &Inputs::new(&self.hyper_in),
                &mut Outputs::new(&mut self.hyper_out),
            )?;
            self.harvest_hyper(k, weights, values);
        }
        check_partials_finite(values)
    }
}

fn check_partials_finite(values: &[f64]) -> Result<(), ComputeError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(ComputeError::new(format!(
            "partial derivative #{k} is {}",
            values[k]
        ))),
        None => Ok(()),
    }
}

impl<C: ExplicitComponent> AutoDiff<C, ExplicitKind> {
    /// A linearization by the one vector pass of the second derivatives that keeps them
    /// ([`fused`]); `None`, with `values` untouched, when it is not asked for or cannot be
    /// done. The first linearization takes the first-order passes, which find the constant
    /// partials.
    fn linearize_fused(
        &mut self,
        inputs: &[f64],
        values: &mut [f64],
    ) -> Option<Result<(), ComputeError>> {
        if !self.fuse || self.kept.is_none() {
            return None;
        }
        if self.fused.is_none() {
            let passes = &self.plan().passes;
            let one_pass = passes.len() > 1
                && self.component.hessian_in_one_pass()
                && wide_pass::ONE_PASS_WIDTHS.contains(&self.hyper_seeds.len());
            let planned = one_pass
                .then(|| FusedReads::new(&self.pattern, &self.reads, &self.hyper_seeds, passes))
                .flatten();
            self.fused = Some(planned);
        }
        let Some(Some(reads)) = self.fused.take() else {
            self.fused = Some(None);
            return None;
        };
        let mut seconds = std::mem::take(&mut self.seconds);
        seconds.resize(reads.seconds, 0.0);
        self.write_known(values);
        let result = self
            .fused_pass(inputs, &reads, values, &mut seconds)
            .and_then(|()| check_partials_finite(values));
        self.fused = Some(Some(reads));
        self.seconds = seconds;
        let mut at = self.seconds_at.take().unwrap_or_default();
        if result.is_ok() {
            at.clear();
            at.extend_from_slice(inputs);
            self.seconds_at = Some(at);
        }
        Some(result)
    }

    /// The one vector pass at `inputs`: the partials read as `reads` says into `values`, the
    /// unweighted second derivatives into `seconds`.
    fn fused_pass(
        &self,
        inputs: &[f64],
        reads: &FusedReads,
        values: &mut [f64],
        seconds: &mut [f64],
    ) -> Result<(), ComputeError> {
        let seeding = Seeding {
            inputs,
            n_out: self.hyper_out.len(),
            seeds: &self.hyper_seeds,
        };
        let kept = wide_pass::Kept {
            reads: &reads.by_colour,
            rows: &self.pattern.rows,
            partials: values,
            seconds,
        };
        wide_pass::fused(&self.component, &seeding, &self.plan().passes, kept)
            .expect("the width is checked when the reads are planned")
    }
}

#[cfg(test)]
impl<C, K> AutoDiff<C, K> {
    /// Whether second derivatives kept by a fused linearization are waiting.
    pub(crate) fn keeps_second_order(&self) -> bool {
        self.seconds_at.is_some()
    }
}

impl<C: ImplicitComponent> AutoDiff<C, ImplicitKind> {
    fn residuals_of(
        &self,
        inputs: &[f64],
        states: &[f64],
        residuals: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.component.residual(
            &Inputs::new(inputs),
            &Inputs::new(states),
            &mut Outputs::new(residuals),
        )
    }
}

fn max_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

impl<C: ImplicitComponent> Discipline for AutoDiff<C, ImplicitKind> {
    fn io(&self) -> &Io {
        &self.io
    }

    fn kind(&self) -> Kind {
        Kind::Implicit
    }

    fn pattern(&self) -> &Pattern {
        &self.pattern
    }

    fn solve(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), ComputeError> {
        let n = outputs.len();
        let n_in = inputs.len();
        let tol = self.component.tolerance();
        let mut r = vec![0.0; n];
        let mut trial = vec![0.0; n];
        let mut r_trial = vec![0.0; n];
        let mut jac = vec![0.0; self.pattern.nnz()];
        self.residuals_of(inputs, outputs, &mut r)?;
        let mut norm = max_norm(&r);
        for _ in 0..self.component.max_iterations() {
            if norm <= tol {
                return self.check_finite(outputs, "state");
            }
            self.linearize(inputs, outputs, &mut jac)?;
            let mut a = DMatrix::<f64>::zeros(n, n);
            for (nz, &v) in jac.iter().enumerate() {
                let c = self.pattern.cols[nz];
                if c >= n_in {
                    a[(self.pattern.rows[nz], c - n_in)] += v;
                }
            }
            let step = a
                .lu()
                .solve(&DVector::from_iterator(n, r.iter().map(|v| -v)))
                .ok_or_else(|| ComputeError::new("the residual Jacobian is singular"))?;
            let mut t = 1.0;
            loop {
                for i in 0..n {
                    trial[i] = outputs[i] + t * step[i];
                }
                let ok = self.residuals_of(inputs, &trial, &mut r_trial).is_ok();
                let trial_norm = max_norm(&r_trial);
                if ok && trial_norm.is_finite() && trial_norm < (1.0 - 1e-4 * t) * norm {
                    break;
                }
                t *= 0.5;
                if t < 1e-6 {
                    break;
                }
            }
            outputs.copy_from_slice(&trial);
            r.copy_from_slice(&r_trial);
            norm = max_norm(&r);
        }
        if norm <= tol {
            return self.check_finite(outputs, "state");
        }
        Err(ComputeError::new(format!(
            "Newton on the states did not converge: residual {norm:.3e} after {} iterations",
            self.component.max_iterations()
        )))
    }

    fn residuals(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        residuals: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.residuals_of(inputs, outputs, residuals)?;
        self.check_finite(residuals, "residual of")
    }

    fn linearize(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        self.write_known(values);
        for k in 0..self.colours {
            self.seed(inputs, outputs, k);
            self.component.residual(
                &Inputs::new(&self.dual_in),
                &Inputs::new(&self.dual_states),
                &mut Outputs::new(&mut self.dual_out),
            )?;
            self.harvest(k, values);
        }
        check_partials_finite(values)?;
        self.keep_constants(values);
        Ok(())
    }

    fn dual_passes(&self) -> usize {
        self.colours
    }

    fn hessian_pattern(&self) -> Option<&HessianPattern> {
        Some(&self.plan().pattern)
    }

    /// The states' columns stay: the Newton solve of the residuals reads them.
    fn restrict_first_order(&mut self, columns: &[bool]) {
        let n_in = self.io.input_len();
        let cols: Vec<bool> = (0..self.pattern.ncols)
            .map(|c| c >= n_in || columns.get(c).copied().unwrap_or(true))
            .collect();
        self.restrict_first(&cols);
    }

    fn restrict_second_order(&mut self, columns: &[bool], rows: &[bool]) {
        self.restrict_plan(columns, rows);
    }

    fn second_order_passes(&self) -> usize {
        self.plan().passes.len()
    }

    fn weighted_hessian(
        &mut self,
        inputs: &[f64],
        outputs: &[f64],
        weights: &[f64],
        values: &mut [f64],
    ) -> Result<(), ComputeError> {
        values.fill(0.0);
        for k in 0..self.plan().passes.len() {
            self.seed_hyper(inputs, outputs, k);
            self.component.residual(
                &Inputs::new(&self.hyper_in),
                &Inputs::new(&self.hyper_states),
                &mut Outputs::new(&mut self.hyper_out),
            )?;
            self.harvest_hyper(k, weights, values);
        }
        check_partials_finite(values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::{Input, Output, VarSpec};
    use crate::scalar::Scalar;

    /// a x² + b x + c = 0 for x, the classic implicit test component (OpenMDAO's QuadraticComp).
    struct Quadratic {
        h: Option<(Input, Input, Input, Output)>,
    }

    impl ImplicitComponent for Quadratic {
        fn setup(&mut self, io: &mut Io) {
            let a = io.add_input("a", VarSpec::scalar(1.0));
            let b = io.add_input("b", VarSpec::scalar(1.0));
            let c = io.add_input("c", VarSpec::scalar(1.0));
            let x = io.add_output("x", VarSpec::scalar(5.0));
            self.h = Some((a, b, c, x));
        }
        fn residual<S: Scalar>(
            &self,
            i: &Inputs<S>,
            s: &Inputs<S>,
            r: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let (a, b, c, x) = self.h.unwrap();
            let xv = s.state(x);
            r.set(x, i.scalar(a) * xv * xv + i.scalar(b) * xv + i.scalar(c));
            Ok(())
        }
    }

    #[test]
    fn implicit_component_solves_and_linearizes() {
        let mut d = AutoDiff::implicit(Quadratic { h: None }).unwrap();
        // a=2, b=-8, c=6: roots 1 and 3; from 5 Newton reaches 3
        let inputs = [2.0, -8.0, 6.0];
        let mut x = [5.0];
        d.solve(&inputs, &mut x).unwrap();
        assert!((x[0] - 3.0).abs() < 1e-12);
        let mut jac = vec![0.0; d.pattern().nnz()];
        d.linearize(&inputs, &x, &mut jac).unwrap();
        // dR/da = x², dR/db = x, dR/dc = 1, dR/dx = 2ax + b
        for (got, want) in jac.iter().zip([9.0, 3.0, 1.0, 4.0]) {
            assert!((got - want).abs() < 1e-10, "{got} vs {want}");
        }
    }

    /// y = [a·b², sin(a)·c] : a dense-ish explicit component for the Hessian check.
    struct Mixed {
        h: Option<(Input, Input, Input, Output)>,
    }

    impl ExplicitComponent for Mixed {
        fn setup(&mut self, io: &mut Io) {
            let a = io.add_input("a", VarSpec::scalar(1.0));
            let b = io.add_input("b", VarSpec::scalar(1.0));
            let c = io.add_input("c", VarSpec::scalar(1.0));
            let y = io.add_output("y", VarSpec::vector(2, 0.0));
            self.h = Some((a, b, c, y));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let (a, b, c, y) = self.h.unwrap();
            let (a, b, c) = (i.scalar(a), i.scalar(b), i.scalar(c));
            o[y][0] = a * b * b;
            o[y][1] = a.sin() * c;
            Ok(())
        }
    }

    /// y_k = Σ_j t_j v_k^j over `nodes` nodes: a table `t` (every output reads every entry)
    /// beside a per-node input `v`, the shape of a propeller's CT(J) beside its speed.
    struct Polynomial {
        h: Option<(Input, Input, Output)>,
    }

    impl ExplicitComponent for Polynomial {
        fn setup(&mut self, io: &mut Io) {
            let n = io.nodes();
            let t = io.add_input("t", VarSpec::vector(12, 0.5));
            let v = io.add_input("v", VarSpec::vector(n, 1.0));
            let y = io.add_output("y", VarSpec::vector(n, 0.0));
            io.declare_partials(y, t, Sparsity::Dense);
            io.declare_partials(y, v, Sparsity::Diagonal);
            self.h = Some((t, v, y));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let (t, v, y) = self.h.unwrap();
            for k in 0..i[v].len() {
                let mut sum = S::from(0.0);
                let mut power = S::from(1.0);
                for &tj in &i[t] {
                    sum += tj * power;
                    power *= i[v][k];
                }
                o[y][k] = sum;
            }
            Ok(())
        }
    }

    #[test]
    fn constant_columns_cost_no_passes_and_read_zero() {
        let nodes = 5;
        let mut d = AutoDiff::explicit_on(Polynomial { h: None }, nodes).unwrap();
        let inputs: Vec<f64> = (0..12)
            .map(|j| 0.1 * j as f64 - 0.4)
            .chain((0..nodes).map(|k| 0.3 + 0.2 * k as f64))
            .collect();
        let nnz = d.pattern().nnz();
        let mut full = vec![0.0; nnz];
        d.linearize(&inputs, &[], &mut full).unwrap();
        // twelve table columns and one colour for the diagonal: two eight-lane passes
        assert_eq!(d.dual_passes(), 2);
        // the table held constant: only v's column is seeded, in one scalar pass
        let columns: Vec<bool> = (0..12 + nodes).map(|c| c >= 12).collect();
        d.restrict_first_order(&columns);
        assert_eq!(d.dual_passes(), 1);
        let mut restricted = vec![f64::NAN; nnz];
        d.linearize(&inputs, &[], &mut restricted).unwrap();
        let p = d.pattern().clone();
        for nz in 0..nnz {
            if columns[p.cols[nz]] {
                assert_eq!(restricted[nz], full[nz], "entry {nz}");
            } else {
                assert_eq!(restricted[nz], 0.0, "entry {nz}");
            }
        }
        // dy_k/dv_k = Σ_j j t_j v_k^(j-1), by hand at node 0
        let v0 = inputs[12];
        let want: f64 = (1..12)
            .map(|j| j as f64 * inputs[j] * v0.powi(j as i32 - 1))
            .sum();
        let at = (0..nnz)
            .find(|&nz| p.cols[nz] == 12 && p.rows[nz] == 0)
            .unwrap();
        assert!((restricted[at] - want).abs() < 1e-12);
        // every column active again: the whole pattern, as before the restriction
        d.restrict_first_order(&vec![true; 12 + nodes]);
        assert_eq!(d.dual_passes(), 2);
        let mut again = vec![0.0; nnz];
        d.linearize(&inputs, &[], &mut again).unwrap();
        assert_eq!(again, full);
    }

    /// y_k = 3 a_k + v_k², its partials in `a` declared constant.
    struct HalfConstant {
        h: Option<(Input, Input, Output)>,
    }

    impl ExplicitComponent for HalfConstant {
        fn setup(&mut self, io: &mut Io) {
            let n = io.nodes();
            let a = io.add_input("a", VarSpec::vector(n, 0.0));
            let v = io.add_input("v", VarSpec::vector(n, 0.0));
            let y = io.add_output("y", VarSpec::vector(n, 0.0));
            io.declare_constant_partials(y, a, Sparsity::Diagonal);
            io.declare_partials(y, v, Sparsity::Diagonal);
            self.h = Some((a, v, y));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let (a, v, y) = self.h.unwrap();
            for k in 0..i[v].len() {
                o[y][k] = i[a][k] * 3.0 + i[v][k] * i[v][k];
            }
            Ok(())
        }
    }

    #[test]
    fn constant_partials_are_computed_once_and_kept() {
        let n = 4;
        let mut d = AutoDiff::explicit_on(HalfConstant { h: None }, n).unwrap();
        assert_eq!(d.dual_passes(), 2);
        let p = d.pattern().clone();
        let check = |values: &[f64], v: &[f64]| {
            for (nz, &got) in values.iter().enumerate() {
                let (r, c) = (p.rows[nz], p.cols[nz]);
                let want = if c < n { 3.0 } else { 2.0 * v[r] };
                assert_eq!(got, want, "entry ({r}, {c})");
            }
        };
        for (k, v) in [[0.5, -1.0, 2.0, 0.0], [1.5, 4.0, -3.0, 0.25]]
            .iter()
            .enumerate()
        {
            let inputs: Vec<f64> = (0..n).map(|j| j as f64).chain(v.iter().copied()).collect();
            let mut values = vec![f64::NAN; p.nnz()];
            d.linearize(&inputs, &[], &mut values).unwrap();
            check(&values, v);
            // after the first linearization only v's column is seeded
            assert_eq!(d.dual_passes(), 1, "linearization {k}");
        }
        // a restriction plans afresh: the constants are computed again on the next call
        d.restrict_first_order(&[]);
        assert_eq!(d.dual_passes(), 2);
        let v = [2.0, 2.0, -2.0, 1.0];
        let inputs: Vec<f64> = (0..n).map(|j| j as f64).chain(v).collect();
        let mut values = vec![f64::NAN; p.nnz()];
        d.linearize(&inputs, &[], &mut values).unwrap();
        check(&values, &v);
        assert_eq!(d.dual_passes(), 1);
    }

    #[test]
    fn an_implicit_component_restricted_to_some_inputs_still_solves() {
        let mut d = AutoDiff::implicit(Quadratic { h: None }).unwrap();
        // a and c held constant, b moves; the state's column is kept even when not marked
        d.restrict_first_order(&[false, true, false, false]);
        assert_eq!(d.dual_passes(), 2);
        let inputs = [2.0, -8.0, 6.0];
        let mut x = [5.0];
        d.solve(&inputs, &mut x).unwrap();
        assert!((x[0] - 3.0).abs() < 1e-12);
        let mut jac = vec![f64::NAN; d.pattern().nnz()];
        d.linearize(&inputs, &x, &mut jac).unwrap();
        // dR/da and dR/dc not computed; dR/db = x, dR/dx = 2ax + b
        for (got, want) in jac.iter().zip([0.0, 3.0, 0.0, 4.0]) {
            assert!((got - want).abs() < 1e-10, "{got} vs {want}");
        }
    }

    /// Σ wᵢ ∇²rᵢ against central differences of the AD Jacobian's weighted rows.
    fn check_hessian(d: &mut dyn Discipline, x: &[f64], y: &[f64], w: &[f64]) {
        let n_in = x.len();
        let hp = d.hessian_pattern().unwrap().clone();
        let mut hv = vec![0.0; hp.nnz()];
        d.weighted_hessian(x, y, w, &mut hv).unwrap();
        let p = d.pattern().clone();
        let ncols = p.ncols;
        let grad = |d: &mut dyn Discipline, x: &[f64], y: &[f64]| {
            let mut jac = vec![0.0; p.nnz()];
            d.linearize(x, y, &mut jac).unwrap();
            let mut g = vec![0.0; ncols];
            for nz in 0..p.nnz() {
                g[p.cols[nz]] += w[p.rows[nz]] * jac[nz];
            }
            g
        };
        let mut dense = vec![0.0; ncols * ncols];
        for (k, (&r, &c)) in hp.rows.iter().zip(&hp.cols).enumerate() {
            dense[r * ncols + c] = hv[k];
            dense[c * ncols + r] = hv[k];
        }
        for j in 0..ncols {
            let (mut xp, mut xm, mut yp, mut ym) = (x.to_vec(), x.to_vec(), y.to_vec(), y.to_vec());
            let h = 1e-6;
            if j < n_in {
                xp[j] += h;
                xm[j] -= h;
            } else {
                yp[j - n_in] += h;
                ym[j - n_in] -= h;
            }
            let (gp, gm) = (grad(d, &xp, &yp), grad(d, &xm, &ym));
            for i in 0..ncols {
                let fd = (gp[i] - gm[i]) / (2.0 * h);
                let ad = dense[i * ncols + j];
                assert!(
                    (ad - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                    "H[{i}][{j}]: AD {ad}, FD {fd}"
                );
            }
        }
    }

    #[test]
    fn hessians_match_finite_differences_of_the_gradient() {
        let mut e = AutoDiff::explicit(Mixed { h: None }).unwrap();
        check_hessian(&mut e, &[0.7, -1.3, 2.1], &[], &[0.4, -2.5]);
        let mut q = AutoDiff::implicit(Quadratic { h: None }).unwrap();
        check_hessian(&mut q, &[2.0, -8.0, 6.0], &[3.0], &[1.5]);
        assert!(q.second_order_passes() > 0);
    }

    /// y = x₀x₁ + x₂x₃x₄ + sin x₀: one row over five scalar inputs, so five colours, taken
    /// by one pass five lanes wide.
    struct FiveInputs {
        h: Option<([Input; 5], Output)>,
    }

    impl ExplicitComponent for FiveInputs {
        fn setup(&mut self, io: &mut Io) {
            let x = ["x0", "x1", "x2", "x3", "x4"].map(|n| io.add_input(n, VarSpec::scalar(1.0)));
            let y = io.add_output("y", VarSpec::scalar(0.0));
            self.h = Some((x, y));
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            let (x, y) = self.h.unwrap();
            let v = x.map(|h| i.scalar(h));
            o.set(y, v[0] * v[1] + v[2] * v[3] * v[4] + v[0].sin());
            Ok(())
        }
    }

    #[test]
    fn a_pass_as_wide_as_the_colours_gives_the_analytic_partials() {
        let mut d = AutoDiff::explicit(FiveInputs { h: None }).unwrap();
        assert_eq!(d.pattern().colours, 5);
        let x = [0.7, -1.3, 2.1, 0.4, -0.9];
        let mut jac = vec![0.0; 5];
        d.linearize(&x, &[], &mut jac).unwrap();
        let exact = [
            x[1] + x[0].cos(),
            x[0],
            x[3] * x[4],
            x[2] * x[4],
            x[2] * x[3],
        ];
        let by_column: Vec<f64> = (0..5)
            .map(|c| jac[d.pattern().cols.iter().position(|&k| k == c).unwrap()])
            .collect();
        for (got, want) in by_column.iter().zip(exact) {
            assert!((got - want).abs() <= 1e-15 * want.abs(), "{got} vs {want}");
        }
    }

    /// A component that asks for its Hessian in one vector pass.
    struct OnePass<C>(C);

    impl<C: ExplicitComponent> ExplicitComponent for OnePass<C> {
        fn setup(&mut self, io: &mut Io) {
            self.0.setup(io);
        }
        fn compute<S: Scalar>(
            &self,
            i: &Inputs<S>,
            o: &mut Outputs<S>,
        ) -> Result<(), ComputeError> {
            self.0.compute(i, o)
        }
        fn hessian_in_one_pass(&self) -> bool {
            true
        }
    }

    /// The weighted Hessian of `d` at `x`.
    fn weighted(d: &mut dyn Discipline, x: &[f64], w: &[f64]) -> Vec<f64> {
        let mut hv = vec![0.0; d.hessian_pattern().unwrap().nnz()];
        d.weighted_hessian(x, &[], w, &mut hv).unwrap();
        hv
    }

    /// One vector pass gives the hyper-dual passes' Hessian (3 colours), and a component with
    /// more colours than it serves (13) falls back to them; both against finite differences.
    #[test]
    fn one_vector_pass_gives_the_hyper_dual_hessian() {
        let (x, w) = ([0.7, -1.3, 2.1], [0.4, -2.5]);
        let mut passes = AutoDiff::explicit(Mixed { h: None }).unwrap();
        let mut one = AutoDiff::explicit(OnePass(Mixed { h: None })).unwrap();
        assert_eq!(one.pattern().colours, 3);
        check_hessian(&mut one, &x, &[], &w);
        let (a, b) = (weighted(&mut passes, &x, &w), weighted(&mut one, &x, &w));
        assert!(a.iter().any(|v| *v != 0.0));
        for (p, q) in a.iter().zip(&b) {
            assert!((p - q).abs() <= 1e-14 * p.abs().max(1.0), "{p} vs {q}");
        }
        let nodes = 4;
        let make = || Polynomial { h: None };
        let mut passes = AutoDiff::explicit_on(make(), nodes).unwrap();
        let mut one = AutoDiff::explicit_on(OnePass(make()), nodes).unwrap();
        assert!(one.pattern().colours > 8);
        let x: Vec<f64> = (0..12 + nodes).map(|k| 0.1 + 0.05 * k as f64).collect();
        let w = [1.0, -0.5, 2.0, 0.25];
        check_hessian(&mut one, &x, &[], &w);
        assert_eq!(weighted(&mut passes, &x, &w), weighted(&mut one, &x, &w));
    }

    #[test]
    fn singular_newton_is_an_error_not_a_panic() {
        let mut d = AutoDiff::implicit(Quadratic { h: None }).unwrap();
        let mut x = [5.0];
        assert!(d.solve(&[0.0, 0.0, 1.0], &mut x).is_err());
    }
}
