//! The one integrator of the product: fixed-step schemes on the closed-loop state
//! x = (q, q̇, ∫e, p̂), with their Butcher tableaux as data (p̂, the adaptive law's
//! estimate, is constant under the other laws).
//!
//! Every scheme evaluates the closed loop first at the current state (k₁); the caller
//! passes that evaluation in, so that the one it already made for recording a sample
//! is not made twice. Further stages are evaluated through `f(half_steps, x)`, where
//! `half_steps` is the stage's node c in units of h/2 (the gait reference is tabulated
//! at half steps).

use serde::{Deserialize, Serialize};

use super::model::N;
use super::regressor::NUM_PARAMS;

/// Length of the integrated state (q, q̇, ∫e, p̂).
pub const STATE_LEN: usize = 3 * N + NUM_PARAMS;

/// The integrated state, or its time derivative (q̇, q̈, e, p̂̇).
pub type StateVector = [f64; STATE_LEN];

/// An explicit Runge-Kutta tableau with S stages. The weights are kept as integer
/// numerators over one denominator, as tableaux are printed (RK4: 1, 2, 2, 1 over 6),
/// so that the update is x₀ + h/den · Σ numⱼ kⱼ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tableau<const S: usize> {
    /// Stage coefficients aᵢⱼ (strictly lower triangular).
    pub a: [[f64; S]; S],
    /// Weight numerators.
    pub b_numerators: [f64; S],
    /// Common denominator of the weights.
    pub b_denominator: f64,
    /// Nodes cᵢ in half steps (cᵢ = half_stepsᵢ / 2).
    pub c_half_steps: [usize; S],
}

/// The classic fourth-order Runge-Kutta tableau.
pub const RK4: Tableau<4> = Tableau {
    a: [
        [0.0, 0.0, 0.0, 0.0],
        [0.5, 0.0, 0.0, 0.0],
        [0.0, 0.5, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ],
    b_numerators: [1.0, 2.0, 2.0, 1.0],
    b_denominator: 6.0,
    c_half_steps: [0, 1, 1, 2],
};

impl<const S: usize> Tableau<S> {
    /// Whether the tableau is consistent and explicit: Σ bⱼ = 1, cᵢ = Σⱼ aᵢⱼ (row
    /// sums), and aᵢⱼ = 0 for j ≥ i.
    pub fn is_consistent(&self) -> bool {
        // the numerators are integers, so their sum in floating point is exact
        let weights = self.b_numerators.iter().sum::<f64>() == self.b_denominator;
        let rows = (0..S).all(|i| {
            let sum: f64 = self.a[i].iter().sum();
            row_sum_matches(sum, self.c_half_steps[i]) && self.a[i][i..].iter().all(|&v| v == 0.0)
        });
        weights && rows
    }

    /// One step of the explicit scheme from `x0`, with `k1` = f(0, x0) given.
    #[inline]
    pub fn step<E>(
        &self,
        x0: &StateVector,
        k1: &StateVector,
        h: f64,
        f: impl FnMut(usize, &StateVector) -> Result<StateVector, E>,
    ) -> Result<StateVector, E> {
        self.step_leading(x0, k1, h, STATE_LEN, f)
    }

    /// [`Self::step`] where only the first `len` elements of the state can change (the
    /// derivative of the others is zero: [`integrated_len`]); the rest are `x0`'s.
    #[inline]
    pub fn step_leading<E>(
        &self,
        x0: &StateVector,
        k1: &StateVector,
        h: f64,
        len: usize,
        mut f: impl FnMut(usize, &StateVector) -> Result<StateVector, E>,
    ) -> Result<StateVector, E> {
        let mut k = [[0.0; STATE_LEN]; S];
        k[0] = *k1;
        for i in 1..S {
            let mut x = *x0;
            for j in 0..i {
                let a = self.a[i][j];
                if a != 0.0 {
                    for (xm, km) in x[..len].iter_mut().zip(&k[j][..len]) {
                        *xm += h * (a * km);
                    }
                }
            }
            k[i] = f(self.c_half_steps[i], &x)?;
        }
        let scale = h / self.b_denominator;
        // Σⱼ bⱼ kⱼ stage by stage over the whole vector (each element's sum in the
        // order j = 0, 1, ...; written as loops over arrays, not a closure per element,
        // so that the compiler keeps it in vector registers wherever `f` is inlined)
        let mut sum = [0.0; STATE_LEN];
        for (j, kj) in k.iter().enumerate() {
            let b = self.b_numerators[j];
            if b == 1.0 {
                sum[..len].iter_mut().zip(kj).for_each(|(s, k)| *s += k);
            } else {
                sum[..len].iter_mut().zip(kj).for_each(|(s, k)| *s += b * k);
            }
        }
        let mut x1 = *x0;
        x1[..len]
            .iter_mut()
            .zip(&sum)
            .for_each(|(x, s)| *x += scale * s);
        Ok(x1)
    }
}

/// How far a row sum of a may be from its node: rounding of coefficients printed as
/// decimals (RK4's are exact).
const ROW_SUM_TOLERANCE: f64 = 1e-15;

/// Whether a row sum of a equals the node c = `c_half_steps` / 2, to rounding.
fn row_sum_matches(sum: f64, c_half_steps: usize) -> bool {
    (sum - c_half_steps as f64 / 2.0).abs() < ROW_SUM_TOLERANCE
}

/// The integration scheme of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Integrator {
    /// Classic RK4 ([`RK4`]): fourth order, four closed-loop evaluations per step.
    #[default]
    Rk4,
    /// Semi-implicit (symplectic) Euler: q̇₁ = q̇₀ + h q̈(x₀), q₁ = q₀ + h q̇₁,
    /// ∫e₁ = ∫e₀ + h e(x₀). First order, one evaluation per step: four times cheaper
    /// than RK4 and visibly less accurate (a lesson in step size).
    SemiImplicitEuler,
}

