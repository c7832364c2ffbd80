//! Unit tests of the dynamics internals: the production coordinates against the literal
//! formulation, energy, convergence order, initial conditions, excitation table.

use super::model::{Excitation, ExcitationTable, Lumped, State, literal};
use super::*;
use crate::geometry::MeshGeometry;
use crate::geometry::tests::paper_pair;
use crate::params::ModelOptions;
use crate::params::{FrictionLoad, InitialConditions, RootAngle};
use crate::stiffness::PairStiffnessTable;
use std::sync::Arc;

/// Paper Table 4 operating data, from `experiments/base/paper.yaml`.
pub(crate) fn paper_op() -> OperatingParams {
    crate::experiment::paper().operating
}

pub(crate) fn paper_mesh() -> MeshGeometry {
    MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap()
}

pub(crate) fn paper_model() -> Lumped {
    model_with(|_| {})
}

/// The paper's model with modified operating data.
pub(crate) fn model_with(change: impl FnOnce(&mut OperatingParams)) -> Lumped {
    let mut op = paper_op();
    change(&mut op);
    Lumped::new(&paper_pair(), &op, &paper_mesh()).unwrap()
}

/// The default simulation settings of `experiments/base/paper.yaml`.
pub(crate) fn paper_sim() -> SimulationParams {
    crate::experiment::paper().simulation
}

/// Smooth k_pair(s): parabolas through the healthy values of docs/model.md §2.7 (1.633e8 at A, 2.375e8
/// at P, 1.615e8 at B), scaled.
pub(crate) fn healthy_like(mesh: &MeshGeometry, scale: f64) -> PairStiffnessTable {
    let (sa, sb, sp) = (mesh.s_a, mesh.s_b, mesh.s_p);
    PairStiffnessTable::tabulate(sa, sb, 801, move |s| {
        let (end, k_end) = if s < sp { (sa, 1.633e8) } else { (sb, 1.615e8) };
        scale * (k_end + (2.375e8 - k_end) * (1.0 - ((s - sp) / (end - sp)).powi(2)))
    })
}

/// A pinion with several differently "cracked" teeth (non-uniform per tooth).
pub(crate) fn cracked_stiffness() -> MeshStiffness {
    let mesh = paper_mesh();
    let healthy = Arc::new(healthy_like(&mesh, 1.0));
    let mut pairs = vec![healthy; 25];
    for (n, scale) in [(0, 0.75), (1, 0.9), (6, 0.82), (13, 0.95)] {
        pairs[n] = Arc::new(healthy_like(&mesh, scale));
    }
    MeshStiffness { mesh, pairs }
}

/// A constant excitation of K_T = k without friction.
fn constant_table(k: f64, samples_per_revolution: usize) -> ExcitationTable {
    ExcitationTable {
        half_steps: vec![
            Excitation {
                kt: k,
                ..Default::default()
            };
            2 * samples_per_revolution
        ],
    }
}

#[test]
fn literal_and_production_formulations_give_the_same_y1() {
    let stiffness = cracked_stiffness();
    let m = paper_model();
    let sim = paper_sim();
    let n = 10_000;
    let table = ExcitationTable::new(&stiffness, m.mu, n, sim.phase_offset).unwrap();
    for load in [FrictionLoad::Static, FrictionLoad::Dynamic] {
        let z0 = m.initial_state(InitialConditions::Zero, &table.half_steps[0]);
        let mut prod = Vec::new();
        table.integrate(
            3 * n,
            2.5e-6,
            z0,
            |z, e| m.rhs(z, e, load),
            |_, z, _| prod.push(z[2]),
        );
        let mut lit = Vec::new();
        let l0 = literal::from_production(&m, &z0);
        assert!((l0[10] - m.omega1).abs() < 1e-12 * m.omega1);
        table.integrate(
            3 * n,
            2.5e-6,
            l0,
            |z, e| literal::rhs(&m, z, e, load),
            |_, z, _| lit.push(z[2]),
        );
        let pp = prod[n..].iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
            - prod[n..].iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let diff = prod
            .iter()
            .zip(&lit)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // The literal form loses ≈ ulp(R_b1 θ1) ≈ 5e-17 m in δ per evaluation (θ1 ≈ 19 rad).
        assert!(
            diff <= 1e-9 * pp,
            "{load:?}: max |Δy1| = {diff:e}, p-p = {pp:e}"
        );
        assert!(pp > 1e-7, "the response must vary: p-p = {pp:e}");
    }
}

