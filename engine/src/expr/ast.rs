//! The syntax tree of a formula, and the reserved names (functions and constants).

/// A node of the syntax tree, with the column used to report errors about it.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Node {
    pub kind: Kind,
    /// 1-based column: the operator of a binary node, the name of an input, index or call, the
    /// first character of a number, the `-` of a negation.
    pub col: usize,
}

/// What a node computes.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Kind {
    /// A literal number or a named constant.
    Num(f64),
    /// Input `k` (an index into the expression's input list), elementwise.
    Input(usize),
    /// One element of input `input`.
    Index { input: usize, index: usize },
    /// Unary minus.
    Neg(Box<Node>),
    /// A binary operator.
    Binary {
        op: BinOp,
        lhs: Box<Node>,
        rhs: Box<Node>,
    },
    /// A function call (argument count already checked).
    Call { func: Func, args: Vec<Node> },
}

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

impl BinOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Pow => "^",
        }
    }
}

/// The built-in functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Func {
    Exp,
    Log,
    Log10,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Abs,
    Min,
    Max,
    Sum,
}

/// How many arguments a function takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Arity {
    Exactly(usize),
    AtLeast(usize),
}

/// Every function, by name.
pub(super) const FUNCTIONS: [(&str, Func); 18] = [
    ("exp", Func::Exp),
    ("log", Func::Log),
    ("log10", Func::Log10),
    ("sqrt", Func::Sqrt),
    ("sin", Func::Sin),
    ("cos", Func::Cos),
    ("tan", Func::Tan),
    ("asin", Func::Asin),
    ("acos", Func::Acos),
    ("atan", Func::Atan),
    ("atan2", Func::Atan2),
    ("sinh", Func::Sinh),
    ("cosh", Func::Cosh),
    ("tanh", Func::Tanh),
    ("abs", Func::Abs),
    ("min", Func::Min),
    ("max", Func::Max),
    ("sum", Func::Sum),
];

/// The named constants.
pub(super) const CONSTANTS: [(&str, f64); 2] =
    [("pi", std::f64::consts::PI), ("e", std::f64::consts::E)];

impl Func {
    /// The function called `name`, if any.
    pub fn lookup(name: &str) -> Option<Func> {
        FUNCTIONS.iter().find(|(n, _)| *n == name).map(|&(_, f)| f)
    }

    /// The function's name as written.
    pub fn name(self) -> &'static str {
        FUNCTIONS
            .iter()
            .find(|&&(_, f)| f == self)
            .map_or("?", |&(n, _)| n)
    }

    /// The number of arguments it accepts.
    pub fn arity(self) -> Arity {
        match self {
            Func::Atan2 => Arity::Exactly(2),
            Func::Min | Func::Max => Arity::AtLeast(2),
            _ => Arity::Exactly(1),
        }
    }

    /// How the arguments read in a message, e.g. `atan2(y, x)`.
    pub fn signature(self) -> String {
        match self {
            Func::Atan2 => "atan2(y, x)".to_string(),
            Func::Min | Func::Max => format!("{}(a, b, ...)", self.name()),
            Func::Sum => "sum(v)".to_string(),
            _ => format!("{}(x)", self.name()),
        }
    }
}

/// The value of the constant called `name`, if any.
pub(super) fn constant(name: &str) -> Option<f64> {
    CONSTANTS.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for (name, f) in FUNCTIONS {
            assert_eq!(Func::lookup(name), Some(f));
            assert_eq!(f.name(), name);
        }
        assert_eq!(Func::lookup("sqr"), None);
        assert_eq!(constant("pi"), Some(std::f64::consts::PI));
        assert_eq!(constant("x"), None);
        assert_eq!(Func::Atan2.signature(), "atan2(y, x)");
    }
}
