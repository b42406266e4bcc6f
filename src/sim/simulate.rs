//! Closed-loop simulation and multi-step walking.
//!
//! Fixed-step classic RK4 on the plant; the controller and the disturbance are
//! evaluated inside every RK4 stage. The state is (q, q̇, ∫e): the SMC error integral
//! is integrated with the same scheme. At the end of each step (local t = T_c):
//! the legs are relabeled with eq. (13), the velocities reset to zero (as the paper
//! does: no impact model, Section II-C), the step clock and the error integral
//! restart (the sliding surface of eq. 42 is defined over one step's reference, and
//! after relabeling the error of joint i belongs to another physical joint), and the
//! stance foot moves forward in the world to where the old swing tip was.

use serde::{Deserialize, Serialize};

use super::config::Config;
use nalgebra::Vector5;

use super::controller::{Command, ControllerParams, tracking_error};
use super::coords;
use super::disturbance::DisturbanceParams;
use super::dynamics::{EomTerms, solve_spd};
use super::error::{ParamError, SimError};
use super::gait::{Gait, Reference};
use super::model::{BipedModel, JOINT_NAMES, ModelParams, N, Pose};
use super::plant::{ActuatorParams, PlantParams};

/// Integration and run parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimParams {
    /// RK4 time step in s (default 0.001). If it does not divide T_c, it is rounded
    /// down so that a whole number of steps fills T_c (the summary reports the one used).
    pub dt_s: f64,
    /// Number of walking steps (default 1).
    pub steps: usize,
    /// Initial relative angles q0..q4 in degrees (default the paper's −10, 15, −25, −10, 15).
    pub initial_q_deg: [f64; N],
    /// Initial relative rates in rad/s (default 0).
    pub initial_q_dot_radps: [f64; N],
    /// A joint faster than this (rad/s) stops the run as diverged (default 100).
    pub max_joint_speed_radps: f64,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            steps: 1,
            initial_q_deg: [-10.0, 15.0, -25.0, -10.0, 15.0],
            initial_q_dot_radps: [0.0; N],
            max_joint_speed_radps: 100.0,
        }
    }
}

impl SimParams {
    /// Checks the values against the step period T_c.
    pub fn validate(&self, step_period_s: f64) -> Result<(), ParamError> {
        if !self.dt_s.is_finite() || self.dt_s <= 0.0 || self.dt_s > step_period_s {
            return Err(ParamError::new(
                "simulation.dt_s",
                format!(
                    "must be > 0 and at most T_c = {step_period_s} s (got {}); 0.001 is the default",
                    self.dt_s
                ),
            ));
        }
        if step_period_s / self.dt_s > 1e8 {
            return Err(ParamError::new(
                "simulation.dt_s",
                format!(
                    "{} s is too small: more than 1e8 steps per walking step",
                    self.dt_s
                ),
            ));
        }
        if self.steps == 0 {
            return Err(ParamError::new("simulation.steps", "must be at least 1"));
        }
        for i in 0..N {
            if !self.initial_q_deg[i].is_finite() {
                return Err(ParamError::new(
                    format!("simulation.initial_q_deg[{i}]"),
                    "must be finite",
                ));
            }
            if !self.initial_q_dot_radps[i].is_finite() {
                return Err(ParamError::new(
                    format!("simulation.initial_q_dot_radps[{i}]"),
                    "must be finite",
                ));
            }
        }
        if self.max_joint_speed_radps.is_nan() || self.max_joint_speed_radps <= 0.0 {
            return Err(ParamError::new(
                "simulation.max_joint_speed_radps",
                format!("must be > 0 (got {})", self.max_joint_speed_radps),
            ));
        }
        Ok(())
    }
}