/// Total energy: kinetic + elastic (bearings, mesh) − work of the torques.
fn energy(m: &Lumped, z: &State, kt: f64) -> f64 {
    let l = literal::from_production(m, z);
    let [x1, x2, y1, y2, th1, th2, vx1, vx2, vy1, vy2, w1, w2] = l;
    let delta = z[4] - z[2] + z[3];
    0.5 * (m.m1 * (vx1 * vx1 + vy1 * vy1)
        + m.m2 * (vx2 * vx2 + vy2 * vy2)
        + m.i1 * w1 * w1
        + m.i2 * w2 * w2)
        + 0.5 * m.kb * (x1 * x1 + x2 * x2 + y1 * y1 + y2 * y2)
        + 0.5 * kt * delta * delta
        - m.t1 * th1
        + m.t2 * th2
}

/// Largest |E(t) − E(0)| over `samples` samples at `rate`, undamped, frictionless, K_T = k.
fn energy_drift(rate: f64, samples: usize) -> (f64, f64) {
    let m = model_with(|op| {
        op.bearing_damping = 0.0;
        op.mesh_damping = 0.0;
        op.friction_coefficient = 0.0;
    });
    let k = 3.44e8;
    let table = constant_table(k, 100);
    let z0 = m.initial_state(InitialConditions::Zero, &table.half_steps[0]);
    let e0 = energy(&m, &z0, k);
    let mut drift: f64 = 0.0;
    let mut elastic: f64 = 0.0;
    table.integrate(
        samples,
        1.0 / rate,
        z0,
        |z, e| m.rhs(z, e, FrictionLoad::Static),
        |_, z, _| {
            drift = drift.max((energy(&m, z, k) - e0).abs());
            let d = z[4] - z[2] + z[3];
            elastic = elastic.max(0.5 * k * d * d);
        },
    );
    (drift, elastic)
}

#[test]
fn energy_is_conserved_to_the_integrators_order() {
    // 5 ms of free oscillation about the loaded equilibrium.
    let (d1, elastic) = energy_drift(400e3, 2_000);
    let (d2, _) = energy_drift(800e3, 4_000);
    let ratio = d1 / d2;
    assert!(
        d1 < 1e-3 * elastic,
        "drift {d1:e} J vs elastic {elastic:e} J"
    );
    assert!(ratio > 14.0, "drift ratio {ratio} ({d1:e} / {d2:e})");
}

/// y1 over the first `samples` samples at `rate` (constant K, no friction, damped), zero start.
fn transient(rate: f64, samples: usize) -> Vec<f64> {
    let m = model_with(|op| op.friction_coefficient = 0.0);
    let table = constant_table(3.44e8, 100);
    let z0 = m.initial_state(InitialConditions::Zero, &table.half_steps[0]);
    let mut y = Vec::with_capacity(samples);
    table.integrate(
        samples,
        1.0 / rate,
        z0,
        |z, e| m.rhs(z, e, FrictionLoad::Static),
        |_, z, _| y.push(z[2]),
    );
    y
}

