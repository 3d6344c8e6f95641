//! The supernodal LBLᵀ factorization on faer's analysis, as plain loops: left-looking over the
//! supernodes, Bunch–Kaufman pivoting inside each one.
//!
//! faer's `factorize_supernodal_numeric_intranode_lblt` forms each update from an earlier
//! supernode in temporary matrices with a triangular and a rectangular matrix product, factors
//! the diagonal block by its dense LBLᵀ, then permutes, solves and scales the rows below with
//! three more kernel calls. A collocation horizon's KKT matrix has about 1,100 supernodes of
//! two or three columns, so those calls' dispatch is most of their cost, as it was in the
//! solves (`supernodal_solve`). Here:
//! - an update subtracts `L_d B_d L_dᵀ` from the supernode's columns directly, each row
//!   placed through a map from the matrix's rows to the supernode's, with `L_d B_d` formed once
//!   for the rows it touches, and each target column summed four source columns a pass;
//! - the supernode's whole panel (its diagonal block and the rows below) is eliminated column by
//!   column, so each pivot's rank-one or rank-two update runs down one contiguous column.
//!
//! The pivots are chosen as faer chooses them (`PivotingStrategy::PartialDiag`): the largest
//! remaining diagonal entry, kept as a 1×1 pivot if it is at least α = (1 + √17)/8 times the
//! largest off-diagonal entry of its row and column in the diagonal block, otherwise the
//! Bunch–Kaufman tests against the row that holds that entry. As in faer, only the diagonal block
//! is searched, and pivots are not delayed to a later supernode. The result is laid out as
//! faer's: each supernode's block column-major in `l_values` with `B`'s diagonal on `L`'s unit
//! diagonal and zeros above it, the 2×2 blocks' off-diagonals in `subdiag` (zero at a 1×1
//! pivot), and the intranode pivoting as a forward and an inverse permutation. The rows below a
//! supernode are numbered before their own supernode's pivoting, so the solves and the inertia
//! count read this factor exactly as they read faer's.
//!
//! Measured on 2026-12-14: 0.84 ms a factorization on the SRHALE reference horizon against
//! faer's 1.6 ms, and 0.97 ms against 2.25 ms on the full model's, for the same pivots (README,
//! "The LBLᵀ factorization as loops"). Two variants were no faster and were not kept: `L_d B_d`
//! kept from each supernode's elimination for all its updates, and the loops compiled for AVX2.
//!
//! **Two threads.** When the analysis's elimination tree splits into two halves of about equal
//! work (`subtrees`; the KKT ordering dissects a long horizon in its middle for this), one half
//! is factored on a second thread (`helper`) while the caller factors the other, and the few
//! supernodes above both come last. Each supernode is computed as on one thread, so the factor
//! is the same to the bit. On the full SRHALE horizon this took the loops from 0.86–1.06 ms to
//! 0.54–0.75 ms a factorization (2026-12-14).
//!
//! Why written here: no crate offers a sparse symmetric-indefinite factorization with an exact
//! inertia that is cheap on many tiny supernodes; faer's is kept (`FaerLdltOptions::faer_factor`)
//! as the reference the tests compare with.

use std::ops::Range;

use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use faer::sparse::linalg::cholesky::{SymbolicCholesky, SymbolicCholeskyRaw};

use super::subtrees::{self, Split};
use crate::helper::Helper;

/// Bunch and Kaufman's α, which bounds the growth of a 1×1 pivot's update (`(1 + √17)/8`).
const ALPHA: f64 = 0.640_388_203_202_208_4;
const NONE: usize = usize::MAX;

/// One earlier supernode's update to a later one: its index, and the range of its row pattern
/// that falls in the later supernode's columns (`first..mid_end`; the rows from `mid_end` on are
/// below them).
#[derive(Debug, Clone, Copy)]
struct Update {
    source: usize,
    first: usize,
    mid_end: usize,
}

/// The left-looking schedule of a supernodal analysis and the factorization's work space.
#[derive(Debug, Default)]
pub(super) struct SupernodalLblt {
    schedule: Schedule,
    /// the supernodes shared out between two threads (`None`: one thread factors them all)
    split: Option<Split>,
    /// the calling thread's work space, and the second thread's
    work: [Work; 2],
    /// the second thread, when there is a split
    helper: Option<Helper>,
}

