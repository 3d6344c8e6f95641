//! The backend against dense Bunch–Kaufman on small KKT matrices with known inertia.

use super::{FactorKind, FaerLdlt, FaerLdltOptions, OrderingKind, RefusedMatrix};
use crate::test_random::Lcg;
use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
use faer::{Mat, Side};
use pounce_linsol::{ESymSolverStatus, SparseSymLinearSolverInterface, TSymLinearSolver};

/// Dense symmetric matrix -> CSR-0 upper (= CSC lower) arrays, keeping the
/// full diagonal (as pounce's KKT always does).
fn to_csr_upper(a: &Mat<f64>) -> (Vec<i32>, Vec<i32>, Vec<f64>) {
    let n = a.nrows();
    let mut ia = vec![0i32];
    let mut ja = Vec::new();
    let mut v = Vec::new();
    for i in 0..n {
        for j in i..n {
            if i == j || a[(i, j)] != 0.0 {
                ja.push(j as i32);
                v.push(a[(i, j)]);
            }
        }
        ia.push(ja.len() as i32);
    }
    (ia, ja, v)
}

fn dense_inertia_neg(a: &Mat<f64>) -> usize {
    let f = a.lblt(Side::Lower);
    let d = f.B_diag();
    let s = f.B_subdiag();
    let n = a.nrows();
    let mut neg = 0;
    let mut i = 0;
    while i < n {
        if i + 1 < n && s[i] != 0.0 {
            let det = d[i] * d[i + 1] - s[i] * s[i];
            if det < 0.0 {
                neg += 1
            } else if d[i] + d[i + 1] < 0.0 {
                neg += 2
            }
            i += 2;
        } else {
            if d[i] < 0.0 {
                neg += 1
            }
            i += 1;
        }
    }
    neg
}

fn matvec(a: &Mat<f64>, x: &[f64]) -> Vec<f64> {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| a[(i, j)] * x[j]).sum())
        .collect()
}

/// Factor + solve through the trait, the inertia checked against `n_neg` when `check`; returns
/// the status, the backend and the solution.
fn factor_and_solve(
    a: &Mat<f64>,
    b: &[f64],
    n_neg: i32,
    check: bool,
    opts: FaerLdltOptions,
) -> (ESymSolverStatus, FaerLdlt, Vec<f64>) {
    let (ia, ja, v) = to_csr_upper(a);
    let mut s = FaerLdlt::new(opts);
    assert_eq!(
        s.initialize_structure(a.nrows() as i32, ja.len() as i32, &ia, &ja),
        ESymSolverStatus::Success
    );
    s.values_array_mut().copy_from_slice(&v);
    let mut x = b.to_vec();
    let st = s.multi_solve(true, &ia, &ja, 1, &mut x, check, n_neg);
    (st, s, x)
}

/// Factor + solve once without refinement (the raw factor's solution), asserting success and
/// that the inertia is `neg` (the matrix's own, from a dense factorization); `label` names the
/// case in a failure. The pairing ordering keeps the structural split `n_neg`.
fn unrefined(
    a: &Mat<f64>,
    b: &[f64],
    n_neg: usize,
    neg: i32,
    opts: FaerLdltOptions,
    label: &str,
) -> (FaerLdlt, Vec<f64>) {
    let o = FaerLdltOptions {
        max_refine: 0,
        accept_tol: f64::INFINITY,
        ..opts
    };
    let (st, s, x) = factor_and_solve(a, b, n_neg as i32, false, o);
    assert_eq!(st, ESymSolverStatus::Success, "{label}");
    assert_eq!(s.number_of_neg_evals(), neg, "{label}");
    (s, x)
}

/// Factor + solve through the trait, return (status, neg, solution).
fn solve(
    a: &Mat<f64>,
    b: &[f64],
    n_neg: i32,
    opts: FaerLdltOptions,
) -> (ESymSolverStatus, i32, Vec<f64>) {
    let (st, s, x) = factor_and_solve(a, b, n_neg, true, opts);
    (st, s.number_of_neg_evals(), x)
}

fn rel_err(x: &[f64], y: &[f64]) -> f64 {
    let d = x
        .iter()
        .zip(y)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let s = y.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    d / s.max(1e-300)
}

