//! The bridge from the engine's [`Nlp`] to pounce's IPOPT-style `TNLP`.
//!
//! pounce takes its problem as `Rc<RefCell<dyn TNLP>>`, which must be `'static`, while the
//! engine's problems borrow the model they evaluate. The bridge therefore holds the problem and
//! the observer as raw pointers whose lifetimes are erased, valid only for the duration of one
//! solve: [`Bridge::detach`] clears them as soon as pounce returns, and every callback checks
//! them, so a handle pounce might keep can never reach a dangling problem.
//!
//! IPOPT's user scaling multiplies the variables and has no offset, so a problem's `x_adder`
//! (OpenMDAO's `adder`, `−ref0`) is applied here: pounce's variables are `x + adder`, and every
//! callback shifts them back. The optimizer then sees `(x + adder)·scaler`, as OpenMDAO's
//! drivers do, which matters to an interior point: its bound push and relaxation are relative
//! to the scaled bounds' magnitude.
//!
//! A constraint's `g_adder` (`−ref0`) is applied here the same way: pounce's constraint values
//! and bounds are `g + adder`, and the values it reports are shifted back. The Jacobian and the
//! Hessian do not change. What changes is where an inequality's slack starts: IPOPT pushes it
//! off its bound by 1 % of the bound's size (at least 0.01), so `g ≤ 9` and `g − 9 ≤ 0` start
//! it 0.09 and 0.01 away.

use crate::error::EvalError;
use crate::nlp::{Duals, Nlp};
use crate::optimize::IterationRecord;
use pounce_rs::{
    BoundsInfo, IndexStyle, IpoptCq, IpoptData, IterStats, NlpInfo, ScalingRequest, Solution,
    SparsityRequest, StartingPoint, TNLP,
};

/// IPOPT's "infinite" bound.
const INFINITE: f64 = 2e19;

/// The final iterate pounce reports.
#[derive(Clone, Debug, Default)]
pub(super) struct FinalIterate {
    pub x: Vec<f64>,
    pub objective: f64,
    pub g: Vec<f64>,
    pub lambda: Vec<f64>,
    pub z_lower: Vec<f64>,
    pub z_upper: Vec<f64>,
}

