//! The paper's crack scenarios (docs/model.md §3.4; paper Tables 2, 3, 6, 7) as pure generators
//! of crack states. Validation of the counts is the caller's (`experiment`); here every count
//! is assumed to fit the pinion.

use crate::params::CrackState;
use crate::units;

/// One generated case: its label, its abscissa in trend plots, and its crack state.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioCase {
    pub label: String,
    pub x: f64,
    pub cracks: CrackState,
}

/// The spacing of the cracked teeth: every other tooth (#1, #3, #5, …) for the non-consecutive
/// scenarios 1 and 3, every tooth for the consecutive scenarios 2 and 4.
pub fn spacing(scenario: u32) -> u32 {
    if scenario % 2 == 1 { 2 } else { 1 }
}

/// The 1-based number of the last tooth a scenario with `n` cracks uses, or None on overflow.
pub fn last_tooth(scenario: u32, n: u32) -> Option<u32> {
    spacing(scenario)
        .checked_mul(n.saturating_sub(1))?
        .checked_add(1)
}

/// A single growing crack on `tooth` (1-based): one case per CLP (%), case 0 at CLP 0 (Table 2).
pub fn single_crack(
    teeth: u32,
    tooth: u32,
    clp_percent: &[f64],
    path_length: f64,
) -> Vec<ScenarioCase> {
    clp_percent
        .iter()
        .map(|&v| {
            let mut state = CrackState::healthy(teeth);
            state.lengths[(tooth - 1) as usize] = units::percent(v) * path_length;
            ScenarioCase {
                label: if v == 0.0 {
                    "healthy".into()
                } else {
                    format!("CLP {} %", short_num(v))
                },
                x: v,
                cracks: state,
            }
        })
        .collect()
}

/// Scenarios 1 and 2 (Table 3): case k has k teeth cracked with the same crack length `q` (m),
/// k = 0…n.
pub fn equal_cracks(scenario: u32, teeth: u32, q: f64, n: u32) -> Vec<ScenarioCase> {
    let spacing = spacing(scenario);
    (0..=n)
        .map(|k| {
            let mut state = CrackState::healthy(teeth);
            for j in 0..k {
                state.lengths[(spacing * j) as usize] = q;
            }
            ScenarioCase {
                label: match k {
                    0 => "healthy".into(),
                    1 => "1 cracked tooth".into(),
                    _ => format!("{k} cracked teeth"),
                },
                x: k as f64,
                cracks: state,
            }
        })
        .collect()
}

/// Scenarios 3 and 4 (Tables 6–7): in case c the k-th cracked tooth (k = 1…c) has
/// CLP = step·(c − k + 1) %, c = 0…n.
pub fn graded_cracks(
    scenario: u32,
    teeth: u32,
    step_percent: f64,
    n: u32,
    path_length: f64,
) -> Vec<ScenarioCase> {
    let spacing = spacing(scenario);
    (0..=n)
        .map(|c| {
            let mut state = CrackState::healthy(teeth);
            for k in 1..=c {
                let tooth = 1 + spacing * (k - 1);
                state.lengths[(tooth - 1) as usize] =
                    units::percent(step_percent * (c - k + 1) as f64) * path_length;
            }
            ScenarioCase {
                label: if c == 0 {
                    "Case (0) healthy".into()
                } else {
                    format!("Case ({c})")
                },
                x: c as f64,
                cracks: state,
            }
        })
        .collect()
}

/// A number with at most four decimals, trailing zeros removed (labels such as "CLP 2.5 %").
pub fn short_num(v: f64) -> String {
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scenario_three_grades_the_cracks() {
        let cases = graded_cracks(3, 25, 3.0, 10, 1.0);
        assert_eq!(cases.len(), 11);
        // case 2: tooth #1 at 6 %, tooth #3 at 3 %
        let l = &cases[2].cracks.lengths;
        assert!((l[0] - 0.06).abs() < 1e-12 && (l[2] - 0.03).abs() < 1e-12);
        assert_eq!(cases[2].cracks.cracked_teeth(), 2);
        assert_eq!(last_tooth(3, 10), Some(19));
        assert_eq!(last_tooth(4, 10), Some(10));
        assert_eq!(last_tooth(1, u32::MAX), None);
    }

    #[test]
    fn scenario_one_cracks_every_other_tooth() {
        let cases = equal_cracks(1, 25, 0.5, 3);
        assert_eq!(cases[3].cracks.lengths[..5], [0.5, 0.0, 0.5, 0.0, 0.5]);
        assert_eq!(cases[0].label, "healthy");
    }
}
