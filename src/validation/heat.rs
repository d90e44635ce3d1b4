//! Conduction in the paper's square (Cleary–Monaghan, Eq. 33) against the Fourier series
//! (walls at a fixed temperature) and against the exact steady field (a harmonic wall
//! temperature, which the steady field equals everywhere).

use super::reference::{CONDUCTION, column};
use super::{
    Context, Error, Report, Row, analytic, block_max, expect_param, nan_max, wall_temperature,
};
use crate::math::Vec2;
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;

const L: f64 = 1e-3;

fn initial_temperature(sim: &Simulation) -> f64 {
    match sim.case.energy.as_ref().map(|e| &e.initial_temperature) {
        Some(crate::case::FieldSpec::Constant(t)) => *t,
        _ => f64::NAN,
    }
}

fn diffusivity(sim: &Simulation) -> f64 {
    let e = sim.case.energy.as_ref().expect("a heat case has [energy]");
    e.conductivity / (sim.scheme().rho0 * e.heat_capacity)
}

pub fn fixed_walls(ctx: &Context) -> Result<Report, Error> {
    let mut sim = ctx.simulation(&["discretization.dx=5e-5"], &[])?;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let (t_wall, t0) = (60.0, 20.0);
    expect_param(
        ctx,
        "walls.square.conditions.temperature",
        wall_temperature(&sim, "square", 0.0, 0.0),
        t_wall,
    )?;
    expect_param(
        ctx,
        "energy.initial_temperature",
        initial_temperature(&sim),
        t0,
    )?;
    expect_param(ctx, "fluid.blocks.0.max", block_max(&sim, 0), L)?;
    let alpha = diffusivity(&sim);
    let theta = |t: f64| (t - t_wall) / (t0 - t_wall);
    let centre = Vec2::new(0.5 * L, 0.5 * L);
    let (mut centre_err, mut sph) = (0.0f64, Vec::new());
    let mut field_rows = Vec::new();
    let target = ctx.target(0.01, sim.scheme().dx, dx_full);
    let label = ctx.label(&sim, "");
    // Output every ΔFo = 0.005 up to Fo = 0.2; the series is compared from Fo = 0.01,
    // where its first 400 modes have converged.
    for k in 1..=40 {
        let fo = 0.005 * k as f64;
        let t = fo * L * L / alpha;
        sim.advance_to(t, |_| {}).map_err(|e| ctx.run_error(e))?;
        let c = sim.interpolate(&[centre])[0].map_or(f64::NAN, |s| theta(s.temperature));
        sph.push((fo, c));
        if fo >= 0.01 - 1e-12 {
            centre_err = centre_err
                .max((c - analytic::conduction_square(0.5 * L, 0.5 * L, t, L, alpha)).abs());
        }
        if k == 10 || k == 20 {
            let e = sim
                .fluid
                .pos
                .iter()
                .zip(&sim.fluid.temp)
                .map(|(p, &tp)| {
                    (theta(tp) - analytic::conduction_square(p.x, p.y, t, L, alpha)).abs()
                })
                .fold(0.0, nan_max);
            field_rows.push(Row {
                case: label.clone(),
                quantity: format!("temperature field at Fo = {fo:.2}"),
                measure: "max |θ - θ_exact| over particles".into(),
                error: e,
                target: Some(target),
            });
        }
    }
    let mut rows = vec![Row {
        case: label.clone(),
        quantity: "centre temperature, Fo = 0.01 to 0.2".into(),
        measure: "max |θ - θ_exact|, θ = (T - T_w)/(T_0 - T_w)".into(),
        error: centre_err,
        target: Some(target),
    }];
    rows.extend(field_rows);
    rows.push(ctx.walls_row(&sim, &label));
    Ok(Report {
        rows,
        plots: vec![Plot {
            stem: ctx.name.clone(),
            title: "Conduction, walls at 60 °C: centre temperature".into(),
            x_label: "Fo = α t / L²".into(),
            y_label: "θ = (T - T_w) / (T_0 - T_w)".into(),
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: sph,
                    markers: false,
                },
                Series {
                    label: "Fourier series (table)".into(),
                    points: column(CONDUCTION, 1),
                    markers: true,
                },
            ],
        }],
        particles: sim.fluid.len(),
        wall_time: 0.0,
    })
}

pub fn varying_walls(ctx: &Context) -> Result<Report, Error> {
    let mut sim = ctx.simulation(&["discretization.dx=5e-5"], &[])?;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let wall = |x: f64, y: f64| 40.0 + 20.0 * ((x / L).powi(2) - (y / L).powi(2));
    let (x, y) = (0.3 * L, 0.7 * L);
    expect_param(
        ctx,
        "walls.square.conditions.temperature",
        wall_temperature(&sim, "square", x, y),
        wall(x, y),
    )?;
    expect_param(ctx, "fluid.blocks.0.max", block_max(&sim, 0), L)?;
    let range = 40.0;
    let end = sim.case.time.end;
    sim.advance_to(end, |_| {}).map_err(|e| ctx.run_error(e))?;
    let e = sim
        .fluid
        .pos
        .iter()
        .zip(&sim.fluid.temp)
        .map(|(p, &tp)| (tp - wall(p.x, p.y)).abs() / range)
        .fold(0.0, nan_max);
    let fo = end * diffusivity(&sim) / (L * L);
    let line: Vec<Vec2> = (0..=50)
        .map(|k| Vec2::new(k as f64 * L / 50.0, 0.25 * L))
        .collect();
    let sph: Vec<(f64, f64)> = line
        .iter()
        .zip(sim.interpolate(&line))
        .filter_map(|(p, s)| s.map(|s| (p.x / L, s.temperature)))
        .collect();
    let exact: Vec<(f64, f64)> = line.iter().map(|p| (p.x / L, wall(p.x, p.y))).collect();
    Ok(Report {
        rows: vec![
            Row {
                case: ctx.label(&sim, ""),
                quantity: format!("steady temperature field at Fo = {fo:.2}"),
                measure: "max |T - T_exact| / (T_max - T_min) over particles".into(),
                error: e,
                target: Some(ctx.target(0.01, sim.scheme().dx, dx_full)),
            },
            ctx.walls_row(&sim, &ctx.label(&sim, "")),
        ],
        plots: vec![Plot {
            stem: ctx.name.clone(),
            title: format!("Conduction, harmonic wall temperature: T on y = L/4 at Fo = {fo:.2}"),
            x_label: "x / L".into(),
            y_label: "T (°C)".into(),
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: sph,
                    markers: true,
                },
                Series {
                    label: "exact (T = T_w)".into(),
                    points: exact,
                    markers: false,
                },
            ],
        }],
        particles: sim.fluid.len(),
        wall_time: 0.0,
    })
}
