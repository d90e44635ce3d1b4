//! Lid-driven cavities: the centre lines `u(y)` on `x = L/2` and `v(x)` on `y = L/2`,
//! averaged over windows of the run (averaging removes the acoustic noise of a weakly
//! compressible fluid) until two successive windows agree (the flow is steady by measure)
//! or the case's end time, against the Stokes solution (Re = 1)
//! or Ghia et al. (1982). Stations closer than one particle spacing to a wall are left out:
//! there the kernel support is mostly wall.

use super::reference::{GHIA_U, GHIA_V, STOKES_U, STOKES_V, column};
use super::{Context, Error, Report, Row, nan_max};
use crate::error::RunError;
use crate::math::Vec2;
use crate::output::plot::{Plot, Series};
use crate::simulation::Simulation;

/// The paper's shear cavity as written, and the same at c = 0.1 m/s with the Tait EOS
/// (no background pressure), which separates the model from the paper's parameters.
pub(crate) fn shear_cavity(ctx: &Context) -> Result<Report, Error> {
    let (u_ref, v_ref) = (column(STOKES_U, 1), column(STOKES_V, 1));
    let quick = ["discretization.dx=5e-5"];
    let mut report = Report::default();
    let variant = ["fluid.sound_speed=0.1", "fluid.eos=\"tait\""];
    let fine = [
        "fluid.sound_speed=0.1",
        "fluid.eos=\"tait\"",
        "discretization.dx=1.25e-5",
    ];
    let mut runs = vec![("", &[][..]), (", c = 0.1, Tait", &variant[..])];
    // The target must hold at 80 × 80 too: the full table adds that run.
    if ctx.level == super::Level::Full {
        runs.push((", c = 0.1, Tait", &fine[..]));
    }
    for (variant, extra) in runs {
        let sim = ctx.simulation(&quick, extra)?;
        let r = centrelines(
            ctx,
            sim,
            variant,
            0.2,
            &u_ref,
            &v_ref,
            "Stokes (Re = 0)",
            0.02,
            1.0,
        )?;
        report.rows.extend(r.rows);
        report.plots.extend(r.plots);
        report.particles = r.particles;
    }
    Ok(report)
}

/// The full-level target of the Ghia cavities, as a fraction of the lid speed: 2 % at
/// Re = 100 and 3 % at Re = 1000, whose thinner boundary layers its case file resolves
/// with 128² particles.
pub fn ghia_target(re: u32) -> f64 {
    if re == 100 { 0.02 } else { 0.03 }
}

/// Re = 100 or 1000 against Ghia et al.
pub(crate) fn ghia(ctx: &Context, re: u32) -> Result<Report, Error> {
    let col = if re == 100 { 1 } else { 2 };
    let (u_ref, v_ref) = (column(GHIA_U, col), column(GHIA_V, col));
    let target = ghia_target(re);
    let window = if re == 100 { 5.0 } else { 10.0 };
    // The quick level coarsens the spacing (to 50²), not the time: Re = 100 keeps its
    // case's end, 30 s, so that the steadiness compares the windows the full run compares.
    // Re = 1000 stops at 30 s of its 40, to keep its quick run within minutes.
    let quick: &[&str] = if re == 100 {
        &["discretization.dx=2e-5"]
    } else {
        &["discretization.dx=2e-5", "time.end=30.0"]
    };
    let sim = ctx.simulation(quick, &[])?;
    centrelines(
        ctx,
        sim,
        "",
        window,
        &u_ref,
        &v_ref,
        "Ghia et al. 1982",
        target,
        re as f64,
    )
}

/// The steadiness tolerance as a fraction of the accuracy target: the centre lines of two
/// successive averaging windows must differ by less than a tenth of what they are allowed
/// to differ from the reference, so that what is left of the transient cannot account for
/// more than a tenth of the error.
pub const STEADY_FRACTION: f64 = 0.1;

/// Runs `sim` on through the window `(start, stop)`, sampling `u` at the points `pu` and
/// `v` at `pv` at `samples` evenly spaced times after `start`, and returns their means over the window in units of
/// `u_ref` (NaN at a point with no fluid around it); `each_step` as in
/// [`Simulation::advance_to`].
pub fn window_average(
    sim: &mut Simulation,
    (pu, pv): (&[Vec2], &[Vec2]),
    u_ref: f64,
    (start, stop): (f64, f64),
    samples: usize,
    mut each_step: impl FnMut(&Simulation),
) -> Result<(Vec<f64>, Vec<f64>), RunError> {
    let (mut au, mut av) = (vec![0.0; pu.len()], vec![0.0; pv.len()]);
    for k in 1..=samples {
        let t = start + (stop - start) * k as f64 / samples as f64;
        sim.advance_to(t, &mut each_step)?;
        for (a, s) in au.iter_mut().zip(sim.interpolate(pu)) {
            *a += s.map_or(f64::NAN, |s| s.velocity.x) / u_ref / samples as f64;
        }
        for (a, s) in av.iter_mut().zip(sim.interpolate(pv)) {
            *a += s.map_or(f64::NAN, |s| s.velocity.y) / u_ref / samples as f64;
        }
    }
    Ok((au, av))
}

