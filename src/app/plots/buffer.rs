//! The plots' bounded buffer of recent samples: the simulation thread's published
//! chunks, shared rather than copied, trimmed to the last [`MAX_WINDOW_S`].

use std::collections::VecDeque;
use std::sync::Arc;

use crate::app::sim_link::sample_ring::Pending;
use crate::sim::Sample;

/// Longest window kept, s.
pub const MAX_WINDOW_S: f64 = 60.0;

/// Points drawn per series at most (the buffer is decimated to this).
const MAX_POINTS: usize = 1200;

/// A bounded buffer of recent samples: the simulation thread's published chunks,
/// shared (not copied), each with the index of its first sample still in the window.
#[derive(Default)]
pub struct PlotBuffer {
    chunks: VecDeque<(Arc<Vec<Sample>>, usize)>,
    len: usize,
}

impl PlotBuffer {
    /// Appends new samples (copied into one chunk) and drops the ones older than
    /// [`MAX_WINDOW_S`].
    pub fn extend(&mut self, new: impl IntoIterator<Item = Sample>) {
        let chunk: Vec<Sample> = new.into_iter().collect();
        self.push(Arc::new(chunk), 0);
        self.trim();
    }

    /// Appends samples published by the simulation thread, sharing its chunks.
    pub fn extend_shared(&mut self, new: Pending) {
        let (chunks, skip) = new.into_chunks();
        for (k, c) in chunks.into_iter().enumerate() {
            self.push(c, if k == 0 { skip } else { 0 });
        }
        self.trim();
    }

    fn push(&mut self, chunk: Arc<Vec<Sample>>, from: usize) {
        if from < chunk.len() {
            self.len += chunk.len() - from;
            self.chunks.push_back((chunk, from));
        }
    }

    fn trim(&mut self) {
        let Some(last) = self.back().map(|s| s.t_s) else {
            return;
        };
        let oldest = last - MAX_WINDOW_S;
        while let Some((c, from)) = self.chunks.front_mut() {
            if c.last().is_some_and(|s| s.t_s < oldest) {
                self.len -= c.len() - *from;
                self.chunks.pop_front();
                continue;
            }
            let keep = *from + c[*from..].partition_point(|s| s.t_s < oldest);
            self.len -= keep - *from;
            *from = keep;
            break;
        }
    }

    fn back(&self) -> Option<&Sample> {
        self.chunks.back().and_then(|(c, _)| c.last())
    }

    /// Empties the buffer (on reset).
    pub fn clear(&mut self) {
        self.chunks.clear();
        self.len = 0;
    }

    /// Number of samples held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the buffer is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The samples from position (chunk `k`, index `i`) on.
    fn iter_from(&self, k: usize, i: usize) -> impl Iterator<Item = &Sample> {
        self.chunks
            .iter()
            .skip(k)
            .enumerate()
            .flat_map(move |(j, (c, from))| c[if j == 0 { i.max(*from) } else { *from }..].iter())
    }

    /// The position of the first sample for which `keep` holds, searching from the
    /// newest chunk back while `keep` holds for a chunk's first sample.
    fn start_where(&self, keep: impl Fn(&Sample) -> bool) -> (usize, usize, usize) {
        let mut count = 0;
        for (k, (c, from)) in self.chunks.iter().enumerate().rev() {
            let slice = &c[*from..];
            if slice.first().is_some_and(&keep) {
                count += slice.len();
                continue;
            }
            let i = slice
                .iter()
                .rposition(|s| !keep(s))
                .map(|i| i + 1)
                .unwrap_or(0);
            return (k, *from + i, count + slice.len() - i);
        }
        (0, 0, count)
    }

    /// The samples in the last `window_s` seconds, decimated to at most MAX_POINTS.
    pub fn window(&self, window_s: f64) -> Vec<&Sample> {
        let Some(last) = self.back().map(|s| s.t_s) else {
            return Vec::new();
        };
        let (k, i, n) = self.start_where(|s| s.t_s >= last - window_s);
        let stride = n.div_ceil(MAX_POINTS).max(1);
        self.iter_from(k, i).step_by(stride).collect()
    }

    /// The samples of the current walking step (for the swing-tip path).
    pub fn current_step(&self) -> impl Iterator<Item = &Sample> {
        let step = self.back().map(|s| s.step);
        let (k, i, _) = self.start_where(|s| Some(s.step) == step);
        self.iter_from(k, i)
    }

    /// All samples held.
    pub fn iter(&self) -> impl Iterator<Item = &Sample> {
        self.iter_from(0, 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::sim_link::sample_ring::SampleRing;

    /// The shared-chunk buffer holds what a flat buffer would: the last 60 s, windows
    /// and the current step found across chunk boundaries.
    #[test]
    fn shared_chunks_behave_like_a_flat_buffer() {
        let base = crate::app::test_sample(0.0);
        let make = |i: usize| {
            let mut s = base;
            s.t_s = i as f64 * 0.05;
            s.step = i / 170;
            s
        };
        let mut ring = SampleRing::default();
        let mut buf = PlotBuffer::default();
        let mut seq = 0u64;
        let mut all = Vec::new();
        for c in 0..12 {
            let chunk: Vec<Sample> = (c * 300..(c + 1) * 300).map(make).collect();
            all.extend(chunk.iter().copied());
            ring.push(Arc::new(chunk), 100_000);
            // read in pieces that do not align with the chunks
            let p = ring.since(seq);
            seq += p.len() as u64;
            buf.extend_shared(p);
        }
        let last = all.last().unwrap().t_s;
        let flat: Vec<&Sample> = all
            .iter()
            .filter(|s| s.t_s >= last - MAX_WINDOW_S)
            .collect();
        assert_eq!(buf.len(), flat.len());
        assert_eq!(buf.iter().count(), flat.len());
        assert_eq!(buf.iter().next().unwrap().t_s, flat[0].t_s);
        let w: Vec<f64> = buf.window(5.0).iter().map(|s| s.t_s).collect();
        let expect: Vec<f64> = flat
            .iter()
            .filter(|s| s.t_s >= last - 5.0)
            .map(|s| s.t_s)
            .collect();
        assert_eq!(w, expect);
        let step = all.last().unwrap().step;
        let cur: Vec<f64> = buf.current_step().map(|s| s.t_s).collect();
        let expect: Vec<f64> = all
            .iter()
            .filter(|s| s.step == step)
            .map(|s| s.t_s)
            .collect();
        assert_eq!(cur, expect);
        // a long window is decimated to at most MAX_POINTS
        assert!(buf.window(60.0).len() <= MAX_POINTS);
        buf.clear();
        assert!(buf.is_empty() && buf.window(5.0).is_empty());
    }
}
