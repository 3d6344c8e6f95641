//! Algebraic expressions: the engine of the `expr` component (like OpenMDAO's ExecComp).
//!
//! An [`Expression`] is an assignment `output = formula` over named inputs. It is parsed once
//! (with precise, column-accurate [`ExprError`]s), compiled to a small postfix program, and then
//! evaluated generically over any [`Scalar`]: `f64` for values, num-dual types for derivatives.
//! Evaluation is elementwise over vector inputs, and inputs of length 1 broadcast.
//!
//! Syntax: numbers (`3`, `0.2`, `1e-3`), input names, `+ - * /`, power `^` or `**`
//! (right-associative and binding tighter than unary minus, so `-x^2` is `-(x^2)`), parentheses,
//! 0-based indexing of an input with an integer literal (`z[1]`), the functions `exp log log10
//! sqrt sin cos tan asin acos atan atan2 sinh cosh tanh abs min max sum`, and the constants `pi`
//! and `e`. Function and constant names are reserved.
//!
//! ```text
//! obj = x**2 + z[1] + y1 + exp(-y2)
//! ```

mod assign;
mod ast;
mod compile;
mod dual2_columns;
mod eval;
mod lanes;
mod lexer;
mod parser;
mod shape;
mod sparsity;
mod suggest;

use crate::scalar::Scalar;

/// A parse or shape error, located at a column of the assignment text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message} at column {column} in `{text}`")]
pub struct ExprError {
    /// What is wrong (with a "did you mean" hint where a name is unknown).
    pub message: String,
    /// 1-based column (in characters) of the offending token in the full assignment text.
    pub column: usize,
    /// The full assignment text.
    pub text: String,
}

impl ExprError {
    fn new(message: impl Into<String>, column: usize, text: &str) -> Self {
        ExprError {
            message: message.into(),
            column,
            text: text.to_string(),
        }
    }
}

/// A parsed and compiled assignment `output = formula`.
#[derive(Debug, Clone)]
pub struct Expression {
    text: String,
    output: String,
    inputs: Vec<String>,
    /// Column of each input's first appearance (for error messages).
    input_cols: Vec<usize>,
    ast: ast::Node,
    code: compile::Code,
}

impl Expression {
    /// Parses `name = formula` (exactly one `=`; the left side one identifier).
    pub fn parse(text: &str) -> Result<Expression, ExprError> {
        let parsed = assign::parse(text)?;
        let code = compile::compile(&parsed.ast);
        Ok(Expression {
            text: text.to_string(),
            output: parsed.output,
            inputs: parsed.inputs,
            input_cols: parsed.input_cols,
            ast: parsed.ast,
            code,
        })
    }

    /// The assignment text this expression was parsed from.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The name on the left side of `=`.
    pub fn output(&self) -> &str {
        &self.output
    }

    /// Names of the inputs the formula reads, in order of first appearance (no duplicates, no
    /// function/constant names).
    pub fn inputs(&self) -> &[String] {
        &self.inputs
    }

    /// Length of the result given each input's flat length (same order as [`inputs`]): 1 if all
    /// operands are scalars (length 1), else the common vector length.
    ///
    /// Fails (with the column of the offending term) if two vectors of different lengths meet
    /// elementwise, an index is out of range, `sum()` gets a non-vector, an input is empty, or
    /// `input_lens` does not have one entry per input.
    ///
    /// [`inputs`]: Expression::inputs
    pub fn result_len(&self, input_lens: &[usize]) -> Result<usize, ExprError> {
        shape::result_len(self, input_lens)
    }

    /// Evaluates into `out` (its length = [`result_len`]); `args[k]` is input `k`'s flat values,
    /// and inputs of length 1 broadcast.
    ///
    /// Never panics because of the input *values*: division by zero, logarithms of negative
    /// numbers and the like give infinities or NaN, as `f64` arithmetic does.
    ///
    /// # Panics
    /// If `args` does not have one slice per input, or the slice lengths are not ones that
    /// [`result_len`] accepts for `out.len()`.
    ///
    /// [`result_len`]: Expression::result_len
    pub fn evaluate<S: Scalar>(&self, args: &[&[S]], out: &mut [S]) {
        assert_eq!(
            args.len(),
            self.inputs.len(),
            "`{}` reads {} inputs but got {} argument slices",
            self.text,
            self.inputs.len(),
            args.len()
        );
        self.code.run(args, out);
    }

    /// Structural sparsity: for each (output element `i`, input `k`, element `j`) that the
    /// formula can depend on, one triple, sorted and deduplicated.
    ///
    /// Elementwise vector operations give a diagonal, a broadcast scalar hits every output
    /// element, `z[1]` hits element 1 of `z` only, and `sum(v)` hits every element of `v`.
    /// Fails exactly when [`result_len`](Expression::result_len) does.
    pub fn dependencies(
        &self,
        input_lens: &[usize],
    ) -> Result<Vec<(usize, usize, usize)>, ExprError> {
        let n = self.result_len(input_lens)?;
        Ok(sparsity::dependencies(&self.ast, input_lens, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn api_accessors() {
        let e = Expression::parse("obj = x**2 + z[1] + y1 + exp(-y2) + x").unwrap();
        assert_eq!(e.output(), "obj");
        assert_eq!(e.inputs(), ["x", "z", "y1", "y2"]);
        assert_eq!(e.text(), "obj = x**2 + z[1] + y1 + exp(-y2) + x");
    }

    #[test]
    fn display_format() {
        let err = Expression::parse("y = sqr(x)").unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown function `sqr` (did you mean `sqrt`?) at column 5 in `y = sqr(x)`"
        );
    }

    #[test]
    fn expression_is_clone_and_debug() {
        let e = Expression::parse("y = 2*x").unwrap();
        let c = e.clone();
        let mut out = [0.0];
        c.evaluate(&[&[3.0]], &mut out);
        assert_eq!(out[0], 6.0);
        assert!(format!("{e:?}").contains("Expression"));
    }
}
