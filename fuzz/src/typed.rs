//! The structure-aware generator of the `typed` fuzz target (fuzz/fuzz_targets/typed.rs): a typed
//! experiment (gear pair, operating point, simulation, model choices, sweeps of cracks, a few
//! outputs and claims) whose numbers fall within, on the edge of and beyond the valid ranges of
//! docs/experiments.md, written as YAML over `base: base/paper.yaml` and run through loading,
//! validation and the physics preflight (`gearcrack check`, no dynamics). The invariant: no panic,
//! and every refusal names a field. tests/fuzz_corpus.rs replays fuzz/corpus/typed through
//! [`check`] too (this file is included there with `#[path]`, so `arbitrary` stays out of the
//! product build).

use arbitrary::{Arbitrary, Unstructured};
use serde_yaml::{Mapping, Value};
use std::path::Path;

/// A number for a field whose default is `d` and whose valid range is [`lo`, `hi`].
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Num {
    /// Near the paper's value: d·(0.5 … 1.5).
    Near(u8),
    /// Anywhere in the valid range.
    Range(u16),
    /// The ends of the range.
    Low,
    High,
    /// Beyond the range, by up to 100 % of its width.
    Above(u8),
    Below(u8),
    Nan,
    Inf,
    NegInf,
    Zero,
    NegZero,
    Subnormal,
    Max,
    Min,
    /// Any bit pattern.
    Raw(f64),
    /// Not a number at all.
    Text,
}

impl Num {
    pub fn get(self, d: f64, lo: f64, hi: f64) -> Value {
        let f = |x: u8| f64::from(x) / 255.0;
        let v = match self {
            Num::Near(x) => d * (0.5 + f(x)),
            Num::Range(x) => lo + (hi - lo) * f64::from(x) / 65535.0,
            Num::Low => lo,
            Num::High => hi,
            Num::Above(x) => hi + (hi - lo).max(1.0) * f(x),
            Num::Below(x) => lo - (hi - lo).max(1.0) * f(x),
            Num::Nan => f64::NAN,
            Num::Inf => f64::INFINITY,
            Num::NegInf => f64::NEG_INFINITY,
            Num::Zero => 0.0,
            Num::NegZero => -0.0,
            Num::Subnormal => 4.9e-324,
            Num::Max => f64::MAX,
            Num::Min => f64::MIN,
            Num::Raw(x) => x,
            Num::Text => return Value::String("twelve".into()),
        };
        Value::from(v)
    }
}

/// A whole number for a field whose default is `d` and whose valid range is [`lo`, `hi`].
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Int {
    /// Near the default: d − 8 … d + 7.
    Near(u8),
    Range(u32),
    Low,
    High,
    Above(u16),
    Below(u16),
    Raw(u64),
    Negative(i64),
    /// A fractional number where a whole one is meant.
    Fraction(u8),
    Text,
}

impl Int {
    pub fn get(self, d: i64, lo: i64, hi: i64) -> Value {
        let v = match self {
            Int::Near(x) => d.saturating_add(i64::from(x % 16) - 8),
            Int::Range(x) => {
                lo.saturating_add(i64::from(x) % hi.saturating_sub(lo).saturating_add(1).max(1))
            }
            Int::Low => lo,
            Int::High => hi,
            Int::Above(x) => hi.saturating_add(1 + i64::from(x)),
            Int::Below(x) => lo.saturating_sub(1 + i64::from(x)),
            Int::Raw(x) => return Value::from(x),
            Int::Negative(x) => x.min(-1),
            Int::Fraction(x) => return Value::from(d as f64 + 0.5 + f64::from(x)),
            Int::Text => return Value::String("many".into()),
        };
        Value::from(v)
    }
}

/// A text field: ordinary, empty, long, or hostile.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Text {
    Plain,
    Empty,
    Escapes,
    Formula,
    Markup,
    Long(u16),
}

impl Text {
    pub fn get(self) -> Value {
        Value::String(match self {
            Text::Plain => "A typed experiment".into(),
            Text::Empty => String::new(),
            Text::Escapes => "\u{1b}[31mred\u{1b}[0m \u{7}\r\u{0}".into(),
            Text::Formula => "=HYPERLINK(\"http://x\")".into(),
            Text::Markup => "<script>alert(1)</script>&amp;\"'".into(),
            Text::Long(n) => "x".repeat(usize::from(n % 4096)),
        })
    }
}

