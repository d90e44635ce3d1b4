//! The simulation's side of a checkpoint: its state after a step, and that state put back
//! into a simulation built from the same case.

use super::Simulation;
use crate::checkpoint::SimState;
use crate::particles::Rates;
use std::borrow::Cow;

impl Simulation {
    /// In the settling phase: [`Simulation::settle`] was stopped by a signal before the
    /// phase's end, or a checkpoint of such a moment was restored.
    pub fn is_settling(&self) -> bool {
        self.bodies_frozen
    }

    /// The state after the last step, borrowing the particle arrays.
    pub fn snapshot(&self) -> SimState<'_> {
        SimState {
            fluid: Cow::Borrowed(&self.fluid),
            boundary: Cow::Borrowed(&self.boundary),
            reactions: Cow::Borrowed(&self.reactions),
            removed: self.removed,
            lost: self.lost,
            escaped_mass: self.escaped_mass,
            time: self.time,
            step: self.step,
            dt: self.dt,
            bodies: self.coupling.save(),
            phases: self.phases,
            health: Cow::Borrowed(&self.health),
            settling: self.bodies_frozen,
            loads: Cow::Borrowed(&self.loads.windows),
        }
    }

    /// Puts back a state from [`Simulation::snapshot`] of a run of the same case (this one
    /// built from it and not settled); why not, if the state cannot belong to it. A state
    /// taken during settling leaves the simulation settling ([`Simulation::is_settling`]):
    /// [`Simulation::settle`] then finishes the phase.
    pub fn restore(&mut self, state: SimState) -> Result<(), String> {
        let fluid = state.fluid.into_owned();
        let boundary = state.boundary.into_owned();
        let built = self.fluid.len() + self.removed;
        let saved = fluid.len() + state.lost + state.removed;
        if built != saved {
            return Err(format!(
                "it holds {saved} fluid particles, the case builds {built}"
            ));
        }
        if boundary.owners.len() > self.boundary.owners.len()
            || boundary.spacing != self.boundary.spacing
        {
            return Err("its walls and bodies are not the case's".into());
        }
        self.coupling.restore(&state.bodies)?;
        self.fluid = fluid;
        self.boundary = boundary;
        self.reactions = state.reactions.into_owned();
        self.removed = state.removed;
        self.lost = state.lost;
        self.escaped_mass = state.escaped_mass;
        self.time = state.time;
        self.step = state.step;
        self.dt = state.dt;
        self.phases = state.phases;
        self.health = state.health.into_owned();
        self.bodies_frozen = state.settling;
        let loads = state.loads.into_owned();
        if loads.bodies.len() != self.loads.windows.bodies.len()
            || loads.walls.len() != self.loads.windows.walls.len()
        {
            return Err("its bodies' and walls' loads are not the case's".into());
        }
        self.loads.windows = loads;
        // The particles are in cell order already: the sorts only rebuild the indices.
        self.boundary_index = Default::default();
        self.fluid_index = Default::default();
        self.sort_boundary();
        self.sort_fluid(Rates::Reorder);
        Ok(())
    }
}
