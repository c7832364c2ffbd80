//! The finite-element tooth stiffness of one crack state (budget: ≤ 300 ms single-threaded in
//! release): mesh, assembly, one sparse Cholesky factorisation and all nine load positions of
//! paper Fig. 11, at the converged mesh, for the healthy pinion and for CLP 45 %. Every
//! iteration solves ([`FeToothModel::solve`] bypasses the run's memo of FE results).

use criterion::{Criterion, criterion_group, criterion_main};
use gearcrack::fe::tooth::{CHAIN_POSITIONS, FeToothModel, MeshSettings};
use gearcrack::stiffness::{Gear, StiffnessModel};
use std::hint::black_box;

fn fe_tooth(c: &mut Criterion) {
    let exp = gearcrack::experiment::paper();
    let pem = StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model).unwrap();
    let model = FeToothModel::new(
        &pem,
        &exp.pair,
        &exp.crack_path,
        exp.operating.input_torque,
        MeshSettings::converged(),
    );
    let mut group = c.benchmark_group("fe");
    group.sample_size(10);
    for clp in [0.0, 45.0] {
        let q = clp / 100.0 * exp.crack_path.path_length;
        group.bench_function(format!("nine_positions_clp_{clp}"), |b| {
            b.iter(|| {
                black_box(
                    model
                        .solve(Gear::Pinion, black_box(q), CHAIN_POSITIONS)
                        .unwrap(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, fe_tooth);
criterion_main!(benches);