/// An id of a sweep, output or claim.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Id {
    /// The n-th of a few ordinary names.
    Name(u8),
    Empty,
    Long,
    Path,
    Spaces,
}

impl Id {
    pub fn get(self) -> Value {
        Value::String(match self {
            Id::Name(n) => format!("id-{}", n % 4),
            Id::Empty => String::new(),
            Id::Long => "a".repeat(300),
            Id::Path => "../../etc/passwd".into(),
            Id::Spaces => "two words".into(),
        })
    }
}

/// A reference to a sweep: one of those generated (by index) or another name.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum SweepRef {
    Index(u8),
    Other(Id),
}

/// One of a few names of a closed set (a signal, a quantity, a metric …), or a wrong one.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub struct Choice(u8);

impl Choice {
    pub fn of(self, names: &[&str]) -> Value {
        let i = usize::from(self.0);
        Value::String(names.get(i).copied().unwrap_or("unheard_of").into())
    }
}

#[derive(Arbitrary, Debug)]
pub struct Gear {
    teeth: Option<Int>,
    fillet_radius_mm: Option<Num>,
    backup_ratio: Option<Num>,
    bore_radius_mm: Option<Num>,
    mass_kg: Option<Num>,
    inertia_kg_m2: Option<Num>,
    profile_shift_coefficient: Option<Num>,
}

#[derive(Arbitrary, Debug)]
pub struct Pair {
    module_mm: Option<Num>,
    pressure_angle_deg: Option<Num>,
    addendum_coefficient: Option<Num>,
    clearance_coefficient: Option<Num>,
    face_width_mm: Option<Num>,
    youngs_modulus_pa: Option<Num>,
    poisson_ratio: Option<Num>,
    rack_tip_radius_coefficient: Option<Num>,
    pinion: Option<Gear>,
    gear: Option<Gear>,
}

#[derive(Arbitrary, Debug)]
pub struct CrackPath {
    path_length_mm: Option<Num>,
    angle_deg: Option<Num>,
}

#[derive(Arbitrary, Debug)]
pub struct Operating {
    input_torque_nm: Option<Num>,
    load_torque_nm: Option<Num>,
    shaft_frequency_hz: Option<Num>,
    friction_coefficient: Option<Num>,
    bearing_stiffness_n_per_m: Option<Num>,
    bearing_damping_n_s_per_m: Option<Num>,
    mesh_damping_n_s_per_m: Option<Num>,
}

#[derive(Arbitrary, Debug)]
pub struct Simulation {
    sample_rate_hz: Option<Num>,
    revolutions: Option<Int>,
    kept_revolutions: Option<Int>,
    snr_db: Option<Num>,
    seed: Option<Int>,
    phase_offset_steps: Option<Num>,
    /// Small by default: the preflight tabulates the healthy mesh stiffness with this many points.
    stiffness_grid_points: Option<Int>,
}

#[derive(Arbitrary, Debug)]
pub struct Model {
    crack_model: Option<Choice>,
    crack_orientation: Option<Choice>,
    root_fillet: Option<Choice>,
    elasticity: Option<Choice>,
    initial_conditions: Option<Choice>,
}

#[derive(Arbitrary, Debug)]
pub struct Crack {
    tooth: Int,
    clp_percent: Option<Num>,
    crack_length_mm: Option<Num>,
}

#[derive(Arbitrary, Debug)]
pub struct Case {
    label: Option<Text>,
    x: Option<Num>,
    cracks: Vec<Crack>,
}

#[derive(Arbitrary, Debug)]
pub enum Cracks {
    Single {
        tooth: Option<Int>,
        clp_percent: Vec<Num>,
    },
    Scenario {
        number: Int,
        clp_percent: Option<Num>,
        max_cracked_teeth: Option<Int>,
        step_percent: Option<Num>,
        cases: Option<Int>,
    },
    Cases(Vec<Case>),
}

