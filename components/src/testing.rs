//! Helpers for the components' tests: AD partials and Hessians against central differences, and reference
//! tables kept as CSV data.

use solstice_engine::prelude::*;

/// Every declared partial of an explicit discipline at `x` against a central difference, to
/// `tol` relative (absolute below 1). The step is `1e-6·|x|` (1e-7 at zero), so that inputs of
/// small magnitude (a viscosity of 1e-5 Pa·s) are not stepped across their own size.
pub fn fd_check(d: &mut dyn Discipline, x: &[f64], tol: f64) {
    let m = d.io().output_len();
    let mut jac = vec![0.0; d.pattern().nnz()];
    d.linearize(x, &[], &mut jac).unwrap();
    let p = d.pattern().clone();
    for (nz, &ad) in jac.iter().enumerate() {
        let (i, j) = (p.rows[nz], p.cols[nz]);
        let h = if x[j] == 0.0 { 1e-7 } else { 1e-6 * x[j].abs() };
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] += h;
        xm[j] -= h;
        let (mut fp, mut fm) = (vec![0.0; m], vec![0.0; m]);
        d.solve(&xp, &mut fp).unwrap();
        d.solve(&xm, &mut fm).unwrap();
        let fd = (fp[i] - fm[i]) / (2.0 * h);
        // the difference quotient's own rounding: a few ulps of the output over h
        let noise = 10.0 * f64::EPSILON * fp[i].abs().max(fm[i].abs()) / h;
        assert!(
            (ad - fd).abs() <= tol * fd.abs().max(1.0) + noise,
            "d out[{i}] / d in[{j}] at {:?}: AD {ad} vs FD {fd}",
            x[j]
        );
    }
}

/// The weighted Hessian `Σᵢ wᵢ ∇²yᵢ` of an explicit discipline at `x` against central
/// differences of its AD Jacobian's weighted rows, entry by entry of its Hessian pattern, to
/// `tol` relative (absolute below 1), with the same steps as [`fd_check`].
pub fn fd_hessian_check(d: &mut dyn Discipline, x: &[f64], w: &[f64], tol: f64) {
    let hp = d.hessian_pattern().expect("second derivatives").clone();
    assert!(hp.nnz() > 0, "no second derivatives to check");
    let mut hv = vec![0.0; hp.nnz()];
    d.weighted_hessian(x, &[], w, &mut hv).unwrap();
    let p = d.pattern().clone();
    let gradient = |d: &mut dyn Discipline, x: &[f64], col: usize| {
        let mut jac = vec![0.0; p.nnz()];
        d.linearize(x, &[], &mut jac).unwrap();
        (0..p.nnz())
            .filter(|&nz| p.cols[nz] == col)
            .map(|nz| w[p.rows[nz]] * jac[nz])
            .sum::<f64>()
    };
    for (k, (&r, &c)) in hp.rows.iter().zip(&hp.cols).enumerate() {
        let h = if x[c] == 0.0 { 1e-7 } else { 1e-6 * x[c].abs() };
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[c] += h;
        xm[c] -= h;
        let fd = (gradient(d, &xp, r) - gradient(d, &xm, r)) / (2.0 * h);
        assert!(
            (hv[k] - fd).abs() <= tol * fd.abs().max(1.0),
            "d² / d in[{r}] d in[{c}]: AD {} vs FD {fd}",
            hv[k]
        );
    }
}

/// A CSV table with a header row.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    /// Parses comma-separated text; lines starting with `#` are comments.
    pub fn parse(text: &str) -> Self {
        let mut lines = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'));
        let header = lines
            .next()
            .expect("a header")
            .split(',')
            .map(|s| s.trim().to_string())
            .collect();
        let rows = lines
            .map(|l| {
                l.split(',')
                    .map(|v| v.trim().parse().expect("numbers"))
                    .collect()
            })
            .collect();
        Self { header, rows }
    }

    /// One column by name.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let k = self
            .header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column `{name}` in {:?}", self.header));
        self.rows.iter().map(|r| r[k]).collect()
    }
}
