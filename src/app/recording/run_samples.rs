//! One run's samples as the app keeps them, in one store: the recent ones at the
//! simulation's full rate (the plots, the hip path, the swing tip's path) and every
//! 10 ms of the last two minutes (the timeline, replay, the compared runs' poses). The
//! trail of poses is read from it, not kept beside it.

use crate::render::WorldPose;
use crate::render::stick::world_pose;
use crate::sim::Sample;

use crate::app::plots::buffer::PlotBuffer;
use crate::app::plots::timeline::TimelineBuffer;
use crate::app::sim_link::sample_ring::Pending;

/// Most poses the trail shows.
pub const TRAIL_POSES: usize = 400;

/// One run's samples: the recent window at full rate and the timeline's long one,
/// filled together by [`RunSamples::take`].
#[derive(Default)]
pub struct RunSamples {
    recent: PlotBuffer,
    timeline: TimelineBuffer,
}

impl RunSamples {
    /// Takes the samples the simulation published (sharing its chunks).
    pub fn take(&mut self, new: Pending) {
        for s in new.iter() {
            self.timeline.push(s);
        }
        self.recent.extend_shared(new);
    }

    /// Empties it (on reset).
    pub fn clear(&mut self) {
        self.recent.clear();
        self.timeline.clear();
    }

    /// The recent samples at full rate (the last [`crate::app::plots::MAX_WINDOW_S`]).
    pub fn recent(&self) -> &PlotBuffer {
        &self.recent
    }

    /// A sample every 10 ms of the last two minutes.
    pub fn timeline(&self) -> &TimelineBuffer {
        &self.timeline
    }

    /// The stick-diagram trail up to time `until_s`: the first pose held in each
    /// interval of `every_s` (so a pose stays where it is as older ones drop out), the
    /// last [`TRAIL_POSES`] of them.
    pub fn trail(&self, every_s: f64, until_s: f64) -> Vec<WorldPose> {
        let mut kept: Vec<&Sample> = Vec::new();
        let mut last_slot = None;
        for s in self.timeline.iter().take_while(|s| s.t_s <= until_s + 1e-9) {
            let slot = (s.t_s / every_s + 1e-9).floor() as i64;
            if last_slot != Some(slot) {
                kept.push(s);
                last_slot = Some(slot);
            }
        }
        let from = kept.len().saturating_sub(TRAIL_POSES);
        kept[from..].iter().map(|s| world_pose(s, false)).collect()
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::app::sim_link::sample_ring::SampleRing;

    /// A run of `seconds` at 1 ms, published in chunks of 100 as the simulation does.
    fn run_of(seconds: f64) -> RunSamples {
        let n = (seconds * 1000.0).round() as usize;
        let first = crate::app::test_sample(0.0);
        let all: Vec<Sample> = (0..=n)
            .map(|i| {
                let mut s = first;
                s.t_s = i as f64 * 1e-3;
                s
            })
            .collect();
        let mut ring = SampleRing::with_first(all[0]);
        for chunk in all[1..].chunks(100) {
            ring.push(Arc::new(chunk.to_vec()), usize::MAX);
        }
        let mut run = RunSamples::default();
        run.take(ring.since(0));
        run
    }

    #[test]
    fn both_windows_fill_from_one_take() {
        let run = run_of(3.0);
        assert_eq!(run.recent().len(), 3001);
        // every 10 ms: 0, 0.01, ..., 3.0
        assert_eq!(run.timeline().len(), 301);
        assert_eq!(run.timeline().range(), Some((0.0, 3.0)));
    }

    #[test]
    fn the_trail_takes_a_pose_per_interval_up_to_the_time_asked() {
        let run = run_of(3.0);
        // 0.0, 0.1, ..., 3.0: 31 poses
        assert_eq!(run.trail(0.1, 3.0).len(), 31);
        // up to the cursor at 1.05 s: 0.0 .. 1.0
        assert_eq!(run.trail(0.1, 1.05).len(), 11);
        assert_eq!(run.trail(0.25, 3.0).len(), 13);
        assert!(run.trail(0.1, -1.0).is_empty());
    }

    #[test]
    fn the_trail_keeps_its_last_poses() {
        let run = run_of(10.0);
        // 501 intervals of 20 ms: the last 400
        assert_eq!(run.trail(0.02, 10.0).len(), TRAIL_POSES);
    }

    #[test]
    fn clear_empties_both() {
        let mut run = run_of(1.0);
        run.clear();
        assert!(run.recent().is_empty() && run.timeline().is_empty());
        assert!(run.trail(0.1, 1.0).is_empty());
    }
}
