//! Splits assignment text into tokens, each with its 1-based column.

use super::ExprError;

/// The kinds of token.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Tok {
    /// A number; `integer` when written with digits only (usable as an index).
    Num {
        value: f64,
        integer: bool,
    },
    Ident(String),
    Plus,
    Minus,
    Star,
    Slash,
    /// `^` or `**`.
    Pow,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Eq,
    End,
}

/// A token with its position and the text it was read from.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Token {
    pub tok: Tok,
    /// 1-based column (in characters) of the first character.
    pub col: usize,
    /// The characters as written (empty for [`Tok::End`]).
    pub lexeme: String,
}

impl Token {
    /// How the token reads in a message: `` `x` `` or "the end of the formula".
    pub fn describe(&self) -> String {
        if self.tok == Tok::End {
            "the end of the formula".to_string()
        } else {
            format!("`{}`", self.lexeme)
        }
    }
}

/// Tokenizes `text`; the last token is always [`Tok::End`] (at one past the last column).
pub(super) fn tokenize(text: &str) -> Result<Vec<Token>, ExprError> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let start = i;
        let tok = if c.is_whitespace() {
            i += 1;
            continue;
        } else if c.is_ascii_digit() || (c == '.' && next_is_digit(&chars, i + 1)) {
            i = scan_number(&chars, i, text)?;
            let lexeme: String = chars[start..i].iter().collect();
            number(&lexeme, start + 1, text)?
        } else if c.is_ascii_alphabetic() || c == '_' {
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            Tok::Ident(chars[start..i].iter().collect())
        } else {
            i += 1;
            match c {
                '+' => Tok::Plus,
                '-' => Tok::Minus,
                '*' if chars.get(i) == Some(&'*') => {
                    i += 1;
                    Tok::Pow
                }
                '*' => Tok::Star,
                '/' => Tok::Slash,
                '^' => Tok::Pow,
                '(' => Tok::LParen,
                ')' => Tok::RParen,
                '[' => Tok::LBracket,
                ']' => Tok::RBracket,
                ',' => Tok::Comma,
                '=' => Tok::Eq,
                _ => return Err(stray(c, start + 1, text)),
            }
        };
        tokens.push(Token {
            tok,
            col: start + 1,
            lexeme: chars[start..i].iter().collect(),
        });
    }
    tokens.push(Token {
        tok: Tok::End,
        col: chars.len() + 1,
        lexeme: String::new(),
    });
    Ok(tokens)
}

fn next_is_digit(chars: &[char], i: usize) -> bool {
    chars.get(i).is_some_and(|c| c.is_ascii_digit())
}

/// Scans a number starting at `i` (a digit, or a `.` followed by one); returns its end.
fn scan_number(chars: &[char], mut i: usize, text: &str) -> Result<usize, ExprError> {
    let start = i;
    while next_is_digit(chars, i) {
        i += 1;
    }
    if chars.get(i) == Some(&'.') {
        i += 1;
        while next_is_digit(chars, i) {
            i += 1;
        }
    }
    if matches!(chars.get(i), Some('e' | 'E')) {
        let mut j = i + 1;
        if matches!(chars.get(j), Some('+' | '-')) {
            j += 1;
        }
        if !next_is_digit(chars, j) {
            let written: String = chars[start..j].iter().collect();
            return Err(ExprError::new(
                format!(
                    "malformed number `{written}`: the exponent needs digits, as in `1e-3` \
                     (for a product with the constant e write `*e`)"
                ),
                start + 1,
                text,
            ));
        }
        i = j;
        while next_is_digit(chars, i) {
            i += 1;
        }
    }
    Ok(i)
}

fn number(lexeme: &str, col: usize, text: &str) -> Result<Tok, ExprError> {
    match lexeme.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(Tok::Num {
            value,
            integer: lexeme.bytes().all(|b| b.is_ascii_digit()),
        }),
        _ => Err(ExprError::new(
            format!("number `{lexeme}` is out of range"),
            col,
            text,
        )),
    }
}

fn stray(c: char, col: usize, text: &str) -> ExprError {
    let hint = match c {
        '%' => " (there is no modulo operator)",
        ';' | '\n' => " (an expression holds exactly one assignment)",
        '{' | '}' => " (group with parentheses `(...)`)",
        _ => "",
    };
    ExprError::new(format!("unexpected character `{c}`{hint}"), col, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<Tok> {
        tokenize(text).unwrap().into_iter().map(|t| t.tok).collect()
    }

    fn num(value: f64, integer: bool) -> Tok {
        Tok::Num { value, integer }
    }

    #[test]
    fn numbers_in_every_form() {
        assert_eq!(
            kinds("3 0.2 1e-3 2.5E+4 .5 7."),
            [
                num(3.0, true),
                num(0.2, false),
                num(1e-3, false),
                num(2.5e4, false),
                num(0.5, false),
                num(7.0, false),
                Tok::End
            ]
        );
    }

    #[test]
    fn operators_and_columns() {
        let toks = tokenize("y = a**2 ^ b_1[0]").unwrap();
        let got: Vec<(Tok, usize)> = toks.into_iter().map(|t| (t.tok, t.col)).collect();
        assert_eq!(
            got,
            [
                (Tok::Ident("y".into()), 1),
                (Tok::Eq, 3),
                (Tok::Ident("a".into()), 5),
                (Tok::Pow, 6),
                (num(2.0, true), 8),
                (Tok::Pow, 10),
                (Tok::Ident("b_1".into()), 12),
                (Tok::LBracket, 15),
                (num(0.0, true), 16),
                (Tok::RBracket, 17),
                (Tok::End, 18),
            ]
        );
    }

    #[test]
    fn stray_character_is_located() {
        let err = tokenize("y = x $ y").unwrap_err();
        assert_eq!(err.message, "unexpected character `$`");
        assert_eq!(err.column, 7);
        // Columns count characters, not bytes.
        assert_eq!(tokenize("y = é × 2").unwrap_err().column, 5);
    }

    #[test]
    fn malformed_numbers() {
        let err = tokenize("y = 2e + x").unwrap_err();
        assert!(err.message.contains("malformed number `2e`"), "{err}");
        assert_eq!(err.column, 5);
        assert!(tokenize("y = 1e999")
            .unwrap_err()
            .message
            .contains("out of range"));
    }
}
