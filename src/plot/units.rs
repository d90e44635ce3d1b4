//! The units of every column a run writes, as its writers document them. The run is 2D:
//! masses, energies, momenta and forces are per metre of depth.

/// The units of `column` of `timeseries.csv`, `bodies.csv`, `walls.csv` or a probe's file; `None` for
/// a column none of them has. A count (`step`, `particles`) has no units (`""`).
pub fn units(column: &str) -> Option<&'static str> {
    Some(match column {
        // timeseries.csv (src/diagnostics.rs)
        "time" | "dt" => "s",
        "step" | "particles" => "",
        "fluid_mass" | "escaped_mass" => "kg/m",
        "kinetic_energy" | "potential_energy" => "J/m",
        "max_speed" => "m/s",
        "front_x" | "column_height" => "m",
        "rho_min" | "rho_max" => "kg/m³",
        "p_max" => "Pa",
        "momentum_x" | "momentum_y" => "kg/s",
        // bodies.csv and walls.csv (src/output/files.rs)
        "x" | "y" => "m",
        "angle" => "rad",
        "vx" | "vy" => "m/s",
        "omega" => "rad/s",
        "fluid_fx" | "fluid_fy" | "mean_fx" | "mean_fy" | "peak_fx" | "peak_fy" => "N/m",
        "fluid_torque" | "fluid_moment" | "mean_torque" | "mean_moment" | "peak_torque"
        | "peak_moment" => "N·m/m",
        // probes/<name>.csv (src/output/probes.rs)
        "s" => "m",
        "u" | "v" => "m/s",
        "pressure" => "Pa",
        "density" => "kg/m³",
        // The case's own unit; the shipped cases use °C.
        "temperature" => "°C",
        _ => return None,
    })
}
