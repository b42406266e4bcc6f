//! Unreachable or inconsistent gaits are refused, naming the parameter to change.

use super::*;

fn refused_field(p: GaitParams) -> String {
    let err = p.build(&BipedModel::paper()).unwrap_err();
    assert!(!err.message().is_empty());
    err.field().to_string()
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
    assert_eq!(e.field(), "gait.max_clearance_x_m");
    assert!(e.message().contains("0.000000"), "{}", e.message());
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
    let x_at = early
        .build(&BipedModel::paper())
        .err()
        .map(|e| e.field().to_string());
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
    assert_eq!(e.field(), "gait.hip_height_m", "{}", e.message());
    assert!(
        e.message().contains("the swing leg") && e.message().contains("t = 0.000 s"),
        "{}",
        e.message()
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
    assert_eq!(e.field(), "gait.step_length_m", "{}", e.message());
    assert!(e.message().contains("the swing leg"), "{}", e.message());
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
        .field()
        .to_string()
    };
    // a horizontal span of 0.9 of the leg: lowering the hip would reach
    assert_eq!(field(0.9 * leg, 0.6 * leg), "gait.hip_height_m");
    // 0.97 of the leg: no hip height reaches (0.95 is the margin)
    assert_eq!(field(0.97 * leg, 0.3 * leg), "gait.hip_half_travel_m");
}
