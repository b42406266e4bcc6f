//! The dynamics are linear in the links' dynamic parameters:
//! D(θ) a + C(θ, θ̇) v + G(θ) = Y(θ, θ̇, v, a) p. This module names p, gives the
//! identifiable (base) combinations that the equations contain, and computes Y p and
//! Yᵀ s without forming Y (and Y itself, for the tests and the excitation study).
//!
//! **The parameters.** For each link i (θ order: stance shank, stance thigh, torso,
//! swing thigh, swing shank) three numbers, all measured from the link's *lower end*
//! as `com_m` is (eq. 2: the foot end of the stance shank, the knee end of each thigh,
//! the tip end of the swing shank, the hip for the torso):
//! its mass mᵢ (kg), its first moment hᵢ = mᵢ dᵢ (kg·m) and its inertia about that end
//! Jᵢ = Iᵢ + mᵢ dᵢ² (kg·m²). Fifteen in all, [`NUM_PARAMS`], in the order
//! (m₁, h₁, J₁, m₂, h₂, J₂, …). Measured from the lower end, a leg link's three
//! numbers do not depend on its role, so when the legs swap (eq. 13) the estimates of
//! the stance shank become those of the swing shank and back ([`relabel`]), as the
//! plant's per-leg values do.
//!
//! **Derivation.** With p_COMᵢ = Σⱼ cᵢⱼ eⱼ(θⱼ) ([`BipedModel::com_coeff`]): cⱼⱼ = dⱼ for
//! the links that point up (1, 2, 3), cⱼⱼ = Lⱼ − dⱼ for the swing links (4, 5), and
//! cᵢⱼ = Lⱼ for every link i carried by link j (its *descendants*: 2-5 for link 1,
//! 3-5 for link 2, 5 for link 4; the torso and the swing shank carry none). The
//! dynamics of [`super::dynamics`] contain the links' parameters only through
//!
//! - μⱼ = Σᵢ mᵢ cᵢⱼ = mⱼ cⱼⱼ + Lⱼ Σ_{i carried by j} mᵢ, the constant of Gⱼ;
//! - Mⱼₖ = Σᵢ mᵢ cᵢⱼ cᵢₖ = Lⱼ μₖ when link k is carried by link j (the rows i with
//!   cᵢₖ ≠ 0 all have cᵢⱼ = Lⱼ), and 0 for the two pairs where neither carries the
//!   other (torso and swing thigh, torso and swing shank);
//! - Jⱼ* = Mⱼⱼ + Iⱼ = Iⱼ + mⱼ cⱼⱼ² + Lⱼ² Σ_{carried} mᵢ, the diagonal of D.
//!
//! So the ten numbers β = (J₁*, …, J₅*, μ₁, …, μ₅) are the base parameters: D, C and G
//! are linear in them, each multiplies its own function of the state, and each is
//! linear in p: μⱼ = hⱼ + Lⱼ Σ mᵢ (up) or Lⱼ mⱼ − hⱼ + Lⱼ Σ mᵢ (swing), Jⱼ* = Jⱼ + Lⱼ² Σ mᵢ
//! (up) or Jⱼ − 2Lⱼ hⱼ + Lⱼ² mⱼ + Lⱼ² Σ mᵢ (swing) ([`base_parameters`]). With
//! gⱼₖ = e′ⱼ·e′ₖ and εⱼₖ = eₖ·e′ⱼ as in [`super::dynamics`], row j of D a + C v + G is
//!
//!   Jⱼ* aⱼ + Σ_{k ≠ j} Mⱼₖ (gⱼₖ aₖ − εⱼₖ θ̇ₖ vₖ) − g sⱼ μⱼ sin θⱼ,
//!
//! which is Y_β β with the columns of [`RegressorState::regressor_base`]; Y = Y_β K with
//! K the constant 10×15 map of [`base_parameters`] ([`RegressorState::regressor`]). Five combinations of p do
//! not enter at all (the stance shank's mass, pinned at the foot, and for each other
//! link the trade of its mass against its carriers' first moments and inertias): the
//! identifiable set is β, ten numbers. The adaptive law estimates p, not β, because the
//! set changes with the legs' roles: the stance shank's mass, invisible while it is
//! pinned, is the swing shank's mass after the swap.
//!
//! In relative angles, τ_q = T⁻ᵀ τ_θ (eq. 11) gives Y_q = T⁻ᵀ Y(θ, θ̇, T⁻¹v_q, T⁻¹a_q)
//! and Y_qᵀ s_q = Yᵀ (T⁻¹ s_q).

use super::model::{BipedModel, LINK_NAMES, N, UP};

/// Number of estimated parameters: mass, first moment and inertia of each link.
pub const NUM_PARAMS: usize = 3 * N;

/// Number of base (identifiable) parameters: Jⱼ* and μⱼ of each link.
pub const NUM_BASE: usize = 2 * N;

