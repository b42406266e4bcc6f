//! What the simulation thread hands to the UI without either waiting on the other:
//! a bounded ring of published chunks of samples, shared by reference counting, and
//! the timing of the lock that guards it.
//!
//! The simulation thread publishes a chunk (at most [`MAX_CHUNK`] samples) by pushing
//! one `Arc` under the lock; a reader clones the `Arc`s it needs under the lock and
//! copies the samples after releasing it. So the lock is held for a few pointer
//! copies whatever the speed, and memory is bounded by the ring's capacity.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Instant;

use crate::sim::Sample;

/// Samples per published chunk at most (the thread publishes at least this often).
pub const MAX_CHUNK: usize = 1000;

/// A bounded sequence of samples, in shared chunks; sequence numbers count every
/// sample pushed since the last clear.
#[derive(Clone, Debug, Default)]
pub struct SampleRing {
    chunks: VecDeque<Arc<Vec<Sample>>>,
    len: usize,
    first_seq: u64,
}

impl SampleRing {
    /// A ring holding one sample.
    pub fn with_first(s: Sample) -> Self {
        let mut r = Self::default();
        r.push(Arc::new(vec![s]), usize::MAX);
        r
    }

    /// Samples held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Sequence number of the oldest sample held.
    pub fn first_seq(&self) -> u64 {
        self.first_seq
    }

    /// The newest sample.
    pub fn back(&self) -> Option<Sample> {
        self.chunks.iter().rev().find_map(|c| c.last().copied())
    }

    /// Appends a chunk and drops whole old chunks while more than `capacity` samples
    /// would remain without them. Returns the dropped chunks, to be freed by the
    /// caller after it releases the lock.
    pub fn push(&mut self, chunk: Arc<Vec<Sample>>, capacity: usize) -> Vec<Arc<Vec<Sample>>> {
        if chunk.is_empty() {
            return Vec::new();
        }
        self.len += chunk.len();
        self.chunks.push_back(chunk);
        let mut evicted = Vec::new();
        while let Some(front) = self.chunks.front() {
            if self.len - front.len() < capacity {
                break;
            }
            self.len -= front.len();
            self.first_seq += front.len() as u64;
            evicted.extend(self.chunks.pop_front());
        }
        evicted
    }

    /// Empties the ring and restarts the sequence numbers.
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// The chunks holding samples from sequence number `seq` on, and how many samples
    /// of the first one to skip: cheap (pointer copies), for use under the lock.
    pub fn since(&self, seq: u64) -> Pending {
        let mut skip = seq.saturating_sub(self.first_seq) as usize;
        let mut chunks = Vec::new();
        let mut first_skip = 0;
        for c in &self.chunks {
            if chunks.is_empty() && skip >= c.len() {
                skip -= c.len();
                continue;
            }
            if chunks.is_empty() {
                first_skip = skip;
            }
            chunks.push(c.clone());
        }
        Pending {
            chunks,
            skip: first_skip,
        }
    }
}

/// Samples taken from a ring under the lock, to be copied out after it is released.
#[derive(Debug, Default)]
pub struct Pending {
    chunks: Vec<Arc<Vec<Sample>>>,
    skip: usize,
}

impl Pending {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.chunks.iter().map(|c| c.len()).sum::<usize>() - self.skip
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples, in order, without copying them.
    pub fn iter(&self) -> impl Iterator<Item = &Sample> {
        self.chunks
            .iter()
            .enumerate()
            .flat_map(move |(k, c)| c[if k == 0 { self.skip } else { 0 }..].iter())
    }

    /// The shared chunks and the number of samples to skip in the first one.
    pub fn into_chunks(self) -> (Vec<Arc<Vec<Sample>>>, usize) {
        (self.chunks, self.skip)
    }

    /// The samples, in order.
    pub fn into_vec(self) -> Vec<Sample> {
        let n: usize = self.chunks.iter().map(|c| c.len()).sum::<usize>() - self.skip;
        let mut out = Vec::with_capacity(n);
        for (k, c) in self.chunks.iter().enumerate() {
            let from = if k == 0 { self.skip } else { 0 };
            out.extend_from_slice(&c[from..]);
        }
        out
    }
}

