//! The Taylor–Green vortex at Re = 100: the kinetic energy against `e^{2bt}`, for the
//! case as written and for the same case with the transport-velocity formulation and the
//! literature's coefficients in place of its particle shifting (whose coefficient was
//! chosen on this case).

use super::analytic;
use super::{Context, Error, Report, Row, expect_param};
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;
use toml_edit::{DocumentMut, Item, Table, value};

fn kinetic_energy(sim: &Simulation) -> f64 {
    sim.fluid
        .mass
        .iter()
        .zip(&sim.fluid.vel)
        .map(|(m, v)| 0.5 * m * v.norm_squared())
        .sum()
}

/// Monaghan's (2000) anti-clumping coefficient, his published value.
const MONAGHAN_R: f64 = 0.2;

/// The case with Adami, Hu & Adams' (2013) scheme in place of its particle shifting and
/// XSPH (each of which the transport velocity refuses): summation density, their
/// background pressure (the default `ρ0 c0²`) and Monaghan's anti-clumping factor.
fn with_transport_velocity(text: &str) -> String {
    let Ok(mut doc) = text.parse::<DocumentMut>() else {
        return text.to_string();
    };
    let scheme = doc
        .entry("scheme")
        .or_insert_with(|| Item::Table(Table::new()));
    if let Some(s) = scheme.as_table_like_mut() {
        s.remove("shifting");
        s.remove("xsph");
        s.insert("density", value("summation"));
        let mut t = Table::new();
        t.insert("anti_clumping", value(MONAGHAN_R));
        s.insert("transport_velocity", Item::Table(t));
    }
    doc.to_string()
}

/// The energy decay of `sim` to its end time, and its row.
fn decay(ctx: &Context, mut sim: Simulation, variant: &str) -> Result<(Row, Series), Error> {
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let (l, nu) = (1.0, 0.01);
    expect_param(ctx, "fluid.viscosity / fluid.density", super::nu(&sim), nu)?;
    let period = sim.case.periodic.x.map_or(f64::NAN, |p| p[1] - p[0]);
    expect_param(ctx, "periodic.x", period, l)?;
    let k0 = kinetic_energy(&sim);
    let end = sim.case.time.end;
    let dt_out = sim.case.time.output_interval;
    let mut sph = vec![(0.0, 1.0)];
    let mut t = 0.0;
    while t < end - 1e-12 {
        t = (t + dt_out).min(end);
        sim.advance_to(t, |_| {}).map_err(|e| ctx.run_error(e))?;
        sph.push((t, kinetic_energy(&sim) / k0));
    }
    let ke = sph.last().unwrap().1;
    let ke_exact = analytic::taylor_green_energy_ratio(end, l, nu);
    let row = Row {
        case: ctx.label(&sim, variant),
        quantity: format!("kinetic energy at t = {end}"),
        measure: "|KE/KE0 - e^(2bt)| / e^(2bt)".into(),
        error: (ke / ke_exact - 1.0).abs(),
        target: Some(ctx.target(0.03, sim.scheme().dx, dx_full)),
    };
    let label = if variant.is_empty() {
        "SPH, the case's scheme".to_string()
    } else {
        format!("SPH{variant}")
    };
    Ok((
        row,
        Series {
            label,
            points: sph,
            markers: true,
        },
    ))
}

pub fn validate(ctx: &Context) -> Result<Report, Error> {
    let quick = ["discretization.dx=0.02"];
    let sim = ctx.simulation(&quick, &[])?;
    let (particles, end, dt_out) = (
        sim.fluid.len(),
        sim.case.time.end,
        sim.case.time.output_interval,
    );
    let (row, series) = decay(ctx, sim, "")?;
    // The transport velocity at 50 × 50 pairs its particles and misses the quick target
    // (10 % against 6 %); its quick run is the coarsest of 50², 64², 80² that meets it.
    let quick_tv = ["discretization.dx=0.015625"];
    let variant = ctx.simulation_of(&quick_tv, with_transport_velocity)?;
    let (tv_row, tv_series) = decay(ctx, variant, ", transport velocity, R = 0.2")?;
    let steps = (end / dt_out).round().max(1.0) as usize;
    let exact: Vec<(f64, f64)> = (0..=steps)
        .map(|k| {
            let t = end * k as f64 / steps as f64;
            (t, analytic::taylor_green_energy_ratio(t, 1.0, 0.01))
        })
        .collect();
    Ok(Report {
        rows: vec![row, tv_row],
        plots: vec![Plot {
            stem: ctx.name.clone(),
            title: "Taylor-Green vortex, Re = 100: kinetic energy".into(),
            x_label: "t".into(),
            y_label: "KE / KE(0)".into(),
            series: vec![
                series,
                tv_series,
                Series {
                    label: "exact e^(2bt)".into(),
                    points: exact,
                    markers: false,
                },
            ],
        }],
        particles,
        wall_time: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variant_swaps_shifting_for_the_transport_velocity() {
        let text = "name = \"tg\"\n[scheme]\nviscosity = \"morris\"\n[scheme.shifting]\ncoefficient = 16.0\n";
        let v = with_transport_velocity(text);
        let doc: DocumentMut = v.parse().unwrap();
        let s = doc["scheme"].as_table().unwrap();
        assert!(!s.contains_key("shifting"));
        assert_eq!(s["density"].as_str(), Some("summation"));
        assert_eq!(s["viscosity"].as_str(), Some("morris"));
        assert_eq!(
            s["transport_velocity"]["anti_clumping"].as_float(),
            Some(MONAGHAN_R)
        );
    }
}
