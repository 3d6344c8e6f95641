//! The `atc` driver: analytical target cascading with augmented-Lagrangian coordination.
//!
//! The file's `atc.elements` form a tree. Each element has its own analysis (a model built from
//! its components only), local design variables, objective and constraints, and links with its
//! parent. For a link, the parent holds a target `t` (one of its inputs, or a free variable
//! when none of its components reads it) and the child a response `r` (an output of its
//! components, or an input it chooses as a copy). Their inconsistency `c = t − r` is penalized
//! by `φ(c) = vᵀc + ‖w ∘ c‖²` in both elements' NLPs.
//!
//! One outer iteration solves every element once, top-down, each with the other side of its
//! links held at its latest value (the alternating-direction form of Tosserams, Etman,
//! Papalambros and Rooda, Struct. Multidisc. Optim. 31, 2006), or repeats such passes until the
//! targets and responses settle (`inner_iterations`, their exact form). Then the multipliers step,
//! `v ← v + 2 w ∘ w ∘ c`, and the weights grow, `w ← β w`, unless the inconsistency fell by
//! the factor γ. It stops when every inconsistency is below `consistency_tolerance` and the
//! top objective changed by less than `objective_tolerance`.

mod element;

use super::report::Report;
use super::{mdf, MdfProblem, Problem, RunOptions, Targets};
use crate::error::{suggest, SetupError};
use crate::model::{build_model, Model, VarRef};
use crate::registry::Registry;
use crate::spec::{AtcDriverSpec, DesignVariableSpec, ProblemSpec, TotalsMode};
use crate::yaml::SourceMap;
use element::{ElementNlp, Penalty, Place};
use indexmap::IndexMap;
use serde_json::json;

/// One resolved element.
#[derive(Debug)]
pub struct Element {
    /// Its name.
    pub name: String,
    /// Its parent (an index into the plan's elements).
    pub parent: Option<usize>,
    model: Model,
    /// Its variables, objective (or a placeholder of weight 0), constraints, then its
    /// responses as monitored rows.
    targets: Targets,
    has_objective: bool,
    constraints: usize,
    /// Its links with its parent: (name, size, where its side lives).
    up: Vec<(String, usize, Place)>,
    /// The targets it holds for its children's links: name → (size, first variable).
    held: IndexMap<String, (usize, usize)>,
    /// Free target variables (not inputs of its components): (lower, upper, start).
    extra: Vec<(f64, f64, f64)>,
    /// Its local design variables, by name.
    locals: Vec<String>,
}

/// The hierarchy, in top-down order.
#[derive(Debug, Default)]
pub struct AtcPlan {
    elements: Vec<Element>,
}

fn invalid(map: &SourceMap, path: &str, message: String) -> SetupError {
    SetupError::Invalid {
        location: map.locate(path),
        component: None,
        message,
    }
}

/// Top-down order of the tree, or the element on a cycle / the problem with the roots.
fn order(spec: &ProblemSpec, map: &SourceMap) -> Result<Vec<(usize, Option<usize>)>, SetupError> {
    let atc = spec.atc.as_ref().expect("called with a hierarchy");
    let names: Vec<&str> = atc.elements.iter().map(|e| e.name.as_str()).collect();
    let mut parent = Vec::new();
    for (i, e) in atc.elements.iter().enumerate() {
        if names[..i].contains(&e.name.as_str()) {
            return Err(invalid(
                map,
                &format!("atc.elements[{i}].name"),
                format!("element name `{}` is used twice", e.name),
            ));
        }
        parent.push(match &e.parent {
            None => None,
            Some(p) => {
                Some(
                    names
                        .iter()
                        .position(|n| n == p)
                        .ok_or_else(|| SetupError::Unknown {
                            location: map.locate(&format!("atc.elements[{i}].parent")),
                            what: "parent element".into(),
                            name: p.clone(),
                            suggestions: suggest(p, names.iter().copied()),
                        })?,
                )
            }
        });
    }
    let roots: Vec<usize> = (0..parent.len()).filter(|&i| parent[i].is_none()).collect();
    if roots.len() != 1 {
        return Err(invalid(
            map,
            "atc.elements",
            format!(
                "an ATC hierarchy has exactly one top element (no `parent`); found {}",
                roots.len()
            ),
        ));
    }
    for (start, name) in names.iter().enumerate() {
        let (mut at, mut steps) = (start, 0);
        while let Some(p) = parent[at] {
            at = p;
            steps += 1;
            if steps > parent.len() {
                return Err(invalid(
                    map,
                    &format!("atc.elements[{start}].parent"),
                    format!("element `{name}` is its own ancestor: the hierarchy has a cycle"),
                ));
            }
        }
    }
    let mut out = vec![(roots[0], None)];
    let mut k = 0;
    while k < out.len() {
        let (e, _) = out[k];
        for (c, p) in parent.iter().enumerate() {
            if *p == Some(e) {
                out.push((c, Some(k)));
            }
        }
        k += 1;
    }
    Ok(out)
}

