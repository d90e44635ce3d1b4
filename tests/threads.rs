//! Results do not depend on the thread count: every pass is a gather in which a particle
//! (or a chunk of eight, in mixed precision) writes only its own entries and sums its
//! neighbours in index order, so 1 and 2 threads give the same bits.

mod common;

use sphfsi::Simulation;

/// Positions, velocities and densities after `steps` steps of `name` on `threads` threads.
fn run(name: &str, overrides: &[&str], threads: usize, steps: usize) -> Vec<u64> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = Simulation::new(&common::load(name, overrides)).unwrap();
        for _ in 0..steps {
            sim.advance(f64::INFINITY).unwrap();
        }
        let f = &sim.fluid;
        (0..f.len())
            .flat_map(|i| [f.pos[i].x, f.pos[i].y, f.vel[i].x, f.vel[i].y, f.rho[i]])
            .map(f64::to_bits)
            .collect()
    })
}

fn same_bits(name: &str, overrides: &[&str]) {
    same_bits_after(name, overrides, 300);
}

fn same_bits_after(name: &str, overrides: &[&str], steps: usize) {
    let (one, two) = (
        run(name, overrides, 1, steps),
        run(name, overrides, 2, steps),
    );
    assert!(!one.is_empty());
    assert!(one == two, "{name} {overrides:?}: 1 and 2 threads differ");
}

/// 20 000 particles: above the size from which the cell sort runs in two parts on two
/// threads (`neighbors::CellIndex::sort`) and the element-wise loops split.
#[test]
fn dam_break_at_20_k_particles_is_the_same_on_one_and_two_threads() {
    same_bits_after("dam_break", &["discretization.dx=0.01"], 30);
}

#[test]
fn dam_break_is_the_same_on_one_and_two_threads_in_mixed_and_double_precision() {
    same_bits("dam_break", &["scheme.precision=\"mixed\""]);
    same_bits("dam_break", &["scheme.precision=\"double\""]);
}

#[test]
fn floating_box_with_dummy_walls_is_the_same_on_one_and_two_threads() {
    let dx = "discretization.dx=0.04";
    same_bits(
        "dam_break_floating_box",
        &[dx, "scheme.precision=\"mixed\""],
    );
    same_bits(
        "dam_break_floating_box",
        &[dx, "scheme.precision=\"double\""],
    );
}
