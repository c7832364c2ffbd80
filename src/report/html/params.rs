//! Parameters and modelling assumptions in words: YAML field paths as names with units, values
//! without float noise, and the rows every experiment shares (printed once, in the appendix).

use super::*;

#[derive(Serialize, Clone, PartialEq)]
pub(super) struct RowView {
    pub(super) field: String,
    pub(super) value: String,
    pub(super) origin: String,
    pub(super) meaning: String,
}

/// Unit suffixes of the YAML field names and how the page writes them.
pub(super) const UNIT_SUFFIXES: [(&str, &str); 12] = [
    ("_n_s_per_m", "N·s/m"),
    ("_n_per_m", "N/m"),
    ("_kg_m2", "kg·m²"),
    ("_mm", "mm"),
    ("_deg", "°"),
    ("_khz", "kHz"),
    ("_hz", "Hz"),
    ("_nm", "N·m"),
    ("_pa", "Pa"),
    ("_kg", "kg"),
    ("_db", "dB"),
    ("_percent", "%"),
];

/// A field path in words: `gear_pair.pinion.fillet_radius_mm` → "Pinion: fillet radius (mm)".
pub(super) fn field_name(path: &str) -> String {
    let mut parts: Vec<&str> = path.split('.').collect();
    let leaf = parts.pop().unwrap_or(path);
    let (leaf, unit) = UNIT_SUFFIXES
        .iter()
        .find_map(|(suf, u)| leaf.strip_suffix(suf).map(|l| (l, Some(*u))))
        .unwrap_or((leaf, None));
    let words = |s: &str| s.replace('_', " ");
    let group = match parts.as_slice() {
        [] => String::new(),
        [.., last] if *last != "gear_pair" => format!("{}: ", capitalised(&words(last))),
        _ => String::new(),
    };
    let name = if group.is_empty() {
        capitalised(&words(leaf))
    } else {
        words(leaf)
    };
    match unit {
        Some(u) => format!("{group}{name} ({u})"),
        None => format!("{group}{name}"),
    }
}

pub(super) fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// A value as written in YAML, for people: numbers without float noise, lists as ranges, words
/// without underscores.
pub(super) fn field_value(v: &str) -> String {
    // the shortest form that reads back as the value written
    let short = |x: f64| -> String {
        (1..=6)
            .map(|d| format::sig(x, d))
            .find(|t| {
                t.parse::<f64>()
                    .is_ok_and(|y| (y - x).abs() <= 1e-9 * x.abs())
            })
            .unwrap_or_else(|| format::sig(x, 6))
    };
    if let Ok(x) = v.trim().parse::<f64>() {
        return short(x);
    }
    let items: Vec<&str> = v
        .split("- ")
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect();
    if v.trim_start().starts_with("- ") && items.iter().all(|p| p.parse::<f64>().is_ok()) {
        return items
            .iter()
            .map(|p| short(p.parse().unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
            .join("–");
    }
    v.replace('_', " ")
}

pub(super) fn rows_of_parameters(e: &ExperimentResult) -> Vec<RowView> {
    e.parameters
        .iter()
        .map(|p| RowView {
            field: field_name(&p.field),
            value: field_value(&p.value),
            origin: p.origin.clone(),
            meaning: String::new(),
        })
        .collect()
}

pub(super) fn rows_of_assumptions(e: &ExperimentResult) -> Vec<RowView> {
    e.assumptions
        .iter()
        .map(|a| RowView {
            field: field_name(&a.field),
            value: field_value(&a.value),
            origin: String::new(),
            meaning: a.meaning.clone(),
        })
        .collect()
}

/// The rows every list holds (in the first list's order).
pub(super) fn common(lists: &[Vec<RowView>]) -> Vec<RowView> {
    match lists.split_first() {
        Some((first, rest)) => first
            .iter()
            .filter(|r| rest.iter().all(|l| l.contains(r)))
            .cloned()
            .collect(),
        None => Vec::new(),
    }
}
