//! The receding-horizon driver's ladder: the solves it tries for one horizon, in order, until
//! one converges.
//!
//! A receding horizon has no terminal condition, so a horizon can be posed from a start that
//! has no good continuation, or from a warm start its solver cannot leave. The ladder first
//! varies the start (the previous horizon shifted, with and then without its multipliers, a
//! simulation with the controls held, the file's guesses, a looser tolerance), then what is
//! asked of the horizon: its states' `bound_points` dropped (its nodes still keep every
//! bound), then its span cut to the previous horizon's remaining steps, which that solution
//! flies. The ladder is data, so that the order is written once and tested.

/// Where a rung's solve starts, and at which tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// The previous horizon shifted, with its multipliers when the driver carries them.
    Shifted,
    /// The previous horizon's primal values shifted, with a fresh barrier.
    ShiftedPrimal,
    /// A simulation from the horizon's start with the previous horizon's controls held.
    Simulated,
    /// The file's own guesses.
    FileGuesses,
    /// The shifted primal values at a tolerance 100 times looser.
    Looser,
}

impl Start {
    /// The rung's name, as the records and the failure message give it.
    pub fn name(self) -> &'static str {
        match self {
            Start::Shifted => "shifted warm start",
            Start::ShiftedPrimal => "shifted primal, fresh barrier",
            Start::Simulated => "simulated restart",
            Start::FileGuesses => "the file's guesses",
            Start::Looser => "looser tolerance",
        }
    }

    /// Whether the solve starts from the previous horizon's values, shifted.
    pub fn shifted(self) -> bool {
        matches!(self, Start::Shifted | Start::ShiftedPrimal | Start::Looser)
    }

    /// The `k`-th start of a full ladder (from 0); every one past the fifth is the looser
    /// tolerance again.
    fn nth(k: usize) -> Start {
        match k {
            0 => Start::Shifted,
            1 => Start::ShiftedPrimal,
            2 => Start::Simulated,
            3 => Start::FileGuesses,
            _ => Start::Looser,
        }
    }
}

/// One solve the ladder tries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rung {
    pub start: Start,
    /// The steps the horizon spans.
    pub steps: usize,
    /// Whether the states keep their `bound_points`.
    pub bound_points: bool,
}

/// The ladder for a horizon of `full` steps: `attempts` starts on the full span (at least one),
/// then, when `bound_points` (the states have some), the first two starts without them, then,
/// when `cut` gives a shorter span, the first two starts on it (and without the points).
pub fn rungs(attempts: usize, full: usize, cut: Option<usize>, bound_points: bool) -> Vec<Rung> {
    let mut out: Vec<Rung> = (0..attempts.max(1))
        .map(|k| Rung {
            start: Start::nth(k),
            steps: full,
            bound_points: true,
        })
        .collect();
    let mut pass = |steps: usize, points: bool| {
        out.extend((0..2).map(|k| Rung {
            start: Start::nth(k),
            steps,
            bound_points: points,
        }));
    };
    if bound_points {
        pass(full, false);
    }
    if let Some(steps) = cut.filter(|&s| s < full) {
        pass(steps, true);
        if bound_points {
            pass(steps, false);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(r: &[Rung]) -> Vec<(&'static str, usize, bool)> {
        r.iter()
            .map(|r| (r.start.name(), r.steps, r.bound_points))
            .collect()
    }

    #[test]
    fn the_full_ladder_varies_the_start_then_cuts_the_span() {
        let r = rungs(5, 75, Some(65), false);
        assert_eq!(
            names(&r),
            [
                ("shifted warm start", 75, true),
                ("shifted primal, fresh barrier", 75, true),
                ("simulated restart", 75, true),
                ("the file's guesses", 75, true),
                ("looser tolerance", 75, true),
                ("shifted warm start", 65, true),
                ("shifted primal, fresh barrier", 65, true),
            ]
        );
        assert!(r.iter().all(|r| r.bound_points));
    }

    #[test]
    fn bound_points_are_dropped_before_the_span_is_cut() {
        let r = rungs(2, 75, Some(65), true);
        assert_eq!(
            names(&r),
            [
                ("shifted warm start", 75, true),
                ("shifted primal, fresh barrier", 75, true),
                ("shifted warm start", 75, false),
                ("shifted primal, fresh barrier", 75, false),
                ("shifted warm start", 65, true),
                ("shifted primal, fresh barrier", 65, true),
                ("shifted warm start", 65, false),
                ("shifted primal, fresh barrier", 65, false),
            ]
        );
    }

    #[test]
    fn a_cut_no_shorter_than_the_span_and_extra_attempts() {
        // the last horizons span fewer steps than the previous one's remainder: no cut
        assert_eq!(rungs(1, 40, Some(65), false).len(), 1);
        assert_eq!(rungs(0, 40, None, false).len(), 1, "at least one attempt");
        let r = rungs(7, 75, None, false);
        assert_eq!(r[6].start, Start::Looser);
        assert!(r.iter().all(|r| r.steps == 75));
        assert!(!Start::Simulated.shifted() && !Start::FileGuesses.shifted());
        assert!(Start::Looser.shifted());
    }
}
