//! The tolerances of the gait's checks (Section III, conditions 1 and 2, and the
//! periodicity of the relabeled gait), each with the test of its bound.

/// How far below the ground the swing tip may be by rounding alone, in m: Y_SL is 0 at
/// both ends of the step, where the quintic evaluates to about 1e-16.
pub(crate) const GROUND_ROUNDING_M: f64 = 1e-12;

/// Share of a leg's length (L_thigh + L_shank) a horizontal span may take for lowering
/// the hip alone to bring the tip within reach (the vertical span then takes the rest).
pub(crate) const HORIZONTAL_REACH_SHARE: f64 = 0.95;

/// Largest reference jump at the step change, in degrees, of a gait that repeats.
pub(crate) const PERIODIC_JUMP_DEG: f64 = 0.01;

/// Whether a swing-tip height y (m) is below the ground, beyond rounding.
pub(crate) fn below_ground(y: f64) -> bool {
    y < -GROUND_ROUNDING_M
}

/// Whether a horizontal hip-to-tip distance dx (m) leaves room for a hip low enough
/// to reach the tip with links `lower` and `upper` (m).
pub(crate) fn spans_horizontally(dx: f64, lower: f64, upper: f64) -> bool {
    dx.abs() < HORIZONTAL_REACH_SHARE * (lower + upper)
}

/// Whether a reference jump at the step change (degrees, either sign) breaks the
/// gait's periodicity.
pub(crate) fn breaks_period(jump_deg: f64) -> bool {
    jump_deg.abs() > PERIODIC_JUMP_DEG
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each tolerance admits its bound and refuses the next float past it.
    #[test]
    fn tolerances_hold_at_their_bounds() {
        assert!(!below_ground(0.0));
        assert!(!below_ground(-GROUND_ROUNDING_M));
        assert!(below_ground((-GROUND_ROUNDING_M).next_down()));
        assert!(below_ground(-1e-3));

        let (lower, upper) = (0.37, 0.52);
        let bound = HORIZONTAL_REACH_SHARE * (lower + upper);
        for sign in [1.0, -1.0] {
            assert!(spans_horizontally(sign * bound.next_down(), lower, upper));
            assert!(!spans_horizontally(sign * bound, lower, upper));
        }
        assert!(spans_horizontally(0.0, lower, upper));

        for sign in [1.0, -1.0] {
            assert!(!breaks_period(sign * PERIODIC_JUMP_DEG));
            assert!(breaks_period(sign * PERIODIC_JUMP_DEG.next_up()));
        }
        assert!(!breaks_period(0.0));
    }
}
