//! The Nelder-Mead simplex search (paper Sec. 5.2.3, Eqs. (27)-(32)).
//!
//! Nelder & Mead (1965), "A simplex method for function minimization", The Computer
//! Journal 7(4), 308-313, in the form of the paper's Steps 1-7: order the simplex
//! (Eq. 28), centroid of all but the highest vertex (Eq. 29), reflection (Eq. 30),
//! expansion or contraction (Eq. 31), shrink towards the lowest vertex, and the
//! convergence test of Eq. (32).

use crate::error::positive;
use crate::{RunResult, StopReason, StopRules, SwarmError};

/// Which spread of the simplex values Eq. (32) compares with epsilon.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ConvergenceTest {
    /// Standard deviation of the `n + 1` vertex values about their mean,
    /// `sqrt(sum (f_i - mean f)^2 / (n + 1)) < epsilon` (Nelder & Mead 1965).
    #[default]
    ValueStdDev,
    /// The paper's Eq. (32) as printed: root-mean-square deviation of the vertex values
    /// from `f(x_bar)`, the value at the centroid of Eq. (29) (one extra evaluation per
    /// iteration).
    CentroidDeviation,
}

/// Iterations per dimension allowed when the stop rules bound neither iterations nor
/// evaluations (the same cap as SciPy's `fmin`).
pub const DEFAULT_ITERATIONS_PER_DIMENSION: usize = 200;

/// Unchecked Nelder-Mead parameters (paper Sec. 5.2.3, Eqs. (27)-(32)).
///
/// Defaults: `epsilon = 0.001` as in the paper (after Eq. 32); the standard coefficients
/// of Nelder & Mead (1965): reflection `alpha = 1`, expansion `gamma = 2`, contraction
/// `beta = 0.5`, shrink `1/2` (the paper's Step 6).
///
/// ```
/// let nm = sead_swarm::NelderMeadParams::default();
/// assert_eq!(nm.tolerance, 0.001);
/// let nm = nm.check()?;
/// # Ok::<(), sead_swarm::SwarmError>(())
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NelderMeadParams {
    /// Convergence threshold epsilon of Eq. (32), `> 0`, in cost units.
    pub tolerance: f64,
    /// Reflection coefficient (alpha in Eq. 30), `> 0`.
    pub reflection: f64,
    /// Expansion coefficient (gamma in Eq. 31), `> 1`.
    pub expansion: f64,
    /// Contraction coefficient (beta in Eq. 31), in `(0, 1)`.
    pub contraction: f64,
    /// Shrink factor towards the lowest vertex (1/2 in Step 6), in `(0, 1)`.
    pub shrink: f64,
    /// Which spread Eq. (32) measures.
    pub convergence: ConvergenceTest,
}

impl Default for NelderMeadParams {
    fn default() -> Self {
        Self {
            tolerance: 0.001,
            reflection: 1.0,
            expansion: 2.0,
            contraction: 0.5,
            shrink: 0.5,
            convergence: ConvergenceTest::ValueStdDev,
        }
    }
}

impl NelderMeadParams {
    /// Validates the parameters.
    ///
    /// # Errors
    /// [`SwarmError::NonFiniteParameter`], [`SwarmError::NegativeCoefficient`],
    /// [`SwarmError::InvalidParameter`] or [`SwarmError::OutOfRange`] for a coefficient
    /// outside its interval.
    pub fn check(&self) -> Result<NelderMead, SwarmError> {
        positive("tolerance", self.tolerance)?;
        positive("reflection", self.reflection)?;
        positive("expansion", self.expansion)?;
        if self.expansion <= 1.0 || self.expansion <= self.reflection {
            return Err(SwarmError::InvalidParameter {
                name: "expansion",
                reason: format!(
                    "must exceed 1 and the reflection {}, got {}",
                    self.reflection, self.expansion
                ),
            });
        }
        for (name, value) in [("contraction", self.contraction), ("shrink", self.shrink)] {
            positive(name, value)?;
            if value >= 1.0 {
                return Err(SwarmError::OutOfRange {
                    name,
                    value,
                    low: 0.0,
                    high: 1.0,
                });
            }
        }
        Ok(NelderMead {
            params: self.clone(),
        })
    }
}

/// The validated Nelder-Mead simplex search ([`NelderMeadParams::check`]).
#[derive(Clone, Debug, PartialEq)]
pub struct NelderMead {
    params: NelderMeadParams,
}

