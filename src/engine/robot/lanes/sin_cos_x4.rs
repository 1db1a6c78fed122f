//! Sine and cosine of four lanes at once, for the batched forward kinematics of planar arms and
//! kinematic trees.
//!
//! This is `wide`'s `f64x4::sin_cos` (Agner Fog's vector class library algorithm), step for
//! step, except how the quadrant count q = round(|x|·2/π) reaches the integer unit: `wide`
//! converts lane by lane (AVX2 has no packed f64 → i64 conversion), which costs more than the
//! polynomials. Here q is read from the mantissa of q + 1.5·2⁵², exact while q < 2⁵¹. Only
//! q's two lowest bits are used, so the results are bit for bit `wide`'s; a loop in which any
//! lane fell outside that range (or was not finite) runs again with `wide`'s own.

use wide::{f64x4, u64x4};

/// 1.5·2⁵²: adding it to an integer-valued 0 ≤ q < 2⁵¹ puts q in the low mantissa bits.
const INTEGER_MAGIC: f64 = 6_755_399_441_055_744.0;

/// The largest quadrant count the mantissa trick represents exactly.
const QUADRANT_LIMIT: f64 = 2_251_799_813_685_248.0; // 2⁵¹

/// The sine's polynomial coefficients, as published, digit for digit.
#[allow(clippy::excessive_precision)]
const SIN_COEFFICIENTS: [f64; 6] = [
    -1.666_666_666_666_663_072_95E-1,
    8.333_333_333_322_118_588_78E-3,
    -1.984_126_982_958_953_859_96E-4,
    2.755_731_362_138_572_452_13E-6,
    -2.505_074_776_285_780_728_66E-8,
    1.589_623_015_765_465_680_60E-10,
];

/// The cosine's polynomial coefficients, as published.
#[allow(clippy::excessive_precision)]
const COS_COEFFICIENTS: [f64; 6] = [
    4.166_666_666_666_659_292_18E-2,
    -1.388_888_888_887_305_641_16E-3,
    2.480_158_728_885_170_453_48E-5,
    -2.755_731_417_929_673_881_12E-7,
    2.087_570_084_197_473_167_78E-9,
    -1.135_853_652_138_768_173_00E-11,
];

/// π/2 in three parts (Cody–Waite), the largest first.
#[allow(clippy::excessive_precision)]
const HALF_PI_PARTS: [f64; 3] = [
    7.853_981_554_508_209_228_515_625E-1 * 2.,
    7.946_627_356_147_928_367_14E-9 * 2.,
    3.061_616_997_868_382_943_07E-17 * 2.,
];

/// The constants of the sine and cosine, one vector `V` of lanes each. A four-lane loop takes
/// them once through [`Constants::in_memory`]: then each multiply-add reads its coefficient
/// straight from memory as an operand, where a constant the compiler can see costs a broadcast
/// instruction of its own on every call (the loop has too few registers to keep them all).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Constants<V> {
    pub(crate) sin: [V; 6],
    pub(crate) cos: [V; 6],
    pub(crate) half_pi: [V; 3],
    pub(crate) two_over_pi: V,
    pub(crate) quadrant_limit: V,
    pub(crate) integer_magic: V,
    pub(crate) half: V,
    pub(crate) one: V,
}

impl<V: Copy> Constants<V> {
    /// Every constant through `f`, for vectors of another width.
    #[inline(always)]
    pub(crate) fn map<W>(&self, f: impl Fn(V) -> W) -> Constants<W> {
        Constants {
            sin: self.sin.map(&f),
            cos: self.cos.map(&f),
            half_pi: self.half_pi.map(&f),
            two_over_pi: f(self.two_over_pi),
            quadrant_limit: f(self.quadrant_limit),
            integer_magic: f(self.integer_magic),
            half: f(self.half),
            one: f(self.one),
        }
    }
}

const fn lanes(v: f64) -> f64x4 {
    f64x4::new([v; 4])
}

const fn lanes_of<const N: usize>(values: [f64; N]) -> [f64x4; N] {
    let mut out = [lanes(0.0); N];
    let mut i = 0;
    while i < N {
        out[i] = lanes(values[i]);
        i += 1;
    }
    out
}

pub(crate) static CONSTANTS: Constants<f64x4> = Constants {
    sin: lanes_of(SIN_COEFFICIENTS),
    cos: lanes_of(COS_COEFFICIENTS),
    half_pi: lanes_of(HALF_PI_PARTS),
    two_over_pi: lanes(2.0 / std::f64::consts::PI),
    quadrant_limit: lanes(QUADRANT_LIMIT),
    integer_magic: lanes(INTEGER_MAGIC),
    half: lanes(0.5),
    one: lanes(1.0),
};

