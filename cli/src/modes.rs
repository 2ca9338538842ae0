//! `tailboom modes`: natural frequencies with exact and paper roots, and
//! the cantilever mode shapes X_1…X_4 (the paper's Fig. 12).

use crate::beam::{natural_frequency, roots_name, section};
use crate::plot::{self, Line, Panel, SeriesLabelPosition, PALETTE};
use crate::{BeamArgs, OutArgs};
use anyhow::{bail, Result};
use clap::Args;
use tailboom::modes::root;
use tailboom::{ModeShape, Roots, MAX_MODES};

#[derive(Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    beam: BeamArgs,
    /// Modes to list, 1…10
    #[arg(long, default_value_t = 4)]
    modes: usize,
    #[command(flatten)]
    out: OutArgs,
}

pub fn run(args: &ModesArgs) -> Result<()> {
    if !(1..=MAX_MODES).contains(&args.modes) {
        bail!("--modes {}: the FMU keeps 1…{MAX_MODES} modes", args.modes);
    }
    let gamma = args.beam.gamma()?;
    let s = section(gamma)?;
    println!(
        "Natural frequencies, {}: D = {:.5} m, m_L = {:.3} kg/m, EI = {:.4e} N·m², t0 = {:.6} s",
        args.beam.label()?,
        s.diameter,
        s.mass_per_length,
        s.rigidity,
        s.t0
    );
    println!("\n  n   ā exact     ā paper   ω̄ exact     ω̄ paper     f exact [Hz]  f paper [Hz]  paper − exact");
    for n in 1..=args.modes {
        let (exact, paper) = (root(n, Roots::Exact), root(n, Roots::Paper));
        let (fe, fp) = (natural_frequency(&s, n, Roots::Exact), natural_frequency(&s, n, Roots::Paper));
        println!(
            "{n:>3}  {exact:>9.6}  {paper:>9.6}  {:>10.4}  {:>10.4}  {fe:>12.4}  {fp:>12.4}  {:>+10.4} %",
            exact * exact,
            paper * paper,
            100.0 * (fp - fe) / fe
        );
    }

    let roots = args.beam.roots();
    std::fs::create_dir_all(&args.out.out)?;
    let path = args.out.out.join("modes.png");
    let area = plot::canvas(&path, (1200, 800))?;
    let lines: Vec<Line> = (1..=4)
        .map(|n| {
            let shape = ModeShape::nth(n, roots);
            let points = (0..=200).map(|i| i as f64 / 200.0).map(|x| (x, shape.value(x))).collect();
            Line { label: format!("X{n}  (ā = {:.4})", shape.a), points, color: PALETTE[n - 1], dashed: false }
        })
        .collect();
    let panel = Panel {
        title: format!("Cantilever mode shapes X1…X4 ({}; paper Fig. 12)", roots_name(roots)),
        x_label: "x/L [–]".into(),
        y_label: "X_n(x/L) [–]".into(),
        x: 0.0..1.0,
        y: plot::padded(lines.iter().flat_map(|l| l.points.iter().map(|p| p.1))),
        lines,
        markers: Vec::new(),
        legend: Some(SeriesLabelPosition::UpperLeft),
        log_y: false,
    };
    plot::draw(&area, &panel, 20)?;
    plot::save(&area, &path)?;
    println!("\nwrote {}", path.display());
    Ok(())
}
