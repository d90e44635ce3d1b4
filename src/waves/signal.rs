//! A measured paddle signal: a CSV time series of displacement (a piston's) or angle (a
//! flap's), read once and interpolated by a natural cubic spline, whose first and second
//! derivatives are continuous: the paddle's velocity and acceleration, which rapier and
//! the dummy walls take from its poses, come from the same interpolant without jumps at
//! the samples (a linear interpolant would kick the water at every one). Before the first
//! sample the signal holds its first value, after the last its last (the paddle stops).

/// A time series and its spline.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    t: Vec<f64>,
    v: Vec<f64>,
    /// The spline's second derivative at each sample (natural: zero at the ends).
    m: Vec<f64>,
}

impl Signal {
    /// Reads `text`: lines starting with `#` are comments, the first other line the
    /// header (column names, comma-separated), then rows of numbers. The time is the
    /// first column, the value `column` (default: the second). `Err` says what is wrong
    /// and on which line.
    pub fn parse(text: &str, column: Option<&str>) -> Result<Signal, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty());
        let Some((_, header)) = lines.next() else {
            return Err("holds no header line and no rows".into());
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let k = match column {
            Some(c) => names.iter().position(|n| *n == c).ok_or_else(|| {
                format!("has no column `{c}`; its header names {}", names.join(", "))
            })?,
            None if names.len() >= 2 => 1,
            None => {
                return Err(format!(
                    "its header `{header}` names fewer than two columns (time, value): it is \
                     not a CSV file of the signal"
                ));
            }
        };
        let (mut t, mut v) = (Vec::new(), Vec::new());
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let number = |j: usize| -> Result<f64, String> {
                let cell = cells.get(j).ok_or_else(|| {
                    format!(
                        "line {}: has {} cells, not {}",
                        i + 1,
                        cells.len(),
                        names.len()
                    )
                })?;
                let x: f64 = cell
                    .parse()
                    .map_err(|_| format!("line {}: `{cell}` is not a number", i + 1))?;
                if !x.is_finite() {
                    return Err(format!("line {}: `{cell}` is not finite", i + 1));
                }
                Ok(x)
            };
            let (ti, vi) = (number(0)?, number(k)?);
            if let Some(&last) = t.last()
                && ti <= last
            {
                return Err(format!(
                    "line {}: time {ti} does not come after {last}: the times must rise",
                    i + 1
                ));
            }
            t.push(ti);
            v.push(vi);
        }
        if t.len() < 2 {
            return Err(format!(
                "holds {} rows; a signal needs at least two",
                t.len()
            ));
        }
        let m = natural_spline(&t, &v);
        Ok(Signal { t, v, m })
    }

    /// The time of the last sample (s).
    pub fn end(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// The signal at `t`.
    pub fn value(&self, t: f64) -> f64 {
        let n = self.t.len();
        if t <= self.t[0] {
            return self.v[0];
        }
        if t >= self.t[n - 1] {
            return self.v[n - 1];
        }
        // The interval holding t.
        let i = self.t.partition_point(|&s| s <= t) - 1;
        let h = self.t[i + 1] - self.t[i];
        let a = (self.t[i + 1] - t) / h;
        let b = 1.0 - a;
        a * self.v[i]
            + b * self.v[i + 1]
            + ((a * a * a - a) * self.m[i] + (b * b * b - b) * self.m[i + 1]) * h * h / 6.0
    }
}

impl Signal {
    /// The signal and its first and second time derivatives at `t` (zero derivatives
    /// outside the samples, where it holds its ends).
    pub fn derivatives(&self, t: f64) -> [f64; 3] {
        let n = self.t.len();
        if t <= self.t[0] {
            return [self.v[0], 0.0, 0.0];
        }
        if t >= self.t[n - 1] {
            return [self.v[n - 1], 0.0, 0.0];
        }
        let i = self.t.partition_point(|&s| s <= t) - 1;
        let h = self.t[i + 1] - self.t[i];
        let a = (self.t[i + 1] - t) / h;
        let b = 1.0 - a;
        let slope = (self.v[i + 1] - self.v[i]) / h
            + ((1.0 - 3.0 * a * a) * self.m[i] + (3.0 * b * b - 1.0) * self.m[i + 1]) * h / 6.0;
        [self.value(t), slope, a * self.m[i] + b * self.m[i + 1]]
    }
}

