//! Sine and cosine of four lanes at once, for the batched forward kinematics.
//!
//! This is `wide`'s `f64x4::sin_cos` (Agner Fog's vector class library algorithm), step for
//! step, except how the quadrant count q = round(|x|·2/π) reaches the integer unit: `wide`
//! converts lane by lane (AVX2 has no packed f64 → i64 conversion), which costs more than the
//! polynomials. Here q is read from the mantissa of q + 1.5·2⁵², exact while q < 2⁵¹. Only
//! q's two lowest bits are used, so the results are bit for bit `wide`'s; any lane outside that
//! range (or not finite) sends the four lanes to `wide`'s own.

use wide::{f64x4, u64x4};

/// 1.5·2⁵²: adding it to an integer-valued 0 ≤ q < 2⁵¹ puts q in the low mantissa bits.
const INTEGER_MAGIC: f64 = 6_755_399_441_055_744.0;

/// The largest quadrant count the mantissa trick represents exactly.
const QUADRANT_LIMIT: f64 = 2_251_799_813_685_248.0; // 2⁵¹

// The coefficients are written as published, digit for digit.
#[allow(clippy::excessive_precision)]
#[inline(always)]
pub fn sin_cos(v: f64x4) -> (f64x4, f64x4) {
    let p0sin = f64x4::splat(-1.666_666_666_666_663_072_95E-1);
    let p1sin = f64x4::splat(8.333_333_333_322_118_588_78E-3);
    let p2sin = f64x4::splat(-1.984_126_982_958_953_859_96E-4);
    let p3sin = f64x4::splat(2.755_731_362_138_572_452_13E-6);
    let p4sin = f64x4::splat(-2.505_074_776_285_780_728_66E-8);
    let p5sin = f64x4::splat(1.589_623_015_765_465_680_60E-10);

    let p0cos = f64x4::splat(4.166_666_666_666_659_292_18E-2);
    let p1cos = f64x4::splat(-1.388_888_888_887_305_641_16E-3);
    let p2cos = f64x4::splat(2.480_158_728_885_170_453_48E-5);
    let p3cos = f64x4::splat(-2.755_731_417_929_673_881_12E-7);
    let p4cos = f64x4::splat(2.087_570_084_197_473_167_78E-9);
    let p5cos = f64x4::splat(-1.135_853_652_138_768_173_00E-11);

    let dp1 = f64x4::splat(7.853_981_554_508_209_228_515_625E-1 * 2.);
    let dp2 = f64x4::splat(7.946_627_356_147_928_367_14E-9 * 2.);
    let dp3 = f64x4::splat(3.061_616_997_868_382_943_07E-17 * 2.);

    let xa = v.abs();
    let y = (xa * f64x4::splat(2.0 / std::f64::consts::PI)).round_ties_even();
    // NaN and infinity fail the comparison too.
    if !y.simd_lt(f64x4::splat(QUADRANT_LIMIT)).all() {
        return v.sin_cos();
    }
    let q: u64x4 = bytemuck::cast(y + f64x4::splat(INTEGER_MAGIC));

    let x = y.mul_neg_add(dp3, y.mul_neg_add(dp2, y.mul_neg_add(dp1, xa)));
    let x2 = x * x;
    let mut s = polynomial_5(x2, [p0sin, p1sin, p2sin, p3sin, p4sin, p5sin]);
    let mut c = polynomial_5(x2, [p0cos, p1cos, p2cos, p3cos, p4cos, p5cos]);
    s = (x * x2).mul_add(s, x);
    c = (x2 * x2).mul_add(c, x2.mul_neg_add(f64x4::splat(0.5), f64x4::splat(1.0)));

    let one = u64x4::splat(1);
    let swap: f64x4 = bytemuck::cast(!(q & one).simd_eq(u64x4::ZERO));
    let sign_sin: f64x4 = bytemuck::cast((q << 62) ^ bytemuck::cast::<f64x4, u64x4>(v));
    let sin = swap.select(c, s).flip_signs(sign_sin);
    let sign_cos: f64x4 = bytemuck::cast(((q + one) & u64x4::splat(2)) << 62);
    let cos = swap.select(s, c) ^ sign_cos;
    (sin, cos)
}

/// `wide`'s `polynomial_5!`: c0 + c1·x + … + c5·x⁵ in its order of operations.
#[inline(always)]
fn polynomial_5(x: f64x4, c: [f64x4; 6]) -> f64x4 {
    let x2 = x * x;
    let x4 = x2 * x2;
    c[3].mul_add(x, c[2])
        .mul_add(x2, c[5].mul_add(x, c[4]).mul_add(x4, c[1].mul_add(x, c[0])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn bits(v: f64x4) -> [u64; 4] {
        v.to_array().map(f64::to_bits)
    }

    fn assert_same(lanes: [f64; 4]) {
        let v = f64x4::new(lanes);
        let (s, c) = sin_cos(v);
        let (ws, wc) = v.sin_cos();
        assert_eq!(bits(s), bits(ws), "sin of {lanes:?}");
        assert_eq!(bits(c), bits(wc), "cos of {lanes:?}");
    }

    #[test]
    fn equals_wide_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for scale in [1e-300, 1e-8, 0.5, 3.0, 20.0, 1e6, 1e14] {
            for _ in 0..20_000 {
                assert_same(std::array::from_fn(|_| rng.random_range(-scale..scale)));
            }
        }
        let pi = std::f64::consts::PI;
        let special = [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            pi / 4.0,
            pi / 2.0,
            -pi / 2.0,
            pi,
            -pi,
            1.5 * pi,
            2.0 * pi,
            QUADRANT_LIMIT * 1.5,
            QUADRANT_LIMIT * 1.6,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for a in special {
            for b in [0.3, a, -a] {
                assert_same([a, b, -a, 1.0]);
            }
        }
    }
}
