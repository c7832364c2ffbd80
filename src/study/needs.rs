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
    /// The mesh stiffness of every case and the stiffness model.
    pub stiffness: bool,
    /// The dynamic simulation and signal analysis of every case.
    pub dynamics: bool,
    /// Contact analyses: (field of the step count, steps per revolution).
    pub contacts: Vec<(String, u32)>,
    /// Fig. 5 contact-ratio studies.
    pub ratio_studies: Vec<Fig5Cases>,
    /// Crack lengths (m) the stiffness model must represent, with the field that asks.
    pub cracks: Vec<(String, f64)>,
}

impl Needs {
    /// The path of `name` inside the current item.
    pub fn path(&self, name: &str) -> String {
        format!("{}.{name}", self.at)
    }

    /// The contact analysis at `steps`, asked by the field `name` of the current item.
    pub fn contact(&mut self, name: &str, steps: u32) {
        let field = self.path(name);
        self.contacts.push((field, steps));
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
            self.ratio_studies.push(Fig5Cases::paper());
        }
    }

    /// A crack length asked for by the field `name` of the current item.
    pub fn crack(&mut self, name: &str, length: f64) {
        let field = self.path(name);
        self.cracks.push((field, length));
    }
}
