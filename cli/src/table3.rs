//! `tailboom table3`: Table 3 recomputed from the paper's own section
//! formulas, beside its printed rows, with each discrepancy explained.

use crate::beam::{boom, crossings, gamma_for_diameter, section};
use crate::paper::{matches_printed, TABLE3, VARIANT_GAMMA};
use crate::OutArgs;
use anyhow::{Context, Result};
use clap::Args;
use tailboom::modes::root;
use tailboom::Roots;

#[derive(Args, Debug)]
pub struct Table3Args {
    /// Also write DIR/table3.csv
    #[arg(long)]
    csv: bool,
    #[command(flatten)]
    out: OutArgs,
}

/// What the formulas give at one γ.
struct Computed {
    diameter: f64,
    mass_per_length: f64,
    n_omega_bar: f64,
}

fn compute(gamma: f64) -> Result<Computed> {
    let s = section(gamma)?;
    let n_omega_bar = boom(gamma, Roots::Paper)?.n_omega_bar();
    Ok(Computed { diameter: s.diameter, mass_per_length: s.mass_per_length, n_omega_bar })
}

/// γ at which NΩ̄ equals `target` (NΩ̄ falls monotonically with γ).
fn gamma_for_n_omega_bar(target: f64) -> Result<Option<f64>> {
    let n = |g: f64| boom(g, Roots::Paper).map(|b| b.n_omega_bar() - target);
    n(0.0)?; // surface a parameter error instead of a silent NaN
    Ok(crossings(-0.3, 0.3, |g| n(g).unwrap_or(f64::NAN)).first().copied())
}

pub fn run(args: &Table3Args) -> Result<()> {
    println!("Table 3 recomputed (paper's §5 formulas, Table 2 data; NΩ̄ = N·2π·6.023 Hz·t0):");
    println!("  ≠ marks a printed value the formulas do not give to its printed digits\n");
    println!("var  γ (printed)   D [m] ours / paper     m_L [kg/m] ours / paper     NΩ̄ ours / paper");
    let mut rows = Vec::new();
    for (i, printed) in TABLE3.iter().enumerate() {
        let gamma: f64 = printed.gamma.parse()?;
        let c = compute(gamma)?;
        let mark = |v: f64, p: &str| if matches_printed(v, p) { ' ' } else { '≠' };
        let marks = [
            mark(c.diameter, printed.diameter),
            mark(c.mass_per_length, printed.mass_per_length),
            mark(c.n_omega_bar, printed.n_omega_bar),
        ];
        println!(
            "{:>3}  {:>9}    {:.5} / {:<7}{}     {:.3} / {:<7}{}       {:>7.4} / {:<7} {}",
            i + 1,
            printed.gamma,
            c.diameter,
            printed.diameter,
            marks[0],
            c.mass_per_length,
            printed.mass_per_length,
            marks[1],
            c.n_omega_bar,
            printed.n_omega_bar,
            marks[2],
        );
        rows.push((i + 1, gamma, c, marks.iter().all(|&m| m == ' ')));
    }
    let matching: Vec<String> = rows.iter().filter(|r| r.3).map(|r| r.0.to_string()).collect();
    println!("\nMatching to every printed digit: variants {}.\n", matching.join(", "));
    explain()?;
    if args.csv {
        std::fs::create_dir_all(&args.out.out)?;
        let path = args.out.out.join("table3.csv");
        let mut w = csv::Writer::from_path(&path).with_context(|| format!("writing {}", path.display()))?;
        w.write_record([
            "variant",
            "gamma",
            "D_m",
            "D_paper_m",
            "m_L_kg_m",
            "m_L_paper_kg_m",
            "NomegaBar",
            "NomegaBar_paper",
            "matches_paper",
        ])?;
        for ((variant, gamma, c, ok), printed) in rows.iter().zip(&TABLE3) {
            w.write_record([
                variant.to_string(),
                gamma.to_string(),
                c.diameter.to_string(),
                printed.diameter.into(),
                c.mass_per_length.to_string(),
                printed.mass_per_length.into(),
                c.n_omega_bar.to_string(),
                printed.n_omega_bar.into(),
                ok.to_string(),
            ])?;
        }
        w.flush()?;
        println!("\nwrote {}", path.display());
    }
    Ok(())
}

/// The three rows that do not reproduce, and why (docs/model.md, "Table 3"), with the
/// numbers that show it computed here.
fn explain() -> Result<()> {
    let v1 = compute(0.224)?;
    println!(
        "Variant 1: D and m_L match, but NΩ̄ = 9.07 contradicts them: the formulas give {:.2} at D = {:.3} m, m_L = {:.2} kg/m.",
        v1.n_omega_bar, v1.diameter, v1.mass_per_length
    );
    if let Some(g) = gamma_for_n_omega_bar(9.07)? {
        println!("           (9.07 would need γ = {g:.4}, D = {:.4} m.)", section(g)?.diameter);
    }
    let g_d = gamma_for_diameter(0.4293);
    let v4 = compute(g_d)?;
    let resonant_n_omega_bar = 0.5 * root(2, Roots::Paper).powi(2);
    println!(
        "Variant 4: the resonant row. Printed D = 0.4293 m and m_L = 38.498 kg/m belong to γ = {g_d:.5} \
         (m_L = {:.3}, NΩ̄ = {:.4}), not to the printed γ = -0.03812.",
        v4.mass_per_length, v4.n_omega_bar
    );
    if let Some(g) = gamma_for_n_omega_bar(resonant_n_omega_bar)? {
        println!(
            "           Its NΩ̄ = 11.0168 is ω̄2/2 = {:.3}²/2 = {resonant_n_omega_bar:.4} (2NΩ = ω2), reached at γ = {g:.5}; \
             we simulate variant 4 at γ = {}.",
            root(2, Roots::Paper),
            VARIANT_GAMMA[3]
        );
    }
    let g7 = gamma_for_diameter(0.346);
    let v7 = compute(-0.225)?;
    println!(
        "Variant 7: γ = -0.225 gives D = {:.5} m (printed rounded to 0.346) and NΩ̄ = {:.4}; the printed 14.27 is \
         D = 0.346 exactly (γ = {g7:.5}), where NΩ̄ = {:.4}.",
        v7.diameter,
        v7.n_omega_bar,
        compute(g7)?.n_omega_bar
    );
    Ok(())
}
