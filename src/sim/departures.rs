//! Where gaitlab departs from the printed paper: one list, used by the report (and
//! checked against the README by a test).

/// One departure: the equation(s), what the paper prints, what gaitlab does and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Departure {
    /// Equation numbers, e.g. "eq. (75)-(77)".
    pub equation: &'static str,
    /// What changes.
    pub what: &'static str,
    /// Why.
    pub why: &'static str,
}

/// Every departure.
pub const DEPARTURES: [Departure; 11] = [
    Departure {
        equation: "eq. (75)-(77)",
        what: "C₁₃, C₂₃, C₃₁, C₃₂ use m₃, not the printed m₂.",
        why: "The Christoffel symbols of D (eq. 64-65) give m₃; a test checks C against them.",
    },
    Departure {
        equation: "eq. (80)",
        what: "G₁ = −g sin θ₁ (L₁(m₂ + m₃ + m₄ + m₅) + d₁m₁), not L₁(m₂ + m₃ + m₄ + L₁m₅); G₃ uses m₃, not m₂.",
        why: "G = ∂P/∂θ of the potential energy of eq. (67); the printed forms are not even dimensionally consistent (G₁).",
    },
    Departure {
        equation: "Appendix C",
        what: "D_q, C_q, G_q are computed from eq. (11), not transcribed.",
        why: "The printed entries are long and error-prone; eq. (11) is exact and tested (D_q = T⁻ᵀDT⁻¹, energy in both coordinates).",
    },
    Departure {
        equation: "eq. (25)",
        what: "α = sin⁻¹((X_hip − X_tip)/L₀), computed as atan2(X_hip − X_tip, Y_hip − Y_tip).",
        why: "The printed α = sin⁻¹(L₀/(X_hip − X_tip)) is upside down (its argument exceeds 1).",
    },
    Departure {
        equation: "eq. (24)",
        what: "β from the cosine rule instead of sin⁻¹.",
        why: "sin⁻¹ picks the wrong angle when β passes 90°.",
    },
    Departure {
        equation: "eq. (14a), (18)",
        what: "The cubic X_SL honours the four end conditions (15), (17), (19); X(T_F) = X_F is checked, and a gait whose X_F is more than 1 mm off is refused.",
        why: "A cubic has four coefficients and eq. (14a) lists five conditions; the end conditions make the gait periodic. The defaults (T_F = T_c/2, X_F = 0) meet all five.",
    },
    Departure {
        equation: "eq. (48)",
        what: "sat(x) = x for |x| ≤ 1, sgn(x) otherwise.",
        why: "The paper prints |x| ≤ 0, which would make sat equal to sgn.",
    },
    Departure {
        equation: "eq. (32)-(37)",
        what: "e = q − q_d throughout; CTC reads τ = D_q(q̈_d − K_d ė − K_p e) + C_q q̇ + G_q.",
        why: "The paper's CTC uses E = q_d − q with plus signs, its SMC e = q − q_d; one convention avoids sign slips. The law is the same.",
    },
    Departure {
        equation: "Section V-A (initial state)",
        what: "The paper's q(0) = (−10, 15, −25, −10, 15)° is kept, although the knee-forward gait has q_d,3(0) = −12.542°.",
        why: "The paper's swing leg would put the tip 1.2 cm below the ground; every run starts with a 2.542° swing-hip error that the controller absorbs.",
    },
    Departure {
        equation: "Section II (ankle torque)",
        what: "All five joints are actuated, the ankle q0 included; `ankle_actuated = false` forces τ_q0 = 0.",
        why: "Section II says τ_q0 = 0 but the paper's simulations track q0; without ankle torque the biped falls.",
    },
    Departure {
        equation: "eq. (13), a measured gait",
        what: "At the switch q̇ is relabeled by eq. (13) like q, instead of set to zero; the torso of a measured gait takes the mean trunk tilt of the two legs' rows.",
        why: "A measured gait's joint rates at heel strike are not zero (the paper's are, and keep the reset); the relabeling needs a torso that repeats every half cycle. The paper has no measured gait: Section III calls it ideal.",
    },
];
