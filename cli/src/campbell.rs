//! `tailboom campbell`: where the rotor's excitation orders (1/rev, N/rev,
//! 2N/rev) meet the boom's natural frequencies, against rotor frequency or γ.

use crate::beam::{configured, crossings, roots_name, section};
use crate::paper::VARIANT_GAMMA;
use crate::params::ParamArgs;
use crate::plot::{self, Band, Line, Panel, SeriesLabelPosition, PALETTE};
use crate::{BeamArgs, OutArgs};
use anyhow::{anyhow, bail, Result};
use clap::{Args, ValueEnum};
use plotters::style::RGBColor;
use std::cell::RefCell;
use std::collections::HashMap;
use tailboom::physics::boom::PLACEMENT_MARGIN;
use tailboom::{Boom, BoomConfig, Plane, RotorLoad, MAX_MODES};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Versus {
    /// x axis: main-rotor frequency [Hz], at the boom of --variant/--gamma
    Rotor,
    /// x axis: γ, at the rotor frequency --rotor-f
    Gamma,
}

#[derive(Args, Debug)]
pub struct CampbellArgs {
    /// What to plot the natural frequencies against
    #[arg(long, value_enum, default_value_t = Versus::Rotor)]
    versus: Versus,
    #[command(flatten)]
    beam: BeamArgs,
    /// Modes shown, 1…10
    #[arg(long, default_value_t = 4)]
    modes: usize,
    /// Number of blades N
    #[arg(long, default_value_t = RotorLoad::default().blades)]
    blades: u32,
    /// Rotor frequency range [Hz] for --versus rotor
    #[arg(long, default_value_t = 3.0)]
    f_min: f64,
    #[arg(long, default_value_t = 9.0)]
    f_max: f64,
    /// Rotor frequency [Hz] for --versus gamma
    #[arg(long, default_value_t = RotorLoad::default().frequency)]
    rotor_f: f64,
    /// γ range for --versus gamma
    #[arg(long, default_value_t = -0.25, allow_negative_numbers = true)]
    gamma_min: f64,
    #[arg(long, default_value_t = 0.25, allow_negative_numbers = true)]
    gamma_max: f64,
    /// A periodic load file (docs/loads-file.md): mark the orders it contains (harmonics above 1e-6 of its
    /// largest); it turns the built-in rotor load's, eq. (2)'s, 1/rev, N/rev and 2N/rev off unless --rotor
    #[arg(long, value_name = "CSV")]
    loads: Option<std::path::PathBuf>,
    #[command(flatten)]
    period: crate::loads::PeriodArgs,
    /// Keep the built-in rotor load's orders, eq. (2)'s, beside the load file's
    #[arg(long)]
    rotor: bool,
    /// The real boom's parameters, e.g. --set taper=true --set mass[1].m=30
    #[command(flatten)]
    params: ParamArgs,
    #[command(flatten)]
    out: OutArgs,
}

/// Natural frequencies of the boom at each γ, each plane's, computed once
/// per γ (the numerical modes take milliseconds, and bisection asks many times).
struct Spectra {
    base: BoomConfig,
    memo: RefCell<HashMap<u64, [Vec<f64>; 3]>>,
}

impl Spectra {
    fn at(&self, gamma: f64) -> [Vec<f64>; 3] {
        let mut memo = self.memo.borrow_mut();
        memo.entry(gamma.to_bits())
            .or_insert_with(|| {
                let mut config = BoomConfig { modes: MAX_MODES, torsion_modes: MAX_MODES, ..self.base.clone() };
                config.geometry.gamma = gamma;
                let boom = Boom::new(config);
                Plane::ALL
                    .map(|p| boom.as_ref().map_or_else(|_| vec![f64::NAN; MAX_MODES], |b| b.side(p).spectrum.clone()))
            })
            .clone()
    }
}

/// A natural frequency followed across the x axis: the n-th mode counted in a plane.
struct Curve {
    plane: Plane,
    n: usize,
    name: String,
}

/// The vertical modes; with masses off the axis, the modes they couple too,
/// each named as the FMU names its frequency, with its energy shares.
fn curves(boom: &Boom, modes: usize) -> Vec<Curve> {
    let coupled: Vec<Plane> =
        boom.families.iter().filter(|b| b.sides.len() > 1).flat_map(|b| b.sides.iter().map(|s| s.plane)).collect();
    let mut curves: Vec<Curve> =
        (1..=modes).map(|n| Curve { plane: Plane::Vertical, n, name: format!("f{n}") }).collect();
    for plane in [Plane::Lateral, Plane::Torsion].into_iter().filter(|p| coupled.contains(p)) {
        let prefix = if plane == Plane::Lateral { "f_lat" } else { "f_tor" };
        for (n, mode) in boom.modes(plane).iter().enumerate().take(modes) {
            let name = format!("{prefix}{} ({})", n + 1, tailboom::fmi::readout::shares(mode));
            curves.push(Curve { plane, n: n + 1, name });
        }
    }
    if coupled.contains(&Plane::Vertical) {
        for (curve, mode) in curves.iter_mut().zip(boom.modes(Plane::Vertical)) {
            curve.name = format!("{} ({})", curve.name, tailboom::fmi::readout::shares(mode));
        }
    }
    curves
}

