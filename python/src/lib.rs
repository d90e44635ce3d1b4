//! `sphfsi._native`: the library's cases, runs and simulations for Python. The Python
//! package (`python/sphfsi/`) puts the reading of results (`sphfsi.open`) and the sweeps'
//! tables on top; docs/python.md is the whole API.
//!
//! The GIL is released whenever the solver works; a run goes on in a thread of its own
//! while the calling thread waits, so that Python's Ctrl-C (seen only by the main thread,
//! at `check_signals`) stops it at the end of a step with a checkpoint, as the CLI does.

mod case;
mod errors;
mod frames;
mod running;
mod simulation;
mod views;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("CaseError", py.get_type::<errors::CaseError>())?;
    m.add("RunError", py.get_type::<errors::RunError>())?;
    m.add_class::<case::PyCase>()?;
    m.add_class::<simulation::PySimulation>()?;
    m.add_class::<simulation::PyBody>()?;
    m.add_class::<simulation::PyParticles>()?;
    m.add_function(wrap_pyfunction!(running::run, m)?)?;
    m.add_function(wrap_pyfunction!(running::resume, m)?)?;
    m.add_function(wrap_pyfunction!(running::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(running::note_signal, m)?)?;
    m.add_function(wrap_pyfunction!(frames::read_frame, m)?)?;
    m.add_function(wrap_pyfunction!(frames::list_frames, m)?)?;
    m.add_function(wrap_pyfunction!(frames::render_frame, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
