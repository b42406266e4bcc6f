//! The simulation thread's loop ([`Worker`]): it owns the [`Simulation`], takes
//! commands, steps in real time × a speed factor, and publishes snapshots.

use std::collections::VecDeque;
use std::sync::Arc;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use arc_swap::ArcSwap;

use crate::sim::{Config, ControllerParams, MetricsAccumulator, Sample, Simulation};

use crate::app::sim_link::messages::{
    Comparison, MAX_COMPARE_RECORDED, MAX_RECORDED, OwnGait, PendingChange, RunStatus, Shared,
    SimCommand, Speed, Track,
};
use crate::app::sim_link::sample_ring::{HandoffStats, MAX_CHUNK, SampleRing, publish_timed};

/// A comparison run inside the worker.
struct CompareRun {
    label: String,
    controller: ControllerParams,
    /// Its own gait, where it walks another than the main run's.
    gait: Option<OwnGait>,
    sim: Simulation,
    outbox: Vec<Sample>,
    failed: Option<String>,
    /// Its metrics so far (copied into the snapshot when published).
    running: MetricsAccumulator,
}

pub(in crate::app) struct Worker {
    sim: Simulation,
    comparisons: Vec<CompareRun>,
    config: Config,
    rx: Receiver<SimCommand>,
    /// The thread's own copy of what it publishes.
    shared: Shared,
    /// Where the UI finds the latest snapshot of `shared`.
    slot: Arc<ArcSwap<Shared>>,
    handoff: Arc<HandoffStats>,
    repaint: Box<dyn Fn() + Send>,
    playing: bool,
    speed: Speed,
    outbox: Vec<Sample>,
    /// The main run's metrics so far.
    running: MetricsAccumulator,
    generation: u64,
    /// (sim time, wall time) at the last re-sync.
    sync: Option<(f64, Instant)>,
    rtf_window: VecDeque<(Instant, f64)>,
    status: RunStatus,
    dirty: bool,
    /// Pause at every step change.
    pause_at_step: bool,
    /// The step of the latest sample.
    last_step: usize,
    /// When the last snapshot was published.
    last_publish: Instant,
}

impl Worker {
    /// A worker on `sim`, its configuration `config`, publishing `shared` into `slot`.
    #[expect(
        clippy::too_many_arguments,
        reason = "each argument its own quantity of the stage"
    )]
    pub(in crate::app) fn new(
        sim: Simulation,
        config: Config,
        rx: Receiver<SimCommand>,
        shared: Shared,
        slot: Arc<ArcSwap<Shared>>,
        handoff: Arc<HandoffStats>,
        repaint: Box<dyn Fn() + Send>,
        playing: bool,
        first: Sample,
    ) -> Self {
        Self {
            sim,
            comparisons: Vec::new(),
            config,
            rx,
            shared,
            slot,
            handoff,
            repaint,
            playing,
            speed: Speed::Factor(1.0),
            outbox: Vec::new(),
            running: {
                let mut r = MetricsAccumulator::live();
                r.add(&first);
                r
            },
            generation: 0,
            sync: None,
            rtf_window: VecDeque::new(),
            status: if playing {
                RunStatus::Playing
            } else {
                RunStatus::Paused
            },
            dirty: true,
            pause_at_step: false,
            last_step: 0,
            last_publish: Instant::now(),
        }
    }
}

/// Work per loop iteration before publishing, so the UI sees fresh data.
const BUDGET: Duration = Duration::from_millis(8);

/// While it plays, the thread publishes at most this often (a frame is 16 ms at
/// 60 fps), unless a command came, the run stopped or a chunk is full: stepping in
/// real time wakes every millisecond, and each publish clones the snapshot and asks
/// the window to repaint.
const PUBLISH_EVERY: Duration = Duration::from_millis(4);

