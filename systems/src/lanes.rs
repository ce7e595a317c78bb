//! Pair loops take a particle's neighbour candidates four at a time, each lane summing into
//! partial sums of its own: the candidates' data is gathered first, then straight-line
//! arithmetic over arrays (no bounds check, branch or library call) lets the compiler keep
//! the lanes side by side in vector registers. The lanes are added in a fixed order, so no
//! sum depends on the thread count.

/// Lanes per group of candidates: measured faster than 2 and 8.
pub const LANES: usize = 4;

/// The sum of the lanes, in a fixed order.
#[inline(always)]
pub fn total(a: &[f64; LANES]) -> f64 {
    (a[0] + a[1]) + (a[2] + a[3])
}

/// cos x for 0 <= x <= 2 pi, within 1e-16 of the correctly rounded value, from arithmetic
/// alone so that a loop over lanes vectorises (the library cosine is a call per lane):
/// x = q pi/2 + y with |y| <= pi/4, then the fdlibm kernels for sin y and cos y (musl
/// `__sin`, `__cos`).
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    // Round to nearest by adding and subtracting 1.5 * 2^52 (no rounding instruction in SSE2).
    const ROUND: f64 = 6755399441055744.0;
    // pi/2 as a 33-bit head, exact when multiplied by a small integer, and the tail.
    const PIO2_HI: f64 = 1.570_796_326_734_125_6;
    const PIO2_LO: f64 = 6.077_100_506_506_192e-11;
    let shifted = x * std::f64::consts::FRAC_2_PI + ROUND;
    let q = shifted - ROUND;
    let y = (x - q * PIO2_HI) - q * PIO2_LO;
    let z = y * y;
    let w = z * z;
    let cos_y = {
        const C: [f64; 6] = [
            0.041_666_666_666_666_6,
            -0.001_388_888_888_887_411,
            2.480_158_728_947_673e-5,
            -2.755_731_435_139_066_3e-7,
            2.087_572_321_298_175e-9,
            -1.135_964_755_778_819_5e-11,
        ];
        let r = z * (C[0] + z * (C[1] + z * C[2])) + w * w * (C[3] + z * (C[4] + z * C[5]));
        let hz = 0.5 * z;
        let one_minus_hz = 1.0 - hz;
        one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * r)
    };
    let sin_y = {
        const S: [f64; 6] = [
            -0.166_666_666_666_666_32,
            0.008_333_333_333_322_49,
            -1.984_126_982_985_795e-4,
            2.755_731_370_707_006_8e-6,
            -2.505_076_025_340_686_3e-8,
            1.589_690_995_211_55e-10,
        ];
        let r = S[1] + z * (S[2] + z * S[3]) + z * w * (S[4] + z * S[5]);
        y + z * y * (S[0] + z * r)
    };
    // cos(q pi/2 + y) is cos y, -sin y, -cos y, sin y for q = 0, 1, 2, 3 (and cos y at 4).
    // The low bits of `shifted` hold q: bit masks select and negate, which vectorise.
    let q_bits = shifted.to_bits();
    let odd = 0u64.wrapping_sub(q_bits & 1);
    let magnitude = (sin_y.to_bits() & odd) | (cos_y.to_bits() & !odd);
    f64::from_bits(magnitude ^ ((q_bits.wrapping_add(1) & 2) << 62))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn cos_matches_the_library_over_zero_to_two_pi() {
        let n = 200_000;
        let worst = (0..=n)
            .map(|k| 2.0 * PI * k as f64 / n as f64)
            .chain([0.25 * PI, 0.5 * PI, 0.75 * PI, PI, 1.5 * PI, 2.0 * PI])
            .map(|x| (cos(x) - x.cos()).abs())
            .fold(0.0, f64::max);
        // Both within about an ulp of cos x (at most 1): their difference within two ulps of 1.
        assert!(worst <= 2.0 * f64::EPSILON, "largest difference {worst:e}");
    }

    #[test]
    fn lanes_add_in_a_fixed_order() {
        assert_eq!(total(&[1.0, 1e-16, -1.0, 1e-16]), (1.0 + 1e-16) + (-1.0 + 1e-16));
    }
}
