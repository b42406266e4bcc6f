//! The closed loop at one state: the control law on the controller's model, the
//! actuator limits, the disturbance and friction on the plant side, and the plant's
//! accelerations. This is the hot path of every run; it allocates nothing and takes
//! the sines and cosines of θ once per evaluation.
//!
//! When the plant is the controller's model (the common case) one evaluation of D and
//! C θ̇ + G serves both. Then, with the ankle actuated and no torque at its limit, the
//! applied torque is τ = T⁻ᵀ(D a_θ + C θ̇ + G) − k·u (eq. 11, 37, 44), and the plant's
//! D θ̈ = T_qθᵀ(τ + τ_dist + τ_f) − (C θ̇ + G) (eq. 7, 10) reduces to
//! θ̈ = a_θ + D⁻¹ T_qθᵀ (τ_dist + τ_f − k·u): no solve at all for CTC without
//! disturbance, and one LDLᵀ solve of the residual otherwise. Any other case takes
//! the general path D θ̈ = T_qθᵀ τ_applied − (C θ̇ + G). Both are tested equal.

use nalgebra::{Matrix5, Vector5};

use super::controller::{Command, ControllerKind, ControllerParams, adaptive};
use super::coords;
use super::disturbance::DisturbanceParams;
use super::dynamics::{EomTerms, solve_spd};
use super::error::SimError;
use super::feasibility::FeasibilityParams;
use super::foot::{self, SoleContact};
use super::gait::Reference;
use super::model::{BipedModel, N};
use super::plant::{ActuatorParams, PlantParams};
use super::regressor::{self, NUM_PARAMS};

/// Everything the loop evaluates at one state (one RK4 stage, or one sample).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// What the control law asked for.
    pub command: Command,
    /// Torques applied by the actuators (after the limits), N·m.
    pub tau: [f64; N],
    /// Which joints are at their torque limit.
    pub saturated: [bool; N],
    /// Friction torques, N·m.
    pub friction: [f64; N],
    /// Disturbance torques, N·m.
    pub disturbance: [f64; N],
    /// The plant's D and C θ̇ + G.
    pub plant: EomTerms,
    /// sin θ and cos θ of the state.
    pub sin: [f64; N],
    /// See `sin`.
    pub cos: [f64; N],
    /// θ̇ of the state.
    pub theta_dot: [f64; N],
    /// The adaptive law's p̂̇ (zero for the other laws).
    pub estimate_rate: [f64; NUM_PARAMS],
    /// What the sole gave the ankle (always [`SoleContact::Holds`] for the pinned
    /// foot; [`super::foot`]).
    pub sole: SoleContact,
}

/// The control law and the plant of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    /// The model the controller uses (Table II unless edited).
    pub controller_model: BipedModel,
    /// The real biped.
    pub plant: BipedModel,
    plant_is_model: bool,
    /// The control law.
    pub controller: ControllerParams,
    /// The disturbance of eq. (50) (read it with [`Self::disturbance`], change it with
    /// [`Self::set_disturbance`], which keeps the memo right).
    disturbance: DisturbanceParams,
    /// Plant mismatch and friction.
    pub plant_params: PlantParams,
    /// Actuator limits (change them with [`Self::set_actuators`], which keeps the
    /// rotors' matrix right).
    pub actuators: ActuatorParams,
    /// The motors' reflected rotor inertia in θ ([`ActuatorParams::rotor_mass_matrix`]),
    /// added to the plant's D (and to the controller model's with
    /// `controller.knows_rotor`).
    rotor: Option<Matrix5<f64>>,
    /// The last two (t, A sin ωt) of the disturbance: RK4's stages meet each time twice.
    wave_memo: std::cell::Cell<[(f64, f64); 2]>,
    /// The stance foot's sole where the foot is not pinned (`ground.contact = "foot"`):
    /// the ankle torque is limited to it ([`super::foot`]).
    foot: Option<FeasibilityParams>,
}

