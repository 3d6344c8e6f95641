//! Column arithmetic in place on `Dual2SVec64<N>`, the numbers of the one-pass Hessians.
//!
//! num-dual's operators build every result as a new number (for `N = 4`, 21 values and two
//! `Option` tags), and the `N×N` part of a product passes through temporaries (two outer
//! products and three sums) that the compiler copies around. On a 226-element column a
//! product took 62 ns an element that way, and 24 ns written in place. The column
//! interpreter ([`super::lanes`]) applies one instruction to a whole column at a time, so it
//! offers the sums, differences, products and quotients, and the functions num-dual
//! differentiates by its chain rule, to this module first. The check
//! is on the type, once per column: for any other scalar, nothing here runs.
//!
//! Written by hand because num-dual has no in-place operators between two of its numbers.
//! Every formula is num-dual's own (0.15, `dual2_vec.rs`), term for term and in its order,
//! and a part that is absent (`None`, a zero that was never stored) is left out of a sum as
//! num-dual leaves it out, so the results are num-dual's: a test checks every combination of
//! absent parts against its operators.

use super::ast::Func;
use super::compile::{Binary, Unary};
use crate::scalar::Scalar;
use nalgebra::SMatrix;
use num_dual::{Dual2SVec64, Dual2_64, DualNum};
use std::any::TypeId;

/// The operand that is not overwritten.
pub(super) enum Operand<'a, S> {
    /// The same number at every element.
    One(S),
    /// A number per element.
    Column(&'a [S]),
}

/// `v[i] = v[i] ∘ w[i]` (`w[i] ∘ v[i]` when `swapped`) in place, for `b` a sum, difference,
/// product or quotient, when `S` is `Dual2SVec64<N>` with `N` in `2..=8` (the one pass's widths); `false`, with `v`
/// untouched, otherwise.
pub(super) fn binary<S: Scalar>(b: Binary, v: &mut [S], other: Operand<S>, swapped: bool) -> bool {
    macro_rules! widths {
        ($($n:literal),*) => {
            $(
                if let Some(v) = cast_mut::<S, D<$n>>(v) {
                    let other = match other {
                        Operand::One(c) => Operand::One(*cast::<S, D<$n>>(&c)),
                        Operand::Column(w) => Operand::Column(cast_slice::<S, D<$n>>(w)),
                    };
                    return columns::<$n>(b, v, other, swapped);
                }
            )*
        };
    }
    widths!(2, 3, 4, 5, 6, 7, 8);
    false
}

/// `v[i] = u(v[i])` in place, for `u` one of the functions num-dual differentiates by its
/// chain rule (sine, cosine, exponential, logarithm, square root), when `S` is
/// `Dual2SVec64<N>` with `N` in `2..=8` (the one pass's widths); `false`, with `v` untouched, otherwise.
pub(super) fn unary<S: Scalar>(u: Unary, v: &mut [S]) -> bool {
    let f: fn(Dual2_64) -> Dual2_64 = match u {
        Unary::Func(Func::Sin) => |x| x.sin(),
        Unary::Func(Func::Cos) => |x| x.cos(),
        Unary::Func(Func::Exp) => |x| x.exp(),
        Unary::Func(Func::Log) => |x| x.ln(),
        Unary::Func(Func::Sqrt) => |x| x.sqrt(),
        // powers square by a product for some exponents, and the rest are not chain rules
        _ => return false,
    };
    macro_rules! widths {
        ($($n:literal),*) => {
            $(
                if let Some(v) = cast_mut::<S, D<$n>>(v) {
                    v.iter_mut().for_each(|x| chain(x, f));
                    return true;
                }
            )*
        };
    }
    widths!(2, 3, 4, 5, 6, 7, 8);
    false
}

/// `v` as a slice of `T` when `S` is `T`.
fn cast_mut<S: 'static, T: 'static>(v: &mut [S]) -> Option<&mut [T]> {
    // SAFETY: the same `TypeId`, so `S` is `T`: the cast only names the type the values
    // already have
    (TypeId::of::<S>() == TypeId::of::<T>()).then(|| unsafe { &mut *(v as *mut [S] as *mut [T]) })
}

