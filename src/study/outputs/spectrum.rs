//! `spectrum`: the amplitude spectrum of one case, with its largest peaks labelled and the
//! peaks of a band counted (paper Figs. 33–40).

use super::kind::{Built, Kind, Labels, Meta, capitalise, figure, series, table};
use crate::experiment::{InputError, ItemCheck};
use crate::format;
use crate::results::{Annotation, FigureKind, SeriesStyle};
use crate::signal::spectrum::{BandPeak, MinProminence, SpectralPeak};
use crate::study::error::StudyError;
use crate::study::data::StudyData;
use crate::study::metric::SignalKind;
use crate::study::needs::Needs;
use crate::units;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Raw {
    sweep: String,
    case: usize,
    signal: SignalKind,
    band_khz: Option<[f64; 2]>,
    label_peaks: Option<u32>,
    count_peaks_khz: Option<[f64; 2]>,
    /// The peaks the paper marks on its figure: [frequency (kHz), amplitude (µm)] each.
    paper_peaks: Option<Vec<[f64; 2]>>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    sweep: usize,
    case: usize,
    signal: SignalKind,
    /// Displayed band (Hz).
    band: [f64; 2],
    label_peaks: u32,
    /// Band (Hz) in which peaks are counted.
    count_band: Option<[f64; 2]>,
    /// The paper's marked peaks: (frequency Hz, amplitude m).
    paper_peaks: Vec<(f64, f64)>,
}

/// The peaks the figure marks.
pub struct Data {
    /// The largest peaks of the displayed band, at least a fraction of the band apart.
    labelled: Vec<SpectralPeak>,
    /// The peak of the analysis band.
    band_peak: Option<BandPeak>,
    /// The counted peaks of `count_band`.
    counted: Option<Vec<SpectralPeak>>,
}

impl Kind for Spectrum {
    const NAME: &'static str = "spectrum";
    const LABELS: Labels = Labels::Figure;
    type Raw = Raw;
    type Data = Data;

    fn validate(raw: Raw, cx: &ItemCheck) -> Result<Self, InputError> {
        let s = cx.sweep(&raw.sweep, "sweep")?;
        let band = cx.band(raw.band_khz.unwrap_or([0.0, 20.0]), "band_khz")?;
        let count_band = match raw.count_peaks_khz {
            Some(b) => Some(cx.band(b, "count_peaks_khz")?),
            None => None,
        };
        let label_peaks = cx.int(raw.label_peaks.unwrap_or(0), "label_peaks", 0, 50, "")?;
        let mut paper_peaks = Vec::new();
        for (i, [f, a]) in raw.paper_peaks.unwrap_or_default().into_iter().enumerate() {
            let hz = units::khz(f);
            if !(hz >= band[0] && hz <= band[1] && a.is_finite() && a >= 0.0) {
                return Err(cx.err(
                    &format!("paper_peaks[{i}]"),
                    "a marked peak must lie in the displayed band with an amplitude ≥ 0",
                    Some("write [frequency in kHz, amplitude in µm]".into()),
                ));
            }
            paper_peaks.push((hz, units::um(a)));
        }
        Ok(Self {
            sweep: s,
            case: cx.case(s, raw.case, "case")?,
            signal: raw.signal,
            band,
            label_peaks,
            count_band,
            paper_peaks,
        })
    }

    fn needs(&self, n: &mut Needs) {
        n.keep_case(self.sweep, self.case, true);
    }

    fn analyse(&self, d: &StudyData) -> Result<Data, StudyError> {
        let exp = d.exp;
        let spec = d.kept(self.sweep, self.case)?.spectrum(self.signal)?;
        let band = self.band;
        let prom = MinProminence::RelativeToBandMax(exp.analysis.peak_prominence_ratio);
        let mut labelled: Vec<SpectralPeak> = Vec::new();
        if self.label_peaks > 0 {
            // the largest peaks, at least a fraction of the band apart so that each label
            // marks a distinct peak rather than a neighbouring shaft harmonic
            let min_sep = (band[1] - band[0]) / (2.0 * self.label_peaks as f64);
            let mut all = spec.peaks(band[0], band[1], prom);
            all.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
            for p in all {
                if labelled.len() < self.label_peaks as usize
                    && labelled
                        .iter()
                        .all(|c| (c.frequency - p.frequency).abs() >= min_sep)
                {
                    labelled.push(p);
                }
            }
            labelled.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
        }
        let ab = exp.analysis.spectrum_band;
        Ok(Data {
            labelled,
            band_peak: spec.band_peak(ab[0], ab[1]),
            counted: self
                .count_band
                .map(|cb| {
                    let shaft = exp.operating_of(self.sweep, self.case).shaft_frequency;
                    spec.harmonic_peaks(shaft, cb[0], cb[1], prom)
                }),
        })
    }