#[test]
fn the_model_converges_at_fourth_order() {
    // 2 ms of the start-up transient, compared with a step 16 times finer at common instants.
    let base = 800; // samples at 400 kHz
    let fine = transient(6.4e6, 16 * base);
    let error = |factor: usize| {
        let y = transient(400e3 * factor as f64, factor * base);
        let step = 16 / factor;
        y.iter()
            .enumerate()
            .map(|(k, v)| (v - fine[k * step]).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2, e4) = (error(1), error(2), error(4));
    let (r1, r2) = (e1 / e2, e2 / e4);
    assert!((13.0..19.0).contains(&r1), "ratio {r1} ({e1:e} / {e2:e})");
    assert!((13.0..19.0).contains(&r2), "ratio {r2} ({e2:e} / {e4:e})");
}

#[test]
fn the_static_deflection_is_reached_from_rest_with_constant_stiffness() {
    // Damped, frictionless, K_T constant: y1 → F_N/K_B = 3.24 µm (docs/model.md §4.4).
    let m = model_with(|op| op.friction_coefficient = 0.0);
    let n = 10_000;
    let table = constant_table(3.44e8, n);
    let z0 = m.initial_state(InitialConditions::Zero, &table.half_steps[0]);
    let want = m.f_n / m.kb;
    assert!((want - 3.2445e-6).abs() < 1e-10);
    let mut worst: f64 = 0.0;
    let mut moved: f64 = 0.0;
    table.integrate(
        3 * n,
        2.5e-6,
        z0,
        |z, e| m.rhs(z, e, FrictionLoad::Static),
        |k, z, _| {
            moved = moved.max((z[2] - want).abs());
            if k >= n {
                worst = worst.max((z[2] - want).abs());
            }
        },
    );
    assert!(
        worst <= 1e-9 * want,
        "|y1 − F_N/K_B| = {worst:e} m after one revolution"
    );
    assert!(moved >= 0.5 * want, "the start is not at equilibrium");
}

#[test]
fn static_start_is_an_equilibrium_of_the_frictionless_model() {
    let m = model_with(|op| op.friction_coefficient = 0.0);
    let table = constant_table(3.44e8, 100);
    let z0 = m.initial_state(InitialConditions::Static, &table.half_steps[0]);
    assert!((z0[2] - m.f_n / m.kb).abs() < 1e-20);
    assert!((z0[4] - z0[2] + z0[3] - m.f_n / 3.44e8).abs() < 1e-18);
    let mut worst: f64 = 0.0;
    table.integrate(
        1000,
        2.5e-6,
        z0,
        |z, e| m.rhs(z, e, FrictionLoad::Static),
        |_, z, _| {
            for i in 0..4 {
                worst = worst.max((z[i] - z0[i]).abs());
            }
            worst = worst.max((z[4] - z0[4]).abs());
        },
    );
    assert!(worst < 1e-18, "drift from equilibrium {worst:e} m");
}

#[test]
fn excitation_is_evaluated_at_the_nominal_angle_with_friction_per_unit_load() {
    let stiffness = cracked_stiffness();
    let n = 10_000;
    let offset = 0.37;
    let table = ExcitationTable::new(&stiffness, 0.06, n, offset).unwrap();
    let direct = ExcitationTable::direct(&stiffness, 0.06, n, offset);
    assert_eq!(
        table,
        ExcitationTable::periodic(&stiffness, 0.06, n, offset)
    );
    assert_eq!(table.half_steps.len(), 2 * n);
    assert_eq!(direct.half_steps.len(), 2 * n);
    for (j, (e, d)) in table.half_steps.iter().zip(&direct.half_steps).enumerate() {
        let phi = std::f64::consts::TAU * (0.5 * j as f64 + offset) / n as f64;
        // the periodic construction equals the direct one up to the rounding of s
        assert!(
            (e.kt - stiffness.total(phi)).abs() <= 1e-12 * e.kt,
            "j = {j}"
        );
        assert!((e.kt - d.kt).abs() <= 1e-12 * e.kt, "j = {j}");
        assert!(
            (e.f1 - d.f1).abs() <= 1e-12 && (e.m1 - d.m1).abs() <= 1e-14,
            "j = {j}"
        );
        assert!((e.m2 - d.m2).abs() <= 1e-14, "j = {j}");
        // friction per newton of normal load: scaling the load scales it
        let (c, count) = stiffness.contacts(phi);
        let fr = friction(&stiffness.mesh, 0.06, 2.0, &c[..count]);
        assert!((2.0 * d.f1 - fr.f1).abs() < 1e-15 && (2.0 * d.m1 - fr.m1).abs() < 1e-17);
    }
    // the streamed statistics are those of the collected table
    let (_, stats) = super::model::tabulate(&stiffness, 0.06, n, offset, None, |e| *e).unwrap();
    assert_eq!(stats.len, 2 * n);
    assert_eq!(stats.first, table.half_steps[0]);
    assert_eq!(stats.kt_max, table.max_kt());
    assert_eq!(stats.kt_mean, table.mean_kt());
    // the direct construction serves pinions whose teeth do not divide 2N
    let odd = ExcitationTable::new(&stiffness, 0.06, 10_001, offset).unwrap();
    assert_eq!(
        odd,
        ExcitationTable::direct(&stiffness, 0.06, 10_001, offset)
    );
}

#[test]
fn friction_decelerates_the_rigid_body_rotation() {
    // The net friction torque M1/R_b1 + M2/R_b2 ≤ 0 drives the rigid-body mode (docs/model.md §4.5):
    // prototype pinion speed 252 → 101 rad/s over 3 revolutions (real PEM stiffness; the
    // healthy-like synthetic curve gives nearly the same load sharing, hence ±3 rad/s).
    let mesh = paper_mesh();
    let healthy = Arc::new(healthy_like(&mesh, 1.0));
    let stiffness = MeshStiffness {
        mesh,
        pairs: vec![healthy; 25],
    };
    let m = paper_model();
    let n = 10_000;
    let table = ExcitationTable::new(&stiffness, m.mu, n, 0.37).unwrap();
    let z0 = m.initial_state(InitialConditions::Zero, &table.half_steps[0]);
    let mut last = z0;
    table.integrate(
        3 * n,
        2.5e-6,
        z0,
        |z, e| m.rhs(z, e, FrictionLoad::Static),
        |_, z, _| last = *z,
    );
    let (w1, _) = m.to_thetas(last[10], last[11]);
    assert!((m.omega1 - 251.327).abs() < 1e-3);
    assert!((w1 - 101.0).abs() < 3.0, "pinion speed {w1} rad/s");
}

#[test]
fn coordinate_change_round_trips() {
    let m = paper_model();
    let (q, p) = m.to_qp(1.3, -0.4);
    let (a, b) = m.to_thetas(q, p);
    assert!((a - 1.3).abs() < 1e-15 && (b + 0.4).abs() < 1e-15);
}

/// The recorded (y1, F_m) of the twelve-state production model integrated literally, as
/// `simulate` computed them before the subsystem kernel.
fn twelve_state_record(
    op: &OperatingParams,
    sim: &SimulationParams,
    opts: &ModelOptions,
    stiffness: &MeshStiffness,
) -> (Vec<f64>, Vec<f64>) {
    let m = Lumped::new(&paper_pair(), op, &stiffness.mesh).unwrap();
    let n = (sim.sample_rate / op.shaft_frequency).round() as usize;
    let table = ExcitationTable::new(stiffness, m.mu, n, sim.phase_offset).unwrap();
    let samples = sim.revolutions as usize * n;
    let first_kept = (sim.revolutions - sim.kept_revolutions) as usize * n;
    let z0 = m.initial_state(opts.initial_conditions, &table.half_steps[0]);
    let (mut y1, mut fm) = (Vec::new(), Vec::new());
    table.integrate(
        samples,
        1.0 / sim.sample_rate,
        z0,
        |z, e| m.rhs(z, e, opts.friction_load),
        |k, z, e| {
            if k >= first_kept {
                y1.push(z[2]);
                fm.push(m.mesh_force(z, e.kt));
            }
        },
    );
    (y1, fm)
}

fn options(load: FrictionLoad, ic: InitialConditions) -> ModelOptions {
    ModelOptions {
        friction_load: load,
        initial_conditions: ic,
        ..crate::experiment::paper().model
    }
}

#[test]
fn the_subsystem_kernel_records_the_numbers_of_the_twelve_state_model() {
    let stiffness = cracked_stiffness();
    let (op, sim) = (paper_op(), paper_sim());
    for load in [FrictionLoad::Static, FrictionLoad::Dynamic] {
        for ic in [InitialConditions::Zero, InitialConditions::Static] {
            let opts = options(load, ic);
            let r = simulate(&paper_pair(), &op, &sim, &opts, &stiffness).unwrap();
            let (y1, fm) = twelve_state_record(&op, &sim, &opts, &stiffness);
            // the same RK4 in other coordinates and another order of operations: the records
            // agree to rounding (the relative gap is ≈ 3e-15; a model difference would show
            // at the size of the friction terms, ≥ 1e-4)
            let gap = |a: &[f64], b: &[f64]| {
                assert_eq!(a.len(), b.len());
                let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                a.iter()
                    .zip(b)
                    .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                    / scale
            };
            let (gy, gf) = (gap(&r.y1, &y1), gap(&r.mesh_force, &fm));
            eprintln!("{load:?} {ic:?}: relative gap y1 {gy:e}, F_m {gf:e}");
            assert!(
                gy < 1e-13,
                "{load:?} {ic:?}: y1 differs by {gy:e} of its range"
            );
            assert!(
                gf < 1e-13,
                "{load:?} {ic:?}: F_m differs by {gf:e} of its range"
            );
        }
    }
}

/// Inputs of a batch: varied stiffness, torque, friction, speed (another step count), options,
/// and one invalid case.
struct BatchInputs {
    pair: PairParams,
    ops: Vec<OperatingParams>,
    sims: Vec<SimulationParams>,
    opts: Vec<ModelOptions>,
    stiffness: Vec<MeshStiffness>,
}

fn batch_inputs() -> BatchInputs {
    let mesh = paper_mesh();
    let healthy = Arc::new(healthy_like(&mesh, 1.0));
    let mut stiffness = vec![MeshStiffness {
        mesh: mesh.clone(),
        pairs: vec![healthy.clone(); 25],
    }];
    for (tooth, scale) in [(0, 0.7), (3, 0.85), (11, 0.95), (24, 0.6), (7, 0.9)] {
        let mut pairs = vec![healthy.clone(); 25];
        pairs[tooth] = Arc::new(healthy_like(&mesh, scale));
        stiffness.push(MeshStiffness {
            mesh: mesh.clone(),
            pairs,
        });
    }
    stiffness.push(cracked_stiffness());
    let count = 11;
    let ops = (0..count)
        .map(|i| {
            let mut op = paper_op();
            op.input_torque = 50.0 + 7.0 * i as f64;
            op.load_torque = op.input_torque * 2.0;
            op.friction_coefficient = 0.02 * (i % 4) as f64;
            if i == 9 {
                op.shaft_frequency = 50.0; // 8000 samples per revolution: another lane group
            }
            if i == 4 {
                op.mesh_damping = -1.0; // invalid: an error in its slot
            }
            op
        })
        .collect();
    let sims = (0..count)
        .map(|i| SimulationParams {
            phase_offset: if i % 2 == 0 { 0.0 } else { 0.37 },
            ..paper_sim()
        })
        .collect();
    let opts = (0..count)
        .map(|i| {
            let load = if i % 3 == 2 {
                FrictionLoad::Dynamic
            } else {
                FrictionLoad::Static
            };
            let ic = if i % 5 == 1 {
                InitialConditions::Static
            } else {
                InitialConditions::Zero
            };
            options(load, ic)
        })
        .collect();
    BatchInputs {
        pair: paper_pair(),
        ops,
        sims,
        opts,
        stiffness,
    }
}

impl BatchInputs {
    fn cases(&self) -> Vec<Case<'_>> {
        (0..self.ops.len())
            .map(|i| Case {
                pair: &self.pair,
                op: &self.ops[i],
                sim: &self.sims[i],
                opts: &self.opts[i],
                stiffness: &self.stiffness[i % self.stiffness.len()],
            })
            .collect()
    }
}