/// The spec of one element's analysis: its components only (inputs from elsewhere become free).
fn element_spec(spec: &ProblemSpec, components: &[String]) -> ProblemSpec {
    let mut s = ProblemSpec {
        name: spec.name.clone(),
        components: spec
            .components
            .iter()
            .filter(|c| components.contains(&c.name))
            .cloned()
            .collect(),
        coupling: spec.coupling.clone(),
        inputs: spec.inputs.clone(),
        ..Default::default()
    };
    let inside = |end: &str| components.iter().any(|c| end.starts_with(&format!("{c}.")));
    s.connections = spec
        .connections
        .iter()
        .filter(|c| inside(&c.from) && inside(&c.to))
        .cloned()
        .collect();
    s
}

/// Element `i`'s spec and analysis: its components only, with the problem's inputs it has.
fn element_analysis(
    spec: &ProblemSpec,
    registry: &Registry,
    map: &SourceMap,
    i: usize,
) -> Result<(ProblemSpec, Model), SetupError> {
    let e = &spec.atc.as_ref().expect("called with a hierarchy").elements[i];
    let known: Vec<&str> = spec.components.iter().map(|c| c.name.as_str()).collect();
    for (j, c) in e.components.iter().enumerate() {
        if !known.contains(&c.as_str()) {
            return Err(SetupError::Unknown {
                location: map.locate(&format!("atc.elements[{i}].components[{j}]")),
                what: format!("component of element `{}`", e.name),
                name: c.clone(),
                suggestions: suggest(c, known.iter().copied()),
            });
        }
    }
    let mut s = element_spec(spec, &e.components);
    // the builder rejects inputs no component has, so keep only this analysis's: build it
    // once without them to learn its variables
    let probe = {
        let mut p = s.clone();
        p.inputs.clear();
        build_model(&p, registry, map)?
    };
    s.inputs
        .retain(|name, _| probe.core.source_index(name).is_some());
    let model = build_model(&s, registry, map)?;
    Ok((s, model))
}

fn source_is_free(model: &Model, name: &str) -> Option<bool> {
    let s = model.core.source_index(name)?;
    Some(model.core.sources[s].owner.is_none())
}

impl AtcPlan {
    /// Component evaluations and linearizations summed over the elements' analyses.
    pub fn counts(&self) -> (usize, usize) {
        self.elements.iter().fold((0, 0), |(e, l), el| {
            let (ce, cl) = el.model.core.counts();
            (e + ce, l + cl)
        })
    }

