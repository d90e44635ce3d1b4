//! The colour range from the frames: quantiles that leave a few splash droplets out, made
//! symmetric for a signed field.

use super::error::RenderError;
use super::frames::{FluidFile, FrameRef};
use super::options::Field;
use rayon::prelude::*;

/// The share of a frame's particles left out at each end of the automatic range: a few
/// splash droplets, much faster than the flow (or a few particles squeezed at an impact),
/// would otherwise set the top of the scale and leave the rest of the picture in its
/// bottom colours.
pub const RANGE_TAIL: f64 = 0.005;

/// The field's range over `frames`, read in parallel (NaN left out): the lowest and the
/// highest over the frames of each frame's [`RANGE_TAIL`] and `1 − RANGE_TAIL` quantiles
/// (its extremes for `id`, a label, or a frame of under 200 particles).
pub(crate) fn extremes(frames: &[FrameRef], field: Field) -> Result<(f64, f64), RenderError> {
    frames
        .par_iter()
        .map(|f| {
            let mut v = Vec::new();
            FluidFile::open(&f.path)?.field(field, &mut v)?;
            v.retain(|x| x.is_finite());
            let tail = if field == Field::Id { 0.0 } else { RANGE_TAIL };
            Ok(quantiles(&mut v, tail))
        })
        .try_reduce(
            || (f64::INFINITY, f64::NEG_INFINITY),
            |a, b| Ok((a.0.min(b.0), a.1.max(b.1))),
        )
}

/// The `tail` and `1 − tail` quantiles of `v` (reordering it); its extremes under 200
/// values, where a quantile would cut whole particles of a small frame.
pub(crate) fn quantiles(v: &mut [f32], tail: f64) -> (f64, f64) {
    let n = v.len();
    if n == 0 {
        return (f64::INFINITY, f64::NEG_INFINITY);
    }
    let cut = if n < 200 {
        0
    } else {
        (tail * n as f64) as usize
    };
    let (lo, hi) = (cut, n - 1 - cut);
    let lo_v = *v.select_nth_unstable_by(lo, f32::total_cmp).1;
    let hi_v = *v.select_nth_unstable_by(hi, f32::total_cmp).1;
    (lo_v as f64, hi_v as f64)
}

/// The automatic range: the extremes, symmetric about zero for a signed field, widened
/// when they are one value.
pub(crate) fn auto_range(field: Field, (lo, hi): (f64, f64)) -> (f64, f64) {
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return (0.0, 1.0);
    }
    let (lo, hi) = if field.signed() {
        let m = lo.abs().max(hi.abs());
        (-m, m)
    } else {
        (lo, hi)
    };
    if lo < hi {
        return (lo, hi);
    }
    if lo == 0.0 {
        return if field.signed() {
            (-1.0, 1.0)
        } else {
            (0.0, 1.0)
        };
    }
    let d = 0.01 * lo.abs();
    (lo - d, hi + d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_leave_out_a_few_particles_at_each_end() {
        let mut v: Vec<f32> = (0..1000).map(|k| k as f32).collect();
        v[999] = 1e6; // a splash droplet
        assert_eq!(quantiles(&mut v, 0.005), (5.0, 994.0));
        let mut small = vec![3.0, -1.0, 7.0];
        assert_eq!(quantiles(&mut small, 0.005), (-1.0, 7.0));
        assert_eq!(
            quantiles(&mut [], 0.005),
            (f64::INFINITY, f64::NEG_INFINITY)
        );
    }

    #[test]
    fn automatic_ranges() {
        assert_eq!(auto_range(Field::Vx, (-1.0, 3.0)), (-3.0, 3.0));
        assert_eq!(auto_range(Field::Pressure, (2.0, 3.0)), (2.0, 3.0));
        assert_eq!(auto_range(Field::Vx, (0.0, 0.0)), (-1.0, 1.0));
        assert_eq!(auto_range(Field::Speed, (0.0, 0.0)), (0.0, 1.0));
        assert_eq!(auto_range(Field::Temperature, (20.0, 20.0)), (19.8, 20.2));
        assert_eq!(
            auto_range(Field::Speed, (f64::INFINITY, f64::NEG_INFINITY)),
            (0.0, 1.0)
        );
    }
}
