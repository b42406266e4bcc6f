//! The walking biped under closed-loop control, one integrator step at a time.
//!
//! Fixed-step integration of (q, q̇, ∫e) ([`super::integrator`]); the controller and
//! the disturbance are evaluated inside every stage ([`super::closed_loop`]). The
//! closed loop at the current state is evaluated once, right after each step: the
//! recorded [`Sample`] reads it, and the next step uses it as its first stage k₁.
//!
//! At the end of each step (local t = T_c) the legs are relabeled with eq. (13), the
//! velocities reset to zero (as the paper does: no impact model, Section II-C), the
//! step clock and the error integral restart (the sliding surface of eq. 42 is defined
//! over one step's reference, and after relabeling the error of joint i belongs to
//! another physical joint), and the stance foot moves forward in the world to where
//! the old swing tip was.

use std::sync::Arc;

use super::closed_loop::{ClosedLoop, Evaluation, StageInput};
use super::config::ValidConfig;
use super::controller::adaptive::EstimateLaw;
use super::controller::{ControllerParams, tracking_error};
use super::coords;
use super::disturbance::DisturbanceParams;
use super::error::{ParamError, SimError};
use super::failure::{self, At};
use super::feasibility::FeasibilityParams;
use super::foot::SoleContact;
use super::gait::Gait;
use super::ground::{Contact, FallCause, GroundEnd, GroundParams, HeelStrike};
use super::impact::{self, HeelStrikeImpact};
use super::integrator::{StateVector, integrated_len, pack, unpack};
use super::model::{BipedModel, ModelParams, N, Pose};
use super::params::{SimParams, substeps_per_step};
use super::plant::{ActuatorParams, PlantParams};
use super::reference_table::ReferenceTable;
use super::regressor;
use super::sampled::SampledLoop;
use super::state::{SimState, StepEnd};

mod push;
mod sample;

pub use push::{HipPush, MAX_PUSH_NS};

/// Model, plant and gait that take over at the next relabeling. The plant's per-leg
/// values are given as in a preset: for the labeling of step 0 (leg A on the ground).
#[derive(Clone, Debug, PartialEq)]
struct Pending {
    model: ModelParams,
    plant: PlantParams,
    gait: Gait,
}

/// The closed loop evaluated at the current state.
#[derive(Clone, Debug, PartialEq)]
struct Current {
    ev: Evaluation,
    /// q̈ at the current state (k₁ of the next step), or why it cannot be computed.
    q_ddot: Result<[f64; N], SimError>,
}

/// A closed-loop simulation of the walking biped.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    lp: ClosedLoop,
    reference: Arc<ReferenceTable>,
    model_params: ModelParams,
    params: SimParams,
    state: SimState,
    dt_s: f64,
    substeps_per_step: usize,
    pending: Option<Pending>,
    current: Current,
    /// The controller on a clock, its sensors and actuators (None: the paper's
    /// continuous law; [`super::sampled`]).
    sampled: Option<SampledLoop>,
    /// What heel strike does (`ground.heel_strike`; `None`: each gait's own).
    ground: GroundParams,
    /// The last heel strike's impact, until a run takes it ([`Self::take_impact`]).
    last_impact: Option<HeelStrikeImpact>,
    /// With a foot: the first edge the sole gave the ankle (the cause of a fall).
    first_limit: Option<SoleContact>,
    /// With a foot: how the ground ended the run, once it did.
    ground_end: Option<GroundEnd>,
}

