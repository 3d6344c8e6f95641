//! Declared inputs and outputs, and the typed handles a component keeps to read and write them.
//!
//! `setup` declares each variable once ([`Io::add_input`], [`Io::add_output`]) and keeps the
//! returned [`Input`] / [`Output`] handles; `compute` indexes the [`Inputs`] and [`Outputs`] views
//! with them, so the hot path does no hashing and no string comparison.

use super::sparsity::Sparsity;
use std::ops::{Index, IndexMut};

/// Whether a variable is read or written by its component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Read by the component.
    Input,
    /// Written by the component (an explicit output, or an implicit component's state).
    Output,
}

/// What a component declares about one variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Name, local to the component.
    pub name: String,
    /// Shape: `[]` scalar, `[n]` vector, `[r, c]` matrix (row-major).
    pub shape: Vec<usize>,
    /// Unit string (see [`crate::units`]); `None` is dimensionless.
    pub units: Option<String>,
    /// Default value, flat, one entry per element.
    pub default: Vec<f64>,
    /// One-line description.
    pub description: String,
    /// Read or written.
    pub direction: Direction,
    /// Offset of this variable in its component's flat input (or output) vector.
    pub offset: usize,
}

impl Variable {
    /// Number of elements.
    pub fn size(&self) -> usize {
        self.shape.iter().product()
    }
}

/// A variable's declaration, built fluently: `VarSpec::scalar(1.0).units("m").describe("…")`.
#[derive(Clone, Debug, PartialEq)]
pub struct VarSpec {
    shape: Vec<usize>,
    units: Option<String>,
    default: Vec<f64>,
    description: String,
}

impl VarSpec {
    /// A scalar with a default value.
    pub fn scalar(default: f64) -> Self {
        Self {
            shape: Vec::new(),
            units: None,
            default: vec![default],
            description: String::new(),
        }
    }

    /// A vector of `n` elements, each defaulting to `fill`.
    pub fn vector(n: usize, fill: f64) -> Self {
        Self {
            shape: vec![n],
            units: None,
            default: vec![fill; n],
            description: String::new(),
        }
    }

    /// A vector with the given default values.
    pub fn values(values: &[f64]) -> Self {
        Self {
            shape: vec![values.len()],
            units: None,
            default: values.to_vec(),
            description: String::new(),
        }
    }

    /// A row-major `rows × cols` matrix, each element defaulting to `fill`.
    pub fn matrix(rows: usize, cols: usize, fill: f64) -> Self {
        Self {
            shape: vec![rows, cols],
            units: None,
            default: vec![fill; rows * cols],
            description: String::new(),
        }
    }

    /// A variable of any shape, each element defaulting to `fill`.
    pub fn shaped(shape: Vec<usize>, fill: f64) -> Self {
        let n = shape.iter().product();
        Self {
            shape,
            units: None,
            default: vec![fill; n],
            description: String::new(),
        }
    }

    /// Replaces the default values (one per element, row-major).
    pub fn with_default(mut self, values: &[f64]) -> Self {
        self.default = values.to_vec();
        self
    }

    /// Sets the units (see [`crate::units`]).
    pub fn units(mut self, units: &str) -> Self {
        self.units = if units.trim().is_empty() {
            None
        } else {
            Some(units.to_string())
        };
        self
    }

    /// Sets the units if given.
    pub fn maybe_units(self, units: Option<&str>) -> Self {
        match units {
            Some(u) => self.units(u),
            None => self,
        }
    }

    /// Sets the one-line description.
    pub fn describe(mut self, description: &str) -> Self {
        self.description = description.to_string();
        self
    }
}

/// Handle to one of a component's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Input {
    index: usize,
    offset: usize,
    size: usize,
}

/// Handle to one of a component's outputs (or, for an implicit component, states and residuals).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Output {
    index: usize,
    offset: usize,
    size: usize,
}

