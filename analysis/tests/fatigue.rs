//! Rainflow counting against ASTM E1049-85's worked example and hand counts;
//! Miner damage against the closed form 1/N(S) per cycle.

use std::f64::consts::TAU;
use tailboom_analysis::fatigue::{
    rainflow, range_histogram, range_mean_matrix, reversals, Life, MeanStress, Quantity, SnCurve,
};

/// Σ count per range, sorted by range.
fn counts_by_range(series: &[f64]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for c in rainflow(series) {
        match out.iter_mut().find(|(r, _)| *r == c.range) {
            Some((_, n)) => *n += c.count,
            None => out.push((c.range, c.count)),
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

#[test]
fn astm_e1049_rainflow_example() {
    // ASTM E1049-85 (2011) Fig. 6 history and its Table 4 result.
    let history = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
    let table4 = [(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)];
    assert_eq!(counts_by_range(&history), table4);
    // The events in counting order, by hand with §5.4.4: means and indices.
    let got: Vec<_> = rainflow(&history).iter().map(|c| (c.range, c.mean, c.count, c.start, c.end)).collect();
    let hand = [
        (3.0, -0.5, 0.5, 0, 1),
        (4.0, -1.0, 0.5, 1, 2),
        (4.0, 1.0, 1.0, 4, 5),
        (8.0, 1.0, 0.5, 2, 3),
        (9.0, 0.5, 0.5, 3, 6),
        (8.0, 0.0, 0.5, 6, 7),
        (6.0, 1.0, 0.5, 7, 8),
    ];
    assert_eq!(got, hand);
}

#[test]
fn reversals_drop_ramps_and_keep_the_last_sample_of_a_plateau() {
    let series = [0.0, 1.0, 2.0, 2.0, 2.0, 1.0, 1.0, 3.0, 3.0];
    assert_eq!(reversals(&series), [(0, 0.0), (4, 2.0), (6, 1.0), (8, 3.0)]);
    assert!(reversals(&[1.0]).is_empty());
    assert!(rainflow(&[]).is_empty());
}

#[test]
fn a_monotonic_ramp_is_one_half_cycle() {
    let cycles = rainflow(&[0.0, 1.0, 2.5, 4.0]);
    assert_eq!(cycles.len(), 1);
    assert_eq!((cycles[0].range, cycles[0].mean, cycles[0].count), (4.0, 2.0, 0.5));
}

/// S_m + S_a cos(2π j/m) over `periods` whole periods, peak to peak.
fn cosine(mean: f64, amplitude: f64, periods: usize, m: usize) -> Vec<f64> {
    (0..=periods * m).map(|j| mean + amplitude * (TAU * j as f64 / m as f64).cos()).collect()
}

fn curve(quantity: Quantity, correction: MeanStress) -> SnCurve {
    SnCurve { quantity, correction, ..SnCurve::al_7075_t6() }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn miner_sum_of_a_sine_is_one_over_n_per_cycle() {
    // Basquin: S_a = σ'_f (2N)^b  ⇒  N = ½ (S_a/σ'_f)^(1/b)
    let (s_a, periods) = (120e6, 25);
    let c = curve(Quantity::Stress, MeanStress::None);
    let n = 0.5 * (s_a / 1466e6_f64).powf(-1.0 / 0.143);
    let cycles = rainflow(&cosine(0.0, s_a, periods, 360));
    let total: f64 = cycles.iter().map(|c| c.count).sum();
    assert_eq!(total, periods as f64);
    assert!(cycles.iter().all(|c| close(c.range, 2.0 * s_a, 1e-12)));
    let damage = c.damage(&cycles);
    assert!(close(damage, periods as f64 / n, 1e-9), "{damage} vs {}", periods as f64 / n);
}

#[test]
fn strain_is_stress_over_e() {
    let e = 71e9;
    let (eps_a, periods) = (1.5e-3, 10);
    let strain = curve(Quantity::Strain, MeanStress::None).damage(&rainflow(&cosine(0.0, eps_a, periods, 90)));
    let n = 0.5 * (e * eps_a / 1466e6_f64).powf(-1.0 / 0.143);
    assert!(close(strain, periods as f64 / n, 1e-9));
}

#[test]
fn goodman_and_swt_closed_forms_with_a_mean() {
    let (s_m, s_a, periods) = (100e6, 150e6, 8);
    let cycles = rainflow(&cosine(s_m, s_a, periods, 72));
    let n = |s_ar: f64| 0.5 * (s_ar / 1466e6_f64).powf(-1.0 / 0.143);
    let goodman = periods as f64 / n(s_a / (1.0 - s_m / 578e6));
    let swt = periods as f64 / n(((s_m + s_a) * s_a).sqrt());
    assert!(close(curve(Quantity::Stress, MeanStress::Goodman).damage(&cycles), goodman, 1e-9));
    assert!(close(curve(Quantity::Stress, MeanStress::Swt).damage(&cycles), swt, 1e-9));
    // Tensile mean hurts: both above the mean-free damage.
    let free = periods as f64 / n(s_a);
    assert!(goodman > 1.5 * free && swt > 1.2 * free);
    // SWT: a cycle wholly in compression does no damage.
    assert_eq!(curve(Quantity::Stress, MeanStress::Swt).damage(&rainflow(&cosine(-300e6, 100e6, 3, 8))), 0.0);
    // Goodman: a mean at the ultimate strength fails at once.
    assert_eq!(curve(Quantity::Stress, MeanStress::Goodman).cycles_to_failure(1e6, 578e6), 0.0);
}

#[test]
fn life_is_the_inverse_of_damage_per_hour() {
    let life = Life::new(2e-6, 36.0);
    assert!(close(life.damage_per_hour, 2e-4, 1e-15) && close(life.hours, 5000.0, 1e-12));
    assert_eq!(Life::new(0.0, 10.0).hours, f64::INFINITY);
}

#[test]
fn matrix_and_histogram_keep_every_count() {
    let series: Vec<f64> = (0..2000).map(|k| (k as f64 * 0.37).sin() + 0.3 * (k as f64 * 1.91).cos()).collect();
    let cycles = rainflow(&series);
    let total: f64 = cycles.iter().map(|c| c.count).sum();
    let m = range_mean_matrix(&cycles, 12);
    assert_eq!((m.counts.len(), m.counts[0].len()), (12, 12));
    assert!(close(m.counts.iter().flatten().sum::<f64>(), total, 1e-12));
    let (edges, counts) = range_histogram(&cycles, 20);
    assert_eq!(edges.len(), 21);
    assert!(close(counts.iter().sum::<f64>(), total, 1e-12));
    // the largest range lands in the last bin
    let biggest = cycles.iter().map(|c| c.range).fold(0.0, f64::max);
    assert!(close(*edges.last().unwrap(), biggest, 1e-12));
    assert!(counts[19] > 0.0);
}

#[test]
fn an_equal_range_closes_the_cycle() {
    // §5.4.4: X ≥ Y counts Y. At 1, 2, 1 the ranges are equal: the cycle (1, 2)
    // closes at once, before the 4 arrives; the 3 then pairs with the later 1.
    let got: Vec<_> =
        rainflow(&[0.0, 3.0, 1.0, 2.0, 1.0, 4.0]).iter().map(|c| (c.range, c.mean, c.count, c.start, c.end)).collect();
    assert_eq!(got, [(1.0, 1.5, 1.0, 2, 3), (2.0, 2.0, 1.0, 1, 4), (4.0, 2.0, 0.5, 0, 5)]);
}