impl Simulation {
    /// The initial state of a validated configuration.
    pub fn new(valid: &ValidConfig) -> Self {
        let config = valid.config();
        let substeps = valid.substeps_per_step();
        let state = SimState {
            step: 0,
            substep: 0,
            q: config.simulation.initial_q_deg.map(f64::to_radians),
            q_dot: config.simulation.initial_q_dot_radps,
            error_integral: [0.0; N],
            estimate: regressor::physical_parameters(valid.model()),
            stance_x_m: 0.0,
            stance_leg: 0,
            step_start_s: 0.0,
            last_saturation_s: [f64::NEG_INFINITY; N],
        };
        let lp = ClosedLoop::new(
            valid.model().clone(),
            valid.plant().clone(),
            config.controller,
            config.disturbance,
            config.plant,
            config.actuators,
        );
        let mut sim = Self {
            lp,
            dt_s: valid.dt_s(),
            reference: valid.reference_table(),
            model_params: config.model,
            params: config.simulation,
            state,
            substeps_per_step: substeps,
            pending: None,
            current: Current {
                ev: Evaluation::placeholder(),
                q_ddot: Ok([0.0; N]),
            },
            sampled: valid.sampled().map(|spec| SampledLoop::new(*spec)),
            ground: config.ground,
            last_impact: None,
            first_limit: None,
            ground_end: None,
        };
        sim.lp.set_foot(
            sim.ground
                .contact
                .eq(&Contact::Foot)
                .then_some(config.feasibility),
        );
        sim.refresh();
        // τ_a(0) = τ_in(0): the actuators start at the first command
        if let Some(lag) = sim.sampled.as_ref().map(SampledLoop::lag_rate)
            && lag > 0.0
        {
            let (tau_in, _) = sim.held_input();
            if let Some(hw) = sim.sampled.as_mut() {
                hw.set_actuator_torque(tau_in);
            }
            sim.refresh();
        }
        sim
    }

    /// Validates `config` and sets up its initial state.
    pub fn from_config(config: &super::Config) -> Result<Self, ParamError> {
        Ok(Self::new(&config.validated()?))
    }

    /// Re-evaluates the closed loop at the current state (after any change).
    fn refresh(&mut self) {
        if self.sampled.is_some() {
            self.refresh_sampled();
            return;
        }
        let s = &self.state;
        let half_index = 2 * s.substep;
        let r = self.reference.at(half_index);
        let t = self.time();
        // written in place: the evaluation is large
        self.current.ev = self.lp.evaluate_with_estimate(&StageInput {
            t_s: t,
            r: &r,
            q: &s.q,
            q_dot: &s.q_dot,
            e_int: &s.error_integral,
            estimate: &s.estimate,
        });
        self.current.q_ddot = self.lp.accelerations(&self.current.ev);
    }

    /// [`Self::refresh`] for a sampled controller: the law at the current tick when it
    /// is a control instant (kept as the preview that the next step commits), and the
    /// plant under the torque that acts now.
    fn refresh_sampled(&mut self) {
        let s = self.state;
        let r = self.reference.at(2 * s.substep);
        let t = self.time();
        let lp = &self.lp;
        let Some(hw) = self.sampled.as_mut() else {
            return;
        };
        let preview = hw
            .instant_due()
            .then(|| hw.compute_instant(lp, &r, &s.q, &s.q_dot, &s.error_integral, &s.estimate));
        hw.set_preview(preview);
        let command = hw
            .latest()
            .map_or(Evaluation::placeholder().command, |p| p.command);
        let lag = hw.lag_rate() > 0.0;
        let actuator_torque = hw.actuator_torque();
        let (tau_in, saturated) = self.held_input();
        let applied = if lag { actuator_torque } else { tau_in };
        self.current.ev = self
            .lp
            .evaluate_applied(t, &s.q, &s.q_dot, applied, saturated, command);
        self.current.q_ddot = self.lp.accelerations_general(&self.current.ev);
    }

    /// A sampled controller's held command after the torque limit (τ_in), and which
    /// joints the limit clamped; zeros for the continuous law.
    fn held_input(&self) -> ([f64; N], [bool; N]) {
        let mut tau = self
            .sampled
            .as_ref()
            .map_or([0.0; N], SampledLoop::held_command);
        let saturated = self.lp.actuators.apply(&mut tau);
        (tau, saturated)
    }

    // ---- reading ----

    /// The sampled controller's state (None: the continuous law).
    pub fn sampled(&self) -> Option<&SampledLoop> {
        self.sampled.as_ref()
    }

    /// The state.
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// The gait in use.
    pub fn gait(&self) -> &Gait {
        self.reference.gait()
    }

    /// The controller in use.
    pub fn controller(&self) -> &ControllerParams {
        &self.lp.controller
    }

    /// The disturbance in use.
    pub fn disturbance(&self) -> &DisturbanceParams {
        self.lp.disturbance()
    }

