//! The samples of a measured gait: one leg's sagittal joint angles over one gait
//! cycle, in the clinical conventions, as a preset's `[gait.table]` holds them.

use serde::{Deserialize, Serialize};

/// Fewest samples a table may have.
pub const MIN_SAMPLES: usize = 20;
/// Most samples a table may have (a 1 kHz motion capture of a 10 s cycle).
pub const MAX_SAMPLES: usize = 10_000;
/// How far the 0 % and 100 % samples may disagree, degrees (both are heel strike).
pub const END_AGREEMENT_DEG: f64 = 1.0;
/// Most of the cycle that may lie between two samples, %.
pub const MAX_GAP_PCT: f64 = 20.0;
/// Largest angle magnitude, degrees.
pub const MAX_ANGLE_DEG: f64 = 180.0;
/// The cycle time's range, s: above 0, at most 10.
pub const CYCLE_RANGE_S: (f64, f64) = (0.0, 10.0);

/// One gait cycle of one leg, from its heel strike (0 %) to its next (100 %). The other
/// leg walks the same curves half a cycle later (a symmetric gait).
///
/// Conventions (clinical, degrees): hip flexion positive with the thigh forward of the
/// pelvis; knee flexion positive with the shank behind the thigh's line; ankle
/// dorsiflexion positive with the toes up; pelvic tilt positive anterior; trunk tilt
/// positive leaning forward from the vertical. An optional column is empty when the
/// data has none.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitTable {
    /// Where the samples come from (free text: a file name, a citation).
    #[serde(skip_serializing_if = "String::is_empty")]
    pub source: String,
    /// The cycle time, s, above 0 and at most 10: one model step is half of it
    /// (T_c = cycle_s / 2).
    pub cycle_s: f64,
    /// The instants, % of the cycle, increasing, 0 to 100.
    pub cycle_pct: Vec<f64>,
    /// Hip flexion, degrees.
    pub hip_flexion_deg: Vec<f64>,
    /// Knee flexion, degrees.
    pub knee_flexion_deg: Vec<f64>,
    /// Ankle dorsiflexion, degrees (kept for display and export: the model has no
    /// foot).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub ankle_dorsiflexion_deg: Vec<f64>,
    /// Anterior pelvic tilt, degrees (0 where empty).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub pelvis_tilt_deg: Vec<f64>,
    /// Forward trunk tilt from the vertical, degrees (upright where empty).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub trunk_tilt_deg: Vec<f64>,
}

/// The table's columns, in file order, with whether each is required.
pub const COLUMNS: [(&str, bool); 6] = [
    ("cycle_pct", true),
    ("hip_flexion_deg", true),
    ("knee_flexion_deg", true),
    ("ankle_dorsiflexion_deg", false),
    ("pelvis_tilt_deg", false),
    ("trunk_tilt_deg", false),
];

/// What is wrong with a table: the column, the 0-based sample (row) when one sample
/// is at fault, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct TableDefect {
    /// The column's name (one of [`COLUMNS`]).
    pub column: &'static str,
    /// The 0-based sample at fault, if one is.
    pub row: Option<usize>,
    /// What is wrong and what to change.
    pub message: String,
}

impl GaitTable {
    /// The column by name (an optional one may be empty).
    pub fn column(&self, name: &str) -> Option<&Vec<f64>> {
        Some(match name {
            "cycle_pct" => &self.cycle_pct,
            "hip_flexion_deg" => &self.hip_flexion_deg,
            "knee_flexion_deg" => &self.knee_flexion_deg,
            "ankle_dorsiflexion_deg" => &self.ankle_dorsiflexion_deg,
            "pelvis_tilt_deg" => &self.pelvis_tilt_deg,
            "trunk_tilt_deg" => &self.trunk_tilt_deg,
            _ => return None,
        })
    }

    /// The column by name, to fill.
    pub fn column_mut(&mut self, name: &str) -> Option<&mut Vec<f64>> {
        Some(match name {
            "cycle_pct" => &mut self.cycle_pct,
            "hip_flexion_deg" => &mut self.hip_flexion_deg,
            "knee_flexion_deg" => &mut self.knee_flexion_deg,
            "ankle_dorsiflexion_deg" => &mut self.ankle_dorsiflexion_deg,
            "pelvis_tilt_deg" => &mut self.pelvis_tilt_deg,
            "trunk_tilt_deg" => &mut self.trunk_tilt_deg,
            _ => return None,
        })
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.cycle_pct.len()
    }

    /// Whether it has no samples.
    pub fn is_empty(&self) -> bool {
        self.cycle_pct.is_empty()
    }

