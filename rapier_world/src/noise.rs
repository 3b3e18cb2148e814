//! Seeded Gaussian noise, without another dependency.

use rand::Rng;

/// A standard normal sample (Box–Muller; one of the pair is discarded for simplicity).
pub(crate) fn gaussian<R: Rng>(rng: &mut R) -> f64 {
    // 1 - u is in (0, 1], so the logarithm is finite.
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
