//! The adaptive law (Slotine-Li) and its regressor against what they must satisfy:
//! Y p equals the equations of motion it was derived from, the base parameters are
//! the model's constants, the estimates swap with the legs, V = ½sᵀDs + ½p̃ᵀΓ⁻¹p̃ does
//! not increase within a step, the pack is learnt, and bad gains are refused.

use gaitlab_sim::controller::adaptive::EstimateLaw;
use gaitlab_sim::regressor::{
    self, NUM_PARAMS, RegressorState, base_parameters, carries, physical_parameters,
};
use gaitlab_sim::{BipedModel, Config, ControllerKind, ModelParams, N, PlantParams, Sample};
use nalgebra::{DMatrix, Vector5};

/// A deterministic uniform stream in [lo, hi) (splitmix64).
struct Stream(u64);

impl Stream {
    fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn vec(&mut self, lo: f64, hi: f64) -> [f64; N] {
        std::array::from_fn(|_| self.next(lo, hi))
    }
}

fn pack_plant() -> BipedModel {
    PlantParams {
        payload_kg: 20.0,
        payload_height_m: 0.3,
        ..PlantParams::default()
    }
    .build(&ModelParams::default())
    .unwrap()
}

fn uneven_plant() -> BipedModel {
    PlantParams {
        payload_kg: 7.0,
        payload_height_m: 0.6,
        mass_error_pct: [10.0, -20.0, 5.0, 30.0, -15.0],
        inertia_error_pct: [-10.0, 40.0, 0.0, -25.0, 60.0],
        ..PlantParams::default()
    }
    .build(&ModelParams::default())
    .unwrap()
}

/// Y p = D a + C(θ, θ̇) v + G at 1,000 random states and vectors, to 1e-10 of the
/// largest term, for Table II, a pack and a plant with every link wrong; three ways:
/// Y p without Y (from β), the matrix Y times p, and wᵀ(Y p) = (Yᵀw)·p for Yᵀ w without
/// Y. The same in relative angles through eq. (11).
#[test]
fn regressor_times_parameters_is_the_equations_of_motion() {
    let mut rng = Stream(7);
    for model in [BipedModel::paper(), pack_plant(), uneven_plant()] {
        let p = physical_parameters(&model);
        let lengths = model.links.map(|k| k.length_m);
        let beta = base_parameters(&lengths, &p);
        for _ in 0..1000 {
            let theta = rng.vec(-3.2, 3.2);
            let theta_dot = rng.vec(-8.0, 8.0);
            let v = rng.vec(-8.0, 8.0);
            let a = rng.vec(-50.0, 50.0);
            let w = rng.vec(-2.0, 2.0);
            let dy = model.dynamics_theta(&theta, &theta_dot);
            let expect = dy.mass_matrix * Vector5::from(a)
                + dy.coriolis_matrix * Vector5::from(v)
                + dy.gravity;
            let scale = expect.amax().max(1.0);
            let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
            let y = RegressorState {
                lengths: &lengths,
                gravity_mps2: model.gravity_mps2,
                sin: &sin,
                cos: &cos,
                theta_dot: &theta_dot,
            };
            let fast = y.apply(&beta, &v, &a);
            let matrix = y.regressor(&v, &a);
            let yt_w = y.transpose_apply(&v, &a, &w);
            for j in 0..N {
                let by_matrix: f64 = (0..NUM_PARAMS).map(|m| matrix[j][m] * p[m]).sum();
                assert!((fast[j] - expect[j]).abs() <= 1e-10 * scale, "row {j}");
                assert!((by_matrix - expect[j]).abs() <= 1e-10 * scale, "Y row {j}");
            }
            for (m, yt_m) in yt_w.iter().enumerate() {
                let by_matrix: f64 = (0..N).map(|j| matrix[j][m] * w[j]).sum();
                assert!((yt_m - by_matrix).abs() <= 1e-10 * (1.0 + by_matrix.abs()) * scale);
            }
            // relative angles: Y_q p = Tᵀ(Y_θ p) = D_q a_q + C_q v_q + G_q
            let (q, q_dot) = (
                gaitlab_sim::coords::q_from_theta(&theta),
                gaitlab_sim::coords::q_from_theta(&theta_dot),
            );
            let (vq, aq) = (
                gaitlab_sim::coords::q_from_theta(&v),
                gaitlab_sim::coords::q_from_theta(&a),
            );
            let dq = model.dynamics_q(&q, &q_dot);
            let expect_q = dq.mass_matrix * Vector5::from(aq)
                + dq.coriolis_matrix * Vector5::from(vq)
                + dq.gravity;
            let fast_q = gaitlab_sim::coords::tau_q_from_theta(&fast);
            for j in 0..N {
                assert!((fast_q[j] - expect_q[j]).abs() <= 1e-10 * expect_q.amax().max(1.0));
            }
        }
    }
}

