//! Read-only NumPy arrays of a simulation's particle vectors, without a copy.
//!
//! An array views the solver's own `Vec` and keeps the simulation alive (its base object
//! holds it), so it stays valid when the Python name of the simulation is dropped. The
//! solver swaps and permutes its vectors every step (the cell sort), so before any step the
//! simulation hands each vector still viewed to the view itself and goes on with a copy
//! ([`detach`]): a view shows the state of the moment it was taken, for as long as it
//! lives, and costs a copy only when it is held across a step.

use numpy::ndarray::{ArrayView1, ArrayView2};
use numpy::{Element, PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use sphfsi::Simulation;
use sphfsi::math::Vec2;
use std::any::Any;
use std::sync::{Arc, Mutex, Weak};

/// The vectors a view can show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    FluidId,
    FluidPosition,
    FluidVelocity,
    FluidAcceleration,
    FluidDensity,
    FluidMass,
    BoundaryPosition,
    BoundaryVelocity,
    BoundaryNormal,
    BoundaryPressure,
    BoundaryOwner,
}

/// Where a detached vector goes: the view's own.
type Held = Arc<Mutex<Option<Box<dyn Any + Send>>>>;

/// A view given out, to detach before the next step while it lives.
pub struct Export {
    field: Field,
    held: Weak<Mutex<Option<Box<dyn Any + Send>>>>,
}

/// The base object of a view: the simulation (whose vector it shows), then the vector
/// itself once detached.
#[pyclass(frozen, module = "sphfsi")]
pub struct ViewBase {
    _sim: Option<Py<PyAny>>,
    _held: Held,
}

fn hand_over<T: Clone + Send + 'static>(v: &mut Vec<T>) -> Box<dyn Any + Send> {
    let viewed = std::mem::take(v);
    *v = viewed.clone();
    // Moving the Vec keeps its heap buffer where the view points.
    Box::new(viewed)
}

/// Gives the simulation's vector `field` to its views and leaves a copy in its place.
fn detach(sim: &mut Simulation, field: Field) -> Box<dyn Any + Send> {
    let (f, b) = (&mut sim.fluid, &mut sim.boundary);
    match field {
        Field::FluidId => hand_over(&mut f.id),
        Field::FluidPosition => hand_over(&mut f.pos),
        Field::FluidVelocity => hand_over(&mut f.vel),
        Field::FluidAcceleration => hand_over(&mut f.acc),
        Field::FluidDensity => hand_over(&mut f.rho),
        Field::FluidMass => hand_over(&mut f.mass),
        Field::BoundaryPosition => hand_over(&mut b.pos),
        Field::BoundaryVelocity => hand_over(&mut b.vel),
        Field::BoundaryNormal => hand_over(&mut b.normal),
        Field::BoundaryPressure => hand_over(&mut b.pressure),
        Field::BoundaryOwner => hand_over(&mut b.owner),
    }
}

/// Detaches every vector a live view shows, before the simulation changes them; forgets
/// the views (those still alive hold their own vectors from now on).
pub fn detach_all(sim: &mut Simulation, exports: &mut Vec<Export>) {
    for e in exports.drain(..) {
        if let Some(held) = e.held.upgrade() {
            let mut slot = held.lock().expect("a view's lock");
            if slot.is_none() {
                *slot = Some(detach(sim, e.field));
            }
        }
    }
}

/// What to build a view of: a vector's elements as `cols` numbers each.
pub enum Data<'a> {
    Scalars(&'a [f64]),
    Vectors(&'a [Vec2]),
    Indices(&'a [u32]),
}

fn read_only<T: Element, D: numpy::ndarray::Dimension>(a: &Bound<'_, numpy::PyArray<T, D>>) {
    if let Ok(rw) = a.try_readwrite() {
        rw.make_nonwriteable();
    }
}

/// A read-only NumPy array viewing `data`, which `sim` owns, recorded in `exports`.
pub fn view<'py>(
    py: Python<'py>,
    sim: &Py<PyAny>,
    exports: &mut Vec<Export>,
    field: Field,
    data: Data<'_>,
) -> PyResult<Bound<'py, PyAny>> {
    let held: Held = Arc::new(Mutex::new(None));
    exports.push(Export {
        field,
        held: Arc::downgrade(&held),
    });
    let base = Bound::new(
        py,
        ViewBase {
            _sim: Some(sim.clone_ref(py)),
            _held: held,
        },
    )?
    .into_any();
    // SAFETY: the vector is not reallocated nor freed while the base lives: the
    // simulation lives as long as the base, and hands the vector to the base before any
    // change to it (`detach_all`).
    Ok(unsafe { borrowed(data, base) })
}

/// A read-only array of `data`, which `base` keeps alive unchanged.
///
/// # Safety
/// `data` must stay where it is, unchanged, while `base` lives.
unsafe fn borrowed<'py>(data: Data<'_>, base: Bound<'py, PyAny>) -> Bound<'py, PyAny> {
    unsafe {
        match data {
            Data::Scalars(v) => {
                let a = PyArray1::borrow_from_array(&ArrayView1::from(v), base);
                read_only(&a);
                a.into_any()
            }
            Data::Indices(v) => {
                let a = PyArray1::borrow_from_array(&ArrayView1::from(v), base);
                read_only(&a);
                a.into_any()
            }
            Data::Vectors(v) => {
                let flat = ArrayView2::from_shape_ptr((v.len(), 2), v.as_ptr() as *const f64);
                let a = PyArray2::borrow_from_array(&flat, base);
                read_only(&a);
                a.into_any()
            }
        }
    }
}

/// A read-only NumPy copy of `data` (for a simulation lent to a callback, whose vectors
/// live only while it runs, and for values computed on the way), which Python cannot make
/// writable either: its base holds the copy.
pub fn copy<'py>(py: Python<'py>, data: Data<'_>) -> PyResult<Bound<'py, PyAny>> {
    fn keep<'py, T: Clone + Send + 'static>(
        py: Python<'py>,
        v: &[T],
        data: impl for<'a> FnOnce(&'a [T]) -> Data<'a>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let owned: Vec<T> = v.to_vec();
        let (ptr, len) = (owned.as_ptr(), owned.len());
        let held: Held = Arc::new(Mutex::new(Some(Box::new(owned))));
        let base = Bound::new(
            py,
            ViewBase {
                _sim: None,
                _held: held,
            },
        )?
        .into_any();
        // SAFETY: the Vec's heap buffer moved into the base with it and is never touched
        // again: it lives, unchanged, as long as the base.
        Ok(unsafe { borrowed(data(std::slice::from_raw_parts(ptr, len)), base) })
    }
    match data {
        Data::Scalars(v) => keep(py, v, |s| Data::Scalars(s)),
        Data::Indices(v) => keep(py, v, |s| Data::Indices(s)),
        Data::Vectors(v) => keep(py, v, |s| Data::Vectors(s)),
    }
}