/// `w` as a slice of `T`; called only where `S` is `T`.
fn cast_slice<S: 'static, T: 'static>(w: &[S]) -> &[T] {
    assert_eq!(TypeId::of::<S>(), TypeId::of::<T>());
    // SAFETY: `S` is `T` (asserted)
    unsafe { &*(w as *const [S] as *const [T]) }
}

/// `x` as a `T`; called only where `S` is `T`.
fn cast<S: 'static, T: 'static>(x: &S) -> &T {
    assert_eq!(TypeId::of::<S>(), TypeId::of::<T>());
    // SAFETY: `S` is `T` (asserted)
    unsafe { &*(x as *const S as *const T) }
}

type D<const N: usize> = Dual2SVec64<N>;
type V1<const N: usize> = Option<SMatrix<f64, 1, N>>;
type V2<const N: usize> = Option<SMatrix<f64, N, N>>;

fn columns<const N: usize>(b: Binary, v: &mut [D<N>], other: Operand<D<N>>, swapped: bool) -> bool {
    let kernel: fn(&mut D<N>, &D<N>, bool) = match b {
        Binary::Add => |x, y, _| add(x, y),
        Binary::Sub => sub,
        Binary::Mul => mul,
        Binary::Div => div,
        Binary::PowD | Binary::Atan2 => return false,
    };
    match other {
        Operand::One(c) => v.iter_mut().for_each(|x| kernel(x, &c, swapped)),
        Operand::Column(w) => v.iter_mut().zip(w).for_each(|(x, y)| kernel(x, y, swapped)),
    }
    true
}

/// `Some(l ∘ r)` of two optional parts, elementwise, as num-dual's `Derivative` sums them: an
/// absent part leaves the other as it is (negated for a difference's right side).
fn combine<const R: usize, const C: usize>(
    l: Option<SMatrix<f64, R, C>>,
    r: Option<&SMatrix<f64, R, C>>,
    subtract: bool,
) -> Option<SMatrix<f64, R, C>> {
    match (l, r) {
        (Some(mut l), Some(r)) => {
            if subtract {
                l.iter_mut().zip(r.iter()).for_each(|(a, b)| *a -= b);
            } else {
                l.iter_mut().zip(r.iter()).for_each(|(a, b)| *a += b);
            }
            Some(l)
        }
        (Some(l), None) => Some(l),
        (None, Some(r)) if subtract => Some(-r),
        (None, Some(r)) => Some(*r),
        (None, None) => None,
    }
}

/// `x + y`, which is also `y + x` to the bit.
fn add<const N: usize>(x: &mut D<N>, y: &D<N>) {
    x.re += y.re;
    x.v1.0 = combine(x.v1.0, y.v1.0.as_ref(), false);
    x.v2.0 = combine(x.v2.0, y.v2.0.as_ref(), false);
}

/// `x − y`, or `y − x` when `swapped`.
fn sub<const N: usize>(x: &mut D<N>, y: &D<N>, swapped: bool) {
    if swapped {
        x.re = y.re - x.re;
        x.v1.0 = combine(y.v1.0, x.v1.0.as_ref(), true);
        x.v2.0 = combine(y.v2.0, x.v2.0.as_ref(), true);
    } else {
        x.re -= y.re;
        x.v1.0 = combine(x.v1.0, y.v1.0.as_ref(), true);
        x.v2.0 = combine(x.v2.0, y.v2.0.as_ref(), true);
    }
}