/// The unpivoted LDLᵀ on every ordering and factor kind, and the pivoting LBLᵀ (always
/// supernodal) on the KKT pair ordering. LBLᵀ under plain AMD is left out on purpose: AMD can
/// give a multiplier row a supernode of its own, whose zero diagonal no pivoting within the
/// supernode can repair (it is reported `Singular`, and the optimizer falls back to FERAL).
fn all_variants() -> Vec<FaerLdltOptions> {
    let mut v = Vec::new();
    for ordering in [OrderingKind::KktPairs, OrderingKind::Amd] {
        for factor in [FactorKind::Simplicial, FactorKind::Supernodal] {
            v.push(FaerLdltOptions {
                ordering,
                factor,
                pivoting: false,
                ..Default::default()
            });
        }
    }
    v.push(FaerLdltOptions {
        ordering: OrderingKind::KktPairs,
        ..Default::default()
    });
    v
}

#[test]
fn lblt_under_plain_amd_reports_a_lone_zero_pivot_as_singular() {
    let (n, m) = (30, 10);
    let a = random_kkt(n, m, 7, 0.0);
    let b = vec![1.0; n + m];
    let o = FaerLdltOptions {
        ordering: OrderingKind::Amd,
        ..Default::default()
    };
    assert_eq!(solve(&a, &b, m as i32, o).0, ESymSolverStatus::Singular);
}

/// The matrix that the LBLᵀ refuses under plain AMD is factored by FERAL in its place when
/// `feral_fallback` is on: the inertia is the dense factorization's, the solution solves the
/// system, and the solves until the next matrix use FERAL's factor.
#[test]
fn a_refused_matrix_is_factored_by_feral_in_its_place() {
    let (n, m) = (30, 10);
    let a = random_kkt(n, m, 7, 0.0);
    let b: Vec<f64> = (0..n + m).map(|i| 1.0 + 0.1 * i as f64).collect();
    let o = FaerLdltOptions {
        ordering: OrderingKind::Amd,
        refused: RefusedMatrix::Feral,
        ..Default::default()
    };
    let (st, mut s, x) = factor_and_solve(&a, &b, m as i32, false, o);
    assert_eq!(st, ESymSolverStatus::Success);
    assert_eq!(s.number_of_neg_evals() as usize, dense_inertia_neg(&a));
    assert!(rel_err(&matvec(&a, &x), &b) < 1e-10);
    assert_eq!((s.local.singular, s.local.feral_factorizations), (1, 1));
    let (ia, ja, _) = to_csr_upper(&a);
    let mut again = b.clone();
    let st = s.multi_solve(false, &ia, &ja, 1, &mut again, false, 0);
    assert_eq!(st, ESymSolverStatus::Success);
    assert!(rel_err(&again, &x) < 1e-12);
    // the next matrix is the LBLᵀ's to refuse again
    s.values_array_mut().copy_from_slice(&to_csr_upper(&a).2);
    let mut third = b.clone();
    s.multi_solve(true, &ia, &ja, 1, &mut third, false, 0);
    assert_eq!((s.local.singular, s.local.feral_factorizations), (2, 2));
}

#[test]
fn saddle_2x2() {
    let a = Mat::from_fn(2, 2, |i, j| [[2.0, 1.0], [1.0, 0.0]][i][j]);
    for o in all_variants() {
        let (st, neg, x) = solve(&a, &[3.0, 1.0], 1, o.clone());
        assert_eq!(st, ESymSolverStatus::Success);
        assert_eq!(neg, 1);
        assert!(rel_err(&x, &[1.0, 1.0]) < 1e-14, "{x:?}");
        assert_eq!(
            solve(&a, &[3.0, 1.0], 0, o.clone()).0,
            ESymSolverStatus::WrongInertia
        );
        assert_eq!(
            solve(&a, &[3.0, 1.0], 2, o).0,
            ESymSolverStatus::WrongInertia
        );
    }
}

#[test]
fn zero_diagonal_saddle_needs_regularized_pivot() {
    // [[0,1],[1,0]]: every ordering meets an exactly zero first pivot
    let a = Mat::from_fn(2, 2, |i, j| if i != j { 1.0 } else { 0.0 });
    for o in all_variants() {
        let (st, neg, x) = solve(&a, &[2.0, 5.0], 1, o);
        assert_eq!(st, ESymSolverStatus::Success);
        assert_eq!(neg, 1);
        assert!(rel_err(&x, &[5.0, 2.0]) < 1e-12, "{x:?}");
    }
}

