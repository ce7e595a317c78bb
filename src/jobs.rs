//! The one job runner of the report's cases and the sweep's points: K jobs at a time, each in
//! its own rayon pool of max(1, cores/K) threads. Jobs are independent and the engine is
//! bit-identical across thread counts, so what they compute does not depend on K.

use anyhow::{Context, Result};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};

/// K workers sharing the machine's cores.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Runner {
    /// Jobs run at once.
    pub jobs: usize,
    /// Threads of each job's pool.
    pub threads: usize,
}

impl Runner {
    /// `jobs` workers (at least 1, at most `pending`, so that no pool sits idle) on
    /// max(1, cores/jobs) threads each.
    pub fn new(jobs: usize, pending: usize) -> Self {
        let jobs = jobs.clamp(1, pending.max(1));
        Self { jobs, threads: (cores() / jobs).max(1) }
    }

    /// Runs `work` on every item, `jobs` at a time, and hands each result to `done` in the
    /// worker that ran it, as it finishes. The first error stops the workers taking more
    /// items, and is returned once the running items end.
    pub fn run<T: Sync, R: Send>(
        &self,
        items: &[T],
        work: impl Fn(&T) -> Result<R> + Sync,
        done: impl Fn(&T, R) -> Result<()> + Sync,
    ) -> Result<()> {
        let next = AtomicUsize::new(0);
        let stop = AtomicBool::new(false);
        let worker = || -> Result<()> {
            let pool =
                rayon::ThreadPoolBuilder::new().num_threads(self.threads).build().context("thread pool")?;
            while !stop.load(Ordering::Relaxed) {
                let Some(item) = items.get(next.fetch_add(1, Ordering::Relaxed)) else { break };
                pool.install(|| work(item))
                    .and_then(|r| done(item, r))
                    .inspect_err(|_| stop.store(true, Ordering::Relaxed))?;
            }
            Ok(())
        };
        let outcomes: Vec<Result<()>> = std::thread::scope(|s| {
            let workers: Vec<_> = (0..self.jobs).map(|_| s.spawn(worker)).collect();
            workers.into_iter().map(|w| w.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
        });
        outcomes.into_iter().collect()
    }

    /// The result of `work` on every item, in the items' order whatever order they finish in.
    pub fn map<T: Sync, R: Send>(
        &self,
        items: &[T],
        work: impl Fn(&T) -> Result<R> + Sync,
    ) -> Result<Vec<R>> {
        let results: Mutex<Vec<Option<R>>> = Mutex::new(items.iter().map(|_| None).collect());
        let indices: Vec<usize> = (0..items.len()).collect();
        self.run(
            &indices,
            |&i| work(&items[i]),
            |&i, r| {
                results.lock().unwrap_or_else(PoisonError::into_inner)[i] = Some(r);
                Ok(())
            },
        )?;
        let results = results.into_inner().unwrap_or_else(PoisonError::into_inner);
        Ok(results.into_iter().map(|r| r.expect("every item ran once the run succeeded")).collect())
    }
}

/// The cores this process may use: those it sees, or fewer when it is a Slurm task given
/// fewer (Slurm's task/none plugin does not bind a task to its CPUs, so it sees the whole node).
pub fn cores() -> usize {
    let seen = std::thread::available_parallelism().map_or(1, |n| n.get());
    let allocated = std::env::var("SLURM_CPUS_PER_TASK").ok().and_then(|c| c.parse::<usize>().ok());
    allocated.filter(|&c| c > 0).map_or(seen, |c| c.min(seen))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jobs_share_the_cores_and_results_keep_their_order() {
        let runner = Runner::new(2, 10);
        assert_eq!(runner.threads, (cores() / 2).max(1));
        assert_eq!(Runner::new(8, 3).jobs, 3, "no more workers than jobs");
        assert_eq!(Runner::new(0, 3).jobs, 1);
        let items: Vec<u64> = (0..20).collect();
        let squares = runner.map(&items, |&k| Ok((k * k, rayon::current_num_threads()))).unwrap();
        assert_eq!(
            squares.iter().map(|s| s.0).collect::<Vec<_>>(),
            items.iter().map(|k| k * k).collect::<Vec<_>>()
        );
        assert!(squares.iter().all(|s| s.1 == runner.threads), "each job runs in its own pool");
    }

    #[test]
    fn the_first_error_stops_the_run() {
        let ran = AtomicUsize::new(0);
        let items: Vec<u32> = (0..100).collect();
        let err = Runner::new(1, items.len())
            .map(&items, |&k| {
                ran.fetch_add(1, Ordering::Relaxed);
                anyhow::ensure!(k != 3, "item {k} failed");
                Ok(k)
            })
            .unwrap_err();
        assert_eq!(err.to_string(), "item 3 failed");
        assert_eq!(ran.load(Ordering::Relaxed), 4, "no item after the failure starts");
    }
}