/// The mutable state of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimState {
    /// Step index, 0-based.
    pub step: usize,
    /// RK4 steps taken within the current step; local time = `substep` · dt.
    pub substep: usize,
    /// Relative angles q in rad.
    pub q: [f64; N],
    /// Relative rates q̇ in rad/s.
    pub q_dot: [f64; N],
    /// ∫e over the current step, rad·s.
    pub error_integral: [f64; N],
    /// World x of the stance foot in m.
    pub stance_x_m: f64,
    /// Which physical leg (0 or 1) is the stance leg; it flips at each relabeling.
    pub stance_leg: usize,
    /// Global time at which the current step started, s.
    pub step_start_s: f64,
    /// Last time each joint's torque was at its limit, s (−∞: never).
    pub last_saturation_s: [f64; N],
}

/// Everything recorded at one time step: one CSV row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Global time in s.
    pub t_s: f64,
    /// Step index, 0-based.
    pub step: usize,
    /// Which physical leg is the stance leg (0 or 1).
    pub stance_leg: usize,
    /// q in rad.
    pub q: [f64; N],
    /// q_d in rad.
    pub q_des: [f64; N],
    /// q̇ in rad/s.
    pub q_dot: [f64; N],
    /// e = q − q_d in rad.
    pub error: [f64; N],
    /// Joint torques τ_q applied by the actuators (the controller's, clamped to the
    /// actuator limits), N·m.
    pub tau: [f64; N],
    /// Which joints are at their torque limit.
    pub saturated: [bool; N],
    /// Joint friction torques (plant side), N·m.
    pub friction: [f64; N],
    /// Disturbance torques in N·m (plant side).
    pub disturbance: [f64; N],
    /// Sliding surface s (eq. 42).
    pub sliding_surface: [f64; N],
    /// Hip in the world frame, m.
    pub hip_world: [f64; 2],
    /// Swing tip in the world frame, m.
    pub swing_tip_world: [f64; 2],
    /// World x of the stance foot, m.
    pub stance_x_m: f64,
    /// Desired hip and swing tip in the world frame, m.
    pub hip_des_world: [f64; 2],
    /// Desired swing tip in the world frame, m.
    pub swing_tip_des_world: [f64; 2],
    /// Total mechanical energy K + P of the plant, J.
    pub energy_j: f64,
}

/// State at the end of one step, before relabeling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepEnd {
    /// Step index.
    pub step: usize,
    /// Global time, s.
    pub t_s: f64,
    /// e = q − q_d at local t = T_c, rad.
    pub error: [f64; N],
    /// Swing tip in the stance frame at T_c, m.
    pub swing_tip: [f64; 2],
}

/// A closed-loop simulation of the walking biped.
#[derive(Clone, Debug)]
pub struct Simulation {
    /// The plant (the real biped).
    pub plant: BipedModel,
    /// The model the controller uses (equal to the plant unless mismatched on purpose).
    pub controller_model: BipedModel,
    /// The gait (change it with [`Simulation::set_gait`]).
    gait: Gait,
    /// q_d, q̇_d, q̈_d at every half step of the step clock: RK4 needs t, t + h/2, t + h.
    reference_table: Vec<Reference>,
    /// The control law.
    pub controller: ControllerParams,
    /// The disturbance.
    pub disturbance: DisturbanceParams,
    /// Plant mismatch and friction (relabeled with the legs).
    pub plant_params: PlantParams,
    /// Actuator limits.
    pub actuators: ActuatorParams,
    model_params: ModelParams,
    /// Run parameters.
    pub params: SimParams,
    /// The state.
    pub state: SimState,
    dt_s: f64,
    substeps_per_step: usize,
    step_ends: Vec<StepEnd>,
    /// Model, plant and gait that take over at the next relabeling.
    pending: Option<(ModelParams, PlantParams, Gait)>,
}

/// Time derivative of (q, q̇, ∫e) and what produced it.
struct Derivative {
    q_ddot: [f64; N],
    error: [f64; N],
    saturated: [bool; N],
}

/// Torques at one state: the controller's τ_q, the disturbance, and the plant's D
/// and C θ̇ + G (for the energy and the solve).
struct Evaluation {
    command: Command,
    tau: [f64; N],
    saturated: [bool; N],
    friction: [f64; N],
    disturbance: [f64; N],
    plant: EomTerms,
    theta_dot: [f64; N],
}

