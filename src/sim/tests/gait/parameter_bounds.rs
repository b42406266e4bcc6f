//! Each bound of a gait and of a model, at and just past it.

use super::*;

/// Each validation bound of a gait, exactly at it and just past it.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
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
        assert_eq!(e.field(), field);
        assert!(e.message().contains("must be > 0"), "{e}");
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
    assert_eq!(e.field(), "gait.hip_half_travel_m");
    assert!(e.message().contains(">= 0"), "{e}");
    // T_F strictly inside (0, T_c): both ends refused, just inside accepted
    for tf in [0.0, 1.0] {
        let e = build(GaitParams {
            max_clearance_time_s: tf,
            ..d.clone()
        })
        .unwrap_err();
        assert_eq!(e.field(), "gait.max_clearance_time_s", "T_F = {tf}");
        assert!(e.message().contains("strictly between"), "{e}");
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
            assert!(!e.message().contains("strictly between"), "T_F = {tf}: {e}");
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
            assert_eq!(e.field(), "gait.max_clearance_x_m");
        }
    }
    // spans: a span equal to the legs passes the span check (it is refused, if at
    // all, along the path); a longer one is refused by the span check
    let spans = |p: GaitParams| build(p).err().map(|e| (e.field().to_string(), e.message()));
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
    // the period range is closed: its ends are accepted (see tests/config/error_messages.rs), just
    // past them refused
    let (lo, hi) = gaitlab_sim::params::STEP_PERIOD_RANGE_S;
    for tc in [lo * (1.0 - 1e-9), hi * (1.0 + 1e-9)] {
        let e = build(GaitParams {
            step_period_s: tc,
            max_clearance_time_s: tc / 2.0,
            ..d.clone()
        })
        .unwrap_err();
        assert_eq!(e.field(), "gait.step_period_s", "T_c = {tc}");
    }
}

/// Bad model parameters are refused by name.
#[test]
fn bad_models_are_refused_with_the_parameter_to_change() {
    let mut p = ModelParams::default();
    p.thigh.mass_kg = 0.0;
    assert_eq!(p.build().unwrap_err().field(), "model.thigh.mass_kg");
    let mut p = ModelParams::default();
    p.torso.inertia_kgm2 = -1.0;
    assert_eq!(p.build().unwrap_err().field(), "model.torso.inertia_kgm2");
    let mut p = ModelParams::default();
    p.shank.com_m = 0.5;
    assert_eq!(p.build().unwrap_err().field(), "model.shank.com_m");
    let p = ModelParams {
        gravity_mps2: f64::INFINITY,
        ..Default::default()
    };
    assert_eq!(p.build().unwrap_err().field(), "model.gravity_mps2");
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
        assert_eq!(e.field(), name, "{e}");
        assert!(e.message().contains("must be"), "{e}");
    }
}
