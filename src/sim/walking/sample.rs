//! The sample of the current state: what the CSV records, the figure draws and the
//! metrics read.

use super::Simulation;
use crate::controller::tracking_error;
use crate::coords;
use crate::feasibility;
use crate::model::N;
use crate::state::Sample;

impl Simulation {
    /// What the CSV records at the current state (no new evaluation of the loop).
    pub fn sample(&self) -> Sample {
        let s = &self.state;
        let ev = &self.current.ev;
        let r = self.reference.at(2 * s.substep);
        let (error, _) = tracking_error(&s.q, &s.q_dot, &r);
        let pose = self.lp.plant.pose_from_trig(&ev.sin, &ev.cos);
        let world = |p: [f64; 2]| [s.stance_x_m + p[0], p[1]];
        // the ground reaction from the integrated state's accelerations (NaN where the
        // inertia matrix could not be solved: the run stops there anyway)
        let theta_ddot = match &self.current.q_ddot {
            Ok(q_ddot) => coords::theta_from_q(q_ddot),
            Err(_) => [f64::NAN; N],
        };
        let ground = feasibility::ground_reaction_from_trig(
            &self.lp.plant,
            &ev.sin,
            &ev.cos,
            &ev.theta_dot,
            &theta_ddot,
            ev.tau[0] + ev.disturbance[0] + ev.friction[0],
        );
        Sample {
            t_s: self.time(),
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
            pose,
            pose_des: r.pose,
            energy_j: self.lp.energy(ev),
            grf_n: ground.force_n,
            cop_x_m: ground.cop_x_m,
            sole: ev.sole,
            estimate: s.estimate,
            hardware: self.sampled.as_ref().map(|hw| hw.sample()),
        }
    }
}