    /// The actuator limits in use.
    pub fn actuators(&self) -> &ActuatorParams {
        &self.lp.actuators
    }

    /// The plant (the real biped), for the current labeling of the legs.
    pub fn plant(&self) -> &BipedModel {
        &self.lp.plant
    }

    /// The plant's link parameters p ([`regressor`]), for the current roles of the
    /// legs: what the adaptive law's estimate ([`SimState::estimate`]) tries to learn.
    pub fn plant_parameters(&self) -> [f64; regressor::NUM_PARAMS] {
        regressor::physical_parameters(&self.lp.plant)
    }

    /// The model the controller uses.
    pub fn controller_model(&self) -> &BipedModel {
        &self.lp.controller_model
    }

    /// Plant mismatch and friction for the current labeling of the legs (link and
    /// joint indices name the current roles: index 0 is the current stance shank).
    pub fn plant_params(&self) -> &PlantParams {
        &self.lp.plant_params
    }

    /// The run parameters.
    pub fn params(&self) -> &SimParams {
        &self.params
    }

    /// Whether the reference is tabulated (see [`ReferenceTable`]).
    pub fn reference_is_tabulated(&self) -> bool {
        self.reference.is_tabulated()
    }

    /// Whether a model or gait change waits for the next step.
    pub fn has_pending_change(&self) -> bool {
        self.pending.is_some()
    }

    /// The integrator step actually used, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Integrator steps per walking step.
    pub fn substeps_per_step(&self) -> usize {
        self.substeps_per_step
    }

    /// Local time within the current step, s.
    pub fn local_time(&self) -> f64 {
        self.state.substep as f64 * self.dt_s
    }

    /// Global time, s.
    pub fn time(&self) -> f64 {
        self.state.step_start_s + self.local_time()
    }

    /// Whether the requested number of steps has been walked.
    pub fn finished(&self) -> bool {
        self.ground_end.is_some()
            || (self.state.step + 1 >= self.params.steps
                && self.state.substep >= self.substeps_per_step)
    }

    /// The plant's joint positions in the stance frame.
    pub fn pose(&self) -> Pose {
        self.lp
            .plant
            .pose_from_trig(&self.current.ev.sin, &self.current.ev.cos)
    }

    /// The desired posture at the current time, in the stance frame.
    pub fn desired_pose(&self) -> Pose {
        let r = self.reference.at(2 * self.state.substep);
        self.lp.plant.pose(&coords::theta_from_q(&r.q))
    }

    // ---- changing ----

    /// A new control law, at once.
    pub fn set_controller(&mut self, controller: ControllerParams) -> Result<(), ParamError> {
        controller.validate()?;
        for (key, new, old) in [
            (
                "controller.rate_hz",
                controller.rate_hz,
                self.lp.controller.rate_hz,
            ),
            (
                "controller.delay_s",
                controller.delay_s,
                self.lp.controller.delay_s,
            ),
        ] {
            if new != old {
                return Err(ParamError::unusable(
                    key,
                    "the controller's clock is set when a run starts: a new rate or delay \
                     takes effect on reset",
                ));
            }
        }
        self.lp.controller = controller;
        self.refresh();
        Ok(())
    }

    /// A new disturbance, at once.
    pub fn set_disturbance(&mut self, disturbance: DisturbanceParams) -> Result<(), ParamError> {
        disturbance.validate()?;
        self.lp.set_disturbance(disturbance);
        self.refresh();
        Ok(())
    }

    /// New actuator limits, at once.
    pub fn set_actuators(&mut self, actuators: ActuatorParams) -> Result<(), ParamError> {
        actuators.validate()?;
        let sensors = self
            .sampled
            .as_ref()
            .map(|hw| hw.spec().sensors)
            .unwrap_or_default();
        let spec = super::sampled::SampledSpec::new(
            &self.lp.controller,
            &sensors,
            &actuators,
            self.dt_s,
            self.params.dt_s,
        )?;
        let (tau_in, _) = self.held_input();
        if let (Some(hw), Some(spec)) = (self.sampled.as_mut(), spec) {
            hw.set_lag_rate(spec.lag_rate, tau_in);
        }
        self.lp.set_actuators(actuators);
        self.refresh();
        Ok(())
    }