impl NelderMead {
    /// The parameters.
    pub fn params(&self) -> &NelderMeadParams {
        &self.params
    }

    /// Minimises `f` (unbounded) from `x0` with the initial simplex
    /// `x0, x0 + initial_step[i] e_i` (Step 1).
    ///
    /// Stops at the first of: Eq. (32) passes ([`StopReason::Converged`]), or a rule of
    /// `stop`. When `stop` bounds neither iterations nor evaluations,
    /// [`DEFAULT_ITERATIONS_PER_DIMENSION`] `* n` iterations are allowed.
    /// `RunResult::history[k]` is the lowest vertex value after iteration `k`.
    /// A cost of `+inf` is allowed (the vertex is the worst); NaN is an error.
    ///
    /// # Errors
    /// [`SwarmError::EmptyBounds`] for an empty `x0`; [`SwarmError::DimensionMismatch`];
    /// [`SwarmError::NonFiniteInput`] for a non-finite start or step;
    /// [`SwarmError::InvalidParameter`] for a zero step; invalid stop rules;
    /// [`SwarmError::NanCost`].
    ///
    /// ```
    /// use sead_swarm::{functions::rosenbrock, NelderMeadParams, StopRules, StopReason};
    /// let nm = NelderMeadParams { tolerance: 1e-12, ..Default::default() }.check()?;
    /// let r = nm.minimize(rosenbrock, &[-1.2, 1.0], &[0.1, 0.1], &StopRules::default())?;
    /// assert_eq!(r.stop_reason, StopReason::Converged);
    /// assert!((r.best_x[0] - 1.0).abs() < 1e-3 && (r.best_x[1] - 1.0).abs() < 1e-3);
    /// # Ok::<(), sead_swarm::SwarmError>(())
    /// ```
    pub fn minimize<F: Fn(&[f64]) -> f64>(
        &self,
        f: F,
        x0: &[f64],
        initial_step: &[f64],
        stop: &StopRules,
    ) -> Result<RunResult, SwarmError> {
        let n = x0.len();
        if n == 0 {
            return Err(SwarmError::EmptyBounds);
        }
        if initial_step.len() != n {
            return Err(SwarmError::DimensionMismatch {
                what: "initial_step",
                expected: n,
                got: initial_step.len(),
            });
        }
        for (what, v) in [("x0", x0), ("initial_step", initial_step)] {
            if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(SwarmError::NonFiniteInput { what, index, value });
            }
        }
        if let Some(i) = initial_step.iter().position(|&s| s == 0.0) {
            return Err(SwarmError::InvalidParameter {
                name: "initial_step",
                reason: format!("entry {i} is zero, the simplex would be degenerate"),
            });
        }
        stop.check()?;
        let stop = if stop.is_bounded() {
            stop.clone()
        } else {
            StopRules {
                max_iterations: Some(DEFAULT_ITERATIONS_PER_DIMENSION * n),
                ..stop.clone()
            }
        };
        Search::new(&self.params, &f, &stop, n).run(x0, initial_step)
    }
}

/// One simplex search: vertices, values and the evaluation count.
struct Search<'p, F> {
    p: &'p NelderMeadParams,
    f: &'p F,
    stop: &'p StopRules,
    n: usize,
    evaluations: u64,
    /// `n + 1` vertices, row by row.
    vertices: Vec<f64>,
    values: Vec<f64>,
    centroid: Vec<f64>,
    trial_r: Vec<f64>,
    trial_e: Vec<f64>,
    trial_c: Vec<f64>,
}

/// Which scratch buffer holds a trial point.
#[derive(Clone, Copy)]
enum Trial {
    Reflected,
    Expanded,
    Contracted,
    Centroid,
}

/// Why an evaluation did not return a value.
enum Halt {
    Budget,
    Error(SwarmError),
}

impl<'p, F: Fn(&[f64]) -> f64> Search<'p, F> {
    fn new(p: &'p NelderMeadParams, f: &'p F, stop: &'p StopRules, n: usize) -> Self {
        Self {
            p,
            f,
            stop,
            n,
            evaluations: 0,
            vertices: vec![0.0; (n + 1) * n],
            values: vec![f64::INFINITY; n + 1],
            centroid: vec![0.0; n],
            trial_r: vec![0.0; n],
            trial_e: vec![0.0; n],
            trial_c: vec![0.0; n],
        }
    }