/// The three quantities of a link, as the CSV columns name them, with their units.
pub const QUANTITIES: [(&str, &str); 3] = [
    ("mass", "kg"),
    ("first_moment", "kg·m"),
    ("inertia", "kg·m²"),
];

/// The name of parameter `index` (`stance_shank_mass`), for columns and reports.
pub fn parameter_name(index: usize) -> String {
    let link = LINK_NAMES[index / 3].replace(' ', "_");
    format!("{link}_{}", QUANTITIES[index % 3].0)
}

/// The unit of parameter `index`.
pub fn parameter_unit(index: usize) -> &'static str {
    QUANTITIES[index % 3].1
}

/// Whether link j points up from its lower joint (stance shank, stance thigh, torso),
/// [`UP`] as a flag.
const POINTS_UP: [bool; N] = [true, true, true, false, false];

/// Whether link `k` is carried by link `j` (its lower chain): k is one of the
/// descendants of j in the tree pinned at the stance foot.
#[inline]
pub const fn carries(j: usize, k: usize) -> bool {
    match j {
        0 => k >= 1,
        1 => k >= 2,
        3 => k == 4,
        _ => false,
    }
}

/// p of a model: (mᵢ, mᵢdᵢ, Iᵢ + mᵢdᵢ²) for each link, θ order.
pub fn physical_parameters(model: &BipedModel) -> [f64; NUM_PARAMS] {
    let mut p = [0.0; NUM_PARAMS];
    for (i, link) in model.links.iter().enumerate() {
        let (m, d) = (link.mass_kg, link.com_m);
        p[3 * i] = m;
        p[3 * i + 1] = m * d;
        p[3 * i + 2] = link.inertia_kgm2 + m * d * d;
    }
    p
}

/// The base parameters β of p for links of lengths `l`: the diagonal of D and the
/// constants of G (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BaseParameters {
    /// Jⱼ* = Dⱼⱼ, kg·m².
    pub inertia: [f64; N],
    /// μⱼ, the constant of Gⱼ (first moment about link j's proximal joint of link j
    /// and all it carries), kg·m.
    pub first_moment: [f64; N],
}

/// β = K p (module doc), for links of lengths `l`.
pub fn base_parameters(l: &[f64; N], p: &[f64; NUM_PARAMS]) -> BaseParameters {
    let mass = |i: usize| p[3 * i];
    let mut inertia = [0.0; N];
    let mut first_moment = [0.0; N];
    for j in 0..N {
        let carried: f64 = (0..N).filter(|&k| carries(j, k)).map(mass).sum();
        let (m, h, jj) = (p[3 * j], p[3 * j + 1], p[3 * j + 2]);
        if POINTS_UP[j] {
            first_moment[j] = h + l[j] * carried;
            inertia[j] = jj + l[j] * l[j] * carried;
        } else {
            first_moment[j] = l[j] * m - h + l[j] * carried;
            inertia[j] = jj - 2.0 * l[j] * h + l[j] * l[j] * (m + carried);
        }
    }
    BaseParameters {
        inertia,
        first_moment,
    }
}

/// p with the legs' roles swapped (eq. 13): link i's three numbers become link
/// (6 − i)'s, the torso's stay.
pub fn relabel(p: &[f64; NUM_PARAMS]) -> [f64; NUM_PARAMS] {
    std::array::from_fn(|m| p[3 * (N - 1 - m / 3) + m % 3])
}

/// The state functions the regressor is made of: sin θ, cos θ and θ̇.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegressorState<'a> {
    /// Link lengths L₁..L₅, m.
    pub lengths: &'a [f64; N],
    /// g, m/s².
    pub gravity_mps2: f64,
    /// sin θ.
    pub sin: &'a [f64; N],
    /// cos θ.
    pub cos: &'a [f64; N],
    /// θ̇, rad/s.
    pub theta_dot: &'a [f64; N],
}

