//! Checks that a parsed case is possible and consistent, naming the key and its line.

use super::locate::{invalid, positive};
use super::{Case, DensityForm};
use crate::error::CaseError;

fn in_range(
    text: &str,
    origin: &str,
    key: &str,
    v: f64,
    lo: f64,
    hi: f64,
) -> Result<(), CaseError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(invalid(
            text,
            origin,
            key,
            format!("must be between {lo} and {hi}, got {v}"),
        ))
    }
}

impl Case {
    /// The transport velocity moves the particles off the flow itself: a second shift
    /// (particle shifting, XSPH) would count the same push twice. Its background pressure
    /// holds the fluid off the walls through their dummy particles, which a line of
    /// repulsive particles is not.
    fn validate_transport_velocity(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let Some(t) = &self.scheme.transport_velocity else {
            return Ok(());
        };
        let key = "scheme.transport_velocity";
        if let Some(p_b) = t.background_pressure {
            positive(
                text,
                o,
                "scheme.transport_velocity.background_pressure",
                p_b,
            )?;
        }
        if let Some(r) = t.anti_clumping {
            // 0 is the paper's push; Monaghan's R is 0.2, and above 1 the factor would
            // outweigh the push it corrects.
            in_range(
                text,
                o,
                "scheme.transport_velocity.anti_clumping",
                r,
                0.0,
                1.0,
            )?;
        }
        let clash = if self.scheme.shifting.is_some() {
            Some("scheme.shifting: the transport velocity is a shift of its own; use one of them")
        } else if self.scheme.xsph.is_some() {
            Some(
                "scheme.xsph: the transport velocity replaces the drift XSPH corrects; use one of them",
            )
        } else if self.boundary.model == crate::boundary::BoundaryModel::MonaghanKos
            && !(self.walls.is_empty() && self.bodies.is_empty())
        {
            Some(
                "boundary.model = \"monaghan_kos\": the background pressure needs the walls' dummy particles; use boundary.model = \"adami\"",
            )
        } else {
            None
        };
        match clash {
            Some(why) => Err(invalid(text, o, key, format!("cannot be used with {why}"))),
            None => Ok(()),
        }
    }

    /// The settling phase needs a positive duration and damping time; packing needs
    /// dummy-particle walls, whose lattice continues the fluid's (a line of repulsive
    /// particles is no volume: packing would pull the fluid into it).
    fn validate_settling(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let Some(s) = &self.settling else {
            return Ok(());
        };
        positive(text, o, "settling.duration", s.duration)?;
        if let Some(tau) = s.damping_time {
            positive(text, o, "settling.damping_time", tau)?;
        }
        if s.packing && self.boundary.model != crate::boundary::BoundaryModel::Adami {
            return Err(invalid(
                text,
                o,
                "settling.packing",
                "packing needs dummy-particle walls: set boundary.model = \"adami\"",
            ));
        }
        Ok(())
    }

