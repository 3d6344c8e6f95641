//! Where a condition stops holding along a fraction in [0, 1]: regula falsi with the Illinois
//! rule, kept on the side where it holds.
//!
//! Two drivers bracket a crossing this way: the simulation locates a mode transition within
//! its step, and the replay's autopilot finds how much of a correction keeps its envelope.
//! Both evaluate an expensive model per trial (a step of the integrator, a settle of the
//! point model), and both need the answer on one side of the crossing: the transition taken,
//! the envelope kept. Root finders in crates (argmin's Brent, roots) return a point near the
//! root with no side; this one returns the end of its final bracket where the condition
//! holds, so it is written here (about 30 lines).

/// Where `f` crosses zero on [0, 1], given `f(0) = f0` and `f(1) = f1` on either side of it
/// (one ≥ 0, where the condition holds, the other < 0). It returns the end of the final
/// bracket where `f ≥ 0`, once the bracket is narrower than 1e-9 or `f` there is at most
/// `tolerance`. Each trial is the secant's root between the bracket's ends, or its midpoint
/// when that falls outside; an end kept twice in a row has its value halved (the Illinois
/// rule), so that a curved `f` does not creep in from one side. An `f` close to linear, as
/// an output usually is in its control over a small change, takes one or two trials.
pub fn held_end<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    f0: f64,
    f1: f64,
    tolerance: f64,
) -> Result<f64, E> {
    let (mut held, mut fh, mut other, mut fo) = if f0 >= 0.0 {
        (0.0_f64, f0, 1.0_f64, f1)
    } else {
        (1.0, f1, 0.0, f0)
    };
    // which end moved last: 1 the held one, −1 the other
    let mut moved = 0i8;
    for _ in 0..100 {
        if (held - other).abs() <= 1e-9 || fh <= tolerance {
            break;
        }
        let (lo, hi) = (held.min(other), held.max(other));
        let mut x = held + (other - held) * fh / (fh - fo);
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x)?;
        if fx >= 0.0 {
            (held, fh) = (x, fx);
            if moved == 1 {
                fo *= 0.5;
            }
            moved = 1;
        } else {
            (other, fo) = (x, fx);
            if moved == -1 {
                fh *= 0.5;
            }
            moved = -1;
        }
    }
    Ok(held)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn counted(
        g: impl Fn(f64) -> f64,
    ) -> (
        impl FnMut(f64) -> Result<f64, ()>,
        std::rc::Rc<std::cell::Cell<usize>>,
    ) {
        let calls = std::rc::Rc::new(std::cell::Cell::new(0));
        let c = calls.clone();
        (
            move |x| {
                c.set(c.get() + 1);
                Ok(g(x))
            },
            calls,
        )
    }

    #[test]
    fn a_linear_crossing_takes_one_trial_from_either_side() {
        // holds below 0.3
        let g = |x: f64| 0.3 - x;
        let (f, calls) = counted(g);
        let x = held_end(f, g(0.0), g(1.0), 1e-9).unwrap();
        assert!(g(x) >= 0.0 && (x - 0.3).abs() < 1e-9, "{x}");
        assert!(calls.get() <= 2, "{} trials", calls.get());
        // holds above 0.3
        let g = |x: f64| x - 0.3;
        let (f, calls) = counted(g);
        let x = held_end(f, g(0.0), g(1.0), 1e-9).unwrap();
        assert!(g(x) >= 0.0 && (x - 0.3).abs() < 1e-9, "{x}");
        assert!(calls.get() <= 2, "{} trials", calls.get());
    }

    #[test]
    fn a_curved_crossing_is_closed_from_both_sides() {
        // 0.125 − x³ crosses at x = 0.5; plain regula falsi would keep the end at 1 for
        // dozens of trials
        let g = |x: f64| 0.125 - x * x * x;
        let (f, calls) = counted(g);
        let x = held_end(f, g(0.0), g(1.0), 0.0).unwrap();
        assert!(g(x) >= 0.0 && (x - 0.5).abs() < 1e-8, "{x}");
        assert!(calls.get() <= 12, "{} trials", calls.get());
    }

    #[test]
    fn a_start_on_the_crossing_or_an_endless_other_side() {
        // already on it: no trial
        let x = held_end(|_| -> Result<f64, ()> { unreachable!() }, 0.0, -1.0, 0.0).unwrap();
        assert_eq!(x, 0.0);
        // an other side of minus infinity (a model that cannot be evaluated there): the
        // trials bisect until the values are finite
        let g = |x: f64| if x > 0.75 { f64::NEG_INFINITY } else { 0.5 - x };
        let (f, _) = counted(g);
        let x = held_end(f, 0.5, f64::NEG_INFINITY, 1e-12).unwrap();
        assert!(g(x) >= 0.0 && (x - 0.5).abs() < 1e-9, "{x}");
    }
}
