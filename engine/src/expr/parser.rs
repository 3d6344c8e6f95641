//! Recursive-descent parser for the formula (the right side of `=`), with located errors.
//!
//! Grammar (lowest precedence first):
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('-' | '+') unary | power
//! power   := primary ('^' unary)?          // right-associative, `2^-1` allowed
//! primary := NUMBER | CONSTANT | NAME | NAME '[' INTEGER ']'
//!          | FUNCTION '(' expr (',' expr)* ')' | '(' expr ')'
//! ```

use super::ast::{self, Arity, BinOp, Func, Kind, Node, FUNCTIONS};
use super::lexer::{Tok, Token};
use super::suggest::closest;
use super::ExprError;

/// A parsed formula and the inputs it reads.
#[derive(Debug)]
pub(super) struct Formula {
    pub ast: Node,
    /// Input names in order of first appearance.
    pub inputs: Vec<String>,
    /// Column of each input's first appearance.
    pub input_cols: Vec<usize>,
}

/// Parses the formula starting at `tokens[start]` (not `End`) through the final `End`.
pub(super) fn parse_formula(
    text: &str,
    tokens: Vec<Token>,
    start: usize,
) -> Result<Formula, ExprError> {
    let mut p = Parser {
        text,
        tokens,
        pos: start,
        inputs: Vec::new(),
        input_cols: Vec::new(),
        nesting: 0,
        depth: 0,
    };
    let ast = p.expr()?;
    let t = p.peek();
    if t.tok != Tok::End {
        let message = format!(
            "unexpected {} after a complete expression{}",
            t.describe(),
            p.operator_hint()
        );
        return Err(p.err(message, t.col));
    }
    Ok(Formula {
        ast,
        inputs: p.inputs,
        input_cols: p.input_cols,
    })
}

struct Parser<'a> {
    text: &'a str,
    tokens: Vec<Token>,
    pos: usize,
    inputs: Vec<String>,
    input_cols: Vec<usize>,
    /// Current recursion of `unary` (every recursive path of the parser passes through it).
    nesting: usize,
    /// Depth of the syntax tree being built (nesting plus left-associative chains).
    depth: usize,
}

/// The deepest parser recursion accepted (keeps the parser far from stack overflow).
const MAX_NESTING: usize = 200;
/// The deepest syntax tree accepted (keeps the recursive passes far from stack overflow).
const MAX_DEPTH: usize = 1000;

