//! The gait reference at the integrator's stage times, tabulated when that is small.
//!
//! RK4 needs q_d, q̇_d, q̈_d at t, t + h/2 and t + h of the step clock, so one walking
//! step needs the reference at 2n + 1 half steps (n integrator steps per walking step).
//! Up to [`MAX_TABLE_SUBSTEPS`] steps (dt ≥ 50 µs at T_c = 1 s) they are computed once
//! (at most about 7 MB); beyond, every stage evaluates the gait's analytic IK, which is
//! slower but takes no memory.

use std::borrow::Cow;

use super::gait::{Gait, Reference};

/// Largest number of integrator steps per walking step for which the reference is
/// tabulated.
pub const MAX_TABLE_SUBSTEPS: usize = 20_000;

/// q_d, q̇_d, q̈_d of one walking step at every half step of the integrator.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceTable {
    gait: Gait,
    half_dt_s: f64,
    /// Empty when the reference is evaluated on demand.
    table: Vec<Reference>,
}

impl ReferenceTable {
    /// The reference of `gait` for `substeps` integrator steps per walking step.
    pub fn new(gait: Gait, substeps: usize) -> Self {
        let half_dt_s = gait.period() / substeps as f64 / 2.0;
        let table = if substeps <= MAX_TABLE_SUBSTEPS {
            (0..=2 * substeps)
                .map(|i| gait.reference(i as f64 * half_dt_s))
                .collect()
        } else {
            Vec::new()
        };
        Self {
            gait,
            half_dt_s,
            table,
        }
    }

    /// The gait.
    pub fn gait(&self) -> &Gait {
        &self.gait
    }

    /// Whether the reference is tabulated (false: evaluated at every stage).
    pub fn is_tabulated(&self) -> bool {
        !self.table.is_empty()
    }

    /// The reference at local time `half_index` · dt/2, clamped to [0, T_c]: borrowed
    /// from the table (no copy), or computed where there is no table or, defensively,
    /// past its end (the stages reach half step 2n, the table's last, at most).
    #[inline]
    pub fn at(&self, half_index: usize) -> Cow<'_, Reference> {
        match self.table.get(half_index) {
            Some(r) => Cow::Borrowed(r),
            None => {
                let t = (half_index as f64 * self.half_dt_s).min(self.gait.period());
                Cow::Owned(self.gait.reference(t))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{GaitParams, ModelParams};

    #[test]
    fn the_table_and_the_analytic_reference_agree() {
        let model = ModelParams::default().build().unwrap();
        let gait = GaitParams::default().build(&model).unwrap();
        let small = ReferenceTable::new(gait.clone(), 1000);
        assert!(small.is_tabulated());
        let big = ReferenceTable::new(gait.clone(), 4 * MAX_TABLE_SUBSTEPS);
        assert!(!big.is_tabulated());
        for i in [0usize, 1, 777, 1000, 1999, 2000] {
            let a = small.at(i);
            let b = big.at(i * 4 * MAX_TABLE_SUBSTEPS / 1000);
            for j in 0..5 {
                assert!((a.q[j] - b.q[j]).abs() < 1e-12, "{i} {j}");
                assert!((a.q_ddot[j] - b.q_ddot[j]).abs() < 1e-9, "{i} {j}");
            }
        }
        // past the end: the end of the step (the last entry, to rounding of its time)
        let (past, last) = (small.at(5000), small.at(2000));
        assert!(matches!(past, Cow::Owned(_)) && matches!(last, Cow::Borrowed(_)));
        for j in 0..5 {
            assert!((past.q[j] - last.q[j]).abs() < 1e-12, "{j}");
            assert!((past.q_dot[j] - last.q_dot[j]).abs() < 1e-12, "{j}");
        }
        assert_eq!(big.at(usize::MAX / 2).q, gait.reference(1.0).q);
    }
}
