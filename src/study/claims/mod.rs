//! The scorecard: each of the paper's claims, decided from our numbers with the check the
//! experiment file states, one file per claim kind. A claim that does not hold is reported as
//! differing, with the evidence.
//!
//! Adding a kind: a new file here implementing [`ClaimKind`], and one line in `registry!` below
//! (see docs/extending.md).

use super::metric::MetricSource;
use super::needs::Needs;
use crate::experiment::{Experiment, InputError, Item, ItemCheck, hint_names};
use crate::results::{Claim, ClaimNumber, Verdict};
use kind::{ClaimKind, Head, Parsed};

/// Declares the kinds: one line each, in the order their names are listed in hints.
macro_rules! registry {
    ($($module:ident :: $ty:ident),* $(,)?) => {
        $(pub mod $module;)*

        /// The check that decides a claim.
        #[derive(Debug, Clone, PartialEq)]
        pub enum Check { $($ty($module::$ty),)* }

        pub(super) const NAMES: &[&str] = &[$(<$module::$ty as ClaimKind>::NAME,)*];

        fn parse_kind(item: &Item, cx: &ItemCheck) -> Result<(Head, Vec<Parsed<Check>>), InputError> {
            $(if item.kind == <$module::$ty as ClaimKind>::NAME {
                let (head, parsed) = parse::<$module::$ty>(item, cx)?;
                let parsed = parsed.into_iter().map(|p| Parsed {
                    id: p.id, statement: p.statement, paper_value: p.paper_value,
                    check: Check::$ty(p.check),
                }).collect();
                return Ok((head, parsed));
            })*
            Err(cx.err(
                "kind",
                format!("unknown claim kind `{}`", item.kind),
                Some(hint_names(&item.kind, NAMES)),
            ))
        }

        impl Check {
            pub fn needs(&self, n: &mut Needs) {
                match self { $(Check::$ty(k) => k.needs(n),)* }
            }
            fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
                match self { $(Check::$ty(k) => k.decide(src),)* }
            }
            fn number(&self, src: &dyn MetricSource) -> Option<ClaimNumber> {
                match self { $(Check::$ty(k) => k.number(src),)* }
            }
            fn within_noise(&self, src: &dyn MetricSource) -> Option<String> {
                match self { $(Check::$ty(k) => k.within_noise(src),)* }
            }
        }
    };
}

mod kind;

registry! {
    monotonic::Monotonic,
    values::Values,
    scalar::Scalar,
    ranking::Ranking,
    constant::Constant,
    fit::Fit,
    slope::Slope,
    compare::Compare,
    versus_healthy::VersusHealthy,
    rise_then_fall::RiseThenFall,
    peak_count::PeakCount,
}

/// One claim of the paper to check.
#[derive(Debug, Clone, PartialEq)]
pub struct ClaimSpec {
    pub id: String,
    pub statement: String,
    pub paper_figure: Option<String>,
    /// What the paper states (shown beside our value).
    pub paper_value: String,
    pub check: Check,
    /// Index of its item in the experiment's `claims:`.
    pub item: usize,
}

fn parse<K: ClaimKind>(item: &Item, cx: &ItemCheck) -> Result<(Head, Vec<Parsed<K>>), InputError> {
    let mut skip = vec!["id", "statement", "paper_figure"];
    let mut common = serde_yaml::Mapping::new();
    if K::PAPER_VALUE {
        skip.push("paper_value");
    }
    for k in &skip {
        if let Some(v) = item.body.get(*k) {
            common.insert((*k).into(), v.clone());
        }
    }
    let head: Head = cx.parse(
        &Item {
            field: item.field.clone(),
            kind: item.kind.clone(),
            body: common,
        },
        &[],
    )?;
    let raw: K::Raw = cx.parse(item, &skip)?;
    let parsed = K::validate(raw, &head, cx)?;
    Ok((head, parsed))
}

/// Every claim of an experiment, validated; ids are unique.
pub fn parse_all(exp: &Experiment) -> Result<Vec<ClaimSpec>, InputError> {
    let mut out: Vec<ClaimSpec> = Vec::new();
    for (i, item) in exp.claims.iter().enumerate() {
        let cx = ItemCheck::new(exp, item);
        let (head, parsed) = parse_kind(item, &cx)?;
        for p in parsed {
            cx.id(&p.id, "id")?;
            if out.iter().any(|x| x.id == p.id) {
                return Err(cx.err("id", format!("duplicate claim id `{}`", p.id), None));
            }
            out.push(ClaimSpec {
                id: p.id,
                statement: p.statement,
                paper_figure: head.paper_figure.clone(),
                paper_value: p.paper_value,
                check: p.check,
                item: i,
            });
        }
    }
    Ok(out)
}

const MISSING: &str = "not available (the metric could not be computed for these cases)";

/// Decides one claim: it agrees, or it differs, or it differs only by steps inside the noise
/// band (within noise, docs/model.md §5.4).
pub fn evaluate(spec: &ClaimSpec, src: &dyn MetricSource) -> Claim {
    let (mut observed, ok) = spec
        .check
        .decide(src)
        .unwrap_or_else(|| (MISSING.to_string(), false));
    let noise = if ok {
        None
    } else {
        spec.check.within_noise(src)
    };
    if let Some(n) = &noise {
        observed = format!("{observed}; {n}");
    }
    Claim {
        id: spec.id.clone(),
        statement: spec.statement.clone(),
        paper_figure: spec.paper_figure.clone(),
        paper_value: spec.paper_value.clone(),
        observed,
        verdict: match (ok, noise) {
            (true, _) => Verdict::Agrees,
            (false, Some(_)) => Verdict::WithinNoise,
            (false, None) => Verdict::Differs,
        },
        number: spec.check.number(src),
    }
}

#[cfg(test)]
mod tests;