#[derive(Arbitrary, Debug)]
pub struct Sweep {
    id: Id,
    label: Option<Text>,
    cracks: Cracks,
}

const SIGNALS: &[&str] = &["residual", "original"];
const QUANTITIES: &[&str] = &["value", "percent_change", "normalised"];
const METRICS: &[&str] = &[
    "rms",
    "peak",
    "ku",
    "cf",
    "spectral_peak",
    "kt_min",
    "kt_max_drop",
];

#[derive(Arbitrary, Debug)]
pub enum OutputKind {
    ToothDrawing {
        clp_percent: Option<Vec<Num>>,
    },
    ContactPoints {
        angle_steps: Option<Int>,
    },
    ContactRatioStudy {
        pinion_teeth: Vec<Int>,
        gear_ratios: Vec<Int>,
        step_margin: Option<Num>,
    },
    StiffnessRatio {
        clp_percent: Vec<Num>,
        positions: Option<Int>,
        fit_degree: Option<Int>,
    },
    MeshStiffness {
        sweep: SweepRef,
        cases: Vec<Int>,
        time: bool,
        range: Option<(Num, Num)>,
    },
    StiffnessSummary {
        sweeps: Vec<SweepRef>,
    },
    CrackCases {
        sweep: SweepRef,
    },
    NaturalFrequencies,
    TimeSignal {
        sweep: SweepRef,
        case: Int,
        signal: Choice,
    },
    IndicatorTrend {
        sweep: SweepRef,
        signal: Choice,
        quantity: Choice,
    },
    Spectrum {
        sweep: SweepRef,
        case: Int,
        signal: Choice,
        band_khz: Option<(Num, Num)>,
        label_peaks: Option<Int>,
    },
    SpectralPeakTrend {
        sweeps: Vec<SweepRef>,
        signal: Choice,
        quantity: Choice,
        fit_degree: Option<Int>,
    },
}

#[derive(Arbitrary, Debug)]
pub struct Output {
    id: Id,
    title: Option<Text>,
    kind: OutputKind,
}

#[derive(Arbitrary, Debug)]
pub enum ClaimKind {
    Scalar {
        metric: Choice,
        expected: Option<Num>,
        tolerance_percent: Option<Num>,
        at_most: Option<Num>,
    },
    Monotonic {
        sweep: SweepRef,
        metrics: Vec<Choice>,
        increasing: bool,
        from_case: Option<Int>,
        to_case: Option<Int>,
    },
    Fit {
        sweep: SweepRef,
        metric: Choice,
        degree: Int,
        min_r2: Num,
    },
    Values {
        sweep: SweepRef,
        case: Int,
        expected: Vec<(Choice, Num)>,
        tolerance_percent: Num,
    },
}

#[derive(Arbitrary, Debug)]
pub struct Claim {
    id: Id,
    statement: Text,
    kind: ClaimKind,
}

/// A typed experiment over `base/paper.yaml`.
#[derive(Arbitrary, Debug)]
pub struct Experiment {
    title: Text,
    pair: Option<Pair>,
    crack_path: Option<CrackPath>,
    operating: Option<Operating>,
    simulation: Option<Simulation>,
    model: Option<Model>,
    sweeps: Vec<Sweep>,
    outputs: Vec<Output>,
    claims: Vec<Claim>,
}

/// A mapping from (key, value) pairs, leaving out the absent ones.
fn map<const N: usize>(fields: [(&str, Option<Value>); N]) -> Value {
    let mut m = Mapping::new();
    for (k, v) in fields {
        if let Some(v) = v {
            m.insert(Value::String(k.into()), v);
        }
    }
    Value::Mapping(m)
}

fn list<T>(items: &[T], f: impl Fn(&T) -> Value) -> Value {
    Value::Sequence(items.iter().take(12).map(f).collect())
}

