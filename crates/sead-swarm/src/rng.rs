//! Seeded random streams and the few distributions the methods draw from.

use rand::{Rng, SeedableRng};

/// The generator every random choice comes from (PCG XSL RR 128/64, `rand_pcg::Pcg64`).
pub type SwarmRng = rand_pcg::Pcg64;

/// A generator from a seed; the same seed always gives the same stream.
///
/// ```
/// use rand::Rng;
/// let mut a = sead_swarm::rng_from_seed(7);
/// let mut b = sead_swarm::rng_from_seed(7);
/// assert_eq!(a.random::<u64>(), b.random::<u64>());
/// ```
pub fn rng_from_seed(seed: u64) -> SwarmRng {
    SwarmRng::seed_from_u64(seed)
}

/// A child stream forked from `parent`: one 64-bit draw of `parent` seeds it
/// ([`rng_from_seed`]). The way to hand independent streams to work that may run in
/// parallel: fork them in a fixed order first, then use them in any order or on any thread,
/// and each result depends only on its own stream. (Where a master seed and an index are
/// at hand instead of a generator, use [`derive_rng`].)
///
/// ```
/// let mut parent = sead_swarm::rng_from_seed(3);
/// let mut again = sead_swarm::rng_from_seed(3);
/// let a: Vec<_> = (0..3).map(|_| sead_swarm::fork_rng(&mut parent)).collect();
/// let b: Vec<_> = (0..3).map(|_| sead_swarm::fork_rng(&mut again)).collect();
/// assert_eq!(a, b);
/// assert_ne!(a[0], a[1]);
/// ```
pub fn fork_rng<R: Rng + ?Sized>(parent: &mut R) -> SwarmRng {
    rng_from_seed(parent.random())
}

/// An independent stream `stream` derived from `master_seed` (one per run, per UAV, ...).
///
/// Both the PCG state and its stream selector are derived with SplitMix64 from
/// `(master_seed, stream)`, so neighbouring streams are not correlated and
/// `derive_rng(s, k)` differs from `rng_from_seed(s)`.
///
/// ```
/// use rand::Rng;
/// let a = sead_swarm::derive_rng(1, 0).random::<u64>();
/// let b = sead_swarm::derive_rng(1, 1).random::<u64>();
/// assert_ne!(a, b);
/// assert_eq!(a, sead_swarm::derive_rng(1, 0).random::<u64>());
/// ```
pub fn derive_rng(master_seed: u64, stream: u64) -> SwarmRng {
    let mut s = splitmix64(master_seed ^ 0x5ead_5ead_5ead_5ead);
    s = splitmix64(s ^ splitmix64(stream.wrapping_add(0x9e37_79b9_7f4a_7c15)));
    let a = splitmix64(s);
    let b = splitmix64(a);
    let c = splitmix64(b);
    let d = splitmix64(c);
    let state = (u128::from(a) << 64) | u128::from(b);
    let selector = (u128::from(c) << 64) | u128::from(d);
    SwarmRng::new(state, selector)
}

/// One step of SplitMix64 (Steele, Lea & Flood 2014), used as a seed mixer.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A uniform draw in `[low, high]` (never outside, also when `low == high`).
#[inline]
pub(crate) fn uniform(rng: &mut SwarmRng, low: f64, high: f64) -> f64 {
    let u: f64 = rng.random();
    (low + (high - low) * u).clamp(low, high)
}

/// A standard normal draw (Box-Muller; one of the pair is discarded to keep the
/// draw sequence simple and stateless).
#[inline]
pub(crate) fn standard_normal(rng: &mut SwarmRng) -> f64 {
    // 1 - u is in (0, 1], so the logarithm is finite.
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Mantegna's scale sigma_u for a Levy-stable step of index 1.5:
/// (Gamma(2.5) sin(0.75 pi) / (Gamma(1.25) 1.5 2^0.25))^(1/1.5).
const MANTEGNA_SIGMA_U_1_5: f64 = 0.696_574_502_557_696_1;

/// A Levy-flight step of index beta = 1.5 by Mantegna's algorithm (Mantegna 1994,
/// Phys. Rev. E 49, 4677): u / |v|^(1/beta), u ~ N(0, sigma_u^2), v ~ N(0, 1).
#[inline]
pub(crate) fn levy_step(rng: &mut SwarmRng) -> f64 {
    let u = standard_normal(rng) * MANTEGNA_SIGMA_U_1_5;
    let v = standard_normal(rng).abs().max(f64::MIN_POSITIVE);
    u / v.powf(1.0 / 1.5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mantegna_sigma_matches_gamma_formula() {
        // Gamma(2.5) = 1.329340388179137, Gamma(1.25) = 0.906402477055477.
        let num = 1.329_340_388_179_137 * (0.75 * std::f64::consts::PI).sin();
        let den = 0.906_402_477_055_477 * 1.5 * 2f64.powf(0.25);
        let sigma = (num / den).powf(1.0 / 1.5);
        assert!((sigma - MANTEGNA_SIGMA_U_1_5).abs() < 1e-12, "{sigma}");
    }

    #[test]
    fn standard_normal_has_unit_moments() {
        let mut rng = rng_from_seed(3);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| standard_normal(&mut rng)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "{mean}");
        assert!((var - 1.0).abs() < 0.02, "{var}");
    }

    #[test]
    fn uniform_stays_in_closed_interval() {
        let mut rng = rng_from_seed(4);
        for _ in 0..10_000 {
            let x = uniform(&mut rng, -1.0, 2.0);
            assert!((-1.0..=2.0).contains(&x));
        }
        assert_eq!(uniform(&mut rng, 5.0, 5.0), 5.0);
    }

    #[test]
    fn derived_streams_differ_and_repeat() {
        let first: Vec<u64> = (0..4).map(|k| derive_rng(9, k).random()).collect();
        let again: Vec<u64> = (0..4).map(|k| derive_rng(9, k).random()).collect();
        assert_eq!(first, again);
        for i in 0..4 {
            for j in (i + 1)..4 {
                assert_ne!(first[i], first[j]);
            }
        }
    }
}
