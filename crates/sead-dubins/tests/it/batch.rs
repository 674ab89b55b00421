//! Batch evaluation: same answers as single queries, for any rayon thread count.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use sead_dubins::{DubinsPath, batch};
use sead_geom::Pose2;

fn pairs(n: usize) -> Vec<(Pose2, Pose2)> {
    let mut rng = Pcg64Mcg::seed_from_u64(11);
    (0..n)
        .map(|_| {
            let mut p = || {
                Pose2::new(
                    rng.random_range(0.0..40_000.0),
                    rng.random_range(0.0..40_000.0),
                    rng.random_range(-3.2..3.2),
                )
            };
            (p(), p())
        })
        .collect()
}

#[test]
fn batch_is_bit_identical_for_any_thread_count() {
    let qs = pairs(5000);
    let r = 450.0;
    let sequential: Vec<f64> = qs
        .iter()
        .map(|&(a, b)| DubinsPath::shortest_length_m(a, b, r).unwrap())
        .collect();
    for threads in [1, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let lengths = pool.install(|| batch::shortest_lengths_m(&qs, r)).unwrap();
        assert_eq!(lengths, sequential, "{threads} threads");
        let words = pool.install(|| batch::shortest_words(&qs, r)).unwrap();
        assert!(words.iter().zip(&sequential).all(|((_, l), s)| l == s));
        let paths = pool
            .install(|| batch::shortest_paths(&qs[..500], r))
            .unwrap();
        for (p, &(a, b)) in paths.iter().zip(&qs) {
            assert_eq!(*p, DubinsPath::shortest(a, b, r).unwrap());
        }
    }
}

#[test]
fn batch_rejects_bad_radius() {
    let qs = pairs(3);
    assert!(matches!(
        batch::shortest_lengths_m(&qs, 0.0),
        Err(sead_dubins::DubinsError::BadRadius { .. })
    ));
    assert_eq!(batch::shortest_lengths_m(&[], 1.0), Ok(vec![]));
}