/// Which earlier supernodes update each supernode.
#[derive(Debug, Default)]
struct Schedule {
    /// `updates[ptr[s]..ptr[s + 1]]`: the supernodes that update supernode `s`, in order.
    ptr: Vec<usize>,
    updates: Vec<Update>,
}

/// One thread's work space.
#[derive(Debug, Default, Clone)]
struct Work {
    /// the matrix's row → its row in the current supernode's block (rows below it only)
    local_row: Vec<usize>,
    /// an update's `L_d B_d`, row-major over the rows it touches
    scaled: Vec<f64>,
    /// an update's rows in the target block
    target_rows: Vec<usize>,
    /// a 2×2 pivot's column entries before they are overwritten by `L`'s
    saved: Vec<f64>,
    /// the intranode pivoting of one supernode
    local_perm: Vec<usize>,
    /// one target column's update before it is placed
    sum: Vec<f64>,
    /// every entry of the supernodes factored since the factorization began is finite
    finite: bool,
}

/// The matrix being factored, in the analysis's order: the lower triangle of its columns.
#[derive(Clone, Copy)]
struct Matrix<'a> {
    col_ptr: &'a [usize],
    row_idx: &'a [usize],
    values: &'a [f64],
}

/// The factor's arrays as raw parts, so that two threads can each write the supernodes of their
/// own subtrees: a supernode's factorization forms slices of its own storage and of the
/// supernodes that update it, and of nothing else.
#[derive(Clone, Copy)]
struct Factor {
    l: *mut f64,
    l_len: usize,
    subdiag: *mut f64,
    perm_fwd: *mut usize,
    perm_inv: *mut usize,
    n: usize,
}

// SAFETY: a `Factor` is shared between the two threads of one factorization only, which write
// the storage of disjoint sets of supernodes (whole subtrees) and read only their own.
unsafe impl Send for Factor {}
unsafe impl Sync for Factor {}

impl Factor {
    fn new(
        l: &mut [f64],
        subdiag: &mut [f64],
        perm_fwd: &mut [usize],
        perm_inv: &mut [usize],
    ) -> Self {
        Self {
            l: l.as_mut_ptr(),
            l_len: l.len(),
            subdiag: subdiag.as_mut_ptr(),
            perm_fwd: perm_fwd.as_mut_ptr(),
            perm_inv: perm_inv.as_mut_ptr(),
            n: subdiag.len(),
        }
    }

    /// # Safety
    /// No other reference to `l[range]` may be live while the slice is (its lifetime is the
    /// caller's to bound).
    unsafe fn l_mut<'f>(self, range: Range<usize>) -> &'f mut [f64] {
        assert!(range.start <= range.end && range.end <= self.l_len);
        unsafe { std::slice::from_raw_parts_mut(self.l.add(range.start), range.len()) }
    }

    /// # Safety
    /// No mutable reference to `l[range]` may be live.
    unsafe fn l<'f>(self, range: Range<usize>) -> &'f [f64] {
        assert!(range.start <= range.end && range.end <= self.l_len);
        unsafe { std::slice::from_raw_parts(self.l.add(range.start), range.len()) }
    }

    /// # Safety
    /// No other reference to these columns' entries may be live.
    unsafe fn columns_mut<'f>(
        self,
        cols: Range<usize>,
    ) -> (&'f mut [f64], &'f mut [usize], &'f mut [usize]) {
        assert!(cols.start <= cols.end && cols.end <= self.n);
        let (at, len) = (cols.start, cols.len());
        unsafe {
            (
                std::slice::from_raw_parts_mut(self.subdiag.add(at), len),
                std::slice::from_raw_parts_mut(self.perm_fwd.add(at), len),
                std::slice::from_raw_parts_mut(self.perm_inv.add(at), len),
            )
        }
    }

    /// # Safety
    /// No mutable reference to `subdiag[cols]` may be live.
    unsafe fn subdiag<'f>(self, cols: Range<usize>) -> &'f [f64] {
        assert!(cols.start <= cols.end && cols.end <= self.n);
        unsafe { std::slice::from_raw_parts(self.subdiag.add(cols.start), cols.len()) }
    }
}

