//! The parameter sections (`gear_pair`, `crack_path`, `operating`, `simulation`, `model`,
//! `analysis`): field ranges and conversion to SI.

use super::error::InputError;
use super::locator::Locator;
use super::raw::*;
use super::types::*;
use crate::params::{
    CrackPathParams, FeCrack, GearParams, ISO53_RACK_TIP_RADIUS_COEFFICIENT, ModelOptions,
    OperatingParams, PairParams, RootFillet, SimulationParams, StiffnessMethod,
};
use crate::units;

/// The parameter sections of a merged experiment, converted and checked (the pair's geometric validity is checked by `study::preflight`).
pub(super) fn convert_params(ctx: &Locator, p: RawParams) -> Result<Parameters, InputError> {
    let root_fillet = p
        .model
        .as_ref()
        .and_then(|m| m.root_fillet)
        .unwrap_or(RootFillet::Circular);
    let pair = convert_pair(
        ctx,
        p.gear_pair.unwrap_or_default(),
        root_fillet,
        "gear_pair",
    )?;
    let model = convert_model(ctx, p.model.unwrap_or_default(), "model")?;
    let crack_path = convert_crack_path(ctx, p.crack_path.unwrap_or_default())?;
    let operating = convert_operating(ctx, p.operating.unwrap_or_default(), &pair)?;
    let simulation = convert_simulation(ctx, p.simulation.unwrap_or_default(), &operating)?;
    let analysis = convert_analysis(ctx, p.analysis.unwrap_or_default(), &simulation)?;
    Ok(Parameters {
        pair,
        crack_path,
        operating,
        simulation,
        model,
        analysis,
    })
}

fn convert_gear(ctx: &Locator, g: RawGear, path: &str) -> Result<GearParams, InputError> {
    let f = |name: &str| format!("{path}.{name}");
    let teeth = ctx.req(g.teeth, &f("teeth"))?;
    ctx.check_int(
        teeth,
        &f("teeth"),
        5,
        1000,
        " (without undercut a circular fillet needs Z ≥ 2 (h_a* − x)/sin²α0, 18 at 20° and x = 0; \
         model.root_fillet: rack_generated models undercut down to 12 teeth and fewer)",
    )?;
    let shift = g.profile_shift_coefficient.unwrap_or(0.0);
    ctx.check_num(shift, &f("profile_shift_coefficient"), -1.0, 1.5, false)?;
    let bore = match g.bore_radius_mm {
        Some(v) => {
            ctx.check_num(v, &f("bore_radius_mm"), 0.0, 1e4, true)?;
            Some(units::mm(v))
        }
        None => None,
    };
    Ok(GearParams {
        teeth,
        fillet_radius: units::mm(ctx.num(
            g.fillet_radius_mm,
            &f("fillet_radius_mm"),
            0.0,
            100.0,
            true,
        )?),
        backup_ratio: ctx.num(g.backup_ratio, &f("backup_ratio"), 0.0, 100.0, true)?,
        bore_radius: bore,
        mass: ctx.num(g.mass_kg, &f("mass_kg"), 0.0, 1e6, true)?,
        inertia: ctx.num(g.inertia_kg_m2, &f("inertia_kg_m2"), 0.0, 1e6, true)?,
        profile_shift: shift,
    })
}

/// `gear_pair` (or a sweep's merged `sweeps[i].gear_pair`: `at` is the field path of the section).
pub(super) fn convert_pair(
    ctx: &Locator,
    p: RawPair,
    root_fillet: RootFillet,
    at: &str,
) -> Result<PairParams, InputError> {
    let f = |name: &str| format!("{at}.{name}");
    let module = units::mm(ctx.num(p.module_mm, &f("module_mm"), 0.0, 100.0, true)?);
    let pressure_angle = units::deg(ctx.num(
        p.pressure_angle_deg,
        &f("pressure_angle_deg"),
        10.0,
        35.0,
        false,
    )?);
    Ok(PairParams {
        module,
        pressure_angle,
        addendum_coefficient: ctx.num(
            p.addendum_coefficient,
            &f("addendum_coefficient"),
            0.0,
            2.0,
            true,
        )?,
        clearance_coefficient: ctx.num(
            p.clearance_coefficient,
            &f("clearance_coefficient"),
            0.0,
            1.0,
            true,
        )?,
        face_width: units::mm(ctx.num(p.face_width_mm, &f("face_width_mm"), 0.0, 1e4, true)?),
        youngs_modulus: ctx.num(
            p.youngs_modulus_pa,
            &f("youngs_modulus_pa"),
            0.0,
            1e13,
            true,
        )?,
        poisson_ratio: ctx.num(p.poisson_ratio, &f("poisson_ratio"), 0.0, 0.4999, false)?,
        pinion: convert_gear(ctx, p.pinion.unwrap_or_default(), &f("pinion"))?,
        gear: convert_gear(ctx, p.gear.unwrap_or_default(), &f("gear"))?,
        root_fillet,
        rack_tip_radius_coefficient: {
            let v = p
                .rack_tip_radius_coefficient
                .unwrap_or(ISO53_RACK_TIP_RADIUS_COEFFICIENT);
            ctx.check_num(v, &f("rack_tip_radius_coefficient"), 0.0, 1.0, false)?;
            v
        },
    })
}