#[allow(clippy::too_many_arguments)]
fn centrelines(
    ctx: &Context,
    mut sim: Simulation,
    variant: &str,
    window: f64,
    u_ref: &[(f64, f64)],
    v_ref: &[(f64, f64)],
    ref_name: &str,
    target_full: f64,
    re: f64,
) -> Result<Report, Error> {
    let dx_full = ctx.load(&[])?.case.discretization.dx;
    let (l, u_lid) = (1e-3, 1e-3);
    let lid = super::wall_value(&sim, "lid", |c| c.velocity[0]);
    super::expect_param(ctx, "walls.lid.conditions.velocity", lid, u_lid)?;
    super::expect_param(ctx, "fluid.blocks.0.max", super::block_max(&sim, 0), l)?;
    super::expect_param(
        ctx,
        "fluid.viscosity / fluid.density",
        super::nu(&sim),
        u_lid * l / re,
    )?;
    let dx = sim.scheme().dx;
    let end = sim.case.time.end;
    let samples = 20;
    let inside = |s: f64| s * l >= dx && (1.0 - s) * l >= dx;
    let u_st: Vec<(f64, f64)> = u_ref.iter().copied().filter(|r| inside(r.0)).collect();
    let v_st: Vec<(f64, f64)> = v_ref.iter().copied().filter(|r| inside(r.0)).collect();
    // Stations first, then a fine line for the plot.
    let fine: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0).collect();
    let pu: Vec<Vec2> = u_st
        .iter()
        .map(|r| r.0)
        .chain(fine.iter().copied())
        .map(|s| Vec2::new(0.5 * l, s * l))
        .collect();
    let pv: Vec<Vec2> = v_st
        .iter()
        .map(|r| r.0)
        .chain(fine.iter().copied())
        .map(|s| Vec2::new(s * l, 0.5 * l))
        .collect();
    // Window after window, until the centre lines of two successive windows differ by
    // less than the steadiness tolerance at every station, or the case's end time.
    // The windows end at the end time, so that a run that never settles is averaged over
    // its last window.
    let target = ctx.target(target_full, dx, dx_full);
    let tolerance = STEADY_FRACTION * target;
    let (mut su, mut sv): (Vec<f64>, Vec<f64>) = (Vec::new(), Vec::new());
    let (mut change, mut from) = (f64::NAN, 0.0);
    let stations = u_st.len() + v_st.len();
    let windows = (end / window + 1e-9).floor().max(1.0) as usize;
    sim.advance_to(end - windows as f64 * window, |_| {})
        .map_err(|e| ctx.run_error(e))?;
    for w in 0..windows {
        let start = end - (windows - w) as f64 * window;
        let stop = start + window;
        let (au, av) = window_average(&mut sim, (&pu, &pv), u_lid, (start, stop), samples, |_| {})
            .map_err(|e| ctx.run_error(e))?;
        if w > 0 {
            change = au[..u_st.len()]
                .iter()
                .zip(&su)
                .chain(av[..v_st.len()].iter().zip(&sv))
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, nan_max);
        }
        (su, sv, from) = (au, av, start);
        if change < tolerance {
            break;
        }
    }
    let err = |st: &[(f64, f64)], s: &[f64]| {
        st.iter()
            .zip(s)
            .map(|(r, v)| (v - r.1).abs())
            .fold(0.0, nan_max)
    };
    let (eu, ev) = (err(&u_st, &su), err(&v_st, &sv));
    let label = ctx.label(&sim, variant);
    let span = format!("averaged over t = {from} to {} s", sim.time);
    let mut rows = vec![
        Row {
            case: label.clone(),
            quantity: format!("u on x = L/2, {span}"),
            measure: format!("max |u - u_ref| / U_lid ({} stations)", u_st.len()),
            error: eu,
            target: Some(target),
        },
        Row {
            case: label.clone(),
            quantity: format!("v on y = L/2, {span}"),
            measure: format!("max |v - v_ref| / U_lid ({} stations)", v_st.len()),
            error: ev,
            target: Some(target),
        },
    ];
    let n_side = (sim.fluid.len() as f64).sqrt().round();
    let stem = format!(
        "{}{}_{n_side}",
        ctx.name,
        if variant.is_empty() { "" } else { "_variant" }
    );
    let n = u_st.len();
    let plots = vec![
        Plot {
            stem: format!("{stem}_u"),
            title: format!("{label}: u on x = L/2"),
            x_label: "u / U_lid".into(),
            y_label: "y / L".into(),
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: fine.iter().zip(&su[n..]).map(|(&y, &u)| (u, y)).collect(),
                    markers: false,
                },
                Series {
                    label: ref_name.into(),
                    points: u_ref.iter().map(|r| (r.1, r.0)).collect(),
                    markers: true,
                },
            ],
        },
        Plot {
            stem: format!("{stem}_v"),
            title: format!("{label}: v on y = L/2"),
            x_label: "x / L".into(),
            y_label: "v / U_lid".into(),
            series: vec![
                Series {
                    label: "SPH".into(),
                    points: fine
                        .iter()
                        .zip(&sv[v_st.len()..])
                        .map(|(&x, &v)| (x, v))
                        .collect(),
                    markers: false,
                },
                Series {
                    label: ref_name.into(),
                    points: v_ref.to_vec(),
                    markers: true,
                },
            ],
        },
    ];
    rows.push(Row {
        case: label.clone(),
        quantity: format!(
            "steadiness: the centre lines of t = {from} to {} s against the window before",
            sim.time
        ),
        measure: format!("max change / U_lid ({stations} stations)"),
        error: change,
        target: Some(tolerance),
    });
    rows.push(ctx.walls_row(&sim, &label));
    Ok(Report {
        rows,
        plots,
        particles: sim.fluid.len(),
        wall_time: 0.0,
    })
}
