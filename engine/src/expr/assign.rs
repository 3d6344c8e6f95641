//! The assignment level: `name = formula`, its left side, and bracket balance.

use super::ast::{self, Func, Node};
use super::lexer::{tokenize, Tok, Token};
use super::parser::parse_formula;
use super::ExprError;

/// The result of parsing an assignment.
#[derive(Debug)]
pub(super) struct Parsed {
    pub output: String,
    pub inputs: Vec<String>,
    pub input_cols: Vec<usize>,
    pub ast: Node,
}

/// Parses `name = formula`.
pub(super) fn parse(text: &str) -> Result<Parsed, ExprError> {
    let tokens = tokenize(text)?;
    let output = left_side(&tokens, text)?;
    // tokens[0] is the name, tokens[1] the `=`.
    let eq_col = tokens[1].col;
    check_balance(&tokens[2..], text)?;
    if tokens[2].tok == Tok::End {
        return Err(ExprError::new(
            "the formula after `=` is empty",
            eq_col,
            text,
        ));
    }
    let formula = parse_formula(text, tokens, 2)?;
    if let Some(k) = formula.inputs.iter().position(|n| *n == output) {
        let message = format!("the output `{output}` also appears in its own formula");
        return Err(ExprError::new(message, formula.input_cols[k], text));
    }
    Ok(Parsed {
        output,
        inputs: formula.inputs,
        input_cols: formula.input_cols,
        ast: formula.ast,
    })
}

/// Checks that there is exactly one `=`, preceded by exactly one non-reserved name, and returns
/// that name.
fn left_side(tokens: &[Token], text: &str) -> Result<String, ExprError> {
    let err = |message: String, col: usize| Err(ExprError::new(message, col, text));
    let eqs: Vec<usize> = (tokens.iter())
        .filter(|t| t.tok == Tok::Eq)
        .map(|t| t.col)
        .collect();
    match eqs.len() {
        0 => {
            let col = match tokens[0].tok {
                Tok::Ident(_) => tokens[1].col,
                _ => 1,
            };
            let message = "missing `=`: an expression is an assignment `output = formula`";
            return err(message.to_string(), col);
        }
        1 => {}
        _ => {
            let message = "a second `=`: an expression holds exactly one assignment \
                           `output = formula`";
            return err(message.to_string(), eqs[1]);
        }
    }
    let t = &tokens[0];
    let name = match &t.tok {
        Tok::Ident(name) => name.clone(),
        Tok::Eq => return err("missing the output name before `=`".to_string(), t.col),
        _ => {
            let message = format!(
                "the left side of `=` must be an output name, found {}",
                t.describe()
            );
            return err(message, t.col);
        }
    };
    if ast::constant(&name).is_some() {
        let message = format!("`{name}` is a reserved constant and cannot be an output name");
        return err(message, t.col);
    }
    if Func::lookup(&name).is_some() {
        let message = format!("`{name}` is a reserved function name and cannot be an output name");
        return err(message, t.col);
    }
    let after = &tokens[1];
    if after.tok != Tok::Eq {
        let message = format!(
            "the left side of `=` must be a single output name, found {} after `{name}`",
            after.describe()
        );
        return err(message, after.col);
    }
    Ok(name)
}

/// Reports the first `)` or `]` without an opening partner, or else the innermost unclosed one.
fn check_balance(tokens: &[Token], text: &str) -> Result<(), ExprError> {
    let mut open: Vec<&Token> = Vec::new();
    for t in tokens {
        match t.tok {
            Tok::LParen | Tok::LBracket => open.push(t),
            Tok::RParen | Tok::RBracket => {
                let want = if t.tok == Tok::RParen { "(" } else { "[" };
                match open.pop() {
                    None => {
                        let message = format!("unmatched `{}`: no `{want}` before it", t.lexeme);
                        return Err(ExprError::new(message, t.col, text));
                    }
                    Some(o) if o.lexeme != want => {
                        let message = format!(
                            "`{}` does not close the `{}` at column {}",
                            t.lexeme, o.lexeme, o.col
                        );
                        return Err(ExprError::new(message, t.col, text));
                    }
                    Some(_) => {}
                }
            }
            _ => {}
        }
    }
    match open.last() {
        Some(o) => {
            let close = if o.tok == Tok::LParen { ")" } else { "]" };
            let message = format!("unclosed `{}`: no matching `{close}`", o.lexeme);
            Err(ExprError::new(message, o.col, text))
        }
        None => Ok(()),
    }
}

#[cfg(test)]
#[path = "parse_tests.rs"]
mod tests;
