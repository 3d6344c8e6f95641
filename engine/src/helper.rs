//! A second thread that runs one borrowed job beside the caller: the KKT factorization's two
//! subtrees at once, or two halves of a model's component derivatives.
//!
//! Why written here: a factorization takes under a millisecond, so the second thread must start
//! within tens of microseconds. A thread spawned for each one (`std::thread::scope`) started
//! 100–230 µs late on this machine, and rayon's `join` from outside its pool ran both halves one
//! after the other on one worker (the second was not stolen in time). One helper thread serves
//! every [`Helper`] made on a calling thread (the factorization's and the model's), lives as
//! long as any of them, and is handed each job by reference.
//!
//! **Waiting.** After a job the helper waits awake for the next one for up to 2 ms, yielding
//! its core to anything else ready to run, and then sleeps on a condition variable. The caller
//! waits awake for the helper's half the same way. Woken from sleep, the helper started about
//! 50 µs late, which on the SRHALE reference horizon (257 jobs in 0.26 s, each a factorization
//! or a model's derivatives) was most of the caller's waiting. Measured on 2026-12-15, the same
//! iterations and bits either way:
//! - the reference horizon: 0.243 s median against 0.263 s (five interleaved pairs);
//! - the cold full-model horizon: 0.53–0.55 s against 0.59–0.65 s;
//! - the 2 h chain: 12.5–12.9 s against 13.5–13.7 s, for 4.5 s more CPU time.
//!
//! With a helper thread each for the factorization and the model, both waiting awake, three
//! threads were busy on two cores and the factorizations took twice as long.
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

/// How long the helper waits awake for the next job before it sleeps.
const HELPER_SPIN: Duration = Duration::from_millis(2);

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
    /// a job is posted (read without the lock while the helper waits awake)
    has_posted: AtomicBool,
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
        // on a busy machine, the core goes to whatever else is ready to run
        std::thread::yield_now();
    }
}

/// The thread itself: stopped and joined when the last [`Helper`] on it is dropped.
struct Thread {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
    /// held for the length of a [`Helper::join`], so that two callers never post at once
    busy: Mutex<()>,
}

/// A thread that runs one job at a time beside its owner. Every `Helper` made on one thread
/// shares one helper thread, so the factorization's and the model's jobs go to the same one and
/// at most two threads are ever busy for a caller, whichever of them waits awake.
#[derive(Clone)]
pub(crate) struct Helper {
    thread: Arc<Thread>,
}

thread_local! {
    /// this thread's helper, while some [`Helper`] holds it
    static CURRENT: std::cell::RefCell<std::sync::Weak<Thread>> =
        const { std::cell::RefCell::new(std::sync::Weak::new()) };
}

impl std::fmt::Debug for Helper {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Helper")
    }
}

impl Helper {
    /// This thread's helper thread, started (and named `solstice-helper`) if no other `Helper`
    /// holds one; `None` if the system cannot start it.
    pub fn new() -> Option<Self> {
        if let Some(thread) = CURRENT.with(|c| c.borrow().upgrade()) {
            return Some(Self { thread });
        }
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                slot: Slot::Idle,
                helper_asleep: false,
                caller_asleep: false,
            }),
            posted: Condvar::new(),
            done: Condvar::new(),
            has_done: AtomicBool::new(false),
            has_posted: AtomicBool::new(false),
        });
        let theirs = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("solstice-helper".into())
            .spawn(move || serve(&theirs))
            .ok()?;
        let thread = Arc::new(Thread {
            shared,
            thread: Some(handle),
            busy: Mutex::new(()),
        });
        CURRENT.with(|c| *c.borrow_mut() = Arc::downgrade(&thread));
        Some(Self { thread })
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
        // a `Helper` moved to another thread, or a job that joins: the halves one after the other
        let Ok(_busy) = self.thread.busy.try_lock() else {
            a();
            return b();
        };
        let shared = &self.thread.shared;
        let mut a = Some(a);
        let asleep = {
            let mut st = shared.lock();
            st.slot = Slot::Posted(Job {
                data: &mut a as *mut Option<A> as *mut (),
                call: call::<A>,
            });
            shared.has_done.store(false, Ordering::Release);
            shared.has_posted.store(true, Ordering::Release);
            st.helper_asleep
        };
        if asleep {
            shared.posted.notify_one();
        }
        // waits for the helper even when `b` panics, so `a` is never freed under it
        let wait = Wait(shared);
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

impl Drop for Thread {
    fn drop(&mut self) {
        self.shared.lock().slot = Slot::Quit;
        // ends the helper's wait, awake or asleep
        self.shared.has_posted.store(true, Ordering::Release);
        self.shared.posted.notify_one();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The helper thread: each posted job, until told to quit.
fn serve(shared: &Shared) {
    loop {
        spin_until(&shared.has_posted, HELPER_SPIN);
        let mut st = shared.lock();
        let job = loop {
            match std::mem::replace(&mut st.slot, Slot::Idle) {
                Slot::Posted(job) => {
                    shared.has_posted.store(false, Ordering::Release);
                    break job;
                }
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
        let helper = Helper::new().expect("a thread");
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

    /// The factorization's and the model's helpers are one thread; a job that joins on it runs
    /// its halves one after the other instead of waiting for itself.
    #[test]
    fn helpers_made_on_one_thread_share_one_thread_and_a_nested_join_runs_in_turn() {
        let first = Helper::new().expect("a thread");
        let second = Helper::new().expect("a thread");
        assert!(std::sync::Arc::ptr_eq(&first.thread, &second.thread));
        let elsewhere = std::thread::spawn(|| Helper::new().expect("a thread"))
            .join()
            .unwrap();
        assert!(!std::sync::Arc::ptr_eq(&first.thread, &elsewhere.thread));
        let (mut inner, mut outer) = (0, 0);
        let r = first.join(|| outer = 1, || second.join(|| inner = 2, || 3));
        assert_eq!((r, inner, outer), (3, 2, 1));
        // dropped by another thread, its helper thread still stops
        std::thread::spawn(move || drop(elsewhere)).join().unwrap();
    }

    #[test]
    fn a_panic_on_the_helper_reaches_the_caller_and_the_helper_serves_on() {
        let helper = Helper::new().expect("a thread");
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            helper.join(|| panic!("on the helper"), || 1)
        }));
        assert!(r.is_err());
        let mut x = 0;
        assert_eq!(helper.join(|| x = 5, || 2), 2);
        assert_eq!(x, 5);
    }
}
