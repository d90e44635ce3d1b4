//! `sphfsi.Simulation`: a case stepped from Python, with views of its particles and its
//! bodies' states and loads; the same class, borrowed, is what a run's `on_step` callback
//! is given.

use crate::case::PyCase;
use crate::errors::{case_error, run_error};
use crate::views::{self, Data, Export, Field};
use pyo3::exceptions::{PyKeyError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sphfsi::Simulation;
use sphfsi::math::Vec2;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long the solver steps between two looks at Python's signals (Ctrl-C).
pub const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// A run's simulation, lent to a callback for the time it runs.
pub struct Lent(*mut Simulation);
// SAFETY: the pointer is used only while the run's thread waits in the callback that lent
// it, under the simulation's lock; it is forgotten before the callback returns.
unsafe impl Send for Lent {}

enum Slot {
    Owned(Box<Simulation>),
    Lent(Lent),
    Gone,
}

struct Inner {
    slot: Slot,
    /// None for a lent simulation, which cannot step.
    pool: Option<Arc<rayon::ThreadPool>>,
    exports: Vec<Export>,
}

impl Inner {
    fn sim(&mut self) -> PyResult<&mut Simulation> {
        match &mut self.slot {
            Slot::Owned(s) => Ok(s),
            // SAFETY: see `Lent`.
            Slot::Lent(Lent(p)) => Ok(unsafe { &mut **p }),
            Slot::Gone => Err(gone()),
        }
    }

    /// The owned simulation, ready to change: every live view detached first.
    fn stepping(&mut self) -> PyResult<&mut Simulation> {
        let Inner {
            slot,
            exports,
            pool: _,
        } = self;
        match slot {
            Slot::Owned(s) => {
                views::detach_all(s, exports);
                Ok(s)
            }
            Slot::Lent(_) => Err(PyRuntimeError::new_err(
                "the run steps this simulation: an on_step callback cannot step it",
            )),
            Slot::Gone => Err(gone()),
        }
    }
}

fn gone() -> PyErr {
    PyRuntimeError::new_err(
        "this simulation was lent to an on_step callback and is gone: keep what you need of it \
         (copies of arrays, numbers) during the callback",
    )
}

/// A simulation of a case: built (and settled, when the case asks) at construction,
/// advanced by `step()` and `advance(to=...)`; nothing is written to disk.
#[pyclass(name = "Simulation", module = "sphfsi", frozen)]
pub struct PySimulation {
    inner: Mutex<Inner>,
}

/// One body of a simulation: its state now, and the load a program puts on it.
#[pyclass(name = "Body", module = "sphfsi", frozen)]
pub struct PyBody {
    sim: Py<PySimulation>,
    name: String,
}

impl PySimulation {
    /// The simulation's state, or an error while another thread steps it (waiting for it
    /// with the GIL held would deadlock that thread's return to Python).
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Inner>> {
        match self.inner.try_lock() {
            Ok(g) => Ok(g),
            Err(std::sync::TryLockError::Poisoned(e)) => Ok(e.into_inner()),
            Err(std::sync::TryLockError::WouldBlock) => Err(PyRuntimeError::new_err(
                "the simulation is stepping in another thread",
            )),
        }
    }

    /// A simulation a run lends to a callback (see [`PySimulation::forget`]).
    pub fn lent(sim: &mut Simulation) -> Self {
        Self {
            inner: Mutex::new(Inner {
                slot: Slot::Lent(Lent(sim)),
                pool: None,
                exports: Vec::new(),
            }),
        }
    }

    /// Ends a loan: the simulation is the run's again.
    pub fn forget(&self) {
        self.inner.lock().unwrap_or_else(|e| e.into_inner()).slot = Slot::Gone;
    }

    fn is_lent(inner: &Inner) -> bool {
        matches!(inner.slot, Slot::Lent(_))
    }

    /// The arrays of the fluid or the boundary, as views (owned) or copies (lent).
    fn arrays<'py>(slf: &Bound<'py, Self>, fluid: bool) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let me: Py<PyAny> = slf.clone().into_any().unbind();
        let mut inner = slf.get().lock()?;
        let lent = Self::is_lent(&inner);
        inner.sim()?;
        let Inner { slot, exports, .. } = &mut *inner;
        let sim: &Simulation = match slot {
            Slot::Owned(s) => s,
            // SAFETY: see `Lent`.
            Slot::Lent(Lent(p)) => unsafe { &**p },
            Slot::Gone => unreachable!("checked by sim()"),
        };
        let d = PyDict::new(py);
        let mut put = |name: &str, field: Field, data: Data<'_>| -> PyResult<()> {
            let a = if lent {
                views::copy(py, data)?
            } else {
                views::view(py, &me, exports, field, data)?
            };
            d.set_item(name, a)
        };
        if fluid {
            let f = &sim.fluid;
            put("ids", Field::FluidId, Data::Indices(&f.id))?;
            put("positions", Field::FluidPosition, Data::Vectors(&f.pos))?;
            put("velocities", Field::FluidVelocity, Data::Vectors(&f.vel))?;
            put(
                "accelerations",
                Field::FluidAcceleration,
                Data::Vectors(&f.acc),
            )?;
            put("density", Field::FluidDensity, Data::Scalars(&f.rho))?;
            // The equation of state's pressure of the current density, computed here: the
            // solver's own array holds the last evaluation's (from the half-step density).
            let eos = &sim.scheme().eos;
            let p: Vec<f64> = f.rho.iter().map(|&r| eos.pressure(r)).collect();
            d.set_item("pressure", views::copy(py, Data::Scalars(&p))?)?;
            put("mass", Field::FluidMass, Data::Scalars(&f.mass))?;
        } else {
            let b = &sim.boundary;
            put("positions", Field::BoundaryPosition, Data::Vectors(&b.pos))?;
            put("velocities", Field::BoundaryVelocity, Data::Vectors(&b.vel))?;
            put("normals", Field::BoundaryNormal, Data::Vectors(&b.normal))?;
            put(
                "pressure",
                Field::BoundaryPressure,
                Data::Scalars(&b.pressure),
            )?;
            put("owners", Field::BoundaryOwner, Data::Indices(&b.owner))?;
            let names: Vec<String> = b.owners.iter().map(|o| o.name.clone()).collect();
            d.set_item("owner_names", names)?;
        }
        Ok(d)
    }

    fn body_state(&self, name: &str) -> PyResult<sphfsi::coupling::BodyState> {
        let mut inner = self.lock()?;
        let sim = inner.sim()?;
        sim.bodies()
            .into_iter()
            .find(|b| b.name == name)
            .ok_or_else(|| PyKeyError::new_err(format!("no body `{name}`")))
    }
}

