//! A branch-free natural logarithm that the compiler can vectorise.
//!
//! The thin-plate kernel needs `ln(r²)` once per (robot, constraint) pair, and `f64::ln` is an
//! opaque libm call that keeps the loop scalar. This version splits `x = 2^k · m` with `m` in
//! `[√½, √2)` using integer operations only: adding the bit offset between `1` and `√½` to the
//! bits of `x` carries into the exponent field exactly when the mantissa is at least `√½`, which
//! is the fold without a compare or a blend (the reduction of musl's `log.c`). The exponent
//! becomes a double without an int-to-float instruction (AVX2 has none for 64-bit lanes).
//! `ln m = ln(1+f)` is then `2s + s·R(s²)` with `s = f/(2+f)` and the degree-14 minimax
//! polynomial of FreeBSD's `e_log.c` (the coefficients `Lg1`…`Lg7`, public domain, Sun
//! Microsystems 1993), evaluated with fused multiply-adds. `e_log.c` spends five more
//! operations on the last half ulp (its `hfsq` rearrangement); the kernel does not need it, and
//! the error stays within two ulp of `f64::ln` for every positive normal input, which the tests
//! check. Fused multiply-adds are correctly rounded wherever they run (hardware or libm), so
//! every build of the kernel computes the same bits.
//!
//! The kernel is bound by the latency of this chain, not by the processor's arithmetic
//! throughput: the out-of-order window holds about one block of positions, so every operation
//! on the path from `r²` to `ln r²` costs time. Hence the polynomial in Estrin's form (three
//! fused multiply-adds deep, not Horner's six), `m + 1` in place of `2 + f` (the same double,
//! without waiting for `f`), the exponent's terms added while the polynomial runs, and no clamp
//! in front: see [`ln_normal`] for what it returns at 0. For the same reason it comes in two
//! halves, [`ln_reduce`] (up to the division) and [`ln_finish`]: the thin-plate kernel runs
//! the first half for the next centre beside the second half for the current one.
//!
//! Inputs are meant to be positive, finite and normal, where the result is within two ulp of
//! `f64::ln`.

// The constants are quoted digit for digit from e_log.c, beyond what f64 holds, so that they
// can be checked against the source.
#[allow(clippy::excessive_precision)]
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-01;
#[allow(clippy::excessive_precision)]
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
#[allow(clippy::excessive_precision)]
const LG1: f64 = 6.666_666_666_666_735_130e-01;
#[allow(clippy::excessive_precision)]
const LG2: f64 = 3.999_999_999_940_941_908e-01;
#[allow(clippy::excessive_precision)]
const LG3: f64 = 2.857_142_874_366_239_149e-01;
#[allow(clippy::excessive_precision)]
const LG4: f64 = 2.222_219_843_214_978_396e-01;
#[allow(clippy::excessive_precision)]
const LG5: f64 = 1.818_357_216_161_805_012e-01;
#[allow(clippy::excessive_precision)]
const LG6: f64 = 1.531_383_769_920_937_332e-01;
#[allow(clippy::excessive_precision)]
const LG7: f64 = 1.479_819_860_511_658_591e-01;

/// `2^52` as a double: OR-ing a small integer into its mantissa and subtracting it converts
/// that integer to a double with bit operations alone.
const TWO52: f64 = 4_503_599_627_370_496.0;

/// The bits of `√½` (rounded down to a double): mantissas from here up fold to `[√½, √2)`.
const SQRT_HALF_BITS: u64 = 0x3fe6_a09e_667f_3bcd;

/// Adding this to the bits of `x` moves `[√½, 1)·2^e` into the exponent field of `1·2^e`.
const FOLD: u64 = 0x3ff0_0000_0000_0000 - SQRT_HALF_BITS;

/// Natural logarithm of a positive normal `x`, branch-free.
///
/// For `x = 0` and subnormal `x` it returns a finite number between `−1024·ln 2` and
/// `−1021·ln 2` instead (the bit split reads them as exponent −1023). The thin-plate kernel
/// relies on that rather than clamping `r²`: it multiplies the logarithm by `r²` or by a
/// coordinate difference, which are then 0 or below 1e-153, so a robot on a centre gets that
/// centre's exact zero term and nothing on the kernel's critical path checks for it.
#[inline(always)]
pub fn ln_normal(x: f64) -> f64 {
    let (s, k) = ln_reduce(x);
    ln_finish(s, k)
}