fn convert_crack_path(ctx: &Locator, c: RawCrackPath) -> Result<CrackPathParams, InputError> {
    Ok(CrackPathParams {
        path_length: units::mm(ctx.num(
            c.path_length_mm,
            "crack_path.path_length_mm",
            0.0,
            100.0,
            true,
        )?),
        angle: units::deg(ctx.num(c.angle_deg, "crack_path.angle_deg", 0.0, 89.0, true)?),
    })
}

pub(super) fn convert_operating(
    ctx: &Locator,
    o: RawOperating,
    pair: &PairParams,
) -> Result<OperatingParams, InputError> {
    let f = |name: &str| format!("operating.{name}");
    let input_torque = ctx.num(o.input_torque_nm, &f("input_torque_nm"), 0.0, 1e6, true)?;
    let ratio = pair.gear.teeth as f64 / pair.pinion.teeth as f64;
    let balanced = input_torque * ratio;
    let load_torque = match o.load_torque_nm {
        Some(t) => {
            ctx.check_num(t, &f("load_torque_nm"), 0.0, 1e7, true)?;
            if (t - balanced).abs() > 0.01 * balanced {
                return Err(ctx.err(
                    &f("load_torque_nm"),
                    format!(
                        "{t} N m does not balance the input torque: the paper's fixed-speed model needs T2 = T1·Zg/Zp = {balanced:.4} N m (within 1 %)"
                    ),
                    Some(format!("set load_torque_nm to {balanced:.4}, or leave it out to use that value")),
                ));
            }
            t
        }
        None => balanced,
    };
    Ok(OperatingParams {
        input_torque,
        load_torque,
        shaft_frequency: ctx.num(
            o.shaft_frequency_hz,
            &f("shaft_frequency_hz"),
            0.0,
            1e4,
            true,
        )?,
        friction_coefficient: ctx.num(
            o.friction_coefficient,
            &f("friction_coefficient"),
            0.0,
            1.0,
            false,
        )?,
        bearing_stiffness: ctx.num(
            o.bearing_stiffness_n_per_m,
            &f("bearing_stiffness_n_per_m"),
            0.0,
            1e14,
            true,
        )?,
        bearing_damping: ctx.num(
            o.bearing_damping_n_s_per_m,
            &f("bearing_damping_n_s_per_m"),
            0.0,
            1e9,
            false,
        )?,
        mesh_damping: ctx.num(
            o.mesh_damping_n_s_per_m,
            &f("mesh_damping_n_s_per_m"),
            0.0,
            1e9,
            false,
        )?,
    })
}

/// Longest kept record (samples) and longest simulation (steps) a run accepts.
const MAX_KEPT_SAMPLES: f64 = 2e6;
const MAX_STEPS: f64 = 2e7;

