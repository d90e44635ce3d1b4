//! Still water in a tank: hydrostatic pressure away from the walls, no particle crosses a
//! wall, mass conserved exactly.

mod common;

#[test]
fn hydrostatic_tank_pressure_walls_and_mass() {
    let mut sim = common::settled("hydrostatic", &[]);
    let n0 = sim.fluid.len();
    let m0: f64 = sim.fluid.mass.iter().sum();
    let rho0 = sim.scheme.rho0;
    let g = 9.81;
    let dx = sim.scheme.dx;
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
    // the middle half of the tank in x and the middle half of the depth in y. (Within a
    // few h of the floor the repulsive wall over-compresses the first layers, and a
    // particle fluid's surface is only known to a fraction of dx; the README reports the
    // errors there.)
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
