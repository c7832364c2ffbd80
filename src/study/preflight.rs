//! Checks of an experiment against the validity of the physical models (pair geometry, contact
//! step count, crack model, sampling), run after loading and before any computation, so that
//! `check` catches them. Every error is located at the field that asks for the invalid case.

use super::needs::Needs;
use super::pairs::Pairs;
use crate::experiment::{Experiment, InputError};
use crate::format;
use crate::geometry::MeshGeometry;
use crate::params::CrackState;
use crate::stiffness::{PairTableCache, StiffnessModel};
use crate::units;

/// Every configuration's pair must be a valid pair (docs/model.md §0.2, §1.3): one message
/// naming the violated condition, located at the field that sets it (the experiment's
/// `gear_pair` or a sweep's).
pub fn pairs(exp: &Experiment, pairs: &Pairs) -> Result<Vec<MeshGeometry>, InputError> {
    (0..pairs.len()).map(|k| pair(exp, pairs, k)).collect()
}

fn pair(exp: &Experiment, pairs: &Pairs, k: usize) -> Result<MeshGeometry, InputError> {
    let p = pairs.pair(exp, k);
    let at = pairs.field(k, "gear_pair");
    let who = pairs.prefix(exp, k);
    MeshGeometry::new(p, pairs.model(exp, k).root_angle).map_err(|e| {
        let msg = e.to_string();
        let gear = if msg.starts_with("pinion") {
            Some(format!("{at}.pinion"))
        } else if msg.starts_with("gear:") {
            Some(format!("{at}.gear"))
        } else {
            None
        };
        let (field, hint) = match gear {
            Some(g) if msg.contains("too few") => (
                format!("{g}.teeth"),
                "more teeth, a positive profile_shift_coefficient, or model.root_fillet: rack_generated (which models the undercut)".to_string(),
            ),
            Some(g) if msg.contains("pointed") || msg.contains("profile shift") => (
                format!("{g}.profile_shift_coefficient"),
                "a smaller profile shift keeps the tip thicker than 0.2 m".to_string(),
            ),
            Some(g) if msg.contains("fillet") && p.root_fillet == crate::params::RootFillet::Circular => (
                format!("{g}.fillet_radius_mm"),
                "the fillet must fit between neighbouring teeth (its foot within 180°/Z of the centre line)".to_string(),
            ),
            Some(g) if msg.contains("rack tip") => (
                format!("{at}.rack_tip_radius_coefficient"),
                format!("the ISO 53 rack has 0.38; {g} is the gear concerned"),
            ),
            Some(g) if msg.contains("bore") => (
                format!("{g}.backup_ratio"),
                "r_int = r_f − m_B h_t must lie between 0 and r_f".to_string(),
            ),
            Some(g) => (g, "docs/model.md §8 lists the limits".to_string()),
            None => (
                at.clone(),
                "interference and a contact ratio outside [1, 2) are refused; docs/model.md §1.3, §8".to_string(),
            ),
        };
        exp.error(&field, format!("experiment `{}`: {who}{e}", exp.id), Some(hint))
    })
}

/// Validity flags of what the experiment computes, as warning sentences (docs/model.md §8): the
/// Sainsot fit range where stiffness is computed, the contact ratio always; a sweep's own pair's
/// flags name the sweep.
pub fn warnings(
    exp: &Experiment,
    pairs: &Pairs,
    meshes: &[MeshGeometry],
    needs: &Needs,
) -> Vec<String> {
    let mut out = Vec::new();
    for (k, mesh) in meshes.iter().enumerate() {
        let v = crate::stiffness::PairValidity::of(mesh);
        let mut own = if needs.stiffness {
            v.foundation_warnings()
        } else {
            Vec::new()
        };
        own.extend(v.contact_warnings());
        let who = pairs.prefix(exp, k);
        out.extend(own.into_iter().map(|w| format!("{who}{w}")));
    }
    out
}

