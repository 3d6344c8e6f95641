//! Compiles the syntax tree to postfix programs (one per `sum` body, plus the main one).
//!
//! Constant subexpressions are folded, and a power with a constant exponent becomes `powi`
//! (integer-valued exponent, also when written `2.0`) or `powf`; only a variable exponent uses
//! `powd`, so `x^2` differentiates correctly at `x = 0` and for negative `x`.

use super::ast::{BinOp, Func, Kind, Node};
use super::eval::{apply_binary, apply_unary};
use crate::scalar::Scalar;

/// A one-operand instruction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Unary {
    Neg,
    PowI(i32),
    PowF(f64),
    /// A one-argument function (never `atan2`, `min`, `max` or `sum`).
    Func(Func),
}

/// A two-operand instruction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Binary {
    Add,
    Sub,
    Mul,
    Div,
    /// Power with a variable exponent.
    PowD,
    Atan2,
}

/// One instruction of a postfix program.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Op {
    Const(f64),
    /// Input `k` at the current element (element 0 if it has length 1).
    Load(usize),
    /// Input `k` at a fixed element.
    LoadAt(usize, usize),
    Unary(Unary),
    Binary(Binary),
    /// The smallest (by value) of the top `n` stack entries.
    Min(usize),
    /// The largest (by value) of the top `n` stack entries.
    Max(usize),
    /// The sum over its elements of the program with this id.
    Sum(usize),
}

/// A postfix program and the inputs it loads elementwise (which give a `sum` its length).
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct Program {
    pub ops: Vec<Op>,
    pub refs: Vec<usize>,
}

/// All programs of an expression; program 0 computes one output element.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Code {
    pub programs: Vec<Program>,
    /// Enough stack for any evaluation (the total instruction count bounds the depth).
    pub stack_hint: usize,
}

/// Compiles `ast` into program 0 (and one more program per `sum`).
pub(super) fn compile(ast: &Node) -> Code {
    let mut code = Code {
        programs: Vec::new(),
        stack_hint: 0,
    };
    code.program(ast);
    code.stack_hint = code.programs.iter().map(|p| p.ops.len()).sum();
    code
}

impl Code {
    fn program(&mut self, root: &Node) -> usize {
        let id = self.programs.len();
        self.programs.push(Program::default());
        let mut ops = Vec::new();
        self.emit(root, &mut ops);
        let mut refs: Vec<usize> = (ops.iter())
            .filter_map(|op| match op {
                Op::Load(k) => Some(*k),
                _ => None,
            })
            .collect();
        refs.sort_unstable();
        refs.dedup();
        self.programs[id] = Program { ops, refs };
        id
    }

    fn emit(&mut self, node: &Node, ops: &mut Vec<Op>) {
        if let Some(value) = fold(node) {
            ops.push(Op::Const(value));
            return;
        }
        match &node.kind {
            Kind::Num(value) => ops.push(Op::Const(*value)),
            Kind::Input(k) => ops.push(Op::Load(*k)),
            Kind::Index { input, index } => ops.push(Op::LoadAt(*input, *index)),
            Kind::Neg(x) => {
                self.emit(x, ops);
                ops.push(Op::Unary(Unary::Neg));
            }
            Kind::Binary { op, lhs, rhs } => {
                self.emit(lhs, ops);
                match (op, fold(rhs)) {
                    (BinOp::Pow, Some(c)) => ops.push(Op::Unary(pow_const(c))),
                    _ => {
                        self.emit(rhs, ops);
                        ops.push(Op::Binary(binary(*op)));
                    }
                }
            }
            Kind::Call { func, args } => match func {
                Func::Sum => {
                    let id = self.program(&args[0]);
                    ops.push(Op::Sum(id));
                }
                _ => {
                    for a in args {
                        self.emit(a, ops);
                    }
                    ops.push(match func {
                        Func::Min => Op::Min(args.len()),
                        Func::Max => Op::Max(args.len()),
                        Func::Atan2 => Op::Binary(Binary::Atan2),
                        f => Op::Unary(Unary::Func(*f)),
                    });
                }
            },
        }
    }
}

fn binary(op: BinOp) -> Binary {
    match op {
        BinOp::Add => Binary::Add,
        BinOp::Sub => Binary::Sub,
        BinOp::Mul => Binary::Mul,
        BinOp::Div => Binary::Div,
        BinOp::Pow => Binary::PowD,
    }
}

/// The instruction for `x ^ c` with a constant `c`.
fn pow_const(c: f64) -> Unary {
    if c.fract() == 0.0 && c.abs() <= f64::from(i32::MAX) {
        // Exact: `c` is an integer within i32 range.
        Unary::PowI(c as i32)
    } else {
        Unary::PowF(c)
    }
}

/// The value of a subexpression that reads no input (`sum` is never folded), computed with the
/// same operations evaluation uses.
fn fold(node: &Node) -> Option<f64> {
    match &node.kind {
        Kind::Num(value) => Some(*value),
        Kind::Input(_) | Kind::Index { .. } => None,
        Kind::Neg(x) => Some(apply_unary(Unary::Neg, fold(x)?)),
        Kind::Binary { op, lhs, rhs } => {
            let (a, c) = (fold(lhs)?, fold(rhs)?);
            Some(match op {
                BinOp::Pow => apply_unary(pow_const(c), a),
                _ => apply_binary(binary(*op), a, c),
            })
        }
        Kind::Call { func, args } => {
            let values = (args.iter().map(fold)).collect::<Option<Vec<f64>>>()?;
            match func {
                Func::Sum => None,
                Func::Min => values.into_iter().reduce(Scalar::min_by_value),
                Func::Max => values.into_iter().reduce(Scalar::max_by_value),
                Func::Atan2 => Some(apply_binary(Binary::Atan2, values[0], values[1])),
                f => Some(apply_unary(Unary::Func(*f), values[0])),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Expression;

    fn main_ops(text: &str) -> Vec<Op> {
        Expression::parse(text).unwrap().code.programs[0]
            .ops
            .clone()
    }

    #[test]
    fn power_instruction_follows_the_exponent() {
        let load = Op::Load(0);
        assert_eq!(main_ops("y = x^2"), [load, Op::Unary(Unary::PowI(2))]);
        assert_eq!(main_ops("y = x^2.0"), [load, Op::Unary(Unary::PowI(2))]);
        assert_eq!(main_ops("y = x**-1"), [load, Op::Unary(Unary::PowI(-1))]);
        assert_eq!(main_ops("y = x^(1/2)"), [load, Op::Unary(Unary::PowF(0.5))]);
        assert_eq!(
            main_ops("y = x^a"),
            [load, Op::Load(1), Op::Binary(Binary::PowD)]
        );
    }

    #[test]
    fn constants_fold() {
        assert_eq!(
            main_ops("y = 2*pi + max(1, 3, 2)"),
            [Op::Const(2.0 * std::f64::consts::PI + 3.0)]
        );
        assert_eq!(main_ops("y = -2^2"), [Op::Const(-4.0)]);
    }

    #[test]
    fn sum_gets_its_own_program() {
        let e = Expression::parse("y = sum(v*w) + v").unwrap();
        assert_eq!(e.code.programs.len(), 2);
        assert_eq!(e.code.programs[0].ops[0], Op::Sum(1));
        assert_eq!(e.code.programs[1].refs, [0, 1]);
        assert_eq!(e.code.programs[0].refs, [0]);
    }
}
