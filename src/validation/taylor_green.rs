//! The Taylor–Green vortex at Re = 100: the kinetic energy against `e^{2bt}`.

use super::analytic;
use super::{Context, Error, Report, Row, expect_param};
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;

fn kinetic_energy(sim: &Simulation) -> f64 {
    sim.fluid
        .mass
        .iter()
        .zip(&sim.fluid.vel)
        .map(|(m, v)| 0.5 * m * v.norm_squared())
        .sum()
}

pub fn validate(ctx: &Context) -> Result<Report, Error> {
    let mut sim = ctx.simulation(&["discretization.dx=0.02"], &[])?;
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let (l, nu) = (1.0, 0.01);
    expect_param(ctx, "fluid.viscosity / fluid.density", super::nu(&sim), nu)?;
    let period = sim.case.periodic.x.map_or(f64::NAN, |p| p[1] - p[0]);
    expect_param(ctx, "periodic.x", period, l)?;
    let k0 = kinetic_energy(&sim);
    let end = sim.case.time.end;
    let dt_out = sim.case.time.output_interval;
    let (mut sph, mut exact) = (vec![(0.0, 1.0)], vec![(0.0, 1.0)]);
    let mut t = 0.0;
    while t < end - 1e-12 {
        t = (t + dt_out).min(end);
        sim.advance_to(t, |_| {}).map_err(|e| ctx.run_error(e))?;
        sph.push((t, kinetic_energy(&sim) / k0));
        exact.push((t, analytic::taylor_green_energy_ratio(t, l, nu)));
    }
    let (ke, ke_exact) = (sph.last().unwrap().1, exact.last().unwrap().1);
    let row = Row {
        case: ctx.label(&sim, ""),
        quantity: format!("kinetic energy at t = {end}"),
        measure: "|KE/KE0 - e^(2bt)| / e^(2bt)".into(),
        error: (ke / ke_exact - 1.0).abs(),
        target: Some(ctx.target(0.03, sim.scheme().dx, dx_full)),
    };
    Ok(Report {
        rows: vec![row],
        plots: vec![Plot {
            stem: ctx.name.clone(),
            title: "Taylor-Green vortex, Re = 100: kinetic energy".into(),
            x_label: "t".into(),
            y_label: "KE / KE(0)".into(),
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: sph,
                    markers: true,
                },
                Series {
                    label: "exact e^(2bt)".into(),
                    points: exact,
                    markers: false,
                },
            ],
        }],
        particles: sim.fluid.len(),
        wall_time: 0.0,
    })
}
