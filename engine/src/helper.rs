//! A second thread that runs one borrowed job beside the caller: the KKT factorization's two
//! subtrees at once, or two halves of a model's component derivatives.
//!
//! Why written here: a factorization takes under a millisecond, so the second thread must start
//! within tens of microseconds. A thread spawned for each one (`std::thread::scope`) started
//! 100–230 µs late on this machine, and rayon's `join` from outside its pool ran both halves one
//! after the other on one worker (the second was not stolen in time). This thread lives as long
//! as the factorization's schedule and is handed each job by reference. Between jobs it sleeps
//! on a condition variable (woken in about 50 µs here; waiting awake 0.3 or 3 ms for the next
//! job gave the same 2 h chain times, as the next factorization is milliseconds away), and the
//! caller waits awake for the helper's half, which ends within microseconds of its own when
//! the split is even.
//! [`Helper::join`] returns only once the job has finished, which is what makes lending it
//! borrowed data sound.

use std::any::Any;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long the caller waits awake for the helper's half before it sleeps.
const CALLER_SPIN: Duration = Duration::from_millis(5);

/// A job lent to the helper: a pointer to the caller's closure and the function that calls it.
struct Job {
    data: *mut (),
    call: unsafe fn(*mut ()),
}

// SAFETY: the closure behind `data` is `Send` (`Helper::join` requires it), and the caller keeps
// it alive and untouched until the helper reports it done.
unsafe impl Send for Job {}

enum Slot {
    Idle,
    Posted(Job),
    /// finished; the panic's payload if the job panicked
    Done(Option<Box<dyn Any + Send>>),
    Quit,
}

struct State {
    slot: Slot,
    /// whether the helper sleeps on `posted` (and must be woken)
    helper_asleep: bool,
    /// whether the caller sleeps on `done`
    caller_asleep: bool,
}

struct Shared {
    state: Mutex<State>,
    posted: Condvar,
    done: Condvar,
    /// the job is done (read without the lock while the caller waits awake)
    has_done: AtomicBool,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // a job's panic is caught before the lock is taken again, so no guard is ever dropped
        // in a panic; a poisoned state would still be a valid one
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// Waits awake until `flag` is set or `limit` has passed; whether it was set.
fn spin_until(flag: &AtomicBool, limit: Duration) -> bool {
    let start = Instant::now();
    loop {
        for _ in 0..64 {
            if flag.load(Ordering::Acquire) {
                return true;
            }
            std::hint::spin_loop();
        }
        if start.elapsed() >= limit {
            return flag.load(Ordering::Acquire);
        }
    }
}

/// A thread that runs one job at a time beside its owner.
pub(crate) struct Helper {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for Helper {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Helper")
    }
}

impl Helper {
    /// Starts the thread, named `name`; `None` if the system cannot.
    pub fn new(name: &str) -> Option<Self> {
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                slot: Slot::Idle,
                helper_asleep: false,
                caller_asleep: false,
            }),
            posted: Condvar::new(),
            done: Condvar::new(),
            has_done: AtomicBool::new(false),
        });
        let theirs = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name(name.into())
            .spawn(move || serve(&theirs))
            .ok()?;
        Some(Self {
            shared,
            thread: Some(thread),
        })
    }

    /// Runs `a` on the helper thread and `b` on this one, and returns `b`'s result once both
    /// have finished. A panic in either is resumed here, after both have stopped.
    pub fn join<A, B, R>(&self, a: A, b: B) -> R
    where
        A: FnOnce() + Send,
        B: FnOnce() -> R,
    {
        unsafe fn call<A: FnOnce()>(data: *mut ()) {
            // SAFETY: `data` is the `Option<A>` posted by `join`, alive until it returns
            let job = unsafe { &mut *(data as *mut Option<A>) };
            if let Some(f) = job.take() {
                f();
            }
        }
        let mut a = Some(a);
        let asleep = {
            let mut st = self.shared.lock();
            st.slot = Slot::Posted(Job {
                data: &mut a as *mut Option<A> as *mut (),
                call: call::<A>,
            });
            self.shared.has_done.store(false, Ordering::Release);
            st.helper_asleep
        };
        if asleep {
            self.shared.posted.notify_one();
        }
        // waits for the helper even when `b` panics, so `a` is never freed under it
        let wait = Wait(&self.shared);
        let r = catch_unwind(AssertUnwindSafe(b));
        let theirs = wait.finish();
        match (r, theirs) {
            (Err(p), _) | (Ok(_), Some(p)) => resume_unwind(p),
            (Ok(r), None) => r,
        }
    }
}

/// Waits for the posted job to finish, also when dropped in a panic.
struct Wait<'a>(&'a Shared);

impl Wait<'_> {
    fn finish(self) -> Option<Box<dyn Any + Send>> {
        let out = wait_done(self.0);
        std::mem::forget(self);
        out
    }
}

impl Drop for Wait<'_> {
    fn drop(&mut self) {
        wait_done(self.0);
    }
}

fn wait_done(shared: &Shared) -> Option<Box<dyn Any + Send>> {
    spin_until(&shared.has_done, CALLER_SPIN);
    let mut st = shared.lock();
    loop {
        match std::mem::replace(&mut st.slot, Slot::Idle) {
            Slot::Done(panic) => return panic,
            other => st.slot = other,
        }
        st.caller_asleep = true;
        st = shared.done.wait(st).unwrap_or_else(PoisonError::into_inner);
        st.caller_asleep = false;
    }
}

impl Drop for Helper {
    fn drop(&mut self) {
        self.shared.lock().slot = Slot::Quit;
        self.shared.posted.notify_one();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The helper thread: each posted job, until told to quit.
fn serve(shared: &Shared) {
    loop {
        let mut st = shared.lock();
        let job = loop {
            match std::mem::replace(&mut st.slot, Slot::Idle) {
                Slot::Posted(job) => break job,
                Slot::Quit => return,
                other => st.slot = other,
            }
            st.helper_asleep = true;
            st = shared
                .posted
                .wait(st)
                .unwrap_or_else(PoisonError::into_inner);
            st.helper_asleep = false;
        };
        drop(st);
        // SAFETY: the poster waits for `Done` before the job's data goes away
        let r = catch_unwind(AssertUnwindSafe(|| unsafe { (job.call)(job.data) }));
        let asleep = {
            let mut st = shared.lock();
            st.slot = Slot::Done(r.err());
            shared.has_done.store(true, Ordering::Release);
            st.caller_asleep
        };
        if asleep {
            shared.done.notify_one();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Helper;

    #[test]
    fn both_halves_run_and_borrow() {
        let helper = Helper::new("solstice-test").expect("a thread");
        let mut left = vec![0u64; 1000];
        let mut right = vec![0u64; 1000];
        for round in 1..50u64 {
            let sum = helper.join(
                || left.iter_mut().for_each(|v| *v += round),
                || {
                    right.iter_mut().for_each(|v| *v += 2 * round);
                    right[0]
                },
            );
            assert_eq!(sum, round * (round + 1));
        }
        assert!(left.iter().all(|&v| v == 49 * 50 / 2));
    }

    #[test]
    fn a_panic_on_the_helper_reaches_the_caller_and_the_helper_serves_on() {
        let helper = Helper::new("solstice-test").expect("a thread");
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            helper.join(|| panic!("on the helper"), || 1)
        }));
        assert!(r.is_err());
        let mut x = 0;
        assert_eq!(helper.join(|| x = 5, || 2), 2);
        assert_eq!(x, 5);
    }
}