    /// Resolves the file's hierarchy and builds every element's analysis.
    pub fn resolve(
        spec: &ProblemSpec,
        registry: &Registry,
        map: &SourceMap,
    ) -> Result<Self, SetupError> {
        let atc = spec.atc.as_ref().expect("called with a hierarchy");
        let order = order(spec, map)?;
        // every element's analysis, built once (a parent reads its children's for link sizes)
        let mut analyses = Vec::with_capacity(atc.elements.len());
        for i in 0..atc.elements.len() {
            analyses.push(Some(element_analysis(spec, registry, map, i)?));
        }
        let mut elements: Vec<Element> = Vec::new();
        for &(i, parent) in &order {
            let e = &atc.elements[i];
            let here = format!("atc.elements[{i}]");
            let (s, model) = analyses[i].take().expect("each element once");
            // variables: locals, then the copies it chooses, then the targets it holds
            let mut dv: IndexMap<String, DesignVariableSpec> = IndexMap::new();
            for (j, name) in e.design_variables.iter().enumerate() {
                let Some(d) = spec.design_variables.get(name) else {
                    return Err(SetupError::Unknown {
                        location: map.locate(&format!("{here}.design_variables[{j}]")),
                        what: format!("design variable of element `{}`", e.name),
                        name: name.clone(),
                        suggestions: suggest(
                            name,
                            spec.design_variables.keys().map(|k| k.as_str()),
                        ),
                    });
                };
                if source_is_free(&model, name) != Some(true) {
                    return Err(invalid(
                        map,
                        &format!("{here}.design_variables[{j}]"),
                        format!(
                            "`{name}` is not an input of element `{}`'s components",
                            e.name
                        ),
                    ));
                }
                dv.insert(name.clone(), d.clone());
            }
            let bounds_of =
                |name: &str| spec.design_variables.get(name).cloned().unwrap_or_default();
            let mut up_names = Vec::new();
            for (j, l) in e.links.iter().enumerate() {
                match source_is_free(&model, l) {
                    None => {
                        return Err(invalid(
                            map,
                            &format!("{here}.links[{j}]"),
                            format!(
                                "link `{l}` of element `{}` is neither an output nor an input of its components",
                                e.name
                            ),
                        ))
                    }
                    Some(true) => {
                        dv.entry(l.clone()).or_insert_with(|| bounds_of(l));
                    }
                    Some(false) => {}
                }
                if parent.is_none() {
                    return Err(invalid(
                        map,
                        &format!("{here}.links"),
                        format!("the top element `{}` has no parent to link with", e.name),
                    ));
                }
                up_names.push(l.clone());
            }
            let children: Vec<usize> = order
                .iter()
                .filter(|(_, p)| *p == Some(elements.len()))
                .map(|(c, _)| *c)
                .collect();
            let mut child_links: Vec<String> = Vec::new();
            for &c in &children {
                for l in &atc.elements[c].links {
                    if !child_links.contains(l) {
                        child_links.push(l.clone());
                    }
                }
            }
            for l in &child_links {
                if source_is_free(&model, l) == Some(true) {
                    dv.entry(l.clone()).or_insert_with(|| bounds_of(l));
                } else if source_is_free(&model, l) == Some(false) {
                    return Err(invalid(
                        map,
                        &format!("{here}.components"),
                        format!(
                            "element `{}` computes `{l}`, which a child links as its own; a parent holds targets, it does not compute them",
                            e.name
                        ),
                    ));
                }
            }
            let mut es = s.clone();
            es.design_variables = dv;
            es.objective = e.objective.clone();
            es.constraints = e.constraints.clone();
            let mut targets = Targets::resolve_at(
                &es,
                &model,
                map,
                &format!("{here}.objective"),
                &format!("{here}.constraints"),
            )?;
            if targets.design.is_empty() && child_links.is_empty() {
                return Err(invalid(
                    map,
                    &here,
                    format!("element `{}` has no variables to optimize", e.name),
                ));
            }
            let has_objective = targets.objective.is_some();
            let constraints = targets.constraints.iter().map(|c| c.var.size).sum();
            // where its own side of each parent link lives
            let mut n_rows = 0;
            let mut up = Vec::new();
            for l in &up_names {
                let var = model.core.resolve(l).map_err(|m| invalid(map, &here, m))?;
                let size = var.size;
                let place = match variable_start(&targets, l) {
                    Some(start) => Place::Variables(start),
                    None => {
                        targets.constraints.push(super::ConstraintTarget {
                            name: l.clone(),
                            var: var.clone(),
                            lower: vec![f64::NEG_INFINITY; size],
                            upper: vec![f64::INFINITY; size],
                            scaler: vec![1.0; size],
                            adder: vec![0.0; size],
                        });
                        n_rows += size;
                        Place::Rows(n_rows - size)
                    }
                };
                up.push((l.clone(), size, place));
            }
            let n_inner: usize = targets.design.iter().map(|d| d.var.size).sum();
            let mut held = IndexMap::new();
            let mut extra = Vec::new();
            for l in &child_links {
                match variable_start(&targets, l) {
                    Some(start) => {
                        let size = targets
                            .design
                            .iter()
                            .find(|d| &d.name == l)
                            .map_or(1, |d| d.var.size);
                        held.insert(l.clone(), (size, start));
                    }
                    None => {
                        // a free target: its size from the child that computes or copies it
                        // (children come after their parent, so theirs are still here)
                        let size = children
                            .iter()
                            .find_map(|&c| {
                                let (_, m) = analyses[c].as_ref()?;
                                m.core.try_resolve(l).map(|r| r.size)
                            })
                            .unwrap_or(1);
                        let b = bounds_of(l);
                        let first = |v: &crate::spec::Values| v.expand(1).ok().map(|x| x[0]);
                        let lower = b
                            .lower
                            .as_ref()
                            .and_then(first)
                            .unwrap_or(f64::NEG_INFINITY);
                        let upper = b.upper.as_ref().and_then(first).unwrap_or(f64::INFINITY);
                        let start = spec
                            .inputs
                            .get(l)
                            .and_then(|v| first(v.parts().0))
                            .or(b.initial.as_ref().and_then(first))
                            .unwrap_or(if lower > 0.0 { lower.max(1.0) } else { 1.0 });
                        held.insert(l.clone(), (size, n_inner + extra.len()));
                        for _ in 0..size {
                            extra.push((lower, upper, start));
                        }
                    }
                }
            }
            if targets.objective.is_none() {
                // a placeholder of weight 0: the element's objective is its penalty alone
                let first = targets
                    .design
                    .first()
                    .map(|d| d.var.clone())
                    .or_else(|| targets.constraints.first().map(|c| c.var.clone()))
                    .ok_or_else(|| {
                        invalid(
                            map,
                            &here,
                            format!("element `{}` has nothing to optimize", e.name),
                        )
                    })?;
                targets.objective = Some(super::ObjectiveTarget {
                    name: String::new(),
                    var: VarRef { size: 1, ..first },
                    scaler: 1.0,
                    maximize: false,
                });
            }
            elements.push(Element {
                name: e.name.clone(),
                parent,
                model,
                targets,
                has_objective,
                constraints,
                up,
                held,
                extra,
                locals: e.design_variables.clone(),
            });
        }
        Ok(Self { elements })
    }
}