/// Runs `f` in `pool`: the solver's loop on one of its workers, whose parallel loops then
/// start without a hand-over from a thread outside the pool (which costs the main job
/// several per cent from a Python process: docs/performance.md#python).
fn in_pool<T: Send>(pool: &Option<Arc<rayon::ThreadPool>>, f: impl FnOnce() -> T + Send) -> T {
    match pool {
        Some(p) => p.install(f),
        None => f(),
    }
}

/// A pool of `threads` workers (None: one a core, or `RAYON_NUM_THREADS`, as the CLI).
pub fn pool(threads: Option<usize>) -> PyResult<Arc<rayon::ThreadPool>> {
    if threads == Some(0) {
        return Err(PyValueError::new_err("threads must be a positive number"));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map(Arc::new)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start the threads: {e}")))
}

#[pymethods]
impl PySimulation {
    /// Builds the initial state of `case` (and runs its settling phase, if it has one),
    /// on `threads` threads (default: all cores).
    #[new]
    #[pyo3(signature = (case, threads=None))]
    fn new(py: Python<'_>, case: &PyCase, threads: Option<usize>) -> PyResult<Self> {
        let pool = Some(pool(threads)?);
        let loaded = case.loaded.clone();
        let built = py.detach(|| {
            in_pool(&pool, move || {
                let mut sim = Simulation::new(&loaded).map_err(Err)?;
                sim.settle().map_err(Ok)?;
                Ok(sim)
            })
        });
        let sim = match built {
            Ok(s) => s,
            Err(Err(e)) => return Err(case_error(py, &e)),
            Err(Ok(e)) => return Err(run_error(py, &e, None)),
        };
        Ok(Self {
            inner: Mutex::new(Inner {
                slot: Slot::Owned(Box::new(sim)),
                pool,
                exports: Vec::new(),
            }),
        })
    }

    /// Takes one time step (its length is the solver's own, `dt`).
    fn step(&self, py: Python<'_>) -> PyResult<()> {
        let mut inner = self.lock()?;
        let pool = inner.pool.clone();
        let sim = inner.stepping()?;
        py.detach(|| in_pool(&pool, || sim.advance(f64::INFINITY)))
            .map_err(|e| run_error(py, &e, None))
    }

    /// Steps until the time `to` (s), landing on it exactly. Ctrl-C stops it at the end of
    /// a step (the state is whole) and raises KeyboardInterrupt.
    #[pyo3(signature = (to))]
    fn advance(&self, py: Python<'_>, to: f64) -> PyResult<()> {
        if !to.is_finite() {
            return Err(PyValueError::new_err(format!("to = {to} is not a time")));
        }
        loop {
            {
                let mut inner = self.lock()?;
                let pool = inner.pool.clone();
                let sim = inner.stepping()?;
                let tol = 1e-12 * to.abs().max(1.0);
                if sim.time >= to - tol {
                    return Ok(());
                }
                let stepped = py.detach(|| {
                    in_pool(&pool, || {
                        let started = Instant::now();
                        while sim.time < to - tol && started.elapsed() < SIGNAL_POLL {
                            sim.advance(to - sim.time)?;
                        }
                        Ok(())
                    })
                });
                stepped.map_err(|e| run_error(py, &e, None))?;
            }
            py.check_signals()?;
        }
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> PyResult<f64> {
        Ok(self.lock()?.sim()?.time)
    }

    /// Steps taken.
    #[getter]
    fn steps(&self) -> PyResult<u64> {
        Ok(self.lock()?.sim()?.step)
    }

    /// The next time step (s).
    #[getter]
    fn dt(&self) -> PyResult<f64> {
        Ok(self.lock()?.sim()?.dt)
    }

    /// The case's name.
    #[getter]
    fn name(&self) -> PyResult<String> {
        Ok(self.lock()?.sim()?.case.name.clone())
    }

    /// The fluid particles' arrays (read-only NumPy, in the solver's cell-sorted order;
    /// `ids` are the particles' own numbers): ids, positions (N × 2), velocities,
    /// accelerations, density, pressure, mass.
    #[getter]
    fn fluid(slf: &Bound<'_, Self>) -> PyResult<PyParticles> {
        let arrays = Self::arrays(slf, true)?;
        let len = slf.get().lock()?.sim()?.fluid.len();
        Ok(PyParticles {
            arrays: arrays.unbind(),
            len,
        })
    }

    /// The boundary particles' arrays: positions, velocities, normals, pressure, owners
    /// (an index into owner_names: the walls and bodies).
    #[getter]
    fn boundary(slf: &Bound<'_, Self>) -> PyResult<PyParticles> {
        let arrays = Self::arrays(slf, false)?;
        let len = slf.get().lock()?.sim()?.boundary.len();
        Ok(PyParticles {
            arrays: arrays.unbind(),
            len,
        })
    }

    /// The bodies, by name.
    #[getter]
    fn bodies<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let names: Vec<String> = slf
            .get()
            .lock()?
            .sim()?
            .case
            .bodies
            .keys()
            .cloned()
            .collect();
        let d = PyDict::new(py);
        for name in names {
            let body = PyBody {
                sim: slf.clone().unbind(),
                name: name.clone(),
            };
            d.set_item(name, Py::new(py, body)?)?;
        }
        Ok(d)
    }

    /// The health monitor's warnings so far, as dicts (quantity, time, step, value, limit,
    /// message).
    #[getter]
    fn warnings<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let mut inner = self.lock()?;
        let sim = inner.sim()?;
        sim.health
            .warnings
            .iter()
            .map(|w| {
                let d = PyDict::new(py);
                d.set_item("quantity", w.quantity.name())?;
                d.set_item("time", w.time)?;
                d.set_item("step", w.step)?;
                d.set_item("value", w.value)?;
                d.set_item("limit", w.limit)?;
                d.set_item("message", &w.message)?;
                Ok(d)
            })
            .collect()
    }

    fn __repr__(&self) -> String {
        let Ok(mut inner) = self.lock() else {
            return "Simulation(stepping)".into();
        };
        match inner.sim() {
            Ok(s) => format!(
                "Simulation({:?}, t = {} s, {} steps, {} fluid particles)",
                s.case.name,
                s.time,
                s.step,
                s.fluid.len()
            ),
            Err(_) => "Simulation(gone)".into(),
        }
    }
}

