//! `stiffness_ratio`: single-tooth stiffness ratio against angle ratio, with polynomial fits
//! (paper Fig. 11, docs/model.md §2.8).

use super::kind::{Built, Kind, Labels, Meta, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::numerics::{polyfit, polyval, r_squared};
use crate::params::AngleRatio;
use crate::results::{Cell, FigureKind, SeriesStyle};
use crate::fe::tooth::CHAIN_POSITIONS;
use crate::params::StiffnessMethod;
use crate::stiffness::{FIT_DEGREE, Gear};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

/// Normalisation of the stiffness ratio (docs/model.md §2.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RatioNormalisation {
    /// K_i / K_max of the healthy tooth.
    Healthy,
    /// K_i / K_max of the same crack state.
    Own,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    clp_percent: Vec<f64>,
    positions: Option<u32>,
    fit_degree: Option<u32>,
    normalise: Option<RatioNormalisation>,
    sweep: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessRatio {
    crack_fractions: Vec<f64>,
    /// The crack length of each fraction (m).
    lengths: Vec<f64>,
    positions: u32,
    fit_degree: u32,
    normalise: RatioNormalisation,
    /// The sweep whose pair and model it reads (None: the experiment's).
    sweep: Option<usize>,
}

/// One crack state's curve, its SR values and their fit.
pub struct Curve {
    fraction: f64,
    /// AR_i and K_i (N/m) at the load positions.
    ar: Vec<f64>,
    stiffness: Vec<f64>,
    sr: Vec<f64>,
    /// Coefficients (highest power first), R², and the fitted SR at AR = 0, 0.01, …, 1.
    fit: Option<(Vec<f64>, f64, Vec<f64>)>,
}

/// The angle ratios at which a fit is drawn.
fn fit_ar() -> Vec<f64> {
    (0..=100).map(|i| i as f64 / 100.0).collect()
}

impl StiffnessRatio {
    /// With `model.stiffness_method: finite_element`: the FE centre-line K_i of the pinion at
    /// the chain's nine positions AR = i/8 and the chain's own sixth-degree fit of K_i/K_max
    /// (paper §3, Table 3; docs/model.md §3.5), both divided by the reference of `normalise`
    /// (K_max of the healthy tooth or of the same tooth).
    fn analyse_fe(&self, d: &StudyData) -> Result<Vec<Curve>, StudyError> {
        let model = super::fe_tooth_stiffness::fe_model(d, self.sweep)?;
        let healthy = model.fit(Gear::Pinion, 0.0, CHAIN_POSITIONS)?;
        self.crack_fractions
            .iter()
            .zip(&self.lengths)
            .map(|(&fraction, &q)| {
                let fit = model.fit(Gear::Pinion, q, CHAIN_POSITIONS)?;
                let reference = match self.normalise {
                    RatioNormalisation::Healthy => healthy.k_max,
                    RatioNormalisation::Own => fit.k_max,
                };
                let sr: Vec<f64> = fit.k.iter().map(|k| k / reference).collect();
                let scale = fit.k_max / reference;
                // SR(AR) = (K_max/reference) Σ c_j AR^j, highest power first.
                let coef: Vec<f64> = fit.coefficients.iter().rev().map(|c| c * scale).collect();
                let r2 = r_squared(&fit.ar, &sr, |x| fit.at_ratio(x) / reference);
                let fy = fit_ar().iter().map(|&x| fit.at_ratio(x) / reference).collect();
                Ok(Curve {
                    fraction,
                    ar: fit.ar.clone(),
                    stiffness: fit.k.clone(),
                    sr,
                    fit: Some((coef, r2, fy)),
                })
            })
            .collect()
    }

    /// The figure note under `finite_element`.
    fn fe_note(&self) -> String {
        let mut note = format!(
            "Stiffness method: finite elements. Markers: the finite-element centre-line \
             single-tooth stiffness K_i (docs/model.md §3.5) at the {CHAIN_POSITIONS} positions \
             AR = i/{} the chain uses; lines: the chain's degree-{FIT_DEGREE} least-squares fit of \
             K_i/K_max (paper §3, Table 3), the single-tooth stiffness that enters the mesh \
             stiffness with the constant Hertz stiffness.",
            CHAIN_POSITIONS - 1
        );
        if self.positions as usize != CHAIN_POSITIONS || self.fit_degree as usize != FIT_DEGREE {
            note.push_str(&format!(
                " The output's load positions ({}) and fit degree ({}) apply to the potential-energy \
                 method only.",
                self.positions, self.fit_degree
            ));
        }
        note
    }
}

impl Kind for StiffnessRatio {
    const NAME: &'static str = "stiffness_ratio";
    const LABELS: Labels = Labels::Both;
    type Raw = Raw;
    type Data = Vec<Curve>;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let fr = cx.crack_fractions(&raw.clp_percent, "clp_percent")?;
        let n = cx.int(raw.positions.unwrap_or(9), "positions", 2, 1000, "")?;
        let d = raw.fit_degree.unwrap_or(6);
        if d >= n || d > 12 {
            return Err(cx.err(
                "fit_degree",
                format!("a degree-{d} fit needs more than {d} positions and at most degree 12"),
                Some(format!("valid range: [0, {}]", (n - 1).min(12))),
            ));
        }
        let pl = cx.exp.crack_path.path_length;
        Ok(Self {
            sweep: cx.pair_sweep(raw.sweep.as_deref())?,
            lengths: fr.iter().map(|f| f * pl).collect(),
            crack_fractions: fr,
            positions: n,
            fit_degree: d,
            normalise: raw.normalise.unwrap_or(RatioNormalisation::Healthy),
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.sweep = self.sweep;
        n.stiffness = true;
        n.crack_list("clp_percent", &self.lengths);
    }

    fn analyse(&self, d: &StudyData) -> Result<Vec<Curve>, StudyError> {
        if d.opts_at(self.sweep).stiffness_method == StiffnessMethod::FiniteElement {
            return self.analyse_fe(d);
        }
        let m = d.model_at(self.sweep)?;
        let ar = d.opts_at(self.sweep).angle_ratio;
        self.crack_fractions
            .iter()
            .zip(&self.lengths)
            .map(|(&fraction, &q)| {
                let curve = m
                    .stiffness_ratio_curve(q, self.positions as usize, ar)
                    .map_err(StudyError::Stiffness)?;
                let sr = match self.normalise {
                    RatioNormalisation::Healthy => curve.sr_healthy.clone(),
                    RatioNormalisation::Own => curve.sr_own.clone(),
                };
                let fit = polyfit(&curve.ar, &sr, self.fit_degree as usize).map(|c| {
                    let r2 = r_squared(&curve.ar, &sr, |x| polyval(&c, x));
                    let fy = fit_ar().iter().map(|&x| polyval(&c, x)).collect();
                    (c, r2, fy)
                });
                Ok(Curve {
                    fraction,
                    ar: curve.ar,
                    stiffness: curve.stiffness,
                    sr,
                    fit,
                })
            })
            .collect()
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Vec<Curve>) -> Result<Built, StudyError> {
        let fe = d.opts_at(self.sweep).stiffness_method == StiffnessMethod::FiniteElement;
        let (positions, degree) = if fe {
            (CHAIN_POSITIONS as u32, FIT_DEGREE as u32)
        } else {
            (self.positions, self.fit_degree)
        };
        let ar = d.opts_at(self.sweep).angle_ratio;
        let method = if fe {
            ", finite elements and the chain's sixth-degree fit"
        } else {
            ""
        };
        let mut f = figure(
            m,
            FigureKind::Chart,
            format!(
                "Single-tooth stiffness ratio against angle ratio (pinion{}{method})",
                d.pair_label(self.sweep)
            ),
            "AR (θ_i/θ_max)",
            match self.normalise {
                RatioNormalisation::Healthy => "SR (K_i / K_max of the healthy tooth)",
                RatioNormalisation::Own => "SR (K_i / K_max of the same tooth)",
            },
        );
        let mut cols = vec!["CLP (%)".to_string()];
        cols.extend((0..=degree).rev().map(|p| format!("a{p}")));
        cols.push("R²".into());
        let mut coeffs = table(
            m,
            "",
            if fe {
                format!(
                    "Degree-{degree} polynomial fits SR(AR) the chain uses (finite elements), highest power first"
                )
            } else {
                format!("Degree-{degree} polynomial fits SR(AR), highest power first")
            },
            cols,
        );
        let mut cols = vec!["CLP (%)".to_string()];
        cols.extend(
            (0..positions).map(|i| format!("AR {}", format::num(i as f64 / (positions - 1) as f64))),
        );
        let mut values = table(
            m,
            "values",
            "Single-tooth stiffness K_i (N/m) at the load positions".into(),
            cols,
        );
        for c in data {
            let clp = units::to_percent(c.fraction);
            let label = format!("CLP {} %", format::num(clp));
            f.series.push(series(
                label.clone(),
                SeriesStyle::Markers,
                c.ar.clone(),
                c.sr.clone(),
            ));
            let mut row: Vec<Cell> = vec![clp.into()];
            if let Some((coef, r2, fy)) = &c.fit {
                f.series.push(series(
                    format!("{label} fit"),
                    SeriesStyle::Companion,
                    fit_ar(),
                    fy.clone(),
                ));
                row.extend(coef.iter().map(|v| Cell::Number(*v)));
                row.push(Cell::Text(format::sig(*r2, 6)));
            }
            coeffs.rows.push(row);
            let mut vrow: Vec<Cell> = vec![clp.into()];
            vrow.extend(c.stiffness.iter().map(|v| Cell::Number(*v)));
            values.rows.push(vrow);
        }
        if fe {
            f.notes.push(self.fe_note());
        } else {
            f.notes.push(format!(
            "Potential-energy single-tooth stiffness (bending, shear, axial, fillet foundation; no Hertz) at {positions} load positions of equal {} angle from the start of the involute to the tip (angle-ratio definition: {}; docs/model.md §2.8). The paper used a SolidWorks FE model here.",
            match ar { AngleRatio::Roll => "roll", AngleRatio::Polar => "polar" },
            match ar { AngleRatio::Roll => "θ = roll angle α1 + α2", AngleRatio::Polar => "θ = polar angle inv(α_r)" },
        ));
        }
        coeffs.notes.push(
            "The degree-6 fit is ill-conditioned (docs/model.md N8): compare fitted values, not coefficients."
                .into(),
        );
        Ok(Built {
            figures: vec![f],
            tables: vec![coeffs, values],
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::fe::tooth::CHAIN_POSITIONS;
    use crate::stiffness::Gear;
    use std::path::Path;

    /// Experiment text with a `stiffness_ratio` output at CLP 0 and 45 % under `method`.
    fn run(method: &str) -> crate::results::ExperimentResult {
        let text = format!(
            "title: t\ndescription: d\nbase: base/paper.yaml\nmodel:\n  stiffness_method: {method}\n\
             outputs:\n  - {{kind: stiffness_ratio, id: sr, clp_percent: [0, 45]}}\n"
        );
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/sr-test.yaml");
        let exp = crate::experiment::load_text(&path, &text).unwrap();
        crate::study::run(&exp, &|| ()).unwrap().0
    }

    #[test]
    fn under_finite_element_the_figure_shows_the_fe_ratios_and_the_chain_fit() {
        let r = run("finite_element");
        let f = &r.figures[0];
        assert!(f.title.contains("finite elements"), "{}", f.title);
        assert!(f.notes[0].contains("Stiffness method: finite elements"), "{}", f.notes[0]);
        // The FE stiffness by another route: the FE model's nine-position comparison.
        let exp = crate::experiment::paper();
        let pem =
            crate::stiffness::StiffnessModel::new(&exp.pair, &exp.crack_path, &exp.model).unwrap();
        let model = crate::fe::tooth::FeToothModel::new(
            &pem,
            &exp.pair,
            &exp.crack_path,
            exp.operating.input_torque,
            crate::fe::tooth::MeshSettings::converged(),
        );
        let q45 = 0.45 * exp.crack_path.path_length;
        let healthy = model.pinion(0.0, CHAIN_POSITIONS).unwrap();
        let cracked = model.pinion(q45, CHAIN_POSITIONS).unwrap();
        let k_max = healthy.fe.centre_line.iter().copied().fold(0.0, f64::max);
        let names: Vec<&str> = f.series.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(
            names,
            ["CLP 0 %", "CLP 0 % fit", "CLP 45 %", "CLP 45 % fit"]
        );
        let curves = [
            (&f.series[0], &f.series[1], &healthy, 0.0),
            (&f.series[2], &f.series[3], &cracked, q45),
        ];
        for (markers, fit, c, q) in curves {
            assert_eq!(markers.x.len(), CHAIN_POSITIONS);
            for (i, (&x, &y)) in markers.x.iter().zip(&markers.y).enumerate() {
                assert!((x - i as f64 / 8.0).abs() < 1e-15);
                let want = c.fe.centre_line[i] / k_max;
                assert!((y - want).abs() < 1e-12, "AR {x}: {y} vs {want}");
            }
            // The drawn fit is the chain's: through the markers within its residual (< 1 %).
            let chain = model.fit(Gear::Pinion, q, CHAIN_POSITIONS).unwrap();
            for (k, &x) in fit.x.iter().enumerate() {
                assert!((fit.y[k] - chain.at_ratio(x) / k_max).abs() < 1e-12);
            }
            for i in [0, 2, 4, 6, 8] {
                let y = fit.y[25 * i / 2];
                assert!((y / markers.y[i] - 1.0).abs() < 0.01, "AR {i}/8");
            }
        }
        // Not the potential-energy curve: at the lowest position the FE crack drop is larger.
        let p = run("potential_energy");
        let pem_45 = p.figures[0].series[2].y[0];
        assert!(f.series[2].y[0] < pem_45 - 0.05, "{} vs {pem_45}", f.series[2].y[0]);
        assert!(!p.figures[0].title.contains("finite"));
    }
}
