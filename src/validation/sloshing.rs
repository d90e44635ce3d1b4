//! The sloshing tank (`cases/sloshing.toml`), a moving wall checked against linear
//! sloshing theory and the frames it moves in:
//!
//! - **Modes**: a short sway at the first mode's frequency (1¼ periods, stopping at rest
//!   at an extreme), then the free decay, whose period must be the first mode's of a
//!   rectangular tank, `ω₁² = g k tanh(k h)`, `k = π/L`, within 2 %, at two fill depths.
//! - **Resonance**: sways at the first mode's frequency and at half of it, from rest, over
//!   three periods of the mode: the response (the water's centre of mass in the tank's
//!   frame) against linear potential theory (the sum of the tank's odd modes forced by its
//!   acceleration), within 20 %: inviscid linear theory leaves out the nonlinearity,
//!   O(kη) ≈ 7 % at the resonant amplitudes here, and the artificial viscosity's decay,
//!   ≈ 8 % over the window; the ratio of the two responses is reported.
//! - **Frames**: the tank moving at constant velocity with its water against the tank at
//!   rest, step for step (the same steps, by `time.max_dt`): the particles' positions
//!   relative to the tank agree to round-off; and a tank under uniform acceleration `a`
//!   tilts its surface to `tan θ = a/g` within 1 %.
//! - **Walls**: no fluid particle through a moving wall at any step, on both wall models.
//!
//! The response is read from the water's centre of mass in the tank's frame, an integral
//! of the surface (`x_c = Σ_n −2 L β_n / (n² π² h)` for the odd modes' amplitudes `β_n`)
//! that needs no surface detection; it is smoothed over two acoustic round trips across
//! the tank (`4L/c`), which the tank's impulsive start sets ringing.

use super::{Context, Error, Report, Row};
use crate::error::RunError;
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;
use crate::waves::analysis::Record;
use std::f64::consts::PI;

/// The targets (fractions).
const MODE_PERIOD: f64 = 0.02;
const TILT: f64 = 0.01;
const LINEAR_THEORY: f64 = 0.20;
/// Positions relative to the tank, in dx: far below any physical difference (a wall that
/// ignored its velocity would move the water by V t, thousands of dx), far above round-off
/// (ε |x| per step, 10⁻¹² dx over a run), leaving room for its chaotic growth.
const GALILEAN: f64 = 1e-6;

/// The tank's inner width (m) and the still depth of the case file (m).
const WIDTH: f64 = 1.0;
const DEPTH: f64 = 0.5;

/// The first modes' angular frequencies: `ω_n² = g k_n tanh(k_n h)`, `k_n = nπ/L`.
fn omega(n: u32, g: f64, h: f64) -> f64 {
    let k = f64::from(n) * PI / WIDTH;
    (g * k * libm::tanh(k * h)).sqrt()
}

/// A run's record of the water's centre of mass in the tank's frame (m, from the tank's
/// centre), every step.
struct Slosh {
    record: Record,
    penetration: f64,
    mass: (f64, f64),
    particles: usize,
}

/// The fluid's mass, summed in the order of the particles' ids (their storage order
/// changes with the cells they are in; the sum must not).
fn mass(s: &Simulation) -> f64 {
    let mut m: Vec<(u32, f64)> = s
        .fluid
        .id
        .iter()
        .copied()
        .zip(s.fluid.mass.iter().copied())
        .collect();
    m.sort_by_key(|e| e.0);
    m.iter().map(|e| e.1).sum()
}

fn run(ctx: &Context, mut sim: Simulation) -> Result<Slosh, Error> {
    let mass0 = mass(&sim);
    let mut record = Record::default();
    let mut read = |s: &Simulation| {
        let origin = s
            .wall_frame("tank")
            .map_or(crate::math::Vec2::zeros(), |f| f.state.origin);
        let n = s.fluid.len() as f64;
        let mean = s.fluid.pos.iter().map(|p| p.x).sum::<f64>() / n;
        record.t.push(s.time);
        record.eta.push(mean - origin.x - 0.5 * WIDTH);
    };
    read(&sim);
    let end = sim.case.time.end;
    sim.advance_to(end, &mut read)
        .map_err(|e| ctx.run_error(e))?;
    Ok(Slosh {
        record,
        penetration: sim.health.max_wall_penetration,
        mass: (mass0, mass(&sim)),
        particles: sim.fluid.len(),
    })
}

