//! The wave flume (`cases/wave_flume.toml`): the waves a piston makes against the wave it
//! was asked for and second-order Stokes theory, at gauges along the flume, over windows
//! fixed by the wave's group speed before any run: from the ramp's end (and one period
//! more) after the wave has reached the gauge, to the first time a reflection from the
//! absorbing zone's start could be back. Then the reflection coefficient of the absorbing
//! zone, by the two-gauge method of Goda & Suzuki (1976) on the flume's last two gauges,
//! against the same flume with its zone taken out (a vertical wall; at the full level
//! only), over the window
//! between the reflection's return and the paddle's re-reflection's; the paddle's seal;
//! and the height's decay along the flume.

use super::{Context, Error, Report, Row};
use crate::case::MotionSpec;
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;
use crate::waves::analysis::{Record, incident_and_reflected};
use crate::waves::wavemaker::PaddleKind;
use crate::waves::{Paddle, RegularWave};
use std::f64::consts::TAU;

/// The targets at the case's own spacing (fractions): the height within 5 % of
/// the target, the period within 1 %, the mean level within 1 % of H, the profile within
/// 10 % of H RMS of second-order Stokes theory, the absorbing zone's reflection at most
/// 10 %.
const HEIGHT: f64 = 0.05;
const PERIOD: f64 = 0.01;
const MEAN: f64 = 0.01;
const PROFILE: f64 = 0.10;
const REFLECTION: f64 = 0.10;

/// Periods a window must hold for a gauge to be compared (the five).
const PERIODS: f64 = 5.0;

/// A run's gauge records and the deepest any fluid particle stood behind the paddle's
/// face (m; negative: none did).
struct Flume {
    records: Vec<(String, f64, Record)>,
    behind: f64,
    particles: usize,
}

/// Runs `sim` to its end, reading every gauge at each multiple of the gauge interval
/// (the first step at or after it, as `gauges.csv` does) and watching the paddle's seal.
fn run(ctx: &Context, mut sim: Simulation, paddle: &str) -> Result<Flume, Error> {
    let gauges: Vec<(String, f64, f64)> = sim
        .case
        .gauges
        .iter()
        .map(|(n, g)| (n.clone(), g.x, sim.case.gauge_level(g).unwrap_or(f64::NAN)))
        .collect();
    let interval = sim
        .case
        .output
        .gauge_interval
        .unwrap_or(sim.case.time.output_interval);
    let half_width = match &sim.case.bodies[paddle].shape {
        crate::case::BodyShape::Box { half_extents } => half_extents[0],
        _ => 0.0,
    };
    let mut records = vec![Record::default(); gauges.len()];
    let mut next = 0.0;
    let mut behind = f64::NEG_INFINITY;
    let mut read = |s: &Simulation| {
        // The paddle's back face, where it moves now: fluid there has leaked round it.
        if let Some(b) = s.bodies().iter().find(|b| b.name == paddle) {
            let back = b.position.x - half_width;
            for p in &s.fluid.pos {
                behind = behind.max(back - p.x);
            }
        }
        if s.time >= next * interval {
            for ((_, x, level), r) in gauges.iter().zip(records.iter_mut()) {
                r.t.push(s.time);
                r.eta
                    .push(s.surface_height(*x).map_or(f64::NAN, |y| y - level));
            }
            next = (s.time / interval).floor() + 1.0;
        }
    };
    read(&sim);
    let end = sim.case.time.end;
    sim.advance_to(end, &mut read)
        .map_err(|e| ctx.run_error(e))?;
    Ok(Flume {
        records: gauges
            .into_iter()
            .zip(records)
            .map(|((n, x, _), r)| (n, x, r))
            .collect(),
        behind,
        particles: sim.fluid.len(),
    })
}