/// `a·b` into `x`, where `(a, b)` is `(x, y)`, or `(y, x)` when `swapped`: num-dual's
/// `re = a·b`, `v1 = b₁·a + a₁·b`, `v2 = b₂·a + a₁ᵀb₁ + b₁ᵀa₁ + a₂·b`.
fn mul<const N: usize>(x: &mut D<N>, y: &D<N>, swapped: bool) {
    let (ar, br) = if swapped { (y.re, x.re) } else { (x.re, y.re) };
    let (a1, b1): (V1<N>, V1<N>) = if swapped {
        (y.v1.0, x.v1.0)
    } else {
        (x.v1.0, y.v1.0)
    };
    let x2_present = x.v2.0.is_some();
    let y2: V2<N> = y.v2.0;
    let (a2_in_x, b2_present, a2_present) = if swapped {
        (false, x2_present, y2.is_some())
    } else {
        (true, y2.is_some(), x2_present)
    };
    let cross = a1.zip(b1);
    if b2_present || cross.is_some() || a2_present {
        let out = x.v2.0.get_or_insert_with(SMatrix::zeros);
        for j in 0..N {
            for i in 0..N {
                let own = out[(i, j)];
                let other = y2.map_or(0.0, |m| m[(i, j)]);
                let (a2, b2) = if a2_in_x { (own, other) } else { (other, own) };
                let mut sum: Option<f64> = b2_present.then_some(b2 * ar);
                if let Some((a1, b1)) = &cross {
                    let t = a1[i] * b1[j];
                    sum = Some(sum.map_or(t, |s| s + t));
                    let t = b1[i] * a1[j];
                    sum = Some(sum.map_or(t, |s| s + t));
                }
                if a2_present {
                    let t = a2 * br;
                    sum = Some(sum.map_or(t, |s| s + t));
                }
                out[(i, j)] = sum.expect("one term is present");
            }
        }
    } else {
        x.v2.0 = None;
    }
    x.v1.0 = match (b1, a1) {
        (Some(b1), Some(a1)) => Some(SMatrix::from_fn(|_, k| b1[k] * ar + a1[k] * br)),
        (Some(b1), None) => Some(b1 * ar),
        (None, Some(a1)) => Some(a1 * br),
        (None, None) => None,
    };
    x.re = ar * br;
}

/// `x / y` in place when `y` carries no derivative (a constant, an unseeded input): num-dual's
/// `re = x·(1/y)`, `v1 = (x₁·y)·(1/y)²`, `v2 = x₂·(1/y)`; any other quotient by its operator.
fn div<const N: usize>(x: &mut D<N>, y: &D<N>, swapped: bool) {
    if swapped || y.v1.0.is_some() || y.v2.0.is_some() {
        *x = if swapped { *y / *x } else { *x / *y };
        return;
    }
    let inv = y.re.recip();
    let inv2 = inv * inv;
    x.re *= inv;
    if let Some(v1) = x.v1.0.as_mut() {
        v1.iter_mut().for_each(|d| *d = *d * y.re * inv2);
    }
    if let Some(v2) = x.v2.0.as_mut() {
        v2.iter_mut().for_each(|d| *d *= inv);
    }
}

