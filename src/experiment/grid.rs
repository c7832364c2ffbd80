//! Parameter grids: sweeps whose cases vary operating, simulation and crack parameters, as a
//! cartesian product (`grid:`) or as zipped lists (`zip:`). Every case's operating and
//! simulation parameters pass the same checks as the experiment's own (`params.rs`), and each
//! case is referenced to the healthy case at its operating point.

use super::error::InputError;
use super::locator::{Locator, hint_names};
use super::params::{convert_operating, convert_simulation};
use super::raw::{RawAxis, RawOperating, RawParams, RawSimulation};
use super::types::{Axis, Case, CaseParams, MAX_ABS_X, MAX_CASES_PER_SWEEP};
use crate::params::{CrackState, PairParams};
use crate::scenarios::short_num;
use crate::units;
use std::collections::HashMap;
use std::sync::Arc;

/// A parameter a grid may vary: its YAML name, its axis label, and how a case label shows it
/// (`{}` is the value).
#[derive(Debug, Clone, Copy)]
pub struct GridParameter {
    pub name: &'static str,
    pub label: &'static str,
    pub short: &'static str,
}

const fn p(name: &'static str, label: &'static str, short: &'static str) -> GridParameter {
    GridParameter { name, label, short }
}

/// The CLP of the cracked tooth (%), and that tooth.
const CLP: &str = "crack.clp_percent";
const TOOTH: &str = "crack.tooth";
const INPUT_TORQUE: &str = "operating.input_torque_nm";
/// Whole-number seeds a grid may give: every one exact in an f64.
const MAX_SEED: f64 = 9_007_199_254_740_992.0;

/// Every parameter a grid may vary (docs/experiments.md, "Parameter grids").
pub const GRID_PARAMETERS: &[GridParameter] = &[
    p(INPUT_TORQUE, "Input torque (N m)", "T1 {} N m"),
    p(
        "operating.shaft_frequency_hz",
        "Shaft frequency (Hz)",
        "f_s {} Hz",
    ),
    p(
        "operating.friction_coefficient",
        "Friction coefficient",
        "μ {}",
    ),
    p(
        "operating.bearing_stiffness_n_per_m",
        "Bearing stiffness (N/m)",
        "K_B {} N/m",
    ),
    p(
        "operating.bearing_damping_n_s_per_m",
        "Bearing damping (N s/m)",
        "C_B {} N s/m",
    ),
    p(
        "operating.mesh_damping_n_s_per_m",
        "Mesh damping (N s/m)",
        "C_T {} N s/m",
    ),
    p("simulation.snr_db", "SNR (dB)", "SNR {} dB"),
    p("simulation.seed", "Seed", "seed {}"),
    p(
        "simulation.phase_offset_steps",
        "Phase offset (steps)",
        "phase {}",
    ),
    p(CLP, "CLP (%)", "CLP {} %"),
    p(TOOTH, "Cracked tooth", "tooth #{}"),
];

fn is_crack(name: &str) -> bool {
    name == CLP || name == TOOTH
}

/// How the axes of a grid combine into cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Combine {
    /// Every combination; the last axis varies fastest.
    Product,
    /// Case k takes the k-th value of every axis (all lists of one length).
    Zip,
}

impl Combine {
    fn key(self) -> &'static str {
        match self {
            Combine::Product => "grid",
            Combine::Zip => "zip",
        }
    }
}

/// The number of cases of axes of these lengths; None when the product overflows.
pub fn case_count(lengths: &[usize], how: Combine) -> Option<usize> {
    match how {
        Combine::Product => lengths.iter().try_fold(1usize, |n, &l| n.checked_mul(l)),
        Combine::Zip => Some(lengths.first().copied().unwrap_or(0)),
    }
}

/// The value index on each axis of every case, in case order: for a product the last axis
/// varies fastest (row-major), for zip case k is (k, k, …). The caller checks the count.
pub fn expand(lengths: &[usize], how: Combine) -> Vec<Vec<usize>> {
    let n = case_count(lengths, how).unwrap_or(0);
    (0..n)
        .map(|k| match how {
            Combine::Zip => vec![k; lengths.len()],
            Combine::Product => {
                let mut rest = k;
                let mut idx = vec![0; lengths.len()];
                for (j, &l) in lengths.iter().enumerate().rev() {
                    idx[j] = rest % l;
                    rest /= l;
                }
                idx
            }
        })
        .collect()
}

/// What a grid produced: default label, default x label, cases and axes.
pub(super) type GridSweep = (String, String, Vec<Case>, Vec<Axis>);

