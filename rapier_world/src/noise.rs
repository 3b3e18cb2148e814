//! Seeded Gaussian noise.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// A standard normal sample (ziggurat method: a table look-up and a multiply in the common case).
pub(crate) fn gaussian<R: Rng>(rng: &mut R) -> f64 {
    StandardNormal.sample(rng)
}
