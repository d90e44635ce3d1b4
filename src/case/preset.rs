//! `scheme.preset`: a named scheme. Its keys are written into the case text where the case
//! leaves them out (so `case.toml` in the output folder records what ran), and a key the case
//! gives against the preset is refused, naming both.

use super::locate::invalid;
use super::{Case, ViscosityModel};
use crate::boundary::{BoundaryModel, RepulsiveForce};
use crate::error::CaseError;
use crate::kernel::KernelKind;
use serde::{Deserialize, Serialize};
use toml_edit::{DocumentMut, Item, Table, value};

/// A named scheme (`scheme.preset`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// The seed paper's scheme (its Sections 2.4–2.8): the cubic spline, the full stress
    /// tensor, XSPH (ε = 0.25, the lower end of its 0.25–0.5), MLS density
    /// re-initialisation and the Randles–Libersky correction every 40 steps, the
    /// Monaghan–Kos force on repulsive walls, the viscous stress of the same step (not
    /// lagged by one), and nothing the paper does not have (no density diffusion,
    /// shifting, transport velocity, tensile control or settling).
    Paper,
}

/// XSPH's ε in the paper: 0.25 to 0.5 (its Eq. 39).
const PAPER_XSPH: (f64, f64) = (0.25, 0.5);
/// The paper refreshes the re-initialisation and the correction every 40 steps.
const PAPER_EVERY: i64 = 40;

/// Writes the preset's keys that `text` leaves out into it (the re-initialisation only
/// with continuity density). Text without a preset, or that
/// does not parse (the schema's parser reports that), is returned as it is.
pub(super) fn expand(text: &str) -> String {
    let Ok(mut doc) = text.parse::<DocumentMut>() else {
        return text.to_string();
    };
    let preset = doc
        .get("scheme")
        .and_then(|s| s.get("preset"))
        .and_then(Item::as_str);
    if preset != Some("paper") {
        return text.to_string();
    }
    let repulsive = doc
        .get("boundary")
        .and_then(|b| b.get("model"))
        .and_then(Item::as_str)
        .is_none_or(|m| m == "monaghan_kos");
    let scheme = doc["scheme"].as_table_like_mut().expect("scheme has a key");
    if !scheme.contains_key("xsph") {
        scheme.insert("xsph", table(&[("epsilon", value(PAPER_XSPH.0))]));
    }
    // Summation density needs no re-initialisation (and refuses one).
    let summation = scheme.get("density").and_then(Item::as_str) == Some("summation");
    if !summation && !scheme.contains_key("density_reinit") {
        scheme.insert(
            "density_reinit",
            table(&[("method", value("mls")), ("every", value(PAPER_EVERY))]),
        );
    }
    // The paper evaluates the stress (its Eqs. 35-36) before the momentum equation of the
    // same step: two neighbour passes, and so every pair term in f64.
    if !scheme.contains_key("exact_viscous_stress") {
        scheme.insert("exact_viscous_stress", value(true));
    }
    if !scheme.contains_key("kernel_gradient_correction") {
        scheme.insert(
            "kernel_gradient_correction",
            table(&[("every", value(PAPER_EVERY))]),
        );
    }
    if repulsive {
        let boundary = doc
            .entry("boundary")
            .or_insert_with(|| Item::Table(Table::new()));
        if let Some(b) = boundary.as_table_like_mut()
            && !b.contains_key("repulsive_force")
        {
            b.insert("repulsive_force", value("monaghan_kos"));
        }
    }
    doc.to_string()
}

fn table(entries: &[(&str, Item)]) -> Item {
    let mut t = Table::new();
    for (k, v) in entries {
        t.insert(k, v.clone());
    }
    Item::Table(t)
}