fn random_kkt(n: usize, m: usize, seed: u64, shift: f64) -> Mat<f64> {
    let mut r = Lcg(seed);
    let g = Mat::from_fn(n, n, |_, _| r.next());
    // H = G Gᵀ/n + I - shift·I  (SPD when shift = 0)
    let mut h = Mat::<f64>::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let mut s = 0.0;
            for k in 0..n {
                s += g[(i, k)] * g[(j, k)];
            }
            h[(i, j)] = s / n as f64 + if i == j { 1.0 - shift } else { 0.0 };
        }
    }
    let mut a = Mat::<f64>::zeros(n + m, n + m);
    for i in 0..n {
        for j in 0..n {
            a[(i, j)] = h[(i, j)];
        }
    }
    for i in 0..m {
        for j in 0..n {
            // sparse-ish full-rank J: diagonal-dominant band
            let v = if j == i {
                2.0 + r.next().abs()
            } else if j == i + 1 || j + 3 == i + 5 {
                r.next()
            } else {
                0.0
            };
            a[(n + i, j)] = v;
            a[(j, n + i)] = v;
        }
    }
    a
}

#[test]
fn spd_h_full_rank_j() {
    let (n, m) = (30, 10);
    let a = random_kkt(n, m, 7, 0.0);
    let x_true: Vec<f64> = (0..n + m).map(|i| (i as f64 * 0.37).sin()).collect();
    let b = matvec(&a, &x_true);
    assert_eq!(dense_inertia_neg(&a), m);
    for o in all_variants() {
        let (st, neg, x) = solve(&a, &b, m as i32, o.clone());
        assert_eq!(st, ESymSolverStatus::Success);
        assert_eq!(neg, m as i32);
        assert!(rel_err(&x, &x_true) < 1e-12, "err {}", rel_err(&x, &x_true));
        assert_eq!(
            solve(&a, &b, m as i32 - 1, o.clone()).0,
            ESymSolverStatus::WrongInertia
        );
        assert_eq!(
            solve(&a, &b, m as i32 + 1, o).0,
            ESymSolverStatus::WrongInertia
        );
    }
}

#[test]
fn indefinite_h_inertia_matches_dense_bunch_kaufman() {
    let (n, m) = (40, 12);
    for seed in 1..6 {
        let a = random_kkt(n, m, seed, 2.5);
        let expected = dense_inertia_neg(&a);
        assert!(
            expected > m,
            "test matrix should have extra negative eigenvalues"
        );
        let x_true: Vec<f64> = (0..n + m).map(|i| (i as f64 * 0.11).cos()).collect();
        let b = matvec(&a, &x_true);
        for o in all_variants() {
            // asked with the IPOPT target m: wrong inertia, true count reported
            let (st, neg, _) = solve(&a, &b, m as i32, o.clone());
            assert_eq!(st, ESymSolverStatus::WrongInertia);
            assert_eq!(neg as usize, expected);
            // asked with the true count: solved
            let (st, _, x) = solve(&a, &b, expected as i32, o);
            assert_eq!(st, ESymSolverStatus::Success);
            assert!(rel_err(&x, &x_true) < 1e-10, "err {}", rel_err(&x, &x_true));
        }
    }
}

#[test]
fn rank_deficient_j_is_singular() {
    // [[I, Jᵀ],[J, 0]] with two identical rows of J, inconsistent rhs
    let n = 4;
    let mut a = Mat::<f64>::zeros(n + 2, n + 2);
    for i in 0..n {
        a[(i, i)] = 1.0;
    }
    for r in 0..2 {
        for j in 0..n {
            a[(n + r, j)] = 1.0;
            a[(j, n + r)] = 1.0;
        }
    }
    let b = vec![0.0, 0.0, 0.0, 0.0, 1.0, -1.0];
    // pounce treats `Singular` and `WrongInertia` with too few negative
    // eigenvalues alike (perturb δc): either is a correct answer here.
    for o in all_variants() {
        let (st, neg, _) = solve(&a, &b, 2, o);
        assert!(
            st == ESymSolverStatus::Singular || (st == ESymSolverStatus::WrongInertia && neg < 2),
            "{st:?} neg={neg}"
        );
    }
}

