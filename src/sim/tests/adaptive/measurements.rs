//! The measurement, printed by an ignored test.

use super::*;

/// The measurement, printed (not a check): `cargo test -p gaitlab-sim --release
/// --test adaptive -- --ignored --nocapture measurements`. A 20 kg pack 0.3 m above the
/// hip, 20 steps, CTC, SMC boundary layer and the adaptive law at their defaults (Λ = λ
/// = 10), without and with the disturbance of eq. (50): the summed RMS error of the
/// last five steps, the torque's total variation over them (within steps, and all of
/// it), the estimates of μⱼ, and how well one step excites each base parameter.
#[test]
#[ignore = "prints the closing note's figures"]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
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