#[test]
fn a_batch_gives_exactly_the_single_case_results() {
    let inputs = batch_inputs();
    let cases = inputs.cases();
    let batch = simulate_batch(&cases);
    assert_eq!(batch.len(), cases.len());
    for (i, (c, b)) in cases.iter().zip(&batch).enumerate() {
        let single = simulate(c.pair, c.op, c.sim, c.opts, c.stiffness);
        assert!(single == *b, "case {i} differs from its single-case run");
    }
    assert!(batch[4].is_err() && batch.iter().filter(|r| r.is_ok()).count() == 10);
    assert_eq!(batch[9].as_ref().unwrap().samples_per_revolution, 8000);
    // lane order does not matter
    let reversed: Vec<Case<'_>> = cases.iter().rev().copied().collect();
    let back: Vec<_> = simulate_batch(&reversed).into_iter().rev().collect();
    assert!(back == batch);
    assert!(simulate_batch(&[]).is_empty());
}

#[test]
fn the_portable_lane_kernel_equals_the_dispatched_one() {
    let inputs = batch_inputs();
    let cases = inputs.cases();
    for group in [[0, 1, 3, 6, 7, 10], [2, 5, 8, 2, 5, 8]] {
        let p: Vec<Prepared> = group
            .iter()
            .map(|&i| Prepared::new(&cases[i], &mut Vec::new()).unwrap())
            .collect();
        let lanes: [&Prepared; LANES] = std::array::from_fn(|l| &p[l.min(p.len() - 1)]);
        let fastest = run_lanes(&lanes, LanePath::Fastest);
        assert!(
            fastest == run_lanes(&lanes, LanePath::Portable),
            "{group:?}"
        );
    }
}

#[test]
fn the_portable_single_kernel_equals_the_dispatched_one() {
    let inputs = batch_inputs();
    for (i, case) in inputs.cases().iter().enumerate() {
        let fastest = super::simulate_case(case, LanePath::Fastest);
        assert!(
            fastest == super::simulate_case(case, LanePath::Portable),
            "case {i}"
        );
    }
}