#[test]
fn through_pounce_triplet_driver_with_duplicates() {
    // pounce's TSymLinearSolver converts lower 1-based triplets (with
    // duplicates, summed) into our CSR-0 upper layout.
    // K = [[4, 1, 1],[1, 3, 0],[1, 0, 0]] given as triplets with the (1,1)
    // entry split in two and the (3,1) entry split in two.
    let airn = vec![1, 1, 2, 2, 3, 3, 3, 3];
    let ajcn = vec![1, 1, 1, 2, 1, 1, 2, 3];
    let vals = vec![3.0, 1.0, 1.0, 3.0, 0.25, 0.75, 0.0, 0.0];
    let mut drv = TSymLinearSolver::new(Box::new(FaerLdlt::new(Default::default())), None, true);
    assert_eq!(
        drv.initialize_structure(3, &airn, &ajcn),
        ESymSolverStatus::Success
    );
    let x_true = [1.0, -2.0, 0.5];
    let k = [[4.0, 1.0, 1.0], [1.0, 3.0, 0.0], [1.0, 0.0, 0.0]];
    let mut rhs: Vec<f64> = (0..3)
        .map(|i| (0..3).map(|j| k[i][j] * x_true[j]).sum())
        .collect();
    assert_eq!(
        drv.multi_solve(&vals, true, 1, &mut rhs, true, 1),
        ESymSolverStatus::Success
    );
    assert!(rel_err(&rhs, &x_true) < 1e-14, "{rhs:?}");
    // two right-hand sides, column by column, plus a resolve
    let mut rhs2: Vec<f64> = vec![4.0, 1.0, 1.0, 1.0, 3.0, 0.0];
    assert_eq!(
        drv.multi_solve(&vals, false, 2, &mut rhs2, false, 0),
        ESymSolverStatus::Success
    );
    assert!(
        rel_err(&rhs2, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0]) < 1e-14,
        "{rhs2:?}"
    );
}

#[test]
fn bad_structure_is_fatal_not_panic() {
    let mut s = FaerLdlt::new(Default::default());
    // column index below the row (not upper triangle)
    let st = s.initialize_structure(2, 2, &[0, 1, 2], &[0, 0]);
    assert_eq!(st, ESymSolverStatus::FatalError);
    let mut rhs = vec![1.0, 1.0];
    assert_eq!(
        s.multi_solve(true, &[], &[], 1, &mut rhs, true, 1),
        ESymSolverStatus::FatalError
    );
    // non-finite value
    let mut s = FaerLdlt::new(Default::default());
    assert_eq!(
        s.initialize_structure(1, 1, &[0, 1], &[0]),
        ESymSolverStatus::Success
    );
    s.values_array_mut()[0] = f64::NAN;
    let mut rhs = vec![1.0];
    assert_eq!(
        s.multi_solve(true, &[], &[], 1, &mut rhs, false, 0),
        ESymSolverStatus::FatalError
    );
}

