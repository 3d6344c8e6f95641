//! Parse results and error messages, through [`Expression::parse`].

use crate::expr::{ExprError, Expression};

fn err(text: &str) -> ExprError {
    match Expression::parse(text) {
        Ok(e) => panic!("`{text}` parsed, as {e:?}"),
        Err(err) => {
            assert_eq!(err.text, text);
            err
        }
    }
}

/// Asserts the message and column of the error for `text`.
fn check(text: &str, message: &str, column: usize) {
    let e = err(text);
    assert_eq!(
        (e.message.as_str(), e.column),
        (message, column),
        "for `{text}`"
    );
}

#[test]
fn unknown_function_suggests_the_closest() {
    check(
        "y = sqr(x)",
        "unknown function `sqr` (did you mean `sqrt`?)",
        5,
    );
    check(
        "y = 1 + Exp(x)",
        "unknown function `Exp` (did you mean `exp`?)",
        9,
    );
    check(
        "y = atna2(b, a)",
        "unknown function `atna2` (did you mean `atan2`?)",
        5,
    );
    let e = err("y = foo(x)");
    assert!(e
        .message
        .starts_with("unknown function `foo` (the functions are exp, log,"));
    assert!(e.message.ends_with("for a product write `foo*(...)`)"));
    check(
        "y = pi(x)",
        "`pi` is a constant, not a function (for a product write `pi*(...)`)",
        5,
    );
    check(
        "y = 2*sqrt + 1",
        "`sqrt` is a function; call it as `sqrt(x)`",
        7,
    );
}

#[test]
fn missing_equals() {
    check(
        "y x + 1",
        "missing `=`: an expression is an assignment `output = formula`",
        3,
    );
    check(
        "3 + x",
        "missing `=`: an expression is an assignment `output = formula`",
        1,
    );
    check(
        "",
        "missing `=`: an expression is an assignment `output = formula`",
        1,
    );
}

#[test]
fn two_equals() {
    let second = "a second `=`: an expression holds exactly one assignment `output = formula`";
    check("y = x = 2", second, 7);
    check("y == x", second, 4);
}

#[test]
fn left_side() {
    check("= x", "missing the output name before `=`", 1);
    check(
        "2 = x",
        "the left side of `=` must be an output name, found `2`",
        1,
    );
    check(
        "y[0] = x",
        "the left side of `=` must be a single output name, found `[` after `y`",
        2,
    );
    check(
        "pi = 2*r",
        "`pi` is a reserved constant and cannot be an output name",
        1,
    );
    check(
        "e = m*c^2",
        "`e` is a reserved constant and cannot be an output name",
        1,
    );
    check(
        "sum = a + b",
        "`sum` is a reserved function name and cannot be an output name",
        1,
    );
    check(
        "x = 2*x",
        "the output `x` also appears in its own formula",
        7,
    );
}

#[test]
fn unbalanced_parentheses() {
    check("y = 2*(x + sin(x)", "unclosed `(`: no matching `)`", 7);
    check("y = (x + 1))", "unmatched `)`: no `(` before it", 12);
    check("y = z[1", "unclosed `[`: no matching `]`", 6);
    check("y = (z[1)]", "`)` does not close the `[` at column 7", 9);
    check(
        "y = (x y)",
        "expected `)` to close the `(` at column 5, found `y` (missing operator?)",
        8,
    );
}

#[test]
fn trailing_operator_and_missing_operands() {
    check(
        "y = x +",
        "expected a value after `+`, found the end of the formula",
        7,
    );
    check(
        "y = x ^",
        "expected a value after `^`, found the end of the formula",
        7,
    );
    check("y = x * * 2", "expected a value after `*`, found `*`", 9);
    check("y = *x", "expected a value after `=`, found `*`", 5);
    check("y = ()", "expected a value after `(`, found `)`", 6);
    check("y = max(x,)", "expected a value after `,`, found `)`", 11);
}

