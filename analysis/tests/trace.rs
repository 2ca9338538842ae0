//! The trace readers on signals whose answers are known in closed form.

use std::f64::consts::TAU;
use tailboom_analysis::{amplitude, beat_period, dominant_frequencies};

fn sampled(f: impl Fn(f64) -> f64, dt: f64, seconds: f64) -> Vec<f64> {
    (0..(seconds / dt) as usize).map(|k| f(k as f64 * dt)).collect()
}

#[test]
fn beat_of_two_close_tones_is_the_inverse_of_their_difference() {
    // cos(2π 48 t) + cos(2π 48.5 t) beats with period 1/0.5 Hz = 2 s
    let dt = 1e-3;
    let x = sampled(|t| (TAU * 48.0 * t).cos() + 0.8 * (TAU * 48.5 * t).cos() + 0.3 * (TAU * 8.0 * t).sin(), dt, 12.0);
    let period = beat_period(&x, dt, 48.0).expect("a beat");
    assert!((period - 2.0).abs() < 0.02, "{period}");
}

#[test]
fn a_steady_tone_has_no_beat() {
    let dt = 1e-3;
    let x = sampled(|t| (TAU * 48.0 * t).cos(), dt, 8.0);
    assert_eq!(beat_period(&x, dt, 48.0), None);
}

#[test]
fn dominant_frequencies_and_amplitude() {
    let dt = 1e-3;
    let x = sampled(|t| 2.0 * (TAU * 24.09 * t).sin() + 0.5 * (TAU * 48.7 * t).sin(), dt, 10.0);
    let f = dominant_frequencies(&x, dt, 2);
    assert!((f[0] - 24.09).abs() < 0.01 && (f[1] - 48.7).abs() < 0.01, "{f:?}");
    // the two tones align within the record: half the peak-to-peak is 2 + 0.5
    assert!((amplitude(&x) - 2.5).abs() < 0.01, "{}", amplitude(&x));
}
