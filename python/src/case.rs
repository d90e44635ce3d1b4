//! `sphfsi.Case`: a case file read, overridden and validated by the library, as the CLI's
//! `--set` does it; `check()` gives the facts of `sphfsi check`.

use crate::errors::case_error;
use pyo3::exceptions::{PyKeyError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use sphfsi::case::{Case, LoadedCase};
use std::path::PathBuf;

/// A validated case: its resolved TOML text and the case it describes.
#[pyclass(name = "Case", module = "sphfsi", from_py_object)]
#[derive(Clone)]
pub struct PyCase {
    pub loaded: LoadedCase,
}

/// A Python value as the TOML literal of a `--set` assignment.
pub fn toml_literal(v: &Bound<'_, PyAny>) -> PyResult<String> {
    if v.is_instance_of::<PyBool>() {
        return Ok(if v.extract::<bool>()? {
            "true"
        } else {
            "false"
        }
        .into());
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(v.extract::<i64>()?.to_string());
    }
    if v.is_instance_of::<PyFloat>() {
        let x: f64 = v.extract()?;
        return Ok(if x.is_nan() {
            "nan".into()
        } else if x.is_infinite() {
            if x > 0.0 { "inf" } else { "-inf" }.into()
        } else {
            // Rust's shortest round-trip form, with a point so TOML reads a float.
            let s = format!("{x:?}");
            if s.contains(['.', 'e', 'E']) {
                s
            } else {
                format!("{s}.0")
            }
        });
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(serde_json::to_string(&s.extract::<String>()?).expect("a string serialises"));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut parts = Vec::new();
        for (k, x) in d.iter() {
            let k: String = k.extract()?;
            parts.push(format!(
                "{} = {}",
                serde_json::to_string(&k).unwrap(),
                toml_literal(&x)?
            ));
        }
        return Ok(format!("{{ {} }}", parts.join(", ")));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() || v.hasattr("tolist")? {
        let list = if v.hasattr("tolist")? {
            v.call_method0("tolist")?
        } else {
            v.clone()
        };
        if !list.is_instance_of::<PyList>() && !list.is_instance_of::<PyTuple>() {
            return toml_literal(&list);
        }
        let items: Vec<String> = list
            .try_iter()?
            .map(|x| toml_literal(&x?))
            .collect::<PyResult<_>>()?;
        return Ok(format!("[{}]", items.join(", ")));
    }
    Err(PyTypeError::new_err(format!(
        "cannot put a {} in a case file (give a bool, int, float, str, list or dict)",
        v.get_type().name()?
    )))
}

/// `{key: value}` as `KEY=VALUE` assignments, in the dict's order; a list of
/// `"KEY=VALUE"` strings is taken as the CLI's `--set` arguments are.
pub fn assignments(set: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    let Some(set) = set else {
        return Ok(Vec::new());
    };
    if let Ok(d) = set.cast::<PyDict>() {
        return d
            .iter()
            .map(|(k, v)| Ok(format!("{}={}", k.extract::<String>()?, toml_literal(&v)?)))
            .collect();
    }
    set.try_iter()?
        .map(|a| a?.extract::<String>())
        .collect::<PyResult<_>>()
        .map_err(|_| {
            PyTypeError::new_err(
                "set must be a dict {key: value} or a list of \"KEY=VALUE\" strings",
            )
        })
}

/// A TOML value as a Python object.
fn to_python<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_python(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, to_python(py, x)?)?;
            }
            d.into_any()
        }
    })
}

#[pymethods]
impl PyCase {
    /// Reads a case file, applies `set` ({"time.end": 1.0, ...}, as `--set` does) and
    /// validates it. Raises `CaseError` naming the key and line.
    #[staticmethod]
    #[pyo3(signature = (path, set=None))]
    fn load(py: Python<'_>, path: PathBuf, set: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let overrides = assignments(set)?;
        let loaded = Case::load(&path, &overrides).map_err(|e| case_error(py, &e))?;
        Ok(Self { loaded })
    }

    /// A case from TOML text (a relative motion-file path is from the current folder).
    #[staticmethod]
    #[pyo3(signature = (text, set=None, origin="<string>"))]
    fn from_toml(
        py: Python<'_>,
        text: &str,
        set: Option<&Bound<'_, PyAny>>,
        origin: &str,
    ) -> PyResult<Self> {
        let overrides = assignments(set)?;
        let loaded = Case::from_text(text, origin, &overrides).map_err(|e| case_error(py, &e))?;
        Ok(Self { loaded })
    }

