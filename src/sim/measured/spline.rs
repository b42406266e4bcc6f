//! A periodic cubic spline through samples that need not be evenly spaced.
//!
//! Why a spline and not a truncated Fourier series: the spline passes every sample
//! exactly (a Fourier series of a few harmonics only approaches a knee curve, and one
//! of many rings between sparse samples), it is C² everywhere on the circle, so the
//! feed-forward q̇_d and q̈_d of CTC and SMC have no jumps, and one evaluation costs a
//! binary search and a cubic, whatever the number of samples.
//!
//! With knots xᵢ, values yᵢ, intervals hᵢ = xᵢ₊₁ − xᵢ (the last one wrapping around
//! the period), the second derivatives Mᵢ solve the cyclic tridiagonal system
//! hᵢ₋₁ Mᵢ₋₁ + 2 (hᵢ₋₁ + hᵢ) Mᵢ + hᵢ Mᵢ₊₁ = 6 ((yᵢ₊₁ − yᵢ)/hᵢ − (yᵢ − yᵢ₋₁)/hᵢ₋₁),
//! which is strictly diagonally dominant, so it always has one solution (solved in
//! O(n) with the Sherman-Morrison correction of the corners).

/// A C² periodic interpolant y(x) with period `period`.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodicSpline {
    knots: Vec<f64>,
    values: Vec<f64>,
    second: Vec<f64>,
    period: f64,
}

impl PeriodicSpline {
    /// The spline through (xᵢ, yᵢ), xᵢ strictly increasing and spanning less than one
    /// period (x₀ + period is the knot after the last). `None` for fewer than three
    /// knots, a non-increasing x or a period too short to hold them.
    pub fn new(knots: &[f64], values: &[f64], period: f64) -> Option<Self> {
        let n = knots.len();
        if n < 3 || values.len() != n || period.is_nan() || period <= 0.0 {
            return None;
        }
        let next = |i: usize| {
            if i + 1 < n {
                knots[i + 1]
            } else {
                knots[0] + period
            }
        };
        let h: Vec<f64> = (0..n).map(|i| next(i) - knots[i]).collect();
        if h.iter().any(|&hi| hi.is_nan() || hi <= 0.0) {
            return None;
        }
        let prev = |i: usize| (i + n - 1) % n;
        let slope = |i: usize| (values[(i + 1) % n] - values[i]) / h[i];
        let sub: Vec<f64> = (0..n).map(|i| h[prev(i)]).collect();
        let diag: Vec<f64> = (0..n).map(|i| 2.0 * (h[prev(i)] + h[i])).collect();
        let sup: Vec<f64> = h.clone();
        let rhs: Vec<f64> = (0..n).map(|i| 6.0 * (slope(i) - slope(prev(i)))).collect();
        let second = solve_cyclic(&sub, &diag, &sup, &rhs);
        Some(Self {
            knots: knots.to_vec(),
            values: values.to_vec(),
            second,
            period,
        })
    }

    /// y, dy/dx and d²y/dx² at x (any real x: the spline repeats with the period).
    pub fn eval(&self, x: f64) -> [f64; 3] {
        let n = self.knots.len();
        let x0 = self.knots[0];
        let x = x0 + (x - x0).rem_euclid(self.period);
        // the interval [xᵢ, xᵢ₊₁) holding x
        let i = self.knots.partition_point(|&k| k <= x).saturating_sub(1);
        let (j, x_next) = if i + 1 < n {
            (i + 1, self.knots[i + 1])
        } else {
            (0, x0 + self.period)
        };
        let h = x_next - self.knots[i];
        let (a, b) = (x_next - x, x - self.knots[i]);
        let (mi, mj) = (self.second[i], self.second[j]);
        let (yi, yj) = (self.values[i], self.values[j]);
        let ci = yi / h - mi * h / 6.0;
        let cj = yj / h - mj * h / 6.0;
        [
            mi * a * a * a / (6.0 * h) + mj * b * b * b / (6.0 * h) + ci * a + cj * b,
            -mi * a * a / (2.0 * h) + mj * b * b / (2.0 * h) - ci + cj,
            (mi * a + mj * b) / h,
        ]
    }
}

/// Solves the cyclic tridiagonal system: row i reads
/// `sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] = rhs[i]`, indices modulo n (n ≥ 3,
/// diagonally dominant), by the Thomas algorithm and a Sherman-Morrison correction.
fn solve_cyclic(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    // A = A' + u vᵀ with u = (γ, 0, …, 0, α), v = (1, 0, …, 0, β/γ), where α is the
    // bottom-left corner (sup[n-1]) and β the top-right one (sub[0]).
    let alpha = sup[n - 1];
    let beta = sub[0];
    let gamma = -diag[0];
    let mut d = diag.to_vec();
    d[0] -= gamma;
    d[n - 1] -= alpha * beta / gamma;
    let x = solve_tridiagonal(sub, &d, sup, rhs);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = alpha;
    let z = solve_tridiagonal(sub, &d, sup, &u);
    let factor = (x[0] + beta / gamma * x[n - 1]) / (1.0 + z[0] + beta / gamma * z[n - 1]);
    x.iter().zip(&z).map(|(xi, zi)| xi - factor * zi).collect()
}

