//! The plant's parameters: a lumped payload, a nominal plant, relabeling.

use super::*;

/// Lumping a point payload p at height h above the hip into the torso (m, d, I):
/// mass m + p, COM c = (m d + p h)/(m + p), and the inertia about the hip is conserved,
/// I′ + (m + p) c² = I + m d² + p h² (parallel-axis theorem); mass and inertia errors
/// scale each link by (1 + pct/100); the rest of the biped is unchanged.
#[test]
fn payload_lumping_obeys_the_parallel_axis_theorem() {
    let mp = ModelParams::default();
    let (m, _, d, i) = TORSO;
    for (p, h) in [(10.0, 0.7), (5.0, 0.0), (20.0, 0.75), (3.0, 0.38)] {
        let pp = PlantParams {
            payload_kg: p,
            payload_height_m: h,
            ..PlantParams::default()
        };
        assert!(!pp.is_nominal());
        let plant = pp.build(&mp).unwrap();
        let t = plant.links[2];
        assert!(close(t.mass_kg, m + p, 1e-14));
        assert!(close(t.com_m, (m * d + p * h) / (m + p), 1e-14));
        let about_hip = t.inertia_kgm2 + t.mass_kg * t.com_m * t.com_m;
        assert!(
            close(about_hip, i + m * d * d + p * h * h, 1e-13),
            "p = {p}, h = {h}"
        );
        assert_eq!(t.length_m, TORSO.1);
        let base = mp.links();
        for k in [0, 1, 3, 4] {
            assert_eq!(plant.links[k], base[k]);
        }
        assert!(close(plant.total_mass_kg(), 63.11 + p, 1e-14));
    }
    let mass_error_pct = [10.0, -50.0, 0.0, 200.0, -90.0];
    let inertia_error_pct = [-20.0, 0.0, 500.0, 30.0, 5.0];
    let pp = PlantParams {
        mass_error_pct,
        inertia_error_pct,
        ..PlantParams::default()
    };
    let plant = pp.build(&mp).unwrap();
    for (k, (got, base)) in plant.links.iter().zip(mp.links()).enumerate() {
        assert!(close(
            got.mass_kg,
            base.mass_kg * (1.0 + mass_error_pct[k] / 100.0),
            1e-14
        ));
        assert!(close(
            got.inertia_kgm2,
            base.inertia_kgm2 * (1.0 + inertia_error_pct[k] / 100.0),
            1e-14
        ));
        assert_eq!((got.length_m, got.com_m), (base.length_m, base.com_m));
    }
}

/// The plant is nominal exactly when it builds into the model itself; friction does
/// not change the biped's links.
#[test]
fn nominal_means_the_plant_is_the_model() {
    let mp = ModelParams::default();
    let model = mp.build().unwrap();
    let mut cases = vec![PlantParams::default()];
    cases.push(PlantParams {
        payload_kg: 1e-3,
        ..PlantParams::default()
    });
    for k in 0..N {
        let mut a = PlantParams::default();
        a.mass_error_pct[k] = 1.0;
        cases.push(a);
        let mut b = PlantParams::default();
        b.inertia_error_pct[k] = -1.0;
        cases.push(b);
        let mut f = PlantParams::default();
        f.viscous_friction_nms[k] = 2.0;
        f.coulomb_friction_nm[k] = 1.0;
        cases.push(f);
    }
    for pp in cases {
        let plant = pp.build(&mp).unwrap();
        assert_eq!(
            pp.is_nominal(),
            plant.same_as(&model) && plant == model,
            "{pp:?}"
        );
    }
    // a torso whose m·d / m rounds off d (44.07 kg with its COM at 0.37 m): without a
    // payload the plant keeps it bit for bit, no lumping computed
    let mut odd = ModelParams::default();
    odd.torso.com_m = 0.37;
    let m = odd.torso.mass_kg;
    assert_ne!((m * 0.37) / m, 0.37);
    assert_eq!(
        PlantParams::default().build(&odd).unwrap(),
        odd.build().unwrap()
    );
}

/// Relabeling (eq. 13) moves every per-leg plant parameter with its leg: the link
/// errors swap links 1↔5 and 2↔4, the joint frictions knee↔knee and hip↔hip with the
/// ankle kept, and relabeling twice gives the plant back.
#[test]
fn relabeling_moves_the_plant_parameters_with_their_legs() {
    let p = gaitlab_sim::PlantParams {
        payload_kg: 3.0,
        payload_height_m: 0.2,
        mass_error_pct: [1.0, 2.0, 3.0, 4.0, 5.0],
        inertia_error_pct: [6.0, 7.0, 8.0, 9.0, 10.0],
        viscous_friction_nms: [0.1, 0.2, 0.3, 0.4, 0.5],
        coulomb_friction_nm: [1.1, 1.2, 1.3, 1.4, 1.5],
    };
    let r = p.relabeled();
    assert_eq!(r.mass_error_pct, [5.0, 4.0, 3.0, 2.0, 1.0]);
    assert_eq!(r.inertia_error_pct, [10.0, 9.0, 8.0, 7.0, 6.0]);
    assert_eq!(r.viscous_friction_nms, [0.1, 0.5, 0.4, 0.3, 0.2]);
    assert_eq!(r.coulomb_friction_nm, [1.1, 1.5, 1.4, 1.3, 1.2]);
    assert_eq!((r.payload_kg, r.payload_height_m), (3.0, 0.2));
    assert_eq!(r.relabeled(), p);
}
