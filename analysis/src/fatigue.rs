//! Fatigue of a sampled history: rainflow counting (ASTM E1049-85 §5.4.4,
//! with the residue counted as half cycles), a Basquin S–N curve with a
//! mean-stress correction, and Palmgren–Miner damage.

/// One counted cycle: `range` = |peak − valley|, `mean` = (peak + valley)/2,
/// `count` 1 for a full cycle, 0.5 for a half cycle; `start` and `end` are
/// the sample indices of its two reversals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    pub range: f64,
    pub mean: f64,
    pub count: f64,
    pub start: usize,
    pub end: usize,
}

/// The reversals (peaks and valleys) of `series` as (index, value), its first
/// and last samples included. A plateau counts once, at its last sample.
/// The same reduction as the `rainflow` Python package (3.2), so that the
/// two count the same cycles; a series of fewer than three samples has no
/// last reversal there, and none here.
pub fn reversals(series: &[f64]) -> Vec<(usize, f64)> {
    let [first, second, ..] = *series else { return Vec::new() };
    let mut out = vec![(0, first)];
    if series.len() == 2 {
        return out;
    }
    let (mut x, mut slope) = (second, second - first);
    for (i, &next) in series.iter().enumerate().skip(2) {
        if next == x {
            continue; // a plateau: the turning point is where it ends
        }
        let next_slope = next - x;
        if slope * next_slope < 0.0 {
            out.push((i - 1, x));
        }
        x = next;
        slope = next_slope;
    }
    out.push((series.len() - 1, series[series.len() - 1]));
    out
}

fn cycle(a: (usize, f64), b: (usize, f64), count: f64) -> Cycle {
    Cycle { range: (a.1 - b.1).abs(), mean: 0.5 * (a.1 + b.1), count, start: a.0, end: b.0 }
}

/// Rainflow counting of `series` (ASTM E1049-85 §5.4.4): full cycles as they
/// close, half cycles for ranges that hold the starting point, and the
/// residue as half cycles at the end. Cycles come in the order counted.
pub fn rainflow(series: &[f64]) -> Vec<Cycle> {
    let mut cycles = Vec::new();
    let mut stack: Vec<(usize, f64)> = Vec::new();
    let mut bottom = 0; // the stack's start: half cycles pop from the front
    for point in reversals(series) {
        stack.push(point);
        while stack.len() - bottom >= 3 {
            let n = stack.len();
            let x = (stack[n - 1].1 - stack[n - 2].1).abs();
            let y = (stack[n - 2].1 - stack[n - 3].1).abs();
            if x < y {
                break;
            }
            if stack.len() - bottom == 3 {
                cycles.push(cycle(stack[bottom], stack[bottom + 1], 0.5));
                bottom += 1;
            } else {
                cycles.push(cycle(stack[n - 3], stack[n - 2], 1.0));
                let last = stack[n - 1];
                stack.truncate(n - 3);
                stack.push(last);
            }
        }
    }
    for pair in stack[bottom..].windows(2) {
        cycles.push(cycle(pair[0], pair[1], 0.5));
    }
    cycles
}

/// What a history measures: stress [Pa], or elastic strain [-] that the
/// curve turns into stress with the material's Young's modulus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Stress,
    Strain,
}

/// How the mean stress of a cycle changes its damage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeanStress {
    /// The amplitude alone, mean ignored.
    None,
    /// σ_ar = σ_a / (1 − σ_m/σ_u): the modified Goodman line, also for σ_m < 0.
    Goodman,
    /// Smith–Watson–Topper: σ_ar = √(σ_max σ_a), no damage when σ_max ≤ 0.
    Swt,
}

/// A Basquin S–N curve σ_ar = σ'_f (2N)^b for the fully reversed amplitude
/// σ_ar, in stress or (through E) in elastic strain: ε_a = σ'_f/E (2N)^b.
/// No endurance limit: every cycle does some damage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnCurve {
    /// Fatigue strength coefficient σ'_f [Pa].
    pub coefficient: f64,
    /// Basquin exponent b (< 0).
    pub exponent: f64,
    /// Ultimate tensile strength σ_u [Pa] (Goodman).
    pub ultimate: f64,
    /// Young's modulus E [Pa] (strain histories).
    pub youngs: f64,
    pub quantity: Quantity,
    pub correction: MeanStress,
}

