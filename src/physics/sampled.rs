//! A mode component given at stations, as a modal model file gives it: its
//! values and slopes there, and between stations the shape a beam element
//! has (cubic, from the values and slopes) or a rod element (linear, from
//! the values alone).

use crate::physics::model_file::{derivative, hermite};
use crate::physics::structure::Density;
use gauss_quad::GaussLegendre;
use std::sync::Arc;

/// Gauss points per segment: exact for a cubic shape times a linear mass
/// law times a linear weight (degree 5), and to round-off for the half
/// sine over a segment.
const POINTS: usize = 6;

/// The stations x̄ of a plane and its mass law, shared by all its modes.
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
        Grid { stations, density, rule: GaussLegendre::new(POINTS).expect("6 points") }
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

    /// ∫_a^b g(x̄) φ(x̄) dx̄, segment by segment.
    pub fn integrate(&self, a: f64, b: f64, g: impl Fn(f64) -> f64) -> f64 {
        let xs = &self.grid.stations;
        let (v, d) = (&self.values, self.slopes.as_deref());
        let mut sum = 0.0;
        for i in 0..xs.len() - 1 {
            let (lo, hi) = (xs[i].max(a), xs[i + 1].min(b));
            if hi <= lo {
                continue;
            }
            let h = xs[i + 1] - xs[i];
            sum += self.grid.rule.integrate(lo, hi, |x| {
                let t = (x - xs[i]) / h;
                let phi = match d {
                    Some(d) => {
                        let [h00, h10, h01, h11] = hermite(t, 0);
                        h00 * v[i] + h10 * h * d[i] + h01 * v[i + 1] + h11 * h * d[i + 1]
                    }
                    None => v[i] + t * (v[i + 1] - v[i]),
                };
                g(x) * phi
            });
        }
        sum
    }
}