    fn build(&self, m: &Meta, d: &StudyData, data: Data) -> Result<Built, StudyError> {
        let exp = d.exp;
        let sw = &exp.sweeps[self.sweep];
        let spec = d.kept(self.sweep, self.case)?.spectrum(self.signal)?;
        let band = self.band;
        let bins = spec.bins_in(band[0], band[1]);
        let mut f = figure(
            m,
            FigureKind::Spectrum,
            {
                // a band narrower than the analysis band is a zoom, and the title says so
                let ab = exp.analysis.spectrum_band;
                let zoom = if band[0] > ab[0] || band[1] < ab[1] {
                    format!(
                        ", zoom on {}–{} kHz",
                        format::num(units::to_khz(band[0])),
                        format::num(units::to_khz(band[1]))
                    )
                } else {
                    String::new()
                };
                format!(
                    "Spectrum of the {} signal{zoom} — {}, {}",
                    self.signal.word(),
                    sw.label,
                    sw.cases[self.case].label
                )
            },
            "Frequency (kHz)",
            "Amplitude (µm)",
        );
        f.series.push(series(
            format!("{} spectrum", capitalise(self.signal.word())),
            SeriesStyle::Line,
            bins.clone()
                .map(|k| units::to_khz(spec.frequency(k)))
                .collect(),
            bins.map(|k| units::to_um(spec.amplitude[k])).collect(),
        ));
        f.x_range = Some([units::to_khz(band[0]), units::to_khz(band[1])]);
        f.highlight = self.count_band.map(|b| [units::to_khz(b[0]), units::to_khz(b[1])]);
        let shaft = exp.operating_of(self.sweep, self.case).shaft_frequency;
        for p in &data.labelled {
            let h = p.harmonic(shaft);
            f.annotations.push(Annotation {
                x: units::to_khz(p.frequency),
                y: units::to_um(p.amplitude),
                text: format!(
                    "{} kHz = {}×{} Hz: {} µm",
                    format::sig(units::to_khz(p.frequency), 4),
                    h.order,
                    format::num(shaft),
                    format::sig(units::to_um(p.amplitude), 2)
                ),
            });
        }
        if let Some(bp) = &data.band_peak {
            let ab = exp.analysis.spectrum_band;
            f.notes.push(format!(
                "Peak of the spectrum in {}–{} kHz: {} µm at {} kHz. Single-sided amplitude 2|X|/N of the {}-sample record, no window, Δf = {} Hz.",
                format::num(units::to_khz(ab[0])),
                format::num(units::to_khz(ab[1])),
                format::sig(units::to_um(bp.amplitude), 3),
                format::sig(units::to_khz(bp.frequency), 4),
                spec.n,
                format::num(spec.df())
            ));
        }
        if let (Some(cb), Some(peaks)) = (self.count_band, &data.counted) {
            for (k, p) in peaks.iter().enumerate() {
                f.annotations.push(Annotation {
                    x: units::to_khz(p.frequency),
                    y: units::to_um(p.amplitude),
                    text: format!("({})", k + 1),
                });
            }
            f.notes.push(format!(
                "{} peaks in {}–{} kHz: local maxima of the shaft-order spectrum (the bins at multiples of the shaft frequency) with a prominence (as scipy defines it) of at least {} % of the band's largest shaft-order amplitude; {} cracked teeth.",
                peaks.len(),
                format::num(units::to_khz(cb[0])),
                format::num(units::to_khz(cb[1])),
                format::num(units::to_percent(exp.analysis.peak_prominence_ratio)),
                sw.cases[self.case].cracks.cracked_teeth()
            ));
        }
        let tables = self
            .paper_table(m, spec, shaft, &mut f)
            .into_iter()
            .collect();
        Ok(Built {
            figures: vec![f],
            tables,
        })
    }
}

impl Spectrum {
    /// The paper's marked peaks as markers on the figure and, in a table under it, beside our
    /// amplitude at the same frequency (nearest bin).
    fn paper_table(
        &self,
        m: &Meta,
        spec: &crate::signal::spectrum::Spectrum,
        shaft: f64,
        f: &mut crate::results::Figure,
    ) -> Option<crate::results::Table> {
        if self.paper_peaks.is_empty() {
            return None;
        }
        let paper = m.paper_figure.as_deref().unwrap_or("");
        f.series.push(series(
            format!("Paper Fig. {paper}: marked peaks"),
            SeriesStyle::Markers,
            self.paper_peaks.iter().map(|p| units::to_khz(p.0)).collect(),
            self.paper_peaks.iter().map(|p| units::to_um(p.1)).collect(),
        ));
        let mut t = table(
            m,
            "paper",
            format!("The peaks paper Fig. {paper} marks, beside our amplitude at the same frequency"),
            vec![
                "Frequency (kHz)".into(),
                "Shaft order".into(),
                "Paper (µm)".into(),
                "Ours (µm)".into(),
                "Ours vs paper (%)".into(),
            ],
        );
        for &(hz, amp) in &self.paper_peaks {
            let k = ((hz / spec.df()).round() as usize).min(spec.amplitude.len().saturating_sub(1));
            let ours = spec.amplitude[k];
            t.rows.push(vec![
                units::to_khz(hz).into(),
                (hz / shaft).round().into(),
                units::to_um(amp).into(),
                units::to_um(ours).into(),
                units::to_percent((ours - amp) / amp).into(),
            ]);
        }
        t.notes.push(format!(
            "Paper values: the data tips of its Fig. {paper} (amplitudes as its axis prints them, read as µm); ours: the bin nearest each frequency (Δf = {} Hz).",
            format::num(spec.df())
        ));
        Some(t)
    }
}