impl SnCurve {
    /// Aluminium alloy 7075-T6, from N. E. Dowling, *Mechanical Behavior of
    /// Materials*, 4th ed., Tables 9.1 and 14.1 (σ'_f = 1466 MPa, b = −0.143,
    /// σ_u = 578 MPa, E = 71 GPa): an illustration, not design allowables.
    pub fn al_7075_t6() -> SnCurve {
        SnCurve {
            coefficient: 1466e6,
            exponent: -0.143,
            ultimate: 578e6,
            youngs: 71e9,
            quantity: Quantity::Strain,
            correction: MeanStress::Goodman,
        }
    }

    fn stress(&self, x: f64) -> f64 {
        match self.quantity {
            Quantity::Stress => x,
            Quantity::Strain => self.youngs * x,
        }
    }

    /// The fully reversed stress amplitude σ_ar [Pa] as damaging as a cycle
    /// of `range` and `mean` (in the history's quantity); ∞ past failure.
    pub fn equivalent_amplitude(&self, range: f64, mean: f64) -> f64 {
        let amplitude = 0.5 * self.stress(range);
        let mean = self.stress(mean);
        match self.correction {
            MeanStress::None => amplitude,
            MeanStress::Goodman if mean >= self.ultimate => f64::INFINITY,
            MeanStress::Goodman => amplitude / (1.0 - mean / self.ultimate),
            MeanStress::Swt => (amplitude * (mean + amplitude)).max(0.0).sqrt(),
        }
    }

    /// Cycles to failure N of a cycle of `range` and `mean` (∞ at zero amplitude).
    pub fn cycles_to_failure(&self, range: f64, mean: f64) -> f64 {
        0.5 * (self.equivalent_amplitude(range, mean) / self.coefficient).powf(1.0 / self.exponent)
    }

    /// Palmgren–Miner sum Σ count/N of `cycles`.
    pub fn damage(&self, cycles: &[Cycle]) -> f64 {
        cycles.iter().map(|c| c.count / self.cycles_to_failure(c.range, c.mean)).sum()
    }
}

/// Damage accumulated over a record, per flight hour, and the life it gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Life {
    pub damage: f64,
    pub damage_per_hour: f64,
    /// 1 / damage_per_hour [h] (∞ without damage).
    pub hours: f64,
}

impl Life {
    /// `damage` over a record of `duration` seconds, repeated for ever.
    pub fn new(damage: f64, duration: f64) -> Life {
        let damage_per_hour = damage * 3600.0 / duration;
        Life { damage, damage_per_hour, hours: 1.0 / damage_per_hour }
    }
}

/// Counts of cycles binned by range (rows) and mean (columns): `bins` equal
/// bins over each axis's span of the cycles (a flat axis gets one bin).
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix {
    pub range_edges: Vec<f64>,
    pub mean_edges: Vec<f64>,
    /// counts[i][j]: cycles with range in bin i and mean in bin j.
    pub counts: Vec<Vec<f64>>,
}

/// `bins + 1` edges over [lo, hi] of `values`, or two for a flat span.
fn edges(values: impl Iterator<Item = f64> + Clone, bins: usize) -> Vec<f64> {
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    if !(lo.is_finite() && hi.is_finite()) {
        return vec![0.0, 1.0]; // no cycles
    }
    let bins = if hi > lo { bins.max(1) } else { 1 };
    let width = if hi > lo { hi - lo } else { lo.abs().max(1.0) * 1e-9 };
    (0..=bins).map(|k| lo + width * k as f64 / bins as f64).collect()
}

/// The bin of `v` among `edges` (the last bin closed on the right).
fn bin(edges: &[f64], v: f64) -> usize {
    let k = edges.partition_point(|&e| e <= v);
    k.clamp(1, edges.len() - 1) - 1
}

/// The range–mean matrix of `cycles` with `bins` bins on each axis.
pub fn range_mean_matrix(cycles: &[Cycle], bins: usize) -> Matrix {
    let range_edges = edges(cycles.iter().map(|c| c.range), bins);
    let mean_edges = edges(cycles.iter().map(|c| c.mean), bins);
    let mut counts = vec![vec![0.0; mean_edges.len() - 1]; range_edges.len() - 1];
    for c in cycles {
        counts[bin(&range_edges, c.range)][bin(&mean_edges, c.mean)] += c.count;
    }
    Matrix { range_edges, mean_edges, counts }
}

/// Cycle counts in `bins` equal range bins: (edges, counts).
pub fn range_histogram(cycles: &[Cycle], bins: usize) -> (Vec<f64>, Vec<f64>) {
    let edges = edges(cycles.iter().map(|c| c.range), bins);
    let mut counts = vec![0.0; edges.len() - 1];
    for c in cycles {
        counts[bin(&edges, c.range)] += c.count;
    }
    (edges, counts)
}