macro_rules! handle_accessors {
    ($t:ty) => {
        impl $t {
            /// Position of the variable among its component's declarations of this kind.
            pub fn index(&self) -> usize {
                self.index
            }
            /// Offset in the component's flat vector.
            pub fn offset(&self) -> usize {
                self.offset
            }
            /// Number of elements.
            pub fn size(&self) -> usize {
                self.size
            }
            /// The flat range of this variable.
            pub fn range(&self) -> std::ops::Range<usize> {
                self.offset..self.offset + self.size
            }
        }
    };
}
handle_accessors!(Input);
handle_accessors!(Output);

/// A declared block of partial derivatives: `∂ of / ∂ wrt` with a structure.
#[derive(Clone, Debug, PartialEq)]
pub struct PartialDecl {
    /// Output (or residual) index.
    pub of: usize,
    /// Column variable: an input, or (implicit components) a state.
    pub wrt: PartialWrt,
    /// Structure of the block.
    pub sparsity: Sparsity,
    /// What is known of the block's second derivatives.
    pub linearity: Linearity,
}

/// What a component knows of how an output depends on one variable, beyond its sparsity. It
/// spares second-order passes and keeps false entries out of the Hessian of the Lagrangian,
/// where one dense row's pairs would fill a whole block of the KKT matrix.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Linearity {
    /// No structure known.
    #[default]
    Nonlinear,
    /// The output is linear in this variable: no second derivatives between its elements
    /// (mixed ones with other variables may remain, as in `duration · Σ wₖ Lₖ`).
    Linear,
    /// The partials are constants: no second derivatives involving this variable at all.
    Constant,
}

/// The column side of a declared partial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PartialWrt {
    /// With respect to an input.
    Input(usize),
    /// With respect to a state (an implicit component's output).
    Output(usize),
}

/// What `setup` fills in: the component's variables and declared partials.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Io {
    inputs: Vec<Variable>,
    outputs: Vec<Variable>,
    partials: Vec<PartialDecl>,
    input_len: usize,
    output_len: usize,
    errors: Vec<String>,
    nodes: usize,
    piecewise_constant: bool,
}

impl Io {
    /// An empty declaration for a component outside any phase (one node).
    pub fn new() -> Self {
        Self::with_nodes(1)
    }

    /// An empty declaration for a component vectorized over `nodes` time nodes.
    pub fn with_nodes(nodes: usize) -> Self {
        Self {
            nodes: nodes.max(1),
            ..Self::default()
        }
    }

    /// Number of time nodes the component is vectorized over (1 outside a phase). A
    /// time-vectorized component sizes its variables with it: `VarSpec::vector(io.nodes(), …)`.
    pub fn nodes(&self) -> usize {
        self.nodes.max(1)
    }

    fn check_name(&mut self, name: &str) {
        if name.is_empty() || self.find(name).is_some() {
            self.errors.push(format!(
                "variable `{name}` is declared twice or has no name"
            ));
        }
        if invalid_name(name) {
            self.errors
                .push(format!("variable name `{name}` is not valid"));
        }
    }

    fn make(&self, name: &str, spec: VarSpec, direction: Direction, offset: usize) -> Variable {
        Variable {
            name: name.to_string(),
            shape: spec.shape,
            units: spec.units,
            default: spec.default,
            description: spec.description,
            direction,
            offset,
        }
    }

    /// Declares an input and returns its handle.
    pub fn add_input(&mut self, name: &str, spec: VarSpec) -> Input {
        self.check_name(name);
        let var = self.make(name, spec, Direction::Input, self.input_len);
        self.check_default(&var);
        let handle = Input {
            index: self.inputs.len(),
            offset: self.input_len,
            size: var.size(),
        };
        self.input_len += var.size();
        self.inputs.push(var);
        handle
    }

