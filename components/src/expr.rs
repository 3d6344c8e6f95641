//! `expr`: outputs computed from formulas over the inputs, like OpenMDAO's ExecComp.
//!
//! ```yaml
//! - name: objective
//!   type: expr
//!   options:
//!     exprs: ["obj = x^2 + z[1] + y1 + exp(-y2)"]
//!     variables: { z: { shape: [2] } }
//! ```
//!
//! Each formula is parsed once (see [`solstice_engine::expr`]) and evaluated generically, so the
//! component has AD partials like any other. Vector inputs work elementwise with scalars
//! broadcast; the partials' sparsity comes from the formula's structure, so an elementwise
//! formula over n nodes is diagonal and costs one dual pass per input. Inside a phase, an input
//! whose shape is not declared has one value per time node (declare `shape: []` for a scalar).

use indexmap::IndexMap;
use schemars::JsonSchema;
use serde::Deserialize;
use solstice_engine::expr::Expression;
use solstice_engine::prelude::*;
use std::collections::BTreeSet;

/// Declared metadata of one variable of an `expr` component.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ExprVariable {
    /// Shape (`[]` scalar, `[n]` vector); default scalar for inputs, the formula's for outputs.
    pub shape: Option<Vec<usize>>,
    /// Units.
    pub units: Option<String>,
    /// Default value(s).
    pub default: Option<Vec<f64>>,
    /// One-line description.
    pub description: String,
}

/// Options of `expr`.
#[derive(Clone, Debug, Default, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct ExprOptions {
    /// Assignments `output = formula`, one output each.
    pub exprs: Vec<String>,
    /// Shapes, units and defaults of inputs and outputs, by name.
    pub variables: IndexMap<String, ExprVariable>,
}

/// Where a formula's argument comes from.
#[derive(Clone, Copy, Debug)]
enum Arg {
    /// A component input.
    Input(Input),
    /// The output of an earlier formula.
    Local(usize),
}

/// An `expr` component.
#[derive(Clone, Debug)]
pub struct ExprComponent {
    exprs: Vec<Expression>,
    variables: IndexMap<String, ExprVariable>,
    /// Per formula: where each of its arguments comes from, its output, and its result length.
    wiring: Vec<(Vec<Arg>, Output, usize)>,
}

impl ExprComponent {
    /// Parses the formulas.
    pub fn new(options: ExprOptions) -> Result<Self, String> {
        if options.exprs.is_empty() {
            return Err("`exprs` needs at least one formula `output = ...`".into());
        }
        let mut exprs = Vec::new();
        for (k, text) in options.exprs.iter().enumerate() {
            exprs.push(Expression::parse(text).map_err(|e| format!("exprs[{k}]: {e}"))?);
        }
        let outputs: Vec<&str> = exprs.iter().map(|e| e.output()).collect();
        for (k, o) in outputs.iter().enumerate() {
            if outputs[..k].contains(o) {
                return Err(format!("output `{o}` is assigned by two formulas"));
            }
            // a formula may read the outputs of earlier formulas, never its own or later ones
            if let Some(e) = exprs[..=k]
                .iter()
                .find(|e| e.inputs().iter().any(|i| i == o))
            {
                return Err(format!(
                    "`{o}` is assigned by `{}`, so `{}` (written before it, or itself) cannot read it; order the formulas so each reads only earlier outputs",
                    exprs[k].text(),
                    e.text()
                ));
            }
        }
        let mut known: Vec<&str> = outputs.clone();
        known.extend(
            exprs
                .iter()
                .flat_map(|e| e.inputs().iter().map(String::as_str)),
        );
        for name in options.variables.keys() {
            if !known.contains(&name.as_str()) {
                let s = solstice_engine::error::suggest(name, known.iter().copied());
                return Err(format!(
                    "`variables` names `{name}`, which no formula uses{}",
                    solstice_engine::error::did_you_mean(&s)
                ));
            }
        }
        Ok(Self {
            exprs,
            variables: options.variables,
            wiring: Vec::new(),
        })
    }

    fn spec_for(&self, name: &str, natural: Vec<usize>) -> Result<VarSpec, String> {
        let meta = self.variables.get(name).cloned().unwrap_or_default();
        let shape = meta.shape.unwrap_or(natural);
        let n: usize = shape.iter().product();
        let mut spec = VarSpec::shaped(shape.clone(), 1.0);
        if let Some(d) = meta.default {
            spec = match d.len() {
                1 => VarSpec::shaped(shape, d[0]),
                k if k == n => VarSpec::shaped(shape, 0.0).with_default(&d),
                k => return Err(format!("`{name}` has {n} elements but {k} default values")),
            };
        }
        Ok(spec
            .maybe_units(meta.units.as_deref())
            .describe(&meta.description))
    }
}

