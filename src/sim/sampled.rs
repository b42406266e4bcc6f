//! The controller on a computer: a law run on a clock, from measured joints, its
//! torque held and delayed, through actuators with a lag.
//!
//! The paper evaluates its laws continuously from the exact state and lets their
//! torque act at once; it names the gap ("finite time computation of the controller
//! and the finite bandwidth of actuator" cause chattering, Section IV). This module
//! closes it as a wrapper around any law of [`super::controller`], not a copy of
//! each: the law is called as it is, at the instants below, on measured values.
//!
//! The semantics, with T_s = 1 / `controller.rate_hz` = m dt and the delay d dt:
//! - Control instants t_k = k T_s from the run's start. At t_k the law reads the
//!   measured state (q_m, q̇_est) ([`super::sensors`]) and the desired trajectory at
//!   t_k and computes τ_k (the law's output, before the actuators).
//! - τ_k acts from t_k + delay until t_{k+1} + delay (a zero-order hold); before the
//!   delay has passed, τ_0 acts. So the torque is constant over every integrator step:
//!   integrator step n (from n dt) gets τ_a(n) with a(n) = 0 for n < d, else
//!   ⌊(n − d) / m⌋.
//! - τ_in, the held command after the torque limit, drives the joint at once, or,
//!   with `actuators.bandwidth_hz` = f_a > 0, through τ̇_a = 2π f_a (τ_in − τ_a),
//!   τ_a(0) = τ_in(0), integrated with (q, q̇) by the same RK4 step.
//! - A law's own state advances once per control period, by forward Euler over T_s:
//!   SMC's ∫e_{k+1} = ∫e_k + T_s e_k (e_k = q_m,k − q_d(t_k); τ_k reads ∫e_k), the
//!   adaptive estimate p̂_{k+1} = clamp(p̂_k + T_s p̂̇_k). ∫e restarts at each
//!   relabeling, as in the continuous law.
//!
//! At a relabeling (eq. 13), what the computer holds stays on its physical joint:
//! the previous measurement and the velocity filter are relabeled as the state's q
//! and q̇ are (eq. 13 is linear, so it maps rates as it maps angles; in the paper's
//! `reset` the true q̇ is zeroed by the switch, which no sensor sees, so the filter
//! keeps its relabeled estimate). The commands in flight and the actuators' torques
//! follow their joints: the knees and hips by rows 1-4 of eq. 13 (τ₁ ← τ₄, τ₂ ← −τ₃,
//! τ₃ ← −τ₂, τ₄ ← τ₁, a signed swap of the joints), and the new stance ankle's is 0:
//! the old stance ankle becomes the swing foot, which the model leaves unactuated,
//! and the new stance ankle had no command in flight ([`relabel_torque`]).
//!
//! Departures from the paper: all of it (its laws are continuous); with
//! `controller.rate_hz = 0`, the default, none of this runs and every output is the
//! continuous law's.

use std::collections::VecDeque;

use super::closed_loop::ClosedLoop;
use super::controller::adaptive::EstimateLaw;
use super::controller::{Command, ControllerKind, ControllerParams};
use super::error::ParamError;
use super::gait::Reference;
use super::model::N;
use super::plant::ActuatorParams;
use super::regressor::NUM_PARAMS;
use super::sensors::{SensorParams, VelocityEstimate};

/// The largest 2π f_a dt accepted: the actuator's time constant must span at least
/// one integrator step for RK4 to follow it.
pub const MAX_LAG_PER_STEP: f64 = 1.0;

/// A sampled controller's clock, sensors and actuator lag, checked against dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledSpec {
    /// Integrator steps per control period, m = T_s / dt.
    pub period_steps: u64,
    /// Integrator steps of delay, d = delay / dt.
    pub delay_steps: u64,
    /// T_s, s.
    pub period_s: f64,
    /// The controller's rate, Hz.
    pub rate_hz: f64,
    /// The delay, s.
    pub delay_s: f64,
    /// The sensors.
    pub sensors: SensorParams,
    /// 2π f_a, 1/s (0: no lag).
    pub lag_rate: f64,
}

/// `x / dt` when it is a whole number (to 1e-6 of a step), else None.
fn whole_steps(x: f64, dt_s: f64) -> Option<u64> {
    let ratio = x / dt_s;
    let n = ratio.round();
    ((ratio - n).abs() <= 1e-6 * n.max(1.0)).then_some(n as u64)
}

