//! Font sizes and text metrics shared by every figure (plots and heat maps).

pub(crate) const FONT: &str = "sans-serif";
/// Title and subtitle font sizes (px) and the widths they may take.
pub(crate) const TITLE_PX: u32 = 20;
pub(crate) const SUBTITLE_PX: u32 = 15;
pub(crate) const LEGEND_PX: u32 = 14;
pub(crate) const TICK_PX: u32 = 15;
pub(crate) const DESC_PX: u32 = 17;
/// A generous estimate of the advance of one character of DejaVu Sans, in font sizes.
pub(crate) const CHAR_EM: f64 = 0.62;

/// The width (px) `text` takes at font size `px` (plotters writes font sizes divided by 1.24).
pub(crate) fn text_width(text: &str, px: u32) -> f64 {
    text.chars().count() as f64 * CHAR_EM * px as f64 / 1.24
}