impl Case {
    /// Refuses keys that contradict `scheme.preset` (after [`expand`] filled the rest).
    pub(super) fn validate_preset(&self, text: &str, o: &str) -> Result<(), CaseError> {
        let Some(Preset::Paper) = self.scheme.preset else {
            return Ok(());
        };
        let s = &self.scheme;
        let against = |key: &str, why: &str| {
            invalid(
                text,
                o,
                key,
                format!(
                    "contradicts `scheme.preset = \"paper\"`{}: {why}; remove one of the two",
                    super::locate::line_of(text, "scheme.preset")
                        .map_or(String::new(), |l| format!(" (line {l})"))
                ),
            )
        };
        if self.discretization.kernel != KernelKind::CubicSpline {
            return Err(against(
                "discretization.kernel",
                "the paper's kernel is the cubic spline",
            ));
        }
        if s.viscosity != ViscosityModel::StressTensor {
            return Err(against(
                "scheme.viscosity",
                "the paper's momentum equation has the full stress tensor (Eqs. 29, 35-36)",
            ));
        }
        if !s.exact_viscous_stress {
            return Err(against(
                "scheme.exact_viscous_stress",
                "the paper's momentum equation takes the stress of the same step (Eqs. 35-36)",
            ));
        }
        if let Some(x) = &s.xsph
            && !(PAPER_XSPH.0..=PAPER_XSPH.1).contains(&x.epsilon)
        {
            return Err(against(
                "scheme.xsph.epsilon",
                &format!(
                    "the paper's XSPH epsilon is {} to {}, got {}",
                    PAPER_XSPH.0, PAPER_XSPH.1, x.epsilon
                ),
            ));
        }
        let not_in_paper = [
            ("scheme.density_diffusion", s.density_diffusion.is_some()),
            ("scheme.shifting", s.shifting.is_some()),
            ("scheme.transport_velocity", s.transport_velocity.is_some()),
            (
                "scheme.tensile_instability_control",
                s.tensile_instability_control,
            ),
        ];
        if let Some((key, _)) = not_in_paper.iter().find(|(_, on)| *on) {
            return Err(against(key, "the paper's scheme does not have it"));
        }
        if self.settling.is_some() {
            return Err(against(
                "settling",
                "the paper starts from its Eq. 43 without a settling phase",
            ));
        }
        if self.boundary.model == BoundaryModel::MonaghanKos
            && self.boundary.repulsive_force == Some(RepulsiveForce::Pressure)
        {
            return Err(against(
                "boundary.repulsive_force",
                "the paper's repulsive particles push with the Monaghan-Kos force (Eqs. 40-42)",
            ));
        }
        // Left free: the density form (the paper has both, Eqs. 26 and 27), the EOS
        // (Morris or Tait), the artificial viscosity's coefficients, and dummy walls where
        // a wall carries a shear or a temperature, which repulsive particles cannot.
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::corrections::ReinitMethod;

    const CASE: &str = r#"
name = "preset"
[fluid]
[[fluid.blocks]]
min = [0.0, 0.0]
max = [1.0, 1.0]
[walls.tank]
shape = "polyline"
points = [[0.0, 2.0], [0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]
[discretization]
dx = 0.05
[time]
end = 0.1
output_interval = 0.05
[scheme]
preset = "paper"
"#;

    #[test]
    fn the_paper_preset_fills_the_papers_corrections_and_walls() {
        let loaded = Case::from_text(CASE, "test", &[]).unwrap();
        let s = &loaded.case.scheme;
        assert_eq!(s.xsph.as_ref().unwrap().epsilon, 0.25);
        let reinit = s.density_reinit.as_ref().unwrap();
        assert_eq!(reinit.method, ReinitMethod::Mls);
        assert_eq!(reinit.every, 40);
        assert_eq!(s.kernel_gradient_correction.as_ref().unwrap().every, 40);
        assert!(s.exact_viscous_stress);
        assert_eq!(
            loaded.case.boundary.repulsive_force,
            Some(RepulsiveForce::MonaghanKos)
        );
        // The recorded text says what ran, and reads back to itself.
        assert!(loaded.text.contains("[scheme.kernel_gradient_correction]"));
        assert_eq!(expand(&loaded.text), loaded.text);
    }

    #[test]
    fn keys_that_agree_with_the_preset_are_kept() {
        let text = format!(
            "{CASE}[scheme.xsph]\nepsilon = 0.5\n[scheme.kernel_gradient_correction]\nevery = 1\n\
             [scheme.density_reinit]\nmethod = \"shepard\"\nevery = 20\n"
        );
        let s = Case::from_text(&text, "test", &[]).unwrap().case.scheme;
        assert_eq!(s.xsph.unwrap().epsilon, 0.5);
        assert_eq!(s.kernel_gradient_correction.unwrap().every, 1);
        assert_eq!(s.density_reinit.unwrap().method, ReinitMethod::Shepard);
    }

    #[test]
    fn summation_density_gets_no_re_initialisation() {
        let text = CASE.replace(
            "preset = \"paper\"",
            "preset = \"paper\"\ndensity = \"summation\"",
        );
        let s = Case::from_text(&text, "test", &[]).unwrap().case.scheme;
        assert!(s.density_reinit.is_none());
        assert!(s.kernel_gradient_correction.is_some());
    }

    #[test]
    fn dummy_walls_get_no_repulsive_force() {
        let text = format!("{CASE}[boundary]\nmodel = \"adami\"\n");
        let case = Case::from_text(&text, "test", &[]).unwrap().case;
        assert_eq!(case.boundary.repulsive_force, None);
    }

    #[test]
    fn a_case_without_a_preset_is_left_as_written() {
        let text = CASE.replace("preset = \"paper\"\n", "");
        assert_eq!(expand(&text), text);
    }
}
