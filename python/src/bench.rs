//! What the speed comparison of docs/python.md measures on the Rust side: `babble bench --ik`'s
//! timing of g(x*) (one `solve_batch` over every target, repeated), on a model and targets from
//! Python, in the same build as the package.

use std::sync::Arc;

use babble::experiment::ik_bench_methods::learned;
use pyo3::prelude::*;

use crate::arrays::rows;
use crate::model::PyModel;

/// Seconds per target of the Rust batch solve over every row of `x`, timed for at least
/// `min_seconds`.
#[pyfunction]
#[pyo3(name = "_rust_ik_seconds_per_target", signature = (model, x, min_seconds = 1.0))]
pub fn rust_ik_seconds_per_target(
    py: Python<'_>,
    model: &PyModel,
    x: &Bound<'_, PyAny>,
    min_seconds: f64,
) -> PyResult<f64> {
    let n = model.model.inputs();
    let targets = rows(x, "x", n, "target coordinates")?;
    let model = Arc::clone(&model.model);
    Ok(py.detach(move || {
        learned(&model, &targets.values, min_seconds)
            .answers
            .seconds_per_query
    }))
}
