//! Component derivatives on two threads.
//!
//! Each component's partials and weighted Hessian read only its own gathered inputs and the
//! global values and write only its own buffers, so the components of one evaluation can be
//! shared between this thread and a helper. The results are the same bits whichever thread
//! computes them. The components are dealt by their measured cost at the previous call of
//! the same kind (longest first, each to the less loaded thread), and a call whose previous
//! cost was under [`SPLIT_ABOVE_S`] stays on this thread: waking the helper from sleep costs
//! about 50 µs (within 2 ms of its last job, the factorization's or the model's, it is awake;
//! `helper`).

use super::{ModelCore, Slot};
use crate::component::ComputeError;
use crate::error::EvalError;
use crate::helper::Helper;
use std::time::Instant;

/// Total measured seconds of a call's components below which the next call stays on one
/// thread.
const SPLIT_ABOVE_S: f64 = 3e-4;

/// What a call computes for each component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Work {
    Partials,
    Hessian,
}

/// The helper thread and each component's last measured cost.
#[derive(Debug, Default)]
pub struct ComponentSplit {
    threads: usize,
    helper: Option<Helper>,
    /// Seconds per component at the last call, of partials and of Hessians.
    partials_s: Vec<f64>,
    hessian_s: Vec<f64>,
    /// Calls that were split between two threads.
    pub split_calls: usize,
}

impl ComponentSplit {
    /// Up to `threads` threads (1 keeps every call on the caller's; more than 2 count as 2).
    pub fn new(threads: usize) -> Self {
        Self {
            threads,
            ..Self::default()
        }
    }

    fn costs(&mut self, work: Work) -> &mut Vec<f64> {
        match work {
            Work::Partials => &mut self.partials_s,
            Work::Hessian => &mut self.hessian_s,
        }
    }

    /// Whether this call should be split (the helper then exists).
    fn splits(&mut self, work: Work, list: &[usize]) -> bool {
        if self.threads < 2 || list.len() < 2 {
            return false;
        }
        let costs = self.costs(work);
        let total: f64 = list
            .iter()
            .map(|&c| costs.get(c).copied().unwrap_or(0.0))
            .sum();
        if total < SPLIT_ABOVE_S {
            return false;
        }
        if self.helper.is_none() {
            let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
            if cores >= 2 {
                self.helper = Helper::new();
            }
            if self.helper.is_none() {
                self.threads = 1;
            }
        }
        self.helper.is_some()
    }
}

/// A Hessian call's row weights and output buffers, each indexed by component.
type HessianBuffers<'b> = (&'b [Vec<f64>], &'b mut [Vec<f64>]);

/// One component's job in a call.
struct Job<'a> {
    c: usize,
    slot: &'a mut Slot,
    outputs: &'a [f64],
    /// The Hessian's row weights and output buffer; `None` for partials.
    hessian: Option<(&'a [f64], &'a mut [f64])>,
    result: Result<(), ComputeError>,
    seconds: f64,
}

impl Job<'_> {
    fn run(&mut self) {
        let clock = Instant::now();
        let slot = &mut *self.slot;
        self.result = match self.hessian.as_mut() {
            Some((weights, out)) => {
                slot.discipline
                    .weighted_hessian(&slot.inputs, self.outputs, weights, out)
            }
            None => slot.linearize_gathered(self.outputs),
        };
        self.seconds = clock.elapsed().as_secs_f64();
    }
}

impl ModelCore {
    /// Linearizes the listed components at the current values into their `partials`.
    pub fn linearize_components(
        &mut self,
        list: &[usize],
        split: &mut ComponentSplit,
    ) -> Result<(), EvalError> {
        self.run_jobs(list, None, split)
    }

    /// `Σᵢ wᵢ ∇² rᵢ` of each listed component `c`, with the weights `weights[c]`, into
    /// `outs[c]`.
    pub fn weighted_hessian_components(
        &mut self,
        list: &[usize],
        weights: &[Vec<f64>],
        outs: &mut [Vec<f64>],
        split: &mut ComponentSplit,
    ) -> Result<(), EvalError> {
        self.run_jobs(list, Some((weights, outs)), split)
    }

