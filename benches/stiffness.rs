//! Mesh-stiffness tables of the whole study (budget: ≤ 100 ms in release), and of 100-tooth pairs
//! (budget: ≤ 20 ms).
//!
//! Every crack state of the paper's study: single cracks CLP 0, 5, …, 45 % (Table 2), the 30 %
//! scenarios 1–2 on 1…7 teeth, Tables 6–7 (3, 6, …, 30 %), the 0.66 mm validation crack (Fig. 14)
//! and the 20/15/10/5 % cases of Figs. 18–19, all through one table cache, with the default grid.
//! The 100-tooth pairs: 30/100 (healthy and one 25 % crack) and 100/100 (healthy), both fillets.

use criterion::{Criterion, criterion_group, criterion_main};
use gearcrack::params::{CrackPathParams, CrackState, ModelOptions, PairParams, RootFillet};
use gearcrack::stiffness::{DEFAULT_GRID_POINTS, PairTableCache, StiffnessModel};
use std::hint::black_box;

const PL: f64 = 3.8e-3;
const Z1: usize = 25;

/// The paper's pair, from `experiments/base/paper.yaml`.
fn paper_pair() -> PairParams {
    gearcrack::experiment::paper().pair
}

fn options() -> ModelOptions {
    gearcrack::experiment::paper().model
}

fn crack_params() -> CrackPathParams {
    gearcrack::experiment::paper().crack_path
}

fn state(cracks: &[(usize, f64)]) -> CrackState {
    let mut s = CrackState::healthy(Z1 as u32);
    for &(tooth, clp) in cracks {
        s.lengths[tooth] = clp / 100.0 * PL;
    }
    s
}

/// All crack states of the study (spec §3.4; tooth index n = tooth number − 1).
fn study_states() -> Vec<CrackState> {
    let mut out = Vec::new();
    // Table 2: one crack, CLP 0, 5, …, 45 %.
    for i in 0..=9 {
        out.push(state(&[(0, 5.0 * i as f64)]));
    }
    // Scenarios 1 and 2: 30 % on 1…7 non-consecutive (#1, #3, …) and consecutive teeth.
    for c in 1..=7 {
        out.push(state(&(0..c).map(|k| (2 * k, 30.0)).collect::<Vec<_>>()));
        out.push(state(&(0..c).map(|k| (k, 30.0)).collect::<Vec<_>>()));
    }
    // Tables 6 and 7: case c, k-th cracked tooth at 3 (c − k + 1) %.
    for c in 1..=10 {
        let clp = |k: usize| 3.0 * (c - k + 1) as f64;
        out.push(state(
            &(1..=c).map(|k| (2 * k - 2, clp(k))).collect::<Vec<_>>(),
        ));
        out.push(state(&(1..=c).map(|k| (k - 1, clp(k))).collect::<Vec<_>>()));
    }
    // Fig. 14: the 0.66 mm validation crack (CLP 17.37 %).
    let mut s = CrackState::healthy(Z1 as u32);
    s.lengths[0] = 0.66e-3;
    out.push(s);
    // Figs. 18–19: 20, 15, 10, 5 % on four non-consecutive / consecutive teeth.
    let clps = [20.0, 15.0, 10.0, 5.0];
    out.push(state(
        &clps
            .iter()
            .enumerate()
            .map(|(k, &c)| (2 * k, c))
            .collect::<Vec<_>>(),
    ));
    out.push(state(
        &clps
            .iter()
            .enumerate()
            .map(|(k, &c)| (k, c))
            .collect::<Vec<_>>(),
    ));
    out
}

fn build_study(states: &[CrackState]) -> usize {
    let model = StiffnessModel::new(&paper_pair(), &crack_params(), &options()).unwrap();
    let mut cache = PairTableCache::new();
    for s in states {
        let ms = model
            .mesh_stiffness(s, DEFAULT_GRID_POINTS, &mut cache)
            .unwrap();
        black_box(&ms);
    }
    cache.len()
}

/// The paper's pair with other tooth counts and the given root fillet.
fn big_pair(z1: u32, z2: u32, fillet: RootFillet) -> PairParams {
    let mut p = paper_pair();
    p.pinion.teeth = z1;
    p.gear.teeth = z2;
    p.root_fillet = fillet;
    p
}

/// Model construction and the mesh-stiffness tables of the given crack states, with the default grid.
fn build_pair(pair: &PairParams, states: &[CrackState]) -> usize {
    let model = StiffnessModel::new(pair, &crack_params(), &options()).unwrap();
    let mut cache = PairTableCache::new();
    for s in states {
        black_box(
            model
                .mesh_stiffness(s, DEFAULT_GRID_POINTS, &mut cache)
                .unwrap(),
        );
    }
    cache.len()
}

fn bench_big_pairs(c: &mut Criterion) {
    for fillet in [RootFillet::Circular, RootFillet::RackGenerated] {
        let p = big_pair(30, 100, fillet);
        let mut cracked = CrackState::healthy(30);
        cracked.lengths[0] = 0.25 * PL;
        let states = [CrackState::healthy(30), cracked];
        c.bench_function(
            &format!("30/100 {fillet:?}: model + healthy and cracked tables (801 pts)"),
            |b| b.iter(|| build_pair(black_box(&p), &states)),
        );
        let p = big_pair(100, 100, fillet);
        let states = [CrackState::healthy(100)];
        c.bench_function(
            &format!("100/100 {fillet:?}: model + healthy tables (801 pts)"),
            |b| b.iter(|| build_pair(black_box(&p), &states)),
        );
    }
}

fn bench(c: &mut Criterion) {
    let states = study_states();
    let distinct = build_study(&states);
    eprintln!(
        "{} crack states, {distinct} distinct pair tables of {DEFAULT_GRID_POINTS} points",
        states.len()
    );
    c.bench_function("study: model + all distinct pair tables (801 pts)", |b| {
        b.iter(|| build_study(black_box(&states)))
    });
    let model = StiffnessModel::new(&paper_pair(), &crack_params(), &options()).unwrap();
    c.bench_function("one cracked pair table (CLP 25 %, 801 pts)", |b| {
        b.iter(|| {
            model
                .pair_table(black_box(0.25 * PL), DEFAULT_GRID_POINTS)
                .unwrap()
        })
    });
    c.bench_function("model construction", |b| {
        b.iter(|| {
            StiffnessModel::new(black_box(&paper_pair()), &crack_params(), &options()).unwrap()
        })
    });
}

criterion_group!(benches, bench, bench_big_pairs);
criterion_main!(benches);