impl RegressorState<'_> {
    /// gⱼₖ = e′ⱼ·e′ₖ and εⱼₖ = eₖ·e′ⱼ.
    #[inline]
    fn geometry(&self, j: usize, k: usize) -> (f64, f64) {
        let (s, c) = (self.sin, self.cos);
        let sigma = UP[j] * UP[k];
        (
            c[j] * c[k] + sigma * s[j] * s[k],
            s[k] * c[j] - sigma * c[k] * s[j],
        )
    }

    /// Y_β(θ, θ̇, v, a) β = D a + C v + G in absolute angles, from β, without Y.
    // (β, θ, θ̇, v, a) => D a + C(θ, θ̇) v + G
    pub fn apply(&self, beta: &BaseParameters, v: &[f64; N], a: &[f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        for j in 0..N {
            out[j] = beta.inertia[j] * a[j]
                - self.gravity_mps2 * UP[j] * beta.first_moment[j] * self.sin[j];
        }
        for (j, k, row_j, row_k) in self.couplings(v, a) {
            out[j] += beta.first_moment[k] * row_j;
            out[k] += beta.first_moment[k] * row_k;
        }
        out
    }

    /// The coupling terms of the μₖ columns, once for each pair (j, k) where link j
    /// carries link k: (j, k, Lⱼ(gⱼₖ aₖ − εⱼₖ θ̇ₖ vₖ), Lⱼ(gⱼₖ aⱼ − εₖⱼ θ̇ⱼ vⱼ)), the entries of
    /// rows j and k (Mⱼₖ = Lⱼ μₖ, module doc).
    fn couplings<'s>(
        &'s self,
        v: &'s [f64; N],
        a: &'s [f64; N],
    ) -> impl Iterator<Item = (usize, usize, f64, f64)> + 's {
        (0..N)
            .flat_map(|j| (0..N).map(move |k| (j, k)))
            .filter(|&(j, k)| carries(j, k))
            .map(move |(j, k)| {
                let l = self.lengths[j];
                let (g_jk, eps_jk) = self.geometry(j, k);
                let (_, eps_kj) = self.geometry(k, j);
                (
                    j,
                    k,
                    l * (g_jk * a[k] - eps_jk * self.theta_dot[k] * v[k]),
                    l * (g_jk * a[j] - eps_kj * self.theta_dot[j] * v[j]),
                )
            })
    }

    /// The ten columns of Y_β (rows: the five equations; columns: J₁*..J₅*, μ₁..μ₅).
    pub fn regressor_base(&self, v: &[f64; N], a: &[f64; N]) -> [[f64; NUM_BASE]; N] {
        let mut y = [[0.0; NUM_BASE]; N];
        for j in 0..N {
            y[j][j] = a[j];
            y[j][N + j] = -self.gravity_mps2 * UP[j] * self.sin[j];
        }
        for (j, k, row_j, row_k) in self.couplings(v, a) {
            y[j][N + k] += row_j;
            y[k][N + k] += row_k;
        }
        y
    }

    /// Y of the fifteen parameters p: Y_β K, column by column (K from
    /// [`base_parameters`], which is linear: its columns are β of unit vectors).
    pub fn regressor(&self, v: &[f64; N], a: &[f64; N]) -> [[f64; NUM_PARAMS]; N] {
        let yb = self.regressor_base(v, a);
        let mut y = [[0.0; NUM_PARAMS]; N];
        for m in 0..NUM_PARAMS {
            let mut unit = [0.0; NUM_PARAMS];
            unit[m] = 1.0;
            let beta = base_parameters(self.lengths, &unit);
            for (row, yb_row) in y.iter_mut().zip(&yb) {
                row[m] = (0..N)
                    .map(|j| yb_row[j] * beta.inertia[j] + yb_row[N + j] * beta.first_moment[j])
                    .sum();
            }
        }
        y
    }

    /// Yᵀ w for a vector w of the five equations (θ coordinates), without Y: Y_βᵀ w
    /// and then Kᵀ.
    // (θ, θ̇, v, a, w) => Yᵀ w
    pub fn transpose_apply(&self, v: &[f64; N], a: &[f64; N], w: &[f64; N]) -> [f64; NUM_PARAMS] {
        // Y_βᵀ w: for Jⱼ*, aⱼ wⱼ; for μₖ, the gravity and coupling terms of its column
        let mut wj = [0.0; N];
        let mut wmu = [0.0; N];
        for j in 0..N {
            wj[j] = a[j] * w[j];
            wmu[j] = -self.gravity_mps2 * UP[j] * self.sin[j] * w[j];
        }
        for (j, k, row_j, row_k) in self.couplings(v, a) {
            wmu[k] += row_j * w[j] + row_k * w[k];
        }
        // Kᵀ: parameter m of link i enters μ and J* of link i and of its carriers
        let l = self.lengths;
        let mut out = [0.0; NUM_PARAMS];
        for i in 0..N {
            let carriers: f64 = (0..N)
                .filter(|&j| carries(j, i))
                .map(|j| l[j] * wmu[j] + l[j] * l[j] * wj[j])
                .sum();
            if POINTS_UP[i] {
                out[3 * i] = carriers;
                out[3 * i + 1] = wmu[i];
            } else {
                out[3 * i] = carriers + l[i] * wmu[i] + l[i] * l[i] * wj[i];
                out[3 * i + 1] = -wmu[i] - 2.0 * l[i] * wj[i];
            }
            out[3 * i + 2] = wj[i];
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flag is the sign of [`UP`].
    #[test]
    fn points_up_is_the_sign_of_up() {
        for j in 0..N {
            assert_eq!(POINTS_UP[j], UP[j] > 0.0, "link {j}");
        }
    }
}
