//! Summation density (`scheme.density = "summation"`, Eq. 27) on dummy-particle walls: the
//! wall's particles fill the support a particle at a face lacks, so on a start lattice that
//! continues into the walls every particle reads the bulk's density, at the faces and in
//! the corners where a lid meets a tank alike. Without them a face particle reads about
//! three quarters of it, and its low pressure draws the fluid into the wall.

mod common;

use sphfsi::Simulation;

#[test]
fn a_cavitys_start_lattice_reads_the_bulk_density_at_its_walls() {
    let loaded = common::load("cavity_re100", &["scheme.density=\"summation\""]);
    let mut sim = Simulation::new(&loaded).expect("case builds");
    sim.refresh_rates();
    let f = &sim.fluid;
    let dx = loaded.case.discretization.dx;
    // The bulk: a particle in the middle of the cavity, far from every wall.
    let mid = (0..f.len())
        .min_by(|&a, &b| {
            let d = |i: usize| (f.pos[i] - nalgebra::Vector2::new(0.5e-3, 0.5e-3)).norm();
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    let bulk = f.rho[mid];
    let (lo, hi) = f.rho.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &r| {
        (lo.min(r), hi.max(r))
    });
    println!("bulk {bulk:.6} kg/m³, over the fluid {lo:.6} to {hi:.6} (dx {dx:e})");
    // The same lattice sum everywhere: equal to rounding.
    assert!((lo - bulk).abs() <= 1e-12 * bulk && (hi - bulk).abs() <= 1e-12 * bulk);
}
