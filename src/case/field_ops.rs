//! The operators of case-file expressions ([`super::field`]): exmex's default set of names,
//! each computed by the `libm` crate instead of the C library. An initial field or a wall
//! temperature in time decides results, and the C library's `sin`, `exp`, `pow`… may round
//! differently from one version (or one distribution) to the next; `libm` is Rust code built
//! from IEEE-754 operations, so an expression gives the same bits wherever sphfsi is built.

use exmex::{BinOp, MakeOperators, Operator};

/// A function of one argument, by its name in an expression.
type Named<'a> = (&'a str, fn(f64) -> f64);

/// exmex's operator factory over `f64` with `libm`'s functions.
#[derive(Clone, Debug)]
pub struct LibmOps;

/// A binary operator of priority `prio`.
fn bin(apply: fn(f64, f64) -> f64, prio: i64, is_commutative: bool) -> BinOp<f64> {
    BinOp {
        apply,
        prio,
        is_commutative,
    }
}

impl MakeOperators<f64> for LibmOps {
    fn make<'a>() -> Vec<Operator<'a, f64>> {
        use std::f64::consts::{E, PI, TAU};
        let unary: [Named<'a>; 26] = [
            ("abs", f64::abs),
            ("signum", f64::signum),
            ("sin", libm::sin),
            ("cos", libm::cos),
            ("tan", libm::tan),
            ("asin", libm::asin),
            ("acos", libm::acos),
            ("atan", libm::atan),
            ("sinh", libm::sinh),
            ("cosh", libm::cosh),
            ("tanh", libm::tanh),
            ("asinh", libm::asinh),
            ("acosh", libm::acosh),
            ("atanh", libm::atanh),
            ("floor", f64::floor),
            ("round", f64::round),
            ("ceil", f64::ceil),
            ("trunc", f64::trunc),
            ("fract", f64::fract),
            ("exp", libm::exp),
            ("sqrt", f64::sqrt),
            ("cbrt", libm::cbrt),
            ("ln", libm::log),
            ("log2", libm::log2),
            ("log10", libm::log10),
            ("log", libm::log),
        ];
        let mut ops = vec![
            Operator::make_bin("^", bin(libm::pow, 4, false)),
            Operator::make_bin("*", bin(|a, b| a * b, 2, true)),
            Operator::make_bin("/", bin(|a, b| a / b, 3, false)),
            Operator::make_bin_unary("+", bin(|a, b| a + b, 0, true), |a| a),
            Operator::make_bin_unary("-", bin(|a, b| a - b, 1, false), |a| -a),
            Operator::make_bin("atan2", bin(libm::atan2, 0, false)),
            Operator::make_bin("min", bin(f64::min, 0, false)),
            Operator::make_bin("max", bin(f64::max, 0, false)),
        ];
        ops.extend(
            unary
                .into_iter()
                .map(|(name, f)| Operator::make_unary(name, f)),
        );
        for (name, value) in [
            ("PI", PI),
            ("π", PI),
            ("E", E),
            ("e", E),
            ("TAU", TAU),
            ("τ", TAU),
        ] {
            ops.push(Operator::make_constant(name, value));
        }
        ops
    }
}
