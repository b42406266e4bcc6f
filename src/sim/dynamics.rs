//! Equations of motion D(θ)θ̈ + C(θ, θ̇)θ̇ + G(θ) = τ_θ (eq. 1) in absolute angles,
//! and their transformation to relative angles (eq. 7, 11).
//!
//! Derivation (Appendix A-B, redone from the kinematics rather than copied):
//! with p_COMᵢ = Σⱼ cᵢⱼ eⱼ(θⱼ), eⱼ = (sin θⱼ, sⱼ cos θⱼ), the COM velocity is
//! v_COMᵢ = Σⱼ cᵢⱼ θ̇ⱼ e′ⱼ, e′ⱼ = (cos θⱼ, −sⱼ sin θⱼ), so K = ½ θ̇ᵀ D θ̇ with
//!
//! - Dⱼₖ = Mⱼₖ (e′ⱼ·e′ₖ) + δⱼₖ Iⱼ,  e′ⱼ·e′ₖ = cos(θⱼ − sⱼsₖ θₖ),  Mⱼₖ = Σᵢ mᵢ cᵢⱼ cᵢₖ;
//! - the Christoffel symbols of eq. (65) (∂e′ⱼ/∂θⱼ = −eⱼ, e′ⱼ·eⱼ = 0) collapse in
//!   eq. (64) to Cⱼₖ = −Mⱼₖ (eₖ·e′ⱼ) θ̇ₖ, that is Cⱼₖ = Mⱼₖ sin(θⱼ − θₖ) θ̇ₖ for two
//!   links of the same orientation and −Mⱼₖ sin(θⱼ + θₖ) θ̇ₖ otherwise, Cⱼⱼ = 0;
//! - P = g Σᵢ mᵢ y_COMᵢ, Gⱼ = ∂P/∂θⱼ = −g sⱼ μⱼ sin θⱼ, μⱼ = Σᵢ mᵢ cᵢⱼ.
//!
//! Departures from the printed Appendix B (all found by the tests against the
//! Lagrangian): C₁₃, C₂₃, C₃₁, C₃₂ (eq. 75-77) print m₂ where the derivation gives m₃;
//! G₁ (eq. 80) prints L₁(m₂ + m₃ + m₄ + L₁m₅) where it is L₁(m₂ + m₃ + m₄ + m₅);
//! G₃ (eq. 80) prints m₂ where it is m₃. D (eq. 70-74) agrees with the derivation.
//! Appendix C (D_q, C_q, G_q) is not transcribed at all: those matrices are computed
//! from eq. (11) as printed, D_q = T⁻ᵀ D T⁻¹, C_q = T⁻ᵀ C T⁻¹, G_q = T⁻ᵀ G.

use nalgebra::{Matrix5, Vector5};

use super::coords;
use super::error::SimError;
use super::model::{BipedModel, N, UP};

/// The terms the integrator needs at one state, in absolute angles: D and the bias
/// forces C θ̇ + G (without forming C), the fast path of [`BipedModel::dynamics_theta`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EomTerms {
    /// Inertia matrix D.
    pub mass_matrix: Matrix5<f64>,
    /// C(θ, θ̇) θ̇ + G(θ).
    pub bias: Vector5<f64>,
}

/// D, C and G at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    /// Inertia matrix D (5×5, symmetric positive definite).
    pub mass_matrix: Matrix5<f64>,
    /// Coriolis/centrifugal matrix C, such that Ḋ − 2C is skew-symmetric.
    pub coriolis_matrix: Matrix5<f64>,
    /// Gravity torque vector G.
    pub gravity: Vector5<f64>,
}

