//! Which part of a study one process runs.
//!
//! Run `k` of the list belongs to shard `k mod N` (round robin, so every shard gets a mix of
//! scenarios). The shard comes from `--shard I/N`, else from a Slurm job array
//! (`SLURM_ARRAY_TASK_ID` minus `SLURM_ARRAY_TASK_MIN`, and `SLURM_ARRAY_TASK_COUNT`), else
//! from a Kubernetes indexed Job (`JOB_COMPLETION_INDEX`, with the count from `--shards`),
//! else it is the whole study (`0/1`). One command line therefore runs unchanged in each.

use std::fmt;

use super::StudyError;

/// Shard `index` of `count` (`0 <= index < count`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Shard {
    /// 0-based index.
    pub index: usize,
    /// Number of shards (at least 1).
    pub count: usize,
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

fn invalid(reason: String) -> StudyError {
    StudyError::InvalidOption {
        name: "--shard",
        reason,
    }
}

impl Shard {
    /// The whole study.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Shard `index` of `count`.
    ///
    /// # Errors
    /// [`StudyError::InvalidOption`] unless `index < count`.
    pub fn new(index: usize, count: usize) -> Result<Self, StudyError> {
        if index >= count {
            return Err(invalid(format!(
                "shard {index} of {count}: need 0 <= I < N"
            )));
        }
        Ok(Self { index, count })
    }

    /// `I/N` as written on the command line.
    ///
    /// # Errors
    /// [`StudyError::InvalidOption`] for anything else.
    pub fn parse(text: &str) -> Result<Self, StudyError> {
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| invalid(format!("{text:?}: write I/N, e.g. 0/3")))?;
        let number = |s: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|e| invalid(format!("{text:?}: {s:?} is not a whole number ({e})")))
        };
        Self::new(number(i)?, number(n)?)
    }

    /// The shard of this process: `explicit` (`--shard`), else the Slurm array task, else
    /// the Kubernetes completion index with `count` (`--shards`), else the whole study;
    /// `env` looks a variable up (`std::env::var` in the command).
    ///
    /// # Errors
    /// [`StudyError::InvalidOption`] for unreadable variables, an index without a count, or
    /// an index out of range.
    pub fn resolve(
        explicit: Option<Shard>,
        count: Option<usize>,
        env: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Self, StudyError> {
        if let Some(shard) = explicit {
            return Ok(shard);
        }
        let number = |name: &str| -> Result<Option<usize>, StudyError> {
            env(name)
                .map(|v| {
                    v.trim()
                        .parse::<usize>()
                        .map_err(|e| invalid(format!("{name}={v:?} is not a whole number ({e})")))
                })
                .transpose()
        };
        if let Some(task) = number("SLURM_ARRAY_TASK_ID")? {
            let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let n = number("SLURM_ARRAY_TASK_COUNT")?.or(count).ok_or_else(|| {
                invalid(
                    "SLURM_ARRAY_TASK_ID is set but not SLURM_ARRAY_TASK_COUNT; give --shards N"
                        .to_owned(),
                )
            })?;
            let index = task.checked_sub(min).ok_or_else(|| {
                invalid(format!(
                    "SLURM_ARRAY_TASK_ID {task} < SLURM_ARRAY_TASK_MIN {min}"
                ))
            })?;
            return Self::new(index, n);
        }
        if let Some(index) = number("JOB_COMPLETION_INDEX")? {
            let n = count.ok_or_else(|| {
                invalid(
                    "JOB_COMPLETION_INDEX is set: give the Job's completions as --shards N"
                        .to_owned(),
                )
            })?;
            return Self::new(index, n);
        }
        match count {
            Some(n) if n != 1 => Err(invalid(format!(
                "--shards {n} without --shard I/N, a Slurm array or a Kubernetes index"
            ))),
            _ => Ok(Self::WHOLE),
        }
    }

    /// Run `run` belongs to this shard.
    pub fn owns(&self, run: usize) -> bool {
        run % self.count == self.index
    }

    /// `shard-I-of-N`, the stem of the shard's files.
    pub fn stem(&self) -> String {
        format!("shard-{}-of-{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(vars: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |name| {
            vars.iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| (*v).to_owned())
        }
    }

    #[test]
    fn explicit_then_slurm_then_kubernetes_then_whole() {
        let slurm = [
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_MIN", "4"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
            ("JOB_COMPLETION_INDEX", "0"),
        ];
        assert_eq!(
            Shard::resolve(Some(Shard::parse("2/7").unwrap()), None, &env(&slurm)).unwrap(),
            Shard { index: 2, count: 7 }
        );
        assert_eq!(
            Shard::resolve(None, None, &env(&slurm)).unwrap(),
            Shard { index: 1, count: 3 }
        );
        let k8s = [("JOB_COMPLETION_INDEX", "2")];
        assert_eq!(
            Shard::resolve(None, Some(4), &env(&k8s)).unwrap(),
            Shard { index: 2, count: 4 }
        );
        assert!(Shard::resolve(None, None, &env(&k8s)).is_err());
        assert!(Shard::resolve(None, Some(2), &env(&k8s)).is_err());
        assert_eq!(Shard::resolve(None, None, &env(&[])).unwrap(), Shard::WHOLE);
        assert!(Shard::resolve(None, Some(3), &env(&[])).is_err());
    }

    #[test]
    fn bad_shards_are_typed_errors() {
        for text in ["3/3", "a/2", "1", "1/0"] {
            assert!(Shard::parse(text).is_err(), "{text}");
        }
        let s = Shard::parse("1/3").unwrap();
        assert!(s.owns(4) && !s.owns(3));
        assert_eq!(s.stem(), "shard-1-of-3");
    }
}
