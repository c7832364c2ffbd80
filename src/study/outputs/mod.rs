//! The figure and table kinds an experiment can ask for, one file per kind. Each kind holds its
//! YAML fields (a serde struct), their validation into a typed spec, what it needs from the
//! analysis stage, its own analysis step and its build, which only reads analysed data.
//!
//! Adding a kind: a new file here implementing [`Kind`], and one line in `registry!` below
//! (see docs/extending.md).

use super::data::StudyData;
use super::error::StudyError;
use super::needs::Needs;
use crate::experiment::{Experiment, InputError, Item, ItemCheck, hint_names};
use kind::{Built, Kind, Labels, Meta};
use serde::Deserialize;

/// Declares the kinds: one line each, in the order their names are listed in hints.
macro_rules! registry {
    ($($module:ident :: $ty:ident),* $(,)?) => {
        $(mod $module;)*

        /// A validated output kind.
        #[derive(Debug, Clone, PartialEq)]
        pub enum Spec { $($ty($module::$ty),)* }

        /// What a kind's analysis step produced.
        pub enum Analysed { $($ty(<$module::$ty as Kind>::Data),)* }

        pub(super) const NAMES: &[&str] = &[$(<$module::$ty as Kind>::NAME,)*];

        fn parse_kind(item: &Item, cx: &ItemCheck) -> Result<(Spec, Labels), InputError> {
            $(if item.kind == <$module::$ty as Kind>::NAME {
                return parse::<$module::$ty>(item, cx).map(|k| (Spec::$ty(k), <$module::$ty as Kind>::LABELS));
            })*
            Err(unknown_kind(item, cx))
        }

        impl Spec {
            fn needs(&self, n: &mut Needs) {
                match self { $(Spec::$ty(k) => k.needs(n),)* }
            }
            fn analyse(&self, d: &StudyData) -> Result<Analysed, StudyError> {
                Ok(match self { $(Spec::$ty(k) => Analysed::$ty(k.analyse(d)?),)* })
            }
            fn build(&self, m: &Meta, d: &StudyData, a: Analysed) -> Result<Built, StudyError> {
                match (self, a) {
                    $((Spec::$ty(k), Analysed::$ty(x)) => k.build(m, d, x),)*
                    #[allow(unreachable_patterns)]
                    _ => Err(StudyError::Internal("analysed data of another output kind".into())),
                }
            }
        }
    };
}

mod axes;
mod kind;

registry! {
    tooth_drawing::ToothDrawing,
    contact_points::ContactPoints,
    contact_ratio_study::ContactRatioStudy,
    stiffness_ratio::StiffnessRatio,
    mesh_stiffness::MeshStiffness,
    stiffness_summary::StiffnessSummary,
    iso_6336_stiffness::Iso6336Stiffness,
    crack_cases::CrackCases,
    natural_frequencies::NaturalFrequencies,
    dynamics_summary::DynamicsSummary,
    time_signal::TimeSignal,
    indicator_trend::IndicatorTrend,
    indicator_map::IndicatorMap,
    spectrum::Spectrum,
    spectral_peak_trend::SpectralPeakTrend,
    condition_trend::ConditionTrend,
    noise_sensitivity::NoiseSensitivity,
    fe_tooth_stiffness::FeToothStiffness,
    fe_convergence::FeConvergence,
    fe_mesh::FeMesh,
    stiffness_methods::StiffnessMethods,
}

/// One requested output.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    pub meta: Meta,
    pub spec: Spec,
}

impl Output {
    pub fn needs(&self, n: &mut Needs) {
        self.spec.needs(n)
    }

    pub fn analyse(&self, d: &StudyData) -> Result<Analysed, StudyError> {
        self.spec.analyse(d)
    }

    pub fn build(&self, d: &StudyData, a: Analysed) -> Result<Built, StudyError> {
        self.spec.build(&self.meta, d, a)
    }
}

fn unknown_kind(item: &Item, cx: &ItemCheck) -> InputError {
    cx.err(
        "kind",
        format!("unknown output kind `{}`", item.kind),
        Some(hint_names(&item.kind, NAMES)),
    )
}

fn parse<K: Kind>(item: &Item, cx: &ItemCheck) -> Result<K, InputError> {
    let mut skip = vec!["id", "title"];
    if K::LABELS.figure() {
        skip.push("paper_figure");
    }
    if K::LABELS.table() {
        skip.push("paper_table");
    }
    let raw: K::Raw = cx.parse(item, &skip)?;
    K::validate(raw, cx)
}

/// The fields every output has, as written.
#[derive(Deserialize)]
struct RawMeta {
    id: String,
    paper_figure: Option<String>,
    paper_table: Option<String>,
    title: Option<String>,
}

/// Every output of an experiment, validated; ids are unique.
pub fn parse_all(exp: &Experiment) -> Result<Vec<Output>, InputError> {
    let mut out: Vec<Output> = Vec::with_capacity(exp.outputs.len());
    for item in &exp.outputs {
        let cx = ItemCheck::new(exp, item);
        let (spec, labels) = parse_kind(item, &cx)?;
        let mut common = serde_yaml::Mapping::new();
        for k in ["id", "paper_figure", "paper_table", "title"] {
            if let Some(v) = item.body.get(k) {
                common.insert(k.into(), v.clone());
            }
        }
        let common_item = Item {
            field: item.field.clone(),
            kind: item.kind.clone(),
            body: common,
        };
        let m: RawMeta = cx.parse(&common_item, &[])?;
        cx.id(&m.id, "id")?;
        if out.iter().any(|x| x.meta.id == m.id) {
            return Err(cx.err(
                "id",
                format!("duplicate output id `{}`", m.id),
                Some("every output needs its own id: it names the figure files".into()),
            ));
        }
        out.push(Output {
            meta: Meta {
                id: m.id,
                paper_figure: m.paper_figure.filter(|_| labels.figure()),
                paper_table: m.paper_table.filter(|_| labels.table()),
                title: m.title,
            },
            spec,
        });
    }
    Ok(out)
}
