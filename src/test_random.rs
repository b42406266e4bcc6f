//! The randomized unit tests' numbers: a xorshift64 generator, so that each test draws
//! the same cases on every run and machine without a crate for it.

/// Uniform numbers in [0, 1) from `seed` (not zero), the same sequence on every run.
pub fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    assert_ne!(seed, 0, "xorshift needs a seed other than 0");
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    /// In [0, 1), spread over it (each tenth gets 8 to 12 % of 10,000 draws), and the
    /// same for the same seed.
    #[test]
    fn uniform_fills_the_unit_interval_alike_each_run() {
        let mut a = super::uniform(0x9e37_79b9_7f4a_7c15);
        let mut b = super::uniform(0x9e37_79b9_7f4a_7c15);
        let mut bins = [0usize; 10];
        for _ in 0..10_000 {
            let x = a();
            assert!((0.0..1.0).contains(&x), "{x}");
            assert_eq!(x, b());
            bins[(x * 10.0) as usize] += 1;
        }
        assert!(bins.iter().all(|&n| (800..=1200).contains(&n)), "{bins:?}");
    }
}