impl Worker {
    /// Runs until the handle is dropped.
    pub(in crate::app) fn run(mut self) {
        loop {
            // as fast as possible: never sleep; in real time: at most 1 ms
            let wait = match (self.playing, self.speed) {
                (true, Speed::AsFastAsPossible) => Duration::ZERO,
                (true, _) => Duration::from_millis(1),
                (false, _) => Duration::from_millis(50),
            };
            if !wait.is_zero() {
                match self.rx.recv_timeout(wait) {
                    Ok(cmd) => self.handle(cmd),
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => return,
                }
            }
            loop {
                match self.rx.try_recv() {
                    Ok(cmd) => self.handle(cmd),
                    Err(mpsc::TryRecvError::Empty) => break,
                    Err(mpsc::TryRecvError::Disconnected) => return,
                }
            }
            if self.playing {
                self.step_in_real_time();
            }
            if self.dirty
                || !self.playing
                || self.outbox.len() >= MAX_CHUNK
                || self.last_publish.elapsed() >= PUBLISH_EVERY
            {
                self.publish();
            }
        }
    }

    fn handle(&mut self, cmd: SimCommand) {
        self.dirty = true;
        match cmd {
            SimCommand::SetConfig(new) => self.apply_config(*new),
            SimCommand::Reset => self.reset(),
            SimCommand::Play(on) => {
                if on && matches!(self.status, RunStatus::Finished | RunStatus::Failed(_)) {
                    self.reset();
                }
                self.playing = on;
                self.sync = None;
                self.status = if on {
                    RunStatus::Playing
                } else {
                    RunStatus::Paused
                };
            }
            SimCommand::Step => {
                self.playing = false;
                if matches!(self.status, RunStatus::Playing | RunStatus::Paused) {
                    self.status = RunStatus::Paused;
                    self.advance_one();
                }
            }
            SimCommand::PauseAtStepChange(on) => self.pause_at_step = on,
            SimCommand::SetSpeed(speed) => {
                self.speed = speed;
                self.sync = None;
            }
            SimCommand::SetComparisons(list) => {
                self.set_comparisons(list);
            }
            SimCommand::PushHip(impulse) => {
                if let Err(e) = self.sim.push_hip(impulse) {
                    self.shared.pending.push(PendingChange::refused("push", e));
                }
            }
        }
    }

    /// Runs `list` beside the main run from a reset; a run that cannot be built is
    /// said in the status bar (its name and why), not silently left out.
    fn set_comparisons(&mut self, list: Vec<Comparison>) {
        let mut refused = Vec::new();
        self.comparisons = list
            .into_iter()
            .filter_map(|run| {
                let c = comparison_config(&self.config, run.controller, run.gait.as_ref());
                match Simulation::from_config(&c) {
                    Ok(sim) => Some(CompareRun {
                        label: run.label,
                        controller: run.controller,
                        gait: run.gait,
                        sim,
                        outbox: Vec::new(),
                        failed: None,
                        running: MetricsAccumulator::live(),
                    }),
                    Err(e) => {
                        refused.push(PendingChange::refused(
                            format!("compared run {}", run.label),
                            e,
                        ));
                        None
                    }
                }
            })
            .collect();
        self.reset();
        self.shared.pending.extend(refused);
    }

