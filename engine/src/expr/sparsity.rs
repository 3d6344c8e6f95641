//! Structural sparsity: which input elements each output element can depend on.

use super::ast::{Func, Kind, Node};

/// How every output element depends on an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Term {
    /// Output `i` reads element `i` of input `k` (elementwise use of a vector).
    Diagonal(usize),
    /// Every output reads element `j` of input `k` (a scalar or an indexed element).
    Element(usize, usize),
    /// Every output reads every element of input `k` (inside `sum`).
    Whole(usize),
}

/// The sorted, deduplicated `(output element, input, input element)` triples of `ast`, whose
/// lengths have already been checked (`n` is the result length).
pub(super) fn dependencies(ast: &Node, lens: &[usize], n: usize) -> Vec<(usize, usize, usize)> {
    let mut terms = Vec::new();
    collect(ast, lens, false, &mut terms);
    terms.sort_unstable();
    terms.dedup();
    let mut triples = Vec::new();
    for i in 0..n {
        for &term in &terms {
            match term {
                Term::Diagonal(k) => triples.push((i, k, i)),
                Term::Element(k, j) => triples.push((i, k, j)),
                Term::Whole(k) => triples.extend((0..lens[k]).map(|j| (i, k, j))),
            }
        }
    }
    triples.sort_unstable();
    triples.dedup();
    triples
}

fn collect(node: &Node, lens: &[usize], in_sum: bool, terms: &mut Vec<Term>) {
    match &node.kind {
        Kind::Num(_) => {}
        Kind::Input(k) => terms.push(match (lens[*k], in_sum) {
            (1, _) => Term::Element(*k, 0),
            (_, true) => Term::Whole(*k),
            (_, false) => Term::Diagonal(*k),
        }),
        Kind::Index { input, index } => terms.push(Term::Element(*input, *index)),
        Kind::Neg(x) => collect(x, lens, in_sum, terms),
        Kind::Binary { lhs, rhs, .. } => {
            collect(lhs, lens, in_sum, terms);
            collect(rhs, lens, in_sum, terms);
        }
        Kind::Call { func, args } => {
            let in_sum = in_sum || *func == Func::Sum;
            for a in args {
                collect(a, lens, in_sum, terms);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::expr::Expression;

    fn deps(text: &str, lens: &[usize]) -> Vec<(usize, usize, usize)> {
        Expression::parse(text).unwrap().dependencies(lens).unwrap()
    }

    #[test]
    fn elementwise_is_diagonal() {
        assert_eq!(
            deps("y = a * b", &[3, 3]),
            [
                (0, 0, 0),
                (0, 1, 0),
                (1, 0, 1),
                (1, 1, 1),
                (2, 0, 2),
                (2, 1, 2)
            ]
        );
    }

    #[test]
    fn broadcast_scalar_hits_every_element() {
        assert_eq!(
            deps("y = s * v + 1", &[1, 3]),
            [
                (0, 0, 0),
                (0, 1, 0),
                (1, 0, 0),
                (1, 1, 1),
                (2, 0, 0),
                (2, 1, 2)
            ]
        );
    }

    #[test]
    fn index_hits_one_element() {
        assert_eq!(deps("y = x**2 + z[1]", &[1, 2]), [(0, 0, 0), (0, 1, 1)]);
        assert_eq!(
            deps("y = v - z[0]", &[2, 3]),
            [(0, 0, 0), (0, 1, 0), (1, 0, 1), (1, 1, 0)]
        );
    }

    #[test]
    fn sum_hits_the_whole_vector() {
        assert_eq!(
            deps("y = sum(v * w)", &[3, 1]),
            [(0, 0, 0), (0, 0, 1), (0, 0, 2), (0, 1, 0)]
        );
        assert_eq!(
            deps("y = v / sum(v)", &[2]),
            [(0, 0, 0), (0, 0, 1), (1, 0, 0), (1, 0, 1)]
        );
    }

    #[test]
    fn constants_and_repeats() {
        assert!(deps("y = 2*pi", &[]).is_empty());
        assert_eq!(deps("y = x + x*x + max(x, 1)", &[1]), [(0, 0, 0)]);
    }

    #[test]
    fn checks_lengths_first() {
        let e = Expression::parse("y = a + b").unwrap();
        assert!(e.dependencies(&[2, 3]).is_err());
    }
}