/// τ of the control law on a model, before the actuator limits: the law's commanded
/// acceleration a (eq. 37 CTC, eq. 44 SMC), a replaced on the ankle by the passive
/// ankle's when it is unactuated, and τ = D_q a + C_q q̇ + G_q − k·u computed as
/// T⁻ᵀ(D T⁻¹a + C θ̇ + G) (eq. 11 without forming the 5×5 products).
// (state, ref, D, Cθ̇ + G) => command, τ
#[inline]
pub fn control_torque(
    controller: &ControllerParams,
    model_terms: &EomTerms,
    q: &[f64; N],
    q_dot: &[f64; N],
    e_int: &[f64; N],
    r: &Reference,
) -> (Command, [f64; N]) {
    let mut command = controller.command(q, q_dot, e_int, r);
    if !controller.ankle_actuated {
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
    let tau = controller.finish(&id_q, &command);
    (command, tau)
}

/// One instant of the closed loop as an integrator's stage reads it (the arguments
/// every stage function shares): the global time (for the disturbance, eq. 50), the
/// reference there, the joint state, the error integral ∫e (the integral term of
/// eq. 42) and the adaptive law's estimate p̂ (read only by that law).
#[derive(Clone, Copy, Debug)]
pub struct StageInput<'a> {
    /// Global time, s.
    pub t_s: f64,
    /// The desired trajectory at `t_s`.
    pub r: &'a Reference,
    /// Relative joint angles q, rad.
    pub q: &'a [f64; N],
    /// Their rates q̇, rad/s.
    pub q_dot: &'a [f64; N],
    /// The error integral ∫e, rad·s.
    pub e_int: &'a [f64; N],
    /// The adaptive law's estimate p̂ (ignored by the other laws).
    pub estimate: &'a [f64; NUM_PARAMS],
}

/// sin θ and cos θ of the absolute angles of `q` (eq. 6): the loop's trigonometry,
/// taken once per evaluation.
#[inline]
fn trig(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    let theta = coords::theta_from_q(q);
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for j in 0..N {
        (sin[j], cos[j]) = theta[j].sin_cos();
    }
    (sin, cos)
}

impl ClosedLoop {
    /// A loop from its parts (validated by the caller).
    pub fn new(
        controller_model: BipedModel,
        plant: BipedModel,
        controller: ControllerParams,
        disturbance: DisturbanceParams,
        plant_params: PlantParams,
        actuators: ActuatorParams,
    ) -> Self {
        let rotor = actuators.rotor_mass_matrix();
        let plant_is_model = plant.same_as(&controller_model) && rotor.is_none();
        Self {
            controller_model,
            plant,
            plant_is_model,
            controller,
            disturbance,
            plant_params,
            actuators,
            rotor,
            wave_memo: std::cell::Cell::new([(f64::NAN, 0.0); 2]),
            foot: None,
        }
    }

    /// The disturbance at global time `t_s`, from the memo when this time was just seen
    /// (the same value, bit for bit).
    #[inline]
    fn disturbance_at(&self, t_s: f64, q_dot: &[f64; N]) -> [f64; N] {
        if !self.disturbance.enabled {
            return [0.0; N];
        }
        let memo = self.wave_memo.get();
        let wave = match memo.iter().find(|(t, _)| *t == t_s) {
            Some(&(_, w)) => w,
            None => {
                let w = self.disturbance.wave(t_s);
                self.wave_memo.set([memo[1], (t_s, w)]);
                w
            }
        };
        self.disturbance.torque_from_wave(wave, q_dot)
    }

    /// The disturbance.
    pub fn disturbance(&self) -> &DisturbanceParams {
        &self.disturbance
    }

    /// Replaces the disturbance (and forgets the memo of its values).
    pub fn set_disturbance(&mut self, disturbance: DisturbanceParams) {
        self.disturbance = disturbance;
        self.wave_memo.set([(f64::NAN, 0.0); 2]);
    }

    /// Replaces the controller's model and the plant.
    pub fn set_models(&mut self, controller_model: BipedModel, plant: BipedModel) {
        self.plant_is_model = plant.same_as(&controller_model) && self.rotor.is_none();
        self.controller_model = controller_model;
        self.plant = plant;
    }

