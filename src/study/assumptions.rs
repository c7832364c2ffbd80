//! The modelling choices the paper leaves open, as every experiment's report section states
//! them (field, value, meaning).

use crate::experiment::Experiment;
use crate::format;
use crate::params::{
    AngleRatio, CrackModel, CrackOrientation, Elasticity, FrictionLoad, InitialConditions,
    ModelOptions, PairParams, RootAngle, RootFillet, StiffnessMethod, UncutSections,
};
use crate::results::Assumption;
use crate::units;

/// The modelling choices the paper leaves open (decisions, docs/model.md §7), as stated in every
/// experiment's report section.
pub(super) fn assumptions(exp: &Experiment) -> Vec<Assumption> {
    let mut out = crack_and_stiffness(&exp.pair, &exp.model);
    out.extend(dynamics_and_signals(exp, &exp.model));
    // Shown where it is not the default, so that the shared appendix rows stay shared.
    if exp.model.stiffness_method == StiffnessMethod::FiniteElement {
        out.push(a(
            "model.stiffness_method",
            "finite_element",
            "Single-tooth stiffness of the chain as the paper took it: 2-D finite-element K_i = F/δ_i (centre-line deflection) at AR = i/8, sixth-degree fit of K_i/K_max against AR, Hertz added as a constant; pinion and gear both by FE (docs/model.md §3.5).",
        ));
    }
    // a sweep's own pair and model: the rows that differ from the experiment's
    for (i, sw) in exp.sweeps.iter().enumerate() {
        let Some(p) = &sw.params else { continue };
        let mut own = crack_and_stiffness(&p.pair, &p.model);
        own.extend(dynamics_and_signals(exp, &p.model));
        for row in own {
            if !out
                .iter()
                .any(|r| (&r.field, &r.value, &r.meaning) == (&row.field, &row.value, &row.meaning))
            {
                out.push(Assumption {
                    field: format!("sweeps[{i}].{}", row.field),
                    ..row
                });
            }
        }
    }
    out
}

fn a(field: &str, value: &str, meaning: &str) -> Assumption {
    Assumption {
        field: field.into(),
        value: value.into(),
        meaning: meaning.into(),
    }
}

/// Crack, tooth and stiffness choices (docs/model.md §1–§3).
fn crack_and_stiffness(pair: &PairParams, m: &ModelOptions) -> Vec<Assumption> {
    vec![
        a(
            "model.crack_model",
            match m.crack_model {
                CrackModel::Parallel => "parallel",
                CrackModel::Oblique => "oblique",
            },
            match m.crack_model {
                CrackModel::Parallel => {
                    "Model A: material beyond the line through the crack tip parallel to the centre line carries no load (Tian, Wu et al., Chen & Shao; docs/model.md §3.2)."
                }
                CrackModel::Oblique => {
                    "Model B: the limiting line runs from the crack tip to the tooth tip (Ma et al. 2014; docs/model.md §3.2)."
                }
            },
        ),
        a(
            "model.crack_orientation",
            match m.crack_orientation {
                CrackOrientation::Downward => "downward",
                CrackOrientation::Upward => "upward",
            },
            "Direction of the first crack segment from the top of the root fillet towards the centre line (docs/model.md §3.1, N4).",
        ),
        a(
            "model.uncut_sections",
            match m.uncut_sections {
                UncutSections::Reduced => "reduced",
                UncutSections::Healthy => "healthy",
            },
            "Model A on sections below the crack's lowest point: reduced as written in docs/model.md §3.2, or kept healthy (docs/model.md N3).",
        ),
        a(
            "model.elasticity",
            match m.elasticity {
                Elasticity::PlaneStress => "plane_stress",
                Elasticity::PlaneStrain => "plane_strain",
            },
            "E for bending, axial and fillet-foundation energy; plane strain uses E/(1−ν²) (docs/model.md §2.6, P19).",
        ),
        a(
            "model.root_angle",
            match m.root_angle {
                RootAngle::Geometric => "geometric",
                RootAngle::RackCutter => "rack_cutter",
            },
            "Root half angle θ_f of the Sainsot fillet-foundation term: from the circular-fillet geometry, or the rack-cutter formula (docs/model.md §2.4, N12).",
        ),
        a(
            "model.root_fillet",
            match pair.root_fillet {
                RootFillet::Circular => "circular",
                RootFillet::RackGenerated => "rack_generated",
            },
            &match pair.root_fillet {
                RootFillet::Circular => format!(
                    "Circular root fillet of radius ρ_f (the paper's assumption): on a radial flank below the base circle while r_t < r_b (up to Z = {} here), else tangent to the involute itself (docs/model.md §1.2).",
                    crate::geometry::max_teeth_with_radial_flank(
                        pair.module,
                        pair.pressure_angle,
                        pair.addendum_coefficient + pair.clearance_coefficient,
                        pair.pinion.profile_shift,
                        pair.pinion.fillet_radius
                    )
                    .map_or("—".to_string(), |z| z.to_string())
                ),
                RootFillet::RackGenerated => format!(
                    "Trochoid fillet cut by a rack of tip radius {} m, with undercut where it occurs (docs/model.md §1.2).",
                    format::num(pair.rack_tip_radius_coefficient)
                ),
            },
        ),
    ]
}

