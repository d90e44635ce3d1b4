//! Moving walls, run as a user would with the real binary: a tank's probe and gauges in
//! its frame read the still water it carries; a tank rolled by a measured angle about its
//! pivot turns rigidly by that angle with no fluid through it; a body on a moving tank's
//! floor is carried by rapier's contact with the tank. The tank's modes, frames and tilt
//! against theory are `sphfsi validate sloshing` (tests/validation.rs).

mod common;

use common::cli::{sphfsi, tmp};
use std::path::Path;

/// A closed tank 1 m wide, 0.4 m of water in it, on dummy-particle walls; `motion` and
/// `extra` (tables) as given.
fn tank(motion: &str, block_velocity: [f64; 2], extra: &str) -> String {
    format!(
        r#"
name = "moving_tank"
gravity = [0.0, -9.81]
[fluid]
density = 1000.0
sound_speed = 20.0
viscosity = 1.0e-6
eos = "tait"
initial = "hydrostatic"
[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 0.4]
velocity = [{}, {}]
[walls.tank]
shape = "box"
center = [0.5, 0.4]
half_extents = [0.5, 0.4]
fluid_side = "inside"
motion = {motion}
[boundary]
model = "adami"
[discretization]
dx = 0.02
kernel = "wendland_c2"
h_factor = 2.0
[time]
end = 1.0
output_interval = 0.1
[scheme.artificial_viscosity]
alpha = 0.02
[scheme.density_diffusion]
model = "fourtakas"
delta = 0.1
{extra}
"#,
        block_velocity[0], block_velocity[1]
    )
}

