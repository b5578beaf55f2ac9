//! Deterministic random numbers that the CPU and the GPU draw alike.
//!
//! The hash is the published PCG hash (pcg-rxs-m-xs-32) from Jarzynski & Olano 2020, "Hash
//! Functions for GPU Rendering" (Journal of Computer Graphics Techniques 9(3)). It was chosen
//! because it needs nothing but wrapping `u32` multiplies, adds, shifts and xors, which WGSL
//! computes exactly like Rust, so `step.wgsl` draws the very same numbers as this module.

/// 2⁻²⁴: turns the top 24 bits of a hash into a float in [0, 1) exactly.
pub const UNIT_SCALE: f32 = 1.0 / 16_777_216.0;

/// The PCG hash (pcg-rxs-m-xs-32) of one 32-bit word, with wrapping arithmetic.
pub const fn pcg_hash(value: u32) -> u32 {
    let state = value.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

/// Chained PCG hash of the four coordinates of a draw: each one is xored into the previous hash
/// and hashed again, so changing any coordinate changes the result.
pub const fn hash4(seed: u32, index: u32, generation: u32, draw: u32) -> u32 {
    let hash = pcg_hash(seed);
    let hash = pcg_hash(hash ^ index);
    let hash = pcg_hash(hash ^ generation);
    pcg_hash(hash ^ draw)
}

/// A uniform number in [0, 1) for draw `draw` of particle `index` in its `generation`, under
/// `seed`: the top 24 bits of [`hash4`] times 2⁻²⁴ (exact in f32, so the GPU agrees bit for bit).
pub fn uniform(seed: u32, index: u32, generation: u32, draw: u32) -> f32 {
    (hash4(seed, index, generation, draw) >> 8) as f32 * UNIT_SCALE
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same hash written independently with u64 arithmetic reduced mod 2³².
    fn pcg_by_u64(value: u32) -> u32 {
        let modulus = 1_u64 << 32;
        let state = (u64::from(value) * 747_796_405 + 2_891_336_453) % modulus;
        let shift = (state >> 28) + 4;
        let word = (((state >> shift) ^ state) * 277_803_737) % modulus;
        ((word >> 22) ^ word) as u32
    }

    #[test]
    fn pcg_hash_matches_an_independent_u64_version() {
        for value in [
            0,
            1,
            2,
            3,
            255,
            65_535,
            1 << 31,
            u32::MAX - 1,
            u32::MAX,
            123_456_789,
        ] {
            assert_eq!(pcg_hash(value), pcg_by_u64(value), "value {value}");
        }
    }

    #[test]
    fn uniform_lies_in_the_unit_interval_with_mean_one_half() {
        let mut sum = 0.0_f64;
        let count = 100_000_u32;
        for index in 0..count {
            let u = uniform(7, index, 0, 0);
            assert!((0.0..1.0).contains(&u), "{u}");
            sum += f64::from(u);
        }
        let mean = sum / f64::from(count);
        assert!((mean - 0.5).abs() < 0.005, "mean {mean}");
    }

    #[test]
    fn every_coordinate_changes_the_draw() {
        let base = uniform(1, 2, 3, 4);
        assert_ne!(base, uniform(9, 2, 3, 4));
        assert_ne!(base, uniform(1, 9, 3, 4));
        assert_ne!(base, uniform(1, 2, 9, 4));
        assert_ne!(base, uniform(1, 2, 3, 9));
        assert_eq!(base, uniform(1, 2, 3, 4));
    }

    #[test]
    fn largest_hash_stays_below_one() {
        assert!(((u32::MAX >> 8) as f32 * UNIT_SCALE) < 1.0);
    }
}
