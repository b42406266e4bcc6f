//! The adaptive gains' checks: bad gains refused by key, Γ as one number or fifteen.

use super::*;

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
