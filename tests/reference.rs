//! The whole physics chain against the reference numbers (docs/model.md §2.7, §4.4, §9), with the
//! paper's parameters read from the repository's experiment files.

use gearcrack::dynamics;
use gearcrack::experiment::{self, Experiment};
use gearcrack::params::CrackState;
use gearcrack::signal::{indicators, noise, spectrum::SpectrumAnalyzer};
use gearcrack::stiffness::{PairTableCache, StiffnessModel};
use std::path::Path;

fn paper() -> Experiment {
    experiment::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/03-single-crack.yaml"),
    )
    .expect("the single-crack experiment loads")
}

/// The clean analysed signal (y1 − mean) of a crack state, and the simulation's response.
fn clean(exp: &Experiment, cracks: &CrackState) -> (Vec<f64>, dynamics::Response) {
    let model = StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model).unwrap();
    let mesh = model
        .mesh_stiffness(
            cracks,
            exp.simulation.stiffness_grid_points,
            &mut PairTableCache::new(),
        )
        .unwrap();
    let r = dynamics::simulate(
        &exp.pair,
        &exp.operating,
        &exp.simulation,
        &exp.model,
        &mesh,
    )
    .unwrap();
    (noise::remove_mean(&r.y1), r)
}

fn within(got: f64, want: f64, rel: f64) -> bool {
    ((got - want) / want).abs() <= rel
}

#[test]
fn healthy_response_matches_the_reference_implementation() {
    let exp = paper();
    let (x, r) = clean(&exp, &CrackState::healthy(exp.pair.pinion.teeth));
    assert_eq!(x.len(), 20_000, "two kept revolutions at 400 kHz");
    let ind = indicators::reference_indicators(&x).unwrap();
    // docs/model.md §9: healthy clean-signal RMS 6.05e-7 m, Peak 1.60e-6 m, KU 3.29 (N7: ≥ 1 % tolerance)
    assert!(within(ind.rms, 6.05e-7, 0.01), "RMS {}", ind.rms);
    assert!(within(ind.peak, 1.60e-6, 0.02), "Peak {}", ind.peak);
    assert!(within(ind.ku, 3.29, 0.02), "KU {}", ind.ku);
    // docs/model.md §4.4: healthy mesh force within [1127, 3219] N (N7: ≈ 1 % between implementations)
    assert!(
        within(r.mesh_force_min, 1127.0, 0.01),
        "min F_m {}",
        r.mesh_force_min
    );
    assert!(
        within(r.mesh_force_max, 3219.0, 0.015),
        "max F_m {}",
        r.mesh_force_max
    );
    assert!(!r.contact_loss);
    // static deflection F_N / K_B = 3.24 µm is the mean of y1 (docs/model.md §4.4)
    let mean = r.y1.iter().sum::<f64>() / r.y1.len() as f64;
    assert!(within(mean, 3.2445e-6, 0.005), "mean y1 {mean}");
}

#[test]
fn a_deep_crack_dips_the_mesh_force_below_zero() {
    // docs/model.md §4.4 / P13: at CLP 45 % (model A) the linear mesh force dips to ≈ −67 N
    let exp = paper();
    let mut cracks = CrackState::healthy(exp.pair.pinion.teeth);
    cracks.lengths[0] = 0.45 * exp.crack_path.path_length;
    let (_, r) = clean(&exp, &cracks);
    assert!(r.contact_loss);
    assert!(
        (-67.0 - r.mesh_force_min).abs() < 15.0,
        "min F_m {} N",
        r.mesh_force_min
    );
}

#[test]
fn shaft_sidebands_appear_with_a_crack_and_not_without() {
    let exp = paper();
    let fs = exp.simulation.sample_rate;
    let (healthy, _) = clean(&exp, &CrackState::healthy(exp.pair.pinion.teeth));
    let mut cracks = CrackState::healthy(exp.pair.pinion.teeth);
    cracks.lengths[0] = 0.25 * exp.crack_path.path_length;
    let (cracked, _) = clean(&exp, &cracks);
    let an = SpectrumAnalyzer::new(healthy.len(), fs).unwrap();
    let (h, c) = (
        an.amplitude(&healthy).unwrap(),
        an.amplitude(&cracked).unwrap(),
    );
    // bins: 20 Hz; mesh harmonics every 1 kHz (50 bins); shaft harmonics every 40 Hz (2 bins)
    let band = 1..(20_000.0 / h.df()) as usize;
    let max_h = band.clone().map(|k| h.amplitude[k]).fold(0.0, f64::max);
    let off_mesh_h = band
        .clone()
        .filter(|k| k % 50 != 0)
        .map(|k| h.amplitude[k])
        .fold(0.0, f64::max);
    // healthy and noiseless: periodic with the mesh period, nothing between mesh harmonics
    assert!(
        off_mesh_h < 1e-9 * max_h,
        "healthy off-mesh {off_mesh_h} vs {max_h}"
    );
    // cracked: the first sidebands of the mesh harmonics (±40 Hz) carry energy …
    let sideband: f64 = [48, 52, 98, 102, 148, 152]
        .iter()
        .map(|&k| c.amplitude[k])
        .fold(0.0, f64::max);
    assert!(
        sideband > 1e-4 * max_h,
        "cracked sideband {sideband} vs {max_h}"
    );
    // … but only at shaft harmonics: the odd 20 Hz bins stay empty
    let odd = band
        .filter(|k| k % 2 == 1)
        .map(|k| c.amplitude[k])
        .fold(0.0, f64::max);
    assert!(odd < 1e-9 * max_h, "odd bins {odd}");
}