impl SupernodalLblt {
    /// The schedule of `symbolic`; `None` when the analysis is not supernodal. With `threads`
    /// of 2 or more on a machine of two cores or more, independent subtrees are shared out
    /// between two threads when that is estimated to pay ([`subtrees::split`]).
    pub fn new(symbolic: &SymbolicCholesky<usize>, threads: usize) -> Option<Self> {
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            return None;
        };
        let n = sn.nrows();
        let count = sn.n_supernodes();
        let (begin, end) = (sn.supernode_begin(), sn.supernode_end());
        let owner = subtrees::column_owner(sn);
        // each source's pattern is sorted, so the rows of one target are consecutive in it
        let mut found: Vec<(usize, Update)> = Vec::new();
        let (mut max_rows, mut max_cols) = (0usize, 0usize);
        for d in 0..count {
            let pattern = sn.supernode(d).pattern();
            max_rows = max_rows.max(end[d] - begin[d] + pattern.len());
            max_cols = max_cols.max(end[d] - begin[d]);
            let mut i = 0;
            while i < pattern.len() {
                let target = owner[pattern[i]];
                let mut stop = i + 1;
                while stop < pattern.len() && pattern[stop] < end[target] {
                    stop += 1;
                }
                found.push((
                    target,
                    Update {
                        source: d,
                        first: i,
                        mid_end: stop,
                    },
                ));
                i = stop;
            }
        }
        // bucketed by target, each bucket in increasing source (a stable counting sort)
        let mut ptr = vec![0usize; count + 1];
        for (t, _) in &found {
            ptr[t + 1] += 1;
        }
        for s in 0..count {
            ptr[s + 1] += ptr[s];
        }
        let mut next = ptr.clone();
        let mut updates = vec![
            Update {
                source: 0,
                first: 0,
                mid_end: 0,
            };
            found.len()
        ];
        for (t, u) in found {
            updates[next[t]] = u;
            next[t] += 1;
        }
        let work = Work {
            local_row: vec![NONE; n],
            scaled: vec![0.0; max_rows * max_cols],
            target_rows: vec![0; max_rows],
            saved: vec![0.0; 2 * max_cols],
            local_perm: vec![0; max_cols],
            sum: vec![0.0; max_rows],
            finite: true,
        };
        let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
        let split = if threads.min(cores) >= 2 {
            subtrees::split(sn)
        } else {
            None
        };
        let helper = split.as_ref().and_then(|_| Helper::new());
        let split = split.filter(|_| helper.is_some());
        let other = if split.is_some() {
            work.clone()
        } else {
            Work::default()
        };
        Some(Self {
            schedule: Schedule { ptr, updates },
            split,
            work: [work, other],
            helper,
        })
    }

    /// The estimated time of a factorization against one thread's, when it is shared out
    /// between two.
    pub fn estimated_parallel_ratio(&self) -> Option<f64> {
        self.split.as_ref().map(Split::estimated_ratio)
    }

    /// Factors `P A Pᵀ = L B Lᵀ`, `A` given by the lower triangle of its columns (entries above
    /// the diagonal are skipped), into faer's layout (see the module docs), and tells whether
    /// every entry of the factor is finite (each block checked as it is factored). `None` when
    /// `symbolic` is not the supernodal analysis this schedule was built from or the arrays do
    /// not fit it. A zero or tiny pivot is not an error here: it shows in `B`, whose pivots the
    /// caller checks. Shared out between two threads or not, the arithmetic is the same, in the
    /// same order, so the factor is the same to the bit.
    #[allow(clippy::too_many_arguments)]
    pub fn factor(
        &mut self,
        symbolic: &SymbolicCholesky<usize>,
        col_ptr: &[usize],
        row_idx: &[usize],
        values: &[f64],
        l_values: &mut [f64],
        subdiag: &mut [f64],
        perm_fwd: &mut [usize],
        perm_inv: &mut [usize],
    ) -> Option<bool> {
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            return None;
        };
        let n = sn.nrows();
        let count = sn.n_supernodes();
        let fits = self.schedule.ptr.len() == count + 1
            && self.work[0].local_row.len() == n
            && col_ptr.len() == n + 1
            && l_values.len() == sn.len_val()
            && subdiag.len() == n
            && perm_fwd.len() == n
            && perm_inv.len() == n;
        if !fits {
            return None;
        }
        let a = Matrix {
            col_ptr,
            row_idx,
            values,
        };
        let schedule = &self.schedule;
        let [work, other] = &mut self.work;
        work.finite = true;
        other.finite = true;
        let f = Factor::new(l_values, subdiag, perm_fwd, perm_inv);
        let Some(split) = &self.split else {
            for s in 0..count {
                // SAFETY: one thread, one supernode at a time
                unsafe { factor_supernode(sn, schedule, work, a, s, f) };
            }
            return Some(work.finite);
        };
        let run = |work: &mut Work, group: &[usize]| {
            for &s in group {
                // SAFETY: the other thread's supernodes are neither `s` nor any that update it
                // (those are `s`'s descendants, all in this group)
                unsafe { factor_supernode(sn, schedule, work, a, s, f) };
            }
        };
        let helper = self.helper.as_ref()?;
        helper.join(
            || run(other, &split.groups[1]),
            || run(work, &split.groups[0]),
        );
        run(work, &split.top);
        Some(work.finite && other.finite)
    }
}