/// An excitation order: `multiple` × the rotor frequency, drawn dashed.
struct Order {
    multiple: f64,
    name: String,
    color: RGBColor,
}

/// The orders per revolution a load file contains: each harmonic (h ≥ 1) whose
/// amplitude on any axis and station exceeds 1e-6 of the largest harmonic's.
fn file_orders(path: &std::path::Path, period: &crate::loads::PeriodArgs, blades: u32) -> Result<Vec<Order>> {
    use tailboom::loads::fourier::Spectrum;
    let table = period.read(path)?;
    let per_rev = table.blades().unwrap_or(1);
    if table.blades().is_some_and(|b| b != blades) {
        bail!("--loads {}: a blade passage of {per_rev} blades, and --blades {blades}", path.display());
    }
    let spectrum = Spectrum::new(&table, 0);
    let amplitude = |h: usize| spectrum.axes.iter().fold(0.0_f64, |m, a| m.max(a.amplitude(h)));
    let largest = (1..=spectrum.kept).map(amplitude).fold(0.0_f64, f64::max);
    let shades = [RGBColor(40, 40, 40), PALETTE[4], PALETTE[5]];
    let orders: Vec<Order> = (1..=spectrum.kept)
        .filter(|&h| amplitude(h) > 1e-6 * largest)
        .enumerate()
        .map(|(k, h)| {
            let m = h as u32 * per_rev;
            Order { multiple: f64::from(m), name: format!("{m}/rev (the file)"), color: shades[k % shades.len()] }
        })
        .collect();
    if orders.is_empty() {
        bail!("--loads {}: no harmonic beyond the mean", path.display());
    }
    Ok(orders)
}

/// The built-in rotor load's orders for `n` blades: 1/rev, N/rev and 2N/rev.
fn rotor_orders(n: u32) -> [Order; 3] {
    [
        Order { multiple: 1.0, name: "1/rev".into(), color: RGBColor(40, 40, 40) },
        Order { multiple: f64::from(n), name: format!("N/rev ({n}/rev)"), color: PALETTE[4] },
        Order { multiple: f64::from(2 * n), name: format!("2N/rev ({}/rev)", 2 * n), color: PALETTE[5] },
    ]
}

