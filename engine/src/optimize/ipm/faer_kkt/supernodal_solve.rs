//! Solves with faer's supernodal intranode LBLᵀ factor, as plain loops over its columns.
//!
//! faer's own solve (`IntranodeLbltRef::solve_in_place_with_conj`) calls its dense kernels, a
//! unit-triangular solve and a matrix product, for each supernode, forward and backward. A
//! collocation horizon's KKT matrix has about 1,100 supernodes, most of two columns (a
//! multiplier row and the variable the ordering pairs it with), so those calls' dispatch costs
//! more than their arithmetic. Here each column of a supernode is one pass: forward, it
//! subtracts the column times its solved entry from the rows below; backward, it takes one dot
//! product with the rows below. The factor's layout and the order of its permutations are
//! faer's (`SupernodalIntranodeLbltRef::solve_in_place_no_numeric_permute_with_conj`): `L`'s
//! block of each supernode is column-major, its diagonal holds `B`'s, the 2×2 blocks'
//! off-diagonals are in `subdiag`, and a supernode's rows below its block are numbered before
//! the intranode pivoting, so they are read through its inverse.
//!
//! Why written here: faer exposes the factor's values and structure but not a solve without
//! the per-supernode kernel calls, and no crate solves with faer's factor.

use faer::sparse::linalg::cholesky::SymbolicCholesky;
use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;

/// Each supernode's rows below its block, in the pivoted order (`pivot_inv` applied), laid out
/// as the analysis's row indices: one pass after each factorization, so that the solves read
/// them directly. Empty when the analysis is not supernodal.
pub(super) fn pivoted_rows_below(
    symbolic: &SymbolicCholesky<usize>,
    pivot_inv: &[usize],
    out: &mut Vec<usize>,
) {
    out.clear();
    if let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() {
        out.extend(sn.row_idx().iter().map(|&r| pivot_inv[r]));
    }
}

/// Solves `L B Lᵀ x = b` in place, `x` holding `b` in the factor's pivoted order on entry
/// (entry `i` is the matrix's row `pivot_fwd[i]`); `below` is [`pivoted_rows_below`]'s for
/// this factor, and `gathered` work space of at least the matrix's size. `None` when the
/// analysis is not supernodal or `below` is not its.
pub(super) fn solve_in_place(
    symbolic: &SymbolicCholesky<usize>,
    l_values: &[f64],
    subdiag: &[f64],
    below: &[usize],
    x: &mut [f64],
    gathered: &mut [f64],
) -> Option<()> {
    let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
        return None;
    };
    if below.len() != sn.row_idx().len() || gathered.len() < x.len() {
        return None;
    }
    let cpr = sn.col_ptr_for_row_idx();
    let cpv = sn.col_ptr_for_val();
    let ends = sn.supernode_end();
    let count = sn.n_supernodes();
    // forward: L y = b, column by column; a supernode's rows below are gathered once, updated
    // by each of its columns in turn (the same products in the same order as in place), and
    // put back
    for s in 0..count {
        let start = sn.supernode_begin()[s];
        let pattern = &below[cpr[s]..][..sn.supernode(s).pattern().len()];
        let size = ends[s] - start;
        let rows = size + pattern.len();
        let block = &l_values[cpv[s]..cpv[s + 1]];
        let t = &mut gathered[..pattern.len()];
        for (ti, &r) in t.iter_mut().zip(pattern) {
            *ti = x[r];
        }
        for j in 0..size {
            let col = &block[j * rows..(j + 1) * rows];
            let xj = x[start + j];
            for (xi, &l) in x[start + j + 1..start + size]
                .iter_mut()
                .zip(&col[j + 1..size])
            {
                *xi -= l * xj;
            }
            for (ti, &l) in t.iter_mut().zip(&col[size..]) {
                *ti -= l * xj;
            }
        }
        for (&ti, &r) in t.iter().zip(pattern) {
            x[r] = ti;
        }
    }
    // B z = y: 1×1 pivots and 2×2 blocks, with faer's formulas
    for s in 0..count {
        let start = sn.supernode_begin()[s];
        let size = ends[s] - start;
        let rows = size + sn.supernode(s).pattern().len();
        let block = &l_values[cpv[s]..cpv[s + 1]];
        let mut k = 0;
        while k < size {
            let i = start + k;
            let b = subdiag[i];
            if b == 0.0 {
                x[i] *= block[k * rows + k].recip();
                k += 1;
            } else {
                let d21 = b.recip();
                let d11 = d21 * block[k * rows + k];
                let d22 = d21 * block[(k + 1) * rows + k + 1];
                let denom = (d11 * d22 - 1.0).recip();
                let xk = x[i] * d21;
                let xk1 = x[i + 1] * d21;
                x[i] = (d22 * xk - xk1) * denom;
                x[i + 1] = (d11 * xk1 - xk) * denom;
                k += 2;
            }
        }
    }
    // backward: Lᵀ x = z, one dot product per column
    for s in (0..count).rev() {
        let start = sn.supernode_begin()[s];
        let pattern = &below[cpr[s]..][..sn.supernode(s).pattern().len()];
        let size = ends[s] - start;
        let rows = size + pattern.len();
        let block = &l_values[cpv[s]..cpv[s + 1]];
        // the rows below are solved already: gathered once for every column's dot product
        let t = &mut gathered[..pattern.len()];
        for (ti, &r) in t.iter_mut().zip(pattern) {
            *ti = x[r];
        }
        for j in (0..size).rev() {
            let col = &block[j * rows..(j + 1) * rows];
            // four partial sums, so that the additions do not wait on each other
            let mut part = [0.0f64; 4];
            let (t4, trest) = t.split_at(t.len() / 4 * 4);
            let (l4, lrest) = col[size..].split_at(t4.len());
            for (v, l) in t4.chunks_exact(4).zip(l4.chunks_exact(4)) {
                for q in 0..4 {
                    part[q] += l[q] * v[q];
                }
            }
            for (&v, &l) in trest.iter().zip(lrest) {
                part[0] += l * v;
            }
            let below = (part[0] + part[1]) + (part[2] + part[3]);
            let mut inside = 0.0;
            for (&xi, &l) in x[start + j + 1..start + size].iter().zip(&col[j + 1..size]) {
                inside += l * xi;
            }
            x[start + j] -= below + inside;
        }
    }
    Some(())
}
