//! Geometric inverse kinematics of one leg (eq. 23-27, corrected; see [`super::gait`]
//! for the derivation): the two link angles of a two-link chain from a ground point up
//! to the hip, with analytic rates and accelerations.

/// Smallest knee flexion accepted anywhere on the gait, in rad (1°). A straight knee
/// makes the leg Jacobian singular and is where a knee would reverse (condition 2).
pub const MIN_KNEE_FLEXION_RAD: f64 = std::f64::consts::PI / 180.0;

/// Angles of one leg from the inverse kinematics, in the stance-like form: a chain
/// from a ground point up to the hip, lower link then upper link, both pointing up
/// along (sin φ, cos φ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegAngles {
    /// φ of the lower link and of the upper link, in rad.
    pub angle: [f64; 2],
    /// φ̇, in rad/s.
    pub rate: [f64; 2],
    /// φ̈, in rad/s².
    pub accel: [f64; 2],
    /// Knee flexion θ_k = φ_lower − φ_upper, in rad (eq. 23).
    pub knee_flexion: f64,
    /// Distance L₀ from the ground point to the hip, in m.
    pub reach: f64,
}

/// Why a leg cannot reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IkFailure {
    /// L₀ ≥ L_lower + L_upper − margin: the leg would have to straighten or more.
    TooFar,
    /// L₀ ≤ |L_upper − L_lower|: the hip is too close to the tip.
    TooClose,
}

/// Geometric inverse kinematics of one leg (eq. 23-27, corrected), with analytic
/// rates. `r` is the vector from the ground point (foot or swing tip) to the hip.
// (r, ṙ, r̈) => φ, φ̇, φ̈
pub fn leg_ik(
    r: [f64; 2],
    r_dot: [f64; 2],
    r_ddot: [f64; 2],
    lower: f64,
    upper: f64,
) -> Result<LegAngles, IkFailure> {
    let reach = r[0].hypot(r[1]);
    let max_reach =
        (lower * lower + upper * upper + 2.0 * lower * upper * MIN_KNEE_FLEXION_RAD.cos()).sqrt();
    if reach.is_nan() || reach >= max_reach {
        return Err(IkFailure::TooFar);
    }
    if reach <= (upper - lower).abs() + 1e-9 {
        return Err(IkFailure::TooClose);
    }
    Ok(leg_ik_unchecked(r, r_dot, r_ddot, lower, upper))
}

/// [`leg_ik`] without the reach checks: the cosines are clamped, so a reach just past
/// the limits gives the nearest posture.
pub(crate) fn leg_ik_unchecked(
    r: [f64; 2],
    r_dot: [f64; 2],
    r_ddot: [f64; 2],
    lower: f64,
    upper: f64,
) -> LegAngles {
    let reach = r[0].hypot(r[1]);
    // eq. (25), corrected: angle of the ground-to-hip line from the vertical.
    let alpha = r[0].atan2(r[1]);
    // eq. (23): knee flexion from the cosine rule.
    let cos_k =
        ((reach * reach - lower * lower - upper * upper) / (2.0 * lower * upper)).clamp(-1.0, 1.0);
    let knee = cos_k.acos();
    // eq. (24): angle at the ground point between the lower link and the line.
    let cos_b =
        ((lower * lower + reach * reach - upper * upper) / (2.0 * lower * reach)).clamp(-1.0, 1.0);
    let beta = cos_b.acos();
    // eq. (26)-(27): φ_lower = α + β (knee forward), φ_upper = φ_lower − θ_k.
    let p1 = alpha + beta;
    let p2 = p1 - knee;
    let (s1, c1) = p1.sin_cos();
    let (s2, c2) = p2.sin_cos();
    // r = a (sin φ₁, cos φ₁) + b (sin φ₂, cos φ₂); J = ∂r/∂φ.
    let j = [[lower * c1, upper * c2], [-lower * s1, -upper * s2]];
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    let solve = |v: [f64; 2]| {
        [
            (j[1][1] * v[0] - j[0][1] * v[1]) / det,
            (-j[1][0] * v[0] + j[0][0] * v[1]) / det,
        ]
    };
    let rate = solve(r_dot);
    // J̇ φ̇ = ∂²r/∂φ² terms.
    let jdot_rate = [
        -lower * s1 * rate[0] * rate[0] - upper * s2 * rate[1] * rate[1],
        -lower * c1 * rate[0] * rate[0] - upper * c2 * rate[1] * rate[1],
    ];
    let accel = solve([r_ddot[0] - jdot_rate[0], r_ddot[1] - jdot_rate[1]]);
    LegAngles {
        angle: [p1, p2],
        rate,
        accel,
        knee_flexion: knee,
        reach,
    }
}
