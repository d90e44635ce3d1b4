//! A run's fluid frames for `sphfsi.open`: the frames `fluid.pvd` lists, one frame's
//! arrays read by the library's own reader of its VTU files, and a frame as a PNG.

use crate::errors::raise;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use sphfsi::render::frames::{FluidFile, list_frames as list};
use sphfsi::render::{Field, Options, RenderError};
use std::path::{Path, PathBuf};

fn refused(py: Python<'_>, e: RenderError, dir: &Path) -> PyErr {
    raise(py, "refused", e.to_string(), None, None, Some(dir))
}

/// The frames of the run in `dir`: (time, path) in the order `fluid.pvd` lists them.
#[pyfunction]
pub fn list_frames(py: Python<'_>, dir: PathBuf) -> PyResult<Vec<(f64, String)>> {
    let frames = list(&dir).map_err(|e| refused(py, e, &dir))?;
    Ok(frames
        .into_iter()
        .map(|f| (f.time, f.path.display().to_string()))
        .collect())
}

/// One frame's arrays: "positions" (N × 2) and each point array (N, or N × 2 for the 2D
/// vectors the file holds with a zero z), as float64 (int32 for integer arrays).
#[pyfunction]
pub fn read_frame<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let mut file = FluidFile::open(&path).map_err(|e| refused(py, e, &path))?;
    let n = file.len();
    let d = PyDict::new(py);
    let mut names: Vec<Option<String>> = vec![None];
    names.extend(file.arrays().into_iter().map(|(name, _)| Some(name)));
    for name in names {
        let (components, values) = file
            .values(name.as_deref())
            .map_err(|e| refused(py, e, &path))?;
        // 2D vectors are written with z = 0: the package gives (x, y).
        let kept = components.min(2);
        let picked: Vec<f64> = if kept == components {
            values
        } else {
            values
                .chunks_exact(components)
                .flat_map(|c| c[..kept].to_vec())
                .collect()
        };
        let array = PyArray1::from_vec(py, picked);
        let array = if kept > 1 {
            array.reshape([n, kept])?.into_any()
        } else {
            array.into_any()
        };
        d.set_item(name.as_deref().unwrap_or("positions"), array)?;
    }
    Ok(d)
}

/// Frame `frame` of the run in `dir` as PNG bytes, drawn as `sphfsi render` draws it.
#[pyfunction]
#[pyo3(signature = (dir, frame, field="speed", size=(960, 540), range=None, arrows=false, streamlines=false))]
#[allow(clippy::too_many_arguments)]
pub fn render_frame<'py>(
    py: Python<'py>,
    dir: PathBuf,
    frame: usize,
    field: &str,
    size: (u32, u32),
    range: Option<(f64, f64)>,
    arrows: bool,
    streamlines: bool,
) -> PyResult<Bound<'py, PyBytes>> {
    let field = Field::parse(field).map_err(|e| refused(py, e, &dir))?;
    let opts = Options {
        field,
        size,
        range,
        arrows,
        streamlines,
        ..Options::default()
    };
    let png = py
        .detach(|| sphfsi::render::frame_png(&dir, &opts, frame))
        .map_err(|e| refused(py, e, &dir))?;
    Ok(PyBytes::new(py, &png))
}
