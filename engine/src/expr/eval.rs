//! Runs compiled programs over any [`Scalar`], one output element at a time.

use super::ast::Func;
use super::compile::{Binary, Code, Op, Unary};
use crate::scalar::Scalar;

impl Code {
    /// Evaluates every element of `out`.
    pub(super) fn run<S: Scalar>(&self, args: &[&[S]], out: &mut [S]) {
        if out.len() > 1 && self.run_lanes(args, out) {
            return;
        }
        self.run_elements(args, out);
    }

    /// Evaluates every element of `out`, one element at a time.
    pub(super) fn run_elements<S: Scalar>(&self, args: &[&[S]], out: &mut [S]) {
        let mut stack = Vec::with_capacity(self.stack_hint);
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.exec(0, i, args, &mut stack);
        }
    }

    /// Runs program `id` at element `i`; leaves `stack` as it found it.
    fn exec<S: Scalar>(&self, id: usize, i: usize, args: &[&[S]], stack: &mut Vec<S>) -> S {
        let program = &self.programs[id];
        for op in &program.ops {
            let value = match *op {
                Op::Const(c) => S::constant(c),
                Op::Load(k) => {
                    let a = args[k];
                    a[if a.len() == 1 { 0 } else { i }]
                }
                Op::LoadAt(k, j) => args[k][j],
                Op::Unary(u) => apply_unary(u, pop(stack)),
                Op::Binary(b) => {
                    let rhs = pop(stack);
                    apply_binary(b, pop(stack), rhs)
                }
                Op::Min(n) => reduce(stack, n, S::min_by_value),
                Op::Max(n) => reduce(stack, n, S::max_by_value),
                Op::Sum(sub) => {
                    let refs = &self.programs[sub].refs;
                    let len = refs.iter().map(|&k| args[k].len()).max().unwrap_or(1);
                    let mut acc = S::constant(0.0);
                    for j in 0..len {
                        acc += self.exec(sub, j, args, stack);
                    }
                    acc
                }
            };
            stack.push(value);
        }
        pop(stack)
    }
}

fn pop<S>(stack: &mut Vec<S>) -> S {
    stack
        .pop()
        .expect("a compiled program never pops an empty stack")
}

/// Replaces the top `n` (at least 1) stack entries by their combination under `f`.
fn reduce<S: Copy>(stack: &mut Vec<S>, n: usize, f: impl Fn(S, S) -> S) -> S {
    let start = stack.len() - n;
    let first = stack[start];
    let result = stack[start + 1..].iter().fold(first, |acc, &v| f(acc, v));
    stack.truncate(start);
    result
}

/// Applies a one-operand instruction.
pub(super) fn apply_unary<S: Scalar>(op: Unary, x: S) -> S {
    match op {
        Unary::Neg => -x,
        Unary::PowI(n) => x.powi(n),
        Unary::PowF(c) => x.powf(c),
        Unary::Func(f) => apply_func(f, x),
    }
}

fn apply_func<S: Scalar>(f: Func, x: S) -> S {
    match f {
        Func::Exp => x.exp(),
        Func::Log => x.ln(),
        Func::Log10 => x.log10(),
        Func::Sqrt => x.sqrt(),
        Func::Sin => x.sin(),
        Func::Cos => x.cos(),
        Func::Tan => x.tan(),
        Func::Asin => x.asin(),
        Func::Acos => x.acos(),
        Func::Atan => x.atan(),
        Func::Sinh => x.sinh(),
        Func::Cosh => x.cosh(),
        Func::Tanh => x.tanh(),
        Func::Abs => x.abs(),
        // Not one-argument functions: the compiler never emits them as `Unary::Func`.
        Func::Atan2 | Func::Min | Func::Max | Func::Sum => x,
    }
}

/// Applies a two-operand instruction.
pub(super) fn apply_binary<S: Scalar>(op: Binary, a: S, b: S) -> S {
    match op {
        Binary::Add => a + b,
        Binary::Sub => a - b,
        Binary::Mul => a * b,
        Binary::Div => a / b,
        Binary::PowD => pow_variable(a, b),
        Binary::Atan2 => a.atan2(b),
    }
}

/// `a ^ b` with a variable exponent: `exp(b ln a)` for the derivatives, with the value taken
/// from `f64::powf` (so that `2^x` at `x = 3` is exactly 8). A negative base with an
/// integer-valued exponent uses `(-1)^b |a|^b`, which is real there.
fn pow_variable<S: Scalar>(a: S, b: S) -> S {
    let (av, bv) = (a.value(), b.value());
    let r = if av < 0.0 && bv.fract() == 0.0 {
        let odd = (bv / 2.0).fract() != 0.0;
        let r = (-a).powd(b);
        if odd {
            -r
        } else {
            r
        }
    } else {
        a.powd(b)
    };
    let exact = av.powf(bv);
    if r.value().is_finite() && exact.is_finite() {
        r + S::constant(exact - r.value())
    } else {
        r
    }
}

#[cfg(test)]
#[path = "eval_tests.rs"]
mod tests;