    fn apply_config(&mut self, requested: Config) {
        // the controller's clock, its sensors and the actuators' lag are set when a
        // run starts: a change restarts the run (and its comparisons)
        if hardware_changed(&requested, &self.config) {
            // refused before the restart: the run goes on as it was
            if let Err(e) = Simulation::from_config(&requested) {
                self.set_pending(&requested, vec![PendingChange::refused("hardware", e)]);
                return;
            }
            self.config = requested.clone();
            self.reset();
            self.set_pending(&requested, vec![PendingChange::HardwareRestarted]);
            return;
        }
        // what the simulation accepts of `requested`: a refused part keeps its old value
        let mut new = requested.clone();
        let mut pending = Vec::new();
        // controller and disturbance: at once
        if let Err(e) = self.sim.set_controller(new.controller) {
            pending.push(PendingChange::refused("controller", e));
            new.controller = self.config.controller;
        }
        pending.extend(apply_shared_params(&mut self.sim, &mut new, &self.config));
        for c in &mut self.comparisons {
            // a comparison keeps its own controller and shares everything else
            let (mut shared, old) = (
                comparison_config(&new, c.controller, c.gait.as_ref()),
                comparison_config(&self.config, c.controller, c.gait.as_ref()),
            );
            let changes = apply_shared_params(&mut c.sim, &mut shared, &old);
            pending.extend(changes.into_iter().filter_map(|change| match change {
                PendingChange::Refused { part, why } => Some(PendingChange::Refused {
                    part: format!("{} ({part})", c.label),
                    why,
                }),
                _ => None,
            }));
        }
        if new.simulation.dt_s != self.config.simulation.dt_s
            || new.simulation.integrator != self.config.simulation.integrator
            || new.simulation.initial_q_deg != self.config.simulation.initial_q_deg
            || new.simulation.initial_q_dot_radps != self.config.simulation.initial_q_dot_radps
        {
            pending.push(PendingChange::OnReset);
        }
        self.config = new;
        self.set_pending(&requested, pending);
        if matches!(self.status, RunStatus::Finished) && !self.sim.finished() {
            self.status = if self.playing {
                RunStatus::Playing
            } else {
                RunStatus::Paused
            };
        }
    }

    /// Publishes what was asked (`requested`), what runs now, and what waits or was
    /// refused.
    fn set_pending(&mut self, requested: &Config, pending: Vec<PendingChange>) {
        let guard = &mut self.shared;
        guard.requested = requested.clone();
        guard.applied.controller = self.config.controller;
        guard.applied.disturbance = self.config.disturbance;
        guard.pending = pending;
    }

    fn reset(&mut self) {
        match Simulation::from_config(&self.config) {
            Ok(sim) => {
                self.sim = sim;
                let config = self.config.clone();
                for c in &mut self.comparisons {
                    let cc = comparison_config(&config, c.controller, c.gait.as_ref());
                    c.outbox.clear();
                    c.failed = None;
                    match Simulation::from_config(&cc) {
                        Ok(s) => c.sim = s,
                        // said in its row and the legend, not dropped
                        Err(e) => c.failed = Some(format!("cannot start: {e}")),
                    }
                }
                self.generation += 1;
                self.outbox.clear();
                self.sync = None;
                self.rtf_window.clear();
                self.status = if self.playing {
                    RunStatus::Playing
                } else {
                    RunStatus::Paused
                };
                let first = self.sim.sample();
                self.last_step = first.step;
                self.running = MetricsAccumulator::live();
                self.running.add(&first);
                for c in &mut self.comparisons {
                    c.running = MetricsAccumulator::live();
                    c.running.add(&c.sim.sample());
                }
                let tracks: Vec<Track> = self
                    .comparisons
                    .iter()
                    .map(|c| {
                        let s = c.sim.sample();
                        Track {
                            label: c.label.clone(),
                            latest: Some(s),
                            recorded: SampleRing::with_first(s),
                            first_seq: 0,
                            failed: None,
                            running: c.running.clone(),
                        }
                    })
                    .collect();
                let guard = &mut self.shared;
                guard.recorded = SampleRing::with_first(first);
                guard.first_seq = 0;
                guard.latest = Some(first);
                guard.generation = self.generation;
                guard.pending.clear();
                guard.applied = self.config.clone();
                guard.dt_s = self.sim.dt_s();
                guard.running = self.running.clone();
                guard.tracks = tracks;
            }
            Err(e) => {
                self.playing = false;
                self.status = RunStatus::Failed(format!("cannot reset: {e}"));
            }
        }
    }