impl ExplicitComponent for ExprComponent {
    fn setup(&mut self, io: &mut Io) {
        let mut inputs: IndexMap<String, Input> = IndexMap::new();
        let exprs = self.exprs.clone();
        // inside a phase an undeclared input is one value per time node
        let natural_input = if io.nodes() > 1 {
            vec![io.nodes()]
        } else {
            Vec::new()
        };
        let local = |name: &str, upto: usize| exprs[..upto].iter().position(|e| e.output() == name);
        for (k, e) in exprs.iter().enumerate() {
            for name in e.inputs() {
                if local(name, k).is_none() && !inputs.contains_key(name) {
                    match self.spec_for(name, natural_input.clone()) {
                        Ok(spec) => {
                            inputs.insert(name.clone(), io.add_input(name, spec));
                        }
                        Err(m) => io.error(m),
                    }
                }
            }
        }
        self.wiring.clear();
        // per formula and output element: the (input position, element) pairs it depends on
        let mut deps: Vec<Vec<BTreeSet<(usize, usize)>>> = Vec::new();
        for (k, e) in exprs.iter().enumerate() {
            let mut args = Vec::new();
            let mut lens = Vec::new();
            for name in e.inputs() {
                match local(name, k) {
                    Some(m) => {
                        args.push(Arg::Local(m));
                        lens.push(
                            self.wiring
                                .get(m)
                                .map_or(1, |w: &(Vec<Arg>, Output, usize)| w.1.size()),
                        );
                    }
                    None => match inputs.get(name) {
                        Some(h) => {
                            args.push(Arg::Input(*h));
                            lens.push(h.size());
                        }
                        None => return,
                    },
                }
            }
            let len = match e.result_len(&lens) {
                Ok(l) => l,
                Err(err) => {
                    io.error(err.to_string());
                    return;
                }
            };
            let natural = if len == 1 { Vec::new() } else { vec![len] };
            let spec = match self.spec_for(e.output(), natural) {
                Ok(s) => s,
                Err(m) => {
                    io.error(m);
                    return;
                }
            };
            let out = io.add_output(e.output(), spec);
            if out.size() != len && len != 1 {
                io.error(format!(
                    "`{}` is declared with {} elements but its formula gives {len}",
                    e.output(),
                    out.size()
                ));
                return;
            }
            let mut mine = vec![BTreeSet::new(); len];
            match e.dependencies(&lens) {
                Ok(triples) => {
                    for (i, a, j) in triples {
                        match args[a] {
                            Arg::Input(h) => {
                                mine[i].insert((h.index(), j));
                            }
                            Arg::Local(m) => {
                                let earlier = &deps[m];
                                let from = if earlier.len() == 1 {
                                    &earlier[0]
                                } else {
                                    &earlier[j]
                                };
                                mine[i].extend(from.iter().copied());
                            }
                        }
                    }
                }
                Err(err) => {
                    io.error(err.to_string());
                    return;
                }
            }
            // a scalar formula broadcast over a declared vector output touches every element
            let per_element: Vec<BTreeSet<(usize, usize)>> = if out.size() == len {
                mine
            } else {
                vec![mine[0].clone(); out.size()]
            };
            let handles: Vec<Input> = inputs.values().copied().collect();
            for h in &handles {
                let (mut rows, mut cols) = (Vec::new(), Vec::new());
                for (r, set) in per_element.iter().enumerate() {
                    for &(input, j) in set {
                        if input == h.index() {
                            rows.push(r);
                            cols.push(j);
                        }
                    }
                }
                if !rows.is_empty() {
                    io.declare_partials(out, *h, Sparsity::Coo { rows, cols });
                }
            }
            deps.push(per_element);
            self.wiring.push((args, out, len));
        }
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        let mut buf: Vec<S> = Vec::new();
        for (e, (args, out, len)) in self.exprs.iter().zip(&self.wiring) {
            buf.clear();
            buf.resize(*len, S::constant(0.0));
            {
                let values: Vec<&[S]> = args
                    .iter()
                    .map(|a| match *a {
                        Arg::Input(h) => &i[h],
                        Arg::Local(m) => &o[self.wiring[m].1],
                    })
                    .collect();
                e.evaluate(&values, &mut buf);
            }
            let target = &mut o[*out];
            if target.len() == buf.len() {
                target.copy_from_slice(&buf);
            } else {
                target.fill(buf[0]);
            }
        }
        Ok(())
    }

