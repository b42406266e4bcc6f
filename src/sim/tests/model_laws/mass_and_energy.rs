//! The mass distribution, the joints and the energy, from the geometry of Fig. 1 and Table II.

use super::*;

fn table2_links() -> [(f64, f64, f64, f64); N] {
    [SHANK, THIGH, TORSO, THIGH, SHANK]
}

/// θ from q by the relations above eq. (12): q₀ = θ₁, q₁ = θ₁ − θ₂, q₂ = θ₂ − θ₃,
/// q₃ = θ₃ + θ₄, q₄ = θ₄ − θ₅.
fn theta_of(q: &[f64; N]) -> [f64; N] {
    let t1 = q[0];
    let t2 = t1 - q[1];
    let t3 = t2 - q[2];
    let t4 = q[3] - t3;
    let t5 = t4 - q[4];
    [t1, t2, t3, t4, t5]
}

/// A point and its velocity.
#[derive(Clone, Copy)]
struct Pv {
    p: [f64; 2],
    v: [f64; 2],
}

/// `from` moved by r along link j's direction: up (sin θ, cos θ) for the stance links
/// and the torso, down (sin θ, −cos θ) for the swing links; its velocity is
/// r θ̇ times the direction's derivative.
fn along(from: Pv, r: f64, up: bool, th: f64, w: f64) -> Pv {
    let (s, c) = th.sin_cos();
    let (dir, ddir) = if up {
        ([s, c], [c, -s])
    } else {
        ([s, -c], [c, s])
    };
    Pv {
        p: [from.p[0] + r * dir[0], from.p[1] + r * dir[1]],
        v: [from.v[0] + r * w * ddir[0], from.v[1] + r * w * ddir[1]],
    }
}

/// The five link COMs (with velocities) from the geometry of Fig. 1 / eq. (2):
/// d from the foot end of the stance shank, the knee end of each thigh, the tip end
/// of the swing shank, the hip for the torso.
fn coms(links: &[(f64, f64, f64, f64); N], th: &[f64; N], w: &[f64; N]) -> [Pv; N] {
    let foot = Pv {
        p: [0.0; 2],
        v: [0.0; 2],
    };
    let (l, d) = (links.map(|k| k.1), links.map(|k| k.2));
    let knee = along(foot, l[0], true, th[0], w[0]);
    let hip = along(knee, l[1], true, th[1], w[1]);
    let swing_knee = along(hip, l[3], false, th[3], w[3]);
    [
        along(foot, d[0], true, th[0], w[0]),
        along(knee, d[1], true, th[1], w[1]),
        along(hip, d[2], true, th[2], w[2]),
        along(hip, l[3] - d[3], false, th[3], w[3]),
        along(swing_knee, l[4] - d[4], false, th[4], w[4]),
    ]
}

fn postures() -> Vec<[f64; N]> {
    vec![
        [0.0; N],
        [
            -10f64.to_radians(),
            15f64.to_radians(),
            -25f64.to_radians(),
            -10f64.to_radians(),
            15f64.to_radians(),
        ],
        [0.3, -0.2, 0.5, 1.1, -0.4],
        [-0.7, 0.9, -0.1, 0.4, 1.3],
    ]
}

#[test]
fn table2_masses_sum_to_the_total() {
    let m = BipedModel::paper();
    let want = 2.0 * SHANK.0 + 2.0 * THIGH.0 + TORSO.0;
    assert!((m.total_mass_kg() - want).abs() < 1e-12);
    assert!((want - 63.11).abs() < 1e-12);
    assert_eq!(m.gravity_mps2, G);
    let links = ModelParams::default().build().unwrap().links;
    for (link, (mass, len, com, inertia)) in links.iter().zip(table2_links()) {
        assert_eq!(
            *link,
            LinkParams {
                mass_kg: mass,
                length_m: len,
                com_m: com,
                inertia_kgm2: inertia
            }
        );
    }
}

