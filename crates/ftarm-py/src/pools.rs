//! The rayon pools behind `threads=`: rayon's global pool (every core) when `threads` is
//! `None`, else one pool per thread count, built once and kept (a new pool costs 60–85 µs).
//! A batch with `threads=1` runs on the calling thread itself, so that Python threads that
//! each ask for one thread really run side by side instead of queueing on one shared worker.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use pyo3::PyResult;
use rayon::{ThreadPool, ThreadPoolBuilder};

use crate::errors::invalid;

/// Most worker threads one pool may have: the core's bound, shared with the CLI.
pub const MAX_THREADS: usize = ftarm::analysis::MAX_THREADS;

/// Where a batch or a study runs.
#[derive(Clone)]
pub struct Workers {
    pool: Option<Arc<ThreadPool>>,
    single: bool,
}

impl Workers {
    /// The pool for `threads` (`None`: every core); 0 or more than 1024 is a `ValueError`.
    pub fn new(threads: Option<usize>) -> PyResult<Self> {
        let Some(t) = threads else {
            return Ok(Self {
                pool: None,
                single: false,
            });
        };
        if !(1..=MAX_THREADS).contains(&t) {
            return Err(invalid(
                "threads",
                format!("must be between 1 and {MAX_THREADS} (or None for every core), got {t}"),
            ));
        }
        static POOLS: OnceLock<Mutex<HashMap<usize, Arc<ThreadPool>>>> = OnceLock::new();
        let mut pools = POOLS
            .get_or_init(Mutex::default)
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let single = t == 1;
        if let Some(p) = pools.get(&t) {
            return Ok(Self {
                pool: Some(Arc::clone(p)),
                single,
            });
        }
        let pool = ThreadPoolBuilder::new()
            .num_threads(t)
            .thread_name(|i| format!("ftarm-{i}"))
            .build()
            .map_err(|e| invalid("threads", format!("cannot start the thread pool: {e}")))?;
        let pool = Arc::new(pool);
        pools.insert(t, Arc::clone(&pool));
        Ok(Self {
            pool: Some(pool),
            single,
        })
    }

    /// Whether one thread was asked for: batches then run sequentially on the caller.
    pub fn single(&self) -> bool {
        self.single
    }

    /// Runs `f` inside the pool, so that the core's rayon code spreads over its threads.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }
}