/// Factors supernode `s`.
///
/// # Safety
/// While it runs, no other thread may read or write supernode `s`'s storage, or write that of
/// the supernodes that update it (its descendants), and the caller holds no reference to any of
/// it.
unsafe fn factor_supernode(
    sn: &SymbolicSupernodalCholesky<usize>,
    schedule: &Schedule,
    work: &mut Work,
    a: Matrix,
    s: usize,
    f: Factor,
) {
    let (begin, end) = (sn.supernode_begin(), sn.supernode_end());
    let cpv = sn.col_ptr_for_val();
    let (s0, s1) = (begin[s], end[s]);
    let size = s1 - s0;
    let pattern = sn.supernode(s).pattern();
    let rows = size + pattern.len();
    // SAFETY: `s`'s own storage, no other reference to it (the contract)
    let block = unsafe { f.l_mut(cpv[s]..cpv[s + 1]) };
    block.fill(0.0);
    for (i, &r) in pattern.iter().enumerate() {
        work.local_row[r] = size + i;
    }
    // the matrix's own entries
    for j in s0..s1 {
        let col = &mut block[(j - s0) * rows..(j - s0 + 1) * rows];
        for q in a.col_ptr[j]..a.col_ptr[j + 1] {
            let i = a.row_idx[q];
            if i < j {
                continue;
            }
            let local = if i < s1 { i - s0 } else { work.local_row[i] };
            col[local] += a.values[q];
        }
    }
    // the earlier supernodes' updates
    for u in &schedule.updates[schedule.ptr[s]..schedule.ptr[s + 1]] {
        let d = u.source;
        let (d0, d1) = (begin[d], end[d]);
        let source_pattern = sn.supernode(d).pattern();
        // SAFETY: a descendant's storage (before `s`'s, disjoint from it), written by no one now
        let source = unsafe {
            Source {
                block: f.l(cpv[d]..cpv[d + 1]),
                size: d1 - d0,
                rows: d1 - d0 + source_pattern.len(),
                subdiag: f.subdiag(d0..d1),
            }
        };
        let touched = &source_pattern[u.first..];
        for (t, &r) in work.target_rows.iter_mut().zip(touched) {
            *t = if r < s1 { r - s0 } else { work.local_row[r] };
        }
        let targets = &work.target_rows[..touched.len()];
        source.scale_rows(u.first, touched.len(), &mut work.scaled);
        // a touched row inside the supernode is its own target column
        for (jj, &c) in targets[..u.mid_end - u.first].iter().enumerate() {
            let col = &mut block[c * rows..(c + 1) * rows];
            source.subtract(u.first, jj, &work.scaled, targets, col, &mut work.sum);
        }
    }
    let perm = &mut work.local_perm[..size];
    // SAFETY: `s`'s own columns (the contract)
    let (sub, fwd, inv) = unsafe { f.columns_mut(s0..s1) };
    eliminate_panel(block, rows, size, sub, perm, &mut work.saved);
    // checked while the block is in cache, on the thread that factored it
    work.finite &= super::all_finite(block);
    for (i, &p) in perm.iter().enumerate() {
        fwd[i] = s0 + p;
        inv[p] = s0 + i;
    }
}

/// An earlier supernode's factored block, as an update reads it.
struct Source<'a> {
    block: &'a [f64],
    size: usize,
    rows: usize,
    subdiag: &'a [f64],
}

