//! The reference gait of Section III against its own constraints.

use approx::assert_relative_eq;

use gaitlab_sim::coords;
use gaitlab_sim::gait::{Gait, GaitParams, leg_ik};
use gaitlab_sim::model::{BipedModel, ModelParams, N};
use gaitlab_sim::poly::{Condition, Polynomial};

fn paper_gait() -> Gait {
    GaitParams::default().build(&BipedModel::paper()).unwrap()
}

fn times(tc: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| tc * i as f64 / n as f64)
}

/// Every polynomial meets each boundary condition it claims (eq. 15-22), and X_SL
/// meets X(T_F) = X_F (eq. 18a) for the defaults.
#[test]
fn polynomials_meet_their_boundary_conditions() {
    let g = paper_gait();
    let p = GaitParams::default();
    let tc = p.step_period_s;
    let eps = 1e-12;
    // eq. (15), (17), (19): X_SL
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(0.0, 0),
        -p.step_length_m / 2.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(tc, 0),
        p.step_length_m / 2.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(0.0, 1),
        0.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(tc, 1),
        0.0,
        epsilon = eps
    );
    assert_eq!(
        g.polynomial().unwrap().swing_x.coeffs.len(),
        4,
        "X_SL is a cubic (eq. 14a)"
    );
    // eq. (18a), met by the cubic for T_F = T_c/2, X_F = 0
    assert_relative_eq!(
        g.polynomial()
            .unwrap()
            .swing_x
            .eval(p.max_clearance_time_s, 0),
        p.max_clearance_x_m,
        epsilon = eps
    );
    // eq. (16)-(19): Y_SL
    assert_eq!(
        g.polynomial().unwrap().swing_y.coeffs.len(),
        6,
        "Y_SL is a quintic (eq. 14b)"
    );
    for (t, d, v) in [
        (0.0, 0, 0.0),
        (tc, 0, 0.0),
        (0.0, 1, 0.0),
        (tc, 1, 0.0),
        (p.max_clearance_time_s, 0, p.max_clearance_m),
        (p.max_clearance_time_s, 1, 0.0),
    ] {
        assert_relative_eq!(g.polynomial().unwrap().swing_y.eval(t, d), v, epsilon = eps);
    }
    // H_F is the maximum clearance
    let max_y = times(tc, 1000)
        .map(|t| g.polynomial().unwrap().swing_y.eval(t, 0))
        .fold(f64::MIN, f64::max);
    assert_relative_eq!(max_y, p.max_clearance_m, epsilon = 1e-9);
    // eq. (21): X_hip; eq. (22): Y_hip constant
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(0.0, 0),
        -p.hip_half_travel_m,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(tc, 0),
        p.hip_half_travel_m,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(0.0, 1),
        0.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(tc, 1),
        0.0,
        epsilon = eps
    );
    for t in times(tc, 50) {
        let (hip, _) = g.cartesian(t);
        assert_eq!(hip[0][1], p.hip_height_m);
        assert_eq!(hip[1][1], 0.0);
    }
}

/// A quintic through asymmetric conditions still meets them (the fit is general).
#[test]
fn polynomial_fit_is_exact_for_other_conditions() {
    let conds = [
        Condition::new(0.0, 0, 0.0),
        Condition::new(0.8, 0, 0.0),
        Condition::new(0.0, 1, 0.0),
        Condition::new(0.8, 1, 0.0),
        Condition::new(0.3, 0, 0.07),
        Condition::new(0.3, 1, 0.0),
    ];
    let p = Polynomial::fit(&conds).unwrap();
    for c in conds {
        assert_relative_eq!(p.eval(c.t, c.derivative), c.value, epsilon = 1e-12);
    }
    // the derivative of the evaluation is the evaluation of the derivative
    let h = 1e-6;
    let fd = (p.eval(0.5 + h, 0) - p.eval(0.5 - h, 0)) / (2.0 * h);
    assert_relative_eq!(fd, p.eval(0.5, 1), epsilon = 1e-8);
}