impl Parser<'_> {
    fn err(&self, message: impl Into<String>, col: usize) -> ExprError {
        ExprError::new(message, col, self.text)
    }

    fn peek(&self) -> &Token {
        &self.tokens[self.pos]
    }

    /// Consumes and returns the current token (the final `End` is never passed).
    fn next(&mut self) -> Token {
        let t = self.tokens[self.pos].clone();
        if self.pos + 1 < self.tokens.len() {
            self.pos += 1;
        }
        t
    }

    /// " (missing operator?)" when the current token could start an operand.
    fn operator_hint(&self) -> String {
        let t = self.peek();
        let prev = &self.tokens[self.pos.saturating_sub(1)];
        match (&prev.tok, &t.tok) {
            (Tok::Num { .. }, Tok::Ident(name)) => format!(
                " (missing operator? for a product write `{}*{name}`)",
                prev.lexeme
            ),
            (_, Tok::Num { .. } | Tok::Ident(_) | Tok::LParen) => {
                " (missing operator?)".to_string()
            }
            _ => String::new(),
        }
    }

    fn expr(&mut self) -> Result<Node, ExprError> {
        self.chain(Self::term, |t| match t {
            Tok::Plus => Some(BinOp::Add),
            Tok::Minus => Some(BinOp::Sub),
            _ => None,
        })
    }

    fn term(&mut self) -> Result<Node, ExprError> {
        self.chain(Self::unary, |t| match t {
            Tok::Star => Some(BinOp::Mul),
            Tok::Slash => Some(BinOp::Div),
            _ => None,
        })
    }

    /// A left-associative chain `operand (op operand)*`; each operator deepens the tree.
    fn chain(
        &mut self,
        operand: fn(&mut Self) -> Result<Node, ExprError>,
        op_of: fn(&Tok) -> Option<BinOp>,
    ) -> Result<Node, ExprError> {
        let outer_depth = self.depth;
        let mut lhs = operand(self)?;
        while let Some(op) = op_of(&self.peek().tok) {
            let col = self.next().col;
            self.depth += 1;
            let rhs = operand(self)?;
            lhs = binary(op, lhs, rhs, col);
        }
        self.depth = outer_depth;
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Node, ExprError> {
        let message = if self.nesting >= MAX_NESTING {
            format!("the formula is nested too deeply (over {MAX_NESTING} levels)")
        } else if self.depth >= MAX_DEPTH {
            format!("the formula is too long (its syntax tree is over {MAX_DEPTH} levels deep)")
        } else {
            self.nesting += 1;
            self.depth += 1;
            let node = self.unary_inner();
            self.nesting -= 1;
            self.depth -= 1;
            return node;
        };
        Err(self.err(message, self.peek().col))
    }

    fn unary_inner(&mut self) -> Result<Node, ExprError> {
        match self.peek().tok {
            Tok::Minus => {
                let col = self.next().col;
                let operand = self.unary()?;
                Ok(Node {
                    kind: Kind::Neg(Box::new(operand)),
                    col,
                })
            }
            Tok::Plus => {
                self.next();
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Node, ExprError> {
        let base = self.primary()?;
        if self.peek().tok == Tok::LBracket {
            return Err(self.err(
                "only an input can be indexed, as in `z[1]`",
                self.peek().col,
            ));
        }
        if self.peek().tok != Tok::Pow {
            return Ok(base);
        }
        let col = self.next().col;
        let exponent = self.unary()?;
        Ok(binary(BinOp::Pow, base, exponent, col))
    }

    fn primary(&mut self) -> Result<Node, ExprError> {
        let t = self.peek().clone();
        match &t.tok {
            Tok::Num { value, .. } => {
                self.next();
                Ok(Node {
                    kind: Kind::Num(*value),
                    col: t.col,
                })
            }
            Tok::Ident(name) => {
                self.next();
                self.name(name, t.col)
            }
            Tok::LParen => {
                self.next();
                let inner = self.expr()?;
                let close = self.peek();
                if close.tok != Tok::RParen {
                    let message = format!(
                        "expected `)` to close the `(` at column {}, found {}{}",
                        t.col,
                        close.describe(),
                        self.operator_hint()
                    );
                    return Err(self.err(message, close.col));
                }
                self.next();
                Ok(inner)
            }
            _ => {
                let prev = &self.tokens[self.pos.saturating_sub(1)];
                let message = format!(
                    "expected a value after `{}`, found {}",
                    prev.lexeme,
                    t.describe()
                );
                let col = if t.tok == Tok::End { prev.col } else { t.col };
                Err(self.err(message, col))
            }
        }
    }

    /// A name just consumed at `col`: a call, a constant, an input or an indexed input.
    fn name(&mut self, name: &str, col: usize) -> Result<Node, ExprError> {
        if self.peek().tok == Tok::LParen {
            return self.call(name, col);
        }
        if let Some(value) = ast::constant(name) {
            return Ok(Node {
                kind: Kind::Num(value),
                col,
            });
        }
        if let Some(f) = Func::lookup(name) {
            let message = format!("`{name}` is a function; call it as `{}`", f.signature());
            return Err(self.err(message, col));
        }
        let input = match self.inputs.iter().position(|n| n == name) {
            Some(k) => k,
            None => {
                self.inputs.push(name.to_string());
                self.input_cols.push(col);
                self.inputs.len() - 1
            }
        };
        if self.peek().tok != Tok::LBracket {
            return Ok(Node {
                kind: Kind::Input(input),
                col,
            });
        }
        self.next();
        let t = self.next();
        let index = match t.tok {
            Tok::Num { integer: true, .. } => t.lexeme.parse::<usize>().ok(),
            _ => None,
        };
        let Some(index) = index else {
            let message = format!(
                "an index must be a non-negative integer literal, as in `{name}[1]`, found {}",
                t.describe()
            );
            return Err(self.err(message, t.col));
        };
        let close = self.next();
        if close.tok != Tok::RBracket {
            let message = format!("expected `]` after the index, found {}", close.describe());
            return Err(self.err(message, close.col));
        }
        Ok(Node {
            kind: Kind::Index { input, index },
            col,
        })
    }

    /// A call of `name` (at `col`); the current token is its `(`.
    fn call(&mut self, name: &str, col: usize) -> Result<Node, ExprError> {
        let Some(func) = Func::lookup(name) else {
            return Err(self.err(unknown_function(name), col));
        };
        self.next();
        let mut args = Vec::new();
        if self.peek().tok == Tok::RParen {
            self.next();
        } else {
            loop {
                args.push(self.expr()?);
                let t = self.next();
                match t.tok {
                    Tok::Comma => {}
                    Tok::RParen => break,
                    _ => {
                        let message = format!(
                            "expected `,` or `)` in the arguments of `{name}`, found {}",
                            t.describe()
                        );
                        return Err(self.err(message, t.col));
                    }
                }
            }
        }
        let (ok, wanted) = match func.arity() {
            Arity::Exactly(n) => (args.len() == n, plural(n)),
            Arity::AtLeast(n) => (args.len() >= n, format!("{n} or more arguments")),
        };
        if !ok {
            let message = format!(
                "`{name}` takes {wanted}, as in `{}`, but got {}",
                func.signature(),
                args.len()
            );
            return Err(self.err(message, col));
        }
        Ok(Node {
            kind: Kind::Call { func, args },
            col,
        })
    }
}

fn binary(op: BinOp, lhs: Node, rhs: Node, col: usize) -> Node {
    Node {
        kind: Kind::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        },
        col,
    }
}

fn plural(n: usize) -> String {
    if n == 1 {
        "1 argument".to_string()
    } else {
        format!("{n} arguments")
    }
}

fn unknown_function(name: &str) -> String {
    if ast::constant(name).is_some() {
        return format!(
            "`{name}` is a constant, not a function (for a product write `{name}*(...)`)"
        );
    }
    let names = FUNCTIONS.iter().map(|&(n, _)| n);
    match closest(name, names.clone()) {
        Some(best) => format!("unknown function `{name}` (did you mean `{best}`?)"),
        None => format!(
            "unknown function `{name}` (the functions are {}; for a product write `{name}*(...)`)",
            names.collect::<Vec<_>>().join(", ")
        ),
    }
}