impl Source<'_> {
    /// `L_d B_d` for the `count` pattern rows from `first`, column-major into `out` (column `k`
    /// at `out[k * count..]`).
    fn scale_rows(&self, first: usize, count: usize, out: &mut [f64]) {
        let m = self.size;
        let mut k = 0;
        while k < m {
            let col = &self.block[k * self.rows + m + first..][..count];
            let b = self.subdiag[k];
            if b == 0.0 {
                let d = self.block[k * self.rows + k];
                for (o, &l) in out[k * count..(k + 1) * count].iter_mut().zip(col) {
                    *o = l * d;
                }
                k += 1;
            } else {
                let next = &self.block[(k + 1) * self.rows + m + first..][..count];
                let a = self.block[k * self.rows + k];
                let c = self.block[(k + 1) * self.rows + k + 1];
                let (o0, o1) = out[k * count..(k + 2) * count].split_at_mut(count);
                for (((o0, o1), &l0), &l1) in o0.iter_mut().zip(o1).zip(col).zip(next) {
                    *o0 = l0 * a + l1 * b;
                    *o1 = l1 * c + l0 * b;
                }
                k += 2;
            }
        }
    }

    /// Subtracts from one target column (`col`, the source's touched row `jj`) the products of
    /// the touched rows from `jj` on with that row: `col[t_i] -= (L_d B_d)_i · L_d,jj`. The
    /// products are summed over the source's columns into `sum` first, a pass down each column
    /// of `scaled` that vectorizes, and then placed.
    fn subtract(
        &self,
        first: usize,
        jj: usize,
        scaled: &[f64],
        targets: &[usize],
        col: &mut [f64],
        sum: &mut [f64],
    ) {
        let m = self.size;
        let count = targets.len();
        let row = m + first + jj;
        let sum = &mut sum[jj..count];
        sum.fill(0.0);
        let column = |k: usize| &scaled[k * count + jj..(k + 1) * count];
        let coef = |k: usize| self.block[k * self.rows + row];
        // four source columns a pass, so that each pass loads and stores `sum` once for four
        // products
        let mut k = 0;
        while k + 4 <= m {
            let (c0, c1, c2, c3) = (coef(k), coef(k + 1), coef(k + 2), coef(k + 3));
            let w = column(k)
                .iter()
                .zip(column(k + 1))
                .zip(column(k + 2).iter().zip(column(k + 3)));
            for (s, ((&w0, &w1), (&w2, &w3))) in sum.iter_mut().zip(w) {
                *s += (w0 * c0 + w1 * c1) + (w2 * c2 + w3 * c3);
            }
            k += 4;
        }
        if k + 2 <= m {
            let (c0, c1) = (coef(k), coef(k + 1));
            for (s, (&w0, &w1)) in sum.iter_mut().zip(column(k).iter().zip(column(k + 1))) {
                *s += w0 * c0 + w1 * c1;
            }
            k += 2;
        }
        if k < m {
            let c0 = coef(k);
            for (s, &w0) in sum.iter_mut().zip(column(k)) {
                *s += w0 * c0;
            }
        }
        for (&t, &s) in targets[jj..].iter().zip(sum.iter()) {
            col[t] -= s;
        }
    }
}

/// The largest off-diagonal magnitude in row and column `i` of the trailing diagonal block
/// (from `k`, `size` columns, lower triangle of a column-major block of `rows` rows), and where
/// it is; the column below the diagonal wins only when strictly larger, as in faer.
fn offdiag_max(a: &[f64], rows: usize, size: usize, k: usize, i: usize) -> (usize, f64) {
    let (mut col_at, mut col_max) = (NONE, 0.0);
    for (r, &v) in a[i * rows + i + 1..i * rows + size].iter().enumerate() {
        if v.abs() > col_max {
            col_max = v.abs();
            col_at = i + 1 + r;
        }
    }
    let (mut row_at, mut row_max) = (NONE, 0.0);
    for c in k..i {
        let v = a[c * rows + i].abs();
        if v > row_max {
            row_max = v;
            row_at = c;
        }
    }
    if col_max > row_max {
        (col_at, col_max)
    } else {
        (row_at, row_max)
    }
}

/// Swaps indices `p < q` of the panel symmetrically: rows `p` and `q` of the columns before `p`,
/// the diagonal, the entries between, and the whole columns `p` and `q` below `q` (the rows
/// below the diagonal block included).
fn symmetric_swap(a: &mut [f64], rows: usize, p: usize, q: usize) {
    for j in 0..p {
        a.swap(j * rows + p, j * rows + q);
    }
    a.swap(p * rows + p, q * rows + q);
    for i in p + 1..q {
        a.swap(p * rows + i, i * rows + q);
    }
    for i in q + 1..rows {
        a.swap(p * rows + i, q * rows + i);
    }
}

