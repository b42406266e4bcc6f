//! One axis of a sweep (`--x` or `--y`: `KEY=FROM:TO:N`) and the grid's size limits.

use crate::error::StudyError;

/// Most points on one axis.
pub const MAX_POINTS: usize = 1000;
/// Most cells of one sweep.
pub const MAX_CELLS: usize = 1_000_000;

/// One axis: `KEY=FROM:TO:N`, N points from FROM to TO inclusive.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The parameter's path, e.g. `controller.lambda[3]`.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points, 1 to [`MAX_POINTS`] (1: FROM alone).
    pub n: usize,
}

impl Axis {
    /// Parses `KEY=FROM:TO:N` (the key is checked against a configuration later, by
    /// [`Sweep::new`](super::Sweep::new)).
    pub fn parse(s: &str) -> Result<Self, StudyError> {
        Self::parse_text(s).map_err(|m| StudyError::spec("axis", m))
    }

    fn parse_text(s: &str) -> Result<Self, String> {
        let form = "must be KEY=FROM:TO:N, e.g. controller.k=0:40:32";
        let (key, range) = s.split_once('=').ok_or_else(|| form.to_string())?;
        let key = key.trim();
        if key.is_empty() {
            return Err(format!("{form} (the key is missing)"));
        }
        let parts: Vec<&str> = range.split(':').collect();
        let [from, to, n] = parts[..] else {
            return Err(format!("{form} (got '{range}' after the '=')"));
        };
        let number = |what: &str, t: &str| -> Result<f64, String> {
            match t.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("{form}: {what} '{t}' is not a finite number")),
            }
        };
        let (from, to) = (number("FROM", from)?, number("TO", to)?);
        let n = match n.trim().parse::<usize>() {
            Ok(v) if (1..=MAX_POINTS).contains(&v) => v,
            _ => {
                return Err(format!(
                    "{form}: N '{n}' must be a whole number from 1 to {MAX_POINTS}"
                ));
            }
        };
        Ok(Self {
            key: key.to_string(),
            from,
            to,
            n,
        })
    }

    /// The i-th value: FROM·(1 − t) + TO·t with t = i / (N − 1), so both ends are exact.
    pub fn value(&self, i: usize) -> f64 {
        if self.n <= 1 {
            return self.from;
        }
        let t = i as f64 / (self.n - 1) as f64;
        self.from * (1.0 - t) + self.to * t
    }

    /// Every value, in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.value(i)).collect()
    }

    /// `KEY=FROM:TO:N`, numbers in shortest round-trip form.
    pub fn spec(&self) -> String {
        format!("{}={}:{}:{}", self.key, self.from, self.to, self.n)
    }
}

/// Which flag an axis came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// `--x`.
    X,
    /// `--y`.
    Y,
}

impl Which {
    /// `--x` or `--y`.
    pub fn flag(self) -> &'static str {
        match self {
            Self::X => "--x",
            Self::Y => "--y",
        }
    }
}
