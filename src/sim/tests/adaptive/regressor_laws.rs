//! The regressor: Y p is the equations of motion; base parameters, identifiability, the leg swap.

use super::*;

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