/// `r` averaged over a centred window of `width` (s).
fn smoothed(r: &Record, width: f64) -> Record {
    let mut out = Record::default();
    let (mut lo, mut hi, mut sum) = (0usize, 0usize, 0.0);
    for k in 0..r.t.len() {
        while hi < r.t.len() && r.t[hi] <= r.t[k] + 0.5 * width {
            sum += r.eta[hi];
            hi += 1;
        }
        while r.t[lo] < r.t[k] - 0.5 * width {
            sum -= r.eta[lo];
            lo += 1;
        }
        out.t.push(r.t[k]);
        out.eta.push(sum / (hi - lo) as f64);
    }
    out
}

/// Linear potential theory's centre of mass for a tank swaying as `x = A sin ωt` from
/// rest (its velocity `Aω` at once, an impulse), at the times of `times`: each odd mode
/// `β̈ + ω_n² β = ω_n² K_n ẍ`, `K_n = 4L/(g n² π²)` (the static tilt's share of mode n),
/// integrated by RK4 on a step of a thousandth of the forcing's period.
fn linear_response(a: f64, w: f64, g: f64, h: f64, times: &[f64]) -> Vec<f64> {
    let modes: Vec<(f64, f64)> = [1u32, 3, 5, 7, 9]
        .iter()
        .map(|&n| {
            let nf = f64::from(n);
            (omega(n, g, h), 4.0 * WIDTH / (g * nf * nf * PI * PI))
        })
        .collect();
    let forcing = |t: f64| -a * w * w * libm::sin(w * t);
    let dt = 2.0 * PI / w / 1000.0;
    let mut out = Vec::with_capacity(times.len());
    // (β, β̇) of each mode; the impulse `ẍ = Aω δ(t)` starts each at β̇ = ω_n² K_n A ω.
    let mut state: Vec<(f64, f64)> = modes
        .iter()
        .map(|&(wn, k)| (0.0, wn * wn * k * a * w))
        .collect();
    let mut t = 0.0;
    let com = |s: &[(f64, f64)]| -> f64 {
        s.iter()
            .enumerate()
            .map(|(i, &(b, _))| {
                let n = (2 * i + 1) as f64;
                -2.0 * WIDTH * b / (n * n * PI * PI * h)
            })
            .sum()
    };
    for &target in times {
        while t + dt <= target {
            for (st, &(wn, k)) in state.iter_mut().zip(&modes) {
                let f = |t: f64, (b, v): (f64, f64)| (v, -wn * wn * b + wn * wn * k * forcing(t));
                let y = *st;
                let k1 = f(t, y);
                let k2 = f(t + 0.5 * dt, (y.0 + 0.5 * dt * k1.0, y.1 + 0.5 * dt * k1.1));
                let k3 = f(t + 0.5 * dt, (y.0 + 0.5 * dt * k2.0, y.1 + 0.5 * dt * k2.1));
                let k4 = f(t + dt, (y.0 + dt * k3.0, y.1 + dt * k3.1));
                *st = (
                    y.0 + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                    y.1 + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
                );
            }
            t += dt;
        }
        out.push(com(&state));
    }
    out
}

/// A record's points in mm.
fn mm(r: &Record) -> Vec<(f64, f64)> {
    r.t.iter()
        .zip(&r.eta)
        .map(|(&t, &e)| (t, 1e3 * e))
        .collect()
}

fn peak(r: &Record, from: f64, to: f64) -> f64 {
    r.window(from, to)
        .eta
        .iter()
        .fold(0.0f64, |m, e| m.max(e.abs()))
}

