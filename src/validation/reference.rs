//! The reference tables of `assets/reference/`, embedded in the binary so `sphfsi
//! validate` runs from any folder. Lines starting with `#` name the source; one header.

/// Parses a reference CSV into rows of numbers.
pub fn table(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

/// Column `col` against column 0.
pub fn column(text: &str, col: usize) -> Vec<(f64, f64)> {
    table(text).into_iter().map(|r| (r[0], r[col])).collect()
}

/// Stokes cavity, `u/U` on `x = L/2` (own computation, Richardson-extrapolated).
pub const STOKES_U: &str =
    include_str!("../../assets/reference/stokes_cavity_Re0_u_vertical_centerline_COMPUTED.csv");
/// Stokes cavity, `v/U` on `y = L/2`.
pub const STOKES_V: &str =
    include_str!("../../assets/reference/stokes_cavity_Re0_v_horizontal_centerline_COMPUTED.csv");
/// Ghia et al. 1982, `u/U` on `x = L/2`, Re = 100 and 1000.
pub const GHIA_U: &str = include_str!("../../assets/reference/ghia1982_u_vertical_centerline.csv");
/// Ghia et al. 1982, `v/U` on `y = L/2`, Re = 100 and 1000.
pub const GHIA_V: &str =
    include_str!("../../assets/reference/ghia1982_v_horizontal_centerline.csv");
/// Martin & Moyce 1952, n² = 2 (Table 2): the dam break's surge front.
pub const MARTIN_MOYCE: &str =
    include_str!("../../assets/reference/martin_moyce1952_front_n2_2_table2.csv");

/// The CIEMito flume experiment: `t, piston, WG1, WG2, WG3` (s, m).
pub const CIEMITO: &str = include_str!("../../assets/reference/waves_ciemito_experiment.csv");

/// Martin & Moyce's surge front `(T, Z)`: `T = t sqrt(2g/a)`, `Z = z/a`, `z` the front's
/// distance from the back wall and `a` the column's width (its height is `2a`).
pub fn martin_moyce_front() -> Vec<(f64, f64)> {
    column(MARTIN_MOYCE, 1)
}

/// Conduction in a square: centre `θ` against Fo.
pub const CONDUCTION: &str =
    include_str!("../../assets/reference/conduction_square_center_FORMULA.csv");
