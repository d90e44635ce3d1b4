//! Every case in `cases/` parses, builds and runs a few steps without diverging, with at
//! most the boundary particles the validation's estimate allows for.

mod common;

use sphfsi::{Case, Simulation};

#[test]
fn every_case_parses_and_runs_a_few_steps() {
    let dir = common::crate_path("cases");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        if path.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        let loaded = Case::load(&path, &[]).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut sim =
            Simulation::new(&loaded).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // The estimate the validation refuses an oversized case by bounds the count from
        // above, and not so loosely that it would refuse a case the machine can hold.
        let (estimate, _) = loaded.case.boundary_estimate();
        let count = sim.boundary.len() as u64;
        println!(
            "{}: {count} boundary particles, estimate {estimate}",
            path.display()
        );
        assert!(
            count <= estimate && estimate <= 8 * count.max(1),
            "{}: {count} boundary particles, estimated {estimate}",
            path.display()
        );
        let m0: f64 = sim.fluid.mass.iter().sum();
        for _ in 0..5 {
            sim.advance(f64::INFINITY)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        }
        assert_eq!(sim.step, 5);
        let m1: f64 = sim.fluid.mass.iter().sum();
        assert!((m1 - m0).abs() <= 1e-12 * m0);
        n += 1;
    }
    assert!(n >= 2);
}