impl Simulation {
    /// Validates the configuration and sets up the initial state.
    pub fn new(config: &Config) -> Result<Self, ParamError> {
        let model = config.model.build()?;
        let gait = config.gait.build(&model)?;
        let plant = config.plant.build(&config.model)?;
        config.actuators.validate()?;
        config.controller.validate()?;
        config.disturbance.validate()?;
        config.simulation.validate(gait.period())?;
        let tc = gait.period();
        let substeps_per_step = ((tc / config.simulation.dt_s) - 1e-9).ceil().max(1.0) as usize;
        let dt_s = tc / substeps_per_step as f64;
        let state = SimState {
            step: 0,
            substep: 0,
            q: config.simulation.initial_q_deg.map(f64::to_radians),
            q_dot: config.simulation.initial_q_dot_radps,
            error_integral: [0.0; N],
            stance_x_m: 0.0,
            stance_leg: 0,
            step_start_s: 0.0,
            last_saturation_s: [f64::NEG_INFINITY; N],
        };
        let mut sim = Self {
            controller_model: model,
            plant,
            plant_params: config.plant,
            actuators: config.actuators,
            model_params: config.model,
            reference_table: Vec::new(),
            gait,
            controller: config.controller,
            disturbance: config.disturbance,
            params: config.simulation,
            state,
            dt_s,
            substeps_per_step,
            step_ends: Vec::new(),
            pending: None,
        };
        sim.fill_reference_table();
        Ok(sim)
    }

    fn fill_reference_table(&mut self) {
        let n = 2 * self.substeps_per_step;
        let half = self.dt_s / 2.0;
        self.reference_table = (0..=n)
            .map(|i| self.gait.reference(i as f64 * half))
            .collect();
    }

    /// The gait.
    pub fn gait(&self) -> &Gait {
        &self.gait
    }

    /// Replaces the gait; the step period must stay the same (the step clock and dt
    /// depend on it), otherwise the gait is refused.
    pub fn set_gait(&mut self, gait: Gait) -> Result<(), ParamError> {
        if gait.period() != self.gait.period() {
            return Err(ParamError::new(
                "gait.step_period_s",
                "a new step period takes effect on reset, not during a run",
            ));
        }
        self.gait = gait;
        self.fill_reference_table();
        Ok(())
    }

    /// Schedules a new model (the controller's), plant and gait for the start of the
    /// next step; a step in progress keeps the ones it started with.
    pub fn schedule_next_step(
        &mut self,
        model: ModelParams,
        plant: PlantParams,
        gait: Gait,
    ) -> Result<(), ParamError> {
        model.build()?;
        plant.build(&model)?;
        self.pending = Some((model, plant, gait));
        Ok(())
    }

    /// Whether a model or gait change waits for the next step.
    pub fn has_pending_change(&self) -> bool {
        self.pending.is_some()
    }