    /// A new run length and divergence bound, at once (dt and the initial state are
    /// kept: they apply to a new simulation).
    pub fn set_run_limits(
        &mut self,
        steps: usize,
        max_joint_speed_radps: f64,
    ) -> Result<(), ParamError> {
        let params = SimParams {
            steps,
            max_joint_speed_radps,
            ..self.params
        };
        params.validate(self.gait().period())?;
        self.params = params;
        Ok(())
    }

    /// Replaces the gait at once; the step period must stay the same (the step clock
    /// and dt depend on it), otherwise the gait is refused.
    pub fn set_gait(&mut self, gait: Gait) -> Result<(), ParamError> {
        if gait.period() != self.gait().period() {
            return Err(ParamError::unusable(
                "gait.step_period_s",
                "a new step period takes effect on reset, not during a run",
            ));
        }
        self.reference = Arc::new(ReferenceTable::new(gait, self.substeps_per_step));
        self.refresh();
        Ok(())
    }

    /// Schedules a new model (the controller's), plant and gait for the start of the
    /// next step; a step in progress keeps the ones it started with. The plant's
    /// per-leg values name the physical legs as a preset does (indices for step 0,
    /// leg A on the ground); they are relabeled to the stance leg of the step they
    /// start in.
    pub fn schedule_next_step(
        &mut self,
        model: ModelParams,
        plant: PlantParams,
        gait: Gait,
    ) -> Result<(), ParamError> {
        model.build()?;
        plant.build(&model)?;
        self.params.validate(gait.period())?;
        if self.sampled.is_some() && gait.period() != self.gait().period() {
            return Err(ParamError::unusable(
                "gait.step_period_s",
                "with a sampled controller the integrator's step stays on the controller's \
                 clock: a new step period takes effect on reset",
            ));
        }
        self.pending = Some(Pending { model, plant, gait });
        Ok(())
    }

    // ---- stepping ----

    /// Advances by one integrator step; relabels the legs first when a step has ended
    /// and more remain. Returns the step's end record when this step completed one.
    /// Does nothing once [`Self::finished`].
    pub fn advance(&mut self) -> Result<Option<StepEnd>, SimError> {
        let end = self.advance_advised()?;
        self.check_ground();
        Ok(end)
    }

    /// [`Self::advance`] with its failures advised, before the ground's checks.
    fn advance_advised(&mut self) -> Result<Option<StepEnd>, SimError> {
        let adaptive = self.lp.controller.kind == super::ControllerKind::Adaptive;
        let clock = self
            .sampled
            .as_ref()
            .map(|hw| (hw.spec().rate_hz, hw.spec().delay_s));
        self.advance_one()
            .map_err(|failure| match failure {
                e @ (SimError::Adaptive { .. } | SimError::Sampled { .. }) => e,
                e if adaptive => SimError::Adaptive {
                    failure: Box::new(e),
                },
                e => e,
            })
            .map_err(|failure| match (failure, clock) {
                (e @ SimError::Sampled { .. }, _) => e,
                (e, Some((rate_hz, delay_s))) => SimError::Sampled {
                    rate_hz,
                    delay_s,
                    failure: Box::new(e),
                },
                (e, None) => e,
            })
    }