fn run(name: &str, text: &str) -> std::path::PathBuf {
    let dir = tmp(name);
    std::fs::create_dir_all(&dir).unwrap();
    let case = dir.join("case_in.toml");
    std::fs::write(&case, text).unwrap();
    let out = dir.join("out");
    let o = sphfsi(&[
        "run",
        case.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// Rows of a CSV file as numbers (text cells NaN), after its header.
fn rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

fn summary(out: &Path) -> String {
    std::fs::read_to_string(out.join("summary.json")).unwrap()
}

/// A tank moving at 0.5 m/s with its water: a pressure line on its left wall and a
/// gauge in its frame read the still water at rest in it, the hydrostatic pressure within
/// the SPH interpolation's accuracy near a wall (2 % of ρ g h at the deepest point, the
/// pressure at a tenth of ρ g h below the surface within 5 %) and a velocity relative to
/// the tank below 1 % of √(g h); the gauge the still level within a tenth of dx. Out of
/// the tank's frame the same line would stand in the air after 0.5 m of travel.
#[test]
fn a_probe_and_a_gauge_in_a_moving_tanks_frame_read_the_still_water_it_carries() {
    let extra = r#"
[probes.side]
from = [0.02, 0.04]
to = [0.02, 0.36]
points = 5
frame = "tank"
[gauges.middle]
x = 0.5
frame = "tank"
"#;
    let out = run(
        "tank-frame",
        &tank(
            "{ type = \"constant\", velocity = [0.5, 0.0] }",
            [0.5, 0.0],
            extra,
        ),
    );
    assert!(
        summary(&out).contains("\"warnings\": []"),
        "{}",
        summary(&out)
    );
    let probe = rows(&out.join("probes/side.csv"));
    let (rho, g, h) = (1000.0, 9.81, 0.4);
    let last: Vec<&Vec<f64>> = probe.iter().filter(|r| (r[0] - 1.0).abs() < 1e-9).collect();
    assert_eq!(last.len(), 5);
    for r in last {
        // time, s, x, y, u, v, pressure, density
        let (x, y, u, v, p) = (r[2], r[3], r[4], r[5], r[6]);
        assert!(
            (x - 0.02).abs() < 1e-12,
            "written in the tank's frame: x = {x}"
        );
        let exact = rho * g * (h - y);
        assert!(
            (p - exact).abs() < 0.02 * rho * g * h + 0.05 * exact,
            "y = {y}: p = {p}, hydrostatic {exact}"
        );
        let speed = (u * u + v * v).sqrt();
        assert!(speed < 0.01 * (g * h).sqrt(), "relative velocity {speed}");
    }
    let gauges = rows(&out.join("gauges.csv"));
    for r in &gauges {
        assert!(r[1].abs() < 0.1 * 0.02, "t = {}: elevation {}", r[0], r[1]);
    }
    // The sensor's record and the wall's load plot; the pictures draw the moving walls.
    let o = out.to_str().unwrap();
    for args in [
        vec!["plot", o, "pressure", "--probe", "side", "--point", "0.2"],
        vec!["plot", o, "fluid_fx", "fluid_fy", "--wall", "tank"],
        vec!["plot", o, "fluid_moment", "--wall", "tank"],
        vec!["render", o, "--every", "10"],
    ] {
        let r = sphfsi(&args);
        assert!(
            r.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&r.stderr)
        );
    }
    assert!(out.join("plots/side_s0.2_pressure.png").is_file());
    assert!(out.join("plots/tank_fluid_fx_fluid_fy.png").is_file());
    assert!(out.join("render/fluid_000010.png").is_file());
    // The wall's vertical force is the water's weight (ρ g h L = 3924 N/m), within the
    // hydrostatic accuracy of 2 %.
    let walls = rows(&out.join("walls.csv"));
    let fy = walls.last().unwrap()[9];
    assert!((fy + 3924.0).abs() < 0.02 * 3924.0, "{fy}");
    let unknown = sphfsi(&["plot", o, "fluid_fx", "--wall", "lid"]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("no wall `lid`"));
}

/// A tank rolled about a pivot by a measured angle (`paddle = "flap"`, a spline through
/// the samples): `walls.csv` gives the angle the signal asks (a top towards +x turns it
/// clockwise) and the pivot where it was; the boundary particles keep their distances to
/// the pivot (a rigid turn); no fluid particle through the walls and the mass exact.
#[test]
fn a_tank_rolled_by_a_measured_angle_about_its_pivot_turns_rigidly() {
    let dir = tmp("roll-signal");
    std::fs::create_dir_all(&dir).unwrap();
    let mut signal = String::from("# roll of the tank (rad)\nt,roll\n");
    for k in 0..=100 {
        let t = k as f64 * 0.02;
        signal.push_str(&format!(
            "{t},{}\n",
            0.05 * libm::sin(std::f64::consts::TAU * t)
        ));
    }
    std::fs::write(dir.join("roll.csv"), signal).unwrap();
    let text = tank(
        "{ type = \"file\", path = \"roll.csv\", paddle = \"flap\", pivot = [0.5, 0.2] }",
        [0.0, 0.0],
        "",
    );
    std::fs::write(dir.join("case_in.toml"), &text).unwrap();
    let out = dir.join("out");
    let o = sphfsi(&[
        "run",
        dir.join("case_in.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = summary(&out);
    assert!(s.contains("\"max_wall_penetration\": 0.0"), "{s}");
    assert!(s.contains("\"escaped_particles\": 0"), "{s}");
    for r in rows(&out.join("walls.csv")) {
        // time, wall, x, y, angle: about the pivot, which stays.
        let exact = -0.05 * libm::sin(std::f64::consts::TAU * r[0]);
        // The spline through 50 samples a period: within its error, ~1e-5 of the angle.
        assert!(
            (r[4] - exact).abs() < 1e-6,
            "t = {}: {} against {exact}",
            r[0],
            r[4]
        );
        assert!((r[2] - 0.5).abs() < 1e-12 && (r[3] - 0.2).abs() < 1e-12);
    }
    // The boundary at the start and at the end: the same distances to the pivot.
    let distances = |frame: &str| {
        let b = common::vtu::read_points(&out.join(frame));
        let mut d: Vec<f64> = b
            .iter()
            .map(|p| ((p[0] - 0.5).powi(2) + (p[1] - 0.2).powi(2)).sqrt())
            .collect();
        d.sort_by(f64::total_cmp);
        d
    };
    let (a, b) = (
        distances("boundary/boundary_000000.vtu"),
        distances("boundary/boundary_000010.vtu"),
    );
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        // The frames store positions in f32.
        assert!((x - y).abs() < 1e-6, "{x} {y}");
    }
}

/// A heavy box let go 5 cm above the floor of a tank that rises at 0.2 m/s: once it has
/// landed (by 0.4 s: it falls in water, against a floor coming up), rapier's contact with
/// the tank (a kinematic collider) carries it up, so it stays on the floor to within a
/// centimetre, instead of being left behind by a floor passing through it.
#[test]
fn a_body_on_a_moving_tanks_floor_is_carried_by_the_tank() {
    let extra = r#"
[bodies.block]
shape = { type = "box", half_extents = [0.05, 0.05] }
position = [0.5, 0.1]
density = 2500.0
"#;
    let text = tank(
        "{ type = \"constant\", velocity = [0.0, 0.2] }",
        [0.0, 0.2],
        extra,
    );
    let out = run("tank-carries-body", &text);
    let bodies = rows(&out.join("bodies.csv"));
    let walls = rows(&out.join("walls.csv"));
    for (b, w) in bodies.iter().zip(&walls).filter(|(b, _)| b[0] >= 0.4) {
        // time, body, x, y ... ; time, wall, x, y: the tank's centre, 0.4 m above its floor.
        let floor = w[3] - 0.4;
        let gap = b[3] - 0.05 - floor;
        assert!(
            gap.abs() < 0.01,
            "t = {}: the box's bottom {gap} m from the floor",
            b[0]
        );
    }
    assert!(
        bodies.last().unwrap()[3] > 0.2,
        "the box rose with the tank"
    );
}

/// `sphfsi check` names each moving wall, its motion, its reference point and the box it
/// sweeps over the run (which the default domain covers).
#[test]
fn check_tells_what_a_moving_wall_sweeps() {
    let o = sphfsi(&["check", "cases/sloshing.toml"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("moving wall `tank`: oscillation, moments about (0.5, 0.5) m; it sweeps [-0.0100, 1.0100] × [0.0000, 1.0000] m"),
        "{out}"
    );
}