pub fn flume(ctx: &Context) -> Result<Report, Error> {
    let quick = ["discretization.dx=0.02"];
    let sim = ctx.simulation(&quick, &[])?;
    let case = &sim.case;
    let (paddle, spec) = case
        .bodies
        .iter()
        .find_map(|(n, b)| match &b.motion {
            Some(MotionSpec::Piston(w)) => Some((n.clone(), w.clone())),
            _ => None,
        })
        .ok_or_else(|| Error::Mismatch {
            case: ctx.name.clone(),
            key: "bodies.*.motion (a piston)".into(),
            actual: 0.0,
            expected: 1.0,
        })?;
    let maker = Paddle::new(&spec, PaddleKind::Piston, case.g());
    let wave: RegularWave = maker.wave;
    let face = case
        .water_in_front(&paddle)
        .map_or(0.0, |c| c.x - case.discretization.dx);
    let dx = sim.scheme().dx;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let target = |full: f64| ctx.target(full, dx, dx_full);
    // Where a reflection can start: the absorbing zone's near edge; the far wall (the
    // water's end) for the flume without it.
    let zone_start = case
        .damping
        .values()
        .map(|d| d.x[0].min(d.x[1]))
        .fold(f64::INFINITY, f64::min);
    let wall = case
        .fluid
        .blocks
        .iter()
        .map(|b| b.max[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let (cg, period, ramp) = (wave.group_speed(), wave.period, spec.ramp * spec.period);
    let end = case.time.end;
    let label = format!("{} (dx = {dx} m)", ctx.name);

    let zoned = run(ctx, sim, &paddle)?;
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    let mut decay = Vec::new();
    for (name, x, record) in &zoned.records {
        let from = x / cg + ramp + period;
        let to = ((2.0 * zone_start - x) / cg).min(end);
        if to - from < PERIODS * period {
            continue;
        }
        let window = record.window(from, to);
        let Some(stats) = window.stats() else {
            continue;
        };
        decay.push((*x, stats.height));
        let at = format!("gauge {name} (x = {x} m, {from:.1}–{to:.1} s)");
        rows.push(Row {
            case: label.clone(),
            quantity: format!("wave height, {at}"),
            measure: format!("|H - {}| / H, {} waves", wave.height, stats.waves),
            error: (stats.height - wave.height).abs() / wave.height,
            target: Some(target(HEIGHT)),
        });
        rows.push(Row {
            case: label.clone(),
            quantity: format!("wave period, {at}"),
            measure: format!("|T - {}| / T, zero up-crossings", wave.period),
            error: (stats.period - wave.period).abs() / wave.period,
            target: Some(target(PERIOD)),
        });
        rows.push(Row {
            case: label.clone(),
            quantity: format!("mean level, {at}"),
            measure: "|mean η| / H over whole waves".into(),
            error: stats.mean.abs() / wave.height,
            target: Some(target(MEAN)),
        });
        // Theory in the phase the paddle gives it, and the record's own best phase.
        let distance = x - face;
        let theory = |t: f64| maker.theory(distance, t);
        let rms = (window
            .t
            .iter()
            .zip(&window.eta)
            .map(|(&t, &e)| (e - theory(t)).powi(2))
            .sum::<f64>()
            / window.t.len() as f64)
            .sqrt();
        rows.push(Row {
            case: label.clone(),
            quantity: format!("profile against 2nd-order Stokes, {at}"),
            measure: "RMS(η - η_Stokes) / H, the paddle's phase".into(),
            error: rms / wave.height,
            target: Some(target(PROFILE)),
        });
        let (_, fitted) = window.stokes_fit(&wave);
        let lag = libm::remainder(fitted - (wave.k * distance - maker.phase), TAU);
        rows.push(Row {
            case: label.clone(),
            quantity: format!("phase against the paddle's (< 0: early), {at}"),
            measure: "(best-fit phase − (k x − φ)) / 2π".into(),
            error: lag / TAU,
            target: None,
        });
        plots.push(gauge_plot(
            format!("wave_flume_{name}"),
            format!("Gauge {name} at x = {x} m: SPH against 2nd-order Stokes"),
            record,
            Series {
                label: format!("2nd-order Stokes, H = {} m, T = {} s", wave.height, period),
                points: window.t.iter().map(|&t| (t, theory(t))).collect(),
                markers: false,
            },
        ));
    }
    // The height's decay along the flume: the slope of ln H over x, per wavelength.
    if decay.len() >= 2 {
        let pts: Vec<(f64, f64)> = decay.iter().map(|&(x, h)| (x, libm::log(h))).collect();
        let n = pts.len() as f64;
        let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
        let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
        let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
            / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
        rows.push(Row {
            case: label.clone(),
            quantity: format!(
                "height lost per wavelength L = {:.3} m (numerical dissipation)",
                wave.length()
            ),
            measure: "1 - exp(L d(ln H)/dx), gauges above".into(),
            error: 1.0 - libm::exp(slope * wave.length()),
            target: None,
        });
    }
    rows.push(Row {
        case: label.clone(),
        quantity: "fluid behind the paddle's back face (its seal)".into(),
        measure: "deepest fluid particle behind it / dx, every step".into(),
        error: (zoned.behind / dx).max(0.0),
        target: Some(0.0),
    });

    // Reflection: the last two gauges, with the zone and with the wall alone.
    let pair: Vec<&(String, f64, Record)> = zoned.records.iter().rev().take(2).collect();
    if let [far, near] = pair[..] {
        let spacing = far.1 - near.1;
        let from = (2.0 * wall - near.1) / cg + ramp + period;
        let to = ((2.0 * wall + near.1) / cg).min(end);
        let whole = ((to - from) / period).floor();
        let span = (from, from + whole * period);
        let kr = |flume: &Flume| {
            let rec = |i: usize| &flume.records[flume.records.len() - 2 + i].2;
            let (i, r) = incident_and_reflected(rec(0), rec(1), spacing, &wave, span);
            r / i
        };
        let at = format!(
            "gauges {} and {} (x = {} and {} m, {:.1}–{:.1} s)",
            near.0, far.0, near.1, far.1, span.0, span.1
        );
        rows.push(Row {
            case: label.clone(),
            quantity: format!("reflection coefficient with the absorbing zone, {at}"),
            measure: "a_R / a_I, Goda & Suzuki (1976)".into(),
            error: kr(&zoned),
            target: Some(target(REFLECTION)),
        });
        // The bare wall is a report, run at the full level only: at the quick level it
        // would double the tests' longest run.
        if ctx.level == super::Level::Full {
            let walled_sim = ctx.simulation_of(&quick, without_damping)?;
            let walled = run(ctx, walled_sim, &paddle)?;
            rows.push(Row {
                case: label.clone(),
                quantity: format!("reflection coefficient of the vertical wall alone, {at}"),
                measure: "a_R / a_I, Goda & Suzuki (1976)".into(),
                error: kr(&walled),
                target: None,
            });
        }
    }
    Ok(Report {
        rows,
        plots,
        particles: zoned.particles,
        wall_time: 0.0,
    })
}

/// The experiment's gauges and where they stood (m), and its wave's period (s) and the
/// structure that reflected its waves (from x = 4.0 m), from the table's header.
const CIEMITO_GAUGES: [(&str, f64, usize); 2] = [("WG1", 1.38, 2), ("WG2", 2.83, 3)];
const CIEMITO_PERIOD: f64 = 1.0;
const CIEMITO_STRUCTURE: f64 = 4.0;

/// The RMS deviation of a gauge from a measured record, as a fraction of the measured
/// height (trough to crest) over the window: the target of a generated profile.
const MEASURED: f64 = 0.10;

/// A piston driven by the CIEMito experiment's measured signal (`cases/wavemaker_file.toml`)
/// against the elevations measured at its first two gauges, the SPH gauge read at the
/// experiment's times, from the time the waves' front has reached the gauge (at the group
/// speed, after the signal starts) and a period more, to the time a reflection from the
/// experiment's structure could be back.
pub fn measured_signal(ctx: &Context) -> Result<Report, Error> {
    // 16 particles over the 0.31 m depth (the case's 0.01 m gives 31).
    let quick = ["discretization.dx=0.019375"];
    let sim = ctx.simulation(&quick, &[])?;
    let dx = sim.scheme().dx;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let case = sim.case.clone();
    let paddle = case
        .bodies
        .iter()
        .find(|(_, b)| matches!(b.motion, Some(MotionSpec::File(_))))
        .map(|(n, _)| n.clone())
        .ok_or_else(|| Error::Mismatch {
            case: ctx.name.clone(),
            key: "bodies.*.motion (a file)".into(),
            actual: 0.0,
            expected: 1.0,
        })?;
    let Some(water) = case.water_in_front(&paddle) else {
        return Err(Error::Mismatch {
            case: ctx.name.clone(),
            key: "fluid.blocks (water in front of the paddle)".into(),
            actual: 0.0,
            expected: 1.0,
        });
    };
    let face = water.x - dx;
    let depth = water.top - water.bottom;
    super::expect_param(ctx, "the still level in front of the paddle", depth, 0.31)?;
    let exp = super::reference::table(super::reference::CIEMITO);
    let start = exp.iter().find(|r| r[1] != 0.0).map_or(0.0, |r| r[0]);
    let cg = RegularWave::new(0.05, CIEMITO_PERIOD, depth, case.g()).group_speed();
    let flume = run(ctx, sim, &paddle)?;
    let label = format!("{} (dx = {dx} m)", ctx.name);
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    for (name, x, col) in CIEMITO_GAUGES {
        let Some((_, _, record)) = flume.records.iter().find(|(n, _, _)| n == name) else {
            continue;
        };
        let from = start + (x - face) / cg + CIEMITO_PERIOD;
        let to = start + (2.0 * CIEMITO_STRUCTURE - face - x) / cg;
        // The SPH record at the experiment's times (linear between its own samples,
        // 0.02 s apart against the table's 0.1 s).
        let at = |t: f64| {
            let k = record
                .t
                .partition_point(|&s| s <= t)
                .clamp(1, record.t.len() - 1);
            let (t0, t1) = (record.t[k - 1], record.t[k]);
            let f = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
            record.eta[k - 1] + f * (record.eta[k] - record.eta[k - 1])
        };
        let pairs: Vec<(f64, f64, f64)> = exp
            .iter()
            .filter(|r| (from..=to).contains(&r[0]))
            .map(|r| (r[0], r[col], at(r[0])))
            .collect();
        if pairs.len() < 2 {
            continue;
        }
        let (lo, hi) = pairs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let rms =
            (pairs.iter().map(|p| (p.2 - p.1).powi(2)).sum::<f64>() / pairs.len() as f64).sqrt();
        rows.push(Row {
            case: label.clone(),
            quantity: format!(
                "elevation against the experiment, gauge {name} (x = {x} m, {from:.1}–{to:.1} s)"
            ),
            measure: format!("RMS(η - η_exp) / H_exp, H_exp = {:.4} m", hi - lo),
            error: rms / (hi - lo),
            target: Some(ctx.target(MEASURED, dx, dx_full)),
        });
        plots.push(gauge_plot(
            format!("wavemaker_file_{name}"),
            format!("Gauge {name} at x = {x} m: SPH against the CIEMito experiment"),
            record,
            Series {
                label: "experiment (CIEMito)".into(),
                points: exp.iter().map(|r| (r[0], r[col])).collect(),
                markers: true,
            },
        ));
    }
    rows.push(Row {
        case: label,
        quantity: "fluid behind the paddle's back face (its seal)".into(),
        measure: "deepest fluid particle behind it / dx, every step".into(),
        error: (flume.behind / dx).max(0.0),
        target: Some(0.0),
    });
    Ok(Report {
        rows,
        plots,
        particles: flume.particles,
        wall_time: 0.0,
    })
}

/// A gauge's record against its reference, η over t.
fn gauge_plot(stem: String, title: String, record: &Record, reference: Series) -> Plot {
    let sph = Series {
        label: "SPH".into(),
        points: record
            .t
            .iter()
            .copied()
            .zip(record.eta.iter().copied())
            .collect(),
        markers: false,
    };
    Plot {
        stem,
        title,
        x_label: "t (s)".into(),
        y_label: "η (m)".into(),
        series: vec![sph, reference],
    }
}

/// The case's text with its `[damping.*]` tables taken out.
fn without_damping(source: &str) -> String {
    let mut out = String::new();
    let mut skipping = false;
    for line in source.lines() {
        let t = line.trim_start();
        if t.starts_with('[') {
            skipping = t.starts_with("[damping.");
        }
        if !skipping {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}
