//! Independent subtrees of a supernodal elimination tree, shared out between two threads.
//!
//! A supernode's factorization reads only its descendants' factors, so the supernodes of two
//! disjoint subtrees can be factored at the same time. The split here is the simplest form of
//! the subtree-to-processor mapping of multifrontal codes (MUMPS's and others' proportional
//! mapping, for two threads): from the roots down, the heaviest subtree is opened (its top
//! supernode left for after the parallel part, its children taken as candidates) until the
//! candidates share out evenly between two groups, largest first into the lighter group. The
//! split kept is the one with the least estimated time, the larger group's work plus the work
//! left on top.
//!
//! faer numbers the supernodes so that each comes after its descendants (not in a postorder:
//! a subtree's supernodes are not one contiguous run), so each group is factored in increasing
//! order; [`split`] checks that numbering and gives up otherwise. The work of a supernode is estimated from its sizes alone (its panel's elimination and the
//! updates it sends, plus a fixed cost for each supernode's bookkeeping), which is close enough
//! to balance two groups.
//!
//! Why written here: faer's own parallel factorization is not the loops of
//! `supernodal_factor`, and no crate maps an elimination tree to threads on its own.

use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;

const NONE: usize = usize::MAX;
/// The estimated cost of one supernode's bookkeeping, in multiply-adds.
const PER_SUPERNODE: f64 = 200.0;
/// A split is kept only when it is estimated to save at least this fraction of the work.
const WORTH_IT: f64 = 0.15;
/// The most candidate subtrees considered.
const MAX_CANDIDATES: usize = 256;

/// Supernodes shared out between two threads, then the rest.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Split {
    /// Each group's supernodes (whole subtrees), in increasing order.
    pub groups: [Vec<usize>; 2],
    /// The supernodes in no group (the subtrees' ancestors), in increasing order: factored after
    /// both groups.
    pub top: Vec<usize>,
    /// The estimated work of the two groups and of the top, in multiply-adds.
    pub work: [f64; 3],
}

impl Split {
    /// The estimated time against one thread's: the larger group plus the top, over the total.
    pub fn estimated_ratio(&self) -> f64 {
        let [a, b, top] = self.work;
        (a.max(b) + top) / (a + b + top)
    }
}

/// The supernode that holds each column of `sn`.
pub(super) fn column_owner(sn: &SymbolicSupernodalCholesky<usize>) -> Vec<usize> {
    let (begin, end) = (sn.supernode_begin(), sn.supernode_end());
    let mut owner = vec![0usize; sn.nrows()];
    for s in 0..sn.n_supernodes() {
        owner[begin[s]..end[s]].fill(s);
    }
    owner
}

/// The split of `sn`'s supernodes between two threads, or `None` when a supernode comes before
/// a descendant or no split is estimated to save at least 15 % of the time.
pub(super) fn split(sn: &SymbolicSupernodalCholesky<usize>) -> Option<Split> {
    let count = sn.n_supernodes();
    let (begin, end) = (sn.supernode_begin(), sn.supernode_end());
    let owner = column_owner(sn);
    let mut parent = vec![NONE; count];
    let mut own = vec![0.0f64; count];
    for s in 0..count {
        let pattern = sn.supernode(s).pattern();
        if let Some(&r) = pattern.first() {
            parent[s] = owner[r];
            if parent[s] <= s {
                return None;
            }
        }
        let (size, below) = ((end[s] - begin[s]) as f64, pattern.len() as f64);
        own[s] = size * (size + below) * size + size * below * below / 2.0 + PER_SUPERNODE;
    }
    // subtree works, children before parents
    let mut work = own.clone();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); count];
    for s in 0..count {
        if parent[s] != NONE {
            work[parent[s]] += work[s];
            children[parent[s]].push(s);
        }
    }
    let total: f64 = own.iter().sum();
    let mut candidates: Vec<usize> = (0..count).filter(|&s| parent[s] == NONE).collect();
    let mut top: Vec<usize> = Vec::new();
    let mut top_work = 0.0;
    // (estimated time, the groups' roots, the top, the works)
    type Candidate = (f64, [Vec<usize>; 2], Vec<usize>, [f64; 3]);
    let mut best: Option<Candidate> = None;
    while candidates.len() <= MAX_CANDIDATES {
        candidates.sort_by(|&a, &b| work[b].total_cmp(&work[a]).then(a.cmp(&b)));
        let mut groups: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
        let mut loads = [0.0f64; 2];
        for &c in &candidates {
            let g = usize::from(loads[1] < loads[0]);
            groups[g].push(c);
            loads[g] += work[c];
        }
        let time = loads[0].max(loads[1]) + top_work;
        if best.as_ref().is_none_or(|b| time < b.0) {
            best = Some((time, groups, top.clone(), [loads[0], loads[1], top_work]));
        }
        // open the heaviest subtree that has children
        let Some(k) = candidates.iter().position(|&c| !children[c].is_empty()) else {
            break;
        };
        let c = candidates.remove(k);
        top.push(c);
        top_work += own[c];
        candidates.extend_from_slice(&children[c]);
        if top_work > 0.5 * total {
            break;
        }
    }
    let (time, groups, mut top, loads) = best?;
    if time > (1.0 - WORTH_IT) * total || groups.iter().any(Vec::is_empty) {
        return None;
    }
    top.sort_unstable();
    // each group's subtrees, whole
    let members = |roots: &[usize]| {
        let mut all = Vec::new();
        let mut stack = roots.to_vec();
        while let Some(s) = stack.pop() {
            all.push(s);
            stack.extend_from_slice(&children[s]);
        }
        all.sort_unstable();
        all
    };
    Some(Split {
        groups: [members(&groups[0]), members(&groups[1])],
        top,
        work: loads,
    })
}