    /// The RK4 step actually used, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// RK4 steps per walking step.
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
        self.state.step + 1 >= self.params.steps && self.state.substep >= self.substeps_per_step
    }

    /// The states at the end of each completed step.
    pub fn step_ends(&self) -> &[StepEnd] {
        &self.step_ends
    }

    /// The reference at half-step index `half_index` (local time = index · dt/2).
    fn reference_at(&self, half_index: usize) -> &Reference {
        &self.reference_table[half_index.min(self.reference_table.len() - 1)]
    }

    /// Controller, disturbance and plant terms at one state.
    ///
    /// The controller's inverse dynamics τ_q = D_q a + C_q q̇ + G_q is evaluated as
    /// T⁻ᵀ (D T⁻¹a + C θ̇ + G), which is eq. (11) without forming the 5×5 products.
    // (t, q, q̇, ∫e) => τ_q, τ_dist, D, Cθ̇ + G
    #[inline]
    fn evaluate(
        &self,
        half_index: usize,
        q: &[f64; N],
        q_dot: &[f64; N],
        e_int: &[f64; N],
    ) -> Evaluation {
        let r = self.reference_at(half_index);
        let theta = coords::theta_from_q(q);
        let theta_dot = coords::theta_from_q(q_dot);
        let model_terms = self.controller_model.eom_terms(&theta, &theta_dot);
        let mut command = self.controller.command(q, q_dot, e_int, r);
        if !self.controller.ankle_actuated {
            let ti = coords::t_theta_q();
            let d_q = ti.transpose() * model_terms.mass_matrix * ti;
            let b = &model_terms.bias;
            let h_q = coords::tau_q_from_theta(&[b[0], b[1], b[2], b[3], b[4]]);
            command.accel = ControllerParams::passive_ankle_accel(&d_q, &h_q, &command.accel);
        }
        let accel_theta = Vector5::from(coords::theta_from_q(&command.accel));
        let id_theta = model_terms.mass_matrix * accel_theta + model_terms.bias;
        let id_q = coords::tau_q_from_theta(&[
            id_theta[0],
            id_theta[1],
            id_theta[2],
            id_theta[3],
            id_theta[4],
        ]);
        let mut tau = self.controller.finish(&id_q, &command);
        let saturated = self.actuators.apply(&mut tau);
        let t_global = self.state.step_start_s + half_index as f64 * 0.5 * self.dt_s;
        let disturbance = self.disturbance.torque(t_global, q_dot);
        let friction = self.plant_params.friction(q_dot);
        let plant = if self.plant.same_as(&self.controller_model) {
            model_terms
        } else {
            self.plant.eom_terms(&theta, &theta_dot)
        };
        Evaluation {
            command,
            tau,
            saturated,
            friction,
            disturbance,
            plant,
            theta_dot,
        }
    }

    // (t, q, q̇, ∫e) => q̈, e   (controller and disturbance inside)
    #[inline]
    fn derivative(
        &self,
        half_index: usize,
        q: &[f64; N],
        q_dot: &[f64; N],
        e_int: &[f64; N],
    ) -> Result<Derivative, SimError> {
        let ev = self.evaluate(half_index, q, q_dot, e_int);
        let applied: [f64; N] =
            std::array::from_fn(|i| ev.tau[i] + ev.disturbance[i] + ev.friction[i]);
        let rhs = Vector5::from(coords::tau_theta_from_q(&applied)) - ev.plant.bias;
        let theta_ddot = solve_spd(&ev.plant.mass_matrix, &rhs)?;
        let r = self.reference_at(half_index);
        Ok(Derivative {
            q_ddot: coords::q_from_theta(&theta_ddot),
            error: std::array::from_fn(|i| q[i] - r.q[i]),
            saturated: ev.saturated,
        })
    }

    /// What the CSV records at the current state.
    pub fn sample(&self) -> Sample {
        let s = &self.state;
        let half_index = 2 * s.substep;
        let r = *self.reference_at(half_index);
        let ev = self.evaluate(half_index, &s.q, &s.q_dot, &s.error_integral);
        let t_s = self.time();
        let (error, _) = tracking_error(&s.q, &s.q_dot, &r);
        let pose = self.pose();
        let world = |p: [f64; 2]| [s.stance_x_m + p[0], p[1]];
        let w = Vector5::from(ev.theta_dot);
        let kinetic = 0.5 * w.dot(&(ev.plant.mass_matrix * w));
        Sample {
            t_s,
            step: s.step,
            stance_leg: s.stance_leg,
            q: s.q,
            q_des: r.q,
            q_dot: s.q_dot,
            error,
            tau: ev.tau,
            saturated: ev.saturated,
            friction: ev.friction,
            disturbance: ev.disturbance,
            sliding_surface: ev.command.sliding_surface,
            hip_world: world(pose.hip),
            swing_tip_world: world(pose.swing_tip),
            stance_x_m: s.stance_x_m,
            hip_des_world: world(r.hip),
            swing_tip_des_world: world(r.swing_tip),
            energy_j: kinetic + self.plant.potential_energy(&coords::theta_from_q(&s.q)),
        }
    }

    /// The plant's joint positions in the stance frame.
    pub fn pose(&self) -> Pose {
        self.plant.pose(&coords::theta_from_q(&self.state.q))
    }

    /// The desired posture at the current time, in the stance frame.
    pub fn desired_pose(&self) -> Pose {
        let r = self.gait.reference(self.local_time());
        self.plant.pose(&coords::theta_from_q(&r.q))
    }

    /// Advances by one RK4 step; relabels the legs when a step ends and more remain.
    /// Does nothing once [`Self::finished`].
    pub fn advance(&mut self) -> Result<(), SimError> {
        if self.finished() {
            return Ok(());
        }
        if self.state.substep >= self.substeps_per_step {
            self.relabel();
        }
        let h = self.dt_s;
        let i0 = 2 * self.state.substep;
        let s = self.state;
        let pack = |q: &[f64; N], qd: &[f64; N], ei: &[f64; N]| -> [f64; 3 * N] {
            std::array::from_fn(|i| match i / N {
                0 => q[i],
                1 => qd[i - N],
                _ => ei[i - 2 * N],
            })
        };
        let x0 = pack(&s.q, &s.q_dot, &s.error_integral);
        let saturated = std::cell::Cell::new([false; N]);
        let f = |t: usize, x: &[f64; 3 * N]| -> Result<[f64; 3 * N], SimError> {
            let q: [f64; N] = std::array::from_fn(|i| x[i]);
            let qd: [f64; N] = std::array::from_fn(|i| x[N + i]);
            let ei: [f64; N] = std::array::from_fn(|i| x[2 * N + i]);
            let d = self.derivative(t, &q, &qd, &ei)?;
            let prev = saturated.get();
            saturated.set(std::array::from_fn(|i| prev[i] || d.saturated[i]));
            Ok(pack(&qd, &d.q_ddot, &d.error))
        };
        let axpy = |x: &[f64; 3 * N], k: &[f64; 3 * N], a: f64| -> [f64; 3 * N] {
            std::array::from_fn(|i| x[i] + a * k[i])
        };
        let k1 = f(i0, &x0).map_err(|e| self.located(e))?;
        let k2 = f(i0 + 1, &axpy(&x0, &k1, 0.5 * h)).map_err(|e| self.located(e))?;
        let k3 = f(i0 + 1, &axpy(&x0, &k2, 0.5 * h)).map_err(|e| self.located(e))?;
        let k4 = f(i0 + 2, &axpy(&x0, &k3, h)).map_err(|e| self.located(e))?;
        let x1: [f64; 3 * N] =
            std::array::from_fn(|i| x0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        self.state.q = std::array::from_fn(|i| x1[i]);
        self.state.q_dot = std::array::from_fn(|i| x1[N + i]);
        self.state.error_integral = std::array::from_fn(|i| x1[2 * N + i]);
        let now = self.state.step_start_s + (self.state.substep as f64) * h;
        for (i, sat) in saturated.get().into_iter().enumerate() {
            if sat {
                self.state.last_saturation_s[i] = now;
            }
        }
        self.state.substep += 1;
        self.check_divergence()
            .map_err(|e| self.blame_saturation(e))?;
        if self.state.substep == self.substeps_per_step {
            let r = *self.reference_at(2 * self.state.substep);
            let (error, _) = tracking_error(&self.state.q, &self.state.q_dot, &r);
            self.step_ends.push(StepEnd {
                step: self.state.step,
                t_s: self.time(),
                error,
                swing_tip: self.pose().swing_tip,
            });
        }
        Ok(())
    }

    /// A failure within 0.3 s of a joint's torque hitting its limit is reported as
    /// caused by the saturation.
    fn blame_saturation(&self, e: SimError) -> SimError {
        let now = self.time();
        let recent = (0..N)
            .filter(|&i| now - self.state.last_saturation_s[i] <= 0.3)
            .max_by(|&a, &b| {
                self.state.last_saturation_s[a].total_cmp(&self.state.last_saturation_s[b])
            });
        match recent {
            Some(i) if !matches!(e, SimError::Saturated { .. }) => SimError::Saturated {
                t_s: now,
                step: self.state.step,
                index: i,
                joint: JOINT_NAMES[i],
                limit_nm: self.actuators.torque_limit_nm[i],
                failure: e.to_string(),
            },
            _ => e,
        }
    }

    fn located(&self, e: SimError) -> SimError {
        match e {
            SimError::SingularInertia => SimError::Diverged {
                t_s: self.time(),
                step: self.state.step,
                index: 0,
                joint: JOINT_NAMES[0],
                what: "left the model: the inertia matrix is no longer positive definite".into(),
            },
            other => other,
        }
    }

    fn check_divergence(&self) -> Result<(), SimError> {
        let s = &self.state;
        let bound = self.params.max_joint_speed_radps;
        for i in 0..N {
            let what = if !s.q[i].is_finite() || !s.error_integral[i].is_finite() {
                Some(format!("angle became {}", s.q[i]))
            } else if !s.q_dot[i].is_finite() {
                Some(format!("speed became {}", s.q_dot[i]))
            } else if s.q_dot[i].abs() > bound {
                Some(format!(
                    "speed {:.1} rad/s exceeds {bound} rad/s",
                    s.q_dot[i].abs()
                ))
            } else {
                None
            };
            if let Some(what) = what {
                return Err(SimError::Diverged {
                    t_s: self.time(),
                    step: s.step,
                    index: i,
                    joint: JOINT_NAMES[i],
                    what,
                });
            }
        }
        // hip height: L₁ cos θ₁ + L₂ cos θ₂ (eq. 2), θ₁ = q₀, θ₂ = q₀ − q₁
        let links = &self.plant.links;
        let hip_y = links[0].length_m * s.q[0].cos() + links[1].length_m * (s.q[0] - s.q[1]).cos();
        if hip_y < 0.0 {
            return Err(SimError::Fell {
                t_s: self.time(),
                step: s.step,
                hip_height_m: hip_y,
            });
        }
        Ok(())
    }

    /// End of step: eq. (13) on q, q̇ = 0, ∫e = 0, clock restarted, stance foot moved.
    fn relabel(&mut self) {
        let tip = self.pose().swing_tip;
        self.state.step_start_s += self.gait.period();
        // the legs swap roles: per-leg plant parameters follow the physical leg
        let swapped = self.plant_params.relabeled();
        if swapped != self.plant_params {
            self.plant_params = swapped;
            if let Ok(plant) = self.plant_params.build(&self.model_params) {
                self.plant = plant;
            }
        }
        if let Some((model, plant, gait)) = self.pending.take() {
            let (Ok(m), Ok(p)) = (model.build(), plant.build(&model)) else {
                unreachable!("checked by schedule_next_step")
            };
            self.controller_model = m;
            self.plant = p;
            self.model_params = model;
            self.plant_params = plant;
            self.substeps_per_step =
                ((gait.period() / self.params.dt_s) - 1e-9).ceil().max(1.0) as usize;
            self.dt_s = gait.period() / self.substeps_per_step as f64;
            self.gait = gait;
            self.fill_reference_table();
        }
        let s = &mut self.state;
        s.stance_x_m += tip[0];
        s.q = coords::relabel(&s.q);
        s.q_dot = [0.0; N];
        s.error_integral = [0.0; N];
        s.step += 1;
        s.substep = 0;
        s.stance_leg = 1 - s.stance_leg;
    }
}

/// What a whole run produced.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// One sample per time step, from t = 0 to the end (or to the divergence).
    pub samples: Vec<Sample>,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// Why the run stopped early, if it did.
    pub error: Option<SimError>,
    /// The RK4 step used, s.
    pub dt_s: f64,
}

/// Runs a configuration for `config.simulation.steps` steps.
pub fn run(config: &Config) -> Result<RunOutput, ParamError> {
    let mut sim = Simulation::new(config)?;
    let total = sim.substeps_per_step() * sim.params.steps;
    let mut samples = Vec::with_capacity(total + 1);
    samples.push(sim.sample());
    let mut error = None;
    while !sim.finished() {
        if let Err(e) = sim.advance() {
            error = Some(e);
            break;
        }
        samples.push(sim.sample());
    }
    Ok(RunOutput {
        samples,
        step_ends: sim.step_ends().to_vec(),
        error,
        dt_s: sim.dt_s(),
    })
}
