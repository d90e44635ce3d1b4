//! Each formula in `f32` lanes against the same formula in `f64`, on pairs spread over
//! the support: to a few `f32` roundings (ε = 6·10⁻⁸) of the term's size.

use crate::boundary::Adami2012SumsLanes;
use crate::equations::artificial_viscosity::Monaghan1992Viscosity;
use crate::equations::continuity::continuity_term;
use crate::equations::density_diffusion::{DensityDiffusion, DiffusionModel};
use crate::equations::momentum::stress_term;
use crate::equations::strain_rate::add_velocity_gradient_term;
use crate::kernel::Kernel;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::math::{F8, LANES, V8, Vec2, sqrt_and_recip};

const H: f64 = 0.013;

/// Eight pairs: `x_ij` inside the support at varied angles, and varied velocities.
fn pairs() -> [(Vec2, Vec2); LANES] {
    std::array::from_fn(|l| {
        let (r, a) = ((0.1 + 0.23 * l as f64) * H, 0.7 * l as f64);
        let v = Vec2::new(0.3 - 0.1 * l as f64, -0.2 + 0.05 * l as f64);
        (Vec2::new(r * a.cos(), r * a.sin()), v)
    })
}

fn lanes(f: impl Fn(usize) -> f64) -> F8 {
    F8::from_array(std::array::from_fn(|l| f(l) as f32))
}

fn close(lane: F8, exact: impl Fn(usize) -> f64, what: &str) {
    let scale = (0..LANES).map(|l| exact(l).abs()).fold(0.0, f64::max);
    assert!(scale > 0.0, "{what}: nothing compared");
    for (l, &x) in lane.to_array().iter().enumerate() {
        let err = (f64::from(x) - exact(l)).abs() / scale;
        assert!(err < 1e-6, "{what}, lane {l}: {x} against {}", exact(l));
    }
}

fn kernel_matches<K: Kernel>(k: K) {
    let p = pairs();
    let r = lanes(|l| p[l].0.norm());
    let inv_r = lanes(|l| 1.0 / p[l].0.norm());
    let gf = k.grad_factor_lanes(r, inv_r);
    close(
        gf,
        |l| k.grad_factor(p[l].0.norm(), 1.0 / p[l].0.norm()),
        "∇W/r",
    );
    close(k.w_lanes(r), |l| k.w(p[l].0.norm()), "W");
    // At and past the support, W is zero.
    let beyond = k.w_lanes(lanes(|l| k.support() * (1.0 + 0.1 * l as f64)));
    assert!(beyond.to_array().iter().all(|&x| x == 0.0));
}

/// The lanes' `√x` and `1/√x` are the exactly rounded scalar ones bit for bit (IEEE-754
/// square root and division, no hardware estimate), over the squared distances of any case:
/// 2⁻⁸⁰ to 2⁴⁰ m², every binade, mantissas spread across it; `1/√x` within one unit in the
/// last place of the exact value.
#[test]
fn square_root_and_its_reciprocal_are_ieee_bit_for_bit() {
    for e in -80..40 {
        for m in 0..16 {
            let x = F8::from_array(std::array::from_fn(|l| {
                (1.0 + (m * LANES + l) as f32 / 128.0) * 2f32.powi(e)
            }));
            let (r, inv_r) = sqrt_and_recip(x);
            for l in 0..LANES {
                let x = x.to_array()[l];
                assert_eq!(r.to_array()[l].to_bits(), x.sqrt().to_bits(), "√{x}");
                let y = inv_r.to_array()[l];
                assert_eq!(y.to_bits(), (1.0 / x.sqrt()).to_bits(), "1/√{x}");
                let exact = 1.0 / f64::from(x).sqrt();
                assert!(
                    (f64::from(y) - exact).abs() <= f64::from(f32::EPSILON) * exact,
                    "1/√{x}"
                );
            }
        }
    }
}

#[test]
fn kernel_gradients_match() {
    kernel_matches(CubicSpline::new(H));
    kernel_matches(WendlandC2::new(H));
}

