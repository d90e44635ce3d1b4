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
/// Conduction in a square: centre `θ` against Fo.
pub const CONDUCTION: &str =
    include_str!("../../assets/reference/conduction_square_center_FORMULA.csv");