/// `skip_unperturbed_trials`: after a new system's first factorization had the wrong inertia,
/// the next new system's first trial is reported wrong without factoring; a retry of the same
/// system (only the diagonal changed) is factored; after the allowed skips a probe is factored
/// again. The system is x ∈ R², one constraint x₀ = 0: `[[H, Jᵀ], [J, 0]]` with H = −I has
/// two negative eigenvalues where one (the constraint's) is asked for, and H = +I the right
/// inertia.
#[test]
fn unperturbed_trials_after_a_wrong_inertia_are_skipped_then_probed() {
    let mut a = Mat::<f64>::zeros(3, 3);
    for (i, j, v) in [(0, 0, -1.0), (1, 1, -1.0), (0, 2, 1.0), (2, 0, 1.0)] {
        a[(i, j)] = v;
    }
    let (ia, ja, v) = to_csr_upper(&a);
    // the upper triangle row by row: (0,0), (0,2), (1,1), (2,2)
    assert_eq!(ja, [0, 2, 1, 2]);
    let run = |skips: usize| {
        let mut s = FaerLdlt::new(FaerLdltOptions {
            skip_unperturbed_trials: skips,
            ..Default::default()
        });
        assert_eq!(
            s.initialize_structure(3, 4, &ia, &ja),
            ESymSolverStatus::Success
        );
        let mut outcomes = Vec::new();
        // (Jacobian entry, Hessian diagonal): a new system at −I, then its retry at +I
        for (jac, h) in [
            (1.0, -1.0),
            (1.0, 1.0),
            (2.0, -1.0),
            (2.0, 1.0),
            (3.0, -1.0),
            (3.0, 1.0),
        ] {
            let vals = s.values_array_mut();
            vals.copy_from_slice(&v);
            vals[0] = h;
            vals[1] = jac;
            vals[2] = h;
            let mut x = vec![1.0, 0.0, 0.0];
            let st = s.multi_solve(true, &ia, &ja, 1, &mut x, true, 1);
            outcomes.push((st, s.local.factorizations, s.local.skipped_trials));
        }
        outcomes
    };
    use ESymSolverStatus::{Success, WrongInertia};
    // IPOPT's behaviour: every trial factored
    assert_eq!(
        run(0),
        [
            (WrongInertia, 1, 0),
            (Success, 2, 0),
            (WrongInertia, 3, 0),
            (Success, 4, 0),
            (WrongInertia, 5, 0),
            (Success, 6, 0),
        ]
    );
    // one skip: the second system's trial is not factored, the third's is (a probe)
    assert_eq!(
        run(1),
        [
            (WrongInertia, 1, 0),
            (Success, 2, 0),
            (WrongInertia, 2, 1),
            (Success, 3, 1),
            (WrongInertia, 4, 1),
            (Success, 5, 1),
        ]
    );
    // more skips than systems: only the first trial is factored
    assert_eq!(run(5)[4], (WrongInertia, 3, 2));
}

#[test]
fn all_finite_finds_any_infinite_or_nan_value() {
    let mut v = vec![
        0.0,
        -0.0,
        1.0,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        5e-324,
        -3.5,
    ];
    assert!(super::all_finite(&v));
    assert!(super::all_finite(&[]));
    for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -f64::NAN] {
        for at in [0, 3, 7] {
            let keep = v[at];
            v[at] = bad;
            assert!(!super::all_finite(&v), "{bad} at {at}");
            v[at] = keep;
        }
    }
}

/// A KKT matrix with a collocation's chain structure: `blocks` groups of three variables with
/// an indefinite Hessian block each (coupled to the next group by one entry) and two
/// constraints a group on it and the next one, so the factor has many small supernodes,
/// rows below them, and 2×2 pivots.
fn chain_kkt(blocks: usize, seed: u64) -> (Mat<f64>, usize) {
    let mut r = Lcg(seed);
    let (nx, nc) = (3 * blocks, 2 * blocks);
    let mut a = Mat::<f64>::zeros(nx + nc, nx + nc);
    for k in 0..blocks {
        for i in 0..3 {
            for j in 0..=i {
                let v = r.next() + if i == j { 0.3 } else { 0.0 };
                a[(3 * k + i, 3 * k + j)] = v;
                a[(3 * k + j, 3 * k + i)] = v;
            }
        }
        if k + 1 < blocks {
            let v = r.next();
            a[(3 * k + 2, 3 * k + 3)] = v;
            a[(3 * k + 3, 3 * k + 2)] = v;
        }
        for c in 0..2 {
            let row = nx + 2 * k + c;
            let cols = (3 * k..(3 * k + 5).min(nx)).collect::<Vec<_>>();
            for (q, &j) in cols.iter().enumerate() {
                let v = if q == c {
                    2.0 + r.next().abs()
                } else {
                    0.5 * r.next()
                };
                a[(row, j)] = v;
                a[(j, row)] = v;
            }
        }
    }
    (a, nc)
}