/// β of a model's p are the constants its dynamics are built from: Jⱼ* = Mⱼⱼ + Iⱼ,
/// μⱼ, and Mⱼₖ = Lⱼ μₖ exactly where link k is carried by link j (0 elsewhere).
#[test]
fn base_parameters_are_the_models_constants() {
    for model in [BipedModel::paper(), pack_plant(), uneven_plant()] {
        let l = model.links.map(|k| k.length_m);
        let beta = base_parameters(&l, &physical_parameters(&model));
        for j in 0..N {
            let d_jj = model.coupling[j][j] + model.links[j].inertia_kgm2;
            assert!((beta.inertia[j] - d_jj).abs() < 1e-12 * d_jj, "J*{j}");
            let mu = model.gravity_moment[j];
            assert!((beta.first_moment[j] - mu).abs() < 1e-12 * mu, "μ{j}");
            for k in (j + 1)..N {
                let expect = if carries(j, k) {
                    l[j] * mu_of(&model, k)
                } else {
                    0.0
                };
                assert!((model.coupling[j][k] - expect).abs() < 1e-12, "M{j}{k}");
            }
        }
    }
    // the pack changes the first moments of the stance leg and the torso by its mass
    // times their lever: 20 kg · L₁, 20 kg · L₂, 20 kg · 0.3 m
    let (a, b) = (BipedModel::paper(), pack_plant());
    let d: Vec<f64> = (0..N)
        .map(|j| b.gravity_moment[j] - a.gravity_moment[j])
        .collect();
    let expect = [20.0 * 0.37, 20.0 * 0.52, 20.0 * 0.3, 0.0, 0.0];
    for j in 0..N {
        assert!((d[j] - expect[j]).abs() < 1e-12, "Δμ{j} = {}", d[j]);
    }
}

fn mu_of(model: &BipedModel, k: usize) -> f64 {
    model.gravity_moment[k]
}

/// The ten base parameters are identifiable: Y_β of 40 random states stacked has
/// full rank (its smallest singular value far from 0), and Y of the fifteen has rank
/// ten (five combinations never enter).
#[test]
fn ten_of_the_fifteen_parameters_are_identifiable() {
    let model = BipedModel::paper();
    let l = model.links.map(|k| k.length_m);
    let mut rng = Stream(11);
    let mut stacked_base = DMatrix::<f64>::zeros(200, 10);
    let mut stacked = DMatrix::<f64>::zeros(200, 15);
    for block in 0..40 {
        let theta = rng.vec(-1.5, 1.5);
        let theta_dot = rng.vec(-3.0, 3.0);
        let (v, a) = (rng.vec(-3.0, 3.0), rng.vec(-10.0, 10.0));
        let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
        let y = RegressorState {
            lengths: &l,
            gravity_mps2: model.gravity_mps2,
            sin: &sin,
            cos: &cos,
            theta_dot: &theta_dot,
        };
        let (yb, yp) = (y.regressor_base(&v, &a), y.regressor(&v, &a));
        for j in 0..N {
            for m in 0..10 {
                stacked_base[(5 * block + j, m)] = yb[j][m];
            }
            for m in 0..15 {
                stacked[(5 * block + j, m)] = yp[j][m];
            }
        }
    }
    let sv = stacked_base.singular_values();
    assert!(
        sv.min() > 1e-3 * sv.max(),
        "base regressor rank-deficient: {sv:?}"
    );
    let sv = stacked.singular_values();
    let mut sorted: Vec<f64> = sv.iter().copied().collect();
    sorted.sort_by(|a, b| b.partial_cmp(a).unwrap());
    assert!(sorted[9] > 1e-3 * sorted[0], "{sorted:?}");
    assert!(
        sorted[10] < 1e-9 * sorted[0],
        "five directions never enter: {sorted:?}"
    );
}

