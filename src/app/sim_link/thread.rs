//! The background simulation thread: it owns the [`Simulation`], takes commands on a
//! channel, steps in real time × a speed factor, and publishes what it recorded as a
//! snapshot swapped into a slot (no lock) that the UI reads without waiting.

use std::sync::Arc;
use std::sync::mpsc::{self, Sender};

use arc_swap::ArcSwap;
use std::thread::JoinHandle;

use crate::app::sim_link::sample_ring::{HandoffStats, Pending, SampleRing, read_timed};
use crate::sim::{Config, Simulation};
use crate::sim::{MetricsAccumulator, Sample};

use crate::app::sim_link::messages::snapshot;
pub use crate::app::sim_link::messages::{
    Comparison, FrameRead, MAX_COMPARE_RECORDED, MAX_RECORDED, OwnGait, PendingChange, RunStatus,
    Shared, SimCommand, Speed, Track, pending_text,
};
use crate::app::sim_link::worker::Worker;

/// Handle owned by the UI: send commands, read the shared slot. Dropping it stops and
/// joins the thread.
pub struct SimHandle {
    tx: Option<Sender<SimCommand>>,
    /// The latest published snapshot.
    pub shared: Arc<ArcSwap<Shared>>,
    /// How long the publishes and the UI's reads of them took.
    pub handoff: Arc<HandoffStats>,
    thread: Option<JoinHandle<()>>,
}

impl SimHandle {
    /// Starts the thread on `config` (which must be valid), paused or playing.
    /// `repaint` is called whenever new data is published.
    pub fn spawn(
        config: Config,
        playing: bool,
        repaint: impl Fn() + Send + 'static,
    ) -> Result<Self, crate::sim::ParamError> {
        let sim = Simulation::from_config(&config)?;
        let first = sim.sample();
        let shared = Shared {
            latest: Some(first),
            recorded: SampleRing::with_first(first),
            first_seq: 0,
            status: if playing {
                RunStatus::Playing
            } else {
                RunStatus::Paused
            },
            real_time_factor: 0.0,
            applied: config.clone(),
            requested: config.clone(),
            pending: Vec::new(),
            generation: 0,
            dt_s: sim.dt_s(),
            running: MetricsAccumulator::live(),
            tracks: Vec::new(),
        };
        let slot = Arc::new(ArcSwap::from_pointee(shared.clone()));
        let (tx, rx) = mpsc::channel();
        let handoff = Arc::new(HandoffStats::default());
        let worker = Worker::new(
            sim,
            config,
            rx,
            shared,
            slot.clone(),
            handoff.clone(),
            Box::new(repaint),
            playing,
            first,
        );
        let thread = std::thread::Builder::new()
            .name("sim".into())
            .spawn(move || worker.run())
            .expect("spawning the simulation thread");
        Ok(Self {
            tx: Some(tx),
            shared: slot,
            handoff,
            thread: Some(thread),
        })
    }

    /// Sends a command (ignored if the thread has stopped).
    pub fn send(&self, cmd: SimCommand) {
        if let Some(tx) = &self.tx {
            let _ = tx.send(cmd);
        }
    }

    /// Reads the latest snapshot through `f` (timed in [`Self::handoff`]).
    fn read<R>(&self, f: impl FnOnce(&Shared) -> R) -> R {
        read_timed(&self.shared, &self.handoff, f)
    }

    /// A copy of the published state's small fields and the samples from `seq` on.
    pub fn read_since(&self, seq: u64) -> (Shared, Vec<Sample>) {
        let (small, pending) = self.read_shared_since(seq);
        (small, pending.into_vec())
    }

    /// Like [`Self::read_since`], with the samples left in the shared chunks.
    pub fn read_shared_since(&self, seq: u64) -> (Shared, Pending) {
        self.read(|s| snapshot(s, seq))
    }

    /// What the UI reads each frame, without ever waiting: the small fields, the main
    /// run's samples from `seq` on and each track's from `track_seqs`, all from one
    /// snapshot.
    pub fn read_all(&self, seq: u64, track_seqs: &[u64]) -> FrameRead {
        self.read(|s| {
            let (shared, main) = snapshot(s, seq);
            let tracks = s
                .tracks
                .iter()
                .enumerate()
                .map(|(k, t)| t.recorded.since(track_seqs.get(k).copied().unwrap_or(0)))
                .collect();
            FrameRead {
                shared,
                main,
                tracks,
            }
        })
    }

    /// New samples of each comparison track since the given sequence numbers.
    pub fn read_tracks_since(&self, seqs: &[u64]) -> Vec<Vec<Sample>> {
        self.read_tracks_shared_since(seqs)
            .into_iter()
            .map(|p| p.into_vec())
            .collect()
    }

    /// Like [`Self::read_tracks_since`], with the samples left in the shared chunks.
    pub fn read_tracks_shared_since(&self, seqs: &[u64]) -> Vec<Pending> {
        self.read(|s| {
            s.tracks
                .iter()
                .enumerate()
                .map(|(k, t)| t.recorded.since(seqs.get(k).copied().unwrap_or(0)))
                .collect()
        })
    }

    /// Every recorded sample (for CSV export).
    pub fn recorded(&self) -> Vec<Sample> {
        self.read(|s| s.recorded.since(0)).into_vec()
    }
}

impl Drop for SimHandle {
    fn drop(&mut self) {
        self.tx = None; // closes the channel: the thread sees Disconnected and exits
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}
