//! Runs a compiled program over every output element at once: each instruction is applied to
//! a whole column of elements before the next, so the interpreter's dispatch is paid once per
//! instruction instead of once per instruction and element. On the SRHALE reference horizon
//! (`expr` components over 226 nodes, hyper-dual second-order passes) the element-at-a-time
//! loop was about a third of the solve.
//!
//! A stack entry is one value for every element (a constant, a scalar input), an input column
//! read in place, or a column of its own. Element `i` sees exactly the operations, in the same
//! order, as [`Code::run`]'s loop, so the results are identical. Programs with a `sum` (whose
//! sub-program runs at its own index) take the element-at-a-time loop.

use super::ast::Func;
use super::compile::{Binary, Code, Op, Unary};
use super::dual2_columns::{self, Operand};
use super::eval::{apply_binary, apply_unary};
use crate::scalar::Scalar;

/// A stack entry over all the elements.
enum Lane<S> {
    /// The same value at every element.
    One(S),
    /// Input `k`, read in place.
    Arg(usize),
    /// A column of its own.
    Many(Vec<S>),
}

impl<S: Scalar> Lane<S> {
    fn at(&self, args: &[&[S]], i: usize) -> S {
        match self {
            Lane::One(v) => *v,
            Lane::Arg(k) => args[*k][i],
            Lane::Many(v) => v[i],
        }
    }
}

impl Code {
    /// Evaluates every element of `out` instruction by instruction; `false` (and `out`
    /// untouched) when the program has a `sum`.
    pub(super) fn run_lanes<S: Scalar>(&self, args: &[&[S]], out: &mut [S]) -> bool {
        let n = out.len();
        let program = &self.programs[0];
        if program.ops.iter().any(|op| matches!(op, Op::Sum(_))) {
            return false;
        }
        let mut stack: Vec<Lane<S>> = Vec::with_capacity(self.stack_hint.min(64));
        let mut spare: Vec<Vec<S>> = Vec::new();
        let column = |spare: &mut Vec<Vec<S>>| {
            let mut v = spare.pop().unwrap_or_default();
            v.clear();
            v
        };
        for op in &program.ops {
            let lane = match *op {
                Op::Const(c) => Lane::One(S::constant(c)),
                Op::Load(k) if args[k].len() == 1 => Lane::One(args[k][0]),
                Op::Load(k) => Lane::Arg(k),
                Op::LoadAt(k, j) => Lane::One(args[k][j]),
                Op::Unary(u) => match pop(&mut stack) {
                    Lane::One(x) => Lane::One(apply_unary(u, x)),
                    Lane::Arg(k) => {
                        let mut v = column(&mut spare);
                        v.extend_from_slice(&args[k][..n]);
                        with_unary(u, &mut v);
                        Lane::Many(v)
                    }
                    Lane::Many(mut v) => {
                        with_unary(u, &mut v);
                        Lane::Many(v)
                    }
                },
                Op::Binary(b) => {
                    let rhs = pop(&mut stack);
                    let lhs = pop(&mut stack);
                    match (lhs, rhs) {
                        (Lane::One(a), Lane::One(c)) => Lane::One(apply_binary(b, a, c)),
                        (Lane::Many(mut v), r) => {
                            with_binary(b, &mut v, &r, args, false);
                            if let Lane::Many(w) = r {
                                spare.push(w);
                            }
                            Lane::Many(v)
                        }
                        (l, Lane::Many(mut v)) => {
                            with_binary(b, &mut v, &l, args, true);
                            Lane::Many(v)
                        }
                        (l, r) => {
                            // the left operand's column, then the instruction in place
                            let mut v = column(&mut spare);
                            match l {
                                Lane::One(a) => v.resize(n, a),
                                Lane::Arg(k) => v.extend_from_slice(&args[k][..n]),
                                Lane::Many(w) => v.extend_from_slice(&w),
                            }
                            with_binary(b, &mut v, &r, args, false);
                            Lane::Many(v)
                        }
                    }
                }
                Op::Min(m) | Op::Max(m) => {
                    let is_min = matches!(op, Op::Min(_));
                    let start = stack.len() - m;
                    let entries: Vec<Lane<S>> = stack.drain(start..).collect();
                    let pick = |a: S, b: S| {
                        if is_min {
                            S::min_by_value(a, b)
                        } else {
                            S::max_by_value(a, b)
                        }
                    };
                    if entries.iter().all(|e| matches!(e, Lane::One(_))) {
                        let first = entries[0].at(args, 0);
                        Lane::One(
                            entries[1..]
                                .iter()
                                .fold(first, |acc, e| pick(acc, e.at(args, 0))),
                        )
                    } else {
                        let mut v = column(&mut spare);
                        v.extend((0..n).map(|i| {
                            let first = entries[0].at(args, i);
                            entries[1..]
                                .iter()
                                .fold(first, |acc, e| pick(acc, e.at(args, i)))
                        }));
                        Lane::Many(v)
                    }
                }
                Op::Sum(_) => unreachable!("programs with a sum take the element loop"),
            };
            stack.push(lane);
        }
        let result = pop(&mut stack);
        for (i, o) in out.iter_mut().enumerate() {
            *o = result.at(args, i);
        }
        true
    }
}

