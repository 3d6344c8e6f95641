//! The model: components wired into one flat vector, an execution sequence of single components
//! and coupled blocks, and the machinery to run and linearize it.
//!
//! Every *source* (an output, or an independent variable that no output feeds, OpenMDAO's
//! auto-IVC) owns a contiguous range of one global vector. Each component input is a link to a
//! source with a unit conversion fixed at setup, so a run gathers inputs with one multiply-add
//! per element and no lookups.

mod assembly;
mod build;
mod graph;
mod run;
mod split;

pub use assembly::Assembly;
pub use build::{build_model, unit_conversion};
pub use graph::{ExecutionStep, GraphView};
pub use run::{BlockReport, RunReport};
pub use split::ComponentSplit;

use crate::component::Discipline;
use crate::coupling::BlockSolver;
use crate::units::Conversion;

/// One source of values: an output or an independent variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    /// Promoted name if promoted, else `component.variable`.
    pub name: String,
    /// Full names that resolve to this source (`d1.y1`; for an independent, every input it feeds).
    pub aliases: Vec<String>,
    /// Offset in the global vector.
    pub offset: usize,
    /// Number of elements.
    pub size: usize,
    /// Shape.
    pub shape: Vec<usize>,
    /// Units, if any.
    pub units: Option<String>,
    /// The component that writes it; `None` for an independent variable.
    pub owner: Option<usize>,
}

/// An input's link to its source.
#[derive(Clone, Debug, PartialEq)]
pub struct InputLink {
    /// Offset in the component's input vector.
    pub local_offset: usize,
    /// Number of elements.
    pub size: usize,
    /// Source index.
    pub source: usize,
    /// Offset of the source in the global vector.
    pub global_offset: usize,
    /// Source units to input units.
    pub conversion: Conversion,
}

/// A component in the model, with its links and buffers.
pub struct Slot {
    /// Component name.
    pub name: String,
    /// Its registered type.
    pub kind: String,
    /// The discipline.
    pub discipline: Box<dyn Discipline>,
    /// One link per input variable, in declaration order.
    pub links: Vec<InputLink>,
    /// Offset of its outputs in the global vector.
    pub output_offset: usize,
    /// Number of output elements.
    pub output_len: usize,
    /// Gathered inputs.
    pub inputs: Vec<f64>,
    /// Last partials, on the discipline's pattern.
    pub partials: Vec<f64>,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Linearizations so far.
    pub linearizations: usize,
}

impl std::fmt::Debug for Slot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Slot")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

/// The components, sources and values: what coupling solvers and totals work on.
#[derive(Debug)]
pub struct ModelCore {
    /// Components in declaration order.
    pub slots: Vec<Slot>,
    /// Sources: independents first, then outputs.
    pub sources: Vec<Source>,
    /// The global vector.
    pub values: Vec<f64>,
    /// Number of independent sources (they come first).
    pub independents: usize,
}

/// A coupled block and its solver.
pub struct Block {
    /// Component indices, in declaration order.
    pub members: Vec<usize>,
    /// The solver.
    pub solver: Box<dyn BlockSolver>,
}

impl std::fmt::Debug for Block {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Block")
            .field("members", &self.members)
            .field("solver", &self.solver.name())
            .finish()
    }
}

/// A built model.
#[derive(Debug)]
pub struct Model {
    /// Components, sources, values.
    pub core: ModelCore,
    /// The order of execution.
    pub sequence: Vec<ExecutionStep>,
    /// Coupled blocks, referenced by the sequence.
    pub blocks: Vec<Block>,
    /// Setup warnings (unconnected inputs left at their defaults, …).
    pub warnings: Vec<String>,
}

/// A resolved reference to (part of) a source.
#[derive(Clone, Debug, PartialEq)]
pub struct VarRef {
    /// The name as written.
    pub name: String,
    /// Source index.
    pub source: usize,
    /// First element within the source.
    pub start: usize,
    /// Number of elements.
    pub size: usize,
}

impl ModelCore {
    /// Copies a component's inputs from their sources.
    pub fn gather(&mut self, c: usize) {
        let slot = &mut self.slots[c];
        for link in &slot.links {
            let src = &self.values[link.global_offset..link.global_offset + link.size];
            let dst = &mut slot.inputs[link.local_offset..link.local_offset + link.size];
            if link.conversion.is_identity() {
                dst.copy_from_slice(src);
            } else {
                for (d, &s) in dst.iter_mut().zip(src) {
                    *d = link.conversion.apply(s);
                }
            }
        }
    }

    /// Global range of a component's outputs.
    pub fn output_range(&self, c: usize) -> std::ops::Range<usize> {
        let s = &self.slots[c];
        s.output_offset..s.output_offset + s.output_len
    }

    /// Values of a source.
    pub fn source_values(&self, s: usize) -> &[f64] {
        let src = &self.sources[s];
        &self.values[src.offset..src.offset + src.size]
    }

    /// The source of this name or alias, if any (without the close names of
    /// [`find_source`](Self::find_source), for a caller that only asks whether it exists).
    pub fn source_index(&self, name: &str) -> Option<usize> {
        self.sources
            .iter()
            .position(|s| s.name == name || s.aliases.iter().any(|a| a == name))
    }

    /// Finds a source by its name or any alias, with close names if there is none.
    pub fn find_source(&self, name: &str) -> Result<usize, Vec<String>> {
        if let Some(i) = self.source_index(name) {
            return Ok(i);
        }
        let names = self.sources.iter().flat_map(|s| {
            std::iter::once(s.name.as_str()).chain(s.aliases.iter().map(String::as_str))
        });
        Err(crate::error::suggest(name, names))
    }

    /// Resolves `name` or `name[i]` to a source range, if it names one (without the close names
    /// of [`resolve`](Self::resolve)'s error, for a caller that only probes).
    pub fn try_resolve(&self, name: &str) -> Option<VarRef> {
        let base = name
            .strip_suffix(']')
            .and_then(|s| s.split_once('['))
            .map_or(name, |(b, _)| b);
        self.source_index(base)?;
        self.resolve(name).ok()
    }

    /// Resolves `name` or `name[i]` to a source range.
    pub fn resolve(&self, name: &str) -> Result<VarRef, String> {
        let (base, index) = match name.strip_suffix(']').and_then(|s| s.split_once('[')) {
            Some((b, i)) => (
                b,
                Some(
                    i.trim()
                        .parse::<usize>()
                        .map_err(|_| format!("`{name}`: the index is not a whole number"))?,
                ),
            ),
            None => (name, None),
        };
        let s = self.find_source(base).map_err(|sugg| {
            format!(
                "no variable named `{base}`{}",
                crate::error::did_you_mean(&sugg)
            )
        })?;
        let size = self.sources[s].size;
        match index {
            Some(i) if i >= size => Err(format!(
                "`{name}`: index {i} is out of range for `{base}` of {size} elements"
            )),
            Some(i) => Ok(VarRef {
                name: name.to_string(),
                source: s,
                start: i,
                size: 1,
            }),
            None => Ok(VarRef {
                name: name.to_string(),
                source: s,
                start: 0,
                size,
            }),
        }
    }

    /// Global indices of a reference.
    pub fn global_range(&self, r: &VarRef) -> std::ops::Range<usize> {
        let o = self.sources[r.source].offset + r.start;
        o..o + r.size
    }

    /// Total evaluations and linearizations over all components.
    pub fn counts(&self) -> (usize, usize) {
        self.slots.iter().fold((0, 0), |(e, l), s| {
            (e + s.evaluations, l + s.linearizations)
        })
    }
}