pub(super) fn convert_simulation(
    ctx: &Locator,
    s: RawSimulation,
    op: &OperatingParams,
) -> Result<SimulationParams, InputError> {
    let f = |name: &str| format!("simulation.{name}");
    let sample_rate = ctx.num(s.sample_rate_hz, &f("sample_rate_hz"), 0.0, 1e8, true)?;
    let revolutions = ctx.req(s.revolutions, &f("revolutions"))?;
    ctx.check_int(revolutions, &f("revolutions"), 2, 100, "")?;
    let kept = ctx.req(s.kept_revolutions, &f("kept_revolutions"))?;
    if kept == 0 || kept >= revolutions {
        return Err(ctx.err(
            &f("kept_revolutions"),
            format!(
                "{kept} kept revolutions must be at least 1 and fewer than the {revolutions} simulated revolutions (the first ones carry the start-up transient)"
            ),
            Some(format!("valid range: [1, {}]", revolutions.saturating_sub(1).max(1))),
        ));
    }
    let per_rev = sample_rate / op.shaft_frequency;
    if (per_rev - per_rev.round()).abs() > 1e-6 * per_rev.max(1.0) {
        return Err(ctx.err(
            &f("sample_rate_hz"),
            format!(
                "{sample_rate} Hz gives {per_rev:.6} samples per pinion revolution at {} Hz; it must be a whole number so that the record is exactly periodic (docs/model.md §4.7, §5.2)",
                op.shaft_frequency
            ),
            Some(format!(
                "use a multiple of the shaft frequency, e.g. {} Hz",
                (per_rev.round().max(1.0)) * op.shaft_frequency
            )),
        ));
    }
    if per_rev * kept as f64 > MAX_KEPT_SAMPLES || per_rev * revolutions as f64 > MAX_STEPS {
        return Err(ctx.err(
            &f("sample_rate_hz"),
            format!(
                "{} samples per revolution × {revolutions} revolutions is too long a simulation",
                per_rev.round()
            ),
            Some(format!(
                "keep sample_rate_hz × revolutions / shaft frequency ≤ {MAX_STEPS:e} steps and the kept record ≤ {MAX_KEPT_SAMPLES:e} samples"
            )),
        ));
    }
    let snr_db = ctx.req(s.snr_db, &f("snr_db"))?;
    if snr_db.is_nan() || snr_db < -20.0 {
        return Err(ctx.err(
            &f("snr_db"),
            format!("{snr_db} dB is out of range"),
            Some("valid range: [-20, .inf]; .inf means no noise".into()),
        ));
    }
    let grid = ctx.req(s.stiffness_grid_points, &f("stiffness_grid_points"))?;
    ctx.check_int(grid, &f("stiffness_grid_points"), 11, 100_001, "")?;
    let phase = ctx.req(s.phase_offset_steps, &f("phase_offset_steps"))?;
    if !(0.0..1.0).contains(&phase) {
        return Err(ctx.err(
            &f("phase_offset_steps"),
            format!("{phase} is out of range"),
            Some("valid range: [0, 1), a fraction of one time step".into()),
        ));
    }
    Ok(SimulationParams {
        sample_rate,
        revolutions,
        kept_revolutions: kept,
        snr_db,
        seed: ctx.req(s.seed, &f("seed"))?,
        phase_offset: phase,
        stiffness_grid_points: grid as usize,
    })
}

/// `model` (or a sweep's merged `sweeps[i].model`: `at` is the field path of the section).
pub(super) fn convert_model(
    ctx: &Locator,
    m: RawModel,
    at: &str,
) -> Result<ModelOptions, InputError> {
    let f = |name: &str| format!("{at}.{name}");
    Ok(ModelOptions {
        crack_model: ctx.req(m.crack_model, &f("crack_model"))?,
        crack_orientation: ctx.req(m.crack_orientation, &f("crack_orientation"))?,
        uncut_sections: ctx.req(m.uncut_sections, &f("uncut_sections"))?,
        elasticity: ctx.req(m.elasticity, &f("elasticity"))?,
        root_angle: ctx.req(m.root_angle, &f("root_angle"))?,
        friction_load: ctx.req(m.friction_load, &f("friction_load"))?,
        angle_ratio: ctx.req(m.angle_ratio, &f("angle_ratio"))?,
        initial_conditions: ctx.req(m.initial_conditions, &f("initial_conditions"))?,
        stiffness_method: m
            .stiffness_method
            .unwrap_or(StiffnessMethod::PotentialEnergy),
        fe_crack: m.fe_crack.unwrap_or(FeCrack::Slit),
    })
}

fn convert_analysis(
    ctx: &Locator,
    a: RawAnalysis,
    sim: &SimulationParams,
) -> Result<AnalysisParams, InputError> {
    let nyq = units::to_khz(sim.sample_rate / 2.0);
    let band = ctx.req(a.spectrum_band_khz, "analysis.spectrum_band_khz")?;
    Ok(AnalysisParams {
        spectrum_band: ctx.check_band(band, "analysis.spectrum_band_khz", nyq)?,
        peak_prominence_ratio: ctx.num(
            a.peak_prominence_ratio,
            "analysis.peak_prominence_ratio",
            0.0,
            1.0,
            true,
        )?,
        condition_max_frequency: units::khz(ctx.num(
            a.condition_max_frequency_khz,
            "analysis.condition_max_frequency_khz",
            0.0,
            nyq,
            true,
        )?),
    })
}