/// Every model-validity condition of what the experiment asks for, for every configuration.
pub fn models(
    exp: &Experiment,
    pairs: &Pairs,
    meshes: &[MeshGeometry],
    needs: &Needs,
) -> Result<(), InputError> {
    contact_steps(exp, pairs, meshes, needs)?;
    if !needs.stiffness {
        return Ok(());
    }
    if needs.dynamics {
        simulation_budget(exp, needs)?;
    }
    for (k, mesh) in meshes.iter().enumerate() {
        let p = pairs.pair(exp, k);
        let model = StiffnessModel::new(p, &exp.crack_path, pairs.model(exp, k)).map_err(|e| {
            exp.error(
                &pairs.field(k, "gear_pair"),
                format!(
                    "experiment `{}`, {}pair {}/{}: {e}",
                    exp.id,
                    pairs.prefix(exp, k),
                    p.pinion.teeth,
                    p.gear.teeth
                ),
                Some("docs/model.md §8 lists the validity limits of the stiffness model".into()),
            )
        })?;
        cracks(exp, pairs, k, &model, needs)?;
        if needs.dynamics {
            sampling(exp, pairs, k, mesh, &model)?;
        }
    }
    Ok(())
}

/// The most samples of the full signals one experiment holds (the cases its figures draw ×
/// kept record): about 50 bytes of signals and spectra per sample, so ≈ 0.5 GB
/// (docs/experiments.md, "Limits"). Every other case is reduced to its summary as soon as it
/// is analysed.
pub const MAX_SIMULATED_SAMPLES: f64 = 1e7;

/// The signals of the cases a figure draws are held until the figures are built: their total
/// is bounded (each case's record at its own operating point).
fn simulation_budget(exp: &Experiment, needs: &Needs) -> Result<(), InputError> {
    let kept_cases: std::collections::HashSet<(usize, usize)> = needs
        .kept
        .iter()
        .flat_map(|k| {
            let all = 0..exp.sweeps.get(k.sweep).map_or(0, |s| s.cases.len());
            let cases: Vec<usize> = match k.case {
                Some(c) => vec![c],
                None => all.collect(),
            };
            cases.into_iter().map(move |c| (k.sweep, c))
        })
        .collect();
    let held = kept_cases.len();
    let kept_of = |s: &crate::params::SimulationParams, f: f64| {
        (s.sample_rate / f).round() * f64::from(s.kept_revolutions)
    };
    let kept = kept_of(&exp.simulation, exp.operating.shaft_frequency);
    let total: f64 = kept_cases
        .iter()
        .filter(|&&(sw, c)| exp.sweeps.get(sw).is_some_and(|s| c < s.cases.len()))
        .map(|&(sw, c)| {
            kept_of(
                exp.simulation_of(sw, c),
                exp.operating_of(sw, c).shaft_frequency,
            )
        })
        .sum();
    if total > MAX_SIMULATED_SAMPLES {
        return Err(exp.error(
            "outputs",
            format!(
                "experiment `{}`: the figures draw the full signals of {held} cases × {} kept samples each, more than the {MAX_SIMULATED_SAMPLES:e} samples one experiment may hold",
                exp.id,
                if total == held as f64 * kept {
                    kept.to_string()
                } else {
                    format!("{} on average", (total / held as f64).round())
                }
            ),
            Some("draw fewer cases (time_signal, spectrum, condition_trend, noise_sensitivity), use fewer kept_revolutions or a lower sample_rate_hz, or split the study into several experiments".into()),
        ));
    }
    Ok(())
}

/// The angle step of the contact analysis must keep the counting error under 0.2 %
/// (docs/model.md N10).
fn contact_steps(
    exp: &Experiment,
    pairs: &Pairs,
    meshes: &[MeshGeometry],
    needs: &Needs,
) -> Result<(), InputError> {
    for (field, sweep, steps) in &needs.contacts {
        let k = pairs.at(*sweep);
        let zp = pairs.pair(exp, k).pinion.teeth;
        let cr = meshes[k].contact_ratio();
        let need = crate::contact::minimum_steps(zp, cr);
        if (*steps as usize) < need {
            return Err(exp.error(
                field,
                format!(
                    "experiment `{}`: {steps} steps per revolution (step {}°) allow a counting error of up to {} % of the contact ratio, above the paper's 0.2 % bound",
                    exp.id,
                    format::sig(360.0 / *steps as f64, 3),
                    format::sig(
                        100.0 * crate::contact::relative_error_bound(zp, cr, *steps as usize),
                        3
                    )
                ),
                Some(format!(
                    "use at least {need} steps (a step of at most {}°): the error of the mean is at most Z_p/N = {zp}/N (docs/model.md N10)",
                    format::sig(360.0 / need as f64, 3)
                )),
            ));
        }
    }
    Ok(())
}