/// The LBLᵀ solve as plain loops (`supernodal_solve`) against faer's own solve with the same
/// factor, without refinement, on chain-structured indefinite KKT matrices: the same solution
/// to rounding, and the true one once refined.
#[test]
fn the_loop_solve_matches_faers_on_chain_kkt_matrices() {
    let mut pivots_2x2 = 0;
    for seed in 1..8 {
        let (a, m) = chain_kkt(80, seed);
        let n = a.nrows();
        let neg = dense_inertia_neg(&a) as i32;
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.23).sin() + 0.5).collect();
        let b = matvec(&a, &x_true);
        let raw = |faer_solve: bool| {
            let o = FaerLdltOptions {
                faer_solve,
                ..Default::default()
            };
            let (s, x) = unrefined(&a, &b, m, neg, o, &format!("seed {seed}"));
            let two_by_two = s.subdiag.iter().filter(|&&d| d != 0.0).count();
            let supernodes = match s.symbolic.as_ref().map(|f| f.raw()) {
                Some(SymbolicCholeskyRaw::Supernodal(sn)) => sn.n_supernodes(),
                _ => 0,
            };
            (x, two_by_two, supernodes)
        };
        let (ours, two_by_two, supernodes) = raw(false);
        let (theirs, _, _) = raw(true);
        pivots_2x2 += two_by_two;
        assert!(supernodes >= 10, "seed {seed}: {supernodes} supernodes");
        let err = rel_err(&ours, &theirs);
        // measured 2e-15 to 3e-13
        assert!(err < 1e-11, "seed {seed}: {err} (m = {m})");
        let (st, _, refined) =
            factor_and_solve(&a, &b, m as i32, false, FaerLdltOptions::default());
        assert_eq!(st, ESymSolverStatus::Success);
        assert!(rel_err(&refined, &x_true) < 1e-9, "seed {seed}");
    }
    assert!(pivots_2x2 > 0, "no 2×2 pivot was tested");
}

/// The LBLᵀ factorization as plain loops (`supernodal_factor`) against faer's on the same
/// analysis: the same pivots and 2×2 blocks, the same factor to rounding, and the same inertia,
/// on chain-structured indefinite KKT matrices and on random ones with a dense Hessian block.
#[test]
fn the_loop_factorization_matches_faers() {
    let mut cases: Vec<(Mat<f64>, usize)> = (1..8).map(|seed| chain_kkt(60, seed)).collect();
    for seed in 0..6 {
        let (n, m) = (12 + 3 * seed as usize, 5 + seed as usize);
        cases.push((random_kkt(n, m, 40 + seed, -0.5), m));
    }
    let (mut pivots_2x2, mut supernodes_wide) = (0, 0);
    for (case, (a, m)) in cases.iter().enumerate() {
        let n = a.nrows();
        let neg = dense_inertia_neg(a) as i32;
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos() - 0.2).collect();
        let b = matvec(a, &x_true);
        let run = |faer_factor: bool| {
            let o = FaerLdltOptions {
                faer_factor,
                ..Default::default()
            };
            unrefined(a, &b, *m, neg, o, &format!("case {case}"))
        };
        let (ours, x_ours) = run(false);
        let (theirs, x_theirs) = run(true);
        assert_eq!(ours.pivot_fwd, theirs.pivot_fwd, "case {case}: pivots");
        for (p, q) in ours.subdiag.iter().zip(&theirs.subdiag) {
            assert_eq!(*p == 0.0, *q == 0.0, "case {case}: pivot sizes");
        }
        pivots_2x2 += ours.subdiag.iter().filter(|&&d| d != 0.0).count();
        if let Some(SymbolicCholeskyRaw::Supernodal(sn)) = ours.symbolic.as_ref().map(|f| f.raw()) {
            let (b, e) = (sn.supernode_begin(), sn.supernode_end());
            supernodes_wide += (0..sn.n_supernodes()).filter(|&s| e[s] - b[s] >= 3).count();
        }
        let scale = theirs.l_values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = ours
            .l_values
            .iter()
            .zip(&theirs.l_values)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        // measured 2e-18 to 2e-14 of the largest entry, the solutions 1e-16 to 5e-14 apart
        assert!(
            diff <= 1e-11 * scale,
            "case {case}: L differs by {diff} (scale {scale})"
        );
        let err = rel_err(&x_ours, &x_theirs);
        assert!(err < 1e-10, "case {case}: solutions {err} apart");
        assert!(rel_err(&x_ours, &x_true) < 1e-7, "case {case}");
    }
    assert!(pivots_2x2 > 50, "{pivots_2x2} 2×2 pivots tested");
    assert!(supernodes_wide > 0, "no supernode of three or more columns");
}

