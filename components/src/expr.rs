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

/// An `expr` component.
#[derive(Clone, Debug)]
pub struct ExprComponent {
    exprs: Vec<Expression>,
    variables: IndexMap<String, ExprVariable>,
    /// Per formula: the handles of its inputs, and of its output.
    wiring: Vec<(Vec<Input>, Output)>,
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
            if let Some(e) = exprs.iter().find(|e| e.inputs().iter().any(|i| i == o)) {
                return Err(format!(
                    "`{o}` is an output, so it cannot be read by `{}`",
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
        for e in &exprs {
            for name in e.inputs() {
                if !inputs.contains_key(name) {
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
        for e in &exprs {
            let handles: Vec<Input> = e.inputs().iter().map(|n| inputs[n]).collect();
            let lens: Vec<usize> = handles.iter().map(|h| h.size()).collect();
            let len = match e.result_len(&lens) {
                Ok(l) => l,
                Err(err) => {
                    io.error(err.to_string());
                    continue;
                }
            };
            let natural = if len == 1 { Vec::new() } else { vec![len] };
            let spec = match self.spec_for(e.output(), natural) {
                Ok(s) => s,
                Err(m) => {
                    io.error(m);
                    continue;
                }
            };
            let out = io.add_output(e.output(), spec);
            if out.size() != len && len != 1 {
                io.error(format!(
                    "`{}` is declared with {} elements but its formula gives {len}",
                    e.output(),
                    out.size()
                ));
                continue;
            }
            // structural sparsity, one COO block per input
            match e.dependencies(&lens) {
                Ok(deps) => {
                    for (k, h) in handles.iter().enumerate() {
                        let (mut rows, mut cols) = (Vec::new(), Vec::new());
                        for &(i, input, j) in &deps {
                            if input == k {
                                if out.size() == len {
                                    rows.push(i);
                                    cols.push(j);
                                } else {
                                    // a scalar formula broadcast over a declared vector output
                                    for r in 0..out.size() {
                                        rows.push(r);
                                        cols.push(j);
                                    }
                                }
                            }
                        }
                        if !rows.is_empty() {
                            io.declare_partials(out, *h, Sparsity::Coo { rows, cols });
                        }
                    }
                }
                Err(err) => io.error(err.to_string()),
            }
            self.wiring.push((handles, out));
        }
    }

    fn compute<S: Scalar>(&self, i: &Inputs<S>, o: &mut Outputs<S>) -> Result<(), ComputeError> {
        for (e, (handles, out)) in self.exprs.iter().zip(&self.wiring) {
            let args: Vec<&[S]> = handles.iter().map(|h| &i[*h]).collect();
            let n = out.size();
            let lens: Vec<usize> = handles.iter().map(|h| h.size()).collect();
            let len = e
                .result_len(&lens)
                .map_err(|err| ComputeError::new(err.to_string()))?;
            if len == n {
                e.evaluate(&args, &mut o[*out]);
            } else {
                let mut one = [S::constant(0.0)];
                e.evaluate(&args, &mut one);
                o[*out].fill(one[0]);
            }
        }
        Ok(())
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
