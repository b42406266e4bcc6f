//! A parameter that cannot be used: the field, what is wrong with it (not finite, out
//! of its range, inconsistent with another field, unusable) and what to change.

/// A parameter that cannot be used: which field (its dotted path as a preset file
/// writes it, e.g. `gait.hip_height_m`), what is wrong with it, and what to change.
///
/// Displayed as `field: message`, the message saying the bound and the value given.
/// Two errors are equal when they are the same error, a NaN value included.
#[derive(Clone, Debug)]
pub enum ParamError {
    /// NaN or ±inf where a number is needed.
    NotFinite {
        /// Dotted path of the field.
        field: String,
        /// The value given.
        value: f64,
        /// The range the number must also lie in, if any.
        range: Option<Range>,
    },
    /// A finite number outside the field's own range.
    OutOfRange {
        /// Dotted path of the field.
        field: String,
        /// The value given.
        value: f64,
        /// Where it must lie.
        range: Range,
        /// Why the bound exists or what the usual value is; may be empty.
        note: &'static str,
    },
    /// A value that lies in its own range but does not agree with another field's.
    Inconsistent {
        /// Dotted path of the field refused.
        field: String,
        /// Dotted path of the field it disagrees with.
        other: String,
        /// How they disagree and what to change.
        message: String,
    },
    /// A value that cannot be used for what it would ask (a gait no leg can reach, a
    /// table that makes no spline, a run too long to keep).
    Unusable {
        /// Dotted path of the field.
        field: String,
        /// Why, and what to change.
        message: String,
    },
}

/// Where a number must lie, with its unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// The bounds.
    pub bounds: Bounds,
    /// The unit the bounds and the value are in (`""` for none).
    pub unit: &'static str,
}

/// The bounds of a [`Range`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bounds {
    /// x > `0`.
    Above(f64),
    /// x >= `0`.
    AtLeast(f64),
    /// |x| <= `0`.
    MagnitudeAtMost(f64),
    /// `0` <= x <= `1`.
    Between(f64, f64),
    /// `0` < x <= `1`.
    AboveAtMost(f64, f64),
}

impl Range {
    /// A range without a unit.
    pub const fn new(bounds: Bounds) -> Self {
        Self { bounds, unit: "" }
    }

    /// x >= `lo`.
    pub const fn at_least(lo: f64) -> Self {
        Self::new(Bounds::AtLeast(lo))
    }

    /// x > `lo`.
    pub const fn above(lo: f64) -> Self {
        Self::new(Bounds::Above(lo))
    }

    /// `lo` <= x <= `hi`.
    pub const fn between(lo: f64, hi: f64) -> Self {
        Self::new(Bounds::Between(lo, hi))
    }

    /// The same range in `unit`.
    pub const fn in_unit(self, unit: &'static str) -> Self {
        Self { unit, ..self }
    }

    /// Whether `value` lies in the range (never for NaN).
    pub fn contains(&self, value: f64) -> bool {
        match self.bounds {
            Bounds::Above(lo) => value > lo,
            Bounds::AtLeast(lo) => value >= lo,
            Bounds::MagnitudeAtMost(max) => value.abs() <= max,
            Bounds::Between(lo, hi) => (lo..=hi).contains(&value),
            Bounds::AboveAtMost(lo, hi) => value > lo && value <= hi,
        }
    }

    /// Refuses `value` for `field` unless it is finite and in the range: not finite,
    /// or out of range with `note` (why the bound exists; may be empty).
    pub fn check(&self, field: &str, value: f64, note: &'static str) -> Result<(), ParamError> {
        if !value.is_finite() {
            Err(ParamError::NotFinite {
                field: field.to_string(),
                value,
                range: Some(*self),
            })
        } else if self.contains(value) {
            Ok(())
        } else {
            Err(ParamError::OutOfRange {
                field: field.to_string(),
                value,
                range: *self,
                note,
            })
        }
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let u = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        match self.bounds {
            Bounds::Above(lo) => write!(f, "> {lo}{u}"),
            Bounds::AtLeast(lo) => write!(f, ">= {lo}{u}"),
            Bounds::MagnitudeAtMost(max) => write!(f, "at most {max}{u} in magnitude"),
            Bounds::Between(lo, hi) => write!(f, "from {lo} to {hi}{u}"),
            Bounds::AboveAtMost(lo, hi) => write!(f, "in ({lo}, {hi}]{u}"),
        }
    }
}

impl ParamError {
    /// A field whose value cannot be used: `message` says why and what to change.
    pub fn unusable(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Unusable {
            field: field.into(),
            message: message.into(),
        }
    }

