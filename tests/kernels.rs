//! Kernel properties for every kernel: normalisation, shape, consistency of the gradient
//! sums, and exactness of the Randles–Libersky corrected gradient for linear fields.

use sphfsi::corrections::kernel_gradient::{completeness, correction_matrix, moment_term};
use sphfsi::kernel::{CubicSpline, Kernel, WendlandC2};
use sphfsi::math::{Mat2, Vec2};

/// ∫W dA over the support by the midpoint rule on a fine grid (error ~ (cell/h)², far
/// below the 1e-4 asserted).
fn integral<K: Kernel>(k: K) -> f64 {
    let s = k.support();
    let n = 800;
    let d = 2.0 * s / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let x = -s + (i as f64 + 0.5) * d;
            let y = -s + (j as f64 + 0.5) * d;
            sum += k.w((x * x + y * y).sqrt());
        }
    }
    sum * d * d
}

fn check_shape<K: Kernel>(name: &str) {
    for h in [0.01, 0.3, 2.0] {
        let k = K::new(h);
        let i = integral(k);
        assert!((i - 1.0).abs() < 1e-4, "{name}: ∫W = {i} for h = {h}");
        let s = k.support();
        assert_eq!(k.w(s), 0.0, "{name}: W(support) must vanish");
        assert_eq!(k.dw_dr(s * 1.0001), 0.0);
        for step in 0..200 {
            let r = s * step as f64 / 200.0;
            assert!(k.w(r) >= 0.0, "{name}: W < 0 at r = {r}");
            assert!(k.dw_dr(r) <= 0.0, "{name}: dW/dr > 0 at r = {r}");
            // dW/dr against a central difference of W.
            let e = 1e-6 * h;
            if r > e && r < s - e {
                let fd = (k.w(r + e) - k.w(r - e)) / (2.0 * e);
                let scale = k.w(0.0) / h;
                assert!(
                    (fd - k.dw_dr(r)).abs() < 1e-5 * scale,
                    "{name}: dW/dr at r = {r}: {} vs {fd}",
                    k.dw_dr(r)
                );
            }
            // The pair loops' division-free (dW/dr)/r is the same function.
            if r > 0.0 {
                let g = k.grad_factor(r, 1.0 / r);
                let expected = k.dw_dr(r) / r;
                assert!(
                    (g - expected).abs() <= 1e-12 * expected.abs().max(k.w(0.0) / (h * h)),
                    "{name}: (dW/dr)/r at r = {r}: {g} vs {expected}"
                );
            }
        }
        assert_eq!(k.grad_factor(s * 1.0001, 1.0 / (s * 1.0001)), 0.0);
    }
}

#[test]
fn cubic_spline_is_normalised_positive_and_monotone() {
    check_shape::<CubicSpline>("cubic spline");
}

#[test]
fn wendland_c2_is_normalised_positive_and_monotone() {
    check_shape::<WendlandC2>("Wendland C2");
}

/// A square lattice of spacing `dx` over `[0, 1]²`, perturbed by up to `jitter · dx`
/// (a deterministic pseudo-random sequence).
fn lattice(dx: f64, jitter: f64) -> Vec<Vec2> {
    let n = (1.0 / dx).round() as usize;
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let mut pts = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let p = Vec2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            pts.push(p + jitter * dx * Vec2::new(rnd(), rnd()));
        }
    }
    pts
}

fn grad<K: Kernel>(k: K, xi: Vec2, xj: Vec2) -> Vec2 {
    let x_ij = xi - xj;
    let r = x_ij.norm();
    x_ij * (k.dw_dr(r) / r)
}

/// Σ_j V_j ∇W_ij at `xi`, the gradient of `f` at `xi` without correction, with it, and
/// the completeness α of its support.
fn sums<K: Kernel>(
    k: K,
    pts: &[Vec2],
    vol: f64,
    i: usize,
    f: impl Fn(Vec2) -> f64,
) -> (Vec2, Vec2, Vec2, f64) {
    let xi = pts[i];
    let mut sum_grad = Vec2::zeros();
    let mut m = Mat2::zeros();
    let mut raw = Vec2::zeros();
    for (j, &xj) in pts.iter().enumerate() {
        let r = (xi - xj).norm();
        if j == i || r >= k.support() {
            continue;
        }
        let g = grad(k, xi, xj);
        sum_grad += vol * g;
        m += moment_term(vol, xj - xi, g);
        raw += vol * (f(xj) - f(xi)) * g;
    }
    let l = correction_matrix(&m);
    let mut corrected = Vec2::zeros();
    for (j, &xj) in pts.iter().enumerate() {
        let r = (xi - xj).norm();
        if j == i || r >= k.support() {
            continue;
        }
        corrected += vol * (f(xj) - f(xi)) * (l * grad(k, xi, xj));
    }
    (sum_grad, raw, corrected, completeness(&m))
}