/// The second derivatives of the natural cubic spline through `(t, v)`: the tridiagonal
/// system of the continuity of the first derivative at the inner samples, with zero at
/// the ends, solved by the Thomas algorithm.
fn natural_spline(t: &[f64], v: &[f64]) -> Vec<f64> {
    let n = t.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Forward sweep over the inner rows 1..n−1.
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        let (h0, h1) = (t[i] - t[i - 1], t[i + 1] - t[i]);
        let a = h0 / 6.0;
        let b = (h0 + h1) / 3.0;
        let cc = h1 / 6.0;
        let rhs = (v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0;
        let den = b - a * c[i - 1];
        c[i] = cc / den;
        d[i] = (rhs - a * d[i - 1]) / den;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spline passes through its samples, holds its ends, and between samples of a
    /// smooth signal (a sine, 20 samples a period) follows it within the cubic spline's
    /// error, ~(h⁴/384)·max|f''''| away from the ends.
    #[test]
    fn the_spline_follows_a_smooth_signal_and_holds_its_ends() {
        let w = std::f64::consts::TAU;
        let mut text = String::from("# a sine\nt,x\n");
        for k in 0..=60 {
            let t = k as f64 * 0.05;
            text.push_str(&format!("{t},{}\n", libm::sin(w * t)));
        }
        let s = Signal::parse(&text, None).unwrap();
        assert_eq!(s.value(0.5), libm::sin(w * 0.5));
        assert_eq!(s.value(-1.0), 0.0);
        assert_eq!(s.value(5.0), s.value(3.0));
        let bound = libm::pow(0.05, 4.0) / 384.0 * libm::pow(w, 4.0);
        for k in 20..=200 {
            let t = 0.5 + k as f64 * 0.01;
            if t > 2.5 {
                break;
            }
            let e = (s.value(t) - libm::sin(w * t)).abs();
            assert!(e < 2.0 * bound, "t = {t}: {e} > {bound}");
        }
    }

    /// The spline's derivatives are the derivatives of what it interpolates: a cubic's
    /// (whose natural-spline error vanishes only where its second derivative is zero at
    /// the ends, so the check stays inside) within the spline's error, and finite
    /// differences of the spline itself to their truncation error.
    #[test]
    fn the_derivatives_are_the_splines_own() {
        let mut text = String::from("t,x\n");
        for k in 0..=100 {
            let t = k as f64 * 0.02;
            text.push_str(&format!("{t},{}\n", libm::sin(3.0 * t)));
        }
        let s = Signal::parse(&text, None).unwrap();
        for k in 10..90 {
            let t = k as f64 * 0.0213;
            let [v, d1, d2] = s.derivatives(t);
            assert_eq!(v, s.value(t));
            let e = 1e-5;
            let fd1 = (s.value(t + e) - s.value(t - e)) / (2.0 * e);
            assert!((d1 - fd1).abs() < 1e-7, "{d1} {fd1}");
            // Against the sine: the spline's first and second derivatives converge as h³
            // and h² (here ~1e-5 and ~2e-3 of their amplitudes, 3 and 9).
            assert!((d1 - 3.0 * libm::cos(3.0 * t)).abs() < 3e-3, "{t}");
            assert!((d2 + 9.0 * libm::sin(3.0 * t)).abs() < 9e-2, "{t}");
        }
        assert_eq!(s.derivatives(-1.0), [0.0, 0.0, 0.0]);
    }

    #[test]
    fn a_bad_signal_says_what_and_where() {
        let bad = |text: &str, column: Option<&str>| Signal::parse(text, column).unwrap_err();
        assert!(bad("t,x\n0,1\n0,2\n", None).contains("line 3: time 0 does not come after 0"));
        assert!(bad("t,x\n0,1\n1,nan\n", None).contains("line 3: `nan` is not finite"));
        assert!(bad("t,x\n0,1\n1,abc\n", None).contains("not a number"));
        assert!(bad("PNG binary junk\n", None).contains("not a CSV"));
        assert!(bad("t,x\n0,1\n", None).contains("at least two"));
        assert!(bad("t,x\n0,1\n1,2\n", Some("y")).contains("has no column `y`"));
    }
}