/// The cases of a `grid:` or `zip:` at field `f` (`sweeps[i].grid`).
pub(super) fn grid_cases(
    ctx: &Locator,
    f: &str,
    how: Combine,
    axes: &[RawAxis],
    pair: &PairParams,
    path_length: f64,
    raw: &RawParams,
) -> Result<GridSweep, InputError> {
    let f = format!("{f}.{}", how.key());
    let params = check_axes(ctx, &f, how, axes, pair)?;
    let lengths: Vec<usize> = axes.iter().map(|a| a.values.len()).collect();
    check_count(ctx, &f, how, &lengths)?;
    let mut points = OperatingPoints {
        ctx,
        f: &f,
        params: &params,
        op_axes: (0..axes.len())
            .filter(|&j| !is_crack(axes[j].parameter.as_str()))
            .collect(),
        base_op: raw.operating.clone().unwrap_or_default(),
        base_sim: raw.simulation.clone().unwrap_or_default(),
        pair,
        converted: HashMap::new(),
    };
    let mut healthy_at: HashMap<Vec<u64>, usize> = HashMap::new();
    let mut cases = Vec::new();
    for (k, idx) in expand(&lengths, how).into_iter().enumerate() {
        let coords: Vec<f64> = idx
            .iter()
            .enumerate()
            .map(|(j, &i)| axes[j].values[i])
            .collect();
        let cracks = crack_state(&params, &coords, pair, path_length);
        let label = params
            .iter()
            .zip(&coords)
            .map(|(p, &v)| p.short.replace("{}", &short_num(v)))
            .collect::<Vec<_>>()
            .join(", ");
        let (key, params_of) = points.of(k, &idx, &coords, &label)?;
        if cracks.is_healthy() {
            healthy_at.entry(key.clone()).or_insert(k);
        }
        let case = Case {
            label,
            x: coords[0],
            cracks,
            reference: 0,
            params: params_of,
            coords,
        };
        cases.push((key, case));
    }
    let out = with_references(ctx, &f, cases, &healthy_at)?;
    Ok((
        sweep_label(how, &params),
        params[0].label.to_string(),
        out,
        output_axes(axes, &params),
    ))
}

/// Checks every axis of a grid (a parameter a grid can vary, each once, a non-empty list of
/// valid values, zipped lists of one length) and returns the parameters of the axes.
fn check_axes(
    ctx: &Locator,
    f: &str,
    how: Combine,
    axes: &[RawAxis],
    pair: &PairParams,
) -> Result<Vec<GridParameter>, InputError> {
    let names: Vec<&str> = GRID_PARAMETERS.iter().map(|p| p.name).collect();
    if axes.is_empty() {
        return Err(ctx.err(
            f,
            format!("the {} has no axes", how.key()),
            Some("e.g. `- {parameter: operating.shaft_frequency_hz, values: [10, 20, 30]}`".into()),
        ));
    }
    let mut params: Vec<GridParameter> = Vec::new();
    for (j, a) in axes.iter().enumerate() {
        let af = format!("{f}[{j}]");
        let Some(gp) = GRID_PARAMETERS.iter().find(|p| p.name == a.parameter) else {
            return Err(ctx.err(
                &format!("{af}.parameter"),
                format!("`{}` is not a parameter a grid can vary", a.parameter),
                Some(hint_names(&a.parameter, &names)),
            ));
        };
        if params.iter().any(|p| p.name == gp.name) {
            return Err(ctx.err(
                &format!("{af}.parameter"),
                format!("`{}` is already an axis of this {}", gp.name, how.key()),
                Some("give each parameter once".into()),
            ));
        }
        params.push(*gp);
        if a.values.is_empty() {
            return Err(ctx.err(
                &format!("{af}.values"),
                "the list of values is empty",
                Some("give at least one value".into()),
            ));
        }
        if a.values.len() > MAX_CASES_PER_SWEEP {
            return Err(ctx.err(
                &format!("{af}.values"),
                format!(
                    "{} values are more than the {MAX_CASES_PER_SWEEP} cases a sweep may have",
                    a.values.len()
                ),
                None,
            ));
        }
        for (k, &v) in a.values.iter().enumerate() {
            check_value(ctx, gp.name, v, &format!("{af}.values[{k}]"), j, pair)?;
        }
        if how == Combine::Zip && a.values.len() != axes[0].values.len() {
            return Err(ctx.err(
                &format!("{af}.values"),
                format!(
                    "{} values, but `{}` has {}: zipped lists must have the same length",
                    a.values.len(),
                    axes[0].parameter,
                    axes[0].values.len()
                ),
                Some("use `grid:` for every combination of the values".into()),
            ));
        }
    }
    Ok(params)
}