fn check_consistency<K: Kernel>(name: &str) {
    let dx = 0.02;
    let k = K::new(1.3 * dx);
    let vol = dx * dx;
    let f = |p: Vec2| 2.0 * p.x - 3.0 * p.y + 1.0;
    let exact = Vec2::new(2.0, -3.0);

    // Regular lattice, interior: Σ V ∇W = 0 by symmetry, a full support (α = 1), and the
    // corrected gradient exact.
    let pts = lattice(dx, 0.0);
    let centre = pts
        .iter()
        .position(|p| (p - Vec2::new(0.51, 0.51)).norm() < 1e-9)
        .unwrap();
    let (s, raw, cor, alpha) = sums(k, &pts, vol, centre, f);
    assert!(
        s.norm() * k.h() < 1e-12,
        "{name}: Σ V∇W = {s:?} in the interior"
    );
    assert_eq!(alpha, 1.0, "{name}: interior support");
    println!("{name}: uncorrected lattice gradient {raw:?} (exact {exact:?})");
    assert!(
        (cor - exact).norm() < 1e-10,
        "{name}: corrected gradient {cor:?}"
    );
    // The edge of the lattice (a free surface: half the support empty) is left
    // uncorrected, as is its corner.
    for p in [Vec2::new(0.01, 0.51), Vec2::new(0.01, 0.01)] {
        let i = pts.iter().position(|q| (q - p).norm() < 1e-9).unwrap();
        let (_, raw, cor, alpha) = sums(k, &pts, vol, i, f);
        assert_eq!(alpha, 0.0, "{name}: support at {p:?}");
        assert!(
            (cor - raw).norm() < 1e-12,
            "{name}: {cor:?} against {raw:?}"
        );
    }

    // Perturbed lattice: the raw gradient is off; the corrected one is the blend
    // α · exact + (1 − α) · raw everywhere (exact where the support is full), and the
    // blend is used somewhere strictly between its ends.
    let pts = lattice(dx, 0.3);
    let (mut full, mut partial) = (0, 0);
    let mut worst_raw_interior = 0.0f64;
    for (i, p) in pts.iter().enumerate() {
        let (_, raw, cor, alpha) = sums(k, &pts, vol, i, f);
        let blend = exact * alpha + raw * (1.0 - alpha);
        assert!(
            (cor - blend).norm() < 1e-9 * exact.norm(),
            "{name}: corrected gradient {cor:?} at {p:?}, α = {alpha}, blend {blend:?}"
        );
        if alpha == 1.0 {
            full += 1;
            worst_raw_interior = worst_raw_interior.max((raw - exact).norm() / exact.norm());
        } else if alpha > 0.0 {
            partial += 1;
        }
    }
    assert!(
        full > pts.len() / 2 && partial > 0,
        "{name}: {full} full, {partial} partial of {}",
        pts.len()
    );
    // Without the correction the interior gradient of a disordered lattice is wrong: the
    // test can tell.
    assert!(
        worst_raw_interior > 0.05,
        "{name}: uncorrected interior error only {worst_raw_interior}"
    );
}

#[test]
fn cubic_spline_gradients_consistent_and_corrected_exactly() {
    check_consistency::<CubicSpline>("cubic spline");
}

#[test]
fn wendland_c2_gradients_consistent_and_corrected_exactly() {
    check_consistency::<WendlandC2>("Wendland C2");
}

#[test]
fn correction_matrix_falls_back_to_identity_when_singular() {
    // One neighbour on a line: M has rank one.
    let k = CubicSpline::new(1.0);
    let g = grad(k, Vec2::zeros(), Vec2::new(0.5, 0.0));
    let m = moment_term(1.0, Vec2::new(0.5, 0.0), g);
    assert_eq!(correction_matrix(&m), Mat2::identity());
}
