//! A sweep's own `gear_pair` and `model` (merged over the experiment's): the sweep computes
//! with its pair and model throughout, the same numbers as a stand-alone experiment of that
//! pair, and never shares a crack state or a cached case with another pair.

use gearcrack::results::ExperimentResult;
use gearcrack::study;
use std::path::Path;

mod common;

/// Writes `body` as `<name>.yaml` next to a copy of the paper's base file and loads it through
/// the study (with the preflight).
fn load(dir: &Path, name: &str, body: &str) -> gearcrack::experiment::Experiment {
    common::load(dir, &format!("{name}.yaml"), body).unwrap()
}

const PAIR: &str = "  pinion: {teeth: 20, mass_kg: 0.19729, inertia_kg_m2: 3.9458e-5}
  gear: {teeth: 60, mass_kg: 1.7756, inertia_kg_m2: 3.1961e-3}
";

const OUTPUTS: &str = "outputs:
  - {kind: stiffness_summary, id: summary, sweeps: [clp]}
  - {kind: mesh_stiffness, id: tvms, sweep: clp, cases: [0, 1], range: [0, 40]}
  - {kind: indicator_trend, id: trend, sweep: clp, signal: residual, quantity: percent_change, indicators: [rms, ku]}
";

/// The 20/60 pair as an experiment of its own.
fn standalone() -> String {
    format!(
        "title: alone\nbase: base/paper.yaml\nsimulation: {{revolutions: 4, kept_revolutions: 2}}\n\
         gear_pair:\n{PAIR}sweeps:\n  - id: clp\n    single_crack: {{tooth: 1, clp_percent: [0, 25]}}\n{OUTPUTS}  - {{kind: iso_6336_stiffness, id: iso}}\n"
    )
}

/// The same pair as the first sweep's override of the paper's pair, beside a paper-pair sweep
/// with the same cracks.
fn overridden() -> String {
    let indented: String = PAIR
        .lines()
        .map(|l| format!("      {}\n", l.trim()))
        .collect();
    format!(
        "title: swept\nbase: base/paper.yaml\nsimulation: {{revolutions: 4, kept_revolutions: 2}}\n\
         sweeps:\n  - id: clp\n    gear_pair:\n{indented}    single_crack: {{tooth: 1, clp_percent: [0, 25]}}\n\
         \x20 - id: paper\n    single_crack: {{tooth: 1, clp_percent: [0, 25]}}\n{OUTPUTS}\
         \x20 - {{kind: iso_6336_stiffness, id: iso, sweep: clp}}\n\
         \x20 - {{kind: stiffness_summary, id: paper-summary, sweeps: [paper]}}\n"
    )
}

fn table<'a>(r: &'a ExperimentResult, id: &str) -> &'a gearcrack::results::Table {
    r.tables.iter().find(|t| t.id == id).unwrap()
}

fn rows(r: &ExperimentResult, id: &str) -> String {
    serde_json::to_string(&table(r, id).rows).unwrap()
}

fn series(r: &ExperimentResult, id: &str) -> String {
    let f = r.figures.iter().find(|f| f.id == id).unwrap();
    serde_json::to_string(&f.series).unwrap()
}

#[test]
fn a_sweeps_own_pair_gives_the_numbers_of_the_stand_alone_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let alone = load(dir.path(), "alone", &standalone());
    let swept = load(dir.path(), "swept", &overridden());
    assert_eq!(swept.pair_of(0).gear.teeth, 60);
    assert_eq!(swept.pair_of(1).gear.teeth, 30);
    // the load torque balances the sweep's own ratio
    assert_eq!(
        swept.operating_of(0, 1).load_torque,
        alone.operating.load_torque
    );
    assert!(swept.operating_of(1, 1).load_torque != alone.operating.load_torque);
    let (a, _) = study::run(&alone, &|| {}).unwrap();
    let (s, _) = study::run(&swept, &|| {}).unwrap();
    assert_eq!(rows(&a, "summary"), rows(&s, "summary"));
    assert_eq!(rows(&a, "iso"), rows(&s, "iso"));
    assert_eq!(series(&a, "tvms"), series(&s, "tvms"));
    assert_eq!(series(&a, "trend"), series(&s, "trend"));
    // the paper-pair sweep, same cracks, is another pair: other numbers
    assert_ne!(
        serde_json::to_string(&table(&s, "summary").rows[1][2..]).unwrap(),
        serde_json::to_string(&table(&s, "paper-summary").rows[1][2..]).unwrap()
    );
    // the sweep's flags name it
    assert!(
        s.flags
            .iter()
            .any(|f| f.message.contains("sweep `clp`: gear: foundation ratio")),
        "{:?}",
        s.flags
    );
}

#[test]
fn a_cached_case_of_one_pair_is_never_reused_for_another() {
    let dir = tempfile::tempdir().unwrap();
    let cache = study::CaseCache::open(&dir.path().join("cache")).unwrap();
    let plain = "title: plain\nbase: base/paper.yaml\nsimulation: {revolutions: 4, kept_revolutions: 2}\n\
                 sweeps:\n  - id: clp\n    single_crack: {tooth: 1, clp_percent: [0, 25]}\n\
                 outputs:\n  - {kind: indicator_trend, id: t, sweep: clp, signal: residual, quantity: value, indicators: [rms]}\n";
    let other = plain.replace(
        "  - id: clp\n",
        "  - id: clp\n    gear_pair: {pinion: {teeth: 24}}\n",
    );
    let run = |name: &str, body: &str| {
        let exp = load(dir.path(), name, body);
        let cx = study::Compute {
            shard: study::Shard::ALL,
            cache: Some(&cache),
            tick: &|| {},
        };
        study::run_with(&exp, cx).unwrap().1
    };
    assert_eq!(run("plain", plain).cases_computed, 2);
    assert_eq!(run("other", &other).cases_computed, 2);
    // the same experiment again: from the cache
    assert_eq!(run("other", &other).cases_computed, 0);
}