    /// One RK4 step; false when the run cannot go on.
    fn advance_one(&mut self) -> bool {
        if self.sim.finished() {
            self.playing = false;
            // a foot that could not hold the biped ended it: said beside the figure
            self.status = match self.sim.ground_end() {
                Some(end) => RunStatus::Failed(end.to_string()),
                None => RunStatus::Finished,
            };
            return false;
        }
        // the comparison runs take the same step (lock step)
        for c in &mut self.comparisons {
            if c.failed.is_some() || c.sim.finished() {
                continue;
            }
            match c.sim.advance() {
                Ok(_) => c.outbox.push(c.sim.sample()),
                Err(e) => c.failed = Some(e.to_string()),
            }
        }
        match self.sim.advance() {
            Ok(_) => {
                let sample = self.sim.sample();
                // a step change: the first sample after the relabeling (which happens
                // at the start of the step after the one that returned the step's end)
                let new_step = sample.step != self.last_step;
                self.last_step = sample.step;
                self.outbox.push(sample);
                if new_step && self.pause_at_step && self.playing {
                    // the relabeled state is the one on screen: a class sees the swap
                    self.playing = false;
                    self.status = RunStatus::Paused;
                    return false;
                }
                true
            }
            Err(e) => {
                self.playing = false;
                self.status = RunStatus::Failed(format!("paused: {e}"));
                false
            }
        }
    }

    fn step_in_real_time(&mut self) {
        let start = Instant::now();
        let (sim0, wall0) = *self.sync.get_or_insert((self.sim.time(), start));
        let target = match self.speed {
            Speed::Factor(f) => sim0 + (start - wall0).as_secs_f64() * f.clamp(0.01, 100.0),
            Speed::AsFastAsPossible => f64::INFINITY,
        };
        // too far behind (a slow machine, a debugger): re-sync instead of racing on
        if let Speed::Factor(f) = self.speed
            && target - self.sim.time() > 1.0 * f.max(1.0)
        {
            self.sync = Some((self.sim.time(), start));
            return;
        }
        let half_dt = 0.5 * self.sim.dt_s();
        // publish at least every MAX_CHUNK samples: a snapshot then holds few chunks
        while self.sim.time() + half_dt < target
            && start.elapsed() < BUDGET
            && self.outbox.len() < MAX_CHUNK
        {
            if !self.advance_one() {
                break;
            }
        }
        let now = Instant::now();
        self.rtf_window.push_back((now, self.sim.time()));
        while let Some(&(t, _)) = self.rtf_window.front() {
            if now.duration_since(t) > Duration::from_secs(1) && self.rtf_window.len() > 2 {
                self.rtf_window.pop_front();
            } else {
                break;
            }
        }
    }

    fn real_time_factor(&self) -> f64 {
        match (self.rtf_window.front(), self.rtf_window.back()) {
            (Some(a), Some(b)) if b.0 > a.0 => (b.1 - a.1) / (b.0 - a.0).as_secs_f64(),
            _ => 0.0,
        }
    }

    fn publish(&mut self) {
        let rtf = if self.playing {
            self.real_time_factor()
        } else {
            0.0
        };
        let changed = !self.outbox.is_empty();
        for s in &self.outbox {
            self.running.add(s);
        }
        for c in &mut self.comparisons {
            for s in &c.outbox {
                c.running.add(s);
            }
        }
        // exact-size chunks (a partly filled chunk must not keep a full chunk's capacity
        // for the two minutes it stays in the ring); the outboxes keep theirs for reuse
        let main_chunk: Arc<Vec<Sample>> = Arc::new(self.outbox.drain(..).collect());
        let track_chunks: Vec<Arc<Vec<Sample>>> = self
            .comparisons
            .iter_mut()
            .map(|c| Arc::new(c.outbox.drain(..).collect()))
            .collect();
        {
            let guard = &mut self.shared;
            guard.recorded.push(main_chunk, MAX_RECORDED);
            guard.first_seq = guard.recorded.first_seq();
            guard.running = self.running.clone();
            if guard.tracks.len() == self.comparisons.len() {
                for ((t, c), chunk) in guard
                    .tracks
                    .iter_mut()
                    .zip(self.comparisons.iter())
                    .zip(track_chunks)
                {
                    t.recorded.push(chunk, MAX_COMPARE_RECORDED);
                    t.first_seq = t.recorded.first_seq();
                    t.running = c.running.clone();
                    t.latest = t.recorded.back();
                    t.failed = c.failed.clone();
                }
            }
            guard.latest = guard.recorded.back();
            if guard.status != self.status {
                guard.status = self.status.clone();
            }
            guard.real_time_factor = rtf;
            if !self.sim.has_pending_change() && guard.pending.contains(&PendingChange::NextStep) {
                guard.pending.retain(|p| *p != PendingChange::NextStep);
                guard.applied = self.config.clone();
            }
            guard.dt_s = self.sim.dt_s();
        }
        // the snapshot is built before the hand-off (pointer copies), the hand-off is
        // one swap, and the replaced snapshot (with the chunks that left the ring, once
        // the UI lets go of them) is freed after it
        self.last_publish = Instant::now();
        let snap = Arc::new(self.shared.clone());
        drop(publish_timed(&self.slot, snap, &self.handoff));
        if changed || self.dirty {
            self.dirty = false;
            (self.repaint)();
        }
    }
}

