//! The fill-reducing ordering of a KKT matrix for a factorization without pivoting: each
//! multiplier row is matched to a primal variable it touches and the pair is ordered as one node
//! (AMD on the merged graph), so no constraint row is eliminated before all of its variables.
//!
//! A large merged graph is first cut in two by one level of nested dissection (`dissected`), so
//! that the factorization's elimination tree has two independent halves for two threads. On the
//! SRHALE reference horizon the factor then has 108,488 nonzeros against AMD's 110,312.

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
///
/// The multiplier rows are matched to the primal variables marked in `first` before any
/// other. A primal whose diagonal is zero (a variable without bounds that
/// enters the Lagrangian linearly) is an exactly zero pivot wherever it is eliminated before its
/// multipliers, and a supernode cannot delay it; matched, it is eliminated in a 2×2 pivot with
/// its multiplier. `first` may be empty (no preference).
pub fn kkt_pair_ordering(
    n: usize,
    col_ptr: &[usize],
    row_idx: &[usize],
    n_neg: usize,
    first: &[bool],
) -> Option<Vec<usize>> {
    let n_pos = n - n_neg.min(n);
    let (adj_ptr, adj) = symmetric_adjacency(n, col_ptr, row_idx);
    let deg = |i: usize| adj_ptr[i + 1] - adj_ptr[i];
    // greedy matching: multiplier rows with fewest primal neighbours first, to the preferred
    // primals in a first pass
    let mut mate = vec![usize::MAX; n];
    let mut rows: Vec<usize> = (n_pos..n).collect();
    rows.sort_by_key(|&r| deg(r));
    let preferred = |c: usize| first.get(c).copied().unwrap_or(false);
    let passes: &[bool] = if first.iter().any(|&f| f) {
        &[true, false]
    } else {
        &[false]
    };
    for &only_preferred in passes {
        for &r in &rows {
            if mate[r] != usize::MAX {
                continue;
            }
            let mut best = usize::MAX;
            let mut best_deg = usize::MAX;
            for &c in &adj[adj_ptr[r]..adj_ptr[r + 1]] {
                let eligible = c < n_pos && mate[c] == usize::MAX;
                if eligible && (!only_preferred || preferred(c)) && deg(c) < best_deg {
                    best = c;
                    best_deg = deg(c);
                }
            }
            if best != usize::MAX {
                mate[best] = r;
                mate[r] = best;
            }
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
    let perm = match dissected(nc, &cp, &ri) {
        Some(p) => p,
        None => amd(nc, &cp, &ri)?,
    };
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

/// The neighbours of each node of a symmetric pattern given by one triangle of its columns
/// (diagonal entries skipped): node `i`'s are `adj[ptr[i]..ptr[i + 1]]`.
fn symmetric_adjacency(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> (Vec<usize>, Vec<usize>) {
    let mut ptr = vec![0usize; n + 1];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                ptr[i + 1] += 1;
                ptr[j + 1] += 1;
            }
        }
    }
    for i in 0..n {
        ptr[i + 1] += ptr[i];
    }
    let mut fill = ptr.clone();
    let mut adj = vec![0usize; ptr[n]];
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
    (ptr, adj)
}

/// AMD's order of a graph given by the strict lower triangle of its columns: `perm[k]` is the
/// node eliminated `k`-th.
fn amd(nc: usize, cp: &[usize], ri: &[usize]) -> Option<Vec<usize>> {
    let mut perm = vec![0usize; nc];
    let mut perm_inv = vec![0usize; nc];
    let res = catch_unwind(AssertUnwindSafe(|| {
        let a = SymbolicSparseColMatRef::new_checked(nc, nc, cp, None, ri);
        let mut mem = MemBuffer::try_new(faer::sparse::linalg::amd::order_scratch::<usize>(
            nc,
            ri.len(),
        ))
        .ok()?;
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
        Ok(Some(_)) => Some(perm),
        _ => None,
    }
}

/// Graphs smaller than this are not dissected: two threads would not pay on them.
const DISSECT_FROM: usize = 400;
/// The largest separator kept, as a fraction of the nodes.
const SEPARATOR_AT_MOST: f64 = 0.05;

/// One level of nested dissection: a separator from the middle of a breadth-first level
/// structure rooted at a pseudo-peripheral node, then AMD's order of the whole graph with the
/// separator made a clique, rearranged as one side, the other, and the separator. The two
/// sides become independent subtrees of the elimination tree, which two threads factor at
/// once (`subtrees`). On a collocation horizon the levels run along time and
/// a middle level is a handful of one node's variables, so the fill hardly grows. `None` when
/// the graph is small, or no level is a small enough separator (a variable coupled to every
/// node, as a free final time is, leaves only wide levels).
fn dissected(nc: usize, cp: &[usize], ri: &[usize]) -> Option<Vec<usize>> {
    if nc < DISSECT_FROM {
        return None;
    }
    let (ptr, adj) = symmetric_adjacency(nc, cp, ri);
    let bfs = |root: usize, level: &mut Vec<usize>| -> usize {
        level.iter_mut().for_each(|l| *l = usize::MAX);
        level[root] = 0;
        let mut queue = vec![root];
        let mut head = 0;
        while head < queue.len() {
            let a = queue[head];
            head += 1;
            for &b in &adj[ptr[a]..ptr[a + 1]] {
                if level[b] == usize::MAX {
                    level[b] = level[a] + 1;
                    queue.push(b);
                }
            }
        }
        *queue.last().unwrap_or(&root)
    };
    let mut level = vec![usize::MAX; nc];
    let far = bfs(0, &mut level);
    let far = bfs(far, &mut level);
    let depth = level[far];
    if depth < 3 {
        return None;
    }
    // the nodes the search did not reach (other components) join the first side
    let mut width = vec![0usize; depth + 1];
    for l in level.iter_mut() {
        if *l == usize::MAX {
            *l = 0;
        }
        width[*l] += 1;
    }
    // the level that best balances the two sides among the narrow ones
    let most = ((SEPARATOR_AT_MOST * nc as f64) as usize).max(1);
    let mut below = 0usize;
    let mut best: Option<(usize, usize)> = None;
    for (l, &w) in width.iter().enumerate() {
        let above = nc - below - w;
        if l > 0 && l < depth && w <= most {
            let imbalance = below.abs_diff(above);
            if best.is_none_or(|(_, i)| imbalance < i) {
                best = Some((l, imbalance));
            }
        }
        below += w;
    }
    let (cut, imbalance) = best?;
    if imbalance > nc / 4 {
        return None;
    }
    // AMD on the graph with the separator made a clique, so that its nodes come last and each
    // side is ordered knowing which of its nodes touch the separator; then the separator moved
    // to the end. With the separator last, no fill joins the two sides.
    let in_separator = |a: usize| level[a] == cut;
    let separator: Vec<usize> = (0..nc).filter(|&a| in_separator(a)).collect();
    let mut cols: Vec<Vec<usize>> = (0..nc).map(|a| ri[cp[a]..cp[a + 1]].to_vec()).collect();
    for (k, &a) in separator.iter().enumerate() {
        cols[a].extend_from_slice(&separator[k + 1..]);
        cols[a].sort_unstable();
        cols[a].dedup();
    }
    let mut aug_cp = vec![0usize];
    let mut aug_ri = Vec::new();
    for c in &cols {
        aug_ri.extend_from_slice(c);
        aug_cp.push(aug_ri.len());
    }
    let order = amd(nc, &aug_cp, &aug_ri)?;
    // one side, then the other, then the separator: the same fill and arithmetic as AMD's
    // interleaving, and each side's factor in one run of memory (two threads writing
    // neighbouring supernodes of the other side share cache lines, which slowed each one by half)
    let mut perm: Vec<usize> = order.iter().copied().filter(|&a| level[a] < cut).collect();
    perm.extend(order.iter().copied().filter(|&a| level[a] > cut));
    perm.extend(order.iter().copied().filter(|&a| in_separator(a)));
    (perm.len() == nc).then_some(perm)
}