/// The dummy-wall sums in lanes against [`Adami2012Sums`]: the extrapolated pressure,
/// density, no-slip velocity and mirrored temperature of eight walls, each with its own three
/// fluid neighbours (the farther ones out of reach of some lanes), and a lane with none.
#[test]
fn wall_sums_match() {
    use crate::boundary::Adami2012Sums;
    use crate::equations::eos::{Eos, EosKind};
    let k = CubicSpline::new(H);
    let p = pairs();
    let (g, a_w) = (Vec2::new(0.0, -9.81), Vec2::new(0.3, 1.5));
    let v_wall = Vec2::new(0.1, -0.05);
    // Neighbour `q` of lane `l` at x_wf = the pair's x scaled by (1 + 0.6 q); lane 7
    // has none in reach.
    let x_wf =
        |l: usize, q: usize| p[l].0 * (1.0 + 0.6 * q as f64) * if l == 7 { 20.0 } else { 1.0 };
    let (pf, rhof, tf) = (
        |q: usize| 1.0e4 + 3.0e3 * q as f64,
        |q: usize| 1000.0 + 2.0 * q as f64,
        |q: usize| 20.0 + 15.0 * q as f64,
    );
    let vf = |l: usize, q: usize| p[l].1 * (1.0 - 0.3 * q as f64);
    let mut lanes_sums = Adami2012SumsLanes::default();
    let mut exact = [Adami2012Sums::default(); LANES];
    for q in 0..3 {
        let x = V8 {
            x: lanes(|l| x_wf(l, q).x),
            y: lanes(|l| x_wf(l, q).y),
        };
        let s2 = F8::splat((k.support() * k.support()) as f32);
        let w = x.dot(x).simd_lt(s2) & k.w_lanes(x.dot(x).sqrt());
        let v = V8 {
            x: lanes(|l| vf(l, q).x),
            y: lanes(|l| vf(l, q).y),
        };
        lanes_sums.add(F8::splat(pf(q) as f32), F8::splat(rhof(q) as f32), v, x, w);
        lanes_sums.add_temperature(F8::splat(tf(q) as f32), w);
        for (l, e) in exact.iter_mut().enumerate() {
            let wk = k.w(x_wf(l, q).norm());
            e.add(pf(q), rhof(q), vf(l, q).into(), x_wf(l, q).into(), wk);
            e.add_temperature(tf(q), wk);
        }
    }
    let got = lanes_sums.to_sums();
    // Each lane's state, as the extrapolation takes it from the sums.
    let eos = Eos::new(EosKind::Tait, 1000.0, 62.6, 7.0);
    let values = |s: &Adami2012Sums| {
        let (p, rho, v, t) = s.wall_state(g, &eos, a_w, v_wall, 60.0);
        [p, rho - 1000.0, v.x, v.y, t]
    };
    let what = [
        "pressure",
        "density less ρ0",
        "no-slip vx",
        "no-slip vy",
        "mirrored temperature",
    ];
    for (q, what) in what.iter().enumerate() {
        let lane = F8::from_array(std::array::from_fn(|l| values(&got[l])[q] as f32));
        close(lane, |l| values(&exact[l])[q], what);
    }
    // The lane with no neighbour in reach: the wall's own values, at ρ0.
    let state = got[7].wall_state(g, &eos, a_w, v_wall, 60.0);
    assert_eq!(state, (0.0, 1000.0, v_wall, 60.0));
}

#[test]
fn pair_terms_match() {
    let k = CubicSpline::new(H);
    let p = pairs();
    let factor = |l: usize| k.grad_factor(p[l].0.norm(), 1.0 / p[l].0.norm());
    let grad = |l: usize| p[l].0 * factor(l);
    let gl = V8 {
        x: lanes(|l| grad(l).x),
        y: lanes(|l| grad(l).y),
    };
    let xl = V8 {
        x: lanes(|l| p[l].0.x),
        y: lanes(|l| p[l].0.y),
    };
    let vl = V8 {
        x: lanes(|l| p[l].1.x),
        y: lanes(|l| p[l].1.y),
    };
    let vol = 1.0e-4;
    let v_dot_x = lanes(|l| p[l].1.dot(&p[l].0));
    let c = continuity_term(F8::splat(vol as f32), vl.dot(gl));
    close(
        c,
        |l| continuity_term(vol, p[l].1.dot(&grad(l))),
        "continuity",
    );

    let d = DensityDiffusion::new(
        DiffusionModel::Fourtakas,
        0.1,
        H,
        62.6,
        1000.0,
        Vec2::new(0.0, -9.81),
    );
    let (rho_i, rho_j) = (|l: usize| 1000.0 + 0.01 * l as f64, 1000.5);
    let inv_r2 = |l: usize| 1.0 / p[l].0.norm_squared();
    let dl = d.lanes().term(
        lanes(|l| rho_i(l) - 1000.0),
        F8::splat(0.5),
        F8::splat(vol as f32),
        xl,
        xl.dot(gl),
        lanes(inv_r2),
    );
    let exact = |l: usize| {
        d.term(
            rho_i(l),
            rho_j,
            vol,
            p[l].0.into(),
            p[l].0.dot(&grad(l)),
            inv_r2(l),
        )
    };
    close(dl, exact, "density diffusion");

    let mut g = [F8::ZERO; 4];
    add_velocity_gradient_term(&mut g, F8::splat(vol as f32), vl, gl);
    for (q, gq) in g.iter().enumerate() {
        let exact = |l: usize| {
            let mut e = [0.0; 4];
            add_velocity_gradient_term(&mut e, vol, p[l].1.into(), grad(l).into());
            e[q]
        };
        close(*gq, exact, "velocity gradient");
    }

    let (m, si, sj) = (0.1, [-0.02, -0.021, 1e-6], [-0.019, -0.02, -2e-6]);
    let splat3 = |s: [f64; 3]| s.map(|x| F8::splat(x as f32));
    let st = stress_term(F8::splat(m as f32), splat3(si), splat3(sj), gl);
    let exact = |l: usize| stress_term(m, si, sj, grad(l).into());
    close(st.x, |l| exact(l).x, "stress term x");
    close(st.y, |l| exact(l).y, "stress term y");

    let av = Monaghan1992Viscosity {
        alpha: 0.1,
        beta: 0.2,
    };
    let r2 = lanes(|l| p[l].0.norm_squared());
    let av = av.resolve(H, 62.6);
    let a = av
        .lanes()
        .term(F8::splat(m as f32), F8::splat(1000.0), v_dot_x, r2, gl);
    let exact = |l: usize| {
        av.term(
            m,
            1000.0,
            p[l].1.dot(&p[l].0),
            p[l].0.norm_squared(),
            grad(l).into(),
        )
    };
    close(a.x, |l| exact(l).x, "artificial viscosity x");
    close(a.y, |l| exact(l).y, "artificial viscosity y");
}