/// IK then forward kinematics returns the hip and the swing tip; the torso stays at
/// 0; both knees bend forward (positive flexion, knee ahead of the foot-hip line).
#[test]
fn inverse_kinematics_round_trips_and_keeps_posture_rules() {
    let model = BipedModel::paper();
    let g = paper_gait();
    for t in times(1.0, 200) {
        let r = g.reference(t);
        let theta = coords::theta_from_q(&r.q);
        assert!(theta[2].abs() < 1e-15, "torso θ₃ = {} at t = {t}", theta[2]);
        let pose = model.pose(&theta);
        assert_relative_eq!(pose.hip[0], r.hip[0], epsilon = 1e-12);
        assert_relative_eq!(pose.hip[1], r.hip[1], epsilon = 1e-12);
        assert_relative_eq!(pose.swing_tip[0], r.swing_tip[0], epsilon = 1e-12);
        assert_relative_eq!(pose.swing_tip[1], r.swing_tip[1], epsilon = 1e-12);
        // knees bend one way: q₁ (stance knee) and q₄ (swing knee) stay positive
        assert!(
            r.q[1] > 0.0 && r.q[4] > 0.0,
            "knee flexion {} {} at {t}",
            r.q[1],
            r.q[4]
        );
        // the knee lies on the +x side of the line from the ground point to the hip
        let side = |a: [f64; 2], b: [f64; 2], k: [f64; 2]| {
            // sign of the cross product (b − a) × (k − a); negative = to the right (+x)
            (b[0] - a[0]) * (k[1] - a[1]) - (b[1] - a[1]) * (k[0] - a[0])
        };
        assert!(side(pose.stance_foot, pose.hip, pose.stance_knee) < 0.0);
        assert!(side(pose.swing_tip, pose.hip, pose.swing_knee) < 0.0);
    }
}

/// q̇_d and q̈_d are the derivatives of q_d (checked against central differences).
#[test]
fn desired_rates_are_the_derivatives_of_the_desired_angles() {
    let g = paper_gait();
    let h = 1e-5;
    for t in [0.05, 0.2, 0.37, 0.5, 0.81, 0.95] {
        let (a, r, b) = (g.reference(t - h), g.reference(t), g.reference(t + h));
        for i in 0..N {
            let v = (b.q[i] - a.q[i]) / (2.0 * h);
            let acc = (b.q_dot[i] - a.q_dot[i]) / (2.0 * h);
            assert_relative_eq!(r.q_dot[i], v, epsilon = 1e-7, max_relative = 1e-6);
            assert_relative_eq!(r.q_ddot[i], acc, epsilon = 1e-6, max_relative = 1e-6);
        }
    }
}

/// The default gait starts at the paper's stance posture and is periodic under the
/// relabeling: eq. (13) maps q_d(T_c) to q_d(0), and the desired rates vanish at both
/// ends so the velocity reset loses nothing.
#[test]
fn relabeling_maps_the_end_of_a_step_to_its_start() {
    let g = paper_gait();
    let start = g.reference(0.0);
    let end = g.reference(g.period());
    // q0 = −10°, q1 = 15°, q2 = −25° (the stance leg and torso of the paper's posture)
    for (i, deg) in [(0, -10.0), (1, 15.0), (2, -25.0)] {
        assert_relative_eq!(start.q[i].to_degrees(), deg, epsilon = 1e-4);
    }
    // the knee-forward swing leg mirrors the stance triangle: q4 = q1
    assert_relative_eq!(start.q[4], start.q[1], epsilon = 1e-5);
    let mapped = coords::relabel(&end.q);
    for i in 0..N {
        // 1e-5: the defaults are 6-digit roundings, L_SL = 1.136045 vs 4 x_hip = 1.136044
        assert_relative_eq!(mapped[i], start.q[i], epsilon = 1e-5);
        assert!(start.q_dot[i].abs() < 1e-12 && end.q_dot[i].abs() < 1e-12);
    }
    // with L_SL exactly 4 x_hip the map is exact to rounding
    let exact = GaitParams {
        step_length_m: 4.0 * 0.284011,
        ..GaitParams::default()
    }
    .build(&BipedModel::paper())
    .unwrap();
    let mapped = coords::relabel(&exact.reference(1.0).q);
    for i in 0..N {
        assert_relative_eq!(mapped[i], exact.reference(0.0).q[i], epsilon = 1e-13);
    }
}