    fn advance_one(&mut self) -> Result<Option<StepEnd>, SimError> {
        if self.finished() {
            return Ok(None);
        }
        if self.state.substep >= self.substeps_per_step {
            let impact = self.heel_strike() == HeelStrike::Impact;
            self.relabel()?;
            if impact {
                // the impact is an instant: its own sample, at the time of the one before
                return Ok(None);
            }
        }
        if self.sampled.is_some() {
            return self.advance_sampled();
        }
        let h = self.dt_s;
        let i0 = 2 * self.state.substep;
        let s = self.state;
        let at = At {
            t_s: self.time(),
            step: s.step,
        };
        let x0 = pack(&s.q, &s.q_dot, &s.error_integral, &s.estimate);
        let q_ddot0 = self
            .current
            .q_ddot
            .clone()
            .map_err(|e| failure::blame_singular(e, &x0, at));
        let q_ddot0 = q_ddot0.map_err(|e| self.blame_saturation(e))?;
        let r0 = self.reference.at(i0);
        let k1 = pack(
            &s.q_dot,
            &q_ddot0,
            &std::array::from_fn(|i| s.q[i] - r0.q[i]),
            &self.current.ev.estimate_rate,
        );
        let mut saturated = self.current.ev.saturated;
        let adaptive = self.lp.controller.kind == super::ControllerKind::Adaptive;
        let lp = &self.lp;
        let reference = &self.reference;
        let x1 = self
            .params
            .integrator
            .step_leading(&x0, &k1, h, integrated_len(adaptive), |c, x| {
                let (q, qd, ei, est) = unpack(x);
                let r = reference.at(i0 + c);
                let t = s.step_start_s + (i0 + c) as f64 * 0.5 * h;
                let (qdd, sat, est_rate) = lp
                    .stage_derivative(&StageInput {
                        t_s: t,
                        r: &r,
                        q: &q,
                        q_dot: &qd,
                        e_int: &ei,
                        estimate: &est,
                    })
                    .map_err(|e| failure::blame_singular(e, x, at))?;
                for (acc, now) in saturated.iter_mut().zip(sat) {
                    *acc |= now;
                }
                Ok(pack(
                    &qd,
                    &qdd,
                    &std::array::from_fn(|i| q[i] - r.q[i]),
                    &est_rate,
                ))
            })
            .map_err(|e| self.blame_saturation(e))?;
        // a failed step leaves the state as it was: the last good one
        let last_saturation_s = self.check_step(&x1, saturated)?;
        let (q, q_dot, e_int, estimate) = unpack(&x1);
        self.state.q = q;
        self.state.q_dot = q_dot;
        self.state.error_integral = e_int;
        if self.lp.controller.kind == super::ControllerKind::Adaptive {
            // the projection stops a rate at a bound; a step may still overshoot it
            self.state.estimate =
                EstimateLaw::new(&self.lp.controller, &self.lp.controller_model).clamp(&estimate);
        }
        self.state.last_saturation_s = last_saturation_s;
        self.state.substep += 1;
        self.refresh();
        Ok(self.step_end())
    }

    /// The step's end record when the integrator step just taken completed one.
    fn step_end(&self) -> Option<StepEnd> {
        if self.state.substep == self.substeps_per_step {
            let r = self.reference.at(2 * self.state.substep);
            let (error, _) = tracking_error(&self.state.q, &self.state.q_dot, &r);
            return Some(StepEnd {
                step: self.state.step,
                t_s: self.time(),
                error,
                swing_tip: self.pose().swing_tip,
            });
        }
        None
    }

    /// One integrator step under a sampled controller ([`super::sampled`]): the held
    /// command τ_in (the instant at this tick included) drives the plant, directly or
    /// through the actuators' lag integrated with (q, q̇); the instant and the law's
    /// own state are committed only once the step succeeded, so a failed step leaves
    /// everything as it was.
    fn advance_sampled(&mut self) -> Result<Option<StepEnd>, SimError> {
        let h = self.dt_s;
        let i0 = 2 * self.state.substep;
        let s = self.state;
        let at = At {
            t_s: self.time(),
            step: s.step,
        };
        let (lag, tau_a0) = self
            .sampled
            .as_ref()
            .map_or((0.0, [0.0; N]), |hw| (hw.lag_rate(), hw.actuator_torque()));
        let (tau_in, saturated) = self.held_input();
        let lag_rate_of =
            |ta: &[f64; N]| -> [f64; N] { std::array::from_fn(|i| lag * (tau_in[i] - ta[i])) };
        let x0 = pack(&s.q, &s.q_dot, &tau_a0, &s.estimate);
        let q_ddot0 = self
            .current
            .q_ddot
            .clone()
            .map_err(|e| failure::blame_singular(e, &x0, at));
        let q_ddot0 = q_ddot0.map_err(|e| self.blame_saturation(e))?;
        // the sampled loop moves no estimate: p̂'s rates are zero, its lanes not summed
        let no_rate = [0.0; regressor::NUM_PARAMS];
        let k1 = pack(&s.q_dot, &q_ddot0, &lag_rate_of(&tau_a0), &no_rate);
        let command = self.current.ev.command;
        let lp = &self.lp;
        let x1 = self
            .params
            .integrator
            .step_leading(&x0, &k1, h, integrated_len(false), |c, x| {
                let (q, qd, ta, _) = unpack(x);
                let t = s.step_start_s + (i0 + c) as f64 * 0.5 * h;
                let applied = if lag > 0.0 { ta } else { tau_in };
                let ev = lp.evaluate_applied(t, &q, &qd, applied, saturated, command);
                let qdd = lp
                    .accelerations_general(&ev)
                    .map_err(|e| failure::blame_singular(e, x, at))?;
                Ok(pack(&qd, &qdd, &lag_rate_of(&ta), &no_rate))
            })
            .map_err(|e| self.blame_saturation(e))?;
        let (q, q_dot, tau_a, _) = unpack(&x1);
        // the check sees the law's ∫e and p̂, not τ_a in their slots
        let check = pack(&q, &q_dot, &s.error_integral, &s.estimate);
        let last_saturation_s = self.check_step(&check, saturated)?;
        if let Some(hw) = self.sampled.as_mut() {
            if let Some(instant) = hw.commit() {
                self.state.error_integral = instant.error_integral_next;
                self.state.estimate = instant.estimate_next;
            }
            hw.set_actuator_torque(tau_a);
            hw.tick_done();
        }
        self.state.q = q;
        self.state.q_dot = q_dot;
        self.state.last_saturation_s = last_saturation_s;
        self.state.substep += 1;
        self.refresh();
        Ok(self.step_end())
    }

