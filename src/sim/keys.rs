//! Every key of a preset file, with its unit and what it means: the reference that
//! `gaitlab preset --keys` prints (and the user guide's key chapter is generated
//! from). A test holds the list against the keys a [`super::Config`] serializes, so it
//! cannot drift from the code.

/// One preset key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyDoc {
    /// Its dotted path in a preset file (`controller.kp`).
    pub key: &'static str,
    /// Its unit ("" for none).
    pub unit: &'static str,
    /// What it means, with the paper's symbol and equation.
    pub meaning: &'static str,
}

const fn key(key: &'static str, unit: &'static str, meaning: &'static str) -> KeyDoc {
    KeyDoc { key, unit, meaning }
}

/// The keys, in the order a preset file lists them.
pub const KEYS: &[KeyDoc] = &[
    key("model.shank.mass_kg", "kg", "shank mass m₁ = m₅ (Table II)"),
    key("model.shank.length_m", "m", "shank length L₁ = L₅"),
    key(
        "model.shank.com_m",
        "m",
        "shank centre of mass d₁ = d₅, from the link's lower end (eq. 2)",
    ),
    key(
        "model.shank.inertia_kgm2",
        "kg·m²",
        "shank inertia I₁ = I₅ about its centre of mass",
    ),
    key("model.thigh.mass_kg", "kg", "thigh mass m₂ = m₄ (Table II)"),
    key("model.thigh.length_m", "m", "thigh length L₂ = L₄"),
    key(
        "model.thigh.com_m",
        "m",
        "thigh centre of mass d₂ = d₄, from the knee end (eq. 2)",
    ),
    key(
        "model.thigh.inertia_kgm2",
        "kg·m²",
        "thigh inertia I₂ = I₄ about its centre of mass",
    ),
    key("model.torso.mass_kg", "kg", "torso mass m₃ (Table II)"),
    key("model.torso.length_m", "m", "torso length L₃"),
    key(
        "model.torso.com_m",
        "m",
        "torso centre of mass d₃, from the hip (eq. 2)",
    ),
    key(
        "model.torso.inertia_kgm2",
        "kg·m²",
        "torso inertia I₃ about its centre of mass",
    ),
    key("model.gravity_mps2", "m/s²", "gravity g"),
    key(
        "gait.step_length_m",
        "m",
        "step length L_SL: the swing tip goes from −L_SL/2 to +L_SL/2 (eq. 15)",
    ),
    key("gait.step_period_s", "s", "single-support period T_c"),
    key(
        "gait.max_clearance_m",
        "m",
        "maximum clearance H_F of the swing tip (eq. 18)",
    ),
    key(
        "gait.max_clearance_time_s",
        "s",
        "time T_F of the maximum clearance, 0 < T_F < T_c",
    ),
    key(
        "gait.max_clearance_x_m",
        "m",
        "position X_F of the maximum clearance (eq. 18; must agree with the cubic X_SL(T_F))",
    ),
    key(
        "gait.hip_half_travel_m",
        "m",
        "hip half-travel x_hip: the hip goes from −x_hip to x_hip",
    ),
    key("gait.hip_height_m", "m", "hip height H_hip (eq. 22)"),
    key(
        "gait.source",
        "",
        "the gait walked: \"polynomial\" (Section III, the default) or \"table\" (a measured \
         gait, [gait.table]; then the keys above are not read)",
    ),
    key(
        "gait.table.source",
        "",
        "where a measured gait's samples come from (free text: a file, a citation)",
    ),
    key(
        "gait.table.cycle_s",
        "s",
        "a measured gait's cycle time, above 0 and at most 10: one model step is half of it \
         (T_c = cycle_s / 2)",
    ),
    key(
        "gait.table.cycle_pct",
        "%",
        "the samples' instants over one gait cycle of one leg: 0 (its heel strike) to 100 (the \
         next), increasing, 20 to 10,000 of them; the other leg walks the same curves half a \
         cycle later",
    ),
    key(
        "gait.table.hip_flexion_deg",
        "°",
        "hip flexion at each instant, the thigh forward of the pelvis positive",
    ),
    key(
        "gait.table.knee_flexion_deg",
        "°",
        "knee flexion at each instant, the shank behind the thigh's line positive (the knee's q)",
    ),
    key(
        "gait.table.ankle_dorsiflexion_deg",
        "°",
        "ankle dorsiflexion, toes up positive (optional; shown and exported, the model has no foot)",
    ),
    key(
        "gait.table.pelvis_tilt_deg",
        "°",
        "anterior pelvic tilt (optional, 0 if absent): each thigh's angle from the vertical is \
         hip flexion minus it",
    ),
    key(
        "gait.table.trunk_tilt_deg",
        "°",
        "forward trunk lean from the vertical (optional, upright if absent); the torso takes the \
         mean of the two legs' rows",
    ),
    key(
        "controller.kind",
        "",
        "the law: \"ctc\", \"smc-sign\", \"smc-boundary-layer\" or \"adaptive\"",
    ),
    key(
        "controller.kp",
        "1/s²",
        "CTC proportional gains K_p per joint q0..q4 (eq. 37, 49)",
    ),
    key(
        "controller.kd",
        "1/s",
        "CTC derivative gains K_d per joint (eq. 37, 49)",
    ),
    key(
        "controller.lambda",
        "1/s",
        "SMC surface slope λ per joint (eq. 42); the adaptive law's Λ",
    ),
    key(
        "controller.k",
        "N·m",
        "SMC switching gain k per joint (eq. 45, 48)",
    ),
    key(
        "controller.phi",
        "rad/s",
        "boundary-layer thickness φ per joint (eq. 47-48; also the adaptive robust term's)",
    ),
    key(
        "controller.ankle_actuated",
        "",
        "whether the ankle q0 is actuated (false: τ_q0 = 0)",
    ),
    key(
        "controller.damping",
        "N·m·s/rad",
        "adaptive law: K_D, the damping of s = ė + Λe, per joint",
    ),
    key(
        "controller.adaptation_gain",
        "",
        "adaptive law: γ of each of the fifteen link parameters, relative (Γᵢ = γᵢ p₀ᵢ²); one number sets all",
    ),
    key(
        "controller.robust_k",
        "N·m",
        "adaptive law: k of the robust term −k sat(s/φ) per joint (0: off)",
    ),
    key(
        "controller.estimate_min_ratio",
        "",
        "adaptive law: lower bound of each estimate, × the model's value, in (0, 1]",
    ),
    key(
        "controller.estimate_max_ratio",
        "",
        "adaptive law: upper bound of each estimate, × the model's value, in [1, 1000]",
    ),
    key(
        "controller.rate_hz",
        "Hz",
        "sampled controller: the law's rate, its period 1/rate a whole multiple of dt (0: continuous, the paper's)",
    ),
    key(
        "controller.delay_s",
        "s",
        "sampled controller: τ_k acts from t_k + delay to t_{k+1} + delay; a multiple of dt, at most 0.1",
    ),
    key(
        "controller.knows_rotor",
        "",
        "whether the controller's model includes the rotors' reflected inertia N² J_r",
    ),
    key(
        "disturbance.enabled",
        "",
        "whether the disturbance of eq. (50) acts",
    ),
    key("disturbance.amplitude_nm", "N·m", "amplitude A (eq. 50)"),
    key(
        "disturbance.frequency_hz",
        "Hz",
        "frequency f, ω = 2πf (eq. 50)",
    ),
    key("disturbance.joints", "", "which joints q0..q4 it acts on"),
    key(
        "simulation.dt_s",
        "s",
        "integrator time step (rounded down to divide T_c)",
    ),
    key(
        "simulation.integrator",
        "",
        "\"rk4\" or \"semi-implicit-euler\"",
    ),
    key("simulation.steps", "", "number of walking steps"),
    key(
        "simulation.initial_q_deg",
        "deg",
        "initial relative angles q0..q4",
    ),
    key(
        "simulation.initial_q_dot_radps",
        "rad/s",
        "initial relative rates",
    ),
    key(
        "simulation.max_joint_speed_radps",
        "rad/s",
        "a joint faster than this stops the run as diverged",
    ),
    key(
        "plant.payload_kg",
        "kg",
        "a pack on the torso, a point mass on its axis, unknown to the controller",
    ),
    key(
        "plant.payload_height_m",
        "m",
        "height of the pack above the hip, 0 to the torso's length",
    ),
    key(
        "plant.mass_error_pct",
        "%",
        "the plant's mass error of links 1..5 (−90 to 500)",
    ),
    key(
        "plant.inertia_error_pct",
        "%",
        "the plant's inertia error of links 1..5 (−90 to 500)",
    ),
    key(
        "plant.viscous_friction_nms",
        "N·m·s/rad",
        "viscous friction per joint, τ = −b q̇",
    ),
    key(
        "plant.coulomb_friction_nm",
        "N·m",
        "Coulomb friction per joint, τ = −c sgn(q̇)",
    ),
    key(
        "actuators.torque_limit_nm",
        "N·m",
        "torque limit per joint (inf: none); the applied torque is clamped",
    ),
    key(
        "actuators.bandwidth_hz",
        "Hz",
        "sampled controller: first-order torque lag τ̇_a = 2π f_a (τ_in − τ_a) of every joint (0: instantaneous)",
    ),
    key(
        "actuators.gear_ratio",
        "",
        "gear ratio N per joint: the rotor's inertia reflects as N² J_r",
    ),
    key(
        "actuators.rotor_inertia_kgm2",
        "kg·m²",
        "rotor inertia J_r per joint; N² J_r adds to the joint's diagonal of D_q in the plant",
    ),
    key(
        "actuators.max_speed_radps",
        "rad/s",
        "motor envelope: highest joint speed per joint (inf: none; checks only)",
    ),
    key(
        "actuators.continuous_torque_nm",
        "N·m",
        "motor envelope: continuous joint torque per joint (inf: none; checks only)",
    ),
    key(
        "feasibility.friction_coefficient",
        "",
        "friction coefficient μ between sole and ground",
    ),
    key("feasibility.heel_m", "m", "heel distance behind the ankle"),
    key("feasibility.toe_m", "m", "toe distance ahead of the ankle"),
    key(
        "sensors.encoder_counts_per_rev",
        "",
        "sampled controller: encoder counts per revolution; angles rounded to 2π/counts (0: exact)",
    ),
    key(
        "sensors.noise_deg",
        "deg",
        "sampled controller: standard deviation of the Gaussian noise on each measured angle",
    ),
    key(
        "sensors.seed",
        "",
        "seed of the measurement noise: the same seed, the same run",
    ),
    key(
        "sensors.velocity",
        "",
        "\"exact\" (the true q̇) or \"difference\" ((q_m,k − q_m,k−1)/T_s through the filter)",
    ),
    key(
        "sensors.velocity_cutoff_hz",
        "Hz",
        "cutoff of the first-order filter on differenced rates, at most rate_hz/2 (0: no filter)",
    ),
    key(
        "ground.heel_strike",
        "",
        "what heel strike does to q̇: \"reset\" (q̇ = 0, the paper's), \"carry\" (eq. 13 on q̇, a measured gait's) or \"impact\" (a rigid, plastic impact of the swing tip); left out: the gait's own",
    ),
    key(
        "ground.contact",
        "",
        "\"pinned\" (the paper's foot, held whatever it takes) or \"foot\" (a sole from feasibility.heel_m to toe_m with friction μ: the ankle torque limited to keep the centre of pressure under it; the run ends when the biped falls)",
    ),
];

/// The documentation of `key`, if it is one.
pub fn key_doc(key: &str) -> Option<&'static KeyDoc> {
    KEYS.iter().find(|k| k.key == key)
}