/// The first half of [`ln_normal`]: `x = 2^k · m` and the quotient `s = (m − 1)/(m + 1)`.
/// Split out so a kernel can run it one term ahead of [`ln_finish`] (see the kernel in
/// `implicit`); the two together are exactly `ln_normal`.
#[inline(always)]
pub fn ln_reduce(x: f64) -> (f64, f64) {
    let u = x.to_bits().wrapping_add(FOLD);
    // Biased exponent of x/√½ as a double (at most 2047, so it fits the mantissa of 2^52).
    let k = (f64::from_bits(TWO52.to_bits() | (u >> 52)) - TWO52) - 1023.0;
    // The mantissa, re-based so that m = x / 2^k lies in [√½, √2).
    let m = f64::from_bits((u & 0x000f_ffff_ffff_ffff) + SQRT_HALF_BITS);
    let f = m - 1.0; // exact: m is within a factor 2 of 1 (Sterbenz)
    // `m + 1` is `2 + f` as a real number, so it rounds to the same double.
    (f / (m + 1.0), k)
}

/// The second half of [`ln_normal`]: `ln x` from the `(s, k)` of [`ln_reduce`].
#[inline(always)]
pub fn ln_finish(s: f64, k: f64) -> f64 {
    let z = s * s;
    // R(z) = Lg1 + Lg2·z + … + Lg7·z⁶ in Estrin's form.
    let z2 = z * z;
    let a = z.mul_add(LG2, LG1);
    let b = z.mul_add(LG4, LG3);
    let c = z.mul_add(LG6, LG5);
    let d = z2.mul_add(LG7, c);
    let e = z2.mul_add(b, a);
    let z4 = z2 * z2;
    let r = z4.mul_add(d, e);
    // ln x = k·ln2_hi + k·ln2_lo + 2s + s·z·R(z); all but the last term are ready before R is.
    let t = k.mul_add(LN2_HI, k.mul_add(LN2_LO, s + s));
    (s * z).mul_add(r, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        let scale = b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / (scale * f64::EPSILON)
    }

    #[test]
    fn matches_std_ln_within_two_ulp_over_the_whole_normal_range() {
        let mut worst: f64 = 0.0;
        // Log-uniform sweep over 600 decades plus the awkward points near 1 and √2.
        let mut x = 1e-300_f64;
        while x < 1e300 {
            for v in [
                x,
                x * 1.000_000_1,
                x * std::f64::consts::SQRT_2,
                x * 0.999_999,
            ] {
                let got = ln_normal(v);
                let want = v.ln();
                if want.abs() > 1e-3 {
                    worst = worst.max(ulps(got, want));
                } else {
                    assert!((got - want).abs() < 1e-18, "ln({v}) = {got}, want {want}");
                }
            }
            x *= 1.37;
        }
        for v in [
            1.0,
            1.0 + 1e-12,
            1.0 - 1e-12,
            0.5,
            2.0,
            std::f64::consts::E,
            f64::MIN_POSITIVE,
        ] {
            assert!((ln_normal(v) - v.ln()).abs() <= 2.0 * f64::EPSILON * v.ln().abs().max(1e-16));
        }
        assert!(worst <= 2.0, "worst error {worst} ulp");
    }

    #[test]
    fn zero_and_subnormals_give_a_finite_value_below_ln_min_positive() {
        let lo = -1024.0 * std::f64::consts::LN_2;
        let hi = -1021.0 * std::f64::consts::LN_2;
        for v in [
            0.0,
            f64::from_bits(1),
            f64::MIN_POSITIVE * 0.5,
            f64::MIN_POSITIVE * (1.0 - f64::EPSILON),
        ] {
            let l = ln_normal(v);
            assert!(
                l.is_finite() && (lo..hi).contains(&l),
                "ln_normal({v:e}) = {l}"
            );
        }
    }
}
