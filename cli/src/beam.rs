//! The beam data behind `table3`, `modes` and `campbell`, straight from the
//! physics library (no time simulation involved).

use crate::params::Params;
use crate::{paper, BeamArgs};
use anyhow::{anyhow, bail, Context, Result};
use std::f64::consts::TAU;
use tailboom::fmi::variables::{by_name, Kind, Role, Value};
use tailboom::modes::root;
use tailboom::physics::model_file::Model;
use tailboom::{Boom, BoomConfig, BoomGeometry, Roots, Section};

impl BeamArgs {
    pub fn gamma(&self) -> Result<f64> {
        self.gamma.map_or_else(|| paper::variant_gamma(self.variant), Ok)
    }

    pub fn roots(&self) -> Roots {
        if self.exact_roots {
            Roots::Exact
        } else {
            Roots::Paper
        }
    }

    /// "variant 3 (γ = -0.02914)" or "γ = 0.1" for titles and summaries.
    pub fn label(&self) -> Result<String> {
        let gamma = self.gamma()?;
        Ok(match self.gamma {
            Some(_) => format!("γ = {gamma}"),
            None => format!("variant {} (γ = {gamma})", self.variant),
        })
    }
}

pub fn roots_name(roots: Roots) -> &'static str {
    match roots {
        Roots::Exact => "exact roots",
        Roots::Paper => "paper roots",
    }
}

/// The equivalent uniform section of Table 2's boom at `gamma`.
pub fn section(gamma: f64) -> Result<Section> {
    let geometry = BoomGeometry { gamma, ..BoomGeometry::default() };
    geometry.section().map_err(|e| anyhow!("γ = {gamma}: {e}"))
}

/// The boom at `gamma` with `roots`, the paper's rotor (for NΩ̄).
pub fn boom(gamma: f64, roots: Roots) -> Result<Boom> {
    let mut config = BoomConfig { roots, ..BoomConfig::default() };
    config.geometry.gamma = gamma;
    Boom::new(config).map_err(|e| anyhow!("γ = {gamma}: {e}"))
}

/// f_n = ā_n² / (2π t0) [Hz] for any mode number.
pub fn natural_frequency(section: &Section, n: usize, roots: Roots) -> f64 {
    root(n, roots).powi(2) / (TAU * section.t0)
}

/// The γ that gives equivalent diameter `d` (D is linear in γ).
pub fn gamma_for_diameter(d: f64) -> f64 {
    let g = BoomGeometry::default();
    d / (0.5 * (g.d_root + g.d_tip)) - 1.0
}

/// Roots of `g` on [lo, hi]: sign changes on a fine grid, refined by bisection.
pub fn crossings(lo: f64, hi: f64, g: impl Fn(f64) -> f64) -> Vec<f64> {
    const GRID: usize = 400;
    let x = |i: usize| lo + (hi - lo) * i as f64 / GRID as f64;
    let mut found = Vec::new();
    for i in 0..GRID {
        let (mut a, mut b) = (x(i), x(i + 1));
        let (mut ga, gb) = (g(a), g(b));
        if ga == 0.0 {
            found.push(a);
            continue;
        }
        if ga * gb > 0.0 || (gb == 0.0 && i + 1 < GRID) {
            continue; // no change here (an exact zero at b is found as the next a)
        }
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            let gm = g(m);
            if (gm > 0.0) == (ga > 0.0) {
                (a, ga) = (m, gm);
            } else {
                b = m;
            }
        }
        found.push(0.5 * (a + b));
    }
    found
}

/// The boom of `--variant`/`--gamma` and the roots flag, then any FMU
/// parameters by name (`--set`, `--params`), through the FMU's own table.
pub fn configured(beam: &BeamArgs, params: &Params) -> Result<BoomConfig> {
    let mut config = BoomConfig { roots: beam.roots(), ..BoomConfig::default() };
    config.geometry.gamma = beam.gamma()?;
    for (name, text) in params {
        let var = by_name(name).ok_or_else(|| anyhow!("{name}: no such TailBoom parameter"))?;
        let Role::Parameter { apply, .. } = var.role else { bail!("{name} is not a parameter ({})", var.causality()) };
        let value = match var.kind {
            Kind::Real => Value::Real(text.parse().with_context(|| format!("{name} = {text:?}: not a number"))?),
            Kind::Integer => {
                Value::Integer(text.parse().with_context(|| format!("{name} = {text:?}: not an integer"))?)
            }
            Kind::Boolean => Value::Boolean(match text.as_str() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => bail!("{name} = {text:?}: not a boolean"),
            }),
            // modes.file: the boom of a modal model file, read here as the FMU reads it
            Kind::String => {
                let read = std::fs::read_to_string(text).with_context(|| format!("{name} = {text:?}"))?;
                let model = Model::parse(&read).map_err(|e| anyhow!("{name} = {text:?}: {e}"))?;
                config.model = Some(std::sync::Arc::new(model));
                continue;
            }
        };
        apply(&mut config, value).map_err(|e| anyhow!("{e}"))?;
    }
    if let Some(model) = config.model.as_ref().filter(|_| !params.iter().any(|(n, _)| n.starts_with("gauge["))) {
        // where a packed FMU of the file has them
        config.gauges = BoomConfig::default_gauges(model.file.length);
    }
    if !config.structure.is_uniform_clamped() && config.roots == Roots::Paper {
        // The rounded roots belong to the bare uniform boom; the real one has numerical modes.
        config.roots = Roots::Exact;
    }
    Ok(config)
}