/// `f(x)` by num-dual's chain rule, `re = f₀`, `v1 = v1·f₁`, `v2 = v2·f₁ + v1ᵀv1·f₂`, with
/// `f₀, f₁, f₂` exactly num-dual's: its own `f` on a scalar second-order number seeded once.
fn chain<const N: usize>(x: &mut D<N>, f: fn(Dual2_64) -> Dual2_64) {
    let g = f(Dual2_64::new(x.re, 1.0, 0.0));
    let (f0, f1, f2) = (g.re, g.v1, g.v2);
    match (x.v1.0, x.v2.0.as_mut()) {
        (Some(v1), Some(v2)) => {
            for j in 0..N {
                for i in 0..N {
                    v2[(i, j)] = v2[(i, j)] * f1 + v1[i] * v1[j] * f2;
                }
            }
        }
        (Some(v1), None) => x.v2.0 = Some(SMatrix::from_fn(|i, j| v1[i] * v1[j] * f2)),
        (None, Some(v2)) => v2.iter_mut().for_each(|d| *d *= f1),
        (None, None) => {}
    }
    if let Some(v1) = x.v1.0.as_mut() {
        v1.iter_mut().for_each(|d| *d *= f1);
    }
    x.re = f0;
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Const, U1};
    use num_dual::Derivative;

    const N: usize = 3;

    /// A number with each derivative part present or absent.
    fn number(seed: f64, first: bool, second: bool) -> D<N> {
        let mut d = D::<N>::from_re(1.3 + seed);
        if first {
            d.v1 = Derivative::some(SMatrix::from_fn(|_, k| 0.7 * seed - 0.2 * k as f64));
        }
        if second {
            d.v2 = Derivative::some(SMatrix::from_fn(|i, j| {
                seed * (1.0 + i as f64) - 0.3 * j as f64
            }));
        }
        d
    }

    fn same(p: &D<N>, q: &D<N>) -> bool {
        p.re == q.re && p.v1 == q.v1 && p.v2 == q.v2
    }

    #[test]
    fn every_combination_of_absent_parts_gives_num_duals_result() {
        let parts = [(false, false), (true, false), (false, true), (true, true)];
        let ops = [Binary::Add, Binary::Sub, Binary::Mul, Binary::Div];
        for &(f1, s1) in &parts {
            for &(f2, s2) in &parts {
                let (x, y) = (number(0.4, f1, s1), number(-0.9, f2, s2));
                for &b in &ops {
                    for swapped in [false, true] {
                        let (l, r) = if swapped { (y, x) } else { (x, y) };
                        let expected = match b {
                            Binary::Add => l + r,
                            Binary::Sub => l - r,
                            Binary::Mul => l * r,
                            _ => l / r,
                        };
                        let mut v = vec![x; 2];
                        assert!(binary(b, &mut v, Operand::Column(&[y, y]), swapped));
                        let mut u = vec![x];
                        assert!(binary(b, &mut u, Operand::One(y), swapped));
                        for got in v.iter().chain(&u) {
                            assert!(
                                same(got, &expected),
                                "{b:?} swapped {swapped}, parts {:?} {:?}: {got:?} vs {expected:?}",
                                (f1, s1),
                                (f2, s2)
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_chain_rule_functions_give_num_duals_result() {
        let parts = [(false, false), (true, false), (false, true), (true, true)];
        type Of = fn(D<N>) -> D<N>;
        let funcs: [(Func, Of); 5] = [
            (Func::Sin, |x| x.sin()),
            (Func::Cos, |x| x.cos()),
            (Func::Exp, |x| x.exp()),
            (Func::Log, |x| x.ln()),
            (Func::Sqrt, |x| x.sqrt()),
        ];
        for &(first, second) in &parts {
            let x = number(0.4, first, second);
            for (func, f) in funcs {
                let mut v = vec![x; 2];
                assert!(unary(Unary::Func(func), &mut v));
                let expected = f(x);
                assert!(
                    same(&v[0], &expected),
                    "{func:?}: {:?} vs {expected:?}",
                    v[0]
                );
            }
        }
        let mut v = vec![number(0.4, true, true)];
        assert!(!unary(Unary::PowI(2), &mut v));
    }

    #[test]
    fn other_scalars_and_operations_are_left_to_the_caller() {
        let mut v = vec![2.0_f64; 3];
        assert!(!binary(Binary::Mul, &mut v, Operand::One(3.0), false));
        assert_eq!(v, [2.0; 3]);
        let mut d = vec![number(0.1, true, true)];
        let before = d[0];
        assert!(!binary(Binary::Atan2, &mut d, Operand::One(before), false));
        assert!(same(&d[0], &before));
        // a first-order seed alone, as the pass seeds its inputs, is a number too
        let mut s = vec![D::<N>::new(
            0.5,
            Derivative::derivative_generic(U1, Const::<N>, 1),
            Derivative::none(),
        )];
        let t = s[0];
        assert!(binary(Binary::Mul, &mut s, Operand::Column(&[t]), false));
        assert!(same(&s[0], &(t * t)));
    }
}
