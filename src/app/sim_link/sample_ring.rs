//! What the simulation thread hands to the UI without either waiting on the other:
//! a bounded ring of published chunks of samples, shared by reference counting, and
//! the timing of the hand-off.
//!
//! The simulation thread appends a chunk (at most [`MAX_CHUNK`] samples) to its own
//! ring, then publishes a snapshot (the ring's `Arc`s and the small fields) by one
//! atomic pointer swap; the UI loads the latest snapshot, clones the `Arc`s it needs
//! and copies the samples from them. There is no lock to hold or wait for, and memory
//! is bounded by the ring's capacity.

use std::collections::VecDeque;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use arc_swap::ArcSwap;
use std::time::Instant;

use crate::sim::Sample;

/// Samples per published chunk at most (the thread publishes at least this often).
pub const MAX_CHUNK: usize = 1000;

/// Trailing chunks of fewer than `MAX_CHUNK / 2` samples that [`SampleRing::push`]
/// lets accumulate before it merges them into chunks of up to [`MAX_CHUNK`] (a copy
/// of their samples). In real time the thread publishes a few samples at a time, and
/// a snapshot clones the ring's chunk list: unmerged, two minutes of 1 ms samples were
/// 120,000 chunks to clone on every publish, a third of a core by the end of a
/// compare run (issue 23); merged, a full ring is at most about 260 chunks.
const MERGE_AFTER: usize = 16;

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
        self.merge_small_tail();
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

    /// Chunks held (what a snapshot's clone copies).
    pub fn chunk_count(&self) -> usize {
        self.chunks.len()
    }

    /// Where the newest [`MERGE_AFTER`] chunks or more each hold fewer than half of
    /// [`MAX_CHUNK`] samples, replaces them by as few chunks as hold them in order, each
    /// at most `MAX_CHUNK` long (so all but the last more than half full). The samples,
    /// their order and sequence numbers do not change; a reader holding the old chunks
    /// keeps them.
    fn merge_small_tail(&mut self) {
        let small = self
            .chunks
            .iter()
            .rev()
            .take_while(|c| c.len() < MAX_CHUNK / 2)
            .count();
        if small < MERGE_AFTER {
            return;
        }
        let run: Vec<Arc<Vec<Sample>>> = self.chunks.drain(self.chunks.len() - small..).collect();
        // group boundaries first, so that each merged chunk is allocated at its size
        let mut groups: Vec<std::ops::Range<usize>> = Vec::new();
        let mut total = 0;
        for (k, c) in run.iter().enumerate() {
            match groups.last_mut() {
                Some(g) if total + c.len() <= MAX_CHUNK => {
                    g.end = k + 1;
                    total += c.len();
                }
                _ => {
                    groups.push(k..k + 1);
                    total = c.len();
                }
            }
        }
        for g in groups {
            let n = run[g.clone()].iter().map(|c| c.len()).sum();
            let mut merged = Vec::with_capacity(n);
            for c in &run[g] {
                merged.extend_from_slice(c);
            }
            self.chunks.push_back(Arc::new(merged));
        }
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

/// How the hand-off between the two threads went (nanoseconds). There is no lock:
/// the simulation thread publishes a new snapshot by one atomic pointer swap
/// ([`arc_swap::ArcSwap`]) and the UI loads the latest one, so neither can wait for
/// the other. "The lock is never held longer than 1 ms" becomes "a publish never
/// takes longer than 1 ms", and "the UI never waits" is `load_ns`, the lock-free load.
#[derive(Debug, Default)]
pub struct HandoffStats {
    /// Longest publish (the swap) by the simulation thread, wall time.
    pub publish_ns: AtomicU64,
    /// Longest publish in the simulation thread's own CPU time: the work of the swap,
    /// without the time the operating system gave the core to others.
    pub publish_cpu_ns: AtomicU64,
    /// Publishes, and how many took over 1 ms of wall time.
    pub publishes: AtomicU64,
    /// See `publishes`.
    pub publishes_over_1ms: AtomicU64,
    /// Longest UI load of the published snapshot (lock-free: it never blocks).
    pub load_ns: AtomicU64,
    /// Longest UI read: the load and the pointer copies made from the snapshot.
    pub read_ns: AtomicU64,
    /// UI reads.
    pub reads: AtomicU64,
}

impl HandoffStats {
    fn ms(a: &AtomicU64) -> f64 {
        a.load(Ordering::Relaxed) as f64 / 1e6
    }

    /// Longest publish, ms of wall time.
    pub fn publish_ms(&self) -> f64 {
        Self::ms(&self.publish_ns)
    }

    /// Longest publish, ms of the simulation thread's CPU time.
    pub fn publish_cpu_ms(&self) -> f64 {
        Self::ms(&self.publish_cpu_ns)
    }

    /// Longest UI load, ms.
    pub fn load_ms(&self) -> f64 {
        Self::ms(&self.load_ns)
    }

    /// Longest UI read, ms.
    pub fn read_ms(&self) -> f64 {
        Self::ms(&self.read_ns)
    }

    /// Forgets the maxima and counts (e.g. after start-up).
    pub fn reset(&self) {
        for a in [
            &self.publish_ns,
            &self.publish_cpu_ns,
            &self.publishes,
            &self.publishes_over_1ms,
            &self.load_ns,
            &self.read_ns,
            &self.reads,
        ] {
            a.store(0, Ordering::Relaxed);
        }
    }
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

/// Publishes `value` into `slot` (the simulation side), timing the swap. Returns the
/// snapshot it replaced, for the caller to drop after the timing: freeing the chunks
/// that left the ring is not part of the hand-off.
pub fn publish_timed<T>(slot: &ArcSwap<T>, value: Arc<T>, stats: &HandoffStats) -> Arc<T> {
    let cpu = thread_cpu_ns();
    let since = Instant::now();
    let old = slot.swap(value);
    let ns = since.elapsed().as_nanos() as u64;
    stats.publish_ns.fetch_max(ns, Ordering::Relaxed);
    stats
        .publish_cpu_ns
        .fetch_max(thread_cpu_ns().saturating_sub(cpu), Ordering::Relaxed);
    stats.publishes.fetch_add(1, Ordering::Relaxed);
    if ns > 1_000_000 {
        stats.publishes_over_1ms.fetch_add(1, Ordering::Relaxed);
    }
    old
}

/// Reads the latest snapshot in `slot` (the UI side) through `f`, timing the load and
/// the whole read.
pub fn read_timed<T, R>(slot: &ArcSwap<T>, stats: &HandoffStats, f: impl FnOnce(&T) -> R) -> R {
    let since = Instant::now();
    let snap = slot.load();
    stats
        .load_ns
        .fetch_max(since.elapsed().as_nanos() as u64, Ordering::Relaxed);
    let out = f(&snap);
    drop(snap);
    stats
        .read_ns
        .fetch_max(since.elapsed().as_nanos() as u64, Ordering::Relaxed);
    stats.reads.fetch_add(1, Ordering::Relaxed);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64) -> Sample {
        crate::app::test_sample(t)
    }

    /// Two minutes of one- and few-sample publishes (as in real time) leave a few
    /// hundred chunks, not one per publish, and read back the same samples, in order,
    /// from any sequence number, as they were pushed.
    #[test]
    fn small_chunks_are_merged_and_read_the_same() {
        let base = sample(0.0);
        let mut ring = SampleRing::default();
        let mut t = 0.0;
        let mut held: std::collections::VecDeque<f64> = Default::default();
        let mut reader: Option<Pending> = None;
        for k in 0..60_000usize {
            let n = 1 + k % 4;
            let chunk: Vec<Sample> = (0..n)
                .map(|_| {
                    t += 1.0;
                    held.push_back(t);
                    let mut s = base;
                    s.t_s = t;
                    s
                })
                .collect();
            ring.push(Arc::new(chunk), 120_000);
            while held.len() > ring.len() {
                held.pop_front();
            }
            assert!(ring.chunk_count() <= 2 * 121_000 / MAX_CHUNK + MERGE_AFTER + 2);
            if k == 1_000 {
                // a reader holding chunks across merges keeps what it read
                reader = Some(ring.since(100));
            }
        }
        // whole chunks leave the ring: under a chunk more than its capacity remains
        assert_eq!(ring.len(), held.len());
        assert!((120_000..120_000 + MAX_CHUNK).contains(&ring.len()));
        assert_eq!(ring.first_seq() + ring.len() as u64, t as u64);
        let all: Vec<f64> = ring.since(0).iter().map(|s| s.t_s).collect();
        assert_eq!(all, Vec::from(held.clone()));
        let from = ring.first_seq() + 12_345;
        let tail: Vec<f64> = ring.since(from).iter().map(|s| s.t_s).collect();
        assert_eq!(tail[0], from as f64 + 1.0);
        assert_eq!(tail.len() as u64, t as u64 - from);
        let early = reader.unwrap().into_vec();
        assert_eq!(early[0].t_s, 101.0);
        assert!(early.windows(2).all(|w| w[1].t_s == w[0].t_s + 1.0));
        // merged chunks are at most MAX_CHUNK long, and sized to their samples
        let (chunks, _) = ring.since(0).into_chunks();
        assert!(
            chunks
                .iter()
                .all(|c| c.len() <= MAX_CHUNK && c.capacity() == c.len())
        );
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
    fn the_handoff_is_timed_on_both_sides() {
        let stats = HandoffStats::default();
        let slot = ArcSwap::from_pointee(1);
        let old = publish_timed(&slot, Arc::new(2), &stats);
        assert_eq!(*old, 1);
        assert_eq!(stats.publishes.load(Ordering::Relaxed), 1);
        assert_eq!(stats.publishes_over_1ms.load(Ordering::Relaxed), 0);
        // a slow reader delays nobody: the read is timed, the publisher does not wait
        let got = read_timed(&slot, &stats, |v| {
            let _ = publish_timed(&slot, Arc::new(3), &stats);
            std::thread::sleep(std::time::Duration::from_millis(3));
            *v
        });
        assert_eq!(got, 2, "the reader keeps the snapshot it loaded");
        assert_eq!(**slot.load(), 3);
        assert!(stats.read_ms() >= 3.0, "{}", stats.read_ms());
        assert!(stats.load_ms() < 1.0, "{}", stats.load_ms());
        assert!(stats.publish_ms() < 1.0, "{}", stats.publish_ms());
        assert_eq!(stats.publishes.load(Ordering::Relaxed), 2);
        assert_eq!(stats.reads.load(Ordering::Relaxed), 1);
        stats.reset();
        assert_eq!(stats.read_ms(), 0.0);
        let before = thread_cpu_ns();
        let mut x = 0u64;
        for i in 0..3_000_000u64 {
            x = x.wrapping_mul(31).wrapping_add(i);
        }
        std::hint::black_box(x);
        assert!(thread_cpu_ns() > before, "busy work takes CPU time");
    }
}