/// Every crack length the experiment asks configuration `k`'s stiffness model for must lie
/// inside the crack model's validity (docs/model.md P12).
fn cracks(
    exp: &Experiment,
    pairs: &Pairs,
    k: usize,
    model: &StiffnessModel,
    needs: &Needs,
) -> Result<(), InputError> {
    let mut asks: Vec<(String, f64)> = Vec::new();
    for (i, s) in exp.sweeps.iter().enumerate() {
        if pairs.of_sweep[i] != k {
            continue;
        }
        for c in &s.cases {
            for &q in c.cracks.lengths.iter().filter(|&&q| q > 0.0) {
                asks.push((format!("sweeps[{i}]"), q));
            }
        }
    }
    asks.extend(
        needs
            .cracks
            .iter()
            .filter(|(_, sweep, _)| pairs.at(*sweep) == k)
            .map(|(f, _, q)| (f.clone(), *q)),
    );
    for (field, q) in asks {
        let v = model
            .crack_validity(q)
            .map_err(|e| exp.error(&field, format!("experiment `{}`: {e}", exp.id), None))?;
        if let Some(reason) = v.refused {
            return Err(exp.error(
                &field,
                format!(
                    "experiment `{}`: crack of {} mm (CLP {} %) is outside the validity of the {:?} crack model: {reason}",
                    exp.id,
                    format::num(units::to_mm(q)),
                    format::num(v.clp),
                    pairs.model(exp, k).crack_model
                ),
                Some("use a shorter crack, or `model.crack_model: oblique`".into()),
            ));
        }
    }
    Ok(())
}

/// RK4 at the sample rate must resolve the stiffest state, the healthy pair, at every operating
/// point of configuration `k`.
fn sampling(
    exp: &Experiment,
    pairs: &Pairs,
    k: usize,
    mesh: &MeshGeometry,
    model: &StiffnessModel,
) -> Result<(), InputError> {
    let pair = pairs.pair(exp, k);
    let table = model
        .mesh_stiffness(
            &CrackState::healthy(pair.pinion.teeth),
            exp.simulation.stiffness_grid_points,
            &mut PairTableCache::new(),
        )
        .map_err(|e| {
            exp.error(
                &pairs.field(k, "gear_pair"),
                format!("experiment `{}`: {}{e}", exp.id, pairs.prefix(exp, k)),
                None,
            )
        })?;
    let kmax = (0..3600)
        .map(|i| table.total(2.0 * std::f64::consts::PI * i as f64 / 3600.0))
        .fold(0.0, f64::max);
    // the experiment's operating point, then each grid case's own (once per parameter set)
    let mut points: Vec<(Option<(usize, usize)>, &crate::experiment::CaseParams)> = Vec::new();
    for (i, sw) in exp.sweeps.iter().enumerate() {
        if pairs.of_sweep[i] != k {
            continue;
        }
        for (c, case) in sw.cases.iter().enumerate() {
            if let Some(p) = &case.params
                && !points.iter().any(|(_, q)| std::ptr::eq(*q, &**p))
            {
                points.push((Some((i, c)), p));
            }
        }
    }
    let own = crate::experiment::CaseParams {
        operating: pairs.operating(exp, k).clone(),
        simulation: exp.simulation.clone(),
    };
    points.insert(0, (None, &own));
    let who = pairs.prefix(exp, k);
    for (at, p) in points {
        crate::dynamics::check_sampling(pair, &p.operating, &p.simulation, mesh, kmax)
            .map_err(|e| match (&e, at) {
                (crate::dynamics::DynamicsError::Parameter { field, reason }, None) => exp.error(
                    field,
                    format!("experiment `{}`: {who}{reason}", exp.id),
                    Some(format!(
                        "RK4 at the sample rate must resolve the stiffest healthy mesh; keep sample_rate_hz a whole multiple of the shaft frequency ({} Hz)",
                        exp.operating.shaft_frequency
                    )),
                ),
                (crate::dynamics::DynamicsError::Parameter { field, reason }, Some((i, c))) => {
                    exp.error(
                        &format!("sweeps[{i}]"),
                        format!(
                            "experiment `{}`, sweep `{}`, case {c} ({}): `{field}`: {reason}",
                            exp.id, exp.sweeps[i].id, exp.sweeps[i].cases[c].label
                        ),
                        Some(
                            "RK4 at the sample rate must resolve the stiffest healthy mesh at every operating point of the grid".into(),
                        ),
                    )
                }
                (other, _) => {
                    exp.error("simulation", format!("experiment `{}`: {other}", exp.id), None)
                }
            })?;
    }
    Ok(())
}