/// The leg IK solves the leg's geometry for a triangle with β > 90°, where the
/// printed sin⁻¹ of eq. (24) would pick the wrong angle.
#[test]
fn leg_ik_handles_obtuse_angle_at_the_foot() {
    // lower 0.37, upper 0.52, reach 0.3: β > 90° since 0.52² > 0.37² + 0.3²
    let r = [0.1, (0.3f64 * 0.3 - 0.1 * 0.1).sqrt()];
    let reach = r[0].hypot(r[1]);
    assert_relative_eq!(reach, 0.3, epsilon = 1e-15);
    let ik = leg_ik(r, [0.0; 2], [0.0; 2], 0.37, 0.52).unwrap();
    let p = [
        0.37 * ik.angle[0].sin() + 0.52 * ik.angle[1].sin(),
        0.37 * ik.angle[0].cos() + 0.52 * ik.angle[1].cos(),
    ];
    assert!(0.52f64.powi(2) > 0.37f64.powi(2) + reach * reach);
    assert_relative_eq!(p[0], r[0], epsilon = 1e-12);
    assert_relative_eq!(p[1], r[1], epsilon = 1e-12);
    // β, the angle at the foot between the lower link and the foot-hip line, is obtuse
    let beta = ik.angle[0] - r[0].atan2(r[1]);
    assert!(beta > std::f64::consts::FRAC_PI_2, "β = {beta}");
    assert_relative_eq!(ik.reach, 0.3, epsilon = 1e-15);
}

/// The reach limits of the leg IK, at and around each bound: a leg reaches up to
/// (not including) the span with the knee bent 1°, and down to (not including)
/// |L_upper − L_lower| + 1e-9.
#[test]
fn leg_ik_reach_limits_hold_at_their_bounds() {
    use gaitlab_sim::gait::{IkFailure, MIN_KNEE_FLEXION_RAD};
    let (lower, upper) = (0.37f64, 0.52f64);
    let max =
        (lower * lower + upper * upper + 2.0 * lower * upper * MIN_KNEE_FLEXION_RAD.cos()).sqrt();
    let ik = |reach: f64| leg_ik([0.0, reach], [0.0; 2], [0.0; 2], lower, upper);
    assert_eq!(ik(max).unwrap_err(), IkFailure::TooFar);
    let inside = ik(max * (1.0 - 1e-12)).unwrap();
    assert!((inside.knee_flexion - MIN_KNEE_FLEXION_RAD).abs() < 1e-4);
    let min = (upper - lower).abs() + 1e-9;
    assert_eq!(ik(min).unwrap_err(), IkFailure::TooClose);
    assert_eq!(ik(min - 1e-10).unwrap_err(), IkFailure::TooClose);
    assert!(ik(min + 1e-9).is_ok());
    assert_eq!(ik(f64::NAN).unwrap_err(), IkFailure::TooFar);
}