/// The estimates swap with the legs as the plant's per-leg values do: p of a plant
/// with per-link errors, relabeled, is p of the relabeled plant; twice is the identity.
#[test]
fn estimates_swap_with_the_legs() {
    let params = PlantParams {
        mass_error_pct: [10.0, -20.0, 5.0, 30.0, -15.0],
        inertia_error_pct: [-10.0, 40.0, 0.0, -25.0, 60.0],
        payload_kg: 3.0,
        ..PlantParams::default()
    };
    let model = ModelParams::default();
    let p = physical_parameters(&params.build(&model).unwrap());
    let swapped = physical_parameters(&params.relabeled().build(&model).unwrap());
    assert_eq!(regressor::relabel(&p), swapped);
    assert_eq!(regressor::relabel(&regressor::relabel(&p)), p);
    assert_ne!(regressor::relabel(&p), p);
}

/// The 20 kg pack case of the issue: case 1 (no disturbance), the pack 0.3 m above the
/// hip, `steps` steps.
fn pack_case(kind: ControllerKind, steps: usize) -> Config {
    let mut c = Config::preset("case1").unwrap();
    c.controller.kind = kind;
    c.plant.payload_kg = 20.0;
    c.plant.payload_height_m = 0.3;
    c.simulation.steps = steps;
    c
}

/// Σⱼ RMS eⱼ over the samples of the last `n` steps.
fn rms_last_steps(samples: &[Sample], n: usize) -> f64 {
    let last = samples.last().unwrap().step;
    let tail: Vec<&Sample> = samples.iter().filter(|s| s.step + n > last).collect();
    (0..N)
        .map(|j| (tail.iter().map(|s| s.error[j].powi(2)).sum::<f64>() / tail.len() as f64).sqrt())
        .sum()
}

/// V = ½ sᵀ D_q s + ½ p̃ᵀ Γ⁻¹ p̃ of a sample, with D_q the plant's.
fn lyapunov(c: &Config, plant: &BipedModel, truth: &[f64; NUM_PARAMS], s: &Sample) -> f64 {
    let law = EstimateLaw::new(&c.controller, &c.model.build().unwrap());
    let d = plant.dynamics_q(&s.q, &s.q_dot).mass_matrix;
    let sv = Vector5::from(s.sliding_surface);
    let p_err: f64 = (0..NUM_PARAMS)
        .map(|m| (s.estimate[m] - truth[m]).powi(2) / law.gain[m])
        .sum();
    0.5 * sv.dot(&(d * sv)) + 0.5 * p_err
}