/// The case's text with the tank's motion line replaced and the still depth `h`.
fn variant(text: &str, motion: &str, h: f64) -> String {
    text.lines()
        .filter(|l| !(motion.is_empty() && l.starts_with("motion = ")))
        .map(|l| {
            if l.starts_with("motion = ") {
                format!("motion = {motion}")
            } else if l.starts_with("max = [1.0, 0.5]") {
                format!("max = [1.0, {h}]")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

pub(crate) fn validate(ctx: &Context) -> Result<Report, Error> {
    let quick = ["discretization.dx=0.02"];
    let base = ctx.simulation(&quick, &[])?;
    super::expect_param(
        ctx,
        "fluid.blocks.0.max[1]",
        super::block_max(&base, 1),
        DEPTH,
    )?;
    super::expect_param(
        ctx,
        "fluid.blocks.0.max[0]",
        super::block_max(&base, 0),
        WIDTH,
    )?;
    let (g, c, dx) = (base.case.g(), base.scheme().c0, base.scheme().dx);
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    drop(base);
    let label = |what: &str| format!("{}{what} (dx = {dx} m)", ctx.name);
    // Two round trips of sound across the tank.
    let acoustic = 2.0 * 2.0 * WIDTH / c;
    let mut rows = Vec::new();
    let mut plots = Vec::new();
    let mut particles = 0;

    // Modes: 1¼ periods of sway at the mode's frequency, then eight periods of decay.
    for h in [DEPTH, 0.5 * DEPTH] {
        let w1 = omega(1, g, h);
        let t1 = 2.0 * PI / w1;
        let motion = format!(
            "{{ type = \"oscillation\", amplitude = [0.005, 0.0], period = {t1}, cycles = 1.25 }}"
        );
        let end = 9.25 * t1;
        let sim = ctx.simulation_of(&quick, |text| {
            variant(text, &motion, h).replace("end = 10.0", &format!("end = {end}"))
        })?;
        let slosh = run(ctx, sim)?;
        particles = particles.max(slosh.particles);
        let decay = smoothed(&slosh.record, acoustic).window(1.25 * t1 + t1, end);
        let period = decay.stats().map_or(f64::NAN, |s| s.period);
        rows.push(Row {
            case: label(&format!(" h = {h} m")),
            quantity: format!(
                "free decay's period against the first mode's, T₁ = {t1:.4} s ({:.2}–{end:.2} s)",
                2.25 * t1
            ),
            measure: "|T − T₁| / T₁".into(),
            error: (period - t1).abs() / t1,
            target: Some(ctx.target(MODE_PERIOD, dx, dx_full)),
        });
        rows.push(ctx.walls_row_of(&label(&format!(" h = {h} m")), slosh.penetration));
        if h == DEPTH {
            plots.push(Plot {
                title: format!("Free decay after a short sway, h = {h} m"),
                x_label: "t (s)".into(),
                y_label: "centre of mass in the tank's frame (mm)".into(),
                series: vec![Series {
                    label: format!("SPH (dx = {dx} m)"),
                    points: mm(&slosh.record),
                    markers: false,
                }],
                stem: "sloshing_decay".into(),
            });
        }
    }

    // Resonance: three periods of the first mode, at its frequency and at half of it.
    let w1 = omega(1, g, DEPTH);
    let t1 = 2.0 * PI / w1;
    let end = 3.0 * t1;
    let mut peaks = Vec::new();
    for (name, w) in [("at ω₁", w1), ("at ω₁/2", 0.5 * w1)] {
        let a = 0.002;
        let motion = format!(
            "{{ type = \"oscillation\", amplitude = [{a}, 0.0], period = {} }}",
            2.0 * PI / w
        );
        let sim = ctx.simulation_of(&quick, |text| {
            variant(text, &motion, DEPTH).replace("end = 10.0", &format!("end = {end}"))
        })?;
        let slosh = run(ctx, sim)?;
        let sph = smoothed(&slosh.record, acoustic);
        let theory = Record {
            t: sph.t.clone(),
            eta: linear_response(a, w, g, DEPTH, &sph.t),
        };
        let theory = smoothed(&theory, acoustic);
        let (p_sph, p_lin) = (peak(&sph, 0.0, end), peak(&theory, 0.0, end));
        rows.push(Row {
            case: label(&format!(" sway {name}")),
            quantity: format!(
                "largest response over three periods of the mode (0–{end:.2} s) against \
                 linear theory ({:.3} mm)",
                1e3 * p_lin
            ),
            measure: "|max|x_c| − theory's| / theory's".into(),
            error: (p_sph - p_lin).abs() / p_lin,
            target: Some(LINEAR_THEORY),
        });
        if name == "at ω₁" {
            rows.push(Row {
                case: label(&format!(" sway {name}")),
                quantity: format!(
                    "growth: largest response in the third period over the first's (theory {:.2})",
                    peak(&theory, 2.0 * t1, end) / peak(&theory, 0.0, t1)
                ),
                measure: "ratio (reported)".into(),
                error: peak(&sph, 2.0 * t1, end) / peak(&sph, 0.0, t1),
                target: None,
            });
            rows.push(ctx.walls_row_of(&label(" sway at ω₁"), slosh.penetration));
            rows.push(mass_row(&label(" sway at ω₁"), slosh.mass));
            plots.push(Plot {
                title: "Sway at the first mode's frequency, from rest".into(),
                x_label: "t (s)".into(),
                y_label: "centre of mass in the tank's frame (mm)".into(),
                series: vec![
                    Series {
                        label: format!("SPH (dx = {dx} m)"),
                        points: mm(&sph),
                        markers: false,
                    },
                    Series {
                        label: "linear theory".into(),
                        points: mm(&theory),
                        markers: false,
                    },
                ],
                stem: "sloshing_resonance".into(),
            });
        }
        peaks.push((p_sph, p_lin));
    }
    rows.push(Row {
        case: label(""),
        quantity: format!(
            "response at ω₁ over that at ω₁/2, same amplitude (theory {:.1})",
            peaks[0].1 / peaks[1].1
        ),
        measure: "ratio (reported)".into(),
        error: peaks[0].0 / peaks[1].0,
        target: None,
    });

    // The repulsive particles hold the resonant sloshing too.
    {
        let motion =
            format!("{{ type = \"oscillation\", amplitude = [0.002, 0.0], period = {t1} }}");
        let sim = ctx.simulation_of(&quick, |text| {
            variant(text, &motion, DEPTH)
                .replace("end = 10.0", &format!("end = {end}"))
                .replace("model = \"adami\"", "model = \"monaghan_kos\"")
        })?;
        let slosh = run(ctx, sim)?;
        rows.push(ctx.walls_row_of(&label(" repulsive walls, sway at ω₁"), slosh.penetration));
        rows.push(mass_row(&label(" repulsive walls, sway at ω₁"), slosh.mass));
    }

    rows.push(galilean(ctx, &quick, dx)?);
    rows.extend(tilt(ctx, &quick, g, t1, dx)?);
    Ok(Report {
        rows,
        plots,
        particles,
        wall_time: 0.0,
    })
}

fn mass_row(label: &str, (before, after): (f64, f64)) -> Row {
    Row {
        case: label.to_string(),
        quantity: "fluid mass at the end against the start".into(),
        measure: "|Δm| / m".into(),
        error: (after - before).abs() / before,
        target: Some(0.0),
    }
}

/// The tank and its water moving at constant velocity against both at rest, the same
/// steps: positions relative to the tank, particle by particle (by id), after a slosh
/// started from a tilted surface.
fn galilean(ctx: &Context, quick: &[&str], dx: f64) -> Result<Row, Error> {
    let velocity = [0.6, 0.3];
    let end = 0.5;
    let edit = |moving: bool, max_dt: f64| {
        move |text: &str| {
            let motion = if moving {
                format!(
                    "{{ type = \"constant\", velocity = [{}, {}] }}",
                    velocity[0], velocity[1]
                )
            } else {
                // At rest: a fixed wall.
                String::new()
            };
            let block = if moving {
                format!(
                    "polygon = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.45], [0.0, 0.55]]\nvelocity = [{}, {}]",
                    velocity[0], velocity[1]
                )
            } else {
                "polygon = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.45], [0.0, 0.55]]".to_string()
            };
            variant(text, &motion, DEPTH)
                .replace("max = [1.0, 0.5]", &block)
                .replace("min = [0.0, 0.0]\n", "")
                .replace("end = 10.0", &format!("end = {end}\nmax_dt = {max_dt:e}"))
                // The f64 pair terms: the mixed precision's f32 lanes take velocities as
                // they are, to f32's round-off of the tank's speed.
                + "\n[scheme]\nprecision = \"double\"\n"
        }
    };
    // Both runs take the moving run's first step, halved: below every criterion of both.
    let probe = ctx.simulation_of(quick, edit(true, 1.0))?;
    let max_dt = 0.5 * probe.dt;
    drop(probe);
    let moving = ctx.simulation_of(quick, edit(true, max_dt))?;
    let resting = ctx.simulation_of(quick, edit(false, max_dt))?;
    let finish = |mut s: Simulation| -> Result<Simulation, Error> {
        s.advance_to(end, |_| {}).map_err(|e| ctx.run_error(e))?;
        Ok(s)
    };
    let (moving, resting) = (finish(moving)?, finish(resting)?);
    let origin = moving
        .wall_frame("tank")
        .map_or(crate::math::Vec2::zeros(), |f| f.state.origin);
    let by_id = |s: &Simulation, shift: crate::math::Vec2| {
        let mut v: Vec<(u32, crate::math::Vec2)> = s
            .fluid
            .id
            .iter()
            .zip(&s.fluid.pos)
            .map(|(&i, &p)| (i, p - shift))
            .collect();
        v.sort_by_key(|e| e.0);
        v
    };
    let (a, b) = (
        by_id(&moving, origin),
        by_id(&resting, crate::math::Vec2::zeros()),
    );
    let worst = if a.len() == b.len() && moving.step == resting.step {
        a.iter()
            .zip(&b)
            .map(|((_, p), (_, q))| (p - q).norm())
            .fold(0.0f64, f64::max)
            / dx
    } else {
        f64::NAN
    };
    Ok(Row {
        case: format!(
            "{} moving at [{}, {}] m/s (dx = {dx} m)",
            ctx.name, velocity[0], velocity[1]
        ),
        quantity: format!(
            "positions relative to the tank against the tank at rest, {} steps to {end} s",
            moving.step
        ),
        measure: "max |Δx| / dx".into(),
        error: worst,
        target: Some(GALILEAN),
    })
}

/// A tank under uniform acceleration, reached over three periods of the first mode,
/// averaged over two periods after one more, against `tan θ = a/g`, read two ways by
/// [`tilt_slopes`].
fn tilt(ctx: &Context, quick: &[&str], g: f64, t1: f64, dx: f64) -> Result<[Row; 2], Error> {
    let a = 0.05 * g;
    let ramp = 3.0 * t1;
    let (from, to) = (ramp + t1, ramp + 3.0 * t1);
    let motion =
        format!("{{ type = \"uniform_acceleration\", acceleration = [{a}, 0.0], ramp = {ramp} }}");
    let mut sim = ctx.simulation_of(quick, |text| {
        variant(text, &motion, DEPTH).replace("end = 10.0", &format!("end = {to}"))
    })?;
    let gauge = |name: &str| sim.case.gauges.get(name).map(|g| g.x);
    let (Some(xl), Some(xr)) = (gauge("left"), gauge("right")) else {
        return Err(Error::Mismatch {
            case: ctx.name.clone(),
            key: "gauges.left and gauges.right".into(),
            actual: 0.0,
            expected: 2.0,
        });
    };
    let (by_gauges, by_mass) =
        tilt_slopes(&mut sim, (xl, xr), (from, to), 0.01 * t1).map_err(|e| ctx.run_error(e))?;
    let expected = a / g;
    let case = format!("{} accelerating at {:.4} m/s² (dx = {dx} m)", ctx.name, a);
    let row = |how: &str, slope: f64| Row {
        case: case.clone(),
        quantity: format!(
            "surface slope from {how} against a/g = {expected:.3}, mean over {from:.2}–{to:.2} s"
        ),
        measure: "|tan θ − a/g| / (a/g)".into(),
        error: (slope.abs() - expected).abs() / expected,
        target: Some(TILT),
    };
    Ok([
        row("the gauges (x = 0.05, 0.95 m)", by_gauges),
        row("the centre of mass", by_mass),
    ])
}

/// The surface slope of the sloshing tank (its moving wall `tank`, `WIDTH` wide) run on to
/// `to`, averaged over `(from, to)` with a sample every `every` seconds, read two ways:
/// the difference of the surface heights at `gauges` (x in the tank's frame: the surface
/// itself, a support from each side wall), and the water's centre of mass in the tank's
/// frame (the whole surface's first moment). For a plane surface of slope s,
/// `x_c = −s L² (1 + g h/2c²) / (12 h)`, h the mean depth (the factor: the fluid's
/// compression under its own weight, which puts more mass under the higher side).
/// Returns `(by the gauges, by the centre of mass)`.
pub fn tilt_slopes(
    sim: &mut Simulation,
    (xl, xr): (f64, f64),
    (from, to): (f64, f64),
    every: f64,
) -> Result<(f64, f64), RunError> {
    let (g, c) = (sim.case.g(), sim.scheme().c0);
    let h = sim.fluid.mass.iter().sum::<f64>() / (sim.scheme().rho0 * WIDTH);
    let mut differences = Vec::new();
    let mut com = Vec::new();
    let read = |s: &Simulation, differences: &mut Vec<f64>, com: &mut Vec<f64>| {
        let Some(f) = s.wall_frame("tank") else {
            return;
        };
        let up = f.rotate(crate::math::Vec2::new(0.0, 1.0));
        let level = |x: f64| {
            s.surface_along(f.to_world(crate::math::Vec2::new(x, 0.0)), up)
                .unwrap_or(f64::NAN)
        };
        differences.push(level(xl) - level(xr));
        let n = s.fluid.len() as f64;
        com.push(s.fluid.pos.iter().map(|p| p.x).sum::<f64>() / n - f.state.origin.x - 0.5 * WIDTH);
    };
    let mut next = from;
    sim.advance_to(to, |s| {
        if s.time >= next {
            read(s, &mut differences, &mut com);
            next = s.time + every;
        }
    })?;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let by_gauges = mean(&differences) / (xr - xl);
    let by_mass = -12.0 * h * mean(&com) / (WIDTH * WIDTH * (1.0 + g * h / (2.0 * c * c)));
    Ok((by_gauges, by_mass))
}