/// The longest the lock was held by each side, and the longest the UI waited for it
/// (nanoseconds). "The UI never waits on the simulation" is `ui_wait`.
#[derive(Debug, Default)]
pub struct LockStats {
    /// Longest hold by the simulation thread.
    pub sim_hold_ns: AtomicU64,
    /// Longest hold by the UI.
    pub ui_hold_ns: AtomicU64,
    /// Longest wait of the UI to acquire it.
    pub ui_wait_ns: AtomicU64,
    /// Longest hold by the simulation thread in its own CPU time: the work done under
    /// the lock, without the time the operating system gave the core to others.
    pub sim_hold_cpu_ns: AtomicU64,
    /// UI frames that found the lock busy and showed the previous data (they did not
    /// wait).
    pub ui_busy: AtomicU64,
    /// UI reads that took the lock.
    pub ui_reads: AtomicU64,
    /// Holds by the simulation thread, and how many lasted over 1 ms.
    pub sim_holds: AtomicU64,
    /// See `sim_holds`.
    pub sim_holds_over_1ms: AtomicU64,
}

impl LockStats {
    /// The figures in milliseconds: (sim hold, UI hold, UI wait).
    pub fn millis(&self) -> (f64, f64, f64) {
        let ms = |a: &AtomicU64| a.load(Ordering::Relaxed) as f64 / 1e6;
        (
            ms(&self.sim_hold_ns),
            ms(&self.ui_hold_ns),
            ms(&self.ui_wait_ns),
        )
    }

    /// The simulation's longest hold in its CPU time, ms.
    pub fn sim_hold_cpu_ms(&self) -> f64 {
        self.sim_hold_cpu_ns.load(Ordering::Relaxed) as f64 / 1e6
    }

    /// Forgets the maxima (e.g. after start-up).
    pub fn reset(&self) {
        for a in [
            &self.sim_hold_ns,
            &self.ui_hold_ns,
            &self.ui_wait_ns,
            &self.sim_hold_cpu_ns,
            &self.ui_busy,
            &self.ui_reads,
            &self.sim_holds,
            &self.sim_holds_over_1ms,
        ] {
            a.store(0, Ordering::Relaxed);
        }
    }
}

/// A lock guard that records how long it was held.
pub struct Timed<'a, T> {
    guard: MutexGuard<'a, T>,
    since: Instant,
    hold: &'a AtomicU64,
    counts: Option<(&'a AtomicU64, &'a AtomicU64)>,
    cpu: Option<(u64, &'a AtomicU64)>,
}

/// This thread's CPU time, ns (Linux; 0 elsewhere).
pub fn thread_cpu_ns() -> u64 {
    #[cfg(target_os = "linux")]
    {
        let mut ts = libc::timespec {
            tv_sec: 0,
            tv_nsec: 0,
        };
        // SAFETY: clock_gettime writes one timespec into the valid pointer it is given.
        let ok = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) } == 0;
        if ok {
            return ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64;
        }
    }
    0
}

impl<T> std::ops::Deref for Timed<'_, T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.guard
    }
}

impl<T> std::ops::DerefMut for Timed<'_, T> {
    fn deref_mut(&mut self) -> &mut T {
        &mut self.guard
    }
}

impl<T> Drop for Timed<'_, T> {
    fn drop(&mut self) {
        let ns = self.since.elapsed().as_nanos() as u64;
        self.hold.fetch_max(ns, Ordering::Relaxed);
        if let Some((start, max)) = self.cpu {
            max.fetch_max(thread_cpu_ns().saturating_sub(start), Ordering::Relaxed);
        }
        if let Some((all, long)) = self.counts {
            all.fetch_add(1, Ordering::Relaxed);
            if ns > 1_000_000 {
                long.fetch_add(1, Ordering::Relaxed);
            }
        }
    }
}

/// Locks `m`, recording the wait in `wait` (if given) and the hold in `hold`. A panic
/// elsewhere while it was held leaves data that is still usable for display, so
/// poisoning is ignored.
pub fn lock_timed<'a, T>(
    m: &'a Mutex<T>,
    wait: Option<&'a AtomicU64>,
    hold: &'a AtomicU64,
) -> Timed<'a, T> {
    let start = Instant::now();
    let guard = match m.lock() {
        Ok(g) => g,
        Err(poisoned) => poisoned.into_inner(),
    };
    let since = Instant::now();
    if let Some(w) = wait {
        w.fetch_max(
            since.duration_since(start).as_nanos() as u64,
            Ordering::Relaxed,
        );
    }
    Timed {
        guard,
        since,
        hold,
        counts: None,
        cpu: None,
    }
}