    /// A field that disagrees with `other`: `message` says how and what to change.
    pub fn inconsistent(
        field: impl Into<String>,
        other: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Self::Inconsistent {
            field: field.into(),
            other: other.into(),
            message: message.into(),
        }
    }

    /// A field that must be finite, with no range of its own.
    pub fn not_finite(field: impl Into<String>, value: f64) -> Self {
        Self::NotFinite {
            field: field.into(),
            value,
            range: None,
        }
    }

    /// Dotted path of the field refused, as it appears in a preset file.
    pub fn field(&self) -> &str {
        match self {
            Self::NotFinite { field, .. }
            | Self::OutOfRange { field, .. }
            | Self::Inconsistent { field, .. }
            | Self::Unusable { field, .. } => field,
        }
    }

    /// The other field an inconsistent value disagrees with.
    pub fn other_field(&self) -> Option<&str> {
        match self {
            Self::Inconsistent { other, .. } => Some(other),
            _ => None,
        }
    }

    /// What is wrong and what to change (the text after `field: `).
    pub fn message(&self) -> String {
        match self {
            Self::NotFinite {
                value, range: None, ..
            } => format!("must be a finite number (got {value})"),
            Self::NotFinite {
                value,
                range: Some(range),
                ..
            } => format!("must be a finite number {range} (got {value})"),
            Self::OutOfRange {
                value, range, note, ..
            } => {
                let unit = if range.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", range.unit)
                };
                let note = if note.is_empty() {
                    String::new()
                } else {
                    format!("; {note}")
                };
                format!("must be {range} (got {value}{unit}){note}")
            }
            Self::Inconsistent { message, .. } | Self::Unusable { message, .. } => message.clone(),
        }
    }

    /// Refuses a magnitude |`value`| above `max` (or NaN), saying why the bound exists
    /// (see [`super::params`] for the bounds).
    pub(crate) fn at_most(
        field: impl Into<String>,
        value: f64,
        max: f64,
        unit: &'static str,
        why: &'static str,
    ) -> Result<(), Self> {
        Range::new(Bounds::MagnitudeAtMost(max))
            .in_unit(unit)
            .check(&field.into(), value, why)
    }
}

impl PartialEq for ParamError {
    fn eq(&self, other: &Self) -> bool {
        use ParamError::*;
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        match (self, other) {
            (
                NotFinite {
                    field: a,
                    value: v,
                    range: r,
                },
                NotFinite {
                    field: b,
                    value: w,
                    range: q,
                },
            ) => a == b && same(*v, *w) && r == q,
            (
                OutOfRange {
                    field: a,
                    value: v,
                    range: r,
                    note: n,
                },
                OutOfRange {
                    field: b,
                    value: w,
                    range: q,
                    note: m,
                },
            ) => a == b && same(*v, *w) && r == q && n == m,
            (
                Inconsistent {
                    field: a,
                    other: o,
                    message: m,
                },
                Inconsistent {
                    field: b,
                    other: p,
                    message: n,
                },
            ) => a == b && o == p && m == n,
            (
                Unusable {
                    field: a,
                    message: m,
                },
                Unusable {
                    field: b,
                    message: n,
                },
            ) => a == b && m == n,
            _ => false,
        }
    }
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field(), self.message())
    }
}

