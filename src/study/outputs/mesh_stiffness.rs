//! `mesh_stiffness`: the mesh stiffness K_T of chosen cases over angle or time (paper Figs. 12,
//! 16, 17).

use super::kind::{Built, Kind, Labels, Meta, figure, series};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{FigureKind, SeriesStyle};
use crate::study::error::StudyError;
use crate::study::data::{KT_SAMPLES, StudyData};
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;
use std::f64::consts::PI;

/// The x axis of a mesh-stiffness figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessAxis {
    AngleDeg,
    TimeMs,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    cases: Vec<usize>,
    x_axis: Option<StiffnessAxis>,
    range: Option<[f64; 2]>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MeshStiffness {
    sweep: usize,
    cases: Vec<usize>,
    x_axis: StiffnessAxis,
    /// Axis range in rad (angle) or s (time).
    range: Option<[f64; 2]>,
}

impl Kind for MeshStiffness {
    const NAME: &'static str = "mesh_stiffness";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = ();

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let cases = cx.cases(s, &raw.cases, "cases")?;
        let axis = raw.x_axis.unwrap_or(StiffnessAxis::AngleDeg);
        let range = match raw.range {
            Some([a, b]) if a >= 0.0 && b > a && b.is_finite() => Some(match axis {
                StiffnessAxis::AngleDeg => [units::deg(a), units::deg(b)],
                StiffnessAxis::TimeMs => [units::ms(a), units::ms(b)],
            }),
            Some(_) => {
                return Err(cx.err(
                    "range",
                    "the range must be [low, high] with 0 ≤ low < high",
                    Some("in degrees for x_axis angle_deg, in ms for time_ms".into()),
                ));
            }
            None => None,
        };
        Ok(Self {
            sweep: s,
            cases,
            x_axis: axis,
            range,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.stiffness = true;
        n.stiffness_cases = true;
    }

    /// Samples K_T over a revolution for the shown cases (memoised in the analysed data).
    fn analyse(&self, d: &StudyData) -> Result<(), StudyError> {
        for &c in &self.cases {
            d.stiffness[self.sweep][c].curve();
        }
        Ok(())
    }

    fn build(&self, m: &Meta, d: &StudyData, _: ()) -> Result<Built, StudyError> {
        let exp = d.exp;
        let sw = &exp.sweeps[self.sweep];
        let fs = exp.operating.shaft_frequency;
        // the angle φ of a time t and back
        let to_phi = |v: f64| match self.x_axis {
            StiffnessAxis::AngleDeg => v,
            StiffnessAxis::TimeMs => v * 2.0 * PI * fs,
        };
        let (x_label, to_x): (&str, Box<dyn Fn(f64) -> f64>) = match self.x_axis {
            StiffnessAxis::AngleDeg => ("Rotation angle (deg)", Box::new(units::to_deg)),
            StiffnessAxis::TimeMs => (
                "Time (ms)",
                Box::new(move |phi| units::to_ms(phi / (2.0 * PI * fs))),
            ),
        };
        let phi_max = match self.range {
            Some(r) => to_phi(r[1]).min(2.0 * PI),
            None => 2.0 * PI,
        };
        let mut f = figure(
            m,
            FigureKind::TimeSeries,
            format!("Gear mesh stiffness — {}", sw.label),
            x_label,
            "Gear mesh stiffness (×10⁸ N/m)",
        );
        let n = ((KT_SAMPLES as f64 * phi_max / (2.0 * PI)).ceil() as usize).clamp(2, KT_SAMPLES);
        for &c in &self.cases {
            let curve = d.stiffness[self.sweep][c].curve();
            let (xs, ys): (Vec<f64>, Vec<f64>) = (0..n)
                .map(|i| {
                    let phi = 2.0 * PI * i as f64 / KT_SAMPLES as f64;
                    (to_x(phi), units::to_1e8_n_per_m(curve.samples[i]))
                })
                .unzip();
            let style = if c == 0 && self.cases.len() > 1 {
                SeriesStyle::Dashed
            } else {
                SeriesStyle::Line
            };
            f.series
                .push(series(sw.cases[c].label.clone(), style, xs, ys));
            f.notes.push(format!(
                "{}: K_T min {}, mean {}, max {} N/m",
                sw.cases[c].label,
                format::num(curve.min),
                format::num(curve.mean),
                format::num(curve.max)
            ));
        }
        if let Some(r) = self.range {
            f.x_range = Some([to_x(to_phi(r[0])), to_x(phi_max)]);
        }
        Ok(Built {
            figures: vec![f],
            tables: Vec::new(),
        })
    }
}