    /// Replaces the actuators (and the rotors' matrix that follows from them).
    pub fn set_actuators(&mut self, actuators: ActuatorParams) {
        self.actuators = actuators;
        self.rotor = actuators.rotor_mass_matrix();
        self.plant_is_model = self.plant.same_as(&self.controller_model) && self.rotor.is_none();
    }

    /// The plant's D and C θ̇ + G, the rotors' inertia added to D.
    #[inline]
    fn plant_terms(&self, sin: &[f64; N], cos: &[f64; N], theta_dot: &[f64; N]) -> EomTerms {
        let mut terms = self.plant.eom_terms_from_trig(sin, cos, theta_dot);
        if let Some(rotor) = &self.rotor {
            terms.mass_matrix += rotor;
        }
        terms
    }

    /// The controller model's D and C θ̇ + G, with the rotors' inertia where the
    /// controller knows it.
    #[inline]
    fn model_terms(&self, sin: &[f64; N], cos: &[f64; N], theta_dot: &[f64; N]) -> EomTerms {
        let mut terms = self
            .controller_model
            .eom_terms_from_trig(sin, cos, theta_dot);
        if self.controller.knows_rotor
            && let Some(rotor) = &self.rotor
        {
            terms.mass_matrix += rotor;
        }
        terms
    }

    /// The law alone at a measured state (q_m, q̇_est) with reference `r`: its command,
    /// its torque before the actuators, and the adaptive law's p̂̇ (zero for the
    /// others). What a sampled controller computes at an instant ([`super::sampled`]).
    // (q_m, q̇_est, ∫e, p̂, ref) => command, τ, p̂̇
    pub fn control_at(
        &self,
        r: &Reference,
        q: &[f64; N],
        q_dot: &[f64; N],
        e_int: &[f64; N],
        estimate: &[f64; NUM_PARAMS],
    ) -> (Command, [f64; N], [f64; NUM_PARAMS]) {
        let (sin, cos) = trig(q);
        let theta_dot = coords::theta_from_q(q_dot);
        if self.controller.kind == ControllerKind::Adaptive {
            adaptive::control(
                &self.controller,
                &self.controller_model,
                estimate,
                &sin,
                &cos,
                &theta_dot,
                q,
                q_dot,
                r,
            )
        } else {
            let terms = self.model_terms(&sin, &cos, &theta_dot);
            let (command, tau) = control_torque(&self.controller, &terms, q, q_dot, e_int, r);
            (command, tau, [0.0; NUM_PARAMS])
        }
    }

    /// The plant at one state under a given applied torque (a sampled controller's
    /// held command, or its actuators' lagged torque): disturbance, friction, D and
    /// C θ̇ + G; `command` and `saturated` are recorded as given.
    // (t, q, q̇, τ_applied) => τ_dist, τ_f, D, Cθ̇ + G
    #[inline]
    pub fn evaluate_applied(
        &self,
        t_s: f64,
        q: &[f64; N],
        q_dot: &[f64; N],
        tau: [f64; N],
        saturated: [bool; N],
        command: Command,
    ) -> Evaluation {
        let (sin, cos) = trig(q);
        let theta_dot = coords::theta_from_q(q_dot);
        let mut ev = Evaluation {
            command,
            tau,
            saturated,
            friction: self.plant_params.friction(q_dot),
            disturbance: self.disturbance_at(t_s, q_dot),
            plant: self.plant_terms(&sin, &cos, &theta_dot),
            sin,
            cos,
            theta_dot,
            estimate_rate: [0.0; NUM_PARAMS],
            sole: SoleContact::Holds,
        };
        self.limit_to_sole(&mut ev);
        ev
    }

    /// The stance sole where the foot is not pinned.
    pub fn foot(&self) -> Option<&FeasibilityParams> {
        self.foot.as_ref()
    }

    /// A sole for the stance foot (`Some`: `ground.contact = "foot"`), or the paper's
    /// pinned foot (`None`).
    pub fn set_foot(&mut self, foot: Option<FeasibilityParams>) {
        self.foot = foot;
    }