    /// The state `x1` after the integrator step that starts at the current state,
    /// checked (finite, within the speed bound, the hip above the ground), and the
    /// joints' last saturation times with this step's (`saturated`): they count for
    /// the blame of a failure in this very step.
    fn check_step(&self, x1: &StateVector, saturated: [bool; N]) -> Result<[f64; N], SimError> {
        let h = self.dt_s;
        let now = self.state.step_start_s + (self.state.substep as f64) * h;
        let mut last_saturation_s = self.state.last_saturation_s;
        for (i, sat) in saturated.into_iter().enumerate() {
            if sat {
                last_saturation_s[i] = now;
            }
        }
        let at = At {
            t_s: self.state.step_start_s + (self.state.substep + 1) as f64 * h,
            step: self.state.step,
        };
        failure::check_state(
            x1,
            self.params.max_joint_speed_radps,
            &self.lp.plant.links,
            at,
        )
        .map_err(|e| {
            failure::blame_saturation(
                e,
                &last_saturation_s,
                &self.lp.actuators.torque_limit_nm,
                at,
            )
        })?;
        Ok(last_saturation_s)
    }

    fn blame_saturation(&self, e: SimError) -> SimError {
        failure::blame_saturation(
            e,
            &self.state.last_saturation_s,
            &self.lp.actuators.torque_limit_nm,
            At {
                t_s: self.time(),
                step: self.state.step,
            },
        )
    }