/// A pivot whose row and column are zero in the rest of its diagonal block leaves nothing to
/// eliminate. Its entry of the 2×2 blocks' off-diagonals must still be cleared: here the same
/// backend first factors a matrix with 2×2 pivots there, then one with such a pivot, and the
/// second's inertia and solution must be its own, with faer's factorization and with the loops.
#[test]
fn a_pivot_with_nothing_to_eliminate_clears_the_last_factors_block() {
    // zero diagonal, so that Bunch–Kaufman takes two 2×2 pivots
    let first = Mat::from_fn(4, 4, |i, j| match (i.min(j), i.max(j)) {
        _ if i == j => 0.0,
        (0, 1) | (2, 3) => 1.0,
        (0, 2) => 0.5,
        (0, 3) => 0.2,
        (1, 2) => 0.3,
        _ => 0.4,
    });
    let mut second = first.clone();
    second[(0, 0)] = 5.0;
    for k in 1..4 {
        second[(0, k)] = 0.0;
        second[(k, 0)] = 0.0;
    }
    let (ia, ja, v1) = to_csr_upper(&first);
    // the second matrix's values in the first's pattern, zeros kept
    let mut v2 = Vec::new();
    for i in 0..4 {
        for p in ia[i] as usize..ia[i + 1] as usize {
            v2.push(second[(i, ja[p] as usize)]);
        }
    }
    let x_true = [1.0, -2.0, 0.5, 3.0];
    let b = matvec(&second, &x_true);
    for faer_factor in [false, true] {
        let mut s = FaerLdlt::new(FaerLdltOptions {
            faer_factor,
            ..Default::default()
        });
        assert_eq!(
            s.initialize_structure(4, ja.len() as i32, &ia, &ja),
            ESymSolverStatus::Success
        );
        s.values_array_mut().copy_from_slice(&v1);
        let mut x = vec![1.0; 4];
        assert_eq!(
            s.multi_solve(true, &ia, &ja, 1, &mut x, false, 0),
            ESymSolverStatus::Success
        );
        assert!(
            s.subdiag.iter().any(|&d| d != 0.0),
            "the first has a 2×2 pivot"
        );
        s.values_array_mut().copy_from_slice(&v2);
        let mut x = b.clone();
        let st = s.multi_solve(true, &ia, &ja, 1, &mut x, false, 0);
        assert_eq!(st, ESymSolverStatus::Success, "faer_factor {faer_factor}");
        assert_eq!(
            s.number_of_neg_evals() as usize,
            dense_inertia_neg(&second),
            "faer_factor {faer_factor}"
        );
        assert!(
            rel_err(&x, &x_true) < 1e-12,
            "faer_factor {faer_factor}: {x:?}"
        );
    }
}

/// A long chain, dissected into two sides and factored on two threads, gives the factor that one
/// thread gives, to the bit (the same operations in the same order on each supernode), and its
/// solution.
#[test]
fn two_threads_factor_to_the_same_bits_as_one() {
    for seed in 1..4 {
        let (a, m) = chain_kkt(300, seed);
        let n = a.nrows();
        let neg = dense_inertia_neg(&a) as i32;
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).cos() - 0.2).collect();
        let b = matvec(&a, &x_true);
        let run = |threads: usize| {
            let o = FaerLdltOptions {
                threads,
                ..Default::default()
            };
            unrefined(
                &a,
                &b,
                m,
                neg,
                o,
                &format!("seed {seed}, {threads} threads"),
            )
        };
        let (one, x_one) = run(1);
        let (two, x_two) = run(2);
        assert!(one
            .lblt
            .as_ref()
            .unwrap()
            .estimated_parallel_ratio()
            .is_none());
        let ratio = two.lblt.as_ref().unwrap().estimated_parallel_ratio();
        // the two sides of a chain's middle are about equal
        assert!(ratio.is_some_and(|r| r < 0.6), "seed {seed}: {ratio:?}");
        assert_eq!(one.pivot_fwd, two.pivot_fwd, "seed {seed}");
        assert!(one.l_values == two.l_values, "seed {seed}: L differs");
        assert!(one.subdiag == two.subdiag, "seed {seed}: B differs");
        assert!(x_one == x_two, "seed {seed}: solutions differ");
        assert!(rel_err(&x_two, &x_true) < 1e-7, "seed {seed}");
    }
}
