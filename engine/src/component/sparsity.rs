//! Declared structure of partial-derivative blocks, the assembled local pattern, and the column
//! colouring that lets one dual-number pass seed many columns at once.
//!
//! Colouring is greedy distance-1 colouring of the column intersection graph (two columns
//! conflict when they share a row), in natural order, as in Curtis–Powell–Reid. A diagonal block,
//! as a time-vectorized component declares, needs one colour whatever its size, so such a
//! component costs a fixed number of passes independent of the node count.

use crate::memo::Memo;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The structure of one `∂ of / ∂ wrt` block.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sparsity {
    /// Every element of `of` may depend on every element of `wrt`.
    Dense,
    /// Element i of `of` depends on element i of `wrt` only (both the same size).
    Diagonal,
    /// The listed (row within `of`, column within `wrt`) positions.
    Coo {
        /// Rows within the output.
        rows: Vec<usize>,
        /// Columns within the input.
        cols: Vec<usize>,
    },
}

impl Sparsity {
    /// The (row, col) positions of the block for an `of` of `m` elements and a `wrt` of `n`.
    pub fn positions(&self, m: usize, n: usize) -> Result<Vec<(usize, usize)>, String> {
        match self {
            Sparsity::Dense => Ok((0..m).flat_map(|r| (0..n).map(move |c| (r, c))).collect()),
            Sparsity::Diagonal => {
                if m != n {
                    return Err(format!(
                        "diagonal partials need equal sizes, found {m} rows and {n} columns"
                    ));
                }
                Ok((0..m).map(|i| (i, i)).collect())
            }
            Sparsity::Coo { rows, cols } => {
                if rows.len() != cols.len() {
                    return Err(format!(
                        "COO partials need as many rows as columns, found {} and {}",
                        rows.len(),
                        cols.len()
                    ));
                }
                let mut out = Vec::with_capacity(rows.len());
                for (&r, &c) in rows.iter().zip(cols) {
                    if r >= m || c >= n {
                        return Err(format!(
                            "COO position ({r}, {c}) is outside the {m} × {n} block"
                        ));
                    }
                    out.push((r, c));
                }
                Ok(out)
            }
        }
    }
}

/// A sparse pattern in coordinate form, with a column colouring.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pattern {
    /// Number of rows.
    pub nrows: usize,
    /// Number of columns.
    pub ncols: usize,
    /// Row of each nonzero.
    pub rows: Vec<usize>,
    /// Column of each nonzero.
    pub cols: Vec<usize>,
    /// Colour of each column.
    pub colour: Vec<usize>,
    /// Number of colours (= dual passes needed).
    pub colours: usize,
}

impl Pattern {
    /// Builds a pattern from positions (duplicates removed, sorted by column then row) and
    /// colours its columns.
    pub fn new(nrows: usize, ncols: usize, mut positions: Vec<(usize, usize)>) -> Self {
        positions.sort_by_key(|&(r, c)| (c, r));
        positions.dedup();
        let rows = positions.iter().map(|p| p.0).collect::<Vec<_>>();
        let cols = positions.iter().map(|p| p.1).collect::<Vec<_>>();
        let (colour, colours) = kept_colouring(nrows, ncols, &rows, &cols);
        Self {
            nrows,
            ncols,
            rows,
            cols,
            colour,
            colours,
        }
    }

    /// Number of nonzeros.
    pub fn nnz(&self) -> usize {
        self.rows.len()
    }
}

/// Patterns kept at most; the oldest goes first when full.
const KEPT_COLOURINGS: usize = 256;

/// A pattern's shape and entries, and its colouring.
type KeptColourings = Memo<(usize, usize, Vec<usize>, Vec<usize>), Arc<(Vec<usize>, usize)>>;

/// [`colour_columns`] of a pattern seen before, from a process-wide store. A receding horizon
/// builds the same components on the same node count for every horizon, and the greedy
/// colouring (a third of building one) is then the same every time.
fn kept_colouring(
    nrows: usize,
    ncols: usize,
    rows: &[usize],
    cols: &[usize],
) -> (Vec<usize>, usize) {
    static KEPT: KeptColourings = Memo::new(KEPT_COLOURINGS);
    let key = (nrows, ncols, rows.to_vec(), cols.to_vec());
    let kept = KEPT.get_or_insert_with(key, |(nr, nc, r, c)| {
        Arc::new(colour_columns(*nr, *nc, r, c))
    });
    (kept.0.clone(), kept.1)
}

