//! What to render: the field, the pictures' size and range, the frames, the GIF; and what a
//! rendering wrote.

use super::draw::View;
use super::error::RenderError;
use std::path::PathBuf;

/// The field that colours the particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Field {
    /// |v| (m/s).
    Speed,
    /// Horizontal velocity (m/s).
    Vx,
    /// Vertical velocity (m/s).
    Vy,
    /// Pressure (Pa).
    Pressure,
    /// Density (kg/m³).
    Density,
    /// Temperature (the case's unit: °C in the shipped cases).
    Temperature,
    /// The particle's id (follows the material).
    Id,
}

impl Field {
    /// Every field.
    pub const ALL: [Field; 7] = [
        Field::Speed,
        Field::Vx,
        Field::Vy,
        Field::Pressure,
        Field::Density,
        Field::Temperature,
        Field::Id,
    ];

    /// The name on the command line.
    pub fn name(self) -> String {
        format!("{self:?}").to_lowercase()
    }

    /// Parses a name of [`Field::ALL`].
    pub fn parse(s: &str) -> Result<Self, RenderError> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| RenderError::UnknownField(s.to_string()))
    }

    /// The frame's array and component that hold it.
    pub fn array(self) -> (&'static str, usize) {
        match self {
            Field::Speed => ("speed", 0),
            Field::Vx => ("velocity", 0),
            Field::Vy => ("velocity", 1),
            Field::Pressure => ("pressure", 0),
            Field::Density => ("density", 0),
            Field::Temperature => ("temperature", 0),
            Field::Id => ("id", 0),
        }
    }

    /// The units, for the colour bar.
    pub fn units(self) -> &'static str {
        match self {
            Field::Speed | Field::Vx | Field::Vy => "m/s",
            Field::Pressure => "Pa",
            Field::Density => "kg/m³",
            Field::Temperature => "°C",
            Field::Id => "",
        }
    }

    /// Whether the sign matters (a diverging map, a range symmetric about zero).
    pub fn signed(self) -> bool {
        matches!(self, Field::Vx | Field::Vy)
    }

    /// The colour bar's caption, "pressure (Pa)".
    pub fn caption(self) -> String {
        match self.units() {
            "" => self.name(),
            u => format!("{} ({u})", self.name()),
        }
    }
}

/// What to render.
#[derive(Debug, Clone)]
pub struct Options {
    /// The field.
    pub field: Field,
    /// Every k-th frame of `fluid.pvd` (from the first).
    pub every: usize,
    /// Picture width and height (px).
    pub size: (u32, u32),
    /// The colour range; by default the field's extremes over the frames rendered.
    pub range: Option<(f64, f64)>,
    /// Also write the frames as one GIF.
    pub gif: bool,
    /// GIF frames per second.
    pub fps: f64,
    /// Output folder; by default `<dir>/render`.
    pub out: Option<PathBuf>,
    /// Velocity arrows over the particles.
    pub arrows: bool,
    /// Streamlines over the particles.
    pub streamlines: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            field: Field::Speed,
            every: 1,
            size: (1280, 720),
            range: None,
            gif: false,
            fps: 25.0,
            out: None,
            arrows: false,
            streamlines: false,
        }
    }
}

/// The largest side of a picture (px).
pub const MAX_SIDE: u32 = 16384;
/// The smallest side: room for the colour bar and the time.
pub const MIN_SIDE: u32 = 64;

/// Parses `--size WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), RenderError> {
    let bad = |why| RenderError::bad_option("--size", s, why);
    let (w, h) = crate::output::parse_pixels(s).map_err(bad)?;
    if !(MIN_SIDE..=MAX_SIDE).contains(&w) || !(MIN_SIDE..=MAX_SIDE).contains(&h) {
        return Err(bad("each side must be 64 to 16384 pixels"));
    }
    Ok((w, h))
}

/// Parses `--range LO,HI`.
pub fn parse_range(s: &str) -> Result<(f64, f64), RenderError> {
    let bad = |why| RenderError::bad_option("--range", s, why);
    let (lo, hi) = s.split_once(',').ok_or(bad("expected LO,HI, e.g. 0,2.5"))?;
    let (lo, hi): (f64, f64) = match (lo.trim().parse(), hi.trim().parse()) {
        (Ok(lo), Ok(hi)) => (lo, hi),
        _ => return Err(bad("expected two numbers LO,HI")),
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(bad("both ends must be finite"));
    }
    if lo >= hi {
        return Err(bad("LO must be less than HI"));
    }
    Ok((lo, hi))
}

impl Options {
    pub(crate) fn check(&self) -> Result<(), RenderError> {
        let bad = |option, value: String, why| RenderError::bad_option(option, value, why);
        let (w, h) = self.size;
        if !(MIN_SIDE..=MAX_SIDE).contains(&w) || !(MIN_SIDE..=MAX_SIDE).contains(&h) {
            return Err(bad(
                "--size",
                format!("{w}x{h}"),
                "each side must be 64 to 16384 pixels",
            ));
        }
        if let Some((lo, hi)) = self.range
            && !(lo < hi && lo.is_finite() && hi.is_finite())
        {
            return Err(bad(
                "--range",
                format!("{lo},{hi}"),
                "LO must be less than HI",
            ));
        }
        if self.every == 0 {
            return Err(bad("--every", "0".into(), "must be 1 or more"));
        }
        if !(self.fps > 0.0 && self.fps <= 100.0) {
            return Err(bad(
                "--fps",
                self.fps.to_string(),
                "must be above 0 and at most 100 (a GIF counts hundredths of a second)",
            ));
        }
        Ok(())
    }
}

/// What a rendering wrote, also saved as `render.json` beside the pictures (with the view,
/// a picture's pixel of a world point: `px = a + s x`, `py = b - s y`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Report {
    /// The field.
    pub field: Field,
    /// Its units.
    pub units: &'static str,
    /// The colour map.
    pub colormap: &'static str,
    /// The colour range.
    pub range: [f64; 2],
    /// World to pixels.
    pub view: View,
    /// The pictures, as (time, file name).
    pub frames: Vec<(f64, String)>,
    /// The GIF's file name.
    pub gif: Option<String>,
    /// The output folder.
    #[serde(skip)]
    pub out: PathBuf,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_are_parsed_and_checked() {
        assert_eq!(parse_size("1280x720").unwrap(), (1280, 720));
        assert!(parse_size("0x720").is_err());
        assert!(parse_size("20000x720").is_err());
        assert!(parse_size("big").is_err());
        assert_eq!(parse_range("-1,2.5").unwrap(), (-1.0, 2.5));
        assert!(parse_range("2,1").is_err());
        assert!(parse_range("1,1").is_err());
        assert_eq!(Field::parse("vx").unwrap(), Field::Vx);
        assert!(Field::parse("vorticity").is_err());
        let o = Options {
            every: 0,
            ..Options::default()
        };
        assert!(o.check().is_err());
    }
}