fn gear(g: &Gear, teeth: i64, mass: f64, inertia: f64) -> Value {
    map([
        ("teeth", g.teeth.map(|n| n.get(teeth, 5, 1000))),
        (
            "fillet_radius_mm",
            g.fillet_radius_mm.map(|n| n.get(0.4, 0.0, 100.0)),
        ),
        (
            "backup_ratio",
            g.backup_ratio.map(|n| n.get(3.3, 0.0, 100.0)),
        ),
        (
            "bore_radius_mm",
            g.bore_radius_mm.map(|n| n.get(7.65, 0.0, 10000.0)),
        ),
        ("mass_kg", g.mass_kg.map(|n| n.get(mass, 0.0, 1e6))),
        (
            "inertia_kg_m2",
            g.inertia_kg_m2.map(|n| n.get(inertia, 0.0, 1e6)),
        ),
        (
            "profile_shift_coefficient",
            g.profile_shift_coefficient.map(|n| n.get(0.0, -1.0, 1.5)),
        ),
    ])
}

impl Experiment {
    fn sweep_name(&self, r: SweepRef) -> Value {
        match r {
            SweepRef::Index(i) if !self.sweeps.is_empty() => {
                self.sweeps[usize::from(i) % self.sweeps.len()].id.get()
            }
            SweepRef::Index(_) => Value::String("none".into()),
            SweepRef::Other(id) => id.get(),
        }
    }

    /// The experiment as the YAML value of a file of experiments/.
    pub fn to_yaml(&self) -> Value {
        let pair = self.pair.as_ref().map(|p| {
            map([
                ("module_mm", p.module_mm.map(|n| n.get(2.0, 0.0, 100.0))),
                (
                    "pressure_angle_deg",
                    p.pressure_angle_deg.map(|n| n.get(20.0, 10.0, 35.0)),
                ),
                (
                    "addendum_coefficient",
                    p.addendum_coefficient.map(|n| n.get(1.0, 0.0, 2.0)),
                ),
                (
                    "clearance_coefficient",
                    p.clearance_coefficient.map(|n| n.get(0.25, 0.0, 1.0)),
                ),
                (
                    "face_width_mm",
                    p.face_width_mm.map(|n| n.get(20.0, 0.0, 10000.0)),
                ),
                (
                    "youngs_modulus_pa",
                    p.youngs_modulus_pa.map(|n| n.get(2e11, 0.0, 1e13)),
                ),
                (
                    "poisson_ratio",
                    p.poisson_ratio.map(|n| n.get(0.3, 0.0, 0.4999)),
                ),
                (
                    "rack_tip_radius_coefficient",
                    p.rack_tip_radius_coefficient.map(|n| n.get(0.38, 0.0, 1.0)),
                ),
                (
                    "pinion",
                    p.pinion.as_ref().map(|g| gear(g, 25, 0.3083, 9.633e-5)),
                ),
                (
                    "gear",
                    p.gear.as_ref().map(|g| gear(g, 30, 0.4439, 1.998e-4)),
                ),
            ])
        });
        let crack_path = self.crack_path.as_ref().map(|c| {
            map([
                (
                    "path_length_mm",
                    c.path_length_mm.map(|n| n.get(3.8, 0.0, 100.0)),
                ),
                ("angle_deg", c.angle_deg.map(|n| n.get(20.0, 0.0, 89.0))),
            ])
        });
        let operating = self.operating.as_ref().map(|o| {
            map([
                (
                    "input_torque_nm",
                    o.input_torque_nm.map(|n| n.get(50.0, 0.0, 1e6)),
                ),
                (
                    "load_torque_nm",
                    o.load_torque_nm.map(|n| n.get(60.0, 59.4, 60.6)),
                ),
                (
                    "shaft_frequency_hz",
                    o.shaft_frequency_hz.map(|n| n.get(40.0, 0.0, 10000.0)),
                ),
                (
                    "friction_coefficient",
                    o.friction_coefficient.map(|n| n.get(0.06, 0.0, 1.0)),
                ),
                (
                    "bearing_stiffness_n_per_m",
                    o.bearing_stiffness_n_per_m
                        .map(|n| n.get(6.56e8, 0.0, 1e14)),
                ),
                (
                    "bearing_damping_n_s_per_m",
                    o.bearing_damping_n_s_per_m.map(|n| n.get(1.8e3, 0.0, 1e9)),
                ),
                (
                    "mesh_damping_n_s_per_m",
                    o.mesh_damping_n_s_per_m.map(|n| n.get(67.0, 0.0, 1e9)),
                ),
            ])
        });
        let simulation = self.simulation.as_ref().map(|s| {
            map([
                (
                    "sample_rate_hz",
                    s.sample_rate_hz.map(|n| n.get(400000.0, 0.0, 1e8)),
                ),
                ("revolutions", s.revolutions.map(|n| n.get(3, 2, 100))),
                (
                    "kept_revolutions",
                    s.kept_revolutions.map(|n| n.get(2, 1, 99)),
                ),
                (
                    "snr_db",
                    s.snr_db.map(|n| n.get(20.0, -20.0, f64::INFINITY)),
                ),
                ("seed", s.seed.map(|n| n.get(2018, 0, i64::MAX))),
                (
                    "phase_offset_steps",
                    s.phase_offset_steps.map(|n| n.get(0.37, 0.0, 1.0)),
                ),
                (
                    "stiffness_grid_points",
                    s.stiffness_grid_points.map(|n| n.get(101, 11, 100001)),
                ),
            ])
        });
        let model = self.model.as_ref().map(|m| {
            map([
                (
                    "crack_model",
                    m.crack_model.map(|c| c.of(&["parallel", "oblique"])),
                ),
                (
                    "crack_orientation",
                    m.crack_orientation.map(|c| c.of(&["downward", "upward"])),
                ),
                (
                    "root_fillet",
                    m.root_fillet.map(|c| c.of(&["circular", "rack_generated"])),
                ),
                (
                    "elasticity",
                    m.elasticity
                        .map(|c| c.of(&["plane_stress", "plane_strain"])),
                ),
                (
                    "initial_conditions",
                    m.initial_conditions.map(|c| c.of(&["zero", "static"])),
                ),
            ])
        });
        let sweeps = list(&self.sweeps, |s| self.sweep(s));
        let outputs = list(&self.outputs, |o| self.output(o));
        let claims = list(&self.claims, |c| self.claim(c));
        map([
            ("title", Some(self.title.get())),
            ("base", Some(Value::String("base/paper.yaml".into()))),
            ("gear_pair", pair),
            ("crack_path", crack_path),
            ("operating", operating),
            ("simulation", simulation),
            ("model", model),
            ("sweeps", Some(sweeps)),
            ("outputs", Some(outputs)),
            ("claims", Some(claims)),
        ])
    }