/// `v[i] = u(v[i])` for the instruction `u`, decided once, outside the loop.
fn with_unary<S: Scalar>(u: Unary, v: &mut [S]) {
    if dual2_columns::unary(u, v) {
        return;
    }
    #[inline(always)]
    fn each<S: Copy>(v: &mut [S], f: impl Fn(S) -> S) {
        v.iter_mut().for_each(|x| *x = f(*x));
    }
    match u {
        Unary::Neg => each(v, |x| -x),
        Unary::PowI(n) => each(v, |x| x.powi(n)),
        Unary::PowF(c) => each(v, |x| x.powf(c)),
        Unary::Func(Func::Exp) => each(v, |x| x.exp()),
        Unary::Func(Func::Log) => each(v, |x| x.ln()),
        Unary::Func(Func::Sqrt) => each(v, |x| x.sqrt()),
        Unary::Func(Func::Sin) => each(v, |x| x.sin()),
        Unary::Func(Func::Cos) => each(v, |x| x.cos()),
        // the rarer functions keep the one dispatch per element
        Unary::Func(_) => each(v, |x| apply_unary(u, x)),
    }
}

/// `v[i] = v[i] ∘ other[i]` (or `other[i] ∘ v[i]` when `swapped`) for the instruction `b`,
/// with the instruction and the operand's kind decided once, outside the loop.
fn with_binary<S: Scalar>(b: Binary, v: &mut [S], other: &Lane<S>, args: &[&[S]], swapped: bool) {
    let operand = match other {
        Lane::One(c) => Operand::One(*c),
        Lane::Arg(k) => Operand::Column(args[*k]),
        Lane::Many(w) => Operand::Column(w),
    };
    if dual2_columns::binary(b, v, operand, swapped) {
        return;
    }
    match b {
        Binary::Add => zip(v, other, args, swapped, |x, y| x + y),
        Binary::Sub => zip(v, other, args, swapped, |x, y| x - y),
        Binary::Mul => zip(v, other, args, swapped, |x, y| x * y),
        Binary::Div => zip(v, other, args, swapped, |x, y| x / y),
        _ => zip(v, other, args, swapped, |x, y| apply_binary(b, x, y)),
    }
}

#[inline(always)]
fn zip<S: Scalar>(
    v: &mut [S],
    other: &Lane<S>,
    args: &[&[S]],
    swapped: bool,
    f: impl Fn(S, S) -> S,
) {
    let apply = |x: &mut S, y: S| *x = if swapped { f(y, *x) } else { f(*x, y) };
    match other {
        Lane::One(c) => v.iter_mut().for_each(|x| apply(x, *c)),
        Lane::Arg(k) => v.iter_mut().zip(args[*k]).for_each(|(x, &y)| apply(x, y)),
        Lane::Many(w) => v.iter_mut().zip(w).for_each(|(x, &y)| apply(x, y)),
    }
}

fn pop<S>(stack: &mut Vec<S>) -> S {
    stack
        .pop()
        .expect("a compiled program never pops an empty stack")
}

#[cfg(test)]
mod tests {
    use crate::expr::Expression;
    use num_dual::HyperDual64;