/// The configuration of a comparison run: the main run's with its own controller (and
/// its own gait, where it has one); a continuous comparison takes no sensors and no
/// actuator lag (they need a clock).
fn comparison_config(
    main: &Config,
    controller: ControllerParams,
    gait: Option<&OwnGait>,
) -> Config {
    let mut c = main.clone();
    c.controller = controller;
    if let Some(g) = gait {
        g.apply(&mut c);
    }
    if !controller.is_sampled() {
        c.controller.delay_s = 0.0;
        c.sensors = crate::sim::SensorParams::default();
        c.actuators.bandwidth_hz = 0.0;
    }
    c
}

/// Whether what a run's clock is built from changed: the controller's rate and delay,
/// the sensors, the actuators' bandwidth.
fn hardware_changed(new: &Config, old: &Config) -> bool {
    new.controller.rate_hz != old.controller.rate_hz
        || new.controller.delay_s != old.controller.delay_s
        || new.sensors != old.sensors
        || new.actuators.bandwidth_hz != old.actuators.bandwidth_hz
}

/// Applies to `sim` what every run of a comparison shares: disturbance, actuators,
/// run length and the ground at once; model, plant and gait from the next step. Returns what waits
/// for the next step and what the simulation refused; a refused part of `new` is set
/// back to `old`'s, so that `new` is what runs.
fn apply_shared_params(sim: &mut Simulation, new: &mut Config, old: &Config) -> Vec<PendingChange> {
    let mut out = Vec::new();
    if let Err(e) = sim.set_disturbance(new.disturbance) {
        out.push(PendingChange::refused("disturbance", e));
        new.disturbance = old.disturbance;
    }
    if let Err(e) = sim.set_actuators(new.actuators) {
        out.push(PendingChange::refused("actuators", e));
        new.actuators = old.actuators;
    }
    // read at the next heel strike
    sim.set_ground(new.ground, new.feasibility);
    let limits = (new.simulation.steps, new.simulation.max_joint_speed_radps);
    if let Err(e) = sim.set_run_limits(limits.0, limits.1) {
        out.push(PendingChange::refused("run limits", e));
        new.simulation.steps = old.simulation.steps;
        new.simulation.max_joint_speed_radps = old.simulation.max_joint_speed_radps;
    }
    if new.model == old.model && new.gait == old.gait && new.plant == old.plant {
        return out;
    }
    let scheduled = new
        .model
        .build()
        .and_then(|m| new.gait.build(&m))
        .and_then(|g| sim.schedule_next_step(new.model, new.plant, g));
    match scheduled {
        Ok(()) => out.push(PendingChange::NextStep),
        Err(e) => {
            out.push(PendingChange::refused("model/gait", e));
            new.model = old.model;
            new.gait = old.gait.clone();
            new.plant = old.plant;
        }
    }
    out
}
