//! Result lengths: elementwise broadcasting of length-1 operands over vectors.

use super::ast::{Func, Kind, Node};
use super::{ExprError, Expression};

/// The length of `e`'s result for the given input lengths (see [`Expression::result_len`]).
pub(super) fn result_len(e: &Expression, lens: &[usize]) -> Result<usize, ExprError> {
    if lens.len() != e.inputs.len() {
        let message = format!(
            "the formula reads {} input(s) ({}) but got {} length(s)",
            e.inputs.len(),
            e.inputs.join(", "),
            lens.len()
        );
        let col = e
            .text
            .find('=')
            .map_or(1, |b| e.text[..b].chars().count() + 2);
        return Err(ExprError::new(message, col, &e.text));
    }
    if let Some(k) = lens.iter().position(|&n| n == 0) {
        let message = format!("input `{}` is empty (length 0)", e.inputs[k]);
        return Err(ExprError::new(message, e.input_cols[k], &e.text));
    }
    let shapes = Shapes {
        names: &e.inputs,
        lens,
    };
    (shapes.len(&e.ast)).map_err(|(message, col)| ExprError::new(message, col, &e.text))
}

/// Combines two operand lengths elementwise: length 1 broadcasts, else they must agree.
pub(super) fn broadcast(a: usize, b: usize) -> Option<usize> {
    match (a, b) {
        (1, n) | (n, 1) => Some(n),
        _ if a == b => Some(a),
        _ => None,
    }
}

struct Shapes<'a> {
    names: &'a [String],
    lens: &'a [usize],
}

impl Shapes<'_> {
    fn len(&self, node: &Node) -> Result<usize, (String, usize)> {
        match &node.kind {
            Kind::Num(_) => Ok(1),
            Kind::Input(k) => Ok(self.lens[*k]),
            Kind::Index { input, index } => {
                let n = self.lens[*input];
                if *index >= n {
                    let message = format!(
                        "index {index} is out of range for `{}` of length {n} \
                         (indices start at 0)",
                        self.names[*input]
                    );
                    return Err((message, node.col));
                }
                Ok(1)
            }
            Kind::Neg(x) => self.len(x),
            Kind::Binary { op, lhs, rhs } => {
                let (a, b) = (self.len(lhs)?, self.len(rhs)?);
                broadcast(a, b).ok_or_else(|| {
                    let message = format!(
                        "`{}` combines {} with {} elementwise",
                        op.symbol(),
                        self.describe(lhs, a),
                        self.describe(rhs, b)
                    );
                    (message, node.col)
                })
            }
            Kind::Call {
                func: Func::Sum,
                args,
            } => {
                let n = self.len(&args[0])?;
                if n == 1 {
                    let message = format!(
                        "`sum` needs a vector, but its argument {} is a single value",
                        self.describe(&args[0], n)
                    );
                    return Err((message, node.col));
                }
                Ok(1)
            }
            Kind::Call { func, args } => {
                let mut n = 1;
                let mut widest: Option<&Node> = None;
                for a in args {
                    let m = self.len(a)?;
                    match broadcast(n, m) {
                        Some(c) => {
                            if m > 1 && widest.is_none() {
                                widest = Some(a);
                            }
                            n = c;
                        }
                        None => {
                            let first = widest.map_or(String::new(), |w| self.describe(w, n));
                            let message = format!(
                                "the arguments of `{}` have different lengths: {first} and {}",
                                func.name(),
                                self.describe(a, m)
                            );
                            return Err((message, a.col));
                        }
                    }
                }
                Ok(n)
            }
        }
    }

    /// How an operand reads in a message, e.g. "`x` (length 3)".
    fn describe(&self, node: &Node, len: usize) -> String {
        match node.kind {
            Kind::Input(k) => format!("`{}` (length {len})", self.names[k]),
            Kind::Index { input, index } => format!("`{}[{index}]`", self.names[input]),
            Kind::Num(v) => format!("`{v}`"),
            _ if len == 1 => "a single value".to_string(),
            _ => format!("a vector of length {len}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::expr::Expression;

    fn len(text: &str, lens: &[usize]) -> Result<usize, (String, usize)> {
        let e = Expression::parse(text).unwrap();
        e.result_len(lens).map_err(|err| (err.message, err.column))
    }

    #[test]
    fn scalar_and_broadcast_lengths() {
        assert_eq!(len("y = 3", &[]), Ok(1));
        assert_eq!(len("y = a*b + 1", &[1, 1]), Ok(1));
        assert_eq!(len("y = a*b + 1", &[1, 4]), Ok(4));
        assert_eq!(len("y = a*b + c", &[4, 4, 1]), Ok(4));
        assert_eq!(len("y = max(a, b, 0)", &[1, 3]), Ok(3));
        assert_eq!(len("y = sum(v) + z[2]", &[5, 3]), Ok(1));
        assert_eq!(len("y = sum(v) * v", &[5]), Ok(5));
    }

    #[test]
    fn mismatched_vectors() {
        let (message, col) = len("y = a + b", &[3, 2]).unwrap_err();
        assert_eq!(
            message,
            "`+` combines `a` (length 3) with `b` (length 2) elementwise"
        );
        assert_eq!(col, 7);
        let (message, col) = len("y = max(a, 1, b)", &[3, 2]).unwrap_err();
        assert_eq!(
            message,
            "the arguments of `max` have different lengths: `a` (length 3) and `b` (length 2)"
        );
        assert_eq!(col, 15);
        let (message, _) = len("y = (a*2) / b", &[3, 2]).unwrap_err();
        assert!(message.contains("a vector of length 3"), "{message}");
    }

    #[test]
    fn index_out_of_range() {
        let (message, col) = len("y = x + z[3]", &[1, 3]).unwrap_err();
        assert_eq!(
            message,
            "index 3 is out of range for `z` of length 3 (indices start at 0)"
        );
        assert_eq!(col, 9);
        assert_eq!(len("y = z[0]", &[1]), Ok(1));
    }

    #[test]
    fn sum_of_a_scalar() {
        let (message, col) = len("y = 2 * sum(x)", &[1]).unwrap_err();
        assert_eq!(
            message,
            "`sum` needs a vector, but its argument `x` (length 1) is a single value"
        );
        assert_eq!(col, 9);
    }

    #[test]
    fn wrong_number_of_lengths_and_empty_inputs() {
        let (message, col) = len("y = a + b", &[3]).unwrap_err();
        assert_eq!(
            message,
            "the formula reads 2 input(s) (a, b) but got 1 length(s)"
        );
        assert_eq!(col, 4);
        let (message, col) = len("y = a + b", &[3, 0]).unwrap_err();
        assert_eq!(message, "input `b` is empty (length 0)");
        assert_eq!(col, 9);
    }
}