/// Each validation bound of a gait, exactly at it and just past it.
#[test]
fn gait_bounds_hold_exactly_at_their_limits() {
    let d = GaitParams::default();
    let model = BipedModel::paper();
    let leg = model.links[0].length_m + model.links[1].length_m;
    let build = |p: GaitParams| p.build(&model);
    // lengths, clearance and hip height must be > 0: zero is refused
    for (field, p) in [
        (
            "gait.step_length_m",
            GaitParams {
                step_length_m: 0.0,
                ..d.clone()
            },
        ),
        (
            "gait.max_clearance_m",
            GaitParams {
                max_clearance_m: 0.0,
                ..d.clone()
            },
        ),
        (
            "gait.hip_height_m",
            GaitParams {
                hip_height_m: 0.0,
                ..d.clone()
            },
        ),
    ] {
        let e = build(p).unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.message.contains("must be > 0"), "{e}");
    }
    // the hip half-travel may be 0 (the hip stands still), not below
    assert!(
        build(GaitParams {
            hip_half_travel_m: 0.0,
            step_length_m: 0.5,
            ..d.clone()
        })
        .is_ok()
    );
    let e = build(GaitParams {
        hip_half_travel_m: -1e-9,
        ..d.clone()
    })
    .unwrap_err();
    assert_eq!(e.field, "gait.hip_half_travel_m");
    assert!(e.message.contains(">= 0"), "{e}");
    // T_F strictly inside (0, T_c): both ends refused, just inside accepted
    for tf in [0.0, 1.0] {
        let e = build(GaitParams {
            max_clearance_time_s: tf,
            ..d.clone()
        })
        .unwrap_err();
        assert_eq!(e.field, "gait.max_clearance_time_s", "T_F = {tf}");
        assert!(e.message.contains("strictly between"), "{e}");
    }
    // (just inside, X_F set to where the cubic passes: refused, if at all, by the
    // ground check, not by the range)
    for tf in [1e-9, 1.0 - 1e-9] {
        let x_f = build(GaitParams {
            max_clearance_time_s: 0.5,
            ..d.clone()
        })
        .unwrap()
        .polynomial()
        .unwrap()
        .swing_x
        .eval(tf, 0);
        if let Err(e) = build(GaitParams {
            max_clearance_time_s: tf,
            max_clearance_x_m: x_f,
            ..d.clone()
        }) {
            assert!(!e.message.contains("strictly between"), "T_F = {tf}: {e}");
        }
    }
    // X_F within 1 mm of the cubic's X_SL(T_F) = 0 is accepted, beyond refused
    let tol = gaitlab_sim::gait::X_F_TOLERANCE_M;
    for (x_f, ok) in [
        (0.999 * tol, true),
        (-0.999 * tol, true),
        (1.001 * tol, false),
    ] {
        let r = build(GaitParams {
            max_clearance_x_m: x_f,
            ..d.clone()
        });
        assert_eq!(r.is_ok(), ok, "X_F = {x_f}: {r:?}");
        if let Err(e) = r {
            assert_eq!(e.field, "gait.max_clearance_x_m");
        }
    }
    // spans: a span equal to the legs passes the span check (it is refused, if at
    // all, along the path); a longer one is refused by the span check
    let spans = |p: GaitParams| build(p).err().map(|e| (e.field, e.message));
    for (field, at, past) in [
        (
            "gait.hip_half_travel_m",
            GaitParams {
                hip_half_travel_m: leg,
                ..d.clone()
            },
            GaitParams {
                hip_half_travel_m: leg * (1.0 + 1e-12),
                ..d.clone()
            },
        ),
        (
            "gait.step_length_m",
            GaitParams {
                step_length_m: 2.0 * leg,
                ..d.clone()
            },
            GaitParams {
                step_length_m: 2.0 * leg * (1.0 + 1e-12),
                ..d.clone()
            },
        ),
        (
            "gait.hip_height_m",
            GaitParams {
                hip_height_m: leg,
                ..d.clone()
            },
            GaitParams {
                hip_height_m: leg * (1.0 + 1e-12),
                ..d.clone()
            },
        ),
    ] {
        let span_refusal = "more than the legs can span";
        if let Some((_, message)) = spans(at) {
            assert!(
                !message.contains(span_refusal),
                "{field} at the bound: {message}"
            );
        }
        let (f, message) = spans(past).expect("past the bound is refused");
        assert_eq!(f, field);
        assert!(message.contains(span_refusal), "{message}");
    }
    // the period range is closed: its ends are accepted (see tests/config.rs), just
    // past them refused
    let (lo, hi) = gaitlab_sim::params::STEP_PERIOD_RANGE_S;
    for tc in [lo * (1.0 - 1e-9), hi * (1.0 + 1e-9)] {
        let e = build(GaitParams {
            step_period_s: tc,
            max_clearance_time_s: tc / 2.0,
            ..d.clone()
        })
        .unwrap_err();
        assert_eq!(e.field, "gait.step_period_s", "T_c = {tc}");
    }
}

fn refused_field(p: GaitParams) -> String {
    let err = p.build(&BipedModel::paper()).unwrap_err();
    assert!(!err.message.is_empty());
    err.field
}