/// On the model plus an unknown pack, without disturbance, V never increases within a
/// step (to the integration's error: 1e-9 of V per sample), and falls overall; the
/// law tracks five times better than CTC over the last step and learns the stance
/// leg's first moments μ₁, μ₂ to 5 % (the gait swings them, so gravity excites them).
#[test]
fn lyapunov_function_never_increases_and_the_pack_is_learnt() {
    let steps = 6;
    let c = pack_case(ControllerKind::Adaptive, steps);
    let out = gaitlab_sim::run(&c).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let plant = c.plant.build(&c.model).unwrap();
    let truth = physical_parameters(&plant);
    let mut rises = 0;
    for w in out.samples.windows(2) {
        if w[0].step != w[1].step {
            continue;
        }
        let (v0, v1) = (
            lyapunov(&c, &plant, &truth, &w[0]),
            lyapunov(&c, &plant, &truth, &w[1]),
        );
        assert!(
            v1 <= v0 + 1e-9 * v0.max(1e-6),
            "V rose {v0} -> {v1} at {}",
            w[1].t_s
        );
        rises += (v1 > v0) as usize;
    }
    assert!(
        rises < out.samples.len() / 100,
        "{rises} rises within rounding"
    );
    let v_start = lyapunov(&c, &plant, &truth, &out.samples[1]);
    let v_end = lyapunov(&c, &plant, &truth, out.samples.last().unwrap());
    assert!(v_end < 0.5 * v_start, "V {v_start} -> {v_end}");

    let ctc = gaitlab_sim::run(&pack_case(ControllerKind::Ctc, steps)).unwrap();
    let (adaptive_rms, ctc_rms) = (
        rms_last_steps(&out.samples, 1),
        rms_last_steps(&ctc.samples, 1),
    );
    assert!(
        adaptive_rms < ctc_rms / 5.0,
        "{adaptive_rms} vs CTC {ctc_rms}"
    );

    let l = c.model.links().map(|k| k.length_m);
    let est = base_parameters(&l, &out.samples.last().unwrap().estimate);
    let tru = base_parameters(&l, &truth);
    let start = base_parameters(&l, &out.samples[0].estimate);
    for j in [0, 1] {
        let rel = (est.first_moment[j] / tru.first_moment[j] - 1.0).abs();
        assert!(
            rel < 0.05,
            "μ{} {} vs {}",
            j + 1,
            est.first_moment[j],
            tru.first_moment[j]
        );
        // and it moved there from Table II's, 25 % or more away
        assert!((start.first_moment[j] / tru.first_moment[j] - 1.0).abs() > 0.2);
    }
}

/// Under the other laws the estimate stays the controller model's, bit for bit.
#[test]
fn other_laws_leave_the_estimate_alone() {
    let c = pack_case(ControllerKind::SmcBoundaryLayer, 2);
    let out = gaitlab_sim::run(&c).unwrap();
    let p0 = physical_parameters(&c.model.build().unwrap());
    assert!(out.samples.iter().all(|s| s.estimate == p0));
}

/// Tight bounds hold every estimate within them: at most 5 % above the model, the
/// pack's first moments are clamped at the bound, and the run ends normally.
#[test]
fn estimates_at_a_bound_are_clamped() {
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.controller.estimate_max_ratio = 1.05;
    c.controller.estimate_min_ratio = 0.95;
    let out = gaitlab_sim::run(&c).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let law = EstimateLaw::new(&c.controller, &c.model.build().unwrap());
    for s in &out.samples {
        for m in 0..NUM_PARAMS {
            assert!(s.estimate[m] <= law.upper[m] && s.estimate[m] >= law.lower[m]);
        }
    }
    let last = out.samples.last().unwrap();
    let at_bound = (0..NUM_PARAMS)
        .filter(|&m| last.estimate[m] == law.upper[m])
        .count();
    assert!(at_bound >= 1, "the pack pushes some estimate to its bound");
}

