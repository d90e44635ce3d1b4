//! `sphfsi check`: a case validated and what it would run, in words.

use super::report::bad_input;
use sphfsi::Simulation;
use sphfsi::case::{Case, Precision};
use sphfsi::waves::wavemaker::PaddleKind;
use std::path::Path;
use std::process::ExitCode;

pub fn cmd_check(path: &Path, set: &[String]) -> ExitCode {
    let loaded = match Case::load(path, set) {
        Ok(l) => l,
        Err(e) => return bad_input(&e),
    };
    let sim = match Simulation::new(&loaded) {
        Ok(s) => s,
        Err(e) => return bad_input(&e),
    };
    let c = &loaded.case;
    let steps = sim.estimated_steps();
    let n = sim.fluid.len();
    let rate = sphfsi::simulation::ESTIMATED_RATE;
    // Whole numbers as they are (a small one to a tenth), and an absurd count (a
    // viscosity typed 1e300) in powers of ten.
    let count = |x: f64| {
        if x < 10.0 {
            format!("{x:.1}")
        } else if x < 1e9 {
            format!("{x:.0}")
        } else {
            format!("{x:.3e}")
        }
    };
    println!("case        {} ({})", c.name, loaded.origin);
    if !c.description.is_empty() {
        println!("            {}", c.description);
    }
    println!(
        "fluid       {n} particles ({} removed at walls), dx = {} m, h = {:.4e} m ({} × dx), kernel {:?}",
        sim.removed,
        c.discretization.dx,
        sim.scheme().h,
        c.discretization.h_factor,
        c.discretization.kernel
    );
    println!(
        "boundary    {} particles on {} walls, spacing {} m",
        sim.boundary.len(),
        c.walls.len(),
        sim.boundary.spacing
    );
    println!(
        "fluid       ρ0 = {} kg/m³, c = {:.4} m/s, μ = {} Pa·s, EOS {:?}",
        c.fluid.density,
        sim.scheme().c0,
        c.fluid.viscosity,
        c.fluid.eos
    );
    let s = sim.scheme();
    let reinit = s.reinit.map_or("off".to_string(), |(m, every)| {
        format!("{m:?} every {every} steps")
    });
    let kgc = s
        .kgc_every
        .map_or("off".to_string(), |every| format!("every {every} steps"));
    let preset = c
        .scheme
        .preset
        .map_or(String::new(), |p| format!("preset {p:?}, "));
    println!(
        "scheme      {preset}density {:?}, viscosity {:?}, artificial α = {}, XSPH ε = {}, re-initialisation {reinit}, kernel-gradient correction {kgc}, diffusion coefficient {:.3e}",
        s.density,
        s.viscosity,
        s.artificial_coefficients.alpha,
        s.xsph_epsilon,
        s.diffusion.coefficient
    );
    let precision = match (s.mixed, s.mixed_obstacle(c)) {
        (true, _) => "mixed (fluid pair terms in f32 lanes, state in f64)".to_string(),
        (false, Some(why)) if c.scheme.precision != Precision::Double => {
            format!("double (mixed is not available with {why})")
        }
        _ => "double".to_string(),
    };
    println!(
        "            one pass {}, lagged viscous stress {}, precision {precision}",
        s.fused(),
        s.lagged_stress
    );
    let shifting = match (s.shifting, s.shifting_speed) {
        (None, _) => "off".to_string(),
        (Some(a), None) => format!("A = {a}, each particle's speed (Lind)"),
        (Some(a), Some(u)) => format!("A = {a}, the reference speed U = {u:.4e} m/s (Sun)"),
    };
    let transport = match s.transport {
        None => "off".to_string(),
        Some(t) => format!(
            "background pressure {:.4e} Pa, anti-clumping R = {}",
            t.background_pressure, t.anti_clumping
        ),
    };
    println!(
        "            shifting {shifting}, tensile instability control {}, transport velocity {transport}",
        s.tensile_control
    );
    println!(
        "time        end {} s, output every {} s, first dt {:.3e} s, about {} steps",
        c.time.end,
        c.time.output_interval,
        sim.dt,
        count(steps)
    );
    println!(
        "cost        about {:.2e} particle-steps, {} s at {rate:.0e} particle-steps/s",
        steps * n as f64,
        count(steps * n as f64 / rate)
    );
    // Every moving wall: its motion, where its pivot is, and the box it sweeps.
    for m in c.moving_walls(sim.walls()) {
        let (lo, hi) = c
            .swept_by_wall(sim.walls(), &m)
            .unwrap_or((m.reference, m.reference));
        println!(
            "moving wall `{}`: {}, moments about ({}, {}) m; it sweeps [{:.4}, {:.4}] × [{:.4}, {:.4}] m to t = {} s",
            m.name,
            c.walls[&m.name].motion().map_or("fixed", |s| s.kind()),
            m.reference.x,
            m.reference.y,
            lo.x,
            hi.x,
            lo.y,
            hi.y,
            c.time.end
        );
    }
    let walls = c.walls.iter().map(|(n, w)| (n, w.motion()));
    let bodies = c.bodies.iter().map(|(n, b)| (n, b.motion.as_ref()));
    for (name, motion) in bodies.chain(walls) {
        if let Some(sphfsi::case::MotionSpec::File(f)) = motion
            && let Some(s) = &f.signal
        {
            println!(
                "signal      `{name}`: {:?} signal from {}, to t = {} s",
                f.paddle,
                f.path,
                s.end()
            );
            if s.end() < c.time.end {
                println!(
                    "warning     `{name}`: the signal ends at {} s, before time.end = {} s: \
                     it holds its last position after it",
                    s.end(),
                    c.time.end
                );
            }
        }
    }
    for w in c.wavemakers() {
        let wave = &w.paddle.wave;
        let kind = match w.kind {
            PaddleKind::Piston => "piston",
            PaddleKind::Flap => "flap",
        };
        println!(
            "wavemaker  `{}`, {kind}: H = {} m, T = {} s, d = {} m: L = {:.4} m, kd = {:.3}, \
             stroke {:.4} m (H/S = {:.4}){}, Ursell {:.2}, breaking limit {:.4} m",
            w.body,
            wave.height,
            wave.period,
            wave.depth,
            wave.length(),
            wave.kd(),
            w.paddle.stroke,
            wave.height / w.paddle.stroke,
            if w.paddle.second != 0.0 {
                format!(", second harmonic {:.3e} m", w.paddle.second)
            } else {
                String::new()
            },
            wave.ursell(),
            wave.miche_limit()
        );
        for warning in &w.warnings {
            println!("warning     `{}`: {warning}", w.body);
        }
    }
    ExitCode::SUCCESS
}