    fn run_jobs(
        &mut self,
        list: &[usize],
        hessian: Option<HessianBuffers>,
        split: &mut ComponentSplit,
    ) -> Result<(), EvalError> {
        for &c in list {
            self.gather(c);
        }
        let work = if hessian.is_some() {
            Work::Hessian
        } else {
            Work::Partials
        };
        let n = self.slots.len();
        let mut position = vec![usize::MAX; n];
        for (k, &c) in list.iter().enumerate() {
            position[c] = k;
        }
        let (weights, mut outs): (Option<&[Vec<f64>]>, Vec<_>) = match hessian {
            Some((w, o)) => (Some(w), o.iter_mut().map(Some).collect()),
            None => (None, Vec::new()),
        };
        let values = &self.values;
        let mut jobs: Vec<Job> = self
            .slots
            .iter_mut()
            .enumerate()
            .filter(|(c, _)| position[*c] != usize::MAX)
            .map(|(c, slot)| {
                let range = slot.output_offset..slot.output_offset + slot.output_len;
                let hessian = weights.map(|w| {
                    let out = outs[c].take().expect("one job per component");
                    (w[c].as_slice(), out.as_mut_slice())
                });
                Job {
                    c,
                    slot,
                    outputs: &values[range],
                    hessian,
                    result: Ok(()),
                    seconds: 0.0,
                }
            })
            .collect();
        jobs.sort_by_key(|j| position[j.c]);
        if split.splits(work, list) {
            let helper = split.helper.as_ref().expect("`splits` made it");
            let costs = match work {
                Work::Partials => &split.partials_s,
                Work::Hessian => &split.hessian_s,
            };
            let (mine, theirs) = deal(&mut jobs, costs);
            helper.join(
                || theirs.into_iter().for_each(|j| j.run()),
                || mine.into_iter().for_each(|j| j.run()),
            );
            split.split_calls += 1;
        } else {
            jobs.iter_mut().for_each(Job::run);
        }
        let costs = split.costs(work);
        costs.resize(n, 0.0);
        let mut first_error = None;
        for job in jobs {
            costs[job.c] = job.seconds;
            if let (Err(e), None) = (job.result, &first_error) {
                first_error = Some((job.c, e));
            }
        }
        match first_error {
            Some((c, e)) => Err(self.eval_error(c, e.message)),
            None => Ok(()),
        }
    }
}

/// Deals the jobs to two threads by their last costs, longest first, each to the one with
/// less so far.
fn deal<'j, 'a>(
    jobs: &'j mut [Job<'a>],
    costs: &[f64],
) -> (Vec<&'j mut Job<'a>>, Vec<&'j mut Job<'a>>) {
    let job_costs: Vec<f64> = jobs
        .iter()
        .map(|j| costs.get(j.c).copied().unwrap_or(0.0))
        .collect();
    let to_helper = assign(&job_costs);
    let (mut mine, mut theirs) = (Vec::new(), Vec::new());
    for (job, helper) in jobs.iter_mut().zip(to_helper) {
        if helper {
            theirs.push(job);
        } else {
            mine.push(job);
        }
    }
    (mine, theirs)
}

/// For each cost, whether it goes to the helper: longest first, each to the less loaded
/// thread (the caller's on a tie).
fn assign(costs: &[f64]) -> Vec<bool> {
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
    let mut to_helper = vec![false; costs.len()];
    let (mut mine, mut theirs) = (0.0, 0.0);
    for k in order {
        if mine <= theirs {
            mine += costs[k];
        } else {
            theirs += costs[k];
            to_helper[k] = true;
        }
    }
    to_helper
}

#[cfg(test)]
mod tests {
    /// The longest-first deal, checked on costs alone: each job to the less loaded thread.
    #[test]
    fn jobs_are_dealt_longest_first_to_the_lighter_thread() {
        // 5 to the caller, 4 to the helper, 3 to the helper (4 < 5), 3 to the caller (5 < 7),
        // 1 to the helper (7 < 8): 8 against 8
        let to_helper = super::assign(&[5.0, 1.0, 4.0, 3.0, 3.0]);
        assert_eq!(to_helper, [false, true, true, true, false]);
        // without costs (a first call, never split) every job stays with the caller
        assert_eq!(super::assign(&[0.0; 4]), [false, false, false, false]);
    }
}
