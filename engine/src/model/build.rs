//! From a problem spec to a [`Model`]: instantiate components, resolve promotions and
//! connections, lay out the global vector, check shapes and units, and order execution.

use super::graph::sequence;
use super::{Block, InputLink, Model, ModelCore, Slot, Source};
use crate::coupling::make_solver;
use crate::error::{did_you_mean, suggest, Location, SetupError};
use crate::registry::{BuildError, Registry};
use crate::spec::ProblemSpec;
use crate::units::{conversion, Conversion, Unit};
use crate::yaml::{serde_message_to_error, SourceMap};
use std::collections::HashMap;

fn invalid(location: Location, component: Option<&str>, message: String) -> SetupError {
    SetupError::Invalid {
        location,
        component: component.map(str::to_string),
        message,
    }
}

/// Where an input gets its value from, before layout.
enum Feed {
    Output(usize),
    Independent(String),
}

/// Builds the model of a problem.
pub fn build_model(
    spec: &ProblemSpec,
    registry: &Registry,
    map: &SourceMap,
) -> Result<Model, SetupError> {
    // components
    let mut slots = Vec::with_capacity(spec.components.len());
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (i, c) in spec.components.iter().enumerate() {
        let here = c
            .origin
            .clone()
            .unwrap_or_else(|| format!("components[{i}]"));
        if let Some(first) = seen.insert(c.name.as_str(), i) {
            return Err(invalid(
                map.locate(&format!("{here}.name")),
                Some(&c.name),
                format!("the name is used twice (first by components[{first}])"),
            ));
        }
        if c.name.is_empty() || c.name.contains('.') {
            return Err(invalid(
                map.locate(&format!("{here}.name")),
                None,
                format!(
                    "component name `{}` must be non-empty and have no `.`",
                    c.name
                ),
            ));
        }
        let nodes = c.nodes.unwrap_or(1);
        let discipline = registry
            .build_on(&c.kind, &c.options, nodes)
            .map_err(|e| match e {
                BuildError::UnknownType { name, suggestions } => SetupError::Unknown {
                    location: map.locate(&format!("{here}.type")),
                    what: "component type".into(),
                    name,
                    suggestions,
                },
                BuildError::Options { path, message } => {
                    let p = if path.is_empty() {
                        format!("{here}.options")
                    } else {
                        format!("{here}.options.{path}")
                    };
                    match serde_message_to_error(&p, &message, map) {
                        SetupError::Unknown {
                            location,
                            name,
                            suggestions,
                            ..
                        } => SetupError::Unknown {
                            location,
                            what: format!("option of `{}`", c.kind),
                            name,
                            suggestions,
                        },
                        other => invalid(
                            other_location(&other, map, &p),
                            Some(&c.name),
                            format!("bad options for `{}`: {message}", c.kind),
                        ),
                    }
                }
                BuildError::Setup(message) => invalid(
                    map.locate(&format!("{here}.options")),
                    Some(&c.name),
                    message,
                ),
            })?;
        let n_in = discipline.io().input_len();
        let nnz = discipline.pattern().nnz();
        slots.push(Slot {
            name: c.name.clone(),
            kind: c.kind.clone(),
            discipline,
            links: Vec::new(),
            output_offset: 0,
            output_len: 0,
            inputs: vec![0.0; n_in],
            partials: vec![0.0; nnz],
            evaluations: 0,
            linearizations: 0,
        });
    }

    // promotions: (component, variable index) → promoted name
    let mut promoted_in: Vec<Vec<String>> = Vec::new();
    let mut promoted_out: Vec<Vec<String>> = Vec::new();
    for (i, (c, slot)) in spec.components.iter().zip(&slots).enumerate() {
        let io = slot.discipline.io();
        let all = c.promotes.iter().any(|p| p == "*");
        for (j, p) in c.promotes.iter().enumerate() {
            if p != "*" && io.find(p).is_none() {
                let names = io
                    .inputs()
                    .iter()
                    .chain(io.outputs())
                    .map(|v| v.name.as_str());
                return Err(SetupError::Unknown {
                    location: map.locate(&format!("components[{i}].promotes[{j}]")),
                    what: format!("variable of component `{}` to promote", c.name),
                    name: p.clone(),
                    suggestions: suggest(p, names),
                });
            }
        }
        let name_of = |v: &str| {
            if all || c.promotes.iter().any(|p| p == v) {
                v.to_string()
            } else {
                format!("{}.{v}", c.name)
            }
        };
        promoted_in.push(io.inputs().iter().map(|v| name_of(&v.name)).collect());
        promoted_out.push(io.outputs().iter().map(|v| name_of(&v.name)).collect());
    }

    // output sources (laid out after the independents, offsets fixed later)
    let mut out_sources: Vec<Source> = Vec::new();
    let mut out_by_name: HashMap<String, usize> = HashMap::new();
    for (c, slot) in slots.iter().enumerate() {
        for (j, v) in slot.discipline.io().outputs().iter().enumerate() {
            let name = promoted_out[c][j].clone();
            let full = format!("{}.{}", slot.name, v.name);
            if let Some(&other) = out_by_name.get(&name) {
                let o: &Source = &out_sources[other];
                return Err(invalid(
                    map.locate(&format!("components[{c}].promotes")),
                    Some(&slot.name),
                    format!(
                        "output `{full}` is promoted as `{name}`, which `{}` already is",
                        o.aliases[0]
                    ),
                ));
            }
            out_by_name.insert(name.clone(), out_sources.len());
            if name != full {
                out_by_name.insert(full.clone(), out_sources.len());
            }
            out_sources.push(Source {
                name,
                aliases: vec![full],
                offset: 0,
                size: v.size(),
                shape: v.shape.clone(),
                units: v.units.clone(),
                owner: Some(c),
            });
        }
    }

    // explicit connections: input (component, var) → output source
    let mut explicit: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
    for (k, conn) in spec.connections.iter().enumerate() {
        let here = format!("connections[{k}]");
        let src = *out_by_name
            .get(&conn.from)
            .ok_or_else(|| SetupError::Unknown {
                location: map.locate(&format!("{here}.from")),
                what: "output".into(),
                name: conn.from.clone(),
                suggestions: suggest(&conn.from, out_by_name.keys().map(String::as_str)),
            })?;
        let mut targets = Vec::new();
        for (c, slot) in slots.iter().enumerate() {
            for (j, v) in slot.discipline.io().inputs().iter().enumerate() {
                let full = format!("{}.{}", slot.name, v.name);
                if promoted_in[c][j] == conn.to || full == conn.to {
                    targets.push((c, j));
                }
            }
        }
        if targets.is_empty() {
            let names: Vec<String> = slots
                .iter()
                .enumerate()
                .flat_map(|(c, s)| {
                    let p = promoted_in[c].clone();
                    s.discipline
                        .io()
                        .inputs()
                        .iter()
                        .map(move |v| format!("{}.{}", s.name, v.name))
                        .chain(p)
                        .collect::<Vec<_>>()
                })
                .collect();
            return Err(SetupError::Unknown {
                location: map.locate(&format!("{here}.to")),
                what: "input".into(),
                name: conn.to.clone(),
                suggestions: suggest(&conn.to, names.iter().map(String::as_str)),
            });
        }
        for t in targets {
            if let Some((_, first)) = explicit.insert(t, (src, k)) {
                return Err(invalid(
                    map.locate(&here),
                    Some(&slots[t.0].name),
                    format!(
                        "input `{}` is connected twice (connections[{first}] and connections[{k}])",
                        slots[t.0].discipline.io().inputs()[t.1].name
                    ),
                ));
            }
        }
    }

    // feeds of every input
    let mut feeds: Vec<Vec<Feed>> = Vec::new();
    for (c, names) in promoted_in.iter().enumerate() {
        let mut f = Vec::new();
        for (j, name) in names.iter().enumerate() {
            f.push(if let Some(&(src, _)) = explicit.get(&(c, j)) {
                Feed::Output(src)
            } else if let Some(&src) = out_by_name.get(name) {
                Feed::Output(src)
            } else {
                Feed::Independent(name.clone())
            });
        }
        feeds.push(f);
    }

    // independents, in order of first appearance
    let mut indep: Vec<Source> = Vec::new();
    let mut indep_by_name: HashMap<String, usize> = HashMap::new();
    let mut indep_defaults: Vec<Vec<f64>> = Vec::new();
    for (c, slot) in slots.iter().enumerate() {
        for (j, v) in slot.discipline.io().inputs().iter().enumerate() {
            if let Feed::Independent(name) = &feeds[c][j] {
                let full = format!("{}.{}", slot.name, v.name);
                match indep_by_name.get(name) {
                    Some(&k) => {
                        let s = &mut indep[k];
                        if s.size != v.size() {
                            return Err(invalid(
                                map.locate(&format!("components[{c}]")),
                                Some(&slot.name),
                                format!(
                                    "shape mismatch: promoted input `{name}` is {:?} in `{}` but {:?} in `{full}`",
                                    s.shape, s.aliases[0], v.shape
                                ),
                            ));
                        }
                        s.aliases.push(full);
                    }
                    None => {
                        indep_by_name.insert(name.clone(), indep.len());
                        indep.push(Source {
                            name: name.clone(),
                            aliases: vec![full],
                            offset: 0,
                            size: v.size(),
                            shape: v.shape.clone(),
                            units: v.units.clone(),
                            owner: None,
                        });
                        indep_defaults.push(v.default.clone());
                    }
                }
            }
        }
    }

    // layout: independents, then each component's outputs contiguously
    let independents = indep.len();
    let mut sources = indep;
    let mut offset = 0;
    for s in &mut sources {
        s.offset = offset;
        offset += s.size;
    }
    let first_out = sources.len();
    for (c, slot) in slots.iter_mut().enumerate() {
        slot.output_offset = offset;
        slot.output_len = slot.discipline.io().output_len();
        for s in out_sources.iter_mut().filter(|s| s.owner == Some(c)) {
            s.offset = offset;
            offset += s.size;
        }
    }
    sources.extend(out_sources);
    let mut values = vec![0.0; offset];
    for (k, d) in indep_defaults.iter().enumerate() {
        let s = &sources[k];
        values[s.offset..s.offset + s.size].copy_from_slice(d);
    }
    for slot in &slots {
        let d = slot.discipline.io().output_defaults();
        values[slot.output_offset..slot.output_offset + slot.output_len].copy_from_slice(&d);
    }

    // links with shape and unit checks
    for c in 0..slots.len() {
        let mut links = Vec::new();
        for (j, v) in slots[c].discipline.io().inputs().iter().enumerate() {
            let src = match &feeds[c][j] {
                Feed::Output(k) => first_out + k,
                Feed::Independent(name) => indep_by_name[name],
            };
            let s = &sources[src];
            let full = format!("{}.{}", slots[c].name, v.name);
            let at = || match explicit.get(&(c, j)) {
                Some(&(_, k)) => map.locate(&format!("connections[{k}]")),
                None => map.locate(&format!("components[{c}]")),
            };
            if s.size != v.size() {
                return Err(invalid(
                    at(),
                    Some(&slots[c].name),
                    format!(
                        "shape mismatch: `{}` has shape {:?} but input `{full}` expects {:?}",
                        s.aliases[0], s.shape, v.shape
                    ),
                ));
            }
            let conv = unit_conversion(s.units.as_deref(), v.units.as_deref()).map_err(|e| {
                invalid(
                    at(),
                    Some(&slots[c].name),
                    format!("cannot connect `{}` to `{full}`: {e}", s.aliases[0]),
                )
            })?;
            links.push(InputLink {
                local_offset: v.offset,
                size: v.size(),
                source: src,
                global_offset: s.offset,
                conversion: conv,
            });
        }
        slots[c].links = links;
    }

    let mut core = ModelCore {
        slots,
        sources,
        values,
        independents,
    };

    // values of independents from `inputs:`
    let mut given = vec![false; independents];
    for (name, value) in &spec.inputs {
        let here = format!("inputs.{name}");
        let s = core.find_source(name).map_err(|sugg| SetupError::Unknown {
            location: map.locate_key(&here),
            what: "input".into(),
            name: name.clone(),
            suggestions: sugg,
        })?;
        if s >= independents {
            return Err(invalid(
                map.locate_key(&here),
                None,
                format!(
                    "`{name}` is the output `{}`; only inputs that no output feeds take values",
                    core.sources[s].aliases[0]
                ),
            ));
        }
        let (numbers, units) = value.parts();
        let src = core.sources[s].clone();
        let vals = numbers
            .expand(src.size)
            .map_err(|m| invalid(map.locate(&here), None, format!("`{name}`: {m}")))?;
        let conv = match units {
            Some(u) => unit_conversion(Some(u), src.units.as_deref())
                .map_err(|e| invalid(map.locate(&here), None, format!("`{name}`: {e}")))?,
            None => Conversion::identity(),
        };
        for (k, v) in vals.iter().enumerate() {
            core.values[src.offset + k] = conv.apply(*v);
        }
        given[s] = true;
    }

    let dv_names: Vec<usize> = spec
        .design_variables
        .keys()
        .filter_map(|n| core.source_index(n.split('[').next().unwrap_or(n)))
        .collect();
    let warnings = (0..independents)
        .filter(|&s| !given[s] && !dv_names.contains(&s))
        .map(|s| {
            let src = &core.sources[s];
            format!(
                "input `{}` (read by `{}`) is not connected and keeps its default {}",
                src.name,
                src.aliases.join("`, `"),
                crate::error::brief_values(core.source_values(s))
            )
        })
        .collect();

    let (steps, groups) = sequence(&core);
    let mut blocks = Vec::new();
    for members in groups {
        let spec_solver = spec
            .coupling
            .blocks
            .iter()
            .find(|b| members.iter().any(|&m| core.slots[m].name == b.contains))
            .map(|b| &b.solver)
            .unwrap_or(&spec.coupling.solver);
        blocks.push(Block {
            solver: make_solver(spec_solver),
            members,
        });
    }
    for (k, b) in spec.coupling.blocks.iter().enumerate() {
        let in_block = blocks
            .iter()
            .any(|bl| bl.members.iter().any(|&m| core.slots[m].name == b.contains));
        if !in_block {
            let names = core.slots.iter().map(|s| s.name.as_str());
            let sugg = suggest(&b.contains, names);
            return Err(invalid(
                map.locate(&format!("coupling.blocks[{k}].contains")),
                None,
                format!(
                    "`{}` is not in any coupled block{}",
                    b.contains,
                    did_you_mean(&sugg)
                ),
            ));
        }
    }
    Ok(Model {
        core,
        sequence: steps,
        blocks,
        warnings,
    })
}