impl BipedModel {
    /// D, C and G in absolute angles.
    // (θ, θ̇) => D, C, G
    pub fn dynamics_theta(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> Dynamics {
        let sin = theta.map(f64::sin);
        let cos = theta.map(f64::cos);
        let mut d = Matrix5::zeros();
        let mut c = Matrix5::zeros();
        let mut g = Vector5::zeros();
        for j in 0..N {
            d[(j, j)] = self.coupling[j][j] + self.links[j].inertia_kgm2;
            g[j] = -self.gravity_mps2 * UP[j] * self.gravity_moment[j] * sin[j];
            for k in 0..N {
                if k == j {
                    continue;
                }
                let m = self.coupling[j][k];
                let sigma = UP[j] * UP[k];
                // e′ⱼ·e′ₖ and eₖ·e′ⱼ
                let dot_dd = cos[j] * cos[k] + sigma * sin[j] * sin[k];
                let dot_ed = sin[k] * cos[j] - sigma * cos[k] * sin[j];
                d[(j, k)] = m * dot_dd;
                c[(j, k)] = -m * dot_ed * theta_dot[k];
            }
        }
        Dynamics {
            mass_matrix: d,
            coriolis_matrix: c,
            gravity: g,
        }
    }

    /// D and C θ̇ + G in closed form, with C θ̇ summed directly:
    /// (C θ̇)ⱼ = −Σₖ Mⱼₖ (eₖ·e′ⱼ) θ̇ₖ². Equal to [`Self::dynamics_theta`] (tested).
    // (θ, θ̇) => D, C θ̇ + G
    #[inline]
    pub fn eom_terms(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> EomTerms {
        let mut sin = [0.0; N];
        let mut cos = [0.0; N];
        for j in 0..N {
            (sin[j], cos[j]) = theta[j].sin_cos();
        }
        self.eom_terms_from_trig(&sin, &cos, theta_dot)
    }

    /// [`Self::eom_terms`] from sin θ and cos θ already computed.
    // (sin θ, cos θ, θ̇) => D, C θ̇ + G
    #[inline]
    pub fn eom_terms_from_trig(
        &self,
        sin: &[f64; N],
        cos: &[f64; N],
        theta_dot: &[f64; N],
    ) -> EomTerms {
        EomTerms {
            mass_matrix: self.mass_matrix_from_trig(sin, cos),
            bias: self.bias_from_trig(sin, cos, theta_dot),
        }
    }

    /// C θ̇ + G from sin θ, cos θ and θ̇: (C θ̇)ⱼ = −Σₖ Mⱼₖ (eₖ·e′ⱼ) θ̇ₖ², Gⱼ = −g sⱼ μⱼ sin θⱼ.
    #[inline]
    pub fn bias_from_trig(
        &self,
        sin: &[f64; N],
        cos: &[f64; N],
        theta_dot: &[f64; N],
    ) -> Vector5<f64> {
        let w2 = theta_dot.map(|w| w * w);
        let mut bias = Vector5::zeros();
        for j in 0..N {
            bias[j] = -self.gravity_mps2 * UP[j] * self.gravity_moment[j] * sin[j];
        }
        for j in 0..N {
            for k in (j + 1)..N {
                let m = self.coupling[j][k];
                if m == 0.0 {
                    continue;
                }
                let sigma = UP[j] * UP[k];
                // eₖ·e′ⱼ; and eⱼ·e′ₖ = −σ (eₖ·e′ⱼ), σ = sⱼsₖ
                let dot_ed = sin[k] * cos[j] - sigma * cos[k] * sin[j];
                bias[j] -= m * dot_ed * w2[k];
                bias[k] += sigma * m * dot_ed * w2[j];
            }
        }
        bias
    }

    /// D from sin θ and cos θ: Dⱼₖ = Mⱼₖ (e′ⱼ·e′ₖ) + δⱼₖ Iⱼ.
    #[inline]
    pub fn mass_matrix_from_trig(&self, sin: &[f64; N], cos: &[f64; N]) -> Matrix5<f64> {
        let mut d = Matrix5::zeros();
        for j in 0..N {
            d[(j, j)] = self.coupling[j][j] + self.links[j].inertia_kgm2;
            for k in (j + 1)..N {
                let m = self.coupling[j][k];
                if m == 0.0 {
                    continue;
                }
                let sigma = UP[j] * UP[k];
                let dot_dd = cos[j] * cos[k] + sigma * sin[j] * sin[k];
                d[(j, k)] = m * dot_dd;
                d[(k, j)] = m * dot_dd;
            }
        }
        d
    }

    /// D_q, C_q and G_q in relative angles, eq. (11), from q and q̇.
    // (q, q̇) => D_q, C_q, G_q
    pub fn dynamics_q(&self, q: &[f64; N], q_dot: &[f64; N]) -> Dynamics {
        let theta = coords::theta_from_q(q);
        let theta_dot = coords::theta_from_q(q_dot);
        self.dynamics_theta(&theta, &theta_dot).to_relative()
    }

    /// Kinetic energy K = ½ θ̇ᵀ D θ̇ (eq. 55), in J.
    pub fn kinetic_energy(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> f64 {
        let d = self.dynamics_theta(theta, theta_dot).mass_matrix;
        let w = Vector5::from_column_slice(theta_dot);
        0.5 * w.dot(&(d * w))
    }

    /// Potential energy P = g Σ mᵢ y_COMᵢ (eq. 57, 67), in J, zero at foot level.
    pub fn potential_energy(&self, theta: &[f64; N]) -> f64 {
        let p = self.com_positions(theta);
        self.gravity_mps2
            * p.iter()
                .zip(&self.links)
                .map(|(pi, link)| link.mass_kg * pi[1])
                .sum::<f64>()
    }

    /// P from cos θ: y_COMᵢ = Σⱼ cᵢⱼ sⱼ cos θⱼ, so P = g Σⱼ μⱼ sⱼ cos θⱼ (eq. 2, 57).
    /// Equal to [`Self::potential_energy`] (tested).
    #[inline]
    pub fn potential_energy_from_cos(&self, cos: &[f64; N]) -> f64 {
        let mut p = 0.0;
        for j in 0..N {
            p += self.gravity_moment[j] * UP[j] * cos[j];
        }
        self.gravity_mps2 * p
    }

    /// Total mechanical energy K + P in J, from absolute angles.
    pub fn total_energy_theta(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> f64 {
        self.kinetic_energy(theta, theta_dot) + self.potential_energy(theta)
    }

    /// Total mechanical energy K + P in J, from relative angles.
    pub fn total_energy_q(&self, q: &[f64; N], q_dot: &[f64; N]) -> f64 {
        self.total_energy_theta(&coords::theta_from_q(q), &coords::theta_from_q(q_dot))
    }

    /// Forward dynamics in absolute angles: θ̈ = D⁻¹(τ_θ − Cθ̇ − G), by LDLᵀ ([`solve_spd`]).
    // (θ, θ̇, τ_θ) => θ̈
    pub fn forward_dynamics_theta(
        &self,
        theta: &[f64; N],
        theta_dot: &[f64; N],
        tau_theta: &[f64; N],
    ) -> Result<[f64; N], SimError> {
        let terms = self.eom_terms(theta, theta_dot);
        let rhs = Vector5::from_column_slice(tau_theta) - terms.bias;
        solve_spd(&terms.mass_matrix, &rhs)
    }

    /// Forward dynamics in relative angles: q̈ = D_q⁻¹(τ_q − C_q q̇ − G_q), by LDLᵀ ([`solve_spd`]).
    // (q, q̇, τ_q) => q̈
    pub fn forward_dynamics_q(
        &self,
        q: &[f64; N],
        q_dot: &[f64; N],
        tau_q: &[f64; N],
    ) -> Result<[f64; N], SimError> {
        let dyn_ = self.dynamics_q(q, q_dot);
        solve_equations_of_motion(&dyn_, q_dot, tau_q)
    }
}

/// Solves D x = b for a symmetric positive definite 5×5 D by its LDLᵀ factorisation
/// (D = L diag(d) Lᵀ, L unit lower triangular), unrolled on the stack: no square
/// roots, one division per row, which shortens the chain of dependent operations
/// that bounds its speed. A pivot that is not a finite positive number means D is not
/// positive definite: [`SimError::SingularInertia`] names its row.
#[inline]
pub fn solve_spd(d: &Matrix5<f64>, b: &Vector5<f64>) -> Result<[f64; N], SimError> {
    // Written out for N = 5 (the loops of the textbook algorithm, unrolled by hand so
    // that no index is checked and nothing waits on a loop counter): lij = L_ij,
    // uij = L_ij d_j, ij = 1 / d_j.
    let inv = |pivot: f64, row: usize| -> Result<f64, SimError> {
        // two float compares (NaN fails both): a finite positive pivot
        if !(pivot > 0.0 && pivot < f64::INFINITY) {
            Err(SimError::SingularInertia { pivot: row })
        } else {
            Ok(1.0 / pivot)
        }
    };
    let a = |i: usize, j: usize| d[(i, j)];
    let i0 = inv(a(0, 0), 0)?;
    let (u10, u20, u30, u40) = (a(1, 0), a(2, 0), a(3, 0), a(4, 0));
    let (l10, l20, l30, l40) = (u10 * i0, u20 * i0, u30 * i0, u40 * i0);
    let i1 = inv(a(1, 1) - l10 * u10, 1)?;
    let u21 = a(2, 1) - l20 * u10;
    let u31 = a(3, 1) - l30 * u10;
    let u41 = a(4, 1) - l40 * u10;
    let (l21, l31, l41) = (u21 * i1, u31 * i1, u41 * i1);
    let i2 = inv(a(2, 2) - l20 * u20 - l21 * u21, 2)?;
    let u32 = a(3, 2) - l30 * u20 - l31 * u21;
    let u42 = a(4, 2) - l40 * u20 - l41 * u21;
    let (l32, l42) = (u32 * i2, u42 * i2);
    let i3 = inv(a(3, 3) - l30 * u30 - l31 * u31 - l32 * u32, 3)?;
    let u43 = a(4, 3) - l40 * u30 - l41 * u31 - l42 * u32;
    let l43 = u43 * i3;
    let i4 = inv(a(4, 4) - l40 * u40 - l41 * u41 - l42 * u42 - l43 * u43, 4)?;
    // L y = b
    let y0 = b[0];
    let y1 = b[1] - l10 * y0;
    let y2 = b[2] - l20 * y0 - l21 * y1;
    let y3 = b[3] - l30 * y0 - l31 * y1 - l32 * y2;
    let y4 = b[4] - l40 * y0 - l41 * y1 - l42 * y2 - l43 * y3;
    // Lᵀ x = y / d
    let x4 = y4 * i4;
    let x3 = y3 * i3 - l43 * x4;
    let x2 = y2 * i2 - l32 * x3 - l42 * x4;
    let x1 = y1 * i1 - l21 * x2 - l31 * x3 - l41 * x4;
    let x0 = y0 * i0 - l10 * x1 - l20 * x2 - l30 * x3 - l40 * x4;
    Ok([x0, x1, x2, x3, x4])
}

/// Solves D x = τ − C v − G with the LDLᵀ factorisation of D ([`solve_spd`]).
pub fn solve_equations_of_motion(
    dyn_: &Dynamics,
    velocity: &[f64; N],
    tau: &[f64; N],
) -> Result<[f64; N], SimError> {
    let v = Vector5::from_column_slice(velocity);
    let rhs = Vector5::from_column_slice(tau) - dyn_.coriolis_matrix * v - dyn_.gravity;
    solve_spd(&dyn_.mass_matrix, &rhs)
}

impl Dynamics {
    /// The same dynamics in relative joint angles q: D_q = T⁻ᵀ D T⁻¹,
    /// C_q = T⁻ᵀ C T⁻¹, G_q = T⁻ᵀ G (eq. 11a-c), with T⁻¹ = [`coords::t_theta_q`].
    pub fn to_relative(&self) -> Dynamics {
        let ti = coords::t_theta_q();
        let tit = ti.transpose();
        Dynamics {
            mass_matrix: tit * self.mass_matrix * ti,
            coriolis_matrix: tit * self.coriolis_matrix * ti,
            gravity: tit * self.gravity,
        }
    }
}