    fn eval(&mut self, x: &[f64]) -> Result<f64, Halt> {
        if self
            .stop
            .max_evaluations
            .is_some_and(|m| self.evaluations >= m)
        {
            return Err(Halt::Budget);
        }
        self.evaluations += 1;
        let v = (self.f)(x);
        if v.is_nan() {
            return Err(Halt::Error(SwarmError::NanCost {
                evaluation: self.evaluations,
            }));
        }
        Ok(v)
    }

    fn lowest(&self) -> usize {
        let mut l = 0;
        for (i, &v) in self.values.iter().enumerate() {
            if v < self.values[l] {
                l = i;
            }
        }
        l
    }

    fn result(&self, iterations: usize, stop_reason: StopReason, history: Vec<f64>) -> RunResult {
        let l = self.lowest();
        RunResult {
            best_x: self.vertices[l * self.n..(l + 1) * self.n].to_vec(),
            best_cost: self.values[l],
            iterations,
            evaluations: self.evaluations,
            stop_reason,
            history,
        }
    }

    fn run(mut self, x0: &[f64], step: &[f64]) -> Result<RunResult, SwarmError> {
        let n = self.n;
        for i in 0..=n {
            let row = &mut self.vertices[i * n..(i + 1) * n];
            row.copy_from_slice(x0);
            if i > 0 {
                row[i - 1] += step[i - 1];
            }
        }
        let mut history = Vec::new();
        for i in 0..=n {
            let row = std::mem::take(&mut self.vertices);
            let fx = self.eval(&row[i * n..(i + 1) * n]);
            self.vertices = row;
            match fx {
                Ok(v) => self.values[i] = v,
                Err(Halt::Budget) => {
                    history.push(self.values[self.lowest()]);
                    return Ok(self.result(0, StopReason::MaxEvaluations, history));
                }
                Err(Halt::Error(e)) => return Err(e),
            }
        }
        history.push(self.values[self.lowest()]);
        let mut iterations = 0;
        let mut best = history[0];
        let mut stalled_for = 0;
        loop {
            // Stop rules, then Eq. (32) (Step 7 of the previous iteration).
            if let Some(reason) = self
                .stop
                .reason(best, iterations, self.evaluations, stalled_for)
            {
                return Ok(self.result(iterations, reason, history));
            }
            iterations += 1;
            match self.iterate() {
                Ok(converged) => {
                    let now = self.values[self.lowest()];
                    if now < best {
                        best = now;
                        stalled_for = 0;
                    } else {
                        stalled_for += 1;
                    }
                    history.push(best);
                    if converged {
                        return Ok(self.result(iterations, StopReason::Converged, history));
                    }
                }
                Err(Halt::Budget) => {
                    history.push(self.values[self.lowest()]);
                    return Ok(self.result(iterations, StopReason::MaxEvaluations, history));
                }
                Err(Halt::Error(e)) => return Err(e),
            }
        }
    }

    /// Evaluates one of the trial buffers (taken out and put back to avoid a copy).
    fn eval_trial(&mut self, which: Trial) -> Result<f64, Halt> {
        let buf = std::mem::take(self.trial_mut(which));
        let r = self.eval(&buf);
        *self.trial_mut(which) = buf;
        r
    }

    fn trial_mut(&mut self, which: Trial) -> &mut Vec<f64> {
        match which {
            Trial::Reflected => &mut self.trial_r,
            Trial::Expanded => &mut self.trial_e,
            Trial::Contracted => &mut self.trial_c,
            Trial::Centroid => &mut self.centroid,
        }
    }

    /// Replaces vertex `i` by a trial point.
    fn accept(&mut self, i: usize, which: Trial, fx: f64) {
        let n = self.n;
        let buf = std::mem::take(self.trial_mut(which));
        self.vertices[i * n..(i + 1) * n].copy_from_slice(&buf);
        *self.trial_mut(which) = buf;
        self.values[i] = fx;
    }

    /// Eq. (29): the centroid of every vertex but `h`.
    fn compute_centroid(&mut self, h: usize) {
        let n = self.n;
        self.centroid.fill(0.0);
        for (i, row) in self.vertices.chunks_exact(n).enumerate() {
            if i != h {
                for (c, v) in self.centroid.iter_mut().zip(row) {
                    *c += v;
                }
            }
        }
        for c in &mut self.centroid {
            *c /= n as f64;
        }
    }