    fn sweep(&self, s: &Sweep) -> Value {
        let clp = |n: &Num| n.get(30.0, 0.0, 100.0);
        let (key, value) = match &s.cracks {
            Cracks::Single { tooth, clp_percent } => (
                "single_crack",
                map([
                    ("tooth", tooth.map(|t| t.get(1, 1, 25))),
                    ("clp_percent", Some(list(clp_percent, clp))),
                ]),
            ),
            Cracks::Scenario {
                number,
                clp_percent,
                max_cracked_teeth,
                step_percent,
                cases,
            } => (
                "scenario",
                map([
                    ("number", Some(number.get(1, 1, 4))),
                    ("clp_percent", clp_percent.map(|n| clp(&n))),
                    (
                        "max_cracked_teeth",
                        max_cracked_teeth.map(|n| n.get(7, 1, 12)),
                    ),
                    ("step_percent", step_percent.map(|n| n.get(3.0, 0.0, 100.0))),
                    ("cases", cases.map(|n| n.get(10, 1, 25))),
                ]),
            ),
            Cracks::Cases(cases) => (
                "cases",
                list(cases, |c| {
                    map([
                        ("label", c.label.map(Text::get)),
                        ("x", c.x.map(|n| n.get(1.0, -1e6, 1e6))),
                        (
                            "cracks",
                            Some(list(&c.cracks, |k| {
                                map([
                                    ("tooth", Some(k.tooth.get(1, 1, 25))),
                                    ("clp_percent", k.clp_percent.map(|n| clp(&n))),
                                    (
                                        "crack_length_mm",
                                        k.crack_length_mm.map(|n| n.get(1.14, 0.0, 3.8)),
                                    ),
                                ])
                            })),
                        ),
                    ])
                }),
            ),
        };
        map([
            ("id", Some(s.id.get())),
            ("label", s.label.map(Text::get)),
            (key, Some(value)),
        ])
    }