    /// Declares an output (an implicit component's state) and returns its handle.
    pub fn add_output(&mut self, name: &str, spec: VarSpec) -> Output {
        self.check_name(name);
        let var = self.make(name, spec, Direction::Output, self.output_len);
        self.check_default(&var);
        let handle = Output {
            index: self.outputs.len(),
            offset: self.output_len,
            size: var.size(),
        };
        self.output_len += var.size();
        self.outputs.push(var);
        handle
    }

    fn check_default(&mut self, var: &Variable) {
        if var.default.len() != var.size() {
            self.errors.push(format!(
                "variable `{}` has shape {:?} ({} elements) but {} default values",
                var.name,
                var.shape,
                var.size(),
                var.default.len()
            ));
        }
    }

    /// Declares that output `of` depends on input `wrt` with the given structure. A component that
    /// declares no partials at all is taken as dense in every (output, input) pair.
    pub fn declare_partials(&mut self, of: Output, wrt: Input, sparsity: Sparsity) {
        self.declare(
            of,
            PartialWrt::Input(wrt.index),
            sparsity,
            Linearity::Nonlinear,
        );
    }

    /// As [`Io::declare_partials`], where `of` is linear in `wrt` (no second derivatives
    /// between `wrt`'s elements).
    pub fn declare_linear_partials(&mut self, of: Output, wrt: Input, sparsity: Sparsity) {
        self.declare(
            of,
            PartialWrt::Input(wrt.index),
            sparsity,
            Linearity::Linear,
        );
    }

    /// Declares the component piecewise constant in its inputs (a binning, a table lookup by
    /// cell): its outputs are constants to an optimizer, with no partials (where a component
    /// that declares none is otherwise taken as dense), and a finite
    /// difference across a cell edge is a jump, not a derivative, so the partials check skips
    /// it and says so.
    pub fn declare_piecewise_constant(&mut self) {
        self.piecewise_constant = true;
    }

    /// Whether [`Io::declare_piecewise_constant`] was called.
    pub fn is_piecewise_constant(&self) -> bool {
        self.piecewise_constant
    }

    /// As [`Io::declare_partials`], where `∂of/∂wrt` is constant (no second derivatives
    /// involving `wrt`).
    pub fn declare_constant_partials(&mut self, of: Output, wrt: Input, sparsity: Sparsity) {
        self.declare(
            of,
            PartialWrt::Input(wrt.index),
            sparsity,
            Linearity::Constant,
        );
    }

    fn declare(&mut self, of: Output, wrt: PartialWrt, sparsity: Sparsity, linearity: Linearity) {
        self.partials.push(PartialDecl {
            of: of.index,
            wrt,
            sparsity,
            linearity,
        });
    }

    /// Declares that residual `of` depends on state `wrt` (implicit components).
    pub fn declare_state_partials(&mut self, of: Output, wrt: Output, sparsity: Sparsity) {
        self.declare(
            of,
            PartialWrt::Output(wrt.index),
            sparsity,
            Linearity::Nonlinear,
        );
    }

    /// Records a setup problem found by the component itself (reported with its name).
    pub fn error(&mut self, message: impl Into<String>) {
        self.errors.push(message.into());
    }

    /// The declared inputs, in order.
    pub fn inputs(&self) -> &[Variable] {
        &self.inputs
    }

    /// The declared outputs, in order.
    pub fn outputs(&self) -> &[Variable] {
        &self.outputs
    }

    /// The declared partial blocks (empty: dense in every pair).
    pub fn partials(&self) -> &[PartialDecl] {
        &self.partials
    }

    /// Total number of input elements.
    pub fn input_len(&self) -> usize {
        self.input_len
    }

    /// Total number of output elements.
    pub fn output_len(&self) -> usize {
        self.output_len
    }

    /// Problems recorded during setup.
    pub fn errors(&self) -> &[String] {
        &self.errors
    }

    /// Finds a variable by name (inputs first).
    pub fn find(&self, name: &str) -> Option<&Variable> {
        self.inputs
            .iter()
            .chain(self.outputs.iter())
            .find(|v| v.name == name)
    }