/// The Thomas algorithm (sub[0] and sup[n-1] unused).
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    d[0] = rhs[0] / diag[0];
    for i in 1..n {
        let m = diag[i] - sub[i] * c[i - 1];
        // c[n-1] is never read (the back substitution starts at x[n-1] = d[n-1]), so
        // the last row needs no exception
        c[i] = sup[i] / m;
        d[i] = (rhs[i] - sub[i] * d[i - 1]) / m;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = d[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = d[i] - c[i] * x[i + 1];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn uneven_knots(n: usize) -> Vec<f64> {
        // uneven on purpose: spacing grows and shrinks
        (0..n)
            .map(|i| {
                let u = i as f64 / n as f64;
                100.0 * (u + 0.03 * (2.0 * std::f64::consts::PI * u).sin())
            })
            .collect()
    }

    #[test]
    fn passes_every_sample_and_repeats() {
        let x = uneven_knots(23);
        let y: Vec<f64> = x
            .iter()
            .map(|v| (v * 0.07).sin() * 30.0 + v * 0.01)
            .collect();
        let s = PeriodicSpline::new(&x, &y, 100.0).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert_relative_eq!(s.eval(*xi)[0], *yi, epsilon = 1e-9);
            for d in 0..3 {
                assert_relative_eq!(s.eval(*xi + 100.0)[d], s.eval(*xi)[d], epsilon = 1e-9);
                assert_relative_eq!(s.eval(*xi - 300.0)[d], s.eval(*xi)[d], epsilon = 1e-9);
            }
        }
    }

    #[test]
    fn is_twice_continuously_differentiable_at_every_knot_and_across_the_period() {
        let x = uneven_knots(20);
        let y: Vec<f64> = x
            .iter()
            .map(|v| (v / 100.0 * std::f64::consts::TAU).cos() * 10.0 + (v * 0.3).sin())
            .collect();
        let s = PeriodicSpline::new(&x, &y, 100.0).unwrap();
        let eps = 1e-7;
        for &k in x.iter().chain([100.0].iter()) {
            let (left, right) = (s.eval(k - eps), s.eval(k + eps));
            for d in 0..3 {
                assert!(
                    (left[d] - right[d]).abs() < 1e-4 * (1.0 + left[d].abs()),
                    "derivative {d} jumps at x = {k}: {} vs {}",
                    left[d],
                    right[d]
                );
            }
        }
        // and the derivatives are those of the curve (finite differences inside an interval)
        let x_mid = 0.5 * (x[3] + x[4]);
        let h = 1e-5;
        let fd1 = (s.eval(x_mid + h)[0] - s.eval(x_mid - h)[0]) / (2.0 * h);
        let fd2 = (s.eval(x_mid + h)[1] - s.eval(x_mid - h)[1]) / (2.0 * h);
        assert_relative_eq!(s.eval(x_mid)[1], fd1, epsilon = 1e-6);
        assert_relative_eq!(s.eval(x_mid)[2], fd2, epsilon = 1e-5);
    }

    #[test]
    fn reproduces_a_periodic_curve_between_samples() {
        let n = 50;
        let x: Vec<f64> = (0..n).map(|i| 100.0 * i as f64 / n as f64).collect();
        let f = |v: f64| (2.0 * std::f64::consts::PI * v / 100.0).sin();
        let y: Vec<f64> = x.iter().map(|&v| f(v)).collect();
        let s = PeriodicSpline::new(&x, &y, 100.0).unwrap();
        for i in 0..1000 {
            let v = 0.1 * i as f64 + 0.05;
            assert!((s.eval(v)[0] - f(v)).abs() < 1e-5, "at {v}");
        }
    }

    #[test]
    fn the_cyclic_solver_solves_the_dense_system() {
        let n = 7;
        let sub: Vec<f64> = (0..n).map(|i| 1.0 + 0.1 * i as f64).collect();
        let sup: Vec<f64> = (0..n).map(|i| 0.5 + 0.2 * i as f64).collect();
        let diag: Vec<f64> = (0..n).map(|i| 5.0 + i as f64).collect();
        let rhs: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
        let x = solve_cyclic(&sub, &diag, &sup, &rhs);
        for i in 0..n {
            let row = sub[i] * x[(i + n - 1) % n] + diag[i] * x[i] + sup[i] * x[(i + 1) % n];
            assert_relative_eq!(row, rhs[i], epsilon = 1e-12);
        }
    }

    #[test]
    fn refuses_what_is_not_a_spline() {
        assert!(PeriodicSpline::new(&[0.0, 1.0], &[0.0, 1.0], 100.0).is_none());
        assert!(PeriodicSpline::new(&[0.0, 2.0, 1.0], &[0.0; 3], 100.0).is_none());
        assert!(PeriodicSpline::new(&[0.0, 50.0, 120.0], &[0.0; 3], 100.0).is_none());
        assert!(PeriodicSpline::new(&[0.0, 1.0, 2.0], &[0.0; 2], 100.0).is_none());
    }
}