    fn output(&self, o: &Output) -> Value {
        let sweeps = |r: &[SweepRef]| list(r, |&r| self.sweep_name(r));
        let pair = |(a, b): (Num, Num), hi: f64| {
            Value::Sequence(vec![a.get(0.0, 0.0, hi), b.get(hi, 0.0, hi)])
        };
        let (kind, fields): (&str, Vec<(&str, Option<Value>)>) = match &o.kind {
            OutputKind::ToothDrawing { clp_percent } => (
                "tooth_drawing",
                vec![(
                    "clp_percent",
                    clp_percent
                        .as_ref()
                        .map(|l| list(l, |n| n.get(30.0, 0.0, 100.0))),
                )],
            ),
            OutputKind::ContactPoints { angle_steps } => (
                "contact_points",
                vec![(
                    "angle_steps",
                    angle_steps.map(|n| n.get(36000, 7700, 1_000_000)),
                )],
            ),
            OutputKind::ContactRatioStudy {
                pinion_teeth,
                gear_ratios,
                step_margin,
            } => (
                "contact_ratio_study",
                vec![
                    (
                        "pinion_teeth",
                        Some(list(pinion_teeth, |n| n.get(20, 5, 200))),
                    ),
                    ("gear_ratios", Some(list(gear_ratios, |n| n.get(2, 1, 9)))),
                    ("step_margin", step_margin.map(|n| n.get(1.25, 1.0, 10.0))),
                ],
            ),
            OutputKind::StiffnessRatio {
                clp_percent,
                positions,
                fit_degree,
            } => (
                "stiffness_ratio",
                vec![
                    (
                        "clp_percent",
                        Some(list(clp_percent, |n| n.get(30.0, 0.0, 100.0))),
                    ),
                    ("positions", positions.map(|n| n.get(9, 2, 50))),
                    ("fit_degree", fit_degree.map(|n| n.get(6, 1, 12))),
                ],
            ),
            OutputKind::MeshStiffness {
                sweep,
                cases,
                time,
                range,
            } => (
                "mesh_stiffness",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("cases", Some(list(cases, |n| n.get(1, 0, 10)))),
                    (
                        "x_axis",
                        Some(Value::String(
                            if *time { "time_ms" } else { "angle_deg" }.into(),
                        )),
                    ),
                    ("range", range.map(|r| pair(r, 360.0))),
                ],
            ),
            OutputKind::StiffnessSummary { sweeps: s } => {
                ("stiffness_summary", vec![("sweeps", Some(sweeps(s)))])
            }
            OutputKind::CrackCases { sweep } => (
                "crack_cases",
                vec![("sweep", Some(self.sweep_name(*sweep)))],
            ),
            OutputKind::NaturalFrequencies => ("natural_frequencies", vec![]),
            OutputKind::TimeSignal {
                sweep,
                case,
                signal,
            } => (
                "time_signal",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("case", Some(case.get(1, 0, 10))),
                    ("signal", Some(signal.of(SIGNALS))),
                ],
            ),
            OutputKind::IndicatorTrend {
                sweep,
                signal,
                quantity,
            } => (
                "indicator_trend",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("signal", Some(signal.of(SIGNALS))),
                    ("quantity", Some(quantity.of(QUANTITIES))),
                ],
            ),
            OutputKind::Spectrum {
                sweep,
                case,
                signal,
                band_khz,
                label_peaks,
            } => (
                "spectrum",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("case", Some(case.get(1, 0, 10))),
                    ("signal", Some(signal.of(SIGNALS))),
                    ("band_khz", band_khz.map(|r| pair(r, 20.0))),
                    ("label_peaks", label_peaks.map(|n| n.get(5, 0, 50))),
                ],
            ),
            OutputKind::SpectralPeakTrend {
                sweeps: s,
                signal,
                quantity,
                fit_degree,
            } => (
                "spectral_peak_trend",
                vec![
                    ("sweeps", Some(sweeps(s))),
                    ("signal", Some(signal.of(SIGNALS))),
                    ("quantity", Some(quantity.of(QUANTITIES))),
                    ("fit_degree", fit_degree.map(|n| n.get(2, 1, 12))),
                ],
            ),
        };
        let mut m = Mapping::new();
        m.insert("kind".into(), kind.into());
        m.insert("id".into(), o.id.get());
        if let Some(t) = o.title {
            m.insert("title".into(), t.get());
        }
        for (k, v) in fields {
            if let Some(v) = v {
                m.insert(k.into(), v);
            }
        }
        Value::Mapping(m)
    }

    fn claim(&self, c: &Claim) -> Value {
        let (kind, fields): (&str, Vec<(&str, Option<Value>)>) = match &c.kind {
            ClaimKind::Scalar {
                metric,
                expected,
                tolerance_percent,
                at_most,
            } => (
                "scalar",
                vec![
                    (
                        "metric",
                        Some(metric.of(&[
                            "contact_ratio",
                            "contact_ratio_formula",
                            "contact_ratio_study_max_error_percent",
                        ])),
                    ),
                    ("expected", expected.map(|n| n.get(1.63, 0.0, 2.0))),
                    (
                        "tolerance_percent",
                        tolerance_percent.map(|n| n.get(0.5, 0.0, 100.0)),
                    ),
                    ("at_most", at_most.map(|n| n.get(0.2, 0.0, 100.0))),
                ],
            ),
            ClaimKind::Monotonic {
                sweep,
                metrics,
                increasing,
                from_case,
                to_case,
            } => (
                "monotonic",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("metrics", Some(list(metrics, |m| m.of(METRICS)))),
                    (
                        "direction",
                        Some(Value::String(
                            if *increasing {
                                "increasing"
                            } else {
                                "decreasing"
                            }
                            .into(),
                        )),
                    ),
                    ("from_case", from_case.map(|n| n.get(0, 0, 10))),
                    ("to_case", to_case.map(|n| n.get(5, 0, 10))),
                ],
            ),
            ClaimKind::Fit {
                sweep,
                metric,
                degree,
                min_r2,
            } => (
                "fit",
                vec![
                    ("sweep", Some(self.sweep_name(*sweep))),
                    ("metric", Some(metric.of(METRICS))),
                    ("degree", Some(degree.get(2, 1, 12))),
                    ("min_r2", Some(min_r2.get(0.9, 0.0, 1.0))),
                ],
            ),
            ClaimKind::Values {
                sweep,
                case,
                expected,
                tolerance_percent,
            } => {
                let mut m = Mapping::new();
                for (k, v) in expected.iter().take(8) {
                    m.insert(
                        k.of(&["rms_m", "peak_m", "ku", "cf", "kt_min_n_per_m"]),
                        v.get(1e-6, 0.0, 1.0),
                    );
                }
                (
                    "values",
                    vec![
                        ("sweep", Some(self.sweep_name(*sweep))),
                        ("case", Some(case.get(1, 0, 10))),
                        ("expected", Some(Value::Mapping(m))),
                        (
                            "tolerance_percent",
                            Some(tolerance_percent.get(10.0, 0.0, 100.0)),
                        ),
                    ],
                )
            }
        };
        let mut m = Mapping::new();
        m.insert("kind".into(), kind.into());
        m.insert("id".into(), c.id.get());
        m.insert("statement".into(), c.statement.get());
        for (k, v) in fields {
            if let Some(v) = v {
                m.insert(k.into(), v);
            }
        }
        Value::Mapping(m)
    }
}

/// Generates an experiment from the fuzzer's bytes, writes it as YAML of a file of
/// `experiments/` and checks it as `gearcrack check` does: no panic, and a refusal names a field.
/// Returns whether the experiment was accepted (`None` if the bytes give no experiment).
pub fn check(experiments: &Path, data: &[u8]) -> Option<bool> {
    let exp = Experiment::arbitrary_take_rest(Unstructured::new(data)).ok()?;
    let yaml = serde_yaml::to_string(&exp.to_yaml()).expect("a YAML value serialises");
    match gearcrack::study::check_bytes(&experiments.join("typed.yaml"), yaml.as_bytes()) {
        Ok(_) => Some(true),
        Err(e) => {
            assert!(
                e.field.is_some(),
                "a refusal without a field: {e}\n--- input:\n{yaml}"
            );
            Some(false)
        }
    }
}