impl SampledSpec {
    /// The sampled controller of these parameters at the integrator's step `dt_s`
    /// (None for the continuous controller), or the key that does not fit. The
    /// parameters must each have validated on their own.
    pub fn new(
        controller: &ControllerParams,
        sensors: &SensorParams,
        actuators: &ActuatorParams,
        dt_s: f64,
        configured_dt_s: f64,
    ) -> Result<Option<Self>, ParamError> {
        sensors.validate(controller.rate_hz)?;
        if !controller.is_sampled() {
            if actuators.bandwidth_hz > 0.0 {
                return Err(ParamError::inconsistent(
                    "actuators.bandwidth_hz",
                    "controller.rate_hz",
                    "an actuator lag acts on a held command: set controller.rate_hz (for \
                     example 1000), or bandwidth_hz = 0",
                ));
            }
            return Ok(None);
        }
        let dt_note = if dt_s == configured_dt_s {
            format!("simulation.dt_s = {dt_s} s")
        } else {
            format!(
                "the integrator's step {dt_s} s (simulation.dt_s = {configured_dt_s} s, rounded \
                 down to fill the step period)"
            )
        };
        let period_s = 1.0 / controller.rate_hz;
        let period_steps = whole_steps(period_s, dt_s)
            .filter(|&m| m >= 1)
            .ok_or_else(|| {
                ParamError::inconsistent(
                    "controller.rate_hz",
                    "simulation.dt_s",
                    format!(
                        "its period 1 / rate_hz = {period_s} s must be a whole multiple of \
                         {dt_note}; for example rate_hz = {} or {}",
                        1.0 / (dt_s * (period_s / dt_s).floor().max(1.0)),
                        1.0 / (dt_s * (period_s / dt_s).ceil().max(1.0)),
                    ),
                )
            })?;
        let delay_steps = whole_steps(controller.delay_s, dt_s).ok_or_else(|| {
            ParamError::inconsistent(
                "controller.delay_s",
                "simulation.dt_s",
                format!(
                    "must be a whole multiple of {dt_note} (got {} s)",
                    controller.delay_s
                ),
            )
        })?;
        let lag_rate = std::f64::consts::TAU * actuators.bandwidth_hz;
        if lag_rate * dt_s > MAX_LAG_PER_STEP {
            return Err(ParamError::inconsistent(
                "actuators.bandwidth_hz",
                "simulation.dt_s",
                format!(
                    "2π · bandwidth · dt = {:.3} is more than {MAX_LAG_PER_STEP}: the lag is faster \
                     than the integrator's step; lower bandwidth_hz to at most {:.0} Hz (or 0 for an \
                     instantaneous actuator), or lower dt",
                    lag_rate * dt_s,
                    MAX_LAG_PER_STEP / (std::f64::consts::TAU * dt_s)
                ),
            ));
        }
        Ok(Some(Self {
            period_steps,
            delay_steps,
            period_s,
            rate_hz: controller.rate_hz,
            delay_s: controller.delay_s,
            sensors: *sensors,
            lag_rate,
        }))
    }
}

/// A torque vector in flight at a relabeling, kept on its physical joints: the knees
/// and hips swap by rows 1-4 of eq. (13), the stance ankle's is 0 (see the module doc).
pub fn relabel_torque(tau: &[f64; N]) -> [f64; N] {
    [0.0, tau[4], -tau[3], -tau[2], tau[1]]
}

/// One control instant: what the law read and computed at t_k, and its own state
/// after the instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlInstant {
    /// The instant's index k.
    pub k: u64,
    /// The law's torque τ_k, before the torque limit, N·m.
    pub tau_cmd: [f64; N],
    /// What the law asked for (its sliding surface is the CSV's s).
    pub command: Command,
    /// The measured angles q_m,k, rad.
    pub q_meas: [f64; N],
    /// The rates the law read, rad/s (the filter's y_k for `difference`).
    pub q_dot_est: [f64; N],
    /// ∫e after the instant, rad·s.
    pub error_integral_next: [f64; N],
    /// The adaptive estimate after the instant.
    pub estimate_next: [f64; NUM_PARAMS],
}

/// What a sample of a sampled run adds: the measurement and the command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HardwareSample {
    /// The measured angles of the latest control instant, rad.
    pub q_meas: [f64; N],
    /// The rates the law read at that instant, rad/s.
    pub q_dot_est: [f64; N],
    /// The law's command acting now (held and delayed, before the torque limit), N·m.
    pub tau_cmd: [f64; N],
}