/// Refuses a grid of more than [`MAX_CASES_PER_SWEEP`] cases (or an overflowing product).
fn check_count(ctx: &Locator, f: &str, how: Combine, lengths: &[usize]) -> Result<(), InputError> {
    if case_count(lengths, how).is_some_and(|n| n <= MAX_CASES_PER_SWEEP) {
        return Ok(());
    }
    let sizes: Vec<String> = lengths.iter().map(|l| l.to_string()).collect();
    Err(ctx.err(
        f,
        format!(
            "the grid's {} = {} cases are more than the {MAX_CASES_PER_SWEEP} a sweep may have",
            sizes.join(" × "),
            case_count(lengths, how)
                .map(|n| n.to_string())
                .unwrap_or_else(|| "more than 2^64".into())
        ),
        Some("use fewer values, or split the grid into several sweeps".into()),
    ))
}

/// The crack state of a case at `coords`: its CLP on its tooth (tooth #1, CLP 0 by default).
fn crack_state(
    params: &[GridParameter],
    coords: &[f64],
    pair: &PairParams,
    path_length: f64,
) -> CrackState {
    let value = |name: &str| {
        params
            .iter()
            .position(|p| p.name == name)
            .map(|j| coords[j])
    };
    let tooth = value(TOOTH).map(|t| t as u32).unwrap_or(1);
    let clp = value(CLP).unwrap_or(0.0);
    let mut cracks = CrackState::healthy(pair.pinion.teeth);
    cracks.lengths[(tooth - 1) as usize] = units::percent(clp) * path_length;
    cracks
}

/// The operating points of a grid: each distinct combination of its operating and simulation
/// values, converted and checked once.
struct OperatingPoints<'a> {
    ctx: &'a Locator,
    f: &'a str,
    params: &'a [GridParameter],
    /// The axes that are not crack parameters.
    op_axes: Vec<usize>,
    base_op: RawOperating,
    base_sim: RawSimulation,
    pair: &'a PairParams,
    /// Keyed by the values (bit-exact) of the case's operating and simulation axes.
    converted: HashMap<Vec<u64>, Arc<CaseParams>>,
}

impl OperatingPoints<'_> {
    /// The key of case `k` (value indices `idx`, values `coords`) and its parameters (None when
    /// the grid varies no operating or simulation parameter).
    fn of(
        &mut self,
        k: usize,
        idx: &[usize],
        coords: &[f64],
        label: &str,
    ) -> Result<(Vec<u64>, Option<Arc<CaseParams>>), InputError> {
        let key: Vec<u64> = self.op_axes.iter().map(|&j| coords[j].to_bits()).collect();
        if self.op_axes.is_empty() {
            return Ok((key, None));
        }
        if let Some(p) = self.converted.get(&key) {
            return Ok((key, Some(p.clone())));
        }
        let (mut o, mut s) = (self.base_op.clone(), self.base_sim.clone());
        for &j in &self.op_axes {
            set(&mut o, &mut s, self.params[j].name, coords[j]);
        }
        let relocate = |e: InputError| {
            let field = e.field.clone().unwrap_or_default();
            let j = self
                .op_axes
                .iter()
                .copied()
                .find(|&j| self.params[j].name == field)
                .unwrap_or(self.op_axes[0]);
            self.ctx.err(
                &format!("{}[{j}].values[{}]", self.f, idx[j]),
                format!("grid case {k} ({label}): `{field}`: {}", e.message),
                e.hint.clone(),
            )
        };
        let operating = convert_operating(self.ctx, o, self.pair).map_err(relocate)?;
        let simulation = convert_simulation(self.ctx, s, &operating).map_err(relocate)?;
        let p = Arc::new(CaseParams {
            operating,
            simulation,
        });
        self.converted.insert(key.clone(), p.clone());
        Ok((key, Some(p)))
    }
}

/// The cases with their references: case 0 healthy, and every case referenced to the first
/// healthy case at its operating point (`healthy_at`, keyed as the cases).
fn with_references(
    ctx: &Locator,
    f: &str,
    cases: Vec<(Vec<u64>, Case)>,
    healthy_at: &HashMap<Vec<u64>, usize>,
) -> Result<Vec<Case>, InputError> {
    if !cases[0].1.cracks.is_healthy() {
        return Err(ctx.err(
            f,
            format!(
                "the first case ({}) is cracked: case 0 must be healthy, the reference of the sweep",
                cases[0].1.label
            ),
            Some(format!("start `{CLP}` with 0")),
        ));
    }
    let mut out = Vec::with_capacity(cases.len());
    for (k, (key, mut case)) in cases.into_iter().enumerate() {
        case.reference = *healthy_at.get(&key).ok_or_else(|| {
            ctx.err(
                f,
                format!(
                    "case {k} ({}) has no healthy case at the same operating point, the reference of its residual",
                    case.label
                ),
                Some(format!("include CLP 0 (`{CLP}`) at every operating point")),
            )
        })?;
        out.push(case);
    }
    Ok(out)
}

