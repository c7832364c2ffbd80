//! The one place where units change: YAML boundary values to SI, and SI to display units for
//! plots and tables. Field names in YAML carry the unit (`module_mm`); everything else is SI.

/// Millimetres to metres.
pub fn mm(v: f64) -> f64 {
    v * 1e-3
}

/// Degrees to radians.
pub fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// Kilohertz to hertz.
pub fn khz(v: f64) -> f64 {
    v * 1e3
}

/// Micrometres to metres (the paper's printed amplitudes, docs/model.md P3/P4).
pub fn um(v: f64) -> f64 {
    v * 1e-6
}

/// Milliseconds to seconds.
pub fn ms(v: f64) -> f64 {
    v * 1e-3
}

/// Percent to fraction.
pub fn percent(v: f64) -> f64 {
    v * 1e-2
}

/// Metres to millimetres, for display.
pub fn to_mm(v: f64) -> f64 {
    v * 1e3
}

/// Metres to micrometres, for display (the paper's "(m)" displacement axes are µm, docs/model.md P3/P4).
pub fn to_um(v: f64) -> f64 {
    v * 1e6
}

/// Radians to degrees, for display.
pub fn to_deg(v: f64) -> f64 {
    v.to_degrees()
}

/// Fraction to percent, for display.
pub fn to_percent(v: f64) -> f64 {
    v * 1e2
}

/// Hertz to kilohertz, for display.
pub fn to_khz(v: f64) -> f64 {
    v * 1e-3
}

/// Seconds to milliseconds, for display.
pub fn to_ms(v: f64) -> f64 {
    v * 1e3
}

/// N/m to 10⁸ N/m, the paper's stiffness axis unit.
pub fn to_1e8_n_per_m(v: f64) -> f64 {
    v * 1e-8
}

/// N/(mm·µm), the unit of the ISO 6336-1 tooth stiffnesses, to SI N/m² (stiffness per face width).
pub fn n_per_mm_um(v: f64) -> f64 {
    v * 1e9
}

/// N/m² (stiffness per face width) to N/(mm·µm), for display.
pub fn to_n_per_mm_um(v: f64) -> f64 {
    v * 1e-9
}