/// Gains that are not finite, zero or negative, Λ = 0 for the adaptive law, and bounds
/// that exclude the model's own values are refused with the key named.
#[test]
fn bad_adaptive_gains_are_refused_naming_the_key() {
    let base = pack_case(ControllerKind::Adaptive, 1);
    type Edit = Box<dyn Fn(&mut Config)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|c| c.controller.damping[2] = 0.0),
            "controller.damping[2]",
        ),
        (
            Box::new(|c| c.controller.damping[0] = f64::NAN),
            "controller.damping[0]",
        ),
        (
            Box::new(|c| c.controller.adaptation_gain[7] = -1.0),
            "controller.adaptation_gain[7]",
        ),
        (
            Box::new(|c| c.controller.adaptation_gain[0] = f64::INFINITY),
            "controller.adaptation_gain[0]",
        ),
        (
            Box::new(|c| c.controller.lambda[4] = 0.0),
            "controller.lambda[4]",
        ),
        (
            Box::new(|c| c.controller.robust_k[1] = -2.0),
            "controller.robust_k[1]",
        ),
        (
            Box::new(|c| c.controller.estimate_min_ratio = 1.2),
            "controller.estimate_min_ratio",
        ),
        (
            Box::new(|c| c.controller.estimate_max_ratio = 0.9),
            "controller.estimate_max_ratio",
        ),
        (
            Box::new(|c| c.controller.estimate_min_ratio = 0.0),
            "controller.estimate_min_ratio",
        ),
    ];
    for (edit, key) in cases {
        let mut c = base.clone();
        edit(&mut c);
        let err = c.validated().unwrap_err().to_string();
        assert!(err.contains(key), "{key}: {err}");
    }
    // Λ = 0 is fine for a law that does not need it
    let mut ctc = base;
    ctc.controller.kind = ControllerKind::Ctc;
    ctc.controller.lambda = [0.0; N];
    assert!(ctc.validated().is_ok());
}

