//! Tensile instability control (`scheme.tensile_instability_control`): a uniform pressure
//! exerts no net force on a fluid at rest, whatever the particle arrangement. The
//! symmetric SPH pressure term breaks that on a disordered lattice, and under tension its
//! error draws particles together (the tensile instability); with the control a uniform
//! tension exerts exactly none, and a uniform compression is left as it was.

mod common;

use sphfsi::{Case, Simulation};

/// A doubly periodic square of still water at uniform pressure `p` (Pa), 20 × 20 particles,
/// with particle 0 moved a quarter spacing towards its right neighbour; the accelerations
/// of every particle (m/s²), and the scale `p / (ρ0 dx)` of a pressure force on one.
fn accelerations(p: f64, control: bool) -> (Vec<f64>, f64) {
    let text = format!(
        r#"name = "tension"
gravity = [0.0, 0.0]
[fluid]
density = 1000.0
sound_speed = 10.0
eos = "tait"
initial = "uniform"
initial_pressure = "{p}"
[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 1.0]
[periodic]
x = [0.0, 1.0]
y = [0.0, 1.0]
[discretization]
dx = 0.05
[time]
end = 1.0
output_interval = 1.0
[scheme]
viscosity = "none"
tensile_instability_control = {control}
"#
    );
    let loaded = Case::from_text(&text, "tension.toml", &[]).expect("case loads");
    let mut sim = Simulation::new(&loaded).expect("case builds");
    let k = sim.fluid.id.iter().position(|&id| id == 0).unwrap();
    sim.fluid.pos[k].x += 0.25 * 0.05;
    sim.refresh_rates();
    let acc = sim.fluid.acc.iter().map(|a| a.norm()).collect();
    (acc, p.abs() / (1000.0 * 0.05))
}

#[test]
fn a_uniform_tension_exerts_no_force_with_the_control() {
    let (plain, scale) = accelerations(-2000.0, false);
    let (controlled, _) = accelerations(-2000.0, true);
    let worst = |a: &[f64]| a.iter().cloned().fold(0.0, f64::max) / scale;
    println!(
        "uniform tension: largest |a| / (|p| / (ρ0 dx)) {:.3e} without the control, {:.3e} with",
        worst(&plain),
        worst(&controlled)
    );
    // Without the control the displaced particle feels a pressure force of the order of
    // |p| / (ρ0 dx) times its displacement in dx: the test would see a missing control.
    assert!(
        worst(&plain) > 1e-2,
        "the disorder should be felt without the control"
    );
    // With it the pressure terms cancel to rounding (the pair differences are exactly zero).
    assert!(
        worst(&controlled) < 1e-12,
        "a uniform tension exerts a force"
    );
}

#[test]
fn a_uniform_compression_is_left_as_it_was() {
    let (plain, _) = accelerations(2000.0, false);
    let (controlled, _) = accelerations(2000.0, true);
    assert_eq!(
        plain, controlled,
        "under compression the control changes nothing"
    );
}
