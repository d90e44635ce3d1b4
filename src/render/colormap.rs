//! Colour maps: a 256-entry table sampled once from `colorous` (the d3-scale-chromatic
//! maps): viridis for one-signed fields, ColorBrewer's RdBu, blue for negative, for signed
//! ones; and blending a colour into a pixel.

/// A colour map as a lookup table.
#[derive(Debug, Clone)]
pub struct Colormap {
    /// The map's name, for the colour bar's caption and `render.json`.
    pub name: &'static str,
    table: [[u8; 3]; 256],
}

impl Colormap {
    /// Viridis (perceptually uniform, one-signed).
    pub fn viridis() -> Self {
        Self::sample("viridis", |t| colorous::VIRIDIS.eval_continuous(t))
    }

    /// RdBu reversed: blue for the low end, white at the middle, red at the top
    /// (diverging, for a field whose sign matters).
    pub fn blue_red() -> Self {
        Self::sample("RdBu (reversed)", |t| {
            colorous::RED_BLUE.eval_continuous(1.0 - t)
        })
    }

    fn sample(name: &'static str, f: impl Fn(f64) -> colorous::Color) -> Self {
        let mut table = [[0u8; 3]; 256];
        for (k, c) in table.iter_mut().enumerate() {
            let col = f(k as f64 / 255.0);
            *c = [col.r, col.g, col.b];
        }
        Self { name, table }
    }

    /// The colour at `t` in [0, 1] (clamped; NaN is drawn grey, as no value).
    pub fn at(&self, t: f32) -> [u8; 3] {
        if t.is_nan() {
            return [128, 128, 128];
        }
        self.table[(t.clamp(0.0, 1.0) * 255.0 + 0.5) as usize]
    }
}

/// Maps values of a fixed range to colours.
#[derive(Debug, Clone)]
pub struct Scale {
    /// The map.
    pub map: Colormap,
    /// The value at the bottom of the map.
    pub lo: f64,
    /// The value at the top.
    pub hi: f64,
}

impl Scale {
    /// The colour of `v`.
    pub fn colour(&self, v: f32) -> [u8; 3] {
        let (lo, hi) = (self.lo as f32, self.hi as f32);
        self.map.at((v - lo) / (hi - lo))
    }
}

/// Blends the opaque `colour` with coverage `a` into pixel `k` of an opaque RGBA buffer.
#[inline]
pub fn blend(data: &mut [u8], k: usize, colour: [u8; 3], a: f32) {
    let px = &mut data[4 * k..4 * k + 3];
    for (d, &c) in px.iter_mut().zip(&colour) {
        let v = *d as f32 + (c as f32 - *d as f32) * a;
        *d = (v + 0.5) as u8;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_are_the_maps_ends() {
        let v = Colormap::viridis();
        // Viridis runs from dark purple to yellow.
        assert_eq!(v.at(0.0), [68, 1, 84]);
        assert!(v.at(1.0)[0] > 240 && v.at(1.0)[1] > 220);
        let d = Colormap::blue_red();
        let (lo, hi) = (d.at(0.0), d.at(1.0));
        assert!(lo[2] > lo[0], "low end blue");
        assert!(hi[0] > hi[2], "high end red");
        let mid = d.at(0.5);
        assert!(mid.iter().all(|&c| c > 230), "white-ish middle {mid:?}");
        assert_eq!(v.at(f32::NAN), [128, 128, 128]);
        assert_eq!(v.at(-3.0), v.at(0.0));
    }
}
