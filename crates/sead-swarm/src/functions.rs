//! Standard test functions with their optima, as [`Problem`]s.
//!
//! Definitions and the usual search boxes follow Jamil & Yang (2013), "A literature survey
//! of benchmark functions for global optimisation problems", Int. J. Math. Modelling and
//! Numerical Optimisation 4(2), 150-194. Every function has its global minimum 0.

use crate::{Problem, SwarmError};

/// Sphere, `sum x_i^2`; minimum 0 at the origin. Unimodal.
pub fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

/// Rosenbrock, `sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2`; minimum 0 at `(1, ..., 1)`.
/// A curved valley.
pub fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

/// Rastrigin, `10 n + sum x_i^2 - 10 cos(2 pi x_i)`; minimum 0 at the origin. Highly
/// multimodal (a local minimum near every integer point).
pub fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (std::f64::consts::TAU * v).cos())
            .sum::<f64>()
}

/// Ackley, `-20 exp(-0.2 sqrt(mean x_i^2)) - exp(mean cos(2 pi x_i)) + 20 + e`; minimum 0
/// at the origin. Multimodal with a nearly flat outer region.
pub fn ackley(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let sq = x.iter().map(|v| v * v).sum::<f64>() / n;
    let cs = x
        .iter()
        .map(|v| (std::f64::consts::TAU * v).cos())
        .sum::<f64>()
        / n;
    (-20.0 * (-0.2 * sq.sqrt()).exp() - cs.exp() + 20.0 + std::f64::consts::E).max(0.0)
}

/// Griewank, `1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i))`; minimum 0 at the origin.
/// Multimodal, with interacting coordinates.
pub fn griewank(x: &[f64]) -> f64 {
    let s = x.iter().map(|v| v * v).sum::<f64>() / 4000.0;
    let p = x
        .iter()
        .enumerate()
        .map(|(i, v)| (v / ((i + 1) as f64).sqrt()).cos())
        .product::<f64>();
    1.0 + s - p
}

/// One of the standard test functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TestFunction {
    /// [`sphere`], box `[-100, 100]^n`.
    Sphere,
    /// [`rosenbrock`], box `[-30, 30]^n`.
    Rosenbrock,
    /// [`rastrigin`], box `[-5.12, 5.12]^n`.
    Rastrigin,
    /// [`ackley`], box `[-32.768, 32.768]^n`.
    Ackley,
    /// [`griewank`], box `[-600, 600]^n`.
    Griewank,
}

impl TestFunction {
    /// All of them, in the order of the report.
    pub const ALL: [TestFunction; 5] = [
        TestFunction::Sphere,
        TestFunction::Rosenbrock,
        TestFunction::Rastrigin,
        TestFunction::Ackley,
        TestFunction::Griewank,
    ];

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            TestFunction::Sphere => "sphere",
            TestFunction::Rosenbrock => "rosenbrock",
            TestFunction::Rastrigin => "rastrigin",
            TestFunction::Ackley => "ackley",
            TestFunction::Griewank => "griewank",
        }
    }

    /// The function's value at `x`.
    pub fn value(self, x: &[f64]) -> f64 {
        match self {
            TestFunction::Sphere => sphere(x),
            TestFunction::Rosenbrock => rosenbrock(x),
            TestFunction::Rastrigin => rastrigin(x),
            TestFunction::Ackley => ackley(x),
            TestFunction::Griewank => griewank(x),
        }
    }

    /// The usual search interval, the same in every dimension.
    pub fn interval(self) -> [f64; 2] {
        match self {
            TestFunction::Sphere => [-100.0, 100.0],
            TestFunction::Rosenbrock => [-30.0, 30.0],
            TestFunction::Rastrigin => [-5.12, 5.12],
            TestFunction::Ackley => [-32.768, 32.768],
            TestFunction::Griewank => [-600.0, 600.0],
        }
    }

    /// The global minimiser in dimension `dim`.
    pub fn optimum_x(self, dim: usize) -> Vec<f64> {
        match self {
            TestFunction::Rosenbrock => vec![1.0; dim],
            _ => vec![0.0; dim],
        }
    }

    /// The global minimum (0 for all of them).
    pub fn optimum_cost(self) -> f64 {
        0.0
    }

    /// The function on its usual box in dimension `dim`.
    ///
    /// # Errors
    /// [`SwarmError::EmptyBounds`] for `dim == 0`; [`SwarmError::InvalidParameter`] for
    /// Rosenbrock with `dim < 2`.
    ///
    /// ```
    /// use sead_swarm::{functions::TestFunction, Problem};
    /// let p = TestFunction::Rastrigin.problem(8)?;
    /// assert_eq!(p.bounds().len(), 8);
    /// assert_eq!(p.cost(&TestFunction::Rastrigin.optimum_x(8)), 0.0);
    /// # Ok::<(), sead_swarm::SwarmError>(())
    /// ```
    pub fn problem(self, dim: usize) -> Result<TestProblem, SwarmError> {
        if dim == 0 {
            return Err(SwarmError::EmptyBounds);
        }
        if self == TestFunction::Rosenbrock && dim < 2 {
            return Err(SwarmError::InvalidParameter {
                name: "dim",
                reason: format!("Rosenbrock needs at least 2 dimensions, got {dim}"),
            });
        }
        Ok(TestProblem {
            function: self,
            bounds: vec![self.interval(); dim],
        })
    }
}

/// A [`TestFunction`] on a box.
#[derive(Clone, Debug, PartialEq)]
pub struct TestProblem {
    function: TestFunction,
    bounds: Vec<[f64; 2]>,
}

impl TestProblem {
    /// The function on a custom box.
    ///
    /// # Errors
    /// Invalid bounds ([`crate::check_bounds`]).
    pub fn with_bounds(function: TestFunction, bounds: Vec<[f64; 2]>) -> Result<Self, SwarmError> {
        crate::check_bounds(&bounds)?;
        Ok(Self { function, bounds })
    }

    /// Which function.
    pub fn function(&self) -> TestFunction {
        self.function
    }
}

impl Problem for TestProblem {
    fn bounds(&self) -> &[[f64; 2]] {
        &self.bounds
    }

    fn cost(&self, x: &[f64]) -> f64 {
        self.function.value(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_is_zero_at_its_optimum_and_positive_elsewhere() {
        for f in TestFunction::ALL {
            for dim in [2, 8, 30] {
                let x = f.optimum_x(dim);
                assert!(f.value(&x).abs() < 1e-12, "{} at optimum", f.name());
                let mut y = x.clone();
                y[0] += 0.5;
                assert!(f.value(&y) > 1e-3, "{} off optimum", f.name());
            }
        }
    }

    #[test]
    fn known_values() {
        assert_eq!(sphere(&[1.0, 2.0]), 5.0);
        assert!((rosenbrock(&[-1.2, 1.0]) - 24.2).abs() < 1e-12);
        assert!((rastrigin(&[1.0, 1.0]) - 2.0).abs() < 1e-12);
        assert!((griewank(&[0.0, 0.0]) - 0.0).abs() < 1e-15);
        // Ackley at (1, 1): -20 exp(-0.2) - exp(1) + 20 + e = 20 (1 - exp(-0.2)).
        assert!((ackley(&[1.0, 1.0]) - 20.0 * (1.0 - (-0.2f64).exp())).abs() < 1e-12);
    }
}
