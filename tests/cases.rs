//! Every case in `cases/` and `cases/paper/` parses, builds and runs a few steps without diverging, with at
//! most the boundary particles the validation's estimate allows for.

mod common;

use sphfsi::{Case, Simulation};

#[test]
fn every_case_parses_and_runs_a_few_steps() {
    let mut paths = Vec::new();
    for dir in ["cases", "cases/paper"] {
        let before = paths.len();
        for e in std::fs::read_dir(common::crate_path(dir)).unwrap() {
            let path = e.unwrap().path();
            if path.extension().is_some_and(|x| x == "toml") {
                paths.push(path);
            }
        }
        assert!(paths.len() > before, "no case in {dir}/");
    }
    for path in paths {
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
        // A fluid particle's centre stands dx/2 off a wall face at rest and should never
        // cross it; at 0.5 dx beyond, its whole dx square would be inside the wall.
        let depth = sim.health.max_wall_penetration;
        println!("{}: max_wall_penetration {depth} dx", path.display());
        assert!(depth < 0.5, "{}: {depth} dx beyond a wall", path.display());
        let m1: f64 = sim.fluid.mass.iter().sum();
        assert!((m1 - m0).abs() <= 1e-12 * m0);
    }
}

/// The estimate bounds the count from above for outlines that are mostly vertices: a
/// plate (two-sided on repulsive walls), a ring of 2000 points and a 400-point polygon body,
/// on both wall models.
#[test]
fn boundary_estimate_bounds_outlines_of_many_vertices() {
    let ring: Vec<String> = (0..2000)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 2000.0;
            format!("[{:.9}, {:.9}]", 0.5 + 0.3 * a.cos(), 0.5 + 0.3 * a.sin())
        })
        .collect();
    let polygon: Vec<String> = (0..400)
        .map(|k| {
            let a = -std::f64::consts::TAU * k as f64 / 400.0;
            format!("[{:.9}, {:.9}]", 0.05 * a.cos(), 0.05 * a.sin())
        })
        .collect();
    let case = format!(
        r#"name = "outlines"
gravity = [0.0, -9.81]
[fluid]
sound_speed = 10.0
eos = "tait"
initial = "uniform"
[[fluid.blocks]]
min = [0.3, 0.3]
max = [0.7, 0.4]
[discretization]
dx = 0.01
[time]
end = 0.01
output_interval = 0.01
[walls.ring]
shape = "polyline"
closed = true
points = [{}]
fluid_side = "left"
[walls.plate]
shape = "segment"
a = [0.35, 0.6]
b = [0.65, 0.6]
fluid_side = "both"
[bodies.disc]
shape = {{ type = "polygon", points = [{}] }}
position = [0.5, 0.7]
density = 500.0
"#,
        ring.join(", "),
        polygon.join(", ")
    );
    let path = std::env::temp_dir().join(format!("sphfsi-outlines-{}.toml", std::process::id()));
    std::fs::write(&path, case).unwrap();
    // A dummy-particle wall needs a solid side: the plate is one-sided there.
    for (model, plate) in [("monaghan_kos", "both"), ("adami", "left")] {
        let sets = [
            format!("boundary.model=\"{model}\""),
            format!("walls.plate.fluid_side=\"{plate}\""),
        ];
        let loaded = Case::load(&path, &sets).unwrap_or_else(|e| panic!("{model}: {e}"));
        let sim = Simulation::new(&loaded).unwrap_or_else(|e| panic!("{model}: {e}"));
        let (estimate, _) = loaded.case.boundary_estimate();
        let count = sim.boundary.len() as u64;
        println!("{model}: {count} boundary particles, estimate {estimate}");
        assert!(
            count <= estimate,
            "{model}: {count} boundary particles, estimated {estimate}"
        );
    }
    let _ = std::fs::remove_file(&path);
}