impl Integrator {
    /// Every scheme, for menus.
    pub const ALL: [Integrator; 2] = [Self::Rk4, Self::SemiImplicitEuler];

    /// Order of accuracy (global error ∝ hᵒʳᵈᵉʳ).
    pub fn order(self) -> u32 {
        match self {
            Self::Rk4 => 4,
            Self::SemiImplicitEuler => 1,
        }
    }

    /// Closed-loop evaluations per step.
    pub fn stages(self) -> usize {
        match self {
            Self::Rk4 => 4,
            Self::SemiImplicitEuler => 1,
        }
    }

    /// Short label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Rk4 => "RK4",
            Self::SemiImplicitEuler => "semi-implicit Euler",
        }
    }

    /// One step of size `h` from `x0`, given `k1` = f(0, x0); `f(half_steps, x)`
    /// evaluates the derivative at a stage.
    #[inline]
    pub fn step<E>(
        self,
        x0: &StateVector,
        k1: &StateVector,
        h: f64,
        f: impl FnMut(usize, &StateVector) -> Result<StateVector, E>,
    ) -> Result<StateVector, E> {
        self.step_leading(x0, k1, h, STATE_LEN, f)
    }

    /// [`Self::step`] where only the first `len` elements can change
    /// ([`integrated_len`]): RK4 skips the others' stage sums (the explicit Euler
    /// step is one sum, kept whole).
    #[inline]
    pub fn step_leading<E>(
        self,
        x0: &StateVector,
        k1: &StateVector,
        h: f64,
        len: usize,
        f: impl FnMut(usize, &StateVector) -> Result<StateVector, E>,
    ) -> Result<StateVector, E> {
        match self {
            Self::Rk4 => RK4.step_leading(x0, k1, h, len, f),
            Self::SemiImplicitEuler => Ok(std::array::from_fn(|m| match m / N {
                // q₁ = q₀ + h q̇₁ with q̇₁ = q̇₀ + h q̈₀
                0 => x0[m] + h * (x0[N + m] + h * k1[N + m]),
                _ => x0[m] + h * k1[m],
            })),
        }
    }
}

/// How many leading elements of the state vector a law's run integrates: q, q̇ and ∫e
/// (3N) for every law; the estimates p̂ too only under the adaptive law, the one law
/// that moves them (the others' p̂ rates are zero and their p̂ is not read back). A
/// step over 3N elements instead of all of them skips half the stage sums.
pub fn integrated_len(adaptive: bool) -> usize {
    if adaptive { STATE_LEN } else { 3 * N }
}

/// The integrated state as the integrator's vector: q, q̇, ∫e and p̂, one after the
/// other.
pub(crate) fn pack(
    q: &[f64; N],
    q_dot: &[f64; N],
    e_int: &[f64; N],
    estimate: &[f64; NUM_PARAMS],
) -> StateVector {
    std::array::from_fn(|i| match i / N {
        0 => q[i],
        1 => q_dot[i - N],
        2 => e_int[i - 2 * N],
        _ => estimate[i - 3 * N],
    })
}