    /// With a foot: the ankle torque of `ev` limited to its sole ([`foot`]), and what
    /// the sole gave. Where the plant cannot be solved the torque is left as it is
    /// (the step fails on that anyway).
    #[inline]
    fn limit_to_sole(&self, ev: &mut Evaluation) {
        let Some(sole) = &self.foot else {
            return;
        };
        if let Ok(limit) = foot::limit_ankle_torque(
            sole,
            &self.plant,
            &ev.plant,
            &ev.sin,
            &ev.cos,
            &ev.theta_dot,
            &ev.tau,
            &ev.disturbance,
            &ev.friction,
        ) {
            ev.tau[0] = limit.tau0_nm;
            ev.sole = limit.contact;
        }
    }

    /// Whether one D, C θ̇ + G evaluation serves controller and plant.
    pub fn plant_is_model(&self) -> bool {
        self.plant_is_model
    }

    /// Controller, limits, disturbance and plant terms at one state, at global time
    /// `t_s` (for the disturbance) with reference `r`; the adaptive law's estimate is
    /// its initial one, the controller model's parameters (see
    /// [`Self::evaluate_with_estimate`]).
    // (t, q, q̇, ∫e, ref) => τ, τ_dist, τ_f, D, Cθ̇ + G
    #[inline]
    pub fn evaluate(
        &self,
        t_s: f64,
        r: &Reference,
        q: &[f64; N],
        q_dot: &[f64; N],
        e_int: &[f64; N],
    ) -> Evaluation {
        let estimate = self.initial_estimate();
        self.evaluate_with_estimate(&StageInput {
            t_s,
            r,
            q,
            q_dot,
            e_int,
            estimate: &estimate,
        })
    }

    /// The adaptive law's initial estimate p̂(0): the controller model's parameters.
    pub fn initial_estimate(&self) -> [f64; NUM_PARAMS] {
        regressor::physical_parameters(&self.controller_model)
    }

    /// [`Self::evaluate`] with the adaptive law's estimate p̂ (read only by that law).
    // (t, q, q̇, ∫e, p̂, ref) => τ, τ_dist, τ_f, D, Cθ̇ + G, p̂̇
    #[inline]
    pub fn evaluate_with_estimate(&self, input: &StageInput<'_>) -> Evaluation {
        let StageInput {
            t_s,
            r,
            q,
            q_dot,
            e_int,
            estimate,
        } = *input;
        let (sin, cos) = trig(q);
        let theta_dot = coords::theta_from_q(q_dot);
        let (command, mut tau, estimate_rate, plant) = if self.controller.kind
            == ControllerKind::Adaptive
        {
            let (command, tau, rate) = adaptive::control(
                &self.controller,
                &self.controller_model,
                estimate,
                &sin,
                &cos,
                &theta_dot,
                q,
                q_dot,
                r,
            );
            let plant = self.plant_terms(&sin, &cos, &theta_dot);
            (command, tau, rate, plant)
        } else {
            let model_terms = self.model_terms(&sin, &cos, &theta_dot);
            let (command, tau) = control_torque(&self.controller, &model_terms, q, q_dot, e_int, r);
            let plant = if self.plant_is_model {
                model_terms
            } else {
                self.plant_terms(&sin, &cos, &theta_dot)
            };
            (command, tau, [0.0; NUM_PARAMS], plant)
        };
        let saturated = self.actuators.apply(&mut tau);
        let mut ev = Evaluation {
            command,
            tau,
            saturated,
            friction: self.plant_params.friction(q_dot),
            disturbance: self.disturbance_at(t_s, q_dot),
            plant,
            sin,
            cos,
            theta_dot,
            estimate_rate,
            sole: SoleContact::Holds,
        };
        self.limit_to_sole(&mut ev);
        ev
    }

    /// Whether the applied torque is the model's inverse dynamics of the command (less
    /// the switching term): every law but the adaptive one, whose Y p̂ is not.
    #[inline]
    fn exact_inverse_dynamics(&self) -> bool {
        self.controller.kind != ControllerKind::Adaptive
    }