    /// Steps 2-7 once; returns whether Eq. (32) holds afterwards.
    fn iterate(&mut self) -> Result<bool, Halt> {
        let n = self.n;
        // Step 2, Eq. (28): highest h, second highest g, lowest l.
        let (mut l, mut h) = (0, 0);
        for (i, &v) in self.values.iter().enumerate() {
            if v < self.values[l] {
                l = i;
            }
            if v >= self.values[h] {
                h = i;
            }
        }
        if l == h {
            // All values equal: any other vertex is the highest.
            h = if l == 0 { 1 } else { 0 };
        }
        let mut g = l;
        for (i, &v) in self.values.iter().enumerate() {
            if i != h && v >= self.values[g] {
                g = i;
            }
        }
        let (fl, fg, fh) = (self.values[l], self.values[g], self.values[h]);
        self.compute_centroid(h);
        // Step 3, Eq. (30): reflection x_r = x_bar + alpha (x_bar - x_h).
        let xh = &self.vertices[h * n..(h + 1) * n];
        for ((r, &c), &xh) in self.trial_r.iter_mut().zip(&self.centroid).zip(xh) {
            *r = c + self.p.reflection * (c - xh);
        }
        let fr = self.eval_trial(Trial::Reflected)?;
        if fr < fl {
            // Steps 4-5, Eq. (31) first line: expansion x_e = x_bar + gamma (x_r - x_bar).
            for ((e, &c), &r) in self
                .trial_e
                .iter_mut()
                .zip(&self.centroid)
                .zip(&self.trial_r)
            {
                *e = c + self.p.expansion * (r - c);
            }
            let fe = self.eval_trial(Trial::Expanded)?;
            if fe < fr {
                self.accept(h, Trial::Expanded, fe);
            } else {
                self.accept(h, Trial::Reflected, fr);
            }
        } else if fr <= fg {
            self.accept(h, Trial::Reflected, fr);
        } else {
            // Step 6, Eq. (31) second line: contraction x_c = x_bar + beta (x_h' - x_bar),
            // x_h' the better of x_h and x_r.
            let (toward, f_toward) = if fr < fh {
                (&self.trial_r[..], fr)
            } else {
                (&self.vertices[h * n..(h + 1) * n], fh)
            };
            for ((k, &c), &t) in self.trial_c.iter_mut().zip(&self.centroid).zip(toward) {
                *k = c + self.p.contraction * (t - c);
            }
            let fc = self.eval_trial(Trial::Contracted)?;
            if fc < f_toward {
                self.accept(h, Trial::Contracted, fc);
            } else {
                // Shrink every vertex towards the lowest one: x_i <- x_l + s (x_i - x_l).
                self.trial_c
                    .copy_from_slice(&self.vertices[l * n..(l + 1) * n]);
                for i in (0..=n).filter(|&i| i != l) {
                    let row = &mut self.vertices[i * n..(i + 1) * n];
                    for (v, &xl) in row.iter_mut().zip(&self.trial_c) {
                        *v = xl + self.p.shrink * (*v - xl);
                    }
                    let row = std::mem::take(&mut self.vertices);
                    let fx = self.eval(&row[i * n..(i + 1) * n]);
                    self.vertices = row;
                    self.values[i] = fx?;
                }
            }
        }
        // Step 7, Eq. (32).
        let spread = match self.p.convergence {
            ConvergenceTest::ValueStdDev => {
                let mean = self.values.iter().sum::<f64>() / (n + 1) as f64;
                rms_about(&self.values, mean)
            }
            ConvergenceTest::CentroidDeviation => {
                let h = self.highest();
                self.compute_centroid(h);
                let fc = self.eval_trial(Trial::Centroid)?;
                rms_about(&self.values, fc)
            }
        };
        Ok(spread < self.p.tolerance)
    }

    fn highest(&self) -> usize {
        let mut h = 0;
        for (i, &v) in self.values.iter().enumerate() {
            if v > self.values[h] {
                h = i;
            }
        }
        h
    }
}

/// Root-mean-square deviation of `values` from `centre` (`NaN`-free inputs; an infinite
/// value gives an infinite spread, so the search goes on).
fn rms_about(values: &[f64], centre: f64) -> f64 {
    if !centre.is_finite() {
        return f64::INFINITY;
    }
    (values.iter().map(|v| (v - centre).powi(2)).sum::<f64>() / values.len() as f64).sqrt()
}