/// The state of the computer and the actuators between integrator steps.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledLoop {
    spec: SampledSpec,
    /// Integrator steps taken since the run's start.
    tick: u64,
    /// The commands computed and not yet superseded, τ_first.. in order.
    in_flight: VecDeque<[f64; N]>,
    /// The index k of `in_flight[0]`.
    first_in_flight: u64,
    /// q_m of the latest committed instant.
    previous_measurement: [f64; N],
    /// y of the latest committed instant.
    velocity_estimate: [f64; N],
    /// τ_a, the actuators' torque (with a lag).
    actuator_torque: [f64; N],
    /// The instant at the current tick, computed from the current state, committed
    /// when the next integrator step starts.
    preview: Option<ControlInstant>,
    /// The latest committed instant.
    last: Option<ControlInstant>,
}

impl SampledLoop {
    /// The computer at the run's start (no instant yet).
    pub fn new(spec: SampledSpec) -> Self {
        // at most ⌈d / m⌉ + 1 commands are in flight at once: the queue stops growing
        // after its first period
        Self {
            spec,
            tick: 0,
            in_flight: VecDeque::new(),
            first_in_flight: 0,
            previous_measurement: [0.0; N],
            velocity_estimate: [0.0; N],
            actuator_torque: [0.0; N],
            preview: None,
            last: None,
        }
    }

    /// The clock, sensors and lag.
    pub fn spec(&self) -> &SampledSpec {
        &self.spec
    }

    /// Whether the current tick is a control instant.
    pub fn instant_due(&self) -> bool {
        self.tick.is_multiple_of(self.spec.period_steps)
    }

    /// The index a(n) of the command acting over the current integrator step.
    pub fn active_index(&self) -> u64 {
        // 0 before the delay has passed
        self.tick.saturating_sub(self.spec.delay_steps) / self.spec.period_steps
    }

    /// The law's command acting over the current integrator step (before the limit).
    pub fn held_command(&self) -> [f64; N] {
        let a = self.active_index();
        if let Some(p) = &self.preview
            && p.k == a
        {
            return p.tau_cmd;
        }
        let i = a.saturating_sub(self.first_in_flight) as usize;
        self.in_flight.get(i).copied().unwrap_or([0.0; N])
    }

    /// τ_a, the actuators' torque.
    pub fn actuator_torque(&self) -> [f64; N] {
        self.actuator_torque
    }

    /// Sets τ_a (after an integrator step, or τ_a(0) = τ_in(0)).
    pub fn set_actuator_torque(&mut self, tau: [f64; N]) {
        self.actuator_torque = tau;
    }

    /// 2π f_a (0: no lag).
    pub fn lag_rate(&self) -> f64 {
        self.spec.lag_rate
    }

    /// A new actuator bandwidth, from now on (τ_a starts at `input` when a lag
    /// begins).
    pub fn set_lag_rate(&mut self, lag_rate: f64, input: [f64; N]) {
        if self.spec.lag_rate == 0.0 && lag_rate > 0.0 {
            self.actuator_torque = input;
        }
        self.spec.lag_rate = lag_rate;
    }

    /// The instant computed at the current tick, if it is one.
    pub fn preview(&self) -> Option<&ControlInstant> {
        self.preview.as_ref()
    }

    /// Sets (or clears) the instant at the current tick.
    pub fn set_preview(&mut self, preview: Option<ControlInstant>) {
        self.preview = preview;
    }

    /// The latest instant the law has computed (the preview at an instant), for a
    /// sample.
    pub fn latest(&self) -> Option<&ControlInstant> {
        self.preview.as_ref().or(self.last.as_ref())
    }

    /// What a sample shows of the computer.
    pub fn sample(&self) -> HardwareSample {
        let latest = self.latest();
        HardwareSample {
            q_meas: latest.map_or([f64::NAN; N], |p| p.q_meas),
            q_dot_est: latest.map_or([f64::NAN; N], |p| p.q_dot_est),
            tau_cmd: self.held_command(),
        }
    }