    /// End of step: eq. (13) on q, q̇ = 0 (eq. 13 on q̇ for a measured gait), ∫e = 0, clock restarted, stance foot moved;
    /// per-leg plant values follow the physical legs; scheduled changes take over.
    fn relabel(&mut self) -> Result<(), SimError> {
        let heel_strike = self.heel_strike();
        let rates_after = match heel_strike {
            HeelStrike::Reset => [0.0; N],
            // eq. (13) is linear, so it maps q̇ as it maps q: a measured gait's rates
            // at heel strike are not zero
            HeelStrike::Carry => coords::relabel(&self.state.q_dot),
            HeelStrike::Impact => coords::relabel(&coords::q_from_theta(&self.impact()?)),
        };
        let tip = self.pose().swing_tip;
        self.state.step_start_s += self.gait().period();
        let new_stance_leg = 1 - self.state.stance_leg;
        if let Some(p) = self.pending.take() {
            // the preset labeling is that of leg A on the ground (stance_leg 0)
            let plant_params = if new_stance_leg == 1 {
                p.plant.relabeled()
            } else {
                p.plant
            };
            let (Ok(model), Ok(plant)) = (p.model.build(), plant_params.build(&p.model)) else {
                unreachable!("checked by schedule_next_step")
            };
            self.lp.set_models(model, plant);
            self.lp.plant_params = plant_params;
            self.model_params = p.model;
            self.substeps_per_step = substeps_per_step(p.gait.period(), self.params.dt_s);
            self.dt_s = p.gait.period() / self.substeps_per_step as f64;
            self.reference = Arc::new(ReferenceTable::new(p.gait, self.substeps_per_step));
        } else {
            // the legs swap roles: per-leg plant parameters follow the physical leg
            let swapped = self.lp.plant_params.relabeled();
            if swapped != self.lp.plant_params {
                #[expect(
                    clippy::expect_used,
                    reason = "the relabeled plant swaps the per-leg errors of a plant that validated; the bounds are the same for both legs"
                )]
                let plant = swapped
                    .build(&self.model_params)
                    .expect("a relabeled valid plant is valid");
                self.lp.plant_params = swapped;
                let model = self.lp.controller_model.clone();
                self.lp.set_models(model, plant);
            }
        }
        let s = &mut self.state;
        s.stance_x_m += tip[0];
        s.q = coords::relabel(&s.q);
        s.q_dot = rates_after;
        s.error_integral = [0.0; N];
        s.estimate = regressor::relabel(&s.estimate);
        s.step += 1;
        s.substep = 0;
        s.stance_leg = new_stance_leg;
        if let Some(hw) = self.sampled.as_mut() {
            hw.relabel();
        }
        self.refresh();
        Ok(())
    }

    /// What heel strike does now: `ground.heel_strike`, else the gait's own
    /// ([`Gait::keeps_rates_at_switch`]).
    fn heel_strike(&self) -> HeelStrike {
        self.ground
            .heel_strike_for(self.gait().keeps_rates_at_switch())
    }

    /// The rigid impact of the swing tip on the plant ([`super::impact`]) at the state
    /// now (the step's end): θ̇⁺, old labels, recorded for [`Self::take_impact`]; an
    /// error where the old stance foot would not leave the ground.
    fn impact(&mut self) -> Result<[f64; N], SimError> {
        let s = &self.state;
        let theta = coords::theta_from_q(&s.q);
        let theta_dot = coords::theta_from_q(&s.q_dot);
        let t_s = self.time();
        // D_e is positive definite wherever D is; the system fails only on a state
        // that is no longer finite
        let out = impact::impact_map(&self.lp.plant, &theta, &theta_dot)
            .ok_or(SimError::SingularInertia { pivot: 0 })?;
        if !out.stance_foot_lifts() {
            return Err(SimError::DoubleSupport {
                t_s,
                step: s.step,
                stance_ankle_rate_mps: out.stance_ankle_velocity[1],
            });
        }
        self.last_impact = Some(HeelStrikeImpact {
            step: s.step,
            t_s,
            impulse_ns: out.impulse,
            kinetic_energy_before_j: out.kinetic_energy_before,
            kinetic_energy_lost_j: out.energy_lost(),
            stance_ankle_velocity_mps: out.stance_ankle_velocity,
        });
        Ok(out.theta_dot)
    }

    /// What heel strike does from the next one on (`ground.heel_strike`).
    pub fn set_ground(&mut self, ground: GroundParams, sole: FeasibilityParams) {
        self.ground = ground;
        let foot = (ground.contact == Contact::Foot).then_some(sole);
        if self.lp.foot() != foot.as_ref() {
            self.lp.set_foot(foot);
            self.refresh();
        }
    }

    /// How the ground ended the run (`ground.contact = "foot"`), if it did.
    pub fn ground_end(&self) -> Option<GroundEnd> {
        self.ground_end
    }

    /// With a foot, after an integrator step: whether the ground ends the run there
    /// (module doc of [`super::foot`]): the foot lifts (no ankle torque keeps the
    /// ground pushing, or the normal force is not up), it slips (|F_x| > μ F_y), or
    /// the biped falls (its hip below half the leg's length, or its torso more than
    /// 60° from upright); the cause is what the ground could not give first (an edge
    /// of the sole, else the slip or the lift).
    fn check_ground(&mut self) {
        let Some(sole) = self.lp.foot().copied() else {
            return;
        };
        if self.ground_end.is_some() {
            return;
        }
        let contact = self.current.ev.sole;
        if matches!(contact, SoleContact::Heel | SoleContact::Toe) && self.first_limit.is_none() {
            self.first_limit = Some(contact);
        }
        // what the sample would say of the ground and the hip, without the rest of it
        let ev = &self.current.ev;
        let theta_ddot = match &self.current.q_ddot {
            Ok(q_ddot) => coords::theta_from_q(q_ddot),
            Err(_) => [f64::NAN; N],
        };
        // only the force is read here (the sole's edges are the evaluation's, `sole`):
        // the ankle torque, which moves only the centre of pressure, is not needed
        let ground = super::feasibility::ground_reaction_from_trig(
            &self.lp.plant,
            &ev.sin,
            &ev.cos,
            &ev.theta_dot,
            &theta_ddot,
            0.0,
        );
        let hip_height = self.lp.plant.pose_from_trig(&ev.sin, &ev.cos).hip[1];
        let [fx, fy] = ground.force_n;
        let cause = if contact == SoleContact::Lifts || fy.is_nan() || fy <= 0.0 {
            Some(FallCause::Lift)
        } else if fx.abs() > sole.friction_coefficient * fy {
            Some(FallCause::Slip)
        } else {
            None
        };
        let links = self.lp.plant.links;
        let leg = links[0].length_m + links[1].length_m;
        let torso = coords::theta_from_q(&self.state.q)[2];
        let fell = hip_height < 0.5 * leg || torso.abs() > 60f64.to_radians();
        if cause.is_none() && !fell {
            return;
        }
        let first = match self.first_limit {
            Some(SoleContact::Toe) => Some(FallCause::TipToe),
            Some(SoleContact::Heel) => Some(FallCause::TipHeel),
            _ => None,
        };
        self.ground_end = Some(GroundEnd {
            t_s: self.time(),
            fell: fell && cause.is_none(),
            // what the ground could not give first: an edge of the sole given before
            // the slip or the lift that ended the run
            cause: first.or(cause),
        });
    }

    /// The heel strike impact since the last call, if there was one (runs with
    /// `ground.heel_strike = "impact"`; the run loops hand it to their sink).
    pub fn take_impact(&mut self) -> Option<HeelStrikeImpact> {
        self.last_impact.take()
    }
}

