//! `peak_count`: the number of spectral peaks in a band equals the number of cracked teeth
//! (paper Figs. 35–38).

use super::kind::{ClaimKind, Head, Parsed, signal};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::study::metric::{MetricSource, SignalKind};
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    signal: Option<SignalKind>,
    band_khz: [f64; 2],
    cases: Vec<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PeakCount {
    pub sweep: usize,
    pub signal: SignalKind,
    /// Band in Hz.
    pub band: [f64; 2],
    pub cases: Vec<usize>,
}

impl ClaimKind for PeakCount {
    const NAME: &'static str = "peak_count";
    const PAPER_VALUE: bool = true;
    type Raw = Raw;

    fn validate(raw: Raw, head: &Head, cx: &ItemCheck) -> Result<Vec<Parsed<Self>>, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let band = cx.band(raw.band_khz, "band_khz")?;
        let check = PeakCount {
            sweep: s,
            signal: signal(raw.signal),
            band,
            cases: cx.cases(s, &raw.cases, "cases")?,
        };
        Ok(head.one(check, || "peaks = cracked teeth".into()))
    }

    fn needs(&self, n: &mut Needs) {
        n.peak_band(self.band);
    }

    fn decide(&self, src: &dyn MetricSource) -> Option<(String, bool)> {
        let mut ok = true;
        let mut parts = Vec::new();
        for &c in &self.cases {
            let n = src.peak_count(self.sweep, c, self.signal, self.band)?;
            let want = src.cracked_teeth(self.sweep, c);
            ok &= n == want;
            parts.push(format!("{want} cracks: {n} peaks"));
        }
        Some((
            format!(
                "peaks in {}–{} kHz: {}",
                format::sig(units::to_khz(self.band[0]), 3),
                format::sig(units::to_khz(self.band[1]), 3),
                parts.join(", ")
            ),
            ok,
        ))
    }
}