    /// Flat default values of all inputs.
    pub fn input_defaults(&self) -> Vec<f64> {
        self.inputs.iter().flat_map(|v| v.default.clone()).collect()
    }

    /// Flat default values of all outputs.
    pub fn output_defaults(&self) -> Vec<f64> {
        self.outputs
            .iter()
            .flat_map(|v| v.default.clone())
            .collect()
    }
}

fn invalid_name(name: &str) -> bool {
    !name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':')
}

/// Read-only view of a component's flat input (or state) vector, indexed by handles.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a, S> {
    data: &'a [S],
}

impl<'a, S: Copy> Inputs<'a, S> {
    /// Wraps a flat vector laid out as the component declared.
    pub fn new(data: &'a [S]) -> Self {
        Self { data }
    }

    /// The first (for a scalar, the only) element of an input.
    pub fn scalar(&self, h: Input) -> S {
        self.data[h.offset]
    }

    /// The first element of a state (implicit components).
    pub fn state(&self, h: Output) -> S {
        self.data[h.offset]
    }

    /// The whole flat vector.
    pub fn as_slice(&self) -> &'a [S] {
        self.data
    }
}

impl<S> Index<Input> for Inputs<'_, S> {
    type Output = [S];
    fn index(&self, h: Input) -> &[S] {
        &self.data[h.offset..h.offset + h.size]
    }
}

impl<S> Index<Output> for Inputs<'_, S> {
    type Output = [S];
    fn index(&self, h: Output) -> &[S] {
        &self.data[h.offset..h.offset + h.size]
    }
}

/// Writable view of a component's flat output (or residual) vector, indexed by handles.
#[derive(Debug)]
pub struct Outputs<'a, S> {
    data: &'a mut [S],
}

impl<'a, S: Copy> Outputs<'a, S> {
    /// Wraps a flat vector laid out as the component declared.
    pub fn new(data: &'a mut [S]) -> Self {
        Self { data }
    }

    /// Sets a scalar output (the first element of a vector).
    pub fn set(&mut self, h: Output, value: S) {
        self.data[h.offset] = value;
    }

    /// The whole flat vector.
    pub fn as_mut_slice(&mut self) -> &mut [S] {
        self.data
    }
}

impl<S> Index<Output> for Outputs<'_, S> {
    type Output = [S];
    fn index(&self, h: Output) -> &[S] {
        &self.data[h.offset..h.offset + h.size]
    }
}

impl<S> IndexMut<Output> for Outputs<'_, S> {
    fn index_mut(&mut self, h: Output) -> &mut [S] {
        &mut self.data[h.offset..h.offset + h.size]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_index_flat_vectors() {
        let mut io = Io::new();
        let a = io.add_input("a", VarSpec::scalar(1.0));
        let b = io.add_input("b", VarSpec::vector(3, 2.0).units("m"));
        let y = io.add_output("y", VarSpec::vector(2, 0.0));
        assert_eq!(io.input_len(), 4);
        assert_eq!(io.input_defaults(), vec![1.0, 2.0, 2.0, 2.0]);
        let data = [1.0, 2.0, 3.0, 4.0];
        let inputs = Inputs::new(&data);
        assert_eq!(inputs.scalar(a), 1.0);
        assert_eq!(&inputs[b], &[2.0, 3.0, 4.0]);
        let mut out = [0.0; 2];
        let mut outputs = Outputs::new(&mut out);
        outputs[y][1] = 5.0;
        assert_eq!(out, [0.0, 5.0]);
    }

    #[test]
    fn duplicate_names_are_recorded() {
        let mut io = Io::new();
        io.add_input("a", VarSpec::scalar(1.0));
        io.add_output("a", VarSpec::scalar(1.0));
        assert_eq!(io.errors().len(), 1);
    }
}
