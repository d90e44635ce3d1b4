//! Still water in a tank: hydrostatic pressure away from the walls, no particle crosses a
//! wall, mass conserved exactly.

mod common;

#[test]
fn hydrostatic_tank_pressure_walls_and_mass() {
    let mut sim = common::settled("hydrostatic", &[]);
    let n0 = sim.fluid.len();
    let m0: f64 = sim.fluid.mass.iter().sum();
    let rho0 = sim.scheme().rho0;
    let g = 9.81;
    let dx = sim.scheme().dx;
    // The tank is [0, 1] in x with the floor at y = 0.
    let mut worst_crossing = f64::INFINITY;
    let mut p_sum = vec![0.0; n0];
    let mut samples = 0;
    let t_end = 1.0;
    sim.advance_to(t_end, |s| {
        for p in &s.fluid.pos {
            worst_crossing = worst_crossing.min(p.x).min(1.0 - p.x).min(p.y);
        }
        // Average pressure per particle (by id) over the last 0.5 s to remove acoustic noise.
        if s.time > t_end - 0.5 {
            for (k, &id) in s.fluid.id.iter().enumerate() {
                p_sum[id as usize] += s.fluid.pressure[k];
            }
            samples += 1;
        }
    })
    .expect("still water does not diverge");

    assert_eq!(sim.fluid.len(), n0, "particles are never created or lost");
    common::assert_walls_hold(&sim, "hydrostatic tank");
    let m1: f64 = sim.fluid.mass.iter().sum();
    assert!((m1 - m0).abs() <= 1e-12 * m0, "mass {m0} -> {m1}");
    assert!(
        worst_crossing > 0.0,
        "a fluid particle reached a wall: margin {worst_crossing}"
    );

    // Free surface: the top of the fluid in the middle of the tank.
    let surface = sim
        .fluid
        .pos
        .iter()
        .filter(|p| (p.x - 0.5).abs() < 0.25)
        .map(|p| p.y)
        .fold(f64::MIN, f64::max)
        + 0.5 * dx;
    // Compare time-averaged pressures in depth bins away from the walls and the surface:
    // the middle half of the tank in x and the middle half of the depth in y (the whole
    // depth and width, against the nominal depth: `tests/repulsive_walls.rs`).
    let nbins = 8;
    let (lo, hi) = (0.25 * surface, 0.75 * surface);
    let mut bins = vec![(0.0, 0.0, 0usize); nbins];
    for (k, &id) in sim.fluid.id.iter().enumerate() {
        let p = sim.fluid.pos[k];
        if p.x < 0.25 || p.x > 0.75 || p.y < lo || p.y > hi {
            continue;
        }
        let b = (((p.y - lo) / (hi - lo)) * nbins as f64).min(nbins as f64 - 1.0) as usize;
        bins[b].0 += p.y;
        bins[b].1 += p_sum[id as usize] / samples as f64;
        bins[b].2 += 1;
    }
    let mut worst = 0.0f64;
    for &(ysum, psum, n) in &bins {
        assert!(n > 0, "an empty depth bin");
        let (y, p) = (ysum / n as f64, psum / n as f64);
        let exact = rho0 * g * (surface - y);
        let err = (p - exact).abs() / exact;
        println!(
            "y = {y:.3} m: p = {p:.1} Pa, ρ0 g (H - y) = {exact:.1} Pa, error {:.2} %",
            100.0 * err
        );
        worst = worst.max(err);
    }
    let pts: Vec<(f64, f64)> = bins
        .iter()
        .map(|&(y, p, n)| (y / n as f64, p / n as f64))
        .collect();
    let gradient = -common::slope(&pts);
    println!(
        "surface at {surface:.4} m; worst relative pressure error {:.2} %; dp/dy = {gradient:.1} Pa/m vs ρ0 g = {:.1}",
        100.0 * worst,
        rho0 * g
    );
    assert!(
        worst <= 0.02,
        "hydrostatic pressure off by {:.2} %",
        100.0 * worst
    );
    assert!(
        (gradient / (rho0 * g) - 1.0).abs() <= 0.01,
        "dp/dy = {gradient} Pa/m"
    );
}

/// A particle that leaves the domain is removed and counted, and the particles left keep
/// their own state through the reorder that removes it (every field shrinks with them).
#[test]
fn an_escaped_particle_is_removed_and_the_rest_keep_their_state() {
    let loaded = common::load("hydrostatic", &[]);
    let mut sim = sphfsi::Simulation::new(&loaded).expect("case builds");
    let n0 = sim.fluid.len();
    // Throw the particle with id 0 far above the domain's top (but finite).
    let k = sim.fluid.id.iter().position(|&id| id == 0).unwrap();
    sim.fluid.pos[k].y = 1.0e6;
    // The state of another particle, by id, before the step.
    let probe = n0 as u32 / 2;
    let before = |s: &sphfsi::Simulation| {
        let k = s.fluid.id.iter().position(|&id| id == probe).unwrap();
        (s.fluid.pos[k], s.fluid.rho[k], s.fluid.mass[k])
    };
    let (x0, rho0, m0) = before(&sim);
    sim.advance(f64::INFINITY)
        .expect("one lost particle is not a blow-up");
    assert_eq!(sim.lost, 1);
    assert_eq!(sim.fluid.len(), n0 - 1);
    assert!(!sim.fluid.id.contains(&0), "the escaped particle is gone");
    let f = &sim.fluid;
    for len in [
        f.pos.len(),
        f.vel.len(),
        f.vel_half.len(),
        f.rho.len(),
        f.rho_half.len(),
        f.mass.len(),
        f.pressure.len(),
        f.acc.len(),
        f.drho.len(),
        f.tau.len(),
    ] {
        assert_eq!(len, n0 - 1);
    }
    let (x1, rho1, m1) = before(&sim);
    assert_eq!(m1, m0, "the probe keeps its own mass");
    // Particles stand dx apart: a probe given another particle's state would jump by at
    // least dx, where one step moves it by a few 1e-3 dx (this one is next to a wall).
    assert!(
        (x1 - x0).norm() < 0.1 * sim.scheme().dx,
        "the probe moved from {x0:?} to {x1:?} in one step"
    );
    assert!(
        (rho1 - rho0).abs() < 1e-2 * rho0,
        "density {rho0} -> {rho1}"
    );
    // The next steps run on the reordered state.
    for _ in 0..5 {
        sim.advance(f64::INFINITY)
            .expect("still water does not diverge");
    }
    assert_eq!(sim.fluid.len(), n0 - 1);
}