    /// Whether both heel strikes, 0 % and 100 %, are samples.
    pub fn has_both_ends(&self) -> bool {
        self.cycle_pct.first() == Some(&0.0) && self.cycle_pct.last() == Some(&100.0)
    }

    /// Checks the samples: every column the length of `cycle_pct`, at least
    /// [`MIN_SAMPLES`] and at most [`MAX_SAMPLES`]; `cycle_pct` increasing within 0 to
    /// 100; angles finite within ±180°; 0 % and 100 %, where both are given, within
    /// 1° of each other in every angle.
    pub fn check(&self) -> Result<(), TableDefect> {
        let defect = |column, row, message: String| TableDefect {
            column,
            row,
            message,
        };
        check_cycle_s(self.cycle_s).map_err(|m| defect("cycle_s", None, m))?;
        let n = self.len();
        if n < MIN_SAMPLES {
            return Err(defect(
                "cycle_pct",
                None,
                format!(
                    "a gait table needs at least {MIN_SAMPLES} samples over the cycle (got {n})"
                ),
            ));
        }
        if n > MAX_SAMPLES {
            return Err(defect(
                "cycle_pct",
                None,
                format!("at most {MAX_SAMPLES} samples (got {n}); resample the cycle"),
            ));
        }
        for (name, required) in COLUMNS {
            let Some(column) = self.column(name) else {
                continue;
            };
            if column.is_empty() && !required {
                continue;
            }
            self.check_column(name, column, n)?;
        }
        // the largest gap between samples, the one across heel strike included
        let pct = &self.cycle_pct;
        let wrap = pct[0] + 100.0 - pct[n - 1];
        let (gap, after) = (1..n)
            .map(|i| (pct[i] - pct[i - 1], i - 1))
            .chain([(if self.has_both_ends() { 0.0 } else { wrap }, n - 1)])
            .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
        if gap > MAX_GAP_PCT {
            return Err(defect(
                "cycle_pct",
                Some(after),
                format!(
                    "the samples leave {gap}% of the cycle without a sample after {}%; \
                     at most {MAX_GAP_PCT}% may lie between two samples (the one across heel strike included)",
                    pct[after]
                ),
            ));
        }
        Ok(())
    }

    /// Checks the column `name` of `n` samples: its length, each value finite, the
    /// cycle's percentages from 0 to 100 and increasing, the angles within ±180°, and
    /// the heel strikes at 0 % and 100 % agreeing.
    fn check_column(
        &self,
        name: &'static str,
        column: &[f64],
        n: usize,
    ) -> Result<(), TableDefect> {
        let defect = |column, row, message: String| TableDefect {
            column,
            row,
            message,
        };
        if column.len() != n {
            return Err(defect(
                name,
                None,
                format!("has {} samples but cycle_pct has {n}", column.len()),
            ));
        }
        for (i, &v) in column.iter().enumerate() {
            if !v.is_finite() {
                return Err(defect(
                    name,
                    Some(i),
                    format!("must be a finite number (got {v})"),
                ));
            }
            if name == "cycle_pct" {
                if !(0.0..=100.0).contains(&v) {
                    return Err(defect(
                        name,
                        Some(i),
                        format!("must be from 0 to 100 % of the cycle (got {v})"),
                    ));
                }
                if i > 0 && v <= column[i - 1] {
                    return Err(defect(
                        name,
                        Some(i),
                        format!(
                            "must increase from sample to sample (got {v} after {})",
                            column[i - 1]
                        ),
                    ));
                }
            } else if v.abs() > MAX_ANGLE_DEG {
                return Err(defect(
                    name,
                    Some(i),
                    format!("must be within ±{MAX_ANGLE_DEG}° (got {v})"),
                ));
            }
        }
        if name != "cycle_pct" && self.has_both_ends() {
            let gap = column[n - 1] - column[0];
            if gap.abs() > END_AGREEMENT_DEG {
                return Err(defect(
                    name,
                    Some(n - 1),
                    format!(
                        "100 % and 0 % are both heel strike, so they must agree within \
                         {END_AGREEMENT_DEG}° (got {} at 100 % and {} at 0 %, {gap:+.3}°)",
                        column[n - 1],
                        column[0]
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Refuses a cycle time outside (0, 10] s.
pub fn check_cycle_s(cycle_s: f64) -> Result<(), String> {
    let (lo, hi) = CYCLE_RANGE_S;
    if cycle_s > lo && cycle_s <= hi {
        Ok(())
    } else {
        Err(format!(
            "the cycle time must be above {lo} and at most {hi} s (got {cycle_s}); a person \
             walking at a self-selected speed takes about 1.0 to 1.2 s"
        ))
    }
}
