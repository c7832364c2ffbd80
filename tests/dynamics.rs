//! Invariants of the six-DOF dynamics through the public API (docs/model.md §4).

use gearcrack::dynamics::{
    ContactFrame, DynamicsError, ModeKind, Response, check_sampling, friction, moment_arms,
    natural_frequencies, simulate, sliding_sign,
};
use gearcrack::geometry::MeshGeometry;
use gearcrack::params::*;
use gearcrack::stiffness::{MeshStiffness, PairContact, PairStiffnessTable};
use std::sync::Arc;

/// The paper's parameters, from `experiments/base/paper.yaml`.
fn paper_pair() -> PairParams {
    gearcrack::experiment::paper().pair
}

fn paper_op() -> OperatingParams {
    gearcrack::experiment::paper().operating
}

fn paper_sim(phase_offset: f64) -> SimulationParams {
    SimulationParams {
        phase_offset,
        ..gearcrack::experiment::paper().simulation
    }
}

fn options(friction_load: FrictionLoad, initial_conditions: InitialConditions) -> ModelOptions {
    ModelOptions {
        friction_load,
        initial_conditions,
        ..gearcrack::experiment::paper().model
    }
}

fn default_options() -> ModelOptions {
    options(FrictionLoad::Static, InitialConditions::Zero)
}

fn mesh() -> MeshGeometry {
    MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap()
}

/// Smooth k_pair(s): parabolas through the healthy values of docs/model.md §2.7 (1.633e8 at A, 2.375e8
/// at P, 1.615e8 at B), scaled.
fn healthy_like(mesh: &MeshGeometry, scale: f64) -> Arc<PairStiffnessTable> {
    let (sa, sb, sp) = (mesh.s_a, mesh.s_b, mesh.s_p);
    Arc::new(PairStiffnessTable::tabulate(sa, sb, 801, move |s| {
        let (end, k_end) = if s < sp { (sa, 1.633e8) } else { (sb, 1.615e8) };
        scale * (k_end + (2.375e8 - k_end) * (1.0 - ((s - sp) / (end - sp)).powi(2)))
    }))
}

/// Several teeth weakened by different amounts: the excitation has period 2π only.
fn cracked_stiffness() -> MeshStiffness {
    let mesh = mesh();
    let mut pairs = vec![healthy_like(&mesh, 1.0); 25];
    for (n, scale) in [(0, 0.7), (1, 0.85), (6, 0.8), (13, 0.93)] {
        pairs[n] = healthy_like(&mesh, scale);
    }
    MeshStiffness { mesh, pairs }
}

fn constant_stiffness(k: f64) -> MeshStiffness {
    let mesh = mesh();
    let t = Arc::new(PairStiffnessTable::tabulate(mesh.s_a, mesh.s_b, 2, |_| k));
    MeshStiffness {
        mesh,
        pairs: vec![t; 25],
    }
}

