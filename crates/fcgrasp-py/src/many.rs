//! `plan_many`: many objects in parallel (rayon) without the GIL, each failure isolated, the
//! progress callback and Ctrl-C handled on the calling thread.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::sync::Mutex;
use std::time::Duration;

use fcgrasp::PlanOptions;
use pyo3::exceptions::{PyBaseException, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::IntoPyObjectExt;
use rayon::prelude::*;

use crate::convert::Planned;
use crate::{job_of, Job, JobError, Options};

/// What became of one job.
enum Outcome {
    Planned(Planned),
    Failed(JobError),
    Panicked(String),
}

/// Runs every job on the pool of `workers` threads (else rayon's global pool), storing each
/// outcome in its slot and sending its index when done; skips what is left once `cancel` is
/// set.
fn run_all(
    jobs: Vec<(usize, Job)>,
    slots: &[Mutex<Option<Outcome>>],
    options: &Options,
    workers: Option<usize>,
    done: std::sync::mpsc::Sender<usize>,
    cancel: &AtomicBool,
) {
    let resolved = &options.resolved;
    // One pool for all the objects: each plans in it (no pool of its own).
    let plan = PlanOptions {
        threads: None,
        ..resolved.plan
    };
    let run = || {
        jobs.into_par_iter().for_each_with(done, |done, (i, job)| {
            if cancel.load(Ordering::Relaxed) {
                return;
            }
            let outcome = match catch_unwind(AssertUnwindSafe(|| job.run(resolved, &plan))) {
                Ok(Ok(planned)) => Outcome::Planned(planned),
                Ok(Err(e)) => Outcome::Failed(e),
                Err(panic) => Outcome::Panicked(
                    panic
                        .downcast_ref::<&str>()
                        .map(|s| s.to_string())
                        .or_else(|| panic.downcast_ref::<String>().cloned())
                        .unwrap_or_default(),
                ),
            };
            *slots[i].lock().unwrap_or_else(|e| e.into_inner()) = Some(outcome);
            let _ = done.send(i);
        })
    };
    let pool = workers.and_then(|n| rayon::ThreadPoolBuilder::new().num_threads(n).build().ok());
    match pool {
        Some(pool) => pool.install(run),
        None => run(),
    }
}

/// Plans `items` (each an exception from the conversion, or an item of
/// [`crate::job_of`]), `workers` objects at a time; calls `progress(n)` as objects finish
/// (first with the number of those that failed in the conversion).
/// Returns, in input order, `(document, arrays)` or the exception of each object.
#[pyfunction]
#[pyo3(signature = (items, options, workers=None, progress=None))]
pub fn plan_many(
    py: Python<'_>,
    items: Vec<Bound<'_, PyAny>>,
    options: &Options,
    workers: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Vec<Py<PyAny>>> {
    if workers == Some(0) {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "workers=0 must be at least 1",
        ));
    }
    let mut results: Vec<Option<Py<PyAny>>> = (0..items.len()).map(|_| None).collect();
    let mut jobs = Vec::new();
    for (i, item) in items.iter().enumerate() {
        if item.is_instance_of::<PyBaseException>() {
            results[i] = Some(item.clone().unbind());
            continue;
        }
        match job_of(item) {
            Ok(job) => jobs.push((i, job)),
            Err(e) => results[i] = Some(e.into_value(py).into_any()),
        }
    }
    let early = items.len() - jobs.len();
    if let (Some(p), true) = (&progress, early > 0) {
        // The objects that failed in the conversion are finished too.
        p.call1(py, (early,))?;
    }
    let slots: Vec<Mutex<Option<Outcome>>> = (0..items.len()).map(|_| Mutex::new(None)).collect();
    let cancel = AtomicBool::new(false);
    let mut stopped: Option<PyErr> = None;
    let (done, finished) = channel();
    py.detach(|| {
        // Moved in: a receiver is not shared between threads.
        let finished = finished;
        std::thread::scope(|s| {
            s.spawn(|| run_all(jobs, &slots, options, workers, done, &cancel));
            loop {
                let finished_job = match finished.recv_timeout(Duration::from_millis(100)) {
                    Ok(i) => Some(i),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => break,
                };
                if stopped.is_some() {
                    continue;
                }
                // Each result becomes Python objects as soon as it is done, while the workers
                // go on: the conversion overlaps the planning.
                let reported = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    let Some(i) = finished_job else {
                        return Ok(());
                    };
                    let outcome = slots[i].lock().unwrap_or_else(|e| e.into_inner()).take();
                    if let Some(outcome) = outcome {
                        results[i] = Some(to_python(py, outcome)?);
                    }
                    match &progress {
                        Some(p) => p.call1(py, (1,)).map(drop),
                        None => Ok(()),
                    }
                });
                if let Err(e) = reported {
                    cancel.store(true, Ordering::Relaxed);
                    stopped = Some(e);
                }
            }
        })
    });
    match stopped {
        Some(e) => Err(e),
        None => Ok(results
            .into_iter()
            .map(|r| r.unwrap_or_else(|| py.None()))
            .collect()),
    }
}

/// The Python value of an outcome: `(document, arrays)` or the exception.
fn to_python(py: Python<'_>, outcome: Outcome) -> PyResult<Py<PyAny>> {
    Ok(match outcome {
        Outcome::Planned(planned) => planned.into_python(py)?.into_py_any(py)?,
        Outcome::Failed(e) => e.into_py().into_value(py).into_any(),
        Outcome::Panicked(what) => {
            PyRuntimeError::new_err(format!("internal error (a bug): {what}"))
                .into_value(py)
                .into_any()
        }
    })
}