    /// The law at the current tick: measure, estimate the rates, call the law on the
    /// controller's model, and advance its own state by forward Euler over T_s.
    pub fn compute_instant(
        &self,
        lp: &ClosedLoop,
        r: &Reference,
        q: &[f64; N],
        q_dot: &[f64; N],
        error_integral: &[f64; N],
        estimate: &[f64; NUM_PARAMS],
    ) -> ControlInstant {
        let spec = &self.spec;
        let k = self.tick / spec.period_steps;
        let q_meas = spec.sensors.measure(q, k);
        let q_dot_est = match spec.sensors.velocity {
            VelocityEstimate::Exact => *q_dot,
            // r_0 = q̇(0), y_0 = r_0
            VelocityEstimate::Difference if k == 0 => *q_dot,
            VelocityEstimate::Difference => {
                let alpha = spec.sensors.filter_alpha(spec.period_s);
                std::array::from_fn(|j| {
                    let rate = (q_meas[j] - self.previous_measurement[j]) / spec.period_s;
                    let y = self.velocity_estimate[j];
                    y + alpha * (rate - y)
                })
            }
        };
        let (command, tau_cmd, estimate_rate) =
            lp.control_at(r, &q_meas, &q_dot_est, error_integral, estimate);
        let t = spec.period_s;
        let error_integral_next =
            std::array::from_fn(|j| error_integral[j] + t * (q_meas[j] - r.q[j]));
        let estimate_next = if lp.controller.kind == ControllerKind::Adaptive {
            let stepped: [f64; NUM_PARAMS] =
                std::array::from_fn(|i| estimate[i] + t * estimate_rate[i]);
            EstimateLaw::new(&lp.controller, &lp.controller_model).clamp(&stepped)
        } else {
            *estimate
        };
        ControlInstant {
            k,
            tau_cmd,
            command,
            q_meas,
            q_dot_est,
            error_integral_next,
            estimate_next,
        }
    }

    /// Commits the instant at the current tick (when it is one) and drops the
    /// commands no longer acting; returns the instant, whose law state the run takes.
    pub fn commit(&mut self) -> Option<ControlInstant> {
        let committed = self.preview.take();
        if let Some(p) = committed {
            if self.in_flight.is_empty() {
                self.first_in_flight = p.k;
            }
            self.in_flight.push_back(p.tau_cmd);
            self.previous_measurement = p.q_meas;
            self.velocity_estimate = p.q_dot_est;
            self.last = Some(p);
        }
        // the commands before the active one are done acting; the newest stays
        let done = (self.active_index().saturating_sub(self.first_in_flight) as usize)
            .min(self.in_flight.len().saturating_sub(1));
        self.in_flight.drain(..done);
        self.first_in_flight += done as u64;
        committed
    }

    /// One integrator step taken.
    pub fn tick_done(&mut self) {
        self.tick += 1;
    }

    /// The legs swap roles (eq. 13): see the module doc.
    pub fn relabel(&mut self) {
        use super::coords::relabel;
        for tau in self.in_flight.iter_mut() {
            *tau = relabel_torque(tau);
        }
        self.actuator_torque = relabel_torque(&self.actuator_torque);
        self.previous_measurement = relabel(&self.previous_measurement);
        self.velocity_estimate = relabel(&self.velocity_estimate);
        // what a sample shows of the latest instant (the next refresh computes the
        // preview of the new labeling)
        if let Some(last) = self.last.as_mut() {
            last.q_meas = relabel(&last.q_meas);
            last.q_dot_est = relabel(&last.q_dot_est);
        }
    }

    /// The commands in flight (for tests): the first one's index and the torques.
    pub fn in_flight(&self) -> (u64, Vec<[f64; N]>) {
        (
            self.first_in_flight,
            self.in_flight.iter().copied().collect(),
        )
    }