/// Greedy distance-1 colouring of columns; returns each column's colour and the colour count.
pub fn colour_columns(
    nrows: usize,
    ncols: usize,
    rows: &[usize],
    cols: &[usize],
) -> (Vec<usize>, usize) {
    // rows touched by each column, and columns touching each row
    let mut col_rows = vec![Vec::new(); ncols];
    let mut row_cols = vec![Vec::new(); nrows];
    for (&r, &c) in rows.iter().zip(cols) {
        col_rows[c].push(r);
        row_cols[r].push(c);
    }
    let mut colour = vec![usize::MAX; ncols];
    let mut forbidden: Vec<usize> = Vec::new(); // forbidden[k] == c marks colour k taken for column c
    let mut count = 0;
    for c in 0..ncols {
        if col_rows[c].is_empty() {
            colour[c] = 0;
            continue;
        }
        for &r in &col_rows[c] {
            for &other in &row_cols[r] {
                let k = colour[other];
                if other != c && k != usize::MAX {
                    if forbidden.len() <= k {
                        forbidden.resize(k + 1, usize::MAX);
                    }
                    forbidden[k] = c;
                }
            }
        }
        let k = (0..).find(|&k| forbidden.get(k) != Some(&c)).unwrap_or(0);
        colour[c] = k;
        count = count.max(k + 1);
    }
    (colour, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonal_needs_one_colour_at_any_size() {
        for n in [1, 10, 1000] {
            let pos = Sparsity::Diagonal.positions(n, n).unwrap();
            let p = Pattern::new(n, n, pos);
            assert_eq!(p.colours, 1);
            assert_eq!(p.nnz(), n);
        }
    }

    #[test]
    fn dense_needs_one_colour_per_column() {
        let p = Pattern::new(3, 4, Sparsity::Dense.positions(3, 4).unwrap());
        assert_eq!(p.colours, 4);
    }

    #[test]
    fn a_kept_colouring_is_the_patterns_own() {
        // an arrow pattern (a dense last row and a diagonal) on a size no other test uses
        let arrow = |n: usize, extra: bool| {
            let mut pos: Vec<(usize, usize)> = (0..n).map(|i| (i, i)).collect();
            pos.extend((0..n).map(|j| (n, j)));
            if extra {
                pos.push((0, n - 1));
            }
            pos
        };
        let n = 37;
        let first = Pattern::new(n + 1, n, arrow(n, false));
        let again = Pattern::new(n + 1, n, arrow(n, false));
        assert_eq!(first.colour, again.colour);
        assert_eq!(first.colours, n);
        let (fresh, count) = colour_columns(n + 1, n, &first.rows, &first.cols);
        assert_eq!((first.colour.clone(), first.colours), (fresh, count));
        // one entry more is another pattern: its colouring is computed, not the kept one
        let other = Pattern::new(n + 1, n, arrow(n, true));
        let (fresh, count) = colour_columns(n + 1, n, &other.rows, &other.cols);
        assert_eq!((other.colour.clone(), other.colours), (fresh, count));
        // the same positions in a wider matrix are another pattern too: a colour per column
        let wider = Pattern::new(n + 1, n + 3, arrow(n, false));
        assert_eq!(wider.colour.len(), n + 3);
        assert_eq!(wider.colours, n);
    }

    #[test]
    fn colouring_is_valid_for_a_banded_pattern() {
        // tridiagonal 6 × 6: three colours, and no two columns of one colour share a row
        let mut pos = Vec::new();
        for i in 0..6usize {
            for j in i.saturating_sub(1)..(i + 2).min(6) {
                pos.push((i, j));
            }
        }
        let p = Pattern::new(6, 6, pos);
        assert_eq!(p.colours, 3);
        for r in 0..6 {
            let mut seen = std::collections::HashSet::new();
            for k in 0..p.nnz() {
                if p.rows[k] == r {
                    assert!(seen.insert(p.colour[p.cols[k]]));
                }
            }
        }
    }

    #[test]
    fn bad_declarations_are_errors() {
        assert!(Sparsity::Diagonal.positions(2, 3).is_err());
        let coo = Sparsity::Coo {
            rows: vec![0, 5],
            cols: vec![0, 0],
        };
        assert!(coo.positions(2, 2).is_err());
    }
}