/// [`pack`] undone: q, q̇, ∫e and p̂.
pub(crate) fn unpack(x: &StateVector) -> ([f64; N], [f64; N], [f64; N], [f64; NUM_PARAMS]) {
    (
        std::array::from_fn(|i| x[i]),
        std::array::from_fn(|i| x[N + i]),
        std::array::from_fn(|i| x[2 * N + i]),
        std::array::from_fn(|i| x[3 * N + i]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_law_integrates_q_rates_and_error_integral_and_only_the_adaptive_one_its_estimates() {
        assert_eq!(integrated_len(false), 15);
        assert_eq!(integrated_len(true), STATE_LEN);
    }

    #[test]
    fn a_leading_step_changes_the_leading_elements_as_the_whole_step_and_keeps_the_rest() {
        let x0: StateVector = std::array::from_fn(|m| 0.5 + m as f64);
        let f = |_: usize, x: &StateVector| -> Result<StateVector, ()> {
            Ok(std::array::from_fn(|m| -0.3 * x[m] + m as f64))
        };
        let k1 = f(0, &x0).unwrap();
        let whole = RK4.step(&x0, &k1, 0.01, f).unwrap();
        for len in [0, 7, 15, STATE_LEN] {
            let part = Integrator::Rk4
                .step_leading(&x0, &k1, 0.01, len, f)
                .unwrap();
            assert_eq!(part[..len], whole[..len], "len {len}");
            assert_eq!(part[len..], x0[len..], "len {len}");
        }
    }

    #[test]
    fn rk4_tableau_is_consistent() {
        assert!(RK4.is_consistent());
        let mut bad = RK4;
        bad.b_numerators[0] = 2.0;
        assert!(!bad.is_consistent(), "Σ b = 7/6");
        // a row sum off its node, the tableau still explicit
        let mut bad = RK4;
        bad.a[2][0] = 0.1;
        assert!(!bad.is_consistent(), "row 3 sums to 0.6, c₃ = 0.5");
        // an implicit entry on the diagonal, the row sum still c₂ = 0.5
        let mut bad = RK4;
        bad.a[1] = [0.25, 0.25, 0.0, 0.0];
        assert!(!bad.is_consistent(), "a₂₂ ≠ 0");
        // the row-sum tolerance admits rounding and nothing from its bound on
        assert!(row_sum_matches(0.5 + f64::EPSILON / 4.0, 1));
        assert!(row_sum_matches(ROW_SUM_TOLERANCE.next_down(), 0));
        assert!(!row_sum_matches(ROW_SUM_TOLERANCE, 0));
        assert!(!row_sum_matches(-ROW_SUM_TOLERANCE, 0));
    }

    /// A scheme makes `stages()` evaluations a step: k₁, given, and one call of f for
    /// each further stage.
    #[test]
    fn stages_count_the_evaluations_of_a_step() {
        for scheme in Integrator::ALL {
            let mut calls = 0;
            let x0 = [1.0; STATE_LEN];
            scheme
                .step(&x0, &x0, 0.1, |_, x| -> Result<StateVector, ()> {
                    calls += 1;
                    Ok(*x)
                })
                .unwrap();
            assert_eq!(1 + calls, scheme.stages(), "{scheme:?}");
        }
    }

    /// The label a user reads is the name a preset file gives the scheme
    /// (`integrator = "semi-implicit-euler"`), up to case and spaces.
    #[test]
    fn labels_are_the_preset_names() {
        for scheme in Integrator::ALL {
            let name = serde_json::to_string(&scheme).unwrap();
            let label = scheme.label().to_lowercase().replace(' ', "-");
            assert_eq!(format!("\"{label}\""), name);
        }
    }

    /// ẏ = y on every component: one step is the Taylor polynomial of eʰ to the
    /// scheme's order.
    #[test]
    fn schemes_reproduce_the_exponential_to_their_order() {
        let h = 0.1;
        let x0 = [1.0; STATE_LEN];
        let f = |_: usize, x: &StateVector| -> Result<StateVector, ()> { Ok(*x) };
        let x1 = Integrator::Rk4.step(&x0, &x0, h, f).unwrap();
        let taylor4 = 1.0 + h + h * h / 2.0 + h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!(x1.iter().all(|v| (v - taylor4).abs() < 1e-15));
    }

    /// q̇₁ = q̇₀ + h q̈₀, q₁ = q₀ + h q̇₁ and ∫e₁ = ∫e₀ + h e₀ on every joint, each
    /// from its own entries (distinct values, so a swapped index shows).
    #[test]
    fn semi_implicit_euler_uses_the_new_velocity() {
        let h = 0.1;
        let x0: StateVector = std::array::from_fn(|m| 1.0 + m as f64);
        let k1: StateVector = std::array::from_fn(|m| -3.0 - 2.0 * m as f64);
        let x1 = Integrator::SemiImplicitEuler
            .step(&x0, &k1, h, |_, _| -> Result<StateVector, ()> {
                unreachable!("one stage")
            })
            .unwrap();
        for i in 0..N {
            let v1 = x0[N + i] + h * k1[N + i];
            assert!((x1[N + i] - v1).abs() < 1e-14, "q̇{i}");
            assert!((x1[i] - (x0[i] + h * v1)).abs() < 1e-14, "q{i}");
            let e1 = x0[2 * N + i] + h * k1[2 * N + i];
            assert!((x1[2 * N + i] - e1).abs() < 1e-14, "∫e{i}");
        }
    }
}