#[cfg(test)]
mod ground_tests {
    use super::*;

    /// A ground that would have to pull (F_y ≤ 0) ends the run as a lift even where
    /// the sole's clamp held the ankle (the integrated state's accelerations are what
    /// the check reads), and one that pushes with room to spare does not.
    #[test]
    fn a_ground_that_would_pull_is_a_lift_whatever_the_sole_said() {
        let mut config = crate::Config::default();
        config.ground.contact = Contact::Foot;
        let mut sim = Simulation::from_config(&config).expect("case 1 on a foot validates");
        sim.check_ground();
        assert_eq!(sim.ground_end(), None, "the start stands");
        // accelerations that throw the centre of mass down faster than gravity
        let ev = &sim.current.ev;
        let pulling = [1.0, -1.0]
            .into_iter()
            .flat_map(|sign| (0..N).map(move |j| (sign, j)))
            .map(|(sign, j)| {
                let mut q_ddot = [0.0; N];
                q_ddot[j] = sign * 2000.0;
                q_ddot
            })
            .find(|q_ddot| {
                let f = crate::feasibility::ground_reaction_from_trig(
                    &sim.lp.plant,
                    &ev.sin,
                    &ev.cos,
                    &ev.theta_dot,
                    &coords::theta_from_q(q_ddot),
                    0.0,
                );
                f.force_n[1] < 0.0
            })
            .expect("some joint's acceleration pulls the ground");
        // no edge of the sole was given before: the lift is the first thing refused
        sim.first_limit = None;
        sim.current.ev.sole = SoleContact::Holds;
        sim.current.q_ddot = Ok(pulling);
        sim.check_ground();
        let end = sim.ground_end().expect("the ground cannot pull");
        assert_eq!(end.cause, Some(FallCause::Lift));
        assert!(!end.fell);
    }
}