/// Unreachable, knee-straightening or inconsistent gaits are refused and the error
/// names the parameter to change.
#[test]
fn bad_gaits_are_refused_with_the_parameter_to_change() {
    let d = GaitParams::default();
    // hip too high: the stance leg cannot reach (condition 1)
    assert_eq!(
        refused_field(GaitParams {
            hip_height_m: 0.95,
            ..d.clone()
        }),
        "gait.hip_height_m"
    );
    // a hip travel longer than the stance leg, whatever the hip height
    assert_eq!(
        refused_field(GaitParams {
            step_length_m: 3.6,
            hip_half_travel_m: 0.9,
            ..d.clone()
        }),
        "gait.hip_half_travel_m"
    );
    // a step longer than the swing leg can span
    assert_eq!(
        refused_field(GaitParams {
            step_length_m: 2.4,
            ..d.clone()
        }),
        "gait.step_length_m"
    );
    // hip lower than |thigh − shank| above the tip
    assert_eq!(
        refused_field(GaitParams {
            hip_height_m: 0.1,
            hip_half_travel_m: 0.0,
            step_length_m: 0.01,
            ..d.clone()
        }),
        "gait.hip_height_m"
    );
    // X_F the cubic cannot meet
    let e = GaitParams {
        max_clearance_x_m: 0.2,
        ..d.clone()
    }
    .build(&BipedModel::paper())
    .unwrap_err();
    assert_eq!(e.field, "gait.max_clearance_x_m");
    assert!(e.message.contains("0.000000"), "{}", e.message);
    // T_F outside (0, T_c)
    assert_eq!(
        refused_field(GaitParams {
            max_clearance_time_s: 1.2,
            ..d.clone()
        }),
        "gait.max_clearance_time_s"
    );
    // a T_F so early that the quintic dips below the ground (X_F moved to match)
    let early = GaitParams {
        max_clearance_time_s: 0.15,
        ..d.clone()
    };
    let x_at = early.build(&BipedModel::paper()).err().map(|e| e.field);
    assert_eq!(x_at.as_deref(), Some("gait.max_clearance_x_m"));
    let model = BipedModel::paper();
    let xf = {
        let probe = GaitParams {
            max_clearance_time_s: 0.5,
            ..d.clone()
        }
        .build(&model)
        .unwrap();
        probe.polynomial().unwrap().swing_x.eval(0.15, 0)
    };
    assert_eq!(
        refused_field(GaitParams {
            max_clearance_time_s: 0.15,
            max_clearance_x_m: xf,
            ..d.clone()
        }),
        "gait.max_clearance_time_s"
    );
    // non-positive and non-finite values
    assert_eq!(
        refused_field(GaitParams {
            step_period_s: 0.0,
            ..d.clone()
        }),
        "gait.step_period_s"
    );
    assert_eq!(
        refused_field(GaitParams {
            max_clearance_m: -0.01,
            ..d.clone()
        }),
        "gait.max_clearance_m"
    );
    assert_eq!(
        refused_field(GaitParams {
            hip_height_m: f64::NAN,
            ..d.clone()
        }),
        "gait.hip_height_m"
    );
}

/// The swing leg out of reach at the step's start, where its hip-to-tip span is
/// L_SL/2 − x_hip across and H down: when the horizontal span fits the leg with room
/// (under 95 % of L₄ + L₅), a lower hip brings the tip within reach and the error names
/// hip_height_m; when the step alone is too wide for the leg, it names step_length_m.
#[test]
fn a_swing_leg_out_of_reach_blames_the_hip_or_the_step_by_its_horizontal_span() {
    let model = BipedModel::paper();
    let leg = model.links[3].length_m + model.links[4].length_m;
    let d = GaitParams::default();
    // across 0.7 − 0.2 = 0.5 m, down 0.836 m: 0.97 m, beyond the 0.89 m leg
    let high_hip = GaitParams {
        step_length_m: 1.4,
        hip_half_travel_m: 0.2,
        ..d.clone()
    };
    let across = high_hip.step_length_m / 2.0 - high_hip.hip_half_travel_m;
    assert!(across < 0.95 * leg && across.hypot(high_hip.hip_height_m) > leg);
    let e = high_hip.build(&model).unwrap_err();
    assert_eq!(e.field, "gait.hip_height_m", "{}", e.message);
    assert!(
        e.message.contains("the swing leg") && e.message.contains("t = 0.000 s"),
        "{}",
        e.message
    );
    // the change it names works: with the hip at 0.7 m the span is 0.86 m
    GaitParams {
        hip_height_m: 0.7,
        ..high_hip.clone()
    }
    .build(&model)
    .unwrap();

    // across 0.875 m, more than 95 % of the leg: no hip height would do
    let wide = GaitParams {
        step_length_m: 1.75,
        hip_half_travel_m: 0.0,
        ..d.clone()
    };
    let across = wide.step_length_m / 2.0;
    assert!(across >= 0.95 * leg && wide.step_length_m <= 2.0 * leg);
    let e = wide.build(&model).unwrap_err();
    assert_eq!(e.field, "gait.step_length_m", "{}", e.message);
    assert!(e.message.contains("the swing leg"), "{}", e.message);
}

