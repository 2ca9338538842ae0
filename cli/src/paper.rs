//! What the paper prints (Table 3 and the §5 results), kept as printed so
//! that everything we compute can be shown beside it.

use anyhow::{bail, Result};

/// γ of the seven variants as we simulate them. Variant 4 is the resonant
/// row: its printed γ = −0.03812 does not reproduce its own D and m_L, which
/// belong to γ ≈ −0.0374 (docs/model.md, "Table 3").
pub const VARIANT_GAMMA: [f64; 7] = [0.224, 0.0, -0.02914, -0.0374, -0.04484, -0.06502, -0.225];

/// γ of a variant numbered 1…7.
pub fn variant_gamma(variant: u8) -> Result<f64> {
    match variant {
        1..=7 => Ok(VARIANT_GAMMA[usize::from(variant) - 1]),
        _ => bail!("--variant {variant}: Table 3 has variants 1…7"),
    }
}

/// One printed row of Table 3, as strings: the number of printed digits is
/// what a match is judged by.
pub struct Table3Row {
    pub gamma: &'static str,
    pub diameter: &'static str,
    pub mass_per_length: &'static str,
    pub n_omega_bar: &'static str,
}

pub const TABLE3: [Table3Row; 7] = [
    row("0.224", "0.546", "40.48", "9.07"),
    row("0", "0.446", "38.78", "10.52"),
    row("-0.02914", "0.433", "38.56", "10.9"),
    row("-0.03812", "0.4293", "38.498", "11.0168"),
    row("-0.04484", "0.426", "38.44", "11.12"),
    row("-0.06502", "0.417", "38.29", "11.41"),
    row("-0.225", "0.346", "37.08", "14.27"),
];

const fn row(gamma: &'static str, d: &'static str, m: &'static str, n: &'static str) -> Table3Row {
    Table3Row { gamma, diameter: d, mass_per_length: m, n_omega_bar: n }
}

/// Whether `value` rounds to `printed` at the printed number of decimals.
pub fn matches_printed(value: f64, printed: &str) -> bool {
    let decimals = printed.split_once('.').map_or(0, |(_, frac)| frac.len());
    let paper: f64 = printed.parse().expect("Table 3 entries are numbers");
    (value - paper).abs() <= 0.5 * 10f64.powi(-(decimals as i32)) + 1e-12
}

/// What §5 says about one variant's tip response (Fig. 14).
pub struct PaperResponse {
    /// Tip amplitude [mm] as the paper states it (half peak-to-peak).
    pub amplitude: &'static str,
    /// Long (beat) period [s], where the paper gives one.
    pub beat: Option<f64>,
}

pub const RESPONSES: [PaperResponse; 7] = [
    PaperResponse { amplitude: "0.1 (case I)", beat: None },
    PaperResponse { amplitude: "0.2", beat: Some(0.417) },
    PaperResponse { amplitude: "0.5", beat: Some(2.016) },
    PaperResponse { amplitude: "resonant", beat: None },
    PaperResponse { amplitude: "0.5", beat: Some(2.35) },
    PaperResponse { amplitude: "0.1 or 0.2 *", beat: Some(0.603) },
    PaperResponse { amplitude: "not stated *", beat: None },
];

/// §5's own words on the two cases, which contradict each other for variant 6.
pub const CASES_QUOTE: &str = "\
* §5 says: \"Case I includes variants 1 and 6, for which 2Nω̄ ≠ ω̄2, and case II
  includes variants 2–5, for which 2Nω̄ ≈ ω̄2\"; case I has \"approximately constant
  amplitudes of about 0.1 mm\". Yet the case II paragraph gives variant 6 a beat:
  \"For variant 2, the period of interactional oscillations is approximately equal to
  ΔT̄l ≈ 6 (0.417 s) and ΔT̄l ≈ 8 (0.603 s) for variant 6. Maximum amplitude of the
  interactional oscillations is about 0.2 mm\". Its Fig. 13 discussion names
  variants 1 and 7 as the S1-dominated ones, so case I most likely means 1 and 7,
  and case II 2–6; variant 7 gets no number of its own.";
