//! Sweeps: named series of crack cases, from a single growing crack, one of the paper's
//! scenarios, or an explicit case list. Case 0 is always the healthy reference.

use super::raw::*;
use super::read::Locator;
use super::*;
use crate::units;
use std::collections::HashSet;

fn fmt_num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

pub(super) fn convert_sweeps(
    ctx: &Locator,
    raw: &[RawSweep],
    pair: &PairParams,
    crack: &CrackPathParams,
) -> Result<Vec<Sweep>, InputError> {
    let z = pair.pinion.teeth;
    let pl = crack.path_length;
    let mut out: Vec<Sweep> = Vec::new();
    for (i, s) in raw.iter().enumerate() {
        let base = format!("sweeps[{i}]");
        ctx.check_id(&s.id, &format!("{base}.id"))?;
        if out.iter().any(|o| o.id == s.id) {
            return Err(ctx.err(
                &format!("{base}.id"),
                format!("duplicate sweep id `{}`", s.id),
                None,
            ));
        }
        let given = [
            s.single_crack.is_some(),
            s.scenario.is_some(),
            s.cases.is_some(),
        ]
        .iter()
        .filter(|&&b| b)
        .count();
        if given != 1 {
            return Err(ctx.err(
                &base,
                "a sweep needs exactly one of `single_crack`, `scenario` or `cases`",
                Some(
                    "e.g. `scenario: {number: 2}` or `single_crack: {clp_percent: [0, 25, 45]}`"
                        .into(),
                ),
            ));
        }
        let clp = |v: f64, field: &str| -> Result<f64, InputError> {
            ctx.check_num(v, field, 0.0, 100.0, false)?;
            Ok(units::percent(v) * pl)
        };
        let (label, x_label, cases) = if let Some(sc) = &s.single_crack {
            let f = format!("{base}.single_crack");
            if sc.tooth < 1 || sc.tooth > z {
                return Err(ctx.err(
                    &format!("{f}.tooth"),
                    format!("tooth #{} does not exist", sc.tooth),
                    Some(format!("pinion teeth are numbered 1…{z}")),
                ));
            }
            check_cases(ctx, sc.clp_percent.len(), &format!("{f}.clp_percent"))?;
            if sc.clp_percent.first() != Some(&0.0) {
                return Err(ctx.err(
                    &format!("{f}.clp_percent"),
                    "the first CLP must be 0: case 0 is the healthy reference",
                    Some("e.g. [0, 5, 10, …, 45]".into()),
                ));
            }
            let mut cases = Vec::new();
            for (k, &v) in sc.clp_percent.iter().enumerate() {
                let q = clp(v, &format!("{f}.clp_percent[{k}]"))?;
                let mut state = CrackState::healthy(z);
                state.lengths[(sc.tooth - 1) as usize] = q;
                cases.push(Case {
                    label: if v == 0.0 {
                        "healthy".into()
                    } else {
                        format!("CLP {} %", fmt_num(v))
                    },
                    x: v,
                    cracks: state,
                });
            }
            (
                format!("Single crack on tooth #{}", sc.tooth),
                "CLP (%)".to_string(),
                cases,
            )
        } else if let Some(sc) = &s.scenario {
            let f = format!("{base}.scenario");
            match sc.number {
                1 | 2 => {
                    if sc.step_percent.is_some() || sc.cases.is_some() {
                        return Err(ctx.err(
                            &f,
                            "scenarios 1 and 2 take `clp_percent` and `max_cracked_teeth`",
                            Some("`step_percent` and `cases` belong to scenarios 3 and 4".into()),
                        ));
                    }
                    let v = sc.clp_percent.unwrap_or(30.0);
                    let q = clp(v, &format!("{f}.clp_percent"))?;
                    let n = sc.max_cracked_teeth.unwrap_or(7);
                    let spacing = if sc.number == 1 { 2 } else { 1 };
                    if n < 1 || last_tooth(spacing, n) > u64::from(z) {
                        return Err(ctx.err(
                            &format!("{f}.max_cracked_teeth"),
                            format!(
                                "{n} cracked teeth do not fit on {z} teeth in scenario {}",
                                sc.number
                            ),
                            Some(format!(
                                "valid range: [1, {}]",
                                if spacing == 2 { z.div_ceil(2) } else { z }
                            )),
                        ));
                    }
                    let cases = (0..=n)
                        .map(|k| {
                            let mut state = CrackState::healthy(z);
                            for j in 0..k {
                                state.lengths[(spacing * j) as usize] = q;
                            }
                            Case {
                                label: match k {
                                    0 => "healthy".into(),
                                    1 => "1 cracked tooth".into(),
                                    _ => format!("{k} cracked teeth"),
                                },
                                x: k as f64,
                                cracks: state,
                            }
                        })
                        .collect();
                    let kind = if sc.number == 1 {
                        "non-consecutive"
                    } else {
                        "consecutive"
                    };
                    (
                        format!(
                            "Scenario {}: CLP {} % on 1…{n} {kind} teeth",
                            sc.number,
                            fmt_num(v)
                        ),
                        "Number of cracked teeth".to_string(),
                        cases,
                    )
                }
                3 | 4 => {
                    if sc.clp_percent.is_some() || sc.max_cracked_teeth.is_some() {
                        return Err(ctx.err(
                            &f,
                            "scenarios 3 and 4 take `step_percent` and `cases`",
                            Some(
                                "`clp_percent` and `max_cracked_teeth` belong to scenarios 1 and 2"
                                    .into(),
                            ),
                        ));
                    }
                    let step = sc.step_percent.unwrap_or(3.0);
                    ctx.check_num(step, &format!("{f}.step_percent"), 0.0, 100.0, true)?;
                    let n = sc.cases.unwrap_or(10);
                    let spacing = if sc.number == 3 { 2 } else { 1 };
                    if n < 1 || last_tooth(spacing, n) > u64::from(z) || step * n as f64 > 100.0 {
                        return Err(ctx.err(&format!("{f}.cases"), format!("{n} cases do not fit scenario {} on {z} teeth with a {step} % step", sc.number), Some("the last case needs tooth #(1 + spacing·(cases−1)) ≤ Z and cases × step ≤ 100 %".into())));
                    }
                    let cases = (0..=n)
                        .map(|c| {
                            let mut state = CrackState::healthy(z);
                            // Tables 6–7: the k-th cracked tooth (k = 1…c) has CLP = step·(c − k + 1).
                            for k in 1..=c {
                                let tooth = 1 + spacing * (k - 1);
                                state.lengths[(tooth - 1) as usize] =
                                    units::percent(step * (c - k + 1) as f64) * pl;
                            }
                            Case {
                                label: if c == 0 {
                                    "Case (0) healthy".into()
                                } else {
                                    format!("Case ({c})")
                                },
                                x: c as f64,
                                cracks: state,
                            }
                        })
                        .collect();
                    let (kind, table) = if sc.number == 3 {
                        ("non-consecutive", "6")
                    } else {
                        ("consecutive", "7")
                    };
                    (
                        format!(
                            "Scenario {}: cracks of different lengths on {kind} teeth (Table {table})",
                            sc.number
                        ),
                        "Case".to_string(),
                        cases,
                    )
                }
                n => {
                    return Err(ctx.err(
                        &format!("{f}.number"),
                        format!("there is no scenario {n}"),
                        Some("the paper's scenarios are 1, 2, 3 and 4 (docs/model.md §3.4)".into()),
                    ));
                }
            }
        } else {
            let list = s.cases.as_deref().unwrap_or(&[]);
            let f = format!("{base}.cases");
            if list.is_empty() {
                return Err(ctx.err(
                    &f,
                    "the case list is empty",
                    Some("case 0 must be the healthy reference: `- {label: healthy}`".into()),
                ));
            }
            check_cases(ctx, list.len(), &f)?;
            let mut cases = Vec::new();
            for (k, c) in list.iter().enumerate() {
                let cf = format!("{f}[{k}]");
                let mut state = CrackState::healthy(z);
                let mut seen = HashSet::new();
                for (j, cr) in c.cracks.iter().enumerate() {
                    let crf = format!("{cf}.cracks[{j}]");
                    if cr.tooth < 1 || cr.tooth > z {
                        return Err(ctx.err(
                            &format!("{crf}.tooth"),
                            format!("tooth #{} does not exist", cr.tooth),
                            Some(format!("pinion teeth are numbered 1…{z}")),
                        ));
                    }
                    if !seen.insert(cr.tooth) {
                        return Err(ctx.err(
                            &format!("{crf}.tooth"),
                            format!("tooth #{} is listed twice in this case", cr.tooth),
                            Some("give each cracked tooth once".into()),
                        ));
                    }
                    let q = match (cr.clp_percent, cr.crack_length_mm) {
                        (Some(v), None) => clp(v, &format!("{crf}.clp_percent"))?,
                        (None, Some(mm)) => {
                            ctx.check_num(
                                mm,
                                &format!("{crf}.crack_length_mm"),
                                0.0,
                                units::to_mm(pl),
                                false,
                            )?;
                            units::mm(mm)
                        }
                        _ => {
                            return Err(ctx.err(
                                &crf,
                                "give exactly one of `clp_percent` or `crack_length_mm`",
                                Some("e.g. `{tooth: 1, clp_percent: 25}`".into()),
                            ));
                        }
                    };
                    state.lengths[(cr.tooth - 1) as usize] = q;
                }
                if k == 0 && !state.is_healthy() {
                    return Err(ctx.err(&cf, "case 0 must be healthy: it is the reference of every residual and % change", Some("put `- {label: healthy}` first".into())));
                }
                if let Some(x) = c.x
                    && (x.is_nan() || x.abs() > MAX_ABS_X)
                {
                    return Err(ctx.err(
                        &format!("{cf}.x"),
                        format!("x = {x} is not a number within ±{MAX_ABS_X:e}"),
                        Some("x is the case's position on trend axes and fits, e.g. a CLP in % or a case number".into()),
                    ));
                }
                cases.push(Case {
                    label: c.label.clone().unwrap_or_else(|| {
                        if k == 0 {
                            "healthy".into()
                        } else {
                            format!("case {k}")
                        }
                    }),
                    x: c.x.unwrap_or(k as f64),
                    cracks: state,
                });
            }
            (s.id.clone(), "Case".to_string(), cases)
        };
        out.push(Sweep {
            id: s.id.clone(),
            label: s.label.clone().unwrap_or(label),
            x_label: s.x_label.clone().unwrap_or(x_label),
            cases,
        });
    }
    Ok(out)
}

/// The most cases of one sweep (see docs/experiments.md, "Limits").
pub const MAX_CASES_PER_SWEEP: usize = 10_000;
/// The largest |x| of an explicit case: trend axes and polynomial fits stay finite.
pub const MAX_ABS_X: f64 = 1e6;

/// The tooth of the last cracked tooth of a scenario, 1 + spacing·(n − 1), without overflow.
fn last_tooth(spacing: u32, n: u32) -> u64 {
    1 + u64::from(spacing) * u64::from(n.saturating_sub(1))
}

fn check_cases(ctx: &Locator, n: usize, field: &str) -> Result<(), InputError> {
    if n > MAX_CASES_PER_SWEEP {
        return Err(ctx.err(
            field,
            format!("{n} cases are more than the {MAX_CASES_PER_SWEEP} a sweep may have"),
            Some("split the sweep, or use fewer, coarser steps".into()),
        ));
    }
    Ok(())
}