pub fn run(args: &CampbellArgs) -> Result<()> {
    if !(1..=MAX_MODES).contains(&args.modes) {
        bail!("--modes {}: 1…{MAX_MODES}", args.modes);
    }
    let n = args.blades;
    args.period.parameter(args.loads.as_deref())?;
    let mut orders = match &args.loads {
        Some(path) => file_orders(path, &args.period, n)?,
        None => Vec::new(),
    };
    if crate::loads::builtin_rotor_load(args.rotor, args.loads.is_some()) {
        orders.extend(rotor_orders(n));
    }
    let base = configured(&args.beam, &args.params.resolve()?)?;
    let boom = Boom::new(BoomConfig { modes: MAX_MODES, torsion_modes: MAX_MODES, ..base.clone() })
        .map_err(|e| anyhow!("{e}"))?;
    let curves = curves(&boom, args.modes);
    let roots = base.roots;
    let spectra = Spectra { base, memo: RefCell::new(HashMap::new()) };
    let (x_range, x_label) = match args.versus {
        Versus::Rotor => ((args.f_min, args.f_max), "rotor frequency [Hz]"),
        Versus::Gamma => ((args.gamma_min, args.gamma_max), "γ (equivalent-diameter parameter) [–]"),
    };
    if x_range.0.is_nan() || x_range.1.is_nan() || x_range.0 >= x_range.1 {
        bail!("empty range {} … {}", x_range.0, x_range.1);
    }
    let gamma = args.beam.gamma()?;
    section(gamma)?;
    section(x_range.0)?;
    // f_n and the excitation k·f_rotor as functions of the x axis.
    let f_mode = |curve: &Curve, x: f64| -> f64 {
        let g = if args.versus == Versus::Gamma { x } else { gamma };
        spectra.at(g)[curve.plane as usize][curve.n - 1]
    };
    let f_order = |o: &Order, x: f64| o.multiple * if args.versus == Versus::Rotor { x } else { args.rotor_f };

    let boom = if spectra.base.structure.is_uniform_clamped() { "" } else { "real boom, " };
    let setting = match (&spectra.base.model, args.versus) {
        // a file's boom has no γ and no roots of its own
        (Some(model), Versus::Rotor) => format!("modal model file {:?} ({})", model.file.name, model.file.source),
        (Some(_), Versus::Gamma) => bail!("--versus gamma: a modal model file's boom has no γ"),
        (None, Versus::Rotor) => format!("{boom}{}, {}", args.beam.label()?, roots_name(roots)),
        (None, Versus::Gamma) => format!("{boom}rotor {} Hz, {}", args.rotor_f, roots_name(roots)),
    };
    println!("Campbell diagram, {setting}: crossings k·f_rotor = f_n (bisection)");
    println!("  orders: {}", orders.iter().map(|o| o.name.as_str()).collect::<Vec<_>>().join(", "));
    let mut markers = Vec::new();
    for o in &orders {
        for curve in &curves {
            for x in crossings(x_range.0, x_range.1, |x| f_order(o, x) - f_mode(curve, x)) {
                let f = f_mode(curve, x);
                markers.push((x, f));
                let mode = &curve.name;
                match args.versus {
                    Versus::Rotor => println!("  {:<14} = {mode} = {f:8.3} Hz at rotor frequency {x:.4} Hz", o.name),
                    Versus::Gamma => {
                        let d = section(x)?.diameter;
                        let near = VARIANT_GAMMA.iter().position(|&g| (g - x).abs() < 2e-3);
                        let note =
                            near.map_or(String::new(), |i| format!("  ← variant {} (γ = {})", i + 1, VARIANT_GAMMA[i]));
                        println!("  {:<14} = {mode} = {f:8.3} Hz at γ = {x:.5} (D = {d:.4} m){note}", o.name);
                    }
                }
            }
        }
    }
    if markers.is_empty() {
        println!("  none in {} … {}", x_range.0, x_range.1);
    }

    let xs: Vec<f64> = (0..=200).map(|i| x_range.0 + (x_range.1 - x_range.0) * i as f64 / 200.0).collect();
    let mut lines: Vec<Line> = curves
        .iter()
        .enumerate()
        .map(|(k, curve)| Line {
            label: curve.name.clone(),
            points: xs.iter().map(|&x| (x, f_mode(curve, x))).collect(),
            color: PALETTE[[0, 1, 2, 3, 6, 7, 8, 9][k % 8]], // 4 and 5 are the orders'
            dashed: false,
        })
        .collect();
    lines.extend(orders.iter().map(|o| Line {
        label: o.name.clone(),
        points: xs.iter().map(|&x| (x, f_order(o, x))).collect(),
        color: o.color,
        dashed: true,
    }));
    let (lo, hi) = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .fold((f64::INFINITY, 0.0_f64), |(l, h), f| (l.min(f), h.max(f)));
    // headroom above for the legend (a third of the log height)
    let y = 0.8 * lo..hi * (hi / lo).powf(0.4);
    let operating = RotorLoad::default().frequency;
    if args.versus == Versus::Rotor && (x_range.0..=x_range.1).contains(&operating) {
        lines.push(Line {
            label: format!("paper's rotor, {operating} Hz"),
            points: vec![(operating, y.start), (operating, y.end)],
            color: RGBColor(170, 170, 170),
            dashed: false,
        });
    }
    std::fs::create_dir_all(&args.out.out)?;
    let path = args.out.out.join("campbell.png");
    let area = plot::canvas(&path, (1300, 900))?;
    let panel = Panel {
        title: format!("Campbell diagram: boom natural frequencies and rotor orders ({setting})"),
        x_label: x_label.into(),
        y_label: "frequency [Hz] (log scale)".into(),
        x: x_range.0..x_range.1,
        y,
        lines,
        markers,
        legend: Some(SeriesLabelPosition::UpperLeft),
        log_y: true,
    };
    // ±10 % of each order: where a natural frequency should not sit.
    let bands: Vec<Band> = orders
        .iter()
        .map(|o| {
            let edge = |k: f64| xs.iter().map(|&x| (x, k * f_order(o, x))).collect();
            Band { lower: edge(1.0 - PLACEMENT_MARGIN), upper: edge(1.0 + PLACEMENT_MARGIN), color: o.color }
        })
        .collect();
    plot::draw_banded(&area, &panel, 20, &bands)?;
    plot::save(&area, &path)?;
    println!("wrote {}", path.display());
    Ok(())
}