/// Bad model parameters are refused by name.
#[test]
fn bad_models_are_refused_with_the_parameter_to_change() {
    let mut p = ModelParams::default();
    p.thigh.mass_kg = 0.0;
    assert_eq!(p.build().unwrap_err().field, "model.thigh.mass_kg");
    let mut p = ModelParams::default();
    p.torso.inertia_kgm2 = -1.0;
    assert_eq!(p.build().unwrap_err().field, "model.torso.inertia_kgm2");
    let mut p = ModelParams::default();
    p.shank.com_m = 0.5;
    assert_eq!(p.build().unwrap_err().field, "model.shank.com_m");
    let p = ModelParams {
        gravity_mps2: f64::INFINITY,
        ..Default::default()
    };
    assert_eq!(p.build().unwrap_err().field, "model.gravity_mps2");
}

/// Lengths must be positive, for every link.
#[test]
fn non_positive_lengths_are_refused() {
    for (name, set) in [
        (
            "model.shank.length_m",
            (|p: &mut ModelParams| p.shank.length_m = 0.0) as fn(&mut ModelParams),
        ),
        ("model.thigh.length_m", |p: &mut ModelParams| {
            p.thigh.length_m = -0.5
        }),
        ("model.torso.length_m", |p: &mut ModelParams| {
            p.torso.length_m = 0.0
        }),
        ("model.shank.mass_kg", |p: &mut ModelParams| {
            p.shank.mass_kg = -3.0
        }),
    ] {
        let mut p = ModelParams::default();
        set(&mut p);
        let e = p.build().unwrap_err();
        assert_eq!(e.field, name, "{e}");
        assert!(e.message.contains("must be"), "{e}");
    }
}

