//! What the analysis stage must compute ([`Needs`]): the one rule for which stages run, asked
//! for by the outputs and claims.

use crate::contact::Fig5Cases;

/// Default angle steps of the contact analysis behind a scalar contact-ratio claim without a
/// `contact_points` output (0.01°).
pub const DEFAULT_CONTACT_STEPS: u32 = 36_000;

/// What the analysis stage must compute, and which field of the experiment asked for it (for the
/// preflight's messages).
#[derive(Debug, Default)]
pub struct Needs {
    /// The field path of the item being asked (`outputs[2]`).
    pub(super) at: String,
    /// The sweep whose pair and model the current item reads (its `sweep:`); None: the
    /// experiment's.
    pub sweep: Option<usize>,
    /// The mesh stiffness of every case and the stiffness model.
    pub stiffness: bool,
    /// The dynamic simulation and signal analysis of every case.
    pub dynamics: bool,
    /// Contact analyses: (field of the step count, the sweep whose pair, steps per revolution).
    pub contacts: Vec<(String, Option<usize>, u32)>,
    /// Fig. 5 contact-ratio studies (of the pair of the sweep, None: the experiment's).
    pub ratio_studies: Vec<(Option<usize>, Fig5Cases)>,
    /// Crack lengths (m) the stiffness model must represent, with the field that asks and the
    /// sweep whose model.
    pub cracks: Vec<(String, Option<usize>, f64)>,
    /// Every case's mesh stiffness kept for the outputs and metrics of K_T. Without it, a
    /// dynamic experiment's stiffness of a crack state lives only while it is simulated.
    pub stiffness_cases: bool,
    /// Spectra of every case, reduced to the peak in the analysis band and the peak counts of
    /// `peak_bands` (docs/model.md §5.2).
    pub spectra: bool,
    /// Bands (Hz) whose shaft-order peaks are counted in every case.
    pub peak_bands: Vec<[f64; 2]>,
    /// The cases whose full signals an output draws; every other case is reduced to its
    /// summary as soon as it is analysed.
    pub kept: Vec<Kept>,
}

/// Cases whose full signals (clean, noisy and, where asked, spectra) are kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kept {
    pub sweep: usize,
    /// One case, or every case of the sweep.
    pub case: Option<usize>,
    /// With the spectra of both signals.
    pub spectra: bool,
}

impl Needs {
    /// The path of `name` inside the current item.
    pub fn path(&self, name: &str) -> String {
        format!("{}.{name}", self.at)
    }

    /// The contact analysis at `steps`, asked by the field `name` of the current item.
    pub fn contact(&mut self, name: &str, steps: u32) {
        let field = self.path(name);
        self.contacts.push((field, self.sweep, steps));
    }

    /// The experiment's contact analysis: the first one asked for, else one at the default steps.
    pub fn any_contact(&mut self, name: &str) {
        if self.contacts.is_empty() {
            self.contact(name, DEFAULT_CONTACT_STEPS);
        }
    }

    /// The experiment's Fig. 5 study: the first one asked for, else the paper's cases.
    pub fn any_ratio_study(&mut self) {
        if self.ratio_studies.is_empty() {
            self.ratio_studies.push((None, Fig5Cases::paper()));
        }
    }

    /// The full signals of case `case` of sweep `sweep` (with spectra when `spectra`).
    pub fn keep_case(&mut self, sweep: usize, case: usize, spectra: bool) {
        self.dynamics = true;
        self.kept.push(Kept {
            sweep,
            case: Some(case),
            spectra,
        });
    }

    /// The full signals of every case of sweep `sweep`.
    pub fn keep_sweep(&mut self, sweep: usize) {
        self.dynamics = true;
        self.kept.push(Kept {
            sweep,
            case: None,
            spectra: false,
        });
    }

    /// The count of shaft-order peaks in `band` (Hz) of every case.
    pub fn peak_band(&mut self, band: [f64; 2]) {
        self.dynamics = true;
        self.spectra = true;
        if !self.peak_bands.contains(&band) {
            self.peak_bands.push(band);
        }
    }

    /// Whether case `case` of sweep `sweep` keeps its full signals: None if not, else whether
    /// with spectra.
    pub fn keeps(&self, sweep: usize, case: usize) -> Option<bool> {
        self.kept
            .iter()
            .filter(|k| k.sweep == sweep && k.case.is_none_or(|c| c == case))
            .map(|k| k.spectra)
            .reduce(|a, b| a || b)
    }

    /// A crack length asked for by the field `name` of the current item.
    pub fn crack(&mut self, name: &str, length: f64) {
        let field = self.path(name);
        self.cracks.push((field, self.sweep, length));
    }

    /// [`Needs::crack`] for each length of the list field `name` (`name[k]`).
    pub fn crack_list(&mut self, name: &str, lengths: &[f64]) {
        for (k, &q) in lengths.iter().enumerate() {
            self.crack(&format!("{name}[{k}]"), q);
        }
    }
}
