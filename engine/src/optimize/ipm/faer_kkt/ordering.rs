//! The fill-reducing ordering of a KKT matrix for a factorization without pivoting: each
//! multiplier row is matched to a primal variable it touches and the pair is ordered as one node
//! (AMD on the merged graph), so no constraint row is eliminated before all of its variables.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::SymbolicSparseColMatRef;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// KKT-aware fill-reducing ordering. Each multiplier row (one of the last
/// `n_neg` rows) is matched to a distinct primal neighbour (fewest
/// neighbours first, so a slack pairs with its own inequality row); the
/// matched pair is compressed into one node, AMD orders the compressed
/// graph, and each pair is expanded as (primal, multiplier), adjacent. That
/// keeps a multiplier row from being eliminated before every one of its
/// primal neighbours (an exactly zero pivot when δc = 0) and puts each pair
/// in one supernode, where a 2×2 pivot can be taken.
///
/// Returns `fwd` with `fwd[k]` = original index eliminated k-th.
pub fn kkt_pair_ordering(
    n: usize,
    col_ptr: &[usize],
    row_idx: &[usize],
    n_neg: usize,
) -> Option<Vec<usize>> {
    let n_pos = n - n_neg.min(n);
    // full adjacency (no diagonal)
    let mut deg = vec![0usize; n];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                deg[i] += 1;
                deg[j] += 1;
            }
        }
    }
    let mut adj_ptr = vec![0usize; n + 1];
    for i in 0..n {
        adj_ptr[i + 1] = adj_ptr[i] + deg[i];
    }
    let mut fill = adj_ptr.clone();
    let mut adj = vec![0usize; adj_ptr[n]];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                adj[fill[i]] = j;
                fill[i] += 1;
                adj[fill[j]] = i;
                fill[j] += 1;
            }
        }
    }
    // greedy matching: multiplier rows with fewest primal neighbours first
    let mut mate = vec![usize::MAX; n];
    let mut rows: Vec<usize> = (n_pos..n).collect();
    rows.sort_by_key(|&r| deg[r]);
    for r in rows {
        let mut best = usize::MAX;
        let mut best_deg = usize::MAX;
        for &c in &adj[adj_ptr[r]..adj_ptr[r + 1]] {
            if c < n_pos && mate[c] == usize::MAX && deg[c] < best_deg {
                best = c;
                best_deg = deg[c];
            }
        }
        if best != usize::MAX {
            mate[best] = r;
            mate[r] = best;
        }
    }
    // compressed node ids: a pair is represented by its primal member
    let mut node = vec![usize::MAX; n];
    let mut rep = Vec::new();
    for i in 0..n {
        if mate[i] != usize::MAX && i >= n_pos {
            continue;
        }
        node[i] = rep.len();
        rep.push(i);
    }
    for i in n_pos..n {
        if mate[i] != usize::MAX {
            node[i] = node[mate[i]];
        }
    }
    let nc = rep.len();
    // compressed lower-triangle pattern, sorted + deduplicated per column
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); nc];
    for i in 0..n {
        let a = node[i];
        for &j in &adj[adj_ptr[i]..adj_ptr[i + 1]] {
            let b = node[j];
            if b > a {
                cols[a].push(b);
            }
        }
    }
    let mut cp = vec![0usize];
    let mut ri = Vec::new();
    for c in cols.iter_mut() {
        c.sort_unstable();
        c.dedup();
        ri.extend_from_slice(c);
        cp.push(ri.len());
    }
    let mut perm = vec![0usize; nc];
    let mut perm_inv = vec![0usize; nc];
    let nnz = ri.len();
    let res = catch_unwind(AssertUnwindSafe(|| {
        let a = SymbolicSparseColMatRef::new_checked(nc, nc, &cp, None, &ri);
        let mut mem =
            MemBuffer::try_new(faer::sparse::linalg::amd::order_scratch::<usize>(nc, nnz)).ok()?;
        faer::sparse::linalg::amd::order(
            &mut perm,
            &mut perm_inv,
            a,
            faer::sparse::linalg::amd::Control::default(),
            MemStack::new(&mut mem),
        )
        .ok()
    }));
    match res {
        Ok(Some(_)) => {}
        _ => return None,
    }
    let mut fwd = Vec::with_capacity(n);
    for &c in &perm {
        let i = rep[c];
        fwd.push(i);
        if mate[i] != usize::MAX {
            fwd.push(mate[i]);
        }
    }
    if fwd.len() != n {
        return None;
    }
    Some(fwd)
}
