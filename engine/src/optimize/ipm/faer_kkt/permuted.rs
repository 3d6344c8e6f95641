//! The KKT matrix in the factorization's order, kept between factorizations.
//!
//! Given a fill-reducing ordering, faer permutes the matrix into it at every numeric
//! factorization: a pass that sorts the entries into their new columns, 2 % of a whole SRHALE
//! day. The ordering only changes with the pattern, so the permuted pattern and each entry's
//! place in it are built once here, at the symbolic analysis, and a factorization then moves
//! the values with one scatter. faer is then given the ordering as the identity, and its
//! numbers are the same: each entry of the permuted lower triangle is the same single value,
//! and only its position in the list of its column differs.

/// The lower triangle of `P A Pᵀ` (compressed columns, rows sorted) and where each entry of
/// `A`'s lower triangle lands in it.
#[derive(Debug, Default)]
pub(super) struct Permuted {
    /// Column pointers of `P A Pᵀ`'s lower triangle.
    pub col_ptr: Vec<usize>,
    /// Its row indices, increasing within each column.
    pub row_idx: Vec<usize>,
    /// Its values, written by [`Permuted::scatter`].
    pub values: Vec<f64>,
    /// `map[p]`: the position in `values` of `A`'s entry `p`.
    map: Vec<usize>,
}

impl Permuted {
    /// The permuted pattern of the lower triangle `(col_ptr, row_idx)` of an `n × n` symmetric
    /// matrix, for the ordering whose inverse is `inv` (`inv[i]`: the position of row `i`).
    pub fn new(n: usize, col_ptr: &[usize], row_idx: &[usize], inv: &[usize]) -> Self {
        let nnz = row_idx.len();
        // each entry's (row, column) in the new order, folded into the lower triangle
        let mut at = Vec::with_capacity(nnz);
        for j in 0..n {
            for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
                let (r, c) = (inv[i], inv[j]);
                at.push((r.max(c), r.min(c)));
            }
        }
        // the entries in increasing new row, then dealt to their new columns in that order,
        // which leaves each column's rows sorted
        let mut row_start = vec![0usize; n + 1];
        for &(r, _) in &at {
            row_start[r + 1] += 1;
        }
        for r in 0..n {
            row_start[r + 1] += row_start[r];
        }
        let mut by_row = vec![0usize; nnz];
        for (p, &(r, _)) in at.iter().enumerate() {
            by_row[row_start[r]] = p;
            row_start[r] += 1;
        }
        let mut new_ptr = vec![0usize; n + 1];
        for &(_, c) in &at {
            new_ptr[c + 1] += 1;
        }
        for c in 0..n {
            new_ptr[c + 1] += new_ptr[c];
        }
        let mut next = new_ptr.clone();
        let mut new_rows = vec![0usize; nnz];
        let mut map = vec![0usize; nnz];
        for &p in &by_row {
            let (r, c) = at[p];
            let q = next[c];
            new_rows[q] = r;
            map[p] = q;
            next[c] += 1;
        }
        Self {
            col_ptr: new_ptr,
            row_idx: new_rows,
            values: vec![0.0; nnz],
            map,
        }
    }

    /// The same pattern as an upper triangle (its transpose), rows sorted.
    pub fn upper_pattern(&self) -> (Vec<usize>, Vec<usize>) {
        let n = self.col_ptr.len() - 1;
        let mut ptr = vec![0usize; n + 1];
        for &r in &self.row_idx {
            ptr[r + 1] += 1;
        }
        for c in 0..n {
            ptr[c + 1] += ptr[c];
        }
        let mut next = ptr.clone();
        let mut rows = vec![0usize; self.row_idx.len()];
        // lower column c's rows r become upper column r's row c, visited in increasing c
        for c in 0..n {
            for &r in &self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]] {
                rows[next[r]] = c;
                next[r] += 1;
            }
        }
        (ptr, rows)
    }

    /// Moves `A`'s values (in its own order) into their permuted places.
    pub fn scatter(&mut self, values: &[f64]) {
        for (&q, &v) in self.map.iter().zip(values) {
            self.values[q] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dense symmetric matrix of a lower triangle in compressed columns.
    fn dense(n: usize, col_ptr: &[usize], row_idx: &[usize], values: &[f64]) -> Vec<Vec<f64>> {
        let mut m = vec![vec![0.0; n]; n];
        for j in 0..n {
            for p in col_ptr[j]..col_ptr[j + 1] {
                let i = row_idx[p];
                m[i][j] = values[p];
                m[j][i] = values[p];
            }
        }
        m
    }

    #[test]
    fn the_permuted_triangle_is_the_permuted_matrix_with_sorted_rows() {
        // a 5 × 5 arrow with a band, its lower triangle by columns
        let col_ptr = [0, 3, 5, 7, 9, 10];
        let row_idx = [0, 1, 4, 1, 2, 2, 3, 3, 4, 4];
        let values: Vec<f64> = (1..=10).map(f64::from).collect();
        let fwd = [4, 0, 3, 1, 2];
        let mut inv = [0; 5];
        for (k, &i) in fwd.iter().enumerate() {
            inv[i] = k;
        }
        let mut p = Permuted::new(5, &col_ptr, &row_idx, &inv);
        p.scatter(&values);
        let a = dense(5, &col_ptr, &row_idx, &values);
        let b = dense(5, &p.col_ptr, &p.row_idx, &p.values);
        for r in 0..5 {
            for c in 0..5 {
                assert_eq!(b[r][c], a[fwd[r]][fwd[c]], "entry ({r}, {c})");
            }
        }
        for c in 0..5 {
            let rows = &p.row_idx[p.col_ptr[c]..p.col_ptr[c + 1]];
            assert!(rows.windows(2).all(|w| w[0] < w[1]), "column {c}: {rows:?}");
            assert!(
                rows.iter().all(|&r| r >= c),
                "column {c} is lower: {rows:?}"
            );
        }
        // the upper pattern is the transpose: the same matrix's other triangle
        let (ptr, rows) = p.upper_pattern();
        let mut upper = vec![vec![false; 5]; 5];
        for c in 0..5 {
            let col = &rows[ptr[c]..ptr[c + 1]];
            assert!(
                col.windows(2).all(|w| w[0] < w[1]),
                "upper column {c}: {col:?}"
            );
            for &r in col {
                assert!(r <= c);
                upper[r][c] = true;
            }
        }
        for r in 0..5 {
            for c in r..5 {
                assert_eq!(upper[r][c], b[r][c] != 0.0, "upper entry ({r}, {c})");
            }
        }
    }
}
