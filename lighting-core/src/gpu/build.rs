//! Pipeline builds under a wait limit (see
//! [`GpuContext::set_wait_timeout`](super::GpuContext::set_wait_timeout)):
//! each on a thread of its own, at most one per key at a time. A call that
//! finds a build of its key under way waits for that build instead of
//! starting another, so that calls retried after a timeout do not pile up
//! builds of one pipeline.

use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// A mutex's guard, whether or not a thread panicked while holding it (the
/// data the context keeps stays usable: caches, pools, flags).
pub(super) fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Where a build stands.
enum State<T> {
    Building,
    Done(T),
    /// The build's thread ended without a result (it panicked).
    Lost,
}

/// One build: its state, and the signal that it changed.
struct Slot<T> {
    state: Mutex<State<T>>,
    changed: Condvar,
}

/// What a wait for a build gave.
pub(crate) enum Waited<T> {
    Done(T),
    /// The limit passed first; the build goes on.
    TimedOut,
    /// The build's thread ended without a result.
    Lost,
}

/// The builds under way, by key.
pub(crate) struct InFlight<K, T> {
    slots: Mutex<Vec<(K, Arc<Slot<T>>)>>,
}

impl<K, T> Default for InFlight<K, T> {
    fn default() -> Self {
        InFlight {
            slots: Mutex::new(Vec::new()),
        }
    }
}

/// Marks its slot lost if the build's thread ends before it stored a
/// result, and takes the slot out of the builds under way either way.
struct Finish<K, T> {
    builds: Arc<InFlight<K, T>>,
    slot: Arc<Slot<T>>,
}

impl<K, T> Drop for Finish<K, T> {
    fn drop(&mut self) {
        {
            let mut state = lock(&self.slot.state);
            if matches!(*state, State::Building) {
                *state = State::Lost;
            }
        }
        self.slot.changed.notify_all();
        lock(&self.builds.slots).retain(|(_, s)| !Arc::ptr_eq(s, &self.slot));
    }
}

impl<K, T> InFlight<K, T>
where
    K: PartialEq + Send + 'static,
    T: Clone + Send + 'static,
{
    /// Runs `build` on a thread of its own, unless a build of `key` is
    /// under way already (then `build` is dropped), and waits at most
    /// `limit` for whichever build of `key` that is.
    pub(crate) fn run(
        self: &Arc<Self>,
        key: K,
        limit: Duration,
        build: impl FnOnce() -> T + Send + 'static,
    ) -> std::io::Result<Waited<T>> {
        let (slot, start) = {
            let mut slots = lock(&self.slots);
            match slots.iter().find(|(k, _)| *k == key) {
                Some((_, slot)) => (Arc::clone(slot), false),
                None => {
                    let slot = Arc::new(Slot {
                        state: Mutex::new(State::Building),
                        changed: Condvar::new(),
                    });
                    slots.push((key, Arc::clone(&slot)));
                    (slot, true)
                }
            }
        };
        if start {
            let finish = Finish {
                builds: Arc::clone(self),
                slot: Arc::clone(&slot),
            };
            std::thread::Builder::new()
                .name("lighting-core pipeline build".to_string())
                .spawn(move || {
                    let built = build();
                    *lock(&finish.slot.state) = State::Done(built);
                    drop(finish);
                })?;
        }
        let state = lock(&slot.state);
        let (state, _) = slot
            .changed
            .wait_timeout_while(state, limit, |s| matches!(s, State::Building))
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        Ok(match &*state {
            State::Building => Waited::TimedOut,
            State::Done(t) => Waited::Done(t.clone()),
            State::Lost => Waited::Lost,
        })
    }

    /// Waits, without a limit, for the build of `key` under way: its
    /// result, or `None` when none is under way (or its thread ended
    /// without a result).
    pub(crate) fn wait_for(&self, key: &K) -> Option<T> {
        let slot = {
            let slots = lock(&self.slots);
            Arc::clone(&slots.iter().find(|(k, _)| k == key)?.1)
        };
        let state = lock(&slot.state);
        let state = slot
            .changed
            .wait_while(state, |s| matches!(s, State::Building))
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        match &*state {
            State::Done(t) => Some(t.clone()),
            _ => None,
        }
    }

    /// How many builds are under way.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        lock(&self.slots).len()
    }
}

#[cfg(test)]
mod tests {
    use super::{InFlight, Waited};
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::{mpsc, Arc};
    use std::time::Duration;

    #[test]
    fn a_call_that_finds_its_key_under_way_waits_for_that_build() {
        let builds: Arc<InFlight<&str, u32>> = Arc::default();
        let started = Arc::new(AtomicUsize::new(0));
        let (go, wait) = mpsc::channel::<()>();
        let s = Arc::clone(&started);
        // A build that holds until told to end.
        let first = builds
            .run("a", Duration::from_millis(1), move || {
                s.fetch_add(1, Ordering::SeqCst);
                wait.recv().unwrap();
                7
            })
            .unwrap();
        assert!(matches!(first, Waited::TimedOut));
        assert_eq!(builds.len(), 1);
        // Retries of the same key start nothing.
        for _ in 0..3 {
            let s = Arc::clone(&started);
            let again = builds
                .run("a", Duration::from_millis(1), move || {
                    s.fetch_add(1, Ordering::SeqCst);
                    8
                })
                .unwrap();
            assert!(matches!(again, Waited::TimedOut));
        }
        go.send(()).unwrap();
        let s = Arc::clone(&started);
        let last = builds
            .run("a", Duration::from_secs(60), move || {
                s.fetch_add(1, Ordering::SeqCst);
                9
            })
            .unwrap();
        // Either the first build's result, or (when it ended before this
        // call looked) a build of its own: never one of the retries.
        match last {
            Waited::Done(v) => assert!(v == 7 || v == 9, "{v}"),
            _ => panic!("the build ended"),
        }
        assert!(started.load(Ordering::SeqCst) <= 2);
        assert_eq!(builds.wait_for(&"nothing under way"), None);
        let deadline = std::time::Instant::now() + Duration::from_secs(60);
        while builds.len() > 0 && std::time::Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(1));
        }
        assert_eq!(builds.len(), 0);
    }

    #[test]
    fn a_call_without_a_limit_waits_for_the_build_under_way() {
        let builds: Arc<InFlight<&str, u32>> = Arc::default();
        let (go, wait) = mpsc::channel::<()>();
        let r = builds
            .run("c", Duration::from_millis(1), move || {
                wait.recv().unwrap();
                5
            })
            .unwrap();
        assert!(matches!(r, Waited::TimedOut));
        let ender = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(20));
            go.send(()).unwrap();
        });
        assert_eq!(builds.wait_for(&"c"), Some(5));
        ender.join().unwrap();
    }

    #[test]
    fn a_build_whose_thread_panics_is_lost_not_waited_for_forever() {
        let builds: Arc<InFlight<&str, u32>> = Arc::default();
        let r = builds
            .run("b", Duration::from_secs(60), || {
                panic!("a build that panics")
            })
            .unwrap();
        assert!(matches!(r, Waited::Lost));
        // The key is free again: the next call builds.
        let deadline = std::time::Instant::now() + Duration::from_secs(60);
        while builds.len() > 0 && std::time::Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(1));
        }
        let r = builds.run("b", Duration::from_secs(60), || 3).unwrap();
        assert!(matches!(r, Waited::Done(3)));
    }
}