fn peak_to_peak(x: &[f64]) -> f64 {
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

fn run(
    op: &OperatingParams,
    sim: &SimulationParams,
    opts: &ModelOptions,
    k: &MeshStiffness,
) -> Response {
    simulate(&paper_pair(), op, sim, opts, k).unwrap()
}

#[test]
fn revolutions_two_and_three_agree() {
    let stiffness = cracked_stiffness();
    for offset in [0.0, 0.37] {
        for load in [FrictionLoad::Static, FrictionLoad::Dynamic] {
            for ic in [InitialConditions::Zero, InitialConditions::Static] {
                let r = run(
                    &paper_op(),
                    &paper_sim(offset),
                    &options(load, ic),
                    &stiffness,
                );
                let n = r.samples_per_revolution;
                assert_eq!(n, 10_000);
                assert_eq!(r.y1.len(), 20_000);
                assert_eq!(r.mesh_force.len(), 20_000);
                let pp = peak_to_peak(&r.y1);
                let diff = (0..n)
                    .map(|k| (r.y1[k] - r.y1[k + n]).abs())
                    .fold(0.0, f64::max);
                assert!(
                    diff <= 1e-12 * pp,
                    "offset {offset}, {load:?}, {ic:?}: max |Δy1| = {diff:e} m, p-p = {pp:e} m"
                );
                assert!(pp > 1e-7, "the cracked teeth must show: p-p = {pp:e} m");
            }
        }
    }
}

#[test]
fn the_mean_deflection_is_the_static_deflection() {
    // Without friction the periodic response balances on average: mean F_m = F_N (q-equation)
    // and mean y1 = mean F_m / K_B = F_N/K_B = 3.24 µm (docs/model.md §4.4), whatever K_T(φ) does.
    // (Constant K_T, where y1 itself settles at F_N/K_B, is a unit test: a K_T that is
    // constant across the single/double-contact switch cannot be built from pair tables.)
    let mut op = paper_op();
    op.friction_coefficient = 0.0;
    let r = run(
        &op,
        &paper_sim(0.37),
        &default_options(),
        &cracked_stiffness(),
    );
    let f_n = 50.0 / (25e-3 * 20f64.to_radians().cos());
    let want = f_n / 6.56e8;
    assert!((want - 3.2445e-6).abs() < 1e-10);
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let y_mean = mean(&r.y1);
    let f_mean = mean(&r.mesh_force);
    assert!(
        (y_mean - want).abs() <= 1e-6 * want,
        "mean y1 = {y_mean:e}, want {want:e}"
    );
    // F_m jumps with K_T (≈ 1.2 kN, 50 times a revolution) between samples: its sample mean
    // is a rectangle rule, accurate to O(Δt) ≈ 50 · 1.2 kN / (2 · 10 000) ≈ 3 N, not to O(Δt⁴).
    assert!(
        (f_mean - f_n).abs() <= 2e-3 * f_n,
        "mean F_m = {f_mean}, want {f_n}"
    );
    assert!(peak_to_peak(&r.y1) > 0.1 * want, "the response must vary");
}

#[test]
fn identical_inputs_give_bit_identical_output_also_in_parallel() {
    let stiffness = cracked_stiffness();
    let (pair, op, sim, opts) = (paper_pair(), paper_op(), paper_sim(0.37), default_options());
    let go = || simulate(&pair, &op, &sim, &opts, &stiffness).unwrap();
    let (a, b) = rayon::join(go, go);
    let c = go();
    for other in [&b, &c] {
        assert_eq!(a.y1.len(), other.y1.len());
        assert!(
            a.y1.iter()
                .zip(&other.y1)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
        assert!(
            a.mesh_force
                .iter()
                .zip(&other.mesh_force)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
    }
}

#[test]
fn response_summary_matches_the_record() {
    let mesh = mesh();
    // one badly weakened tooth: a large dynamic mesh-force swing
    let mut pairs = vec![healthy_like(&mesh, 1.0); 25];
    pairs[3] = healthy_like(&mesh, 0.25);
    let stiffness = MeshStiffness { mesh, pairs };
    let r = run(
        &paper_op(),
        &paper_sim(0.37),
        &default_options(),
        &stiffness,
    );
    let min = r.mesh_force.iter().copied().fold(f64::INFINITY, f64::min);
    let max = r
        .mesh_force
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!((r.mesh_force_min, r.mesh_force_max), (min, max));
    assert_eq!(r.contact_loss, min < 0.0);
    assert_eq!(r.sample_rate, 400e3);
    // the mean mesh force carries the static load F_N = 2128 N (the friction moments shift it
    // slightly)
    let mean = r.mesh_force.iter().sum::<f64>() / r.mesh_force.len() as f64;
    assert!((mean - 2128.4).abs() < 0.05 * 2128.4, "mean F_m = {mean}");
    // the mean of y1 is the static deflection, not removed here (docs/model.md §4.8)
    let y_mean = r.y1.iter().sum::<f64>() / r.y1.len() as f64;
    assert!((y_mean - mean / 6.56e8).abs() < 1e-3 * y_mean);
}

#[test]
fn dynamic_friction_load_is_a_small_variant() {
    let stiffness = cracked_stiffness();
    let s = run(
        &paper_op(),
        &paper_sim(0.37),
        &default_options(),
        &stiffness,
    );
    let d = run(
        &paper_op(),
        &paper_sim(0.37),
        &options(FrictionLoad::Dynamic, InitialConditions::Zero),
        &stiffness,
    );
    let pp = peak_to_peak(&s.y1);
    let diff =
        s.y1.iter()
            .zip(&d.y1)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
    assert!(
        diff > 0.0 && diff < 0.1 * pp,
        "max |Δy1| = {diff:e}, p-p = {pp:e}"
    );
}

#[test]
fn moment_arms_are_the_distances_along_the_line_of_action() {
    let m = mesh();
    for i in 0..=500 {
        let s = m.s_a + (m.s_b - m.s_a) * i as f64 / 500.0;
        let (a1, a2) = moment_arms(&m, s);
        assert!((a1 - s).abs() <= 1e-12 * s, "{a1} vs {s}");
        assert!((a2 - (m.l_fi - s)).abs() <= 1e-12 * (m.l_fi - s));
    }
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

#[test]
fn friction_dissipates_and_points_away_from_the_pitch_point_on_the_driver() {
    let m = mesh();
    let frame = ContactFrame::new(&m);
    let (mu, f_n) = (0.06, 2128.36);
    let omega1 = 2.0 * std::f64::consts::PI * 40.0;
    let omega2 = omega1 * m.pinion.base_radius / m.gear.base_radius;
    // In this frame the pinion turns clockwise (−ẑ) and the gear counter-clockwise: both move
    // the contact point from F towards I.
    let sliding = |s: f64| {
        let c = frame.contact_point(s);
        let r1 = [c[0] - frame.o1[0], c[1] - frame.o1[1]];
        let r2 = [c[0] - frame.o2[0], c[1] - frame.o2[1]];
        // v = ω × r with ω = ∓Ω ẑ: ẑ × (a, b) = (−b, a)
        let v1 = [omega1 * r1[1], -omega1 * r1[0]];
        let v2 = [-omega2 * r2[1], omega2 * r2[0]];
        v1[0] - v2[0]
    };
    let stiffness = cracked_stiffness();
    let mut checked = 0;
    let mut check = |contacts: &[PairContact]| {
        let fr = friction(&m, mu, f_n, contacts);
        // friction power at the nominal speeds (docs/model.md N6)
        let power = fr.m1 * omega1 + fr.m2 * omega2;
        assert!(power <= 1e-9, "power {power} W at {contacts:?}");
        for c in contacts {
            let single = friction(&m, mu, f_n, &[PairContact { k: 1.0, ..*c }]);
            let point = frame.contact_point(c.s);
            let to_o1 = [point[0] - frame.o1[0], point[1] - frame.o1[1]];
            let radius = (to_o1[0].powi(2) + to_o1[1].powi(2)).sqrt();
            // Coulomb: the force on the pinion opposes its sliding relative to the gear
            let v = sliding(c.s);
            assert!(
                single.f1 * v <= 0.0,
                "s = {}: F1 {} vs v_rel {v}",
                c.s,
                single.f1
            );
            // away from the pitch point: radially inwards below the pitch circle, outwards above
            let radial = (to_o1[0] * single.f1) / radius;
            let side = radius - m.pinion.pitch_radius;
            assert!(
                radial * side >= 0.0,
                "s = {}: radial {radial}, side {side}",
                c.s
            );
            // the moments are the cross products of the force (F1, 0) at the contact point,
            // in θ1 = −ẑ and θ2 = +ẑ senses
            let to_o2 = [point[0] - frame.o2[0], point[1] - frame.o2[1]];
            let m1 = -cross(to_o1, [single.f1, 0.0]);
            let m2 = cross(to_o2, [single.f2, 0.0]);
            assert!((single.m1 - m1).abs() <= 1e-12 * m1.abs().max(1e-9));
            assert!((single.m2 - m2).abs() <= 1e-12 * m2.abs().max(1e-9));
            assert_eq!(single.f2, -single.f1);
            assert!((single.f1.abs() - mu * f_n * sliding_sign(&m, c.s).abs()).abs() < 1e-12);
        }
        checked += 1;
    };
    // every single-contact position along the line of action
    for i in 0..=2000 {
        let s = m.s_a + (m.s_b - m.s_a) * i as f64 / 2000.0;
        check(&[PairContact {
            tooth: 0,
            s,
            k: 2e8,
        }]);
    }
    // every contact configuration of a revolution, with load sharing
    for i in 0..10_000 {
        let (c, n) = stiffness.contacts(2.0 * std::f64::consts::PI * i as f64 / 10_000.0);
        check(&c[..n]);
    }
    assert_eq!(checked, 12_001);
}

#[test]
fn natural_frequencies_and_sampling_of_the_paper_model() {
    let m = mesh();
    let modes = natural_frequencies(&paper_pair(), &paper_op(), &m, 3.44e8).unwrap();
    let kinds: Vec<_> = modes.iter().map(|md| md.kind).collect();
    use ModeKind::*;
    assert_eq!(
        kinds,
        [
            RigidBody,
            CoupledYTheta,
            GearX,
            CoupledYTheta,
            PinionX,
            CoupledYTheta
        ]
    );
    let mesh_mode = &modes[5];
    assert!((mesh_mode.damped_frequency_hz - 12398.0).abs() < 1.0);
    assert!((mesh_mode.damping_ratio.unwrap() - 0.025).abs() < 5e-4);
    // x modes: √(K_B/m) undamped
    let gear_x = (6.56e8f64 / 0.4439).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((modes[2].undamped_frequency_hz - gear_x).abs() < 1e-6 * gear_x);
    // 400 kHz resolves the highest mode at the maximum K_T (docs/model.md P14) ...
    check_sampling(&paper_pair(), &paper_op(), &paper_sim(0.0), &m, 4.13e8).unwrap();
    // ... 200 kHz does not: 13.4 kHz needs ≥ 268 kHz for 20 samples per period
    let mut sim = paper_sim(0.0);
    sim.sample_rate = 200e3;
    let err = check_sampling(&paper_pair(), &paper_op(), &sim, &m, 4.13e8).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("sample_rate_hz") && msg.contains("268"),
        "{msg}"
    );
    assert!(msg.contains("13400"), "{msg}");
}

/// The error of a simulation with modified inputs.
fn error_with(
    change_op: impl FnOnce(&mut OperatingParams),
    change_sim: impl FnOnce(&mut SimulationParams),
    change_pair: impl FnOnce(&mut PairParams),
) -> String {
    let (mut pair, mut op, mut sim) = (paper_pair(), paper_op(), paper_sim(0.37));
    change_op(&mut op);
    change_sim(&mut sim);
    change_pair(&mut pair);
    let err: DynamicsError = simulate(
        &pair,
        &op,
        &sim,
        &default_options(),
        &constant_stiffness(3.44e8),
    )
    .unwrap_err();
    err.to_string()
}

fn assert_names(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "{msg:?} should contain {p:?}");
    }
}

#[test]
fn invalid_inputs_are_rejected_with_named_parameters_and_bounds() {
    let none_op = |_: &mut OperatingParams| {};
    let none_sim = |_: &mut SimulationParams| {};
    let none_pair = |_: &mut PairParams| {};
    let msg = error_with(none_op, none_sim, |p| p.pinion.mass = 0.0);
    assert_names(&msg, &["pinion.mass_kg", "positive", "0 kg"]);
    let msg = error_with(none_op, none_sim, |p| p.gear.mass = -1.0);
    assert_names(&msg, &["gear.mass_kg", "-1 kg"]);
    let msg = error_with(none_op, none_sim, |p| p.gear.inertia = 0.0);
    assert_names(&msg, &["gear.inertia_kg_m2"]);
    let msg = error_with(none_op, none_sim, |p| p.pinion.inertia = f64::NAN);
    assert_names(&msg, &["pinion.inertia_kg_m2"]);
    let msg = error_with(|o| o.bearing_stiffness = 0.0, none_sim, none_pair);
    assert_names(&msg, &["bearing_stiffness_n_per_m", "0 N/m"]);
    let msg = error_with(|o| o.bearing_damping = -1.0, none_sim, none_pair);
    assert_names(&msg, &["bearing_damping_n_s_per_m", "-1 N s/m"]);
    let msg = error_with(|o| o.mesh_damping = -67.0, none_sim, none_pair);
    assert_names(&msg, &["mesh_damping_n_s_per_m", "-67"]);
    let msg = error_with(|o| o.friction_coefficient = -0.1, none_sim, none_pair);
    assert_names(&msg, &["friction_coefficient"]);
    let msg = error_with(|o| o.shaft_frequency = 0.0, none_sim, none_pair);
    assert_names(&msg, &["shaft_frequency_hz"]);
    let msg = error_with(|o| o.input_torque = -50.0, none_sim, none_pair);
    assert_names(&msg, &["operating.input_torque_nm", "drives"]);
    let msg = error_with(none_op, |s| s.sample_rate = 0.0, none_pair);
    assert_names(&msg, &["sample_rate_hz", "positive", "0 Hz"]);
    let msg = error_with(none_op, |s| s.sample_rate = -4e5, none_pair);
    assert_names(&msg, &["sample_rate_hz"]);
    let msg = error_with(none_op, |s| s.kept_revolutions = 3, none_pair);
    assert_names(&msg, &["kept_revolutions", "(3)", "`revolutions` (3)"]);
    let msg = error_with(none_op, |s| s.kept_revolutions = 0, none_pair);
    assert_names(&msg, &["kept_revolutions", "at least 1"]);
    let msg = error_with(none_op, |s| s.phase_offset = 1.0, none_pair);
    assert_names(&msg, &["phase_offset", "[0, 1)"]);
    // 400 010 Hz / 40 Hz = 10000.25 samples per revolution
    let msg = error_with(none_op, |s| s.sample_rate = 400_010.0, none_pair);
    assert_names(
        &msg,
        &[
            "sample_rate_hz",
            "shaft_frequency_hz",
            "10000.25",
            "integer",
        ],
    );
    // too few samples per period of the mesh mode (K_T = 2 × 3.44e8 here)
    let msg = error_with(none_op, |s| s.sample_rate = 200e3, none_pair);
    assert_names(
        &msg,
        &["sample_rate_hz", "samples per period", "at least 20"],
    );
    // an overdamped mesh: RK4 is unstable although the oscillation frequencies are low
    let msg = error_with(|o| o.mesh_damping = 1e6, none_sim, none_pair);
    assert_names(&msg, &["sample_rate_hz", "unstable", "stability limit"]);
}

#[test]
fn stiffness_that_does_not_fit_the_pair_is_rejected() {
    let rejection = |k: &MeshStiffness| {
        simulate(
            &paper_pair(),
            &paper_op(),
            &paper_sim(0.0),
            &default_options(),
            k,
        )
        .unwrap_err()
    };
    let mut k = constant_stiffness(3.44e8);
    k.pairs.pop();
    let err = rejection(&k);
    assert!(matches!(err, DynamicsError::Stiffness(_)), "{err}");
    assert!(
        err.to_string().contains("24 pair-stiffness tables for 25"),
        "{err}"
    );
    let mut k = constant_stiffness(3.44e8);
    k.pairs[5] = Arc::new(PairStiffnessTable {
        s_start: k.mesh.s_a,
        s_end: k.mesh.s_b,
        values: vec![1e8, -1.0],
    });
    let err = rejection(&k);
    assert!(err.to_string().contains("tooth 6"), "{err}");
}

#[test]
fn pinions_whose_teeth_do_not_divide_the_revolution_are_simulated_too() {
    // 400 040 Hz / 40 Hz = 10 001 samples per revolution: 2N is not a multiple of 25, the
    // excitation is evaluated at every half step; revolutions still repeat exactly.
    let mut sim = paper_sim(0.37);
    sim.sample_rate = 400_040.0;
    let r = run(&paper_op(), &sim, &default_options(), &cracked_stiffness());
    let n = r.samples_per_revolution;
    assert_eq!(n, 10_001);
    let pp = peak_to_peak(&r.y1);
    let diff = (0..n)
        .map(|k| (r.y1[k] - r.y1[k + n]).abs())
        .fold(0.0, f64::max);
    assert!(diff <= 1e-12 * pp, "{diff:e} vs p-p {pp:e}");
}