impl Constants<f64x4> {
    /// The constants behind a reference the compiler cannot see through, for hot loops (see
    /// the type's comment). The values are the same; only where they are read from differs.
    #[inline(always)]
    fn in_memory() -> &'static Constants<f64x4> {
        std::hint::black_box(&CONSTANTS)
    }
}

/// Sines and cosines for a loop of many steps that checks the range once, at its end: each
/// step only notes whether its lanes were in range, so the loop has no branch and no call
/// that would crowd its registers. Where [`GuardedSinCos::all_in_range`] fails the loop's
/// results are wrong and it runs again with `wide`'s [`exact_sin_cos`]; otherwise they are bit
/// for bit the same. Not `Copy`: a copy would keep its own record of the range.
pub(crate) struct GuardedSinCos<'a> {
    constants: &'a Constants<f64x4>,
    in_range: f64x4,
}

impl Default for GuardedSinCos<'_> {
    #[inline(always)]
    fn default() -> Self {
        let constants = Constants::in_memory();
        Self {
            constants,
            in_range: constants.one.simd_eq(constants.one),
        }
    }
}

impl GuardedSinCos<'_> {
    #[inline(always)]
    pub(crate) fn eval(&mut self, v: f64x4) -> (f64x4, f64x4) {
        let (sin, cos, in_range) = sin_cos_unguarded(v, self.constants);
        self.in_range &= in_range;
        (sin, cos)
    }

    /// Whether every lane of every step so far was in the fast path's range.
    #[inline(always)]
    pub(crate) fn all_in_range(&self) -> bool {
        self.in_range.all()
    }
}

/// `wide`'s sine and cosine, for the rare loop that [`GuardedSinCos`] sends back.
#[inline(always)]
pub(crate) fn exact_sin_cos(v: f64x4) -> (f64x4, f64x4) {
    v.sin_cos()
}

/// The fast path on every lane, with a mask of the lanes it is exact for: the others (huge or
/// not finite) get meaningless values.
#[inline(always)]
fn sin_cos_unguarded(v: f64x4, k: &Constants<f64x4>) -> (f64x4, f64x4, f64x4) {
    let xa = v.abs();
    let y = (xa * k.two_over_pi).round_ties_even();
    // NaN and infinity fail the comparison too.
    let in_range = y.simd_lt(k.quadrant_limit);
    let q: u64x4 = bytemuck::cast(y + k.integer_magic);

    let [dp1, dp2, dp3] = k.half_pi;
    let x = y.mul_neg_add(dp3, y.mul_neg_add(dp2, y.mul_neg_add(dp1, xa)));
    let x2 = x * x;
    let mut s = polynomial_5(x2, &k.sin);
    let mut c = polynomial_5(x2, &k.cos);
    s = (x * x2).mul_add(s, x);
    c = (x2 * x2).mul_add(c, x2.mul_neg_add(k.half, k.one));

    let one = u64x4::splat(1);
    let swap: f64x4 = bytemuck::cast(!(q & one).simd_eq(u64x4::ZERO));
    let sign_sin: f64x4 = bytemuck::cast((q << 62) ^ bytemuck::cast::<f64x4, u64x4>(v));
    let sin = swap.select(c, s).flip_signs(sign_sin);
    let sign_cos: f64x4 = bytemuck::cast(((q + one) & u64x4::splat(2)) << 62);
    let cos = swap.select(s, c) ^ sign_cos;
    (sin, cos, in_range)
}

/// `wide`'s `polynomial_5!`: c0 + c1·x + … + c5·x⁵ in its order of operations.
#[inline(always)]
fn polynomial_5(x: f64x4, c: &[f64x4; 6]) -> f64x4 {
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
        let (ws, wc) = v.sin_cos();
        let mut guarded = GuardedSinCos::default();
        let (s, c) = guarded.eval(v);
        let in_range = lanes
            .iter()
            .all(|x| (x.abs() * (2.0 / std::f64::consts::PI)).round() < QUADRANT_LIMIT);
        assert_eq!(guarded.all_in_range(), in_range, "range of {lanes:?}");
        if in_range {
            assert_eq!(bits(s), bits(ws), "sin of {lanes:?}");
            assert_eq!(bits(c), bits(wc), "cos of {lanes:?}");
        }
        // One lane out of range at any step fails the whole loop.
        guarded.eval(f64x4::splat(0.5));
        assert_eq!(guarded.all_in_range(), in_range, "range after {lanes:?}");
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