/// A preset may give Γ as one number for all fifteen parameters or as fifteen.
#[test]
fn adaptation_gain_is_one_number_or_fifteen() {
    let one: Config =
        toml::from_str("[controller]\nkind = \"adaptive\"\nadaptation_gain = 3.5\n").unwrap();
    assert_eq!(one.controller.adaptation_gain, [3.5; NUM_PARAMS]);
    let many = format!(
        "[controller]\nadaptation_gain = [{}]\n",
        (0..15)
            .map(|i| format!("{}.0", i + 1))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let many: Config = toml::from_str(&many).unwrap();
    assert_eq!(many.controller.adaptation_gain[14], 15.0);
    assert!(toml::from_str::<Config>("[controller]\nadaptation_gain = [1.0, 2.0]\n").is_err());
}

/// At p̂ = p₀ the law's torque is the textbook Slotine-Li law with the full matrices
/// of eq. (11): τ = D_q q̈_r + C_q(q, q̇) q̇_r + G_q − K_D s − k sat(s/φ), at random
/// states; and its p̂̇ is −Γ Y_qᵀ s with Y_q = Tᵀ Y (the matrix, formed).
#[test]
fn adaptive_torque_is_the_textbook_law() {
    use gaitlab_sim::closed_loop::ClosedLoop;
    let mut rng = Stream(3);
    let model = BipedModel::paper();
    let mut c = Config::default();
    c.controller.kind = ControllerKind::Adaptive;
    c.controller.lambda = [10.0, 5.0, 8.0, 3.0, 12.0];
    c.controller.damping = [60.0, 40.0, 80.0, 30.0, 20.0];
    c.controller.robust_k = [5.0, 0.0, 2.0, 1.0, 3.0];
    c.controller.phi = [0.5; N];
    let lp = ClosedLoop::new(
        model.clone(),
        pack_plant(),
        c.controller,
        c.disturbance,
        c.plant,
        c.actuators,
    );
    let law = EstimateLaw::new(&c.controller, &model);
    let gait = c.gait.build(&model).unwrap();
    for _ in 0..50 {
        let q = rng.vec(-0.6, 0.6);
        let qd = rng.vec(-2.0, 2.0);
        let r = gait.reference(rng.next(0.0, 1.0));
        let ev = lp.evaluate(0.0, &r, &q, &qd, &[0.0; N]);
        let ctl = &c.controller;
        let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
        let ed: [f64; N] = std::array::from_fn(|i| qd[i] - r.q_dot[i]);
        let s: [f64; N] = std::array::from_fn(|i| ed[i] + ctl.lambda[i] * e[i]);
        let qr_dot: [f64; N] = std::array::from_fn(|i| r.q_dot[i] - ctl.lambda[i] * e[i]);
        let qr_ddot: [f64; N] = std::array::from_fn(|i| r.q_ddot[i] - ctl.lambda[i] * ed[i]);
        let dq = model.dynamics_q(&q, &qd);
        let full = dq.mass_matrix * Vector5::from(qr_ddot)
            + dq.coriolis_matrix * Vector5::from(qr_dot)
            + dq.gravity;
        for i in 0..N {
            let expect = full[i]
                - ctl.damping[i] * s[i]
                - ctl.robust_k[i] * (s[i] / ctl.phi[i]).clamp(-1.0, 1.0);
            assert!(
                (ev.tau[i] - expect).abs() < 1e-9 * (1.0 + expect.abs()),
                "τ{i}"
            );
        }
        assert_eq!(ev.command.sliding_surface, s);
        // Y_q = Tᵀ Y(θ, θ̇, T⁻¹ q̇_r, T⁻¹ q̈_r), formed, then −Γ Y_qᵀ s
        let theta = gaitlab_sim::coords::theta_from_q(&q);
        let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
        let lengths = model.links.map(|k| k.length_m);
        let y = RegressorState {
            lengths: &lengths,
            gravity_mps2: model.gravity_mps2,
            sin: &sin,
            cos: &cos,
            theta_dot: &gaitlab_sim::coords::theta_from_q(&qd),
        }
        .regressor(
            &gaitlab_sim::coords::theta_from_q(&qr_dot),
            &gaitlab_sim::coords::theta_from_q(&qr_ddot),
        );
        for m in 0..NUM_PARAMS {
            let col: [f64; N] = std::array::from_fn(|j| y[j][m]);
            let yq = gaitlab_sim::coords::tau_q_from_theta(&col);
            let expect = -law.gain[m] * (0..N).map(|j| yq[j] * s[j]).sum::<f64>();
            let got = ev.estimate_rate[m];
            assert!(
                (got - expect).abs() < 1e-9 * (1.0 + expect.abs()),
                "p̂̇{m}: {got} vs {expect}"
            );
        }
    }
}

/// A run that diverges anyway (an absurd adaptation gain) stops with the failure any
/// law reports, and the adaptive gains to change; no panic. A sweep still classes it.
#[test]
fn a_diverging_adaptive_run_names_the_adaptive_gains() {
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.controller.adaptation_gain = [1e7; NUM_PARAMS];
    c.controller.estimate_max_ratio = 1000.0;
    c.controller.estimate_min_ratio = 1e-3;
    let out = gaitlab_sim::run(&c).unwrap();
    let err = out.error.expect("it diverges");
    let msg = err.to_string();
    assert!(
        msg.contains("controller.adaptation_gain") && msg.contains("controller.damping"),
        "{msg}"
    );
    assert!(!matches!(
        err.root(),
        gaitlab_sim::SimError::Adaptive { .. }
    ));
    assert!(msg.starts_with(&err.root().to_string()), "{msg}");
}

/// The measurement, printed (not a check): `cargo test -p gaitlab-sim --release
/// --test adaptive -- --ignored --nocapture measurements`. A 20 kg pack 0.3 m above the
/// hip, 20 steps, CTC, SMC boundary layer and the adaptive law at their defaults (Λ = λ
/// = 10), without and with the disturbance of eq. (50): the summed RMS error of the
/// last five steps, the torque's total variation over them (within steps, and all of
/// it), the estimates of μⱼ, and how well one step excites each base parameter.
#[test]
#[ignore = "prints the closing note's figures"]
fn measurements() {
    for dist in [false, true] {
        println!("disturbance of eq. 50: {dist}");
        for (kind, robust) in [
            (ControllerKind::Ctc, 0.0),
            (ControllerKind::SmcBoundaryLayer, 0.0),
            (ControllerKind::Adaptive, 0.0),
            (ControllerKind::Adaptive, 10.0),
        ] {
            let mut c = pack_case(kind, 20);
            c.disturbance.enabled = dist;
            c.controller.robust_k = [robust; N];
            let out = gaitlab_sim::run(&c).unwrap();
            let tail: Vec<&Sample> = out.samples.iter().filter(|s| s.step >= 15).collect();
            let tv = |within: bool| -> f64 {
                tail.windows(2)
                    .filter(|w| !within || w[0].step == w[1].step)
                    .map(|w| {
                        (0..N)
                            .map(|j| (w[1].tau[j] - w[0].tau[j]).abs())
                            .sum::<f64>()
                    })
                    .sum()
            };
            let peak: Vec<String> = (0..N)
                .map(|j| {
                    let p = tail.iter().map(|s| s.tau[j].abs()).fold(0.0, f64::max);
                    format!("{p:.1}")
                })
                .collect();
            println!(
                "  {:<22} robust k {robust:>4}: Σ RMS e (steps 16-20) {:.6} rad; TV τ {:.0} N·m within steps, {:.0} in all; peak |τ| {} N·m; {:?}",
                kind.label(),
                rms_last_steps(&out.samples, 5),
                tv(true),
                tv(false),
                peak.join("/"),
                out.error
            );
            if kind == ControllerKind::Adaptive {
                let (first, last) = (&out.samples[0], out.samples.last().unwrap());
                let r = gaitlab_sim::estimates::EstimateReport::new(&c, first, last).unwrap();
                for (j, e) in r.first_moments.iter().enumerate() {
                    println!(
                        "    μ{} {:<13} initial {:8.4} final {:8.4} true {:8.4} kg·m ({:+.3} %)",
                        j + 1,
                        gaitlab_sim::model::LINK_NAMES[j],
                        e.initial,
                        e.r#final,
                        e.r#true,
                        100.0 * (e.r#final / e.r#true - 1.0)
                    );
                }
                let (lo, hi) = out
                    .samples
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(lo, hi), s| {
                        let b = base_parameters(&c.model.links().map(|k| k.length_m), &s.estimate);
                        (lo.min(b.first_moment[2]), hi.max(b.first_moment[2]))
                    });
                println!("    torso μ₃ over the run: {lo:.4} to {hi:.4} kg·m");
            }
        }
    }
    // excitation: Y_β over step 10 of the adaptive run without disturbance, its columns
    // scaled by β (so each is that parameter's torque), stacked
    let c = pack_case(ControllerKind::Adaptive, 11);
    let out = gaitlab_sim::run(&c).unwrap();
    let model = c.model.build().unwrap();
    let l = model.links.map(|k| k.length_m);
    let beta = base_parameters(&l, &physical_parameters(&c.plant.build(&c.model).unwrap()));
    let scale: Vec<f64> = beta
        .inertia
        .iter()
        .chain(&beta.first_moment)
        .copied()
        .collect();
    let step: Vec<&Sample> = out.samples.iter().filter(|s| s.step == 10).collect();
    let qr_dot =
        |s: &Sample| -> [f64; N] { std::array::from_fn(|i| s.q_dot[i] - s.sliding_surface[i]) };
    let mut y = DMatrix::<f64>::zeros(5 * (step.len() - 2), 10);
    for (row, w) in step.windows(3).enumerate() {
        let s = w[1];
        let theta = gaitlab_sim::coords::theta_from_q(&s.q);
        let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
        // q̈_r by central differences of q̇_r (a sample holds q̇_r = q̇ − s, not q̈_r)
        let (a, b) = (qr_dot(w[0]), qr_dot(w[2]));
        let h = w[2].t_s - w[0].t_s;
        let qr_ddot: [f64; N] = std::array::from_fn(|i| (b[i] - a[i]) / h);
        let st = RegressorState {
            lengths: &l,
            gravity_mps2: model.gravity_mps2,
            sin: &sin,
            cos: &cos,
            theta_dot: &gaitlab_sim::coords::theta_from_q(&s.q_dot),
        };
        let yb = st.regressor_base(
            &gaitlab_sim::coords::theta_from_q(&qr_dot(s)),
            &gaitlab_sim::coords::theta_from_q(&qr_ddot),
        );
        for j in 0..N {
            for m in 0..10 {
                y[(5 * row + j, m)] = yb[j][m] * scale[m];
            }
        }
    }
    let norms: Vec<String> = (0..10)
        .map(|m| {
            format!(
                "{:.1}",
                y.column(m).norm() / ((step.len() - 2) as f64).sqrt()
            )
        })
        .collect();
    println!(
        "RMS torque of each base parameter over step 11 (J*1..5, μ1..5): {}",
        norms.join(", ")
    );
    for (what, m) in [
        ("all ten", y.clone()),
        ("μ only", y.columns(5, 5).into_owned()),
    ] {
        let sv = m.singular_values();
        println!(
            "{what}: singular values {:?}, condition number {:.1}",
            sv.iter().map(|v| format!("{v:.1}")).collect::<Vec<_>>(),
            sv.max() / sv.min()
        );
    }
}

/// The summary's report: initial and final estimates are the first and last samples',
/// the truth is the plant's with the legs as they stand at the last sample (a plant
/// whose legs differ, so that the swap shows), and the first moments and inertias are
/// the base parameters of each.
#[test]
fn the_estimate_report_holds_the_runs_start_end_and_truth() {
    use gaitlab_sim::estimates::{EstimateReport, plant_parameters_at};
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.plant.mass_error_pct = [10.0, -20.0, 0.0, 30.0, -15.0];
    let out = gaitlab_sim::run(&c).unwrap();
    let (first, last) = (&out.samples[0], out.samples.last().unwrap());
    assert_eq!(last.stance_leg, 1, "two steps: leg B stands at the end");
    let truth_b = physical_parameters(&c.plant.relabeled().build(&c.model).unwrap());
    let truth_a = physical_parameters(&c.plant.build(&c.model).unwrap());
    assert_eq!(plant_parameters_at(&c, last).unwrap(), truth_b);
    assert_eq!(plant_parameters_at(&c, first).unwrap(), truth_a);
    assert_ne!(truth_a, truth_b);
    let r = EstimateReport::new(&c, first, last).unwrap();
    assert_eq!(r.parameters.len(), NUM_PARAMS);
    let l = c.model.links().map(|k| k.length_m);
    let (b0, b1, bt) = (
        base_parameters(&l, &first.estimate),
        base_parameters(&l, &last.estimate),
        base_parameters(&l, &truth_b),
    );
    for (m, p) in r.parameters.iter().enumerate() {
        assert_eq!(p.name, regressor::parameter_name(m));
        assert_eq!(p.unit, ["kg", "kg·m", "kg·m²"][m % 3]);
        assert_eq!(
            (p.estimate.initial, p.estimate.r#final, p.estimate.r#true),
            (first.estimate[m], last.estimate[m], truth_b[m])
        );
    }
    for j in 0..N {
        let mu = r.first_moments[j];
        assert_eq!(
            (mu.initial, mu.r#final, mu.r#true),
            (b0.first_moment[j], b1.first_moment[j], bt.first_moment[j])
        );
        let ji = r.inertias[j];
        assert_eq!(
            (ji.initial, ji.r#final, ji.r#true),
            (b0.inertia[j], b1.inertia[j], bt.inertia[j])
        );
    }
    assert_eq!(regressor::parameter_name(0), "stance_shank_mass");
    assert_eq!(regressor::parameter_name(7), "torso_first_moment");
    assert_eq!(regressor::parameter_name(14), "swing_shank_inertia");
}