/// The arrays of a set of particles (fluid or boundary), as attributes and as items.
#[pyclass(name = "Particles", module = "sphfsi", frozen)]
pub struct PyParticles {
    arrays: Py<PyDict>,
    len: usize,
}

#[pymethods]
impl PyParticles {
    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.arrays.bind(py).get_item(name)?.ok_or_else(|| {
            pyo3::exceptions::PyAttributeError::new_err(format!(
                "no array `{name}` (the arrays: {})",
                self.names(py).join(", ")
            ))
        })
    }

    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.arrays
            .bind(py)
            .get_item(name)?
            .ok_or_else(|| PyKeyError::new_err(name.to_string()))
    }

    /// The arrays' names.
    fn keys(&self, py: Python<'_>) -> Vec<String> {
        self.names(py)
    }

    fn __dir__(&self, py: Python<'_>) -> Vec<String> {
        self.names(py)
    }

    /// The number of particles.
    fn __len__(&self) -> usize {
        self.len
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Particles({} particles: {})",
            self.len,
            self.names(py).join(", ")
        )
    }
}

impl PyParticles {
    fn names(&self, py: Python<'_>) -> Vec<String> {
        self.arrays
            .bind(py)
            .keys()
            .iter()
            .filter_map(|k| k.extract().ok())
            .collect()
    }
}

