//! Plane Couette and Poiseuille flow (Morris, Fox & Zhu 1997) against their series: every
//! fluid particle's x-velocity against the exact profile at the particle's height, at
//! Morris's four times and at the end (steady to 1.4e-4), as a fraction of the steady peak.

use super::analytic;
use super::{Context, Error, Report, Row, block_max, expect_param, nu, wall_value};
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;

/// Morris et al.'s output times (s).
const TIMES: [f64; 4] = [0.0225, 0.045, 0.1125, 0.225];
/// Channel width (m), kinematic viscosity (m²/s) of both cases.
const L: f64 = 1e-3;
const NU: f64 = 1e-6;

pub fn couette(ctx: &Context) -> Result<Report, Error> {
    let v = 2.5e-5;
    let check = |sim: &Simulation| {
        let lid = wall_value(sim, "top", |c| c.velocity[0]);
        expect_param(ctx, "walls.top.conditions.velocity", lid, v)
    };
    run(ctx, v, "Couette", check, move |z, t| {
        analytic::couette(z, t, L, v, NU)
    })
}

pub fn poiseuille(ctx: &Context) -> Result<Report, Error> {
    let f = 2e-4;
    let peak = f * L * L / (8.0 * NU);
    let check =
        |sim: &Simulation| expect_param(ctx, "fluid.body_force", sim.case.fluid.body_force[0], f);
    run(ctx, peak, "Poiseuille", check, move |z, t| {
        analytic::poiseuille(z, t, L, f, NU)
    })
}

fn run(
    ctx: &Context,
    scale: f64,
    title: &str,
    check: impl Fn(&Simulation) -> Result<(), Error>,
    exact: impl Fn(f64, f64) -> f64,
) -> Result<Report, Error> {
    let mut sim = ctx.simulation(&["discretization.dx=5e-5"], &[])?;
    check(&sim)?;
    expect_param(ctx, "fluid.viscosity / fluid.density", nu(&sim), NU)?;
    expect_param(ctx, "fluid.blocks.0.max", block_max(&sim, 1), L)?;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let dx = sim.scheme().dx;
    let label = ctx.label_channel(&sim);
    let mut transient: f64 = 0.0;
    let mut series = Vec::new();
    let end = sim.case.time.end;
    for &t in TIMES.iter().chain(std::iter::once(&end)) {
        sim.advance_to(t, |_| {}).map_err(|e| ctx.run_error(e))?;
        let e = super::channel_profile_error(&sim, 0.0, &exact) / scale;
        if t < end {
            transient = super::nan_max(transient, e);
        }
        let name = if t < end {
            format!("t = {t} s")
        } else {
            format!("t = {end} s (steady)")
        };
        series.push(Series {
            label: format!("SPH {name}"),
            points: row_profile(&sim, dx, scale),
            markers: true,
        });
        let z: Vec<f64> = (0..=100).map(|k| k as f64 * L / 100.0).collect();
        series.push(Series {
            label: format!("exact {name}"),
            points: z.iter().map(|&z| (exact(z, t) / scale, z / L)).collect(),
            markers: false,
        });
        if t >= end {
            let steady = Row {
                case: label.clone(),
                quantity: format!("u(z) at t = {end} s (steady)"),
                measure: "max |u - u_exact| / u_max over particles".into(),
                error: e,
                target: Some(ctx.target(0.01, dx, dx_full)),
            };
            let trans = Row {
                case: label.clone(),
                quantity: "u(z) at t = 0.0225, 0.045, 0.1125, 0.225 s".into(),
                measure: "max |u - u_exact| / u_max over particles".into(),
                error: transient,
                target: Some(ctx.target(0.02, dx, dx_full)),
            };
            return Ok(Report {
                rows: vec![trans, steady, ctx.walls_row(&sim, &label)],
                plots: vec![Plot {
                    stem: ctx.name.clone(),
                    title: format!("{title} flow: SPH (markers) against the series (lines)"),
                    x_label: "u / u_max".into(),
                    y_label: "z / L".into(),
                    series,
                }],
                particles: sim.fluid.len(),
                wall_time: 0.0,
            });
        }
    }
    unreachable!("the loop returns at the end time")
}

/// The particles' x-velocity averaged per lattice row (the fluid stays in its rows).
fn row_profile(sim: &Simulation, dx: f64, scale: f64) -> Vec<(f64, f64)> {
    let rows = (L / dx).round() as usize;
    let mut sum = vec![(0.0, 0usize); rows];
    for (p, v) in sim.fluid.pos.iter().zip(&sim.fluid.vel) {
        let k = ((p.y / dx).floor().max(0.0) as usize).min(rows - 1);
        sum[k].0 += v.x;
        sum[k].1 += 1;
    }
    sum.iter()
        .enumerate()
        .filter(|(_, s)| s.1 > 0)
        .map(|(k, s)| (s.0 / s.1 as f64 / scale, (k as f64 + 0.5) * dx / L))
        .collect()
}

impl Context {
    fn label_channel(&self, sim: &Simulation) -> String {
        format!("{} ({} across)", self.name, (L / sim.scheme().dx).round())
    }
}
