//! A mode component given at stations, as a modal model file gives it: its
//! values and slopes there, and between stations the shape a beam element
//! has (cubic, from the values and slopes) or a rod element (linear, from
//! the values alone).

use crate::physics::model_file::{derivative, on_segment, segment};
use crate::physics::structure::Density;
use gauss_quad::GaussLegendre;
use std::sync::Arc;

/// Gauss points per segment: exact to degree 7 (a cubic shape squared times
/// a linear mass law), and to round-off for the half sine over a segment.
const POINTS: usize = 4;

/// The stations x̄ of a plane and its mass law (linear on each of their
/// segments), shared by all its modes.
#[derive(Debug)]
pub struct Grid {
    pub stations: Vec<f64>,
    pub density: Density,
    rule: GaussLegendre,
}

impl PartialEq for Grid {
    fn eq(&self, other: &Grid) -> bool {
        self.stations == other.stations && self.density == other.density
    }
}

impl Grid {
    pub fn new(stations: Vec<f64>, density: Density) -> Grid {
        Grid { stations, density, rule: GaussLegendre::new(POINTS).expect("4 points") }
    }
}

/// One component of a given mode on x̄: per unit modal coordinate, with
/// slopes per unit x̄.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledMode {
    pub grid: Arc<Grid>,
    values: Vec<f64>,
    slopes: Option<Vec<f64>>,
}

impl SampledMode {
    pub fn new(grid: Arc<Grid>, values: Vec<f64>, slopes: Option<Vec<f64>>) -> SampledMode {
        SampledMode { grid, values, slopes }
    }

    /// d^k φ/dx̄^k at x̄, k = 0, 1, 2.
    pub fn derivative(&self, k: usize, x: f64) -> f64 {
        derivative(&self.grid.stations, &self.values, self.slopes.as_deref(), x, k)
    }

    /// ∫_a^b g(x̄) φ(x̄) dx̄, times the mass law ρ(x̄) when `weighted`.
    pub fn integrate(&self, a: f64, b: f64, weighted: bool, g: impl Fn(f64) -> f64) -> f64 {
        let density = &self.grid.density;
        self.fold(a, b, |x, i, phi| if weighted { density.on_piece(i, x) * g(x) * phi } else { g(x) * phi })
    }

    /// ∫₀¹ ρ φ² dx̄: its share of the generalised mass from the mass per length.
    pub fn mass_norm(&self) -> f64 {
        let density = &self.grid.density;
        self.fold(0.0, 1.0, |x, i, phi| density.on_piece(i, x) * phi * phi)
    }

    /// ∫_a^b f(x̄, segment, φ(x̄)) dx̄, segment by segment.
    fn fold(&self, a: f64, b: f64, f: impl Fn(f64, usize, f64) -> f64) -> f64 {
        let xs = &self.grid.stations;
        let (v, d) = (&self.values, self.slopes.as_deref());
        let (first, last) = (segment(xs, a), segment(xs, b));
        let mut sum = 0.0;
        for i in first..=last {
            let (lo, hi) = (xs[i].max(a), xs[i + 1].min(b));
            if hi <= lo {
                continue;
            }
            sum += self.grid.rule.integrate(lo, hi, |x| f(x, i, on_segment(xs, v, d, i, x, 0)));
        }
        sum
    }
}
