//! Auto-tuning of controller gains (`gaitlab tune`): argmin's particle swarm searches
//! a box of configuration fields (set by path, as [`crate::sweep`] sets them) for the
//! lowest weighted sum of summary metrics ([`crate::sweep::METRICS`]).
//!
//! # The search
//!
//! Each field's range `LO:HI` is mapped to a coordinate `u ∈ [0, 1]` (on a log scale
//! when LO > 0, so each decade of a gain gets the same share; linearly otherwise) and
//! the swarm flies in the unit box. A budget of B evaluations is P particles × G
//! generations ([`Budget`]); each generation's P runs are independent and run in
//! parallel (rayon), and their results are taken in particle order, so the search is
//! the same for any number of threads. The swarm's random numbers come from a
//! xoshiro256++ generator seeded with `--seed`: the same seed gives the same
//! evaluations, digit for digit. Particle 0 starts at the base configuration's values
//! when they lie in the box (the tuned result is then never worse than the base).
//!
//! # Infeasible runs
//!
//! A run that fails (diverges, falls, loses its inertia, or a configuration that does
//! not validate), or that reaches a torque limit on any sample, is infeasible: its
//! objective is +∞ for the swarm (it is rejected, never ranked against a feasible
//! one), and the convergence CSV leaves its objective empty and says why in `status`.
//!
//! # The modules
//!
//! [`spec`] parses what the flags give (the objective, the bounds, the budget) into
//! the fields searched; [`evaluation`] is one run's verdict and the search's outcome;
//! [`search`] is the checked problem and the swarm that searches it.

pub mod evaluation;
pub mod search;
pub mod spec;

pub use evaluation::{Evaluation, Outcome, Verdict};
pub use search::Tuning;
pub use spec::{
    Bound, Budget, DEFAULT_BUDGET, DEFAULT_OBJECTIVE, MAX_BUDGET, MAX_PARAMS, Objective, Param,
    TuneError, default_range, parse_budget,
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::METRICS;
    use gaitlab_sim::Config;

    #[test]
    fn objectives_parse_and_sum_in_order() {
        let o = Objective::parse("rms_e=1,chatter=0.001").unwrap();
        assert_eq!(o.spec(), "rms_e=1,chatter=0.001");
        let mut m = [0.0; METRICS.len()];
        m[5] = 0.5;
        m[8] = 100.0;
        assert_eq!(o.value(&m), 0.5 + 0.1);
        for bad in [
            "",
            "rms_e",
            "speed=1",
            "rms_e=-1",
            "rms_e=nan",
            "rms_e=0",
            "rms_e=1,rms_e=2",
        ] {
            assert!(Objective::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn bounds_budgets_and_coordinates() {
        assert_eq!(
            Bound::parse("controller.k=1:100").unwrap(),
            Bound {
                key: "controller.k".into(),
                lo: 1.0,
                hi: 100.0
            }
        );
        for bad in ["k", "=1:2", "k=2:1", "k=1:1", "k=1", "k=x:2", "k=1:inf"] {
            assert!(Bound::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(
            Budget::of(200),
            Budget {
                particles: 20,
                generations: 10
            }
        );
        assert_eq!(
            Budget::of(3),
            Budget {
                particles: 3,
                generations: 1
            }
        );
        assert_eq!(Budget::of(24).evaluations(), 24);
        assert!(Budget::of(1001).evaluations() <= 1001);
        for bad in ["0", "100001", "-1", "x"] {
            assert!(parse_budget(bad).is_err(), "{bad}");
        }
        let base = Config::preset("case2-smc").unwrap();
        let t = Tuning::new(
            &base,
            &["controller.k".into()],
            &[],
            Objective::parse(DEFAULT_OBJECTIVE).unwrap(),
            10,
            0,
        )
        .unwrap();
        let p = &t.params()[0];
        assert_eq!((p.lo, p.hi, p.log), (2.0, 200.0, true));
        assert_eq!((p.value(0.0), p.value(1.0)), (2.0, 200.0));
        assert!((p.value(0.5) - 20.0).abs() < 1e-9);
        assert!((p.coordinate(20.0) - 0.5).abs() < 1e-12);
        assert_eq!(t.base_values(), Some(vec![20.0]));
    }
}