/// Dynamics, simulation and signal choices (docs/model.md §4).
fn dynamics_and_signals(exp: &Experiment, m: &ModelOptions) -> Vec<Assumption> {
    vec![
        a(
            "model.friction_load",
            match m.friction_load {
                FrictionLoad::Static => "static",
                FrictionLoad::Dynamic => "dynamic",
            },
            "Friction force μ·LSR·F_N with the static normal load (paper eq. (8)), or with the dynamic mesh force (docs/model.md §4.3, P2).",
        ),
        a(
            "model.angle_ratio",
            match m.angle_ratio {
                AngleRatio::Roll => "roll",
                AngleRatio::Polar => "polar",
            },
            "Angle of the stiffness-ratio curve of Fig. 11: roll angle α1 + α2, or polar angle of the load point (docs/model.md §2.8).",
        ),
        a(
            "model.initial_conditions",
            match m.initial_conditions {
                InitialConditions::Zero => "zero",
                InitialConditions::Static => "static",
            },
            "Start of the integration; the first revolution is discarded either way (docs/model.md §4.7).",
        ),
        a(
            "fixed",
            "—",
            "Potential-energy stiffness instead of the paper's SolidWorks FE study (unless the experiment sets the finite-element stiffness method); Hertz stiffness πEL/(4(1−ν²)); gear tooth stiffness from the same model, healthy (P16); crack on the loaded flank of the driving pinion, uniform through the face width (docs/model.md §3.1); scenarios 1 and 3 crack teeth #1, #3, #5, … (docs/model.md §3.4); excitation at the nominal pinion angle (P11); eq. (18) with −F_m and eq. (20) with I2 (P1); linear mesh law without separation (P13); CF = Peak/RMS (P5), CF_std reported too; natural logarithm in Talaf and Thikat, Peak in metres (P7, N11).",
        ),
        a(
            "simulation.seed",
            &exp.simulation.seed.to_string(),
            "Noise: ChaCha20 keyed by the seed; stream = key·2³² + realisation with key = sweep·2¹⁶ + case; realisation 0 is added to the case's signal, 1 to the healthy signal its residual subtracts (docs/model.md §4.8).",
        ),
        a(
            "simulation.snr_db",
            &format::num(exp.simulation.snr_db),
            "White Gaussian noise at this SNR relative to the AC power of each clean signal (docs/model.md §4.8).",
        ),
        a(
            "simulation.sample_rate_hz",
            &format::num(exp.simulation.sample_rate),
            &format!(
                "Fixed-step RK4 at the sample rate over {} revolutions, keeping the last {} (docs/model.md §4.7).",
                exp.simulation.revolutions, exp.simulation.kept_revolutions
            ),
        ),
        a(
            "crack_path.path_length_mm",
            &format::num(units::to_mm(exp.crack_path.path_length)),
            "CL = CLP × PL, the Table 2 convention (docs/model.md P21).",
        ),
    ]
}