fn other_location(e: &SetupError, map: &SourceMap, path: &str) -> Location {
    match e {
        SetupError::Syntax { location, .. } => location.clone(),
        _ => map.locate(path),
    }
}

/// The conversion from `from` to `to` units; either missing means dimensionless, and an input in
/// units `*` (the engine's built-in phase components) takes its source's units unchanged.
pub fn unit_conversion(from: Option<&str>, to: Option<&str>) -> Result<Conversion, String> {
    match (from, to) {
        // an input declared with units `*` takes whatever its source has
        (_, Some("*")) => Ok(Conversion::identity()),
        (None, None) => Ok(Conversion::identity()),
        (Some(a), Some(b)) if a == b => Ok(Conversion::identity()),
        (Some(a), Some(b)) => conversion(a, b).map_err(|e| e.to_string()),
        (Some(u), None) | (None, Some(u)) => {
            let parsed = Unit::parse(u).map_err(|e| e.to_string())?;
            if parsed.dimension.is_dimensionless() && parsed.offset == 0.0 {
                let f = parsed.scale;
                Ok(if from.is_some() {
                    Conversion {
                        factor: f,
                        shift: 0.0,
                    }
                } else {
                    Conversion {
                        factor: 1.0 / f,
                        shift: 0.0,
                    }
                })
            } else {
                let (a, b) = (from.unwrap_or("(none)"), to.unwrap_or("(none)"));
                Err(format!(
                    "cannot convert `{a}` to `{b}`: one side has units ({}) and the other has none",
                    parsed.dimension_string()
                ))
            }
        }
    }
}