    /// The interpreter's dispatch and every transcendental's value would be paid again on each
    /// hyper-dual pass; one wide pass pays them once (the SRHALE reference horizon's Hessians
    /// 0.099 → 0.076 s, the solve 0.384 → 0.363 s, medians of 6 interleaved).
    fn hessian_in_one_pass(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn build(exprs: &[&str], vars: &str) -> Box<dyn Discipline> {
        let options: ExprOptions = serde_json::from_str(&format!(
            "{{\"exprs\": {}, \"variables\": {vars}}}",
            serde_json::to_string(exprs).unwrap()
        ))
        .unwrap();
        Box::new(AutoDiff::explicit(ExprComponent::new(options).unwrap()).unwrap())
    }

    #[test]
    fn vectorized_formula_is_diagonal_and_one_pass() {
        // one colour per diagonal input, whatever the node count
        let small = build(
            &["q = 0.5*rho*V^2"],
            "{\"V\": {\"shape\": [3]}, \"rho\": {\"shape\": [3]}}",
        );
        let mut d = build(
            &["q = 0.5*rho*V^2"],
            "{\"V\": {\"shape\": [500]}, \"rho\": {\"shape\": [500]}}",
        );
        assert_eq!(d.dual_passes(), 2);
        assert_eq!(small.dual_passes(), 2);
        let n = 500;
        let x: Vec<f64> = (0..2 * n).map(|k| 1.0 + k as f64 * 0.01).collect();
        let mut q = vec![0.0; n];
        d.solve(&x, &mut q).unwrap();
        // inputs are declared in order of appearance: rho, then V
        let (rho, v) = (x[0], x[n]);
        assert!((q[0] - 0.5 * rho * v * v).abs() < 1e-14);
        let mut jac = vec![0.0; d.pattern().nnz()];
        d.linearize(&x, &[], &mut jac).unwrap();
        assert_eq!(jac.len(), 2 * n);
    }

    /// Second derivatives over several vectorized inputs (one vector pass: 4 colours) against
    /// central differences of the AD Jacobian: transcendentals, powers, quotients and a branch.
    #[test]
    fn hessians_of_a_vectorized_formula_match_finite_differences() {
        let n = 5;
        let vars = format!(
            "{{\"a\": {{\"shape\": [{n}]}}, \"b\": {{\"shape\": [{n}]}}, \"c\": {{\"shape\": [{n}]}}, \"d\": {{\"shape\": [{n}]}}}}"
        );
        let mut e = build(
            &[
                "y = a*sin(b)*exp(0.3*c) + b^2.5/d",
                "z = max(a*b, c) - cos(a + d)^2 + atan2(c, d)",
            ],
            &vars,
        );
        assert_eq!(e.pattern().colours, 4);
        let x: Vec<f64> = (0..4 * n).map(|k| 0.4 + 0.13 * k as f64).collect();
        let w: Vec<f64> = (0..2 * n).map(|k| 1.0 - 0.2 * k as f64).collect();
        crate::testing::fd_hessian_check(e.as_mut(), &x, &w, 1e-6);
    }

    #[test]
    fn formulas_may_read_earlier_outputs() {
        let mut d = build(
            &["q = a*b", "r = q^2 + a", "s = sum(r)"],
            "{\"a\": {\"shape\": [3]}, \"b\": {\"shape\": [3]}}",
        );
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut y = vec![0.0; 7];
        d.solve(&x, &mut y).unwrap();
        let q: Vec<f64> = (0..3).map(|k| x[k] * x[k + 3]).collect();
        let r: Vec<f64> = (0..3).map(|k| q[k] * q[k] + x[k]).collect();
        assert_eq!(&y[..3], &q[..]);
        assert_eq!(&y[3..6], &r[..]);
        assert_eq!(y[6], r.iter().sum::<f64>());
        // partials through the chain against central differences
        let p = d.pattern().clone();
        let mut jac = vec![0.0; p.nnz()];
        d.linearize(&x, &[], &mut jac).unwrap();
        let mut dense = vec![0.0; 7 * 6];
        for k in 0..p.nnz() {
            dense[p.rows[k] * 6 + p.cols[k]] = jac[k];
        }
        for j in 0..6 {
            let (mut xp, mut xm) = (x, x);
            xp[j] += 1e-6;
            xm[j] -= 1e-6;
            let (mut yp, mut ym) = (vec![0.0; 7], vec![0.0; 7]);
            d.solve(&xp, &mut yp).unwrap();
            d.solve(&xm, &mut ym).unwrap();
            for i in 0..7 {
                let fd = (yp[i] - ym[i]) / 2e-6;
                assert!(
                    (dense[i * 6 + j] - fd).abs() < 1e-6 * fd.abs().max(1.0),
                    "({i},{j})"
                );
            }
        }
        // reading a later output is an error
        let later = ExprComponent::new(ExprOptions {
            exprs: vec!["y = 2*z".into(), "z = x".into()],
            variables: Default::default(),
        });
        assert!(later.unwrap_err().contains("order the formulas"));
    }

    #[test]
    fn unknown_variable_metadata_is_an_error_with_suggestion() {
        let options = ExprOptions {
            exprs: vec!["y = 2*x".into()],
            variables: [("xx".to_string(), ExprVariable::default())]
                .into_iter()
                .collect(),
        };
        let e = ExprComponent::new(options).unwrap_err();
        assert!(e.contains("did you mean `x`"), "{e}");
    }
}