    /// q̈, the saturated joints and the adaptive law's p̂̇ at an integrator stage with
    /// estimate p̂: [`Self::stage_accelerations`] for the laws that read no estimate.
    // (t, q, q̇, ∫e, p̂, ref) => q̈, saturated, p̂̇
    #[expect(
        clippy::type_complexity,
        reason = "a tuple of the stage's results, used here once"
    )]
    #[inline]
    pub fn stage_derivative(
        &self,
        input: &StageInput<'_>,
    ) -> Result<([f64; N], [bool; N], [f64; NUM_PARAMS]), SimError> {
        if self.exact_inverse_dynamics() {
            let (q_ddot, sat) = self.stage_accelerations(input)?;
            return Ok((q_ddot, sat, [0.0; NUM_PARAMS]));
        }
        let ev = self.evaluate_with_estimate(input);
        Ok((self.accelerations(&ev)?, ev.saturated, ev.estimate_rate))
    }

    /// Whether a stage may skip what only a sample needs: the plant is the model, the
    /// ankle is actuated and no torque limit is finite (so none can saturate).
    #[inline]
    fn lean_stages(&self) -> bool {
        self.plant_is_model
            && self.foot.is_none()
            && self.exact_inverse_dynamics()
            && self.controller.ankle_actuated
            && self
                .actuators
                .torque_limit_nm
                .iter()
                .all(|l| l.is_infinite())
    }

    /// q̈ at an integrator stage, and which joints saturated there. Where the plant is
    /// the model and nothing can saturate, only what q̈ needs is computed: the law's
    /// commanded acceleration a, and, when the residual τ_dist + τ_f − k·u is not zero,
    /// D (no C θ̇ + G, no τ) for one solve (see the module doc). Otherwise the whole
    /// [`Self::evaluate`]. Equal to `accelerations(evaluate(..))` (tested).
    // (t, q, q̇, ∫e, ref) => q̈, saturated
    #[inline]
    pub fn stage_accelerations(
        &self,
        input: &StageInput<'_>,
    ) -> Result<([f64; N], [bool; N]), SimError> {
        let StageInput {
            t_s,
            r,
            q,
            q_dot,
            e_int,
            ..
        } = *input;
        if !self.lean_stages() {
            let ev = self.evaluate(t_s, r, q, q_dot, e_int);
            return Ok((self.accelerations(&ev)?, ev.saturated));
        }
        let command = self.controller.command(q, q_dot, e_int, r);
        let disturbance = self.disturbance_at(t_s, q_dot);
        let friction = self.plant_params.friction(q_dot);
        let residual: [f64; N] =
            std::array::from_fn(|i| disturbance[i] + friction[i] - command.switching[i]);
        if residual.iter().all(|&v| v == 0.0) {
            return Ok((command.accel, [false; N]));
        }
        let (sin, cos) = trig(q);
        let d = self.controller_model.mass_matrix_from_trig(&sin, &cos);
        let rhs = Vector5::from(coords::tau_theta_from_q(&residual));
        let dq = coords::q_from_theta(&solve_spd(&d, &rhs)?);
        Ok((
            std::array::from_fn(|i| command.accel[i] + dq[i]),
            [false; N],
        ))
    }

    /// The plant's joint accelerations q̈ for an evaluation (structured solve where
    /// the plant is the model, see the module doc).
    // (τ, τ_dist, τ_f, D, Cθ̇ + G) => q̈
    #[inline]
    pub fn accelerations(&self, ev: &Evaluation) -> Result<[f64; N], SimError> {
        let shortcut = self.plant_is_model
            && self.foot.is_none()
            && self.exact_inverse_dynamics()
            && self.controller.ankle_actuated
            && !ev.saturated.iter().any(|&s| s);
        if !shortcut {
            return self.accelerations_general(ev);
        }
        let residual: [f64; N] =
            std::array::from_fn(|i| ev.disturbance[i] + ev.friction[i] - ev.command.switching[i]);
        if residual.iter().all(|&v| v == 0.0) {
            return Ok(ev.command.accel);
        }
        let rhs = Vector5::from(coords::tau_theta_from_q(&residual));
        let correction = solve_spd(&ev.plant.mass_matrix, &rhs)?;
        let dq = coords::q_from_theta(&correction);
        Ok(std::array::from_fn(|i| ev.command.accel[i] + dq[i]))
    }

    /// q̈ from D θ̈ = T_qθᵀ(τ + τ_dist + τ_f) − (C θ̇ + G), always with a full solve.
    pub fn accelerations_general(&self, ev: &Evaluation) -> Result<[f64; N], SimError> {
        let applied: [f64; N] =
            std::array::from_fn(|i| ev.tau[i] + ev.disturbance[i] + ev.friction[i]);
        let rhs = Vector5::from(coords::tau_theta_from_q(&applied)) - ev.plant.bias;
        let theta_ddot = solve_spd(&ev.plant.mass_matrix, &rhs)?;
        Ok(coords::q_from_theta(&theta_ddot))
    }

    /// The plant's mechanical energy K + P at an evaluated state, J.
    pub fn energy(&self, ev: &Evaluation) -> f64 {
        let w = Vector5::from(ev.theta_dot);
        0.5 * w.dot(&(ev.plant.mass_matrix * w)) + self.plant.potential_energy_from_cos(&ev.cos)
    }
}

