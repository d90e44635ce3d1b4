//! The vortex spin-down: four walls sliding counter-clockwise. The steady flow is one
//! centred vortex, unchanged by a 90° rotation, so `v` on `y = L/2` at `x = L/2 - s` must
//! equal `u` on `x = L/2` at `y = L/2 + s`. Reported: that symmetry error, and the distance
//! of the centre lines from a run at half the spacing (the fine reference, computed here).

use super::{Context, Error, Report, Row, nan_max};
use crate::math::Vec2;
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;

const L: f64 = 1e-3;
const U: f64 = 1e-3;

/// `u` on the vertical and `v` on the horizontal centre line at offsets `s` from the centre,
/// averaged over the last `window` seconds.
fn centrelines(
    ctx: &Context,
    sim: &mut Simulation,
    s: &[f64],
    window: f64,
) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let end = sim.case.time.end;
    let pu: Vec<Vec2> = s.iter().map(|&s| Vec2::new(0.5 * L, 0.5 * L + s)).collect();
    let pv: Vec<Vec2> = s.iter().map(|&s| Vec2::new(0.5 * L - s, 0.5 * L)).collect();
    let (mut u, mut v) = (vec![0.0; s.len()], vec![0.0; s.len()]);
    let n = 20;
    sim.advance_to(end - window, |_| {})
        .map_err(|e| ctx.run_error(e))?;
    for k in 1..=n {
        sim.advance_to(end - window + window * k as f64 / n as f64, |_| {})
            .map_err(|e| ctx.run_error(e))?;
        for (a, x) in u.iter_mut().zip(sim.interpolate(&pu)) {
            *a += x.map_or(f64::NAN, |x| x.velocity.x) / U / n as f64;
        }
        for (a, x) in v.iter_mut().zip(sim.interpolate(&pv)) {
            *a += x.map_or(f64::NAN, |x| x.velocity.y) / U / n as f64;
        }
    }
    Ok((u, v))
}

pub fn validate(ctx: &Context) -> Result<Report, Error> {
    let quick = ["discretization.dx=5e-5"];
    let mut sim = ctx.simulation(&quick, &[])?;
    let speed = super::wall_value(&sim, "square", |c| c.tangential_speed);
    super::expect_param(ctx, "walls.square.conditions.tangential_speed", speed, U)?;
    super::expect_param(ctx, "fluid.blocks.0.max", super::block_max(&sim, 0), L)?;
    let dx = sim.scheme().dx;
    let half = 0.5 * L - dx;
    let s: Vec<f64> = (0..=40)
        .map(|k| -half + 2.0 * half * k as f64 / 40.0)
        .collect();
    let window = 0.2;
    let (u, v) = centrelines(ctx, &mut sim, &s, window)?;
    let symmetry = u
        .iter()
        .zip(&v)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, nan_max);
    let label = ctx.label(&sim, "");
    let fine_dx = format!("discretization.dx={}", 0.5 * dx);
    let mut fine = ctx.simulation(&[], &[&fine_dx])?;
    let (uf, _) = centrelines(ctx, &mut fine, &s, window)?;
    let convergence = u
        .iter()
        .zip(&uf)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, nan_max);
    let rows = vec![
        Row {
            case: label.clone(),
            quantity: "90° rotation symmetry of the steady vortex".into(),
            measure: "max |v(L/2 - s, L/2) - u(L/2, L/2 + s)| / U_wall".into(),
            error: symmetry,
            target: None,
        },
        Row {
            case: label.clone(),
            quantity: format!(
                "u on x = L/2 against the run at dx/2 ({} particles)",
                fine.fluid.len()
            ),
            measure: "max |u - u_fine| / U_wall".into(),
            error: convergence,
            target: None,
        },
        ctx.walls_row(&sim, &label),
        ctx.walls_row(&fine, &ctx.label(&fine, "")),
    ];
    let pts = |a: &[f64]| {
        s.iter()
            .zip(a)
            .map(|(&s, &x)| (x, (0.5 * L + s) / L))
            .collect()
    };
    Ok(Report {
        rows,
        plots: vec![Plot {
            stem: ctx.name.clone(),
            title: format!("{label}: centre lines (steady)"),
            x_label: "velocity / U_wall".into(),
            y_label: "y / L (for v: 1 - x / L)".into(),
            series: vec![
                Series {
                    label: "u on x = L/2".into(),
                    points: pts(&u),
                    markers: false,
                },
                Series {
                    label: "v on y = L/2, rotated by 90°".into(),
                    points: pts(&v),
                    markers: true,
                },
                Series {
                    label: "u on x = L/2 at dx/2".into(),
                    points: pts(&uf),
                    markers: false,
                },
            ],
        }],
        particles: sim.fluid.len(),
        wall_time: 0.0,
    })
}