/// The axes of the sweep: each parameter's name, label and distinct values in order.
fn output_axes(axes: &[RawAxis], params: &[GridParameter]) -> Vec<Axis> {
    axes.iter()
        .zip(params)
        .map(|(a, p)| {
            let mut values: Vec<f64> = Vec::new();
            for &v in &a.values {
                if !values.iter().any(|w| w.to_bits() == v.to_bits()) {
                    values.push(v);
                }
            }
            Axis {
                parameter: p.name.to_string(),
                label: p.label.to_string(),
                values,
            }
        })
        .collect()
}

/// "Grid: Shaft frequency (Hz) × CLP (%)", the sweep's default label.
fn sweep_label(how: Combine, params: &[GridParameter]) -> String {
    format!(
        "{}: {}",
        if how == Combine::Product {
            "Grid"
        } else {
            "Zipped sweep"
        },
        params
            .iter()
            .map(|p| p.label.to_string())
            .collect::<Vec<_>>()
            .join(" × ")
    )
}

/// The checks of one value that do not come from the parameter sections: finite numbers, the
/// crack's CLP and tooth, whole seeds, and the first axis (the cases' x) within ±[`MAX_ABS_X`].
fn check_value(
    ctx: &Locator,
    name: &str,
    v: f64,
    field: &str,
    axis: usize,
    pair: &PairParams,
) -> Result<(), InputError> {
    if !v.is_finite() {
        return Err(ctx.err(field, format!("{v} is not a finite number"), None));
    }
    let whole = v.fract() == 0.0;
    match name {
        CLP => ctx.check_num(v, field, 0.0, 100.0, false)?,
        TOOTH if !whole || v < 1.0 || v > f64::from(pair.pinion.teeth) => {
            return Err(ctx.err(
                field,
                format!("tooth #{v} does not exist"),
                Some(format!("pinion teeth are numbered 1…{}", pair.pinion.teeth)),
            ));
        }
        "simulation.seed" if !whole || !(0.0..=MAX_SEED).contains(&v) => {
            return Err(ctx.err(
                field,
                format!("{v} is not a seed"),
                Some("a seed is a whole number in [0, 2^53]".into()),
            ));
        }
        _ => {}
    }
    if axis == 0 && v.abs() > MAX_ABS_X {
        return Err(ctx.err(
            field,
            format!("{v} is beyond ±{MAX_ABS_X:e}, too large for the cases' x (the first axis)"),
            Some("put an axis with smaller values first".into()),
        ));
    }
    Ok(())
}

/// Sets one grid parameter in the raw sections; the load torque then follows the input torque
/// (T2 = T1·Zg/Zp, `params.rs`).
fn set(o: &mut RawOperating, s: &mut RawSimulation, name: &str, v: f64) {
    match name {
        INPUT_TORQUE => {
            o.input_torque_nm = Some(v);
            o.load_torque_nm = None;
        }
        "operating.shaft_frequency_hz" => o.shaft_frequency_hz = Some(v),
        "operating.friction_coefficient" => o.friction_coefficient = Some(v),
        "operating.bearing_stiffness_n_per_m" => o.bearing_stiffness_n_per_m = Some(v),
        "operating.bearing_damping_n_s_per_m" => o.bearing_damping_n_s_per_m = Some(v),
        "operating.mesh_damping_n_s_per_m" => o.mesh_damping_n_s_per_m = Some(v),
        "simulation.snr_db" => s.snr_db = Some(v),
        "simulation.seed" => s.seed = Some(v as u64),
        "simulation.phase_offset_steps" => s.phase_offset_steps = Some(v),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_product_varies_the_last_axis_fastest() {
        let cases = expand(&[2, 3], Combine::Product);
        assert_eq!(
            cases,
            vec![
                vec![0, 0],
                vec![0, 1],
                vec![0, 2],
                vec![1, 0],
                vec![1, 1],
                vec![1, 2]
            ]
        );
        assert_eq!(expand(&[2, 1, 2], Combine::Product).len(), 4);
        assert_eq!(expand(&[2, 1, 2], Combine::Product)[3], vec![1, 0, 1]);
    }

    #[test]
    fn zip_takes_the_kth_value_of_every_axis() {
        assert_eq!(
            expand(&[3, 3], Combine::Zip),
            vec![vec![0, 0], vec![1, 1], vec![2, 2]]
        );
        assert_eq!(case_count(&[3, 3], Combine::Zip), Some(3));
    }

    #[test]
    fn the_product_size_is_checked_arithmetic() {
        assert_eq!(case_count(&[10, 20, 30], Combine::Product), Some(6000));
        assert_eq!(case_count(&[usize::MAX, 2], Combine::Product), None);
    }
}