/// Takes the lock only if it is free at once (the UI's frame read: it never waits),
/// recording the hold, the reads and the busy misses.
pub fn try_lock_timed<'a, T>(m: &'a Mutex<T>, stats: &'a LockStats) -> Option<Timed<'a, T>> {
    let guard = match m.try_lock() {
        Ok(g) => g,
        Err(std::sync::TryLockError::Poisoned(p)) => p.into_inner(),
        Err(std::sync::TryLockError::WouldBlock) => {
            stats.ui_busy.fetch_add(1, Ordering::Relaxed);
            return None;
        }
    };
    stats.ui_reads.fetch_add(1, Ordering::Relaxed);
    Some(Timed {
        guard,
        since: Instant::now(),
        hold: &stats.ui_hold_ns,
        counts: None,
        cpu: None,
    })
}

/// [`lock_timed`] for the simulation side, also counting its holds and the long ones.
pub fn lock_counted<'a, T>(m: &'a Mutex<T>, stats: &'a LockStats) -> Timed<'a, T> {
    let mut t = lock_timed(m, None, &stats.sim_hold_ns);
    t.counts = Some((&stats.sim_holds, &stats.sim_holds_over_1ms));
    t.cpu = Some((thread_cpu_ns(), &stats.sim_hold_cpu_ns));
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64) -> Sample {
        let mut s = crate::sim::Simulation::from_config(&crate::sim::Config::default())
            .unwrap()
            .sample();
        s.t_s = t;
        s
    }

    #[test]
    fn the_ring_is_bounded_and_reads_from_a_sequence_number() {
        let base = sample(0.0);
        let mut ring = SampleRing::default();
        let mut t = 0.0;
        for _ in 0..10 {
            let chunk: Vec<Sample> = (0..300)
                .map(|_| {
                    t += 1.0;
                    let mut s = base;
                    s.t_s = t;
                    s
                })
                .collect();
            ring.push(Arc::new(chunk), 1000);
        }
        // whole chunks are dropped: between 1000 and 1000 + 300 samples remain
        assert!((1000..1300).contains(&ring.len()), "{}", ring.len());
        assert_eq!(ring.first_seq() + ring.len() as u64, 3000);
        assert_eq!(ring.back().unwrap().t_s, 3000.0);
        let all = ring.since(0).into_vec();
        assert_eq!(all.len(), ring.len());
        assert_eq!(all[0].t_s, ring.first_seq() as f64 + 1.0);
        let tail = ring.since(2950).into_vec();
        assert_eq!(tail.len(), 50);
        assert_eq!(tail[0].t_s, 2951.0);
        assert!(ring.since(3000).into_vec().is_empty());
        assert!(ring.since(u64::MAX).into_vec().is_empty());
        ring.clear();
        assert!(ring.is_empty() && ring.first_seq() == 0);
    }

    #[test]
    fn lock_timing_records_holds_and_waits() {
        let stats = LockStats::default();
        let m = Mutex::new(0);
        {
            let mut g = lock_timed(&m, Some(&stats.ui_wait_ns), &stats.ui_hold_ns);
            *g += 1;
            std::thread::sleep(std::time::Duration::from_millis(3));
        }
        let (_, ui_hold, _) = stats.millis();
        assert!(ui_hold >= 3.0, "{ui_hold}");
        stats.reset();
        assert_eq!(stats.millis(), (0.0, 0.0, 0.0));
        // the simulation side: CPU time counts work, not sleep
        {
            let _g = lock_counted(&m, &stats);
            std::thread::sleep(std::time::Duration::from_millis(3));
        }
        let (sim_hold, _, _) = stats.millis();
        assert!(sim_hold >= 3.0, "{sim_hold}");
        assert!(stats.sim_hold_cpu_ms() < 1.0, "{}", stats.sim_hold_cpu_ms());
        let before = thread_cpu_ns();
        let mut x = 0u64;
        for i in 0..3_000_000u64 {
            x = x.wrapping_mul(31).wrapping_add(i);
        }
        std::hint::black_box(x);
        assert!(thread_cpu_ns() > before, "busy work takes CPU time");
        assert_eq!(stats.sim_holds.load(Ordering::Relaxed), 1);
        assert_eq!(stats.sim_holds_over_1ms.load(Ordering::Relaxed), 1);
    }
}