pub(super) struct Bridge {
    nlp: Option<*mut (dyn Nlp + 'static)>,
    observe: Option<*mut (dyn FnMut(IterationRecord) + 'static)>,
    n: usize,
    m: usize,
    jac: (Vec<usize>, Vec<usize>),
    hess: Option<(Vec<usize>, Vec<usize>)>,
    x0: Vec<f64>,
    duals: Option<Duals>,
    use_scaling: bool,
    /// the variables' offset (`x_adder`), when any is nonzero
    shift: Option<Vec<f64>>,
    /// the constraints' offset (`g_adder`), when any is nonzero
    g_shift: Option<Vec<f64>>,
    /// the unshifted variables of the current callback
    unshifted: Vec<f64>,
    pub function_evaluations: usize,
    pub gradient_evaluations: usize,
    pub last_error: Option<EvalError>,
    pub final_iterate: Option<FinalIterate>,
    pub iterations: usize,
}

impl Bridge {
    /// A bridge to `nlp` and `observe`, valid until [`Bridge::detach`].
    ///
    /// # Safety
    /// The caller must call [`Bridge::detach`] before `nlp` or `observe` go out of scope or are
    /// used again, and must not let the bridge be used from another thread.
    pub unsafe fn attach(
        nlp: &mut dyn Nlp,
        observe: &mut dyn FnMut(IterationRecord),
        exact_hessian: bool,
        warm_start: bool,
    ) -> Self {
        let n = nlp.num_variables();
        let m = nlp.num_constraints();
        let jac = nlp.jacobian_structure();
        let hess = if exact_hessian {
            nlp.hessian_structure()
        } else {
            None
        };
        let x0 = nlp.initial_point();
        let duals = if warm_start {
            nlp.initial_duals()
        } else {
            None
        };
        let scaling = nlp.scaling();
        let shift = scaling
            .x_adder
            .iter()
            .any(|&a| a != 0.0)
            .then(|| scaling.x_adder.clone());
        let g_shift = (scaling.g_adder.len() == m && scaling.g_adder.iter().any(|&a| a != 0.0))
            .then(|| scaling.g_adder.clone());
        let use_scaling = scaling.f_scaler != 1.0
            || scaling.x_scaler.iter().any(|&s| s != 1.0)
            || scaling.g_scaler.iter().any(|&s| s != 1.0);
        let nlp: *mut (dyn Nlp + '_) = nlp;
        let observe: *mut (dyn FnMut(IterationRecord) + '_) = observe;
        Self {
            // SAFETY: only the lifetime bound changes; `detach` ends every use before the
            // borrow does (the caller's contract).
            nlp: Some(unsafe {
                std::mem::transmute::<*mut (dyn Nlp + '_), *mut (dyn Nlp + 'static)>(nlp)
            }),
            observe: Some(unsafe {
                std::mem::transmute::<
                    *mut (dyn FnMut(IterationRecord) + '_),
                    *mut (dyn FnMut(IterationRecord) + 'static),
                >(observe)
            }),
            n,
            m,
            jac,
            hess,
            x0,
            duals,
            use_scaling,
            shift,
            g_shift,
            unshifted: Vec::new(),
            function_evaluations: 0,
            gradient_evaluations: 0,
            last_error: None,
            final_iterate: None,
            iterations: 0,
        }
    }

    /// Ends the bridge's access to the problem and the observer.
    pub fn detach(&mut self) {
        self.nlp = None;
        self.observe = None;
    }

    /// Whether the problem declares scaling.
    pub fn scaled(&self) -> bool {
        self.use_scaling
    }

    /// Whether an exact Hessian is wired.
    pub fn has_hessian(&self) -> bool {
        self.hess.is_some()
    }

    fn nlp(&mut self) -> Option<&mut dyn Nlp> {
        // SAFETY: the pointer is live between `attach` and `detach` (the caller's contract),
        // and pounce calls back on this thread only.
        self.nlp.map(|p| unsafe { &mut *p })
    }

    /// `f(problem, x)` at pounce's point `shifted` (the problem's `x` plus the offset), its
    /// error recorded.
    fn at<T>(
        &mut self,
        shifted: &[f64],
        f: impl FnOnce(&mut dyn Nlp, &[f64]) -> Result<T, EvalError>,
    ) -> Option<T> {
        let mut x = std::mem::take(&mut self.unshifted);
        let r = {
            let point: &[f64] = match &self.shift {
                None => shifted,
                Some(a) => {
                    x.clear();
                    x.extend(shifted.iter().zip(a).map(|(v, a)| v - a));
                    &x
                }
            };
            match self.nlp() {
                Some(nlp) => f(nlp, point),
                None => {
                    self.unshifted = x;
                    return None;
                }
            }
        };
        self.unshifted = x;
        self.record(r)
    }

    /// `x` in pounce's variables (plus the offset), in place.
    fn shift_in_place(&self, x: &mut [f64]) {
        if let Some(a) = &self.shift {
            x.iter_mut().zip(a).for_each(|(v, a)| *v += a);
        }
    }

    /// Pounce's variables `x` back in the problem's (minus the offset), in place.
    fn unshift_in_place(&self, x: &mut [f64]) {
        if let Some(a) = &self.shift {
            x.iter_mut().zip(a).for_each(|(v, a)| *v -= a);
        }
    }

    fn record<T>(&mut self, r: Result<T, EvalError>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.last_error = Some(e);
                None
            }
        }
    }
}

fn finite_or_infinite(v: f64) -> f64 {
    v.clamp(-INFINITE, INFINITE)
}

impl TNLP for Bridge {
    fn get_nlp_info(&mut self) -> Option<NlpInfo> {
        Some(NlpInfo {
            n: self.n as i32,
            m: self.m as i32,
            nnz_jac_g: self.jac.0.len() as i32,
            nnz_h_lag: self.hess.as_ref().map_or(0, |h| h.0.len()) as i32,
            index_style: IndexStyle::C,
        })
    }

    fn get_bounds_info(&mut self, b: BoundsInfo<'_>) -> bool {
        let Some(nlp) = self.nlp() else { return false };
        let (mut xl, mut xu) = nlp.variable_bounds();
        let (mut gl, mut gu) = nlp.constraint_bounds();
        self.shift_in_place(&mut xl);
        self.shift_in_place(&mut xu);
        if let Some(a) = &self.g_shift {
            // an infinite bound stays infinite
            for ((l, u), a) in gl.iter_mut().zip(gu.iter_mut()).zip(a) {
                *l += a;
                *u += a;
            }
        }
        for (dst, src) in [(b.x_l, xl), (b.x_u, xu), (b.g_l, gl), (b.g_u, gu)] {
            if dst.len() != src.len() {
                return false;
            }
            for (d, s) in dst.iter_mut().zip(src) {
                *d = finite_or_infinite(s);
            }
        }
        true
    }

    fn get_starting_point(&mut self, sp: StartingPoint<'_>) -> bool {
        if sp.init_x {
            sp.x.copy_from_slice(&self.x0);
            self.shift_in_place(sp.x);
        }
        if sp.init_lambda || sp.init_z {
            let Some(d) = &self.duals else { return false };
            if sp.init_lambda && d.lambda.len() == sp.lambda.len() {
                sp.lambda.copy_from_slice(&d.lambda);
            }
            if sp.init_z && d.z_lower.len() == sp.z_l.len() && d.z_upper.len() == sp.z_u.len() {
                sp.z_l.copy_from_slice(&d.z_lower);
                sp.z_u.copy_from_slice(&d.z_upper);
            }
        }
        true
    }

    fn get_scaling_parameters(&mut self, req: ScalingRequest<'_>) -> bool {
        if !self.use_scaling {
            return false;
        }
        let Some(nlp) = self.nlp() else { return false };
        let s = nlp.scaling();
        *req.obj_scaling = s.f_scaler;
        *req.use_x_scaling = true;
        req.x_scaling.copy_from_slice(&s.x_scaler);
        *req.use_g_scaling = true;
        req.g_scaling.copy_from_slice(&s.g_scaler);
        true
    }

    fn eval_f(&mut self, x: &[f64], _new_x: bool) -> Option<f64> {
        self.function_evaluations += 1;
        self.at(x, |nlp, x| nlp.objective(x))
    }

    fn eval_grad_f(&mut self, x: &[f64], _new_x: bool, grad: &mut [f64]) -> bool {
        self.gradient_evaluations += 1;
        self.at(x, |nlp, x| nlp.gradient(x, grad)).is_some()
    }

    fn eval_g(&mut self, x: &[f64], _new_x: bool, g: &mut [f64]) -> bool {
        let ok = self.at(x, |nlp, x| nlp.constraints(x, g)).is_some();
        if let Some(a) = &self.g_shift {
            g.iter_mut().zip(a).for_each(|(v, a)| *v += a);
        }
        ok
    }

    fn eval_jac_g(&mut self, x: Option<&[f64]>, _new_x: bool, mode: SparsityRequest<'_>) -> bool {
        match mode {
            SparsityRequest::Structure { irow, jcol } => {
                for (k, (&r, &c)) in self.jac.0.iter().zip(&self.jac.1).enumerate() {
                    irow[k] = r as i32;
                    jcol[k] = c as i32;
                }
                true
            }
            SparsityRequest::Values { values } => {
                let Some(x) = x else { return false };
                self.at(x, |nlp, x| nlp.jacobian_values(x, values))
                    .is_some()
            }
        }
    }

    fn eval_h(
        &mut self,
        x: Option<&[f64]>,
        _new_x: bool,
        obj_factor: f64,
        lambda: Option<&[f64]>,
        _new_lambda: bool,
        mode: SparsityRequest<'_>,
    ) -> bool {
        let Some((rows, cols)) = &self.hess else {
            return false;
        };
        match mode {
            SparsityRequest::Structure { irow, jcol } => {
                for (k, (&r, &c)) in rows.iter().zip(cols).enumerate() {
                    irow[k] = r as i32;
                    jcol[k] = c as i32;
                }
                true
            }
            SparsityRequest::Values { values } => {
                let (Some(x), Some(lambda)) = (x, lambda) else {
                    return false;
                };
                self.at(x, |nlp, x| {
                    nlp.hessian_values(x, obj_factor, lambda, values)
                })
                .is_some()
            }
        }
    }

    fn intermediate_callback(&mut self, s: IterStats, _d: &IpoptData, _q: &IpoptCq) -> bool {
        self.iterations = s.iter.max(0) as usize;
        let record = IterationRecord {
            iteration: self.iterations,
            objective: s.obj_value,
            max_violation: s.inf_pr,
            optimality: s.inf_du,
            step_norm: s.d_norm,
            alpha: s.alpha_pr,
        };
        if let Some(obs) = self.observe {
            // SAFETY: as for `nlp`: live until `detach`, same thread.
            unsafe { (*obs)(record) };
        }
        true
    }

    fn finalize_solution(&mut self, sol: Solution<'_>, _d: &IpoptData, _q: &IpoptCq) {
        let mut x = sol.x.to_vec();
        self.unshift_in_place(&mut x);
        self.final_iterate = Some(FinalIterate {
            x,
            objective: sol.obj_value,
            g: match &self.g_shift {
                None => sol.g.to_vec(),
                Some(a) => sol.g.iter().zip(a).map(|(v, a)| v - a).collect(),
            },
            lambda: sol.lambda.to_vec(),
            z_lower: sol.z_l.to_vec(),
            z_upper: sol.z_u.to_vec(),
        });
    }
}