    /// Checks every key that can be checked without building the particles.
    pub(crate) fn validate(&self, text: &str, origin: &str) -> Result<(), CaseError> {
        let o = origin;
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(invalid(
                text,
                o,
                "name",
                "must be non-empty letters, digits, '_' or '-' (it names the output folder)",
            ));
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(invalid(text, o, "gravity", "must be finite"));
        }
        let d = &self.discretization;
        positive(text, o, "discretization.dx", d.dx)?;
        in_range(text, o, "discretization.h_factor", d.h_factor, 1.0, 2.5)?;
        self.validate_settling(text, o)?;
        self.validate_preset(text, o)?;
        let f = &self.fluid;
        positive(text, o, "fluid.density", f.density)?;
        if !(f.viscosity.is_finite() && f.viscosity >= 0.0) {
            return Err(invalid(
                text,
                o,
                "fluid.viscosity",
                format!("must be zero or positive, got {}", f.viscosity),
            ));
        }
        positive(text, o, "fluid.gamma", f.gamma)?;
        positive(text, o, "fluid.sound_speed_factor", f.sound_speed_factor)?;
        if let Some(c) = f.sound_speed {
            positive(text, o, "fluid.sound_speed", c)?;
        }
        if f.blocks.is_empty() {
            return Err(invalid(
                text,
                o,
                "fluid.blocks",
                "the case has no fluid: add at least one [[fluid.blocks]]",
            ));
        }
        for (i, b) in f.blocks.iter().enumerate() {
            let key = format!("fluid.blocks.{i}");
            if b.min.iter().chain(&b.max).any(|v| !v.is_finite()) {
                return Err(invalid(text, o, &key, "has a non-finite number"));
            }
            for c in &b.velocity {
                c.compile(&["x", "y"])
                    .map_err(|m| invalid(text, o, &format!("{key}.velocity"), m))?;
            }
            if let Some(t) = &b.temperature {
                t.compile(&["x", "y"])
                    .map_err(|m| invalid(text, o, &format!("{key}.temperature"), m))?;
                if self.energy.is_none() {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.temperature"),
                        "a fluid temperature needs the energy equation: add an [energy] table",
                    ));
                }
            }
            if b.max[0] - b.min[0] < d.dx || b.max[1] - b.min[1] < d.dx {
                return Err(invalid(
                    text,
                    o,
                    &format!("{key}.max"),
                    format!(
                        "block is smaller than one particle spacing (dx = {}) in x or y: max must exceed min by at least dx",
                        d.dx
                    ),
                ));
            }
        }
        self.validate_water_shapes(text, o)?;
        if f.sound_speed.is_none() && self.g() * self.fluid_height() <= 0.0 {
            return Err(invalid(
                text,
                o,
                "fluid.sound_speed",
                "is required when there is no gravity (it cannot be derived from sqrt(2 g H))",
            ));
        }
        self.validate_wall_shapes(text, o)?;
        super::validate_solids::validate_bodies(&self.bodies, &self.joints, text, o)?;
        let t = &self.time;
        positive(text, o, "time.end", t.end)?;
        positive(text, o, "time.output_interval", t.output_interval)?;
        if let Some(c) = t.checkpoint_interval {
            positive(text, o, "time.checkpoint_interval", c)?;
        }
        if let Some(m) = t.max_dt {
            positive(text, o, "time.max_dt", m)?;
        }
        self.check_frames(text, o)?;
        in_range(text, o, "time.cfl", t.cfl(), 1e-6, 1.0)?;
        in_range(text, o, "time.force_factor", t.force_factor, 1e-6, 1.0)?;
        in_range(text, o, "time.viscous_factor", t.viscous_factor, 1e-6, 1.0)?;
        for (key, v) in self.health.positive_keys() {
            if let Some(v) = v {
                positive(text, o, key, v)?;
            }
        }
        positive(text, o, "boundary.beta_factor", self.boundary.beta_factor)?;
        if self.boundary.model == crate::boundary::BoundaryModel::Adami
            && self.boundary.repulsive_force.is_some()
        {
            return Err(invalid(
                text,
                o,
                "boundary.repulsive_force",
                "is the force of repulsive particles and cannot be used with boundary.model = \"adami\"; use boundary.model = \"monaghan_kos\"",
            ));
        }
        let s = &self.scheme;
        if let Some(av) = &s.artificial_viscosity {
            in_range(
                text,
                o,
                "scheme.artificial_viscosity.alpha",
                av.alpha,
                0.0,
                10.0,
            )?;
            in_range(
                text,
                o,
                "scheme.artificial_viscosity.beta",
                av.beta,
                0.0,
                10.0,
            )?;
        }
        if let Some(x) = &s.xsph {
            in_range(text, o, "scheme.xsph.epsilon", x.epsilon, 0.0, 1.0)?;
        }
        if let Some(r) = &s.density_reinit
            && r.every == 0
        {
            return Err(invalid(
                text,
                o,
                "scheme.density_reinit.every",
                "must be at least 1",
            ));
        }
        if let Some(k) = &s.kernel_gradient_correction
            && k.every == 0
        {
            return Err(invalid(
                text,
                o,
                "scheme.kernel_gradient_correction.every",
                "must be at least 1",
            ));
        }
        if let Some(sh) = &s.shifting {
            in_range(
                text,
                o,
                "scheme.shifting.coefficient",
                sh.coefficient(),
                0.0,
                100.0,
            )?;
        }
        self.validate_transport_velocity(text, o)?;
        if let Some(dd) = &s.density_diffusion {
            in_range(
                text,
                o,
                "scheme.density_diffusion.delta",
                dd.delta,
                0.0,
                1.0,
            )?;
        }
        if s.density == DensityForm::Summation {
            // Summation recomputes every density from the positions before each use: a
            // re-initialisation or a diffusion of the density would change nothing.
            let idle = [
                ("scheme.density_reinit", s.density_reinit.is_some()),
                ("scheme.density_diffusion", s.density_diffusion.is_some()),
            ];
            if let Some((key, _)) = idle.iter().find(|(_, on)| *on) {
                return Err(invalid(
                    text,
                    o,
                    key,
                    "has no effect with scheme.density = \"summation\", which recomputes every density from the particles' positions at each step; remove one of the two",
                ));
            }
            if self.time.integrator == super::Integrator::Staggered {
                return Err(invalid(
                    text,
                    o,
                    "time.integrator",
                    "\"staggered\" advances the continuity density, and scheme.density = \"summation\" has none (its density follows the positions, which the leapfrog already staggers); remove one of the two",
                ));
            }
        }
        if let Some(dom) = &self.domain
            && !(dom.max[0] > dom.min[0] && dom.max[1] > dom.min[1])
        {
            return Err(invalid(
                text,
                o,
                "domain.max",
                "must exceed domain.min in x and y",
            ));
        }
        self.validate_periodic(text, o)?;
        self.validate_wall_motions(text, o)?;
        for (name, p) in &self.probes {
            // The name becomes a file name under probes/.
            if !super::regions::is_plain_name(name) {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}"),
                    "a probe name must be letters, digits, '_' or '-' (it names probes/<name>.csv)",
                ));
            }
            for (end, q) in [("from", p.from), ("to", p.to)] {
                if q.iter().any(|v| !v.is_finite()) {
                    return Err(invalid(
                        text,
                        o,
                        &format!("probes.{name}.{end}"),
                        "must be finite",
                    ));
                }
            }
            self.check_frame(text, o, &format!("probes.{name}"), p.frame.as_deref())?;
            if p.points > 100_000 {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}.points"),
                    format!("at most 100000 points per line, got {}", p.points),
                ));
            }
            if p.points < 2 {
                return Err(invalid(
                    text,
                    o,
                    &format!("probes.{name}.points"),
                    format!("a probe line needs at least 2 points, got {}", p.points),
                ));
            }
        }
        self.validate_regions(text, o)?;
        self.validate_wall_conditions(text, o)?;
        if let Some(p) = &self.fluid.initial_pressure {
            p.compile(&["x", "y"])
                .map_err(|m| invalid(text, o, "fluid.initial_pressure", m))?;
        }
        if let Some(e) = &self.energy {
            positive(text, o, "energy.heat_capacity", e.heat_capacity)?;
            if !(e.conductivity.is_finite() && e.conductivity >= 0.0) {
                return Err(invalid(
                    text,
                    o,
                    "energy.conductivity",
                    format!("must be zero or positive, got {}", e.conductivity),
                ));
            }
            e.initial_temperature
                .compile(&["x", "y"])
                .map_err(|m| invalid(text, o, "energy.initial_temperature", m))?;
        }
        if self.fluid.body_force.iter().any(|v| !v.is_finite()) {
            return Err(invalid(text, o, "fluid.body_force", "must be finite"));
        }
        self.check_wavemakers(text, o)?;
        self.check_memory(text, o)
    }
}