impl Evaluation {
    /// A placeholder evaluation, replaced by a real one before any use (the
    /// simulation's first refresh).
    pub(crate) fn placeholder() -> Self {
        use super::controller::Command;
        use super::dynamics::EomTerms;
        Evaluation {
            command: Command {
                accel: [0.0; N],
                switching: [0.0; N],
                sliding_surface: [0.0; N],
            },
            tau: [0.0; N],
            saturated: [false; N],
            friction: [0.0; N],
            disturbance: [0.0; N],
            plant: EomTerms {
                mass_matrix: nalgebra::Matrix5::identity(),
                bias: nalgebra::Vector5::zeros(),
            },
            sin: [0.0; N],
            cos: [1.0; N],
            theta_dot: [0.0; N],
            estimate_rate: [0.0; NUM_PARAMS],
            sole: SoleContact::Holds,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Config, GaitParams, ModelParams};

    /// The structured solve equals the general one at states away from the gait, for
    /// CTC, SMC with sign and boundary layer, with and without disturbance and friction.
    #[test]
    fn shortcut_equals_the_general_solve() {
        let model = ModelParams::default().build().unwrap();
        let gait = GaitParams::default().build(&model).unwrap();
        let base = Config::default();
        let states = [
            ([-0.2, 0.3, -0.4, -0.2, 0.3], [0.5, -1.0, 0.2, 1.5, -2.0]),
            ([0.1, 0.05, -0.1, 0.3, 0.6], [-0.3, 0.4, 0.1, -0.7, 1.1]),
        ];
        for kind in crate::ControllerKind::ALL {
            for (dist, fric) in [(false, 0.0), (true, 0.0), (true, 1.5)] {
                let mut controller = base.controller;
                controller.kind = kind;
                let mut disturbance = base.disturbance;
                disturbance.enabled = dist;
                let mut plant_params = base.plant;
                plant_params.coulomb_friction_nm = [fric; N];
                plant_params.viscous_friction_nms = [0.3 * fric; N];
                let lp = ClosedLoop::new(
                    model.clone(),
                    model.clone(),
                    controller,
                    disturbance,
                    plant_params,
                    base.actuators,
                );
                assert!(lp.plant_is_model());
                for (q, qd) in states {
                    let r = gait.reference(0.3);
                    let ev = lp.evaluate(0.37, &r, &q, &qd, &[0.01; N]);
                    let fast = lp.accelerations(&ev).unwrap();
                    let slow = lp.accelerations_general(&ev).unwrap();
                    let estimate = lp.initial_estimate();
                    let (lean, sat) = lp
                        .stage_accelerations(&StageInput {
                            t_s: 0.37,
                            r: &r,
                            q: &q,
                            q_dot: &qd,
                            e_int: &[0.01; N],
                            estimate: &estimate,
                        })
                        .unwrap();
                    assert_eq!(lean, fast, "the lean stage is the shortcut, bit for bit");
                    assert_eq!(sat, [false; N]);
                    for i in 0..N {
                        let tol = 1e-10 * (1.0 + slow[i].abs());
                        assert!(
                            (fast[i] - slow[i]).abs() < tol,
                            "{kind:?} dist={dist} fric={fric} joint {i}: {} vs {}",
                            fast[i],
                            slow[i]
                        );
                    }
                }
            }
        }
    }
}