/// Eliminates one supernode's panel in place (`rows × size`, column-major, its diagonal block on
/// top): pivots chosen in the diagonal block, `L` below the diagonal, `B`'s diagonal on it and
/// its 2×2 off-diagonals in `subdiag`, and `perm[i]` the block's column that went to place `i`.
fn eliminate_panel(
    a: &mut [f64],
    rows: usize,
    size: usize,
    subdiag: &mut [f64],
    perm: &mut [usize],
    saved: &mut [f64],
) {
    for (i, p) in perm.iter_mut().enumerate() {
        *p = i;
    }
    let at = |i: usize, j: usize| j * rows + i;
    let mut k = 0;
    while k < size {
        let mut i0 = k;
        let mut best = 0.0;
        for i in k..size {
            if a[at(i, i)].abs() > best {
                best = a[at(i, i)].abs();
                i0 = i;
            }
        }
        let (r, gamma_i) = offdiag_max(a, rows, size, k, i0);
        let mut i1 = NONE;
        let trivial = k + 1 == size || gamma_i == 0.0;
        let two = if trivial || a[at(i0, i0)].abs() >= ALPHA * gamma_i {
            false
        } else {
            i1 = r;
            let (_, gamma_r) = offdiag_max(a, rows, size, k, i1);
            if a[at(i0, i0)].abs() >= (ALPHA * gamma_r) * (gamma_r / gamma_i) {
                false
            } else if a[at(i1, i1)].abs() >= ALPHA * gamma_r {
                i0 = i1;
                false
            } else {
                true
            }
        };
        if two && i0 > i1 {
            std::mem::swap(&mut i0, &mut i1);
        }
        if i0 != k {
            symmetric_swap(a, rows, k, i0);
            perm.swap(k, i0);
        }
        if two && i1 != k + 1 {
            symmetric_swap(a, rows, k + 1, i1);
            perm.swap(k + 1, i1);
        }
        if !two {
            subdiag[k] = 0.0;
            let inv = a[at(k, k)].recip();
            if !trivial {
                for j in k + 1..size {
                    let f = a[at(j, k)] * inv;
                    if f != 0.0 {
                        let (left, right) = a.split_at_mut(j * rows);
                        let pivot_col = &left[k * rows + j..k * rows + rows];
                        for (x, &l) in right[j..rows].iter_mut().zip(pivot_col) {
                            *x -= l * f;
                        }
                    }
                }
            }
            for x in &mut a[at(k + 1, k)..at(rows, k)] {
                *x *= inv;
            }
            k += 1;
        } else {
            let (a00, a11, b) = (a[at(k, k)], a[at(k + 1, k + 1)], a[at(k + 1, k)]);
            subdiag[k] = b;
            subdiag[k + 1] = 0.0;
            a[at(k + 1, k)] = 0.0;
            // L's two columns, [x0 x1] B⁻¹, with B scaled by its off-diagonal as in the solve
            let rb = b.recip();
            let (d11, d22) = (a00 * rb, a11 * rb);
            let denom = (d11 * d22 - 1.0).recip();
            for i in k + 2..rows {
                let (x0, x1) = (a[at(i, k)], a[at(i, k + 1)]);
                if i < size {
                    saved[2 * (i - k - 2)] = x0;
                    saved[2 * (i - k - 2) + 1] = x1;
                }
                let (y0, y1) = (x0 * rb, x1 * rb);
                a[at(i, k)] = (d22 * y0 - y1) * denom;
                a[at(i, k + 1)] = (d11 * y1 - y0) * denom;
            }
            for j in k + 2..size {
                let (c0, c1) = (saved[2 * (j - k - 2)], saved[2 * (j - k - 2) + 1]);
                if c0 == 0.0 && c1 == 0.0 {
                    continue;
                }
                let (left, right) = a.split_at_mut(j * rows);
                let l0 = &left[k * rows + j..k * rows + rows];
                let l1 = &left[(k + 1) * rows + j..(k + 1) * rows + rows];
                for ((x, &p0), &p1) in right[j..rows].iter_mut().zip(l0).zip(l1) {
                    *x -= p0 * c0 + p1 * c1;
                }
            }
            k += 2;
        }
    }
}