/// First variable of design variable `name` in the element's NLP.
fn variable_start(targets: &Targets, name: &str) -> Option<usize> {
    let mut k = 0;
    for d in &targets.design {
        if d.name == name {
            return Some(k);
        }
        k += d.var.size;
    }
    None
}

/// The current values of an element's variables (model inputs, then free targets).
fn current_point(e: &Element, extra: &[f64]) -> Vec<f64> {
    let core = &e.model.core;
    let mut x: Vec<f64> = e
        .targets
        .design
        .iter()
        .flat_map(|d| core.values[core.global_range(&d.var)].to_vec())
        .collect();
    x.extend_from_slice(extra);
    x
}

/// One link's state: the parent's target, the child's response, multipliers and weights.
#[derive(Clone, Debug)]
struct LinkState {
    child: usize,
    name: String,
    t: Vec<f64>,
    r: Vec<f64>,
    v: Vec<f64>,
    w: Vec<f64>,
}

/// Runs target cascading.
pub fn run(problem: &mut Problem, atc: &AtcDriverSpec, options: &RunOptions) -> Report {
    let optimizer_name = problem.spec.optimizer.name();
    let Some(mut plan) = problem.atc.take() else {
        return mdf::base_report(
            problem,
            optimizer_name,
            "failed",
            "the `atc` driver needs `atc.elements`: a tree of elements, each with `components`, local \
             `design_variables`, `constraints`, and the `links` it shares with its `parent`; this file has none"
                .into(),
        );
    };
    let report = cascade(problem, &mut plan, atc, options);
    problem.atc = Some(plan);
    report
}