fn pair(v: Vec2) -> (f64, f64) {
    (v.x, v.y)
}

impl PyBody {
    fn state(&self, py: Python<'_>) -> PyResult<sphfsi::coupling::BodyState> {
        self.sim.bind(py).get().body_state(&self.name)
    }
}

#[pymethods]
impl PyBody {
    /// The body's name.
    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }

    /// Position of the body's frame (m).
    #[getter]
    fn position(&self, py: Python<'_>) -> PyResult<(f64, f64)> {
        Ok(pair(self.state(py)?.position))
    }

    /// Angle (rad).
    #[getter]
    fn angle(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.state(py)?.angle)
    }

    /// Velocity (m/s).
    #[getter]
    fn velocity(&self, py: Python<'_>) -> PyResult<(f64, f64)> {
        Ok(pair(self.state(py)?.velocity))
    }

    /// Angular velocity (rad/s).
    #[getter]
    fn angular_velocity(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.state(py)?.angular_velocity)
    }

    /// The fluid's force on the body (N/m), of the last evaluation.
    #[getter]
    fn fluid_force(&self, py: Python<'_>) -> PyResult<(f64, f64)> {
        Ok(pair(self.state(py)?.fluid_force))
    }

    /// The fluid's torque about the centre of mass (N·m/m).
    #[getter]
    fn fluid_torque(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.state(py)?.fluid_torque)
    }

    /// The load applied with `apply_force`: (fx, fy, torque).
    #[getter]
    fn applied_force(&self, py: Python<'_>) -> PyResult<(f64, f64, f64)> {
        let (f, t) = self.state(py)?.applied;
        Ok((f.x, f.y, t))
    }

    /// Mass per unit depth (kg/m).
    #[getter]
    fn mass(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.state(py)?.mass)
    }

    /// Moment of inertia about the centre of mass (kg·m²/m).
    #[getter]
    fn inertia(&self, py: Python<'_>) -> PyResult<f64> {
        Ok(self.state(py)?.inertia)
    }

    /// Centre of mass (m).
    #[getter]
    fn centre_of_mass(&self, py: Python<'_>) -> PyResult<(f64, f64)> {
        Ok(pair(self.state(py)?.centre_of_mass))
    }

    /// Puts a load on the body, on top of the fluid's: force (fx, fy) in N/m and a torque
    /// about its centre of mass in N·m/m, from the next step on until set again
    /// (`apply_force(0, 0)` removes it). Only a dynamic body takes a load.
    #[pyo3(signature = (fx, fy, torque=0.0))]
    fn apply_force(&self, py: Python<'_>, fx: f64, fy: f64, torque: f64) -> PyResult<()> {
        let sim = self.sim.bind(py).get();
        let mut inner = sim.lock()?;
        inner
            .sim()?
            .set_applied_load(&self.name, Vec2::new(fx, fy), torque)
            .map_err(PyValueError::new_err)
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        match self.state(py) {
            Ok(b) => format!(
                "Body({:?}, position = ({:.6}, {:.6}) m, angle = {:.6} rad)",
                b.name, b.position.x, b.position.y, b.angle
            ),
            Err(_) => format!("Body({:?}, gone)", self.name),
        }
    }
}