/// The reference is checked at 2001 instants when the gait is built, but a run asks
/// for it at every half step (40,001 instants at 20,000 steps per step, any instant on
/// the analytic path): at a gait barely within reach, an instant between two checked
/// ones used to panic in the IK. Such instants now take the nearest posture, finite.
#[test]
fn a_gait_at_the_edge_of_reach_gives_a_finite_reference_everywhere() {
    let model = BipedModel::paper();
    // T_F off the grid of checked instants (X_F where the cubic passes then), and the
    // highest clearance the legs accept: the swing tip comes closest to the hip
    // between two checked instants
    let tf = 0.50037;
    let d = GaitParams::default();
    let x_f = GaitParams {
        max_clearance_time_s: tf,
        ..d.clone()
    }
    .build(&model)
    .unwrap()
    .polynomial()
    .unwrap()
    .swing_x
    .eval(tf, 0);
    let at = |clearance: f64| GaitParams {
        max_clearance_time_s: tf,
        max_clearance_x_m: x_f,
        max_clearance_m: clearance,
        ..d.clone()
    };
    let (mut ok, mut bad) = (0.05, 0.85);
    while bad - ok > 1e-12 {
        let mid = 0.5 * (ok + bad);
        if at(mid).build(&model).is_ok() {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    let g = at(ok).build(&model).unwrap();
    for t in times(g.period(), 400_000) {
        let r = g.reference(t);
        for v in r.q.iter().chain(&r.q_dot).chain(&r.q_ddot) {
            assert!(v.is_finite(), "t = {t}: {r:?}");
        }
    }
}

/// A gait that does not repeat (L_SL = 0.8 m with x_hip left at 0.284 m): the jump the
/// reference makes at the step change is what the tracking error does there under
/// CTC, the defect names the joint and the x_hip = L_SL/4 that removes it, and that
/// value does remove it. The default gait has none.
#[test]
fn a_gait_that_does_not_repeat_is_named_with_its_fix() {
    use gaitlab_sim::{self as sim, Config};
    assert!(paper_gait().periodicity_defect().is_none());
    assert!(
        paper_gait()
            .step_change_jump()
            .iter()
            .all(|j| j.abs() < 1e-4)
    );
    let mut config = Config::default();
    config.gait.step_length_m = 0.8;
    config.simulation.steps = 2;
    let model = config.model.build().unwrap();
    let gait = config.gait.build(&model).unwrap();
    let jump = gait.step_change_jump();
    let d = gait
        .periodicity_defect()
        .expect("L_SL = 0.8 m with x_hip = 0.284 m jumps");
    let worst = (0..N)
        .max_by(|&a, &b| jump[a].abs().total_cmp(&jump[b].abs()))
        .unwrap();
    assert_eq!(d.joint, worst);
    assert!((d.jump_deg - jump[worst].to_degrees()).abs() < 1e-12);
    assert!(d.jump_deg.abs() > 20.0, "{d}");
    assert_eq!(d.hip_half_travel_m, 0.2);
    let text = d.to_string();
    assert!(
        text.contains(&format!("q{} (", d.joint)) && text.contains("gait.hip_half_travel_m = 0.2"),
        "{text}"
    );
    // started on its gait, CTC tracks it exactly until the step change, where the error
    // jumps by the reference's jump (the velocity reset adds nothing: q̇_d = 0 there)
    let start = gait.reference(0.0);
    config.simulation.initial_q_deg = start.q.map(f64::to_degrees);
    let out = sim::run(&config).unwrap();
    let last_of_first = out.samples.iter().rfind(|s| s.step == 0).unwrap();
    let first_of_second = out.samples.iter().find(|s| s.step == 1).unwrap();
    assert!(
        last_of_first.error.iter().all(|e| e.abs() < 1e-9),
        "{:?}",
        last_of_first.error
    );
    for i in 0..N {
        assert!(
            (first_of_second.error[i] - jump[i]).abs() < 2e-3,
            "q{i}: error {} after the step change, reference jump {}",
            first_of_second.error[i],
            jump[i]
        );
    }
    // the fix removes it
    config.gait.hip_half_travel_m = d.hip_half_travel_m;
    let fixed = config.gait.build(&model).unwrap();
    assert!(
        fixed.periodicity_defect().is_none(),
        "{:?}",
        fixed.step_change_jump()
    );
}

/// An unreachable gait names the parameter that fixes it: the hip height where the
/// horizontal span fits the leg (under 0.95 of its length) and only the height is too
/// much, the horizontal travel where the span alone is too long.
#[test]
fn an_unreachable_gait_names_the_parameter_that_fixes_it() {
    let model = BipedModel::paper();
    let leg = model.links[0].length_m + model.links[1].length_m;
    // the stance leg at t = 0 spans x_hip horizontally (the swing tip starts under the
    // hip with L_SL = 2 x_hip), and the hip height vertically
    let field = |x_hip: f64, height: f64| {
        GaitParams {
            hip_half_travel_m: x_hip,
            step_length_m: 2.0 * x_hip,
            hip_height_m: height,
            ..GaitParams::default()
        }
        .build(&model)
        .unwrap_err()
        .field
    };
    // a horizontal span of 0.9 of the leg: lowering the hip would reach
    assert_eq!(field(0.9 * leg, 0.6 * leg), "gait.hip_height_m");
    // 0.97 of the leg: no hip height reaches (0.95 is the margin)
    assert_eq!(field(0.97 * leg, 0.3 * leg), "gait.hip_half_travel_m");
}