fn cascade(
    problem: &mut Problem,
    plan: &mut AtcPlan,
    atc: &AtcDriverSpec,
    options: &RunOptions,
) -> Report {
    let optimizer = problem.spec.optimizer.clone();
    let quiet = RunOptions::default();
    let n = plan.elements.len();
    let mut extras: Vec<Vec<f64>> = plan
        .elements
        .iter()
        .map(|e| e.extra.iter().map(|x| x.2).collect())
        .collect();
    // every link's state, from the elements' starting values
    let mut links = Vec::new();
    for (c, e) in plan.elements.iter().enumerate() {
        let Some(p) = e.parent else { continue };
        for (name, size, place) in &e.up {
            let r = side_value(e, *place, *size, &extras[c]);
            let (psize, start) = plan.elements[p].held[name];
            let xp = current_point(&plan.elements[p], &extras[p]);
            let t = xp[start..start + psize].to_vec();
            links.push(LinkState {
                child: c,
                name: name.clone(),
                t,
                r,
                v: vec![0.0; *size],
                w: vec![atc.initial_weight; *size],
            });
        }
    }
    let mut history = Vec::new();
    let mut solves = 0;
    let mut previous_norm = f64::INFINITY;
    let mut previous_f = f64::NAN;
    let mut status = "max_iterations";
    let mut message = format!(
        "{} outer iterations without reaching consistency",
        atc.max_iterations
    );
    let mut outer = 0;
    let mut last_failure = None;
    for iteration in 1..=atc.max_iterations {
        outer = iteration;
        let targets_before: Vec<Vec<f64>> = links.iter().map(|l| l.t.clone()).collect();
        // the inner loop: one pass is ADMM; more repeat the alternating solves with the
        // multipliers held until the targets and responses settle (the exact form)
        for pass in 0..atc.inner_iterations.max(1) {
            let settled_before: Vec<(Vec<f64>, Vec<f64>)> =
                links.iter().map(|l| (l.t.clone(), l.r.clone())).collect();
            #[allow(clippy::needless_range_loop)] // k indexes the elements and their extras alike
            for k in 0..n {
                let mut penalties = Vec::new();
                for l in links
                    .iter()
                    .filter(|l| plan.elements[l.child].parent == Some(k))
                {
                    let (_, start) = plan.elements[k].held[&l.name];
                    penalties.push(Penalty {
                        place: Place::Variables(start),
                        moves_target: true,
                        other: l.r.clone(),
                        v: l.v.clone(),
                        w: l.w.clone(),
                    });
                }
                for l in links.iter().filter(|l| l.child == k) {
                    let place = plan.elements[k]
                        .up
                        .iter()
                        .find(|u| u.0 == l.name)
                        .map(|u| u.2);
                    penalties.push(Penalty {
                        place: place.expect("every link has a child side"),
                        moves_target: false,
                        other: l.t.clone(),
                        v: l.v.clone(),
                        w: l.w.clone(),
                    });
                }
                let e = &mut plan.elements[k];
                let mut targets = e.targets.clone();
                for d in targets.design.iter_mut() {
                    let core = &e.model.core;
                    d.initial = Some(core.values[core.global_range(&d.var)].to_vec());
                }
                let (x, ok) = {
                    let inner = match MdfProblem::new(&mut e.model, &targets, TotalsMode::Auto) {
                        Ok(p) => p,
                        Err(m) => {
                            return mdf::base_report(
                                problem,
                                optimizer.name(),
                                "failed",
                                format!("element `{}`: {m}", plan.elements[k].name),
                            )
                        }
                    };
                    let mut nlp = ElementNlp {
                        inner,
                        objective_weight: if e.has_objective { 1.0 } else { 0.0 },
                        constraints: e.constraints,
                        extra: e
                            .extra
                            .iter()
                            .zip(&extras[k])
                            .map(|(b, &x)| (b.0, b.1, x))
                            .collect(),
                        penalties,
                    };
                    let result = super::solve::optimize(&optimizer, &mut nlp, &quiet);
                    let x = result.point.x.clone();
                    // leave the analysis at the element's answer
                    let _ = crate::nlp::Nlp::objective(&mut nlp, &x);
                    (x, result.status.as_str() == "converged")
                };
                solves += 1;
                if !ok {
                    last_failure = Some(e.name.clone());
                }
                let n_inner: usize = e.targets.design.iter().map(|d| d.var.size).sum();
                extras[k] = x[n_inner..].to_vec();
                for l in links.iter_mut() {
                    if plan.elements[l.child].parent == Some(k) {
                        let (size, start) = plan.elements[k].held[&l.name];
                        l.t = x[start..start + size].to_vec();
                    }
                    if l.child == k {
                        let e = &plan.elements[k];
                        let (_, size, place) = e.up.iter().find(|u| u.0 == l.name).expect("link");
                        l.r = side_value(e, *place, *size, &extras[k]);
                    }
                }
            }
            let inner_change = links
                .iter()
                .zip(&settled_before)
                .flat_map(|(l, (t, r))| {
                    l.t.iter()
                        .zip(t)
                        .chain(l.r.iter().zip(r))
                        .map(|(a, b)| (a - b).abs())
                })
                .fold(0.0, f64::max);
            if pass > 0 && inner_change < atc.inner_tolerance {
                break;
            }
        }
        let norm = links
            .iter()
            .flat_map(|l| l.t.iter().zip(&l.r).map(|(t, r)| (t - r).abs()))
            .fold(0.0, f64::max);
        let top = &plan.elements[0];
        let f = top.targets.objective.as_ref().map_or(f64::NAN, |o| {
            top.model.core.values[top.model.core.global_range(&o.var).start]
        });
        // consistency alone is not optimality: while the targets still move, weighted by 2w²
        // (ADMM's dual residual), the multipliers have not settled
        let moved = links
            .iter()
            .zip(&targets_before)
            .flat_map(|(l, b)| {
                l.t.iter()
                    .zip(b)
                    .zip(&l.w)
                    .map(|((t, b), w)| 2.0 * w * w * (t - b).abs())
            })
            .fold(0.0, f64::max);
        history.push(json!({
            "iteration": iteration,
            "consistency": norm,
            "target_change": moved,
            "objective": f,
            "max_weight": links.iter().flat_map(|l| l.w.iter().copied()).fold(0.0, f64::max),
            "element_solves": solves,
        }));
        if options.verbose {
            println!("atc iteration {iteration}  objective {f:.10e}  inconsistency {norm:.3e}");
        }
        let settled = (f - previous_f).abs() <= atc.objective_tolerance * f.abs().max(1.0)
            && moved < atc.consistency_tolerance;
        if norm < atc.consistency_tolerance && settled && last_failure.is_none() {
            status = "converged";
            message = format!(
                "consistent to {norm:.2e} after {iteration} outer iterations ({solves} element solves)"
            );
            break;
        }
        last_failure = None;
        previous_f = f;
        for l in links.iter_mut() {
            for k in 0..l.t.len() {
                let c = l.t[k] - l.r[k];
                l.v[k] += 2.0 * l.w[k] * l.w[k] * c;
            }
        }
        if norm > atc.gamma * previous_norm {
            for l in links.iter_mut() {
                for w in l.w.iter_mut() {
                    *w *= atc.beta;
                }
            }
        }
        previous_norm = norm;
    }
    // the answer on the whole problem's model: locals from their elements, shared values from
    // the targets their parents hold
    for d in problem.targets.design.clone() {
        let value = plan.elements.iter().enumerate().find_map(|(k, e)| {
            if e.locals.contains(&d.name) || e.held.contains_key(&d.name) && e.parent.is_none() {
                let x = current_point(e, &extras[k]);
                variable_start(&e.targets, &d.name)
                    .or_else(|| e.held.get(&d.name).map(|h| h.1))
                    .map(|s| x[s..s + d.var.size].to_vec())
            } else {
                None
            }
        });
        let value = value.or_else(|| {
            plan.elements.iter().enumerate().find_map(|(k, e)| {
                e.held.get(&d.name).map(|&(size, start)| {
                    current_point(e, &extras[k])[start..start + size].to_vec()
                })
            })
        });
        if let Some(v) = value {
            let r = problem.model.core.global_range(&d.var);
            problem.model.core.values[r].copy_from_slice(&v);
        }
    }
    let _ = problem.model.run();
    let mut report = mdf::base_report(problem, optimizer.name(), status, message);
    report.iterations = outer;
    report.counts.model_evaluations = solves;
    // the elements run their own analyses; Problem::run adds the main model's
    (
        report.counts.component_evaluations,
        report.counts.component_linearizations,
    ) = plan.counts();
    let final_norm = history
        .last()
        .and_then(|h| h["consistency"].as_f64())
        .unwrap_or(f64::NAN);
    report.metrics = json!({
        "iterations": history,
        "element_solves": solves,
        "consistency": final_norm,
        "elements": plan.elements.iter().map(|e| e.name.clone()).collect::<Vec<_>>(),
    });
    report
}

/// The values of an element's side of a link: its variables or its monitored outputs.
fn side_value(e: &Element, place: Place, size: usize, extra: &[f64]) -> Vec<f64> {
    match place {
        Place::Variables(s) => current_point(e, extra)[s..s + size].to_vec(),
        Place::Rows(s) => {
            // the monitored rows follow the element's constraints, in order
            let core = &e.model.core;
            e.targets
                .constraints
                .iter()
                .flat_map(|c| core.values[core.global_range(&c.var)].to_vec())
                .skip(e.constraints + s)
                .take(size)
                .collect()
        }
    }
}
