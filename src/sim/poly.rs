//! Time polynomials fitted to boundary conditions (eq. 14, 20).

use nalgebra::{DMatrix, DVector};

/// One condition p⁽ᵈᵉʳⁱᵛᵃᵗⁱᵛᵉ⁾(t) = value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Condition {
    /// Time in s.
    pub t: f64,
    /// Order of the derivative (0 = position).
    pub derivative: usize,
    /// Required value.
    pub value: f64,
}

impl Condition {
    /// p⁽ᵈ⁾(t) = value.
    pub const fn new(t: f64, derivative: usize, value: f64) -> Self {
        Self {
            t,
            derivative,
            value,
        }
    }
}

/// p(t) = Σ aₖ tᵏ.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    /// Coefficients a₀, a₁, … in increasing order.
    pub coeffs: Vec<f64>,
}

/// d-th derivative of tᵏ at t.
fn monomial_derivative(k: usize, d: usize, t: f64) -> f64 {
    if d > k {
        return 0.0;
    }
    let factor: f64 = ((k - d + 1)..=k).map(|v| v as f64).product();
    factor * t.powi((k - d) as i32)
}

impl Polynomial {
    /// The unique polynomial of degree `conditions.len() − 1` that meets every
    /// condition, or `None` if they do not determine it.
    pub fn fit(conditions: &[Condition]) -> Option<Self> {
        let n = conditions.len();
        let a = DMatrix::from_fn(n, n, |r, k| {
            monomial_derivative(k, conditions[r].derivative, conditions[r].t)
        });
        let b = DVector::from_iterator(n, conditions.iter().map(|c| c.value));
        let lu = a.lu();
        let x = lu.solve(&b)?;
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Self {
            coeffs: x.iter().copied().collect(),
        })
    }

    /// The d-th derivative at t (d = 0: the value).
    pub fn eval(&self, t: f64, d: usize) -> f64 {
        // Horner on the differentiated coefficients.
        let mut acc = 0.0;
        for k in (d..self.coeffs.len()).rev() {
            let factor: f64 = ((k - d + 1)..=k).map(|v| v as f64).product();
            acc = acc * t + factor * self.coeffs[k];
        }
        acc
    }

    /// Value, first and second derivative at t.
    pub fn eval3(&self, t: f64) -> [f64; 3] {
        [self.eval(t, 0), self.eval(t, 1), self.eval(t, 2)]
    }
}
