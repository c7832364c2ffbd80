//! `tooth_drawing`: the pinion tooth with its circles and the crack path for several CLP
//! (paper Fig. 7).

use super::kind::{Built, Kind, Labels, Meta, figure, series};
use crate::crack::CrackPath;
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{FigureKind, SeriesStyle};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;
use std::f64::consts::PI;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Option<Vec<f64>>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ToothDrawing {
    /// CLP of each drawn crack, as fractions of the path length.
    crack_fractions: Vec<f64>,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// A polyline in metres.
type Line = Vec<[f64; 2]>;

pub struct Data {
    outline: Line,
    /// (name, arc) of the root, base, pitch and tip circles.
    circles: Vec<(&'static str, Line)>,
    /// (CLP fraction, path, on the second segment), longest first.
    paths: Vec<(f64, Line, bool)>,
    geometric_length: f64,
}

impl Kind for ToothDrawing {
    const NAME: &'static str = "tooth_drawing";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = Data;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            crack_fractions: cx.crack_fractions(
                raw.clp_percent.as_deref().unwrap_or(&[0.0, 30.0, 50.0, 80.0]),
                "clp_percent",
            )?,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let exp = d.exp;
        let tooth = d.model_at(self.sweep)?.mesh().pinion.clone();
        let outline = tooth
            .outline(60)
            .map_err(|e| StudyError::Internal(e.to_string()))?
            .points;
        let half = 1.3 * PI / tooth.teeth as f64;
        let circles = [
            ("root circle", tooth.root_radius),
            ("base circle", tooth.base_radius),
            ("pitch circle", tooth.pitch_radius),
            ("tip circle", tooth.tip_radius),
        ]
        .into_iter()
        .map(|(name, r)| {
            let arc = (0..=60)
                .map(|i| {
                    let a = -half + 2.0 * half * i as f64 / 60.0;
                    [r * a.sin(), r * a.cos()]
                })
                .collect();
            (name, arc)
        })
        .collect();
        let mut order: Vec<f64> = self.crack_fractions.clone();
        order.sort_by(|a, b| b.total_cmp(a));
        let paths = order
            .into_iter()
            .map(|frac| {
                let q = frac * exp.crack_path.path_length;
                let path = CrackPath::new(&tooth, &exp.crack_path, d.opts_at(self.sweep).crack_orientation, q)
                    .map_err(|e| StudyError::Internal(e.to_string()))?;
                Ok((frac, path.points(), path.on_second_segment()))
            })
            .collect::<Result<_, StudyError>>()?;
        let geometric_length =
            CrackPath::full(&tooth, &exp.crack_path, d.opts_at(self.sweep).crack_orientation)
                .map(|p| p.geometric_length)
                .unwrap_or(f64::NAN);
        Ok(Data {
            outline,
            circles,
            paths,
            geometric_length,
        })
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let exp = d.exp;
        let mm = |line: &Line| -> (Vec<f64>, Vec<f64>) {
            line.iter()
                .map(|p| (units::to_mm(p[0]), units::to_mm(p[1])))
                .unzip()
        };
        let mut f = figure(
            m,
            FigureKind::Drawing,
            format!(
                "Pinion tooth with its circles and the crack path for several CLP{}",
                d.pair_label(self.sweep)
            ),
            "X (mm)",
            "Y (mm)",
        );
        let (xs, ys) = mm(&data.outline);
        f.series.push(series("tooth", SeriesStyle::Thin, xs, ys));
        for (name, arc) in &data.circles {
            let (xs, ys) = mm(arc);
            f.series.push(series(*name, SeriesStyle::Dashed, xs, ys));
        }
        for (frac, path, second) in &data.paths {
            let (xs, ys) = mm(path);
            let mut name = format!("CLP {} %", format::num(units::to_percent(*frac)));
            if *second {
                name.push_str(" (kinked path)");
            }
            f.series
                .push(series(name, SeriesStyle::LineMarkers, xs, ys));
        }
        f.notes.push(format!(
            "Crack path of docs/model.md §3.1: from the top of the root fillet at {}° to the normal of the centre line, turning at the centre line; CL = CLP × {} mm; geometric path {} mm.",
            format::num(units::to_deg(exp.crack_path.angle)),
            format::num(units::to_mm(exp.crack_path.path_length)),
            format::num(units::to_mm(data.geometric_length)),
        ));
        Ok(Built {
            figures: vec![f],
            tables: Vec::new(),
        })
    }
}