impl std::error::Error for ParamError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_bound_holds_its_edges() {
        let cases = [
            (
                Bounds::Above(0.0),
                [(0.0, false), (1e-12, true), (-1.0, false)],
            ),
            (
                Bounds::AtLeast(0.0),
                [(0.0, true), (-1e-12, false), (5.0, true)],
            ),
            (
                Bounds::MagnitudeAtMost(2.0),
                [(-2.0, true), (2.0, true), (2.0001, false)],
            ),
            (
                Bounds::Between(1.0, 3.0),
                [(1.0, true), (3.0, true), (3.0001, false)],
            ),
            (
                Bounds::AboveAtMost(0.0, 1.0),
                [(0.0, false), (1.0, true), (1.0001, false)],
            ),
        ];
        for (bounds, values) in cases {
            for (v, inside) in values {
                assert_eq!(Range::new(bounds).contains(v), inside, "{bounds:?} {v}");
            }
            assert!(!Range::new(bounds).contains(f64::NAN), "{bounds:?}");
        }
        // the lower bound of Between counts too
        assert!(!Range::between(1.0, 3.0).contains(0.9999));
    }

    #[test]
    fn check_tells_not_finite_from_out_of_range() {
        let r = Range::at_least(0.0).in_unit("kg");
        assert_eq!(r.check("plant.payload_kg", 2.0, ""), Ok(()));
        let nan = r.check("plant.payload_kg", f64::NAN, "").unwrap_err();
        assert!(matches!(nan, ParamError::NotFinite { range: Some(_), .. }));
        assert_eq!(
            nan.to_string(),
            "plant.payload_kg: must be a finite number >= 0 kg (got NaN)"
        );
        let inf = r.check("plant.payload_kg", f64::INFINITY, "").unwrap_err();
        assert!(matches!(inf, ParamError::NotFinite { .. }), "{inf}");
        let low = r.check("plant.payload_kg", -1.0, "a pack").unwrap_err();
        assert_eq!(
            low,
            ParamError::OutOfRange {
                field: "plant.payload_kg".into(),
                value: -1.0,
                range: r,
                note: "a pack",
            }
        );
        assert_eq!(
            low.to_string(),
            "plant.payload_kg: must be >= 0 kg (got -1 kg); a pack"
        );
        assert_eq!(low.field(), "plant.payload_kg");
        assert_eq!(low.other_field(), None);
    }

    #[test]
    fn every_range_reads_its_bounds() {
        let text = |b: Bounds| Range::new(b).to_string();
        assert_eq!(text(Bounds::Above(0.5)), "> 0.5");
        assert_eq!(text(Bounds::AtLeast(1.0)), ">= 1");
        assert_eq!(text(Bounds::MagnitudeAtMost(3.0)), "at most 3 in magnitude");
        assert_eq!(text(Bounds::Between(1.0, 2.0)), "from 1 to 2");
        assert_eq!(text(Bounds::AboveAtMost(0.0, 10.0)), "in (0, 10]");
        assert_eq!(Range::above(0.0).in_unit("s").to_string(), "> 0 s");
        assert_eq!(
            ParamError::at_most("g", 200.0, 100.0, "m/s²", "about 10 g")
                .unwrap_err()
                .message(),
            "must be at most 100 m/s² in magnitude (got 200 m/s²); about 10 g"
        );
        assert_eq!(ParamError::at_most("g", -100.0, 100.0, "m/s²", ""), Ok(()));
    }

    #[test]
    fn errors_are_equal_when_they_are_the_same_nan_included() {
        let nan = || Range::above(0.0).check("model.torso.length_m", f64::NAN, "");
        assert_eq!(nan(), nan());
        let other_nan = Range::above(0.0).check("model.torso.length_m", -f64::NAN, "");
        assert_ne!(nan(), other_nan, "another NaN's bits");
        assert_ne!(
            nan(),
            Range::at_least(0.0).check("model.torso.length_m", f64::NAN, "")
        );
        assert_ne!(
            nan(),
            Range::above(0.0).check("model.shank.length_m", f64::NAN, "")
        );
        let low = |v: f64, note| Range::above(0.0).check("x", v, note).unwrap_err();
        assert_eq!(low(-1.0, "n"), low(-1.0, "n"));
        assert_ne!(low(-1.0, "n"), low(-2.0, "n"));
        assert_ne!(low(-1.0, "n"), low(-1.0, "m"));
        let elsewhere = Range::above(0.0).check("y", -1.0, "n").unwrap_err();
        assert_ne!(low(-1.0, "n"), elsewhere);
        assert_ne!(
            low(-1.0, "n"),
            Range::between(0.0, 1.0).check("x", -1.0, "n").unwrap_err()
        );
        let inc = |f, o, m| ParamError::inconsistent(f, o, m);
        assert_eq!(inc("a", "b", "m"), inc("a", "b", "m"));
        assert_ne!(inc("a", "b", "m"), inc("a", "c", "m"));
        assert_ne!(inc("a", "b", "m"), inc("a", "b", "n"));
        assert_ne!(inc("a", "b", "m"), inc("c", "b", "m"));
        let un = |f, m| ParamError::unusable(f, m);
        assert_eq!(un("a", "m"), un("a", "m"));
        assert_ne!(un("a", "m"), un("b", "m"));
        assert_ne!(un("a", "m"), un("a", "n"));
        assert_ne!(un("a", "m"), inc("a", "b", "m"));
    }

    #[test]
    fn the_other_kinds_name_their_fields() {
        let e = ParamError::inconsistent("simulation.dt_s", "gait.step_period_s", "too big");
        assert_eq!(e.field(), "simulation.dt_s");
        assert_eq!(e.other_field(), Some("gait.step_period_s"));
        assert_eq!(e.to_string(), "simulation.dt_s: too big");
        let u = ParamError::unusable("gait.step_length_m", "unreachable");
        assert_eq!(
            (u.field(), u.message().as_str()),
            ("gait.step_length_m", "unreachable")
        );
        let n = ParamError::not_finite("simulation.initial_q_deg[2]", f64::NAN);
        assert_eq!(
            n.to_string(),
            "simulation.initial_q_deg[2]: must be a finite number (got NaN)"
        );
        assert_eq!(n.field(), "simulation.initial_q_deg[2]");
    }
}
