//! Gear pairs beyond the paper's (docs/model.md §1.2, §3.1): the cracked-tooth stiffness of a
//! pinion stays continuous in its tooth count where the crack start leaves the polar angle α2 of
//! the paper's definition, and cracks are accepted on pinions of up to 200 teeth.

use gearcrack::experiment::{self, Experiment};
use gearcrack::geometry::{MeshGeometry, ToothGeometry};
use gearcrack::params::RootFillet;
use gearcrack::stiffness::StiffnessModel;
use std::path::Path;

fn paper() -> Experiment {
    experiment::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/03-single-crack.yaml"),
    )
    .expect("the single-crack experiment loads")
}

/// (crack start on the α2 line, h_t0, relative drop of the pair stiffness at the pitch point for a
/// crack of `length`) of a pinion with `z` teeth meshing with a gear of `z + 10`.
fn drop_at_pitch(z: u32, length: f64) -> (bool, f64, f64) {
    drop_with(z, length, RootFillet::Circular)
}

fn drop_with(z: u32, length: f64, fillet: RootFillet) -> (bool, f64, f64) {
    let mut exp = paper();
    exp.pair.root_fillet = fillet;
    exp.pair.pinion.teeth = z;
    exp.pair.gear.teeth = z + 10;
    if z < 20 {
        // the default backup ratio leaves no rim under a small pinion
        exp.pair.pinion.backup_ratio = 0.3;
    }
    let model = StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model)
        .unwrap_or_else(|e| panic!("{z}/{}: {e}", z + 10));
    let mesh: &MeshGeometry = model.mesh();
    let t: &ToothGeometry = &mesh.pinion;
    let s = mesh.s_p;
    let healthy = model.pair(0.0).unwrap().at(s).unwrap();
    let cracked = model.pair(length).unwrap().at(s).unwrap();
    (
        t.crack_start_on_profile,
        t.fillet_top_half_thickness(),
        1.0 - cracked / healthy,
    )
}

#[test]
fn cracked_stiffness_is_continuous_where_the_crack_start_leaves_alpha2() {
    let length = 0.25 * paper().crack_path.path_length;
    // The first tooth count whose fillet no longer reaches the polar angle α2.
    let switch = (40..=200)
        .find(|&z| !drop_at_pitch(z, length).0)
        .expect("large pinions' fillets stay inside α2");
    // docs/model.md §1.2 states the switch for the paper's module and fillet radius.
    assert_eq!(switch, 74);
    assert!(
        drop_at_pitch(200, length).2 > 0.0,
        "a crack on a 200-tooth pinion softens it"
    );
    let rows: Vec<(bool, f64, f64)> = (switch - 4..=switch + 3)
        .map(|z| drop_at_pitch(z, length))
        .collect();
    assert!(rows[3].0 && !rows[4].0);
    // Steps of h_t0 and of the stiffness drop across the switch are no larger than those a few
    // teeth before it: no jump, the crack start moves continuously with Z.
    for value in [|r: &(bool, f64, f64)| r.1, |r: &(bool, f64, f64)| r.2] {
        let steps: Vec<f64> = rows
            .windows(2)
            .map(|w| (value(&w[1]) - value(&w[0])).abs())
            .collect();
        let before = steps[..3].iter().copied().fold(0.0, f64::max);
        assert!(
            steps[3] <= 1.5 * before,
            "switch at Z = {switch}: steps {steps:?}"
        );
    }
}

#[test]
fn cracks_are_accepted_on_pinions_of_12_to_200_teeth() {
    let length = 0.25 * paper().crack_path.path_length;
    for (fillet, teeth) in [
        (
            RootFillet::Circular,
            &[18, 25, 34, 35, 41, 42, 80, 120, 200][..],
        ),
        (RootFillet::RackGenerated, &[12, 17, 25, 42, 80, 200][..]),
    ] {
        for &z in teeth {
            let (_, h_t0, drop) = drop_with(z, length, fillet);
            assert!(
                h_t0 > 0.0 && drop > 0.0 && drop < 0.2,
                "{fillet:?} Z = {z}: drop {drop}"
            );
        }
    }
}