    /// Column by column or element by element, every element gets the same bits, on hyper-dual
    /// numbers (value, two first and one second derivative part) and over a mix of vector,
    /// scalar and indexed inputs, unary and binary operations, powers and min/max.
    #[test]
    fn lanes_give_the_element_loop_s_bits() {
        let n = 7;
        let v = |k: f64| -> Vec<HyperDual64> {
            (0..n)
                .map(|i| HyperDual64::new(1.3 + 0.4 * i as f64 + k, 1.0, 0.5 * k, 0.0))
                .collect()
        };
        let (a, b) = (v(0.1), v(0.7));
        let c = [HyperDual64::new(2.5, 0.0, 1.0, 0.0)];
        let z = [HyperDual64::from(3.0), HyperDual64::from(-1.5)];
        for text in [
            "y = a*b + c",
            "y = sin(a)/b - exp(-c*a)",
            "y = a^2.5 + b^a - z[1]*a",
            "y = max(a, b, c) - min(a*2, c)",
            "y = -(a - b)^3 + sqrt(c)*atan2(a, b)",
            "y = c*z[0] + 1",
        ] {
            let e = Expression::parse(text).unwrap();
            let args: Vec<&[HyperDual64]> = vec![&a, &b, &c, &z];
            let names = e.inputs().to_vec();
            let args: Vec<&[HyperDual64]> = names
                .iter()
                .map(|name| args[["a", "b", "c", "z"].iter().position(|x| x == name).unwrap()])
                .collect();
            let lens: Vec<usize> = args.iter().map(|x| x.len()).collect();
            let len = e.result_len(&lens).unwrap();
            let (mut lanes, mut elements) = (
                vec![HyperDual64::from(0.0); len],
                vec![HyperDual64::from(0.0); len],
            );
            assert!(len == 1 || e.code.run_lanes(&args, &mut lanes), "{text}");
            if len == 1 {
                e.code.run_elements(&args, &mut lanes);
            }
            e.code.run_elements(&args, &mut elements);
            for (x, y) in lanes.iter().zip(&elements) {
                for (p, q) in [
                    (x.re, y.re),
                    (x.eps1, y.eps1),
                    (x.eps2, y.eps2),
                    (x.eps1eps2, y.eps1eps2),
                ] {
                    assert_eq!(p.to_bits(), q.to_bits(), "{text}: {x:?} vs {y:?}");
                }
            }
        }
    }

    /// On the one-pass Hessians' numbers, whose sums, products and chain-rule functions the
    /// columns take in place (`dual2_columns`), every element gets the element loop's values.
    #[test]
    fn lanes_in_place_give_the_element_loop_s_values() {
        use nalgebra::{Const, U1};
        use num_dual::{Derivative, Dual2SVec64};
        type D = Dual2SVec64<2>;
        let n = 5;
        let seeded = |k: usize, shift: f64| -> Vec<D> {
            (0..n)
                .map(|i| {
                    let mut d = D::from_re(0.8 + 0.3 * i as f64 + shift);
                    d.v1 = Derivative::derivative_generic(U1, Const::<2>, k);
                    d
                })
                .collect()
        };
        let (a, b) = (seeded(0, 0.0), seeded(1, 0.45));
        let c = [D::from_re(2.5)];
        for text in [
            "y = a*b + c",
            "y = sin(a)/c - exp(-c*a)*b",
            "y = (a - b)*(a + b)*cos(b) - sqrt(a)*log(b)",
            "y = 3 - a*a*b/2 + c*(b - a)",
        ] {
            let e = Expression::parse(text).unwrap();
            let all: [(&str, &[D]); 3] = [("a", &a), ("b", &b), ("c", &c)];
            let args: Vec<&[D]> = e
                .inputs()
                .iter()
                .map(|name| all.iter().find(|(k, _)| k == name).unwrap().1)
                .collect();
            let (mut lanes, mut elements) = (vec![D::from_re(0.0); n], vec![D::from_re(0.0); n]);
            assert!(e.code.run_lanes(&args, &mut lanes), "{text}");
            e.code.run_elements(&args, &mut elements);
            for (x, y) in lanes.iter().zip(&elements) {
                assert!(
                    x.re == y.re && x.v1 == y.v1 && x.v2 == y.v2,
                    "{text}: {x:?} vs {y:?}"
                );
                assert!(x.v2.0.is_some(), "{text}: no second derivatives");
            }
        }
    }

    /// A program with a sum keeps the element loop.
    #[test]
    fn a_sum_takes_the_element_loop() {
        let e = Expression::parse("y = a*sum(a)").unwrap();
        let a = [1.0, 2.0, 3.0];
        let mut out = [0.0; 3];
        assert!(!e.code.run_lanes(&[&a], &mut out));
        e.evaluate(&[&a], &mut out);
        assert_eq!(out, [6.0, 12.0, 18.0]);
    }
}
