//! Signal processing: noise and residual, the paper's Table 5 indicators, spectra, and the
//! standard gear condition indicators (paper §5, docs/model.md §4.8, §5).

mod chacha;
pub mod condition;
pub mod indicators;
pub mod noise;
pub mod spectrum;