/// Whole-body COM = Σ mᵢ pᵢ / Σ mᵢ with pᵢ from the link geometry. Standing straight
/// (θ = 0) the COM is on the vertical through the foot, at
/// (2 m₁ d₁ + 2 m₂ (L₁ + d₂) + m₃ (L₁ + L₂ + d₃)) / M.
#[test]
fn center_of_mass_is_the_mass_weighted_mean_of_the_links() {
    let m = BipedModel::paper();
    let links = table2_links();
    let total: f64 = links.iter().map(|k| k.0).sum();
    for th in postures() {
        let c = coms(&links, &th, &[0.0; N]);
        let want: [f64; 2] = std::array::from_fn(|a| {
            links
                .iter()
                .zip(&c)
                .map(|(k, pv)| k.0 * pv.p[a])
                .sum::<f64>()
                / total
        });
        let got = m.center_of_mass(&th);
        for a in 0..2 {
            assert!(
                close(got[a], want[a], 1e-12),
                "{th:?} axis {a}: {} vs {}",
                got[a],
                want[a]
            );
        }
        let each = m.com_positions(&th);
        for i in 0..N {
            for a in 0..2 {
                assert!(close(each[i][a], c[i].p[a], 1e-12), "link {i} COM");
            }
        }
    }
    let straight = m.center_of_mass(&[0.0; N]);
    let y = (2.0 * 3.02 * 0.19 + 2.0 * 6.50 * (0.37 + 0.26) + 44.07 * (0.37 + 0.52 + 0.38)) / 63.11;
    assert!(straight[0].abs() < 1e-15, "x = {}", straight[0]);
    assert!(
        (straight[1] - y).abs() < 1e-12,
        "y = {} vs {y}",
        straight[1]
    );
    // leaning the whole body by α rotates the COM about the foot
    let a: f64 = 0.2;
    let lean = m.center_of_mass(&[a, a, a, -a, -a]);
    assert!((lean[0] - y * a.sin()).abs() < 1e-12);
    assert!((lean[1] - y * a.cos()).abs() < 1e-12);
}

/// K = Σ ½ mᵢ |vᵢ|² + ½ Iᵢ θ̇ᵢ² (eq. 55) = ½ q̇ᵀ D_q q̇ (eq. 11), P = g Σ mᵢ yᵢ (eq. 57).
/// The joints of a posture follow the links from the stance foot (Fig. 1, eq. 4):
/// the stance links and the torso point up along (sin θ, cos θ), the swing links down
/// along (sin θ, −cos θ); the same from θ or from its sines and cosines.
#[test]
fn joint_positions_follow_the_links_from_the_foot() {
    let model = ModelParams::default().build().unwrap();
    let l = table2_links().map(|k| k.1);
    for th in postures() {
        let at = |from: [f64; 2], j: usize, up: bool| {
            along(
                Pv {
                    p: from,
                    v: [0.0; 2],
                },
                l[j],
                up,
                th[j],
                0.0,
            )
            .p
        };
        let knee = at([0.0; 2], 0, true);
        let hip = at(knee, 1, true);
        let head = at(hip, 2, true);
        let swing_knee = at(hip, 3, false);
        let tip = at(swing_knee, 4, false);
        let sin = th.map(f64::sin);
        let cos = th.map(f64::cos);
        for pose in [model.pose(&th), model.pose_from_trig(&sin, &cos)] {
            assert_eq!(pose.stance_foot, [0.0; 2]);
            for (name, got, want) in [
                ("stance knee", pose.stance_knee, knee),
                ("hip", pose.hip, hip),
                ("head", pose.head, head),
                ("swing knee", pose.swing_knee, swing_knee),
                ("swing tip", pose.swing_tip, tip),
            ] {
                for c in 0..2 {
                    assert!(
                        close(got[c], want[c], 1e-14),
                        "{name} {th:?}: {got:?} vs {want:?}"
                    );
                }
            }
        }
        assert_eq!(model.swing_tip(&th), model.pose(&th).swing_tip);
    }
}

#[test]
fn total_energy_is_kinetic_plus_potential_from_the_geometry() {
    let m = BipedModel::paper();
    let links = table2_links();
    let rates = [
        [0.5, -1.0, 0.2, 1.5, -2.0],
        [0.0; N],
        [-0.3, 0.7, 1.1, -0.6, 0.9],
    ];
    let qs = [
        [-0.2, 0.3, -0.4, -0.2, 0.3],
        [0.1, 0.05, -0.1, 0.3, 0.6],
        [0.0; N],
    ];
    for q in qs {
        for q_dot in rates {
            let th = theta_of(&q);
            let w = theta_of(&q_dot);
            let c = coms(&links, &th, &w);
            let kinetic: f64 = (0..N)
                .map(|i| {
                    let (mass, _, _, inertia) = links[i];
                    0.5 * mass * (c[i].v[0].powi(2) + c[i].v[1].powi(2))
                        + 0.5 * inertia * w[i] * w[i]
                })
                .sum();
            let potential: f64 = G * (0..N).map(|i| links[i].0 * c[i].p[1]).sum::<f64>();
            let total = m.total_energy_q(&q, &q_dot);
            assert!(
                close(total, kinetic + potential, 1e-12),
                "{q:?} {q_dot:?}: {total} vs {}",
                kinetic + potential
            );
            assert!(close(m.kinetic_energy(&th, &w), kinetic, 1e-12));
            assert!(close(m.potential_energy(&th), potential, 1e-12));
            assert!(close(
                m.total_energy_theta(&th, &w),
                kinetic + potential,
                1e-12
            ));
            let d_q = m.dynamics_q(&q, &q_dot).mass_matrix;
            let v = Vector5::from(q_dot);
            assert!(close(0.5 * v.dot(&(d_q * v)), kinetic, 1e-12), "½ q̇ᵀ D_q q̇");
        }
    }
}
