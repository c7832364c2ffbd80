//! Trends over the axes of a parameter grid: `x:` picks the axis along the plot, `series:` a
//! second axis with one line per value. Without them a trend draws every case of its sweep
//! at the case's x, as one line.

use crate::experiment::{InputError, ItemCheck, Sweep};
use crate::scenarios::short_num;

/// The axes a trend is drawn over (indices into the sweep's axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TrendAxes {
    pub x: Option<usize>,
    pub series: Option<usize>,
}

/// One line of a trend: its label (None for the only line) and its (x, case) points in x order.
pub struct Line {
    pub label: Option<String>,
    pub points: Vec<(f64, usize)>,
}

impl TrendAxes {
    /// Checks `x` and `series` against the grid of `sweep`: both its axes, different, and
    /// together naming at most one case per point (the grid's other axes would mix into one line).
    pub fn validate(
        cx: &ItemCheck,
        sweep: usize,
        x: &Option<String>,
        series: &Option<String>,
    ) -> Result<Self, InputError> {
        let sw = &cx.exp.sweeps[sweep];
        let series = match series {
            Some(name) => Some(cx.axis(sweep, name, "series")?),
            None => None,
        };
        let x = match (x, series) {
            (Some(name), _) => Some(cx.axis(sweep, name, "x")?),
            // `series` alone: x along the first other axis
            (None, Some(s)) => Some((0..sw.axes.len()).find(|&j| j != s).ok_or_else(|| {
                cx.err(
                    "series",
                    format!(
                        "sweep `{}` has one axis: there is no other axis for x",
                        sw.id
                    ),
                    None,
                )
            })?),
            (None, None) => None,
        };
        if let (Some(a), Some(b)) = (x, series)
            && a == b
        {
            return Err(cx.err(
                "series",
                format!("`{}` is already the x axis", sw.axes[a].parameter),
                Some("choose another axis of the grid for the lines".into()),
            ));
        }
        let axes = Self { x, series };
        if let Some(xa) = x {
            let mut seen: Vec<(u64, u64, usize)> = Vec::new();
            for (k, c) in sw.cases.iter().enumerate() {
                let key = (
                    c.coords[xa].to_bits(),
                    series.map(|s| c.coords[s].to_bits()).unwrap_or(0),
                );
                if let Some(&(_, _, first)) = seen.iter().find(|(a, b, _)| (*a, *b) == key) {
                    let others: Vec<&str> = (0..sw.axes.len())
                        .filter(|&j| Some(j) != x && Some(j) != series)
                        .map(|j| sw.axes[j].parameter.as_str())
                        .collect();
                    return Err(cx.err(
                        if series.is_some() { "series" } else { "x" },
                        format!(
                            "cases {first} ({}) and {k} ({}) fall on the same point: the grid's other axes ({}) would mix into one line",
                            sw.cases[first].label,
                            c.label,
                            others.join(", ")
                        ),
                        Some(if series.is_none() && !others.is_empty() {
                            format!("give `series: {}`, or a grid of these axes only", others[0])
                        } else {
                            "use a grid of these axes only".into()
                        }),
                    ));
                }
                seen.push((key.0, key.1, k));
            }
        }
        Ok(axes)
    }

    /// The x-axis label of the trend.
    pub fn x_label<'a>(&self, sw: &'a Sweep) -> &'a str {
        match self.x {
            Some(a) => &sw.axes[a].label,
            None => &sw.x_label,
        }
    }

    /// The x of case `c`.
    pub fn x_of(&self, sw: &Sweep, c: usize) -> f64 {
        match self.x {
            Some(a) => sw.cases[c].coords[a],
            None => sw.cases[c].x,
        }
    }

    /// The lines of the trend: one per value of the series axis (in the grid's order), each
    /// in x order; without `x:` and `series:` one line of every case in case order.
    pub fn lines(&self, sw: &Sweep) -> Vec<Line> {
        let Some(xa) = self.x else {
            return vec![Line {
                label: None,
                points: sw.cases.iter().enumerate().map(|(k, c)| (c.x, k)).collect(),
            }];
        };
        let values: Vec<Option<f64>> = match self.series {
            Some(s) => sw.axes[s].values.iter().map(|&v| Some(v)).collect(),
            None => vec![None],
        };
        values
            .into_iter()
            .map(|v| {
                let mut points: Vec<(f64, usize)> = sw
                    .cases
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| match (v, self.series) {
                        (Some(v), Some(s)) => c.coords[s].to_bits() == v.to_bits(),
                        _ => true,
                    })
                    .map(|(k, c)| (c.coords[xa], k))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                Line {
                    label: match (v, self.series) {
                        (Some(v), Some(s)) => Some(value_label(&sw.axes[s].label, v)),
                        _ => None,
                    },
                    points,
                }
            })
            .collect()
    }
}

/// "Shaft frequency 20 Hz" from the axis label "Shaft frequency (Hz)" and 20.
pub fn value_label(axis_label: &str, v: f64) -> String {
    match axis_label.rsplit_once(" (") {
        Some((name, unit)) => format!("{name} {} {}", short_num(v), unit.trim_end_matches(')')),
        None => format!("{axis_label} {}", short_num(v)),
    }
}