    /// The previous measurement and the velocity filter's state (for tests).
    pub fn sensor_memory(&self) -> ([f64; N], [f64; N]) {
        (self.previous_measurement, self.velocity_estimate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(m: u64, d: u64) -> SampledSpec {
        SampledSpec {
            period_steps: m,
            delay_steps: d,
            period_s: m as f64 * 1e-3,
            rate_hz: 1.0 / (m as f64 * 1e-3),
            delay_s: d as f64 * 1e-3,
            sensors: SensorParams::default(),
            lag_rate: 0.0,
        }
    }

    fn instant(k: u64) -> ControlInstant {
        ControlInstant {
            k,
            tau_cmd: [k as f64; N],
            command: Command {
                accel: [0.0; N],
                switching: [0.0; N],
                sliding_surface: [0.0; N],
            },
            q_meas: [0.0; N],
            q_dot_est: [0.0; N],
            error_integral_next: [0.0; N],
            estimate_next: [0.0; NUM_PARAMS],
        }
    }

    /// Drives the hold by hand: the command acting over each integrator step n is
    /// τ_0 before the delay and τ_⌊(n−d)/m⌋ after it, and the queue stays short.
    #[test]
    fn the_hold_acts_from_each_instant_plus_the_delay() {
        for (m, d) in [(1, 0), (4, 0), (4, 4), (4, 6), (1, 3), (3, 7)] {
            let mut lp = SampledLoop::new(spec(m, d));
            for n in 0..60u64 {
                if lp.instant_due() {
                    lp.set_preview(Some(instant(n / m)));
                }
                let want = if n < d { 0 } else { (n - d) / m };
                assert_eq!(lp.held_command(), [want as f64; N], "m={m} d={d} n={n}");
                lp.commit();
                assert_eq!(lp.held_command(), [want as f64; N], "after commit");
                assert!(lp.in_flight.len() as u64 <= d / m + 2, "m={m} d={d}");
                lp.tick_done();
            }
        }
    }

    #[test]
    fn clocks_that_do_not_fit_dt_are_refused_by_key() {
        let c = |rate_hz: f64, delay_s: f64| ControllerParams {
            rate_hz,
            delay_s,
            ..ControllerParams::default()
        };
        let s = SensorParams::default();
        let a = ActuatorParams::default();
        let key = |c: ControllerParams, a: ActuatorParams| {
            let e = SampledSpec::new(&c, &s, &a, 1e-3, 1e-3).unwrap_err();
            (e.field().to_string(), e.other_field().map(str::to_string))
        };
        assert!(
            SampledSpec::new(&c(0.0, 0.0), &s, &a, 1e-3, 1e-3)
                .unwrap()
                .is_none()
        );
        let ok = SampledSpec::new(&c(250.0, 0.004), &s, &a, 1e-3, 1e-3)
            .unwrap()
            .unwrap();
        assert_eq!((ok.period_steps, ok.delay_steps), (4, 4));
        assert_eq!(
            key(c(300.0, 0.0), a),
            ("controller.rate_hz".into(), Some("simulation.dt_s".into()))
        );
        assert_eq!(
            key(c(2000.0, 0.0), a),
            ("controller.rate_hz".into(), Some("simulation.dt_s".into()))
        );
        assert_eq!(
            key(c(1000.0, 0.0025), a),
            ("controller.delay_s".into(), Some("simulation.dt_s".into()))
        );
        let lagged = ActuatorParams {
            bandwidth_hz: 30.0,
            ..a
        };
        assert_eq!(
            key(c(0.0, 0.0), lagged),
            (
                "actuators.bandwidth_hz".into(),
                Some("controller.rate_hz".into())
            )
        );
        let too_fast = ActuatorParams {
            bandwidth_hz: 1000.0,
            ..a
        };
        assert_eq!(key(c(1000.0, 0.0), too_fast).0, "actuators.bandwidth_hz");
        let msg = SampledSpec::new(&c(300.0, 0.0), &s, &a, 1e-3, 1e-3)
            .unwrap_err()
            .to_string();
        assert!(msg.contains("whole multiple"), "{msg}");
    }

    #[test]
    fn torques_in_flight_stay_on_their_joints() {
        let tau = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(relabel_torque(&tau), [0.0, 5.0, -4.0, -3.0, 2.0]);
        // the knees and hips map as eq. (13) maps their angles
        let q = super::super::coords::relabel(&tau);
        assert_eq!(relabel_torque(&tau)[1..], q[1..]);
        // twice is the identity on the knees and hips
        assert_eq!(relabel_torque(&relabel_torque(&tau))[1..], tau[1..]);
    }

    /// A period is a whole number of steps to 1e-6 of a step per step: 4 ms at 1 ms
    /// within 4e-6 of 4 steps, not beyond.
    #[test]
    fn whole_steps_allows_a_millionth_of_a_step_per_step() {
        assert_eq!(whole_steps(0.004, 0.001), Some(4));
        assert_eq!(whole_steps(0.004_000_002, 0.001), Some(4));
        assert_eq!(whole_steps(0.004_000_004_5, 0.001), None);
        assert_eq!(whole_steps(0.0005, 0.001), None);
        assert_eq!(whole_steps(0.0, 0.001), Some(0));
    }
}