    /// Sets the dotted `key` to `value` (a bool, number, string, list or dict) and
    /// validates the case again; on error the case is unchanged.
    fn set(&mut self, py: Python<'_>, key: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let assignment = format!("{key}={}", toml_literal(value)?);
        let origin = self.loaded.origin.clone();
        let loaded = Case::from_text(&self.loaded.text, &origin, &[assignment])
            .map_err(|e| case_error(py, &e))?;
        self.loaded = LoadedCase { origin, ..loaded };
        Ok(())
    }

    /// The value at the dotted `key` of the resolved case (KeyError when the case file
    /// does not give it: the default then applies).
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let mut v: toml::Value =
            toml::from_str(&self.loaded.text).map_err(|e| PyKeyError::new_err(e.to_string()))?;
        for seg in key.split('.') {
            let next = match seg.parse::<usize>() {
                Ok(i) => v.get(i).cloned(),
                Err(_) => v.get(seg).cloned(),
            };
            v = next.ok_or_else(|| PyKeyError::new_err(format!("`{key}` is not in the case")))?;
        }
        to_python(py, &v)
    }

    /// The resolved case as a dict (the TOML's tables).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v: toml::Value =
            toml::from_str(&self.loaded.text).map_err(|e| PyKeyError::new_err(e.to_string()))?;
        to_python(py, &v)
    }

    /// The resolved TOML text: what a run writes as its `case.toml`.
    fn to_toml(&self) -> String {
        self.loaded.text.clone()
    }

    /// The case's name.
    #[getter]
    fn name(&self) -> String {
        self.loaded.case.name.clone()
    }

    /// Where the case came from (a file, or "<string>").
    #[getter]
    fn origin(&self) -> String {
        self.loaded.origin.clone()
    }

    /// What `sphfsi check` says of the case, as a dict: particles, spacing, smoothing
    /// length, sound speed, the first time step, the estimated steps and cost, the bodies
    /// and walls. Builds the initial state (as a run's start does).
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let loaded = self.loaded.clone();
        let sim = py
            .detach(move || sphfsi::Simulation::new(&loaded))
            .map_err(|e| case_error(py, &e))?;
        let c = &self.loaded.case;
        let s = sim.scheme();
        let d = PyDict::new(py);
        let steps = sim.estimated_steps();
        let n = sim.fluid.len();
        d.set_item("name", &c.name)?;
        d.set_item("origin", &self.loaded.origin)?;
        d.set_item("fluid_particles", n)?;
        d.set_item("removed_particles", sim.removed)?;
        d.set_item("boundary_particles", sim.boundary.len())?;
        d.set_item("dx", c.discretization.dx)?;
        d.set_item("h", s.h)?;
        d.set_item("h_factor", c.discretization.h_factor)?;
        d.set_item("kernel", format!("{:?}", c.discretization.kernel))?;
        d.set_item("density", c.fluid.density)?;
        d.set_item("sound_speed", s.c0)?;
        d.set_item("viscosity", c.fluid.viscosity)?;
        d.set_item("eos", format!("{:?}", c.fluid.eos))?;
        d.set_item("end_time", c.time.end)?;
        d.set_item("output_interval", c.time.output_interval)?;
        d.set_item("first_dt", sim.dt)?;
        d.set_item("estimated_steps", steps)?;
        d.set_item("estimated_particle_steps", steps * n as f64)?;
        d.set_item(
            "estimated_seconds",
            steps * n as f64 / sphfsi::simulation::ESTIMATED_RATE,
        )?;
        // The scheme, in the words of `sphfsi check`.
        d.set_item("density_form", format!("{:?}", s.density))?;
        d.set_item("viscosity_model", format!("{:?}", s.viscosity))?;
        d.set_item("artificial_alpha", s.artificial_coefficients.alpha)?;
        d.set_item("xsph_epsilon", s.xsph_epsilon)?;
        d.set_item(
            "reinitialisation",
            s.reinit
                .map(|(m, every)| format!("{m:?} every {every} steps")),
        )?;
        d.set_item("kernel_gradient_correction_every", s.kgc_every)?;
        d.set_item("diffusion_coefficient", s.diffusion.coefficient)?;
        d.set_item("shifting_coefficient", s.shifting)?;
        d.set_item("shifting_reference_speed", s.shifting_speed)?;
        d.set_item(
            "transport_background_pressure",
            s.transport.map(|t| t.background_pressure),
        )?;
        d.set_item("mixed_precision", s.mixed)?;
        d.set_item("bodies", c.bodies.keys().cloned().collect::<Vec<_>>())?;
        d.set_item("walls", c.walls.keys().cloned().collect::<Vec<_>>())?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Case({:?} from {})",
            self.loaded.case.name, self.loaded.origin
        )
    }
}