#[test]
fn empty_right_side() {
    check("y =", "the formula after `=` is empty", 3);
    check("y =   ", "the formula after `=` is empty", 3);
}

#[test]
fn index_must_be_an_integer_literal() {
    let message = "an index must be a non-negative integer literal, as in `z[1]`, found";
    check("y = z[1.5]", &format!("{message} `1.5`"), 7);
    check("y = z[-1]", &format!("{message} `-`"), 7);
    check("y = z[i]", &format!("{message} `i`"), 7);
    check("y = z[1e0]", &format!("{message} `1e0`"), 7);
    check("y = z[1 + 1]", "expected `]` after the index, found `+`", 9);
    check(
        "y = (z)[1]",
        "only an input can be indexed, as in `z[1]`",
        8,
    );
    check(
        "y = z[1][0]",
        "only an input can be indexed, as in `z[1]`",
        9,
    );
}

#[test]
fn wrong_argument_count() {
    check(
        "y = atan2(x)",
        "`atan2` takes 2 arguments, as in `atan2(y, x)`, but got 1",
        5,
    );
    check(
        "y = sin(x, 2)",
        "`sin` takes 1 argument, as in `sin(x)`, but got 2",
        5,
    );
    check(
        "y = min(x)",
        "`min` takes 2 or more arguments, as in `min(a, b, ...)`, but got 1",
        5,
    );
    check(
        "y = sum()",
        "`sum` takes 1 argument, as in `sum(v)`, but got 0",
        5,
    );
    check(
        "y = atan2(a b)",
        "expected `,` or `)` in the arguments of `atan2`, found `b`",
        13,
    );
}

#[test]
fn stray_characters() {
    check("y = x $ y", "unexpected character `$`", 7);
    check(
        "y = x % 2",
        "unexpected character `%` (there is no modulo operator)",
        7,
    );
}

#[test]
fn juxtaposition() {
    check(
        "y = 2x",
        "unexpected `x` after a complete expression (missing operator? for a product write `2*x`)",
        6,
    );
    check(
        "y = 2 (1 + x)",
        "unexpected `(` after a complete expression (missing operator?)",
        7,
    );
    let e = err("y = x (1 + x)");
    assert!(e.message.contains("for a product write `x*(...)`"), "{e}");
    check("y = a, b", "unexpected `,` after a complete expression", 6);
}

#[test]
fn inputs_in_order_of_first_appearance() {
    let e = Expression::parse("obj = x**2 + z[1] + y1 + exp(-y2) + z[0] * x + pi * e").unwrap();
    assert_eq!(e.output(), "obj");
    assert_eq!(e.inputs(), ["x", "z", "y1", "y2"]);
    let e = Expression::parse("  f_2 =\t3 ").unwrap();
    assert_eq!(e.output(), "f_2");
    assert!(e.inputs().is_empty());
    // Names that merely start like reserved ones are ordinary inputs.
    let e = Expression::parse("y = e2 + pi_ratio + expo").unwrap();
    assert_eq!(e.inputs(), ["e2", "pi_ratio", "expo"]);
}

#[test]
fn display_includes_location() {
    let e = err("y = x +");
    assert_eq!(
        e.to_string(),
        "expected a value after `+`, found the end of the formula at column 7 in `y = x +`"
    );
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let deep = format!("y = {}x{}", "(".repeat(5000), ")".repeat(5000));
    assert!(err(&deep).message.contains("nested too deeply"));
    assert!(err(&format!("y = {}x", "-".repeat(5000)))
        .message
        .contains("nested too deeply"));
    let long = format!("y = x{}", " + x".repeat(5000));
    assert!(err(&long).message.contains("too long"));
    let ok = format!("y = {}x{}", "(".repeat(50), ")".repeat(50));
    assert_eq!(Expression::parse(&ok).unwrap().inputs(), ["x"]);
    let ok = format!("y = x{}", " + x*x".repeat(900));
    assert_eq!(Expression::parse(&ok).unwrap().inputs(), ["x"]);
}
