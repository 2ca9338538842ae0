//! Monte Carlo cases for `tailboom sweep --sample N`: each `--dist
//! NAME=normal(MEAN,SD)` or `NAME=uniform(LO,HI)` parameter drawn N times
//! from a seeded ChaCha8 stream, plainly or as a Latin hypercube (`--lhs`:
//! each parameter's N draws fall one in each of N equally likely strata, the
//! strata paired at random across parameters).

use crate::cases::Cases;
use crate::params::split_assignment;
use anyhow::{bail, Context, Result};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::Distribution;
use statrs::distribution::ContinuousCDF;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dist {
    Normal { mean: f64, sd: f64 },
    Uniform { lo: f64, hi: f64 },
}

impl Dist {
    /// `normal(MEAN,SD)` or `uniform(LO,HI)`.
    pub fn parse(text: &str) -> Result<Dist> {
        let text = text.trim();
        let (kind, rest) =
            text.split_once('(').with_context(|| format!("{text:?}: expected normal(MEAN,SD) or uniform(LO,HI)"))?;
        let Some(inner) = rest.trim_end().strip_suffix(')') else { bail!("{text:?}: missing the closing ')'") };
        let numbers: Vec<f64> = inner
            .split(',')
            .map(|v| v.trim().parse::<f64>().with_context(|| format!("{text:?}: {:?} is not a number", v.trim())))
            .collect::<Result<_>>()?;
        let [a, b] = numbers[..] else { bail!("{text:?}: give two numbers, not {}", numbers.len()) };
        if !a.is_finite() || !b.is_finite() {
            bail!("{text:?}: the numbers must be finite");
        }
        match kind.trim() {
            "normal" if b > 0.0 => Ok(Dist::Normal { mean: a, sd: b }),
            "normal" => bail!("{text:?}: the standard deviation must be > 0"),
            "uniform" if a < b => Ok(Dist::Uniform { lo: a, hi: b }),
            "uniform" => bail!("{text:?}: uniform(LO,HI) needs LO < HI"),
            other => bail!("{text:?}: unknown distribution {other:?} (normal or uniform)"),
        }
    }

    /// A plain random draw.
    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        match *self {
            Dist::Normal { mean, sd } => rand_distr::Normal::new(mean, sd).expect("checked in parse").sample(rng),
            Dist::Uniform { lo, hi } => rand_distr::Uniform::new(lo, hi).expect("checked in parse").sample(rng),
        }
    }

    /// The value at cumulative probability `u` in (0, 1).
    fn quantile(&self, u: f64) -> f64 {
        match *self {
            Dist::Normal { mean, sd } => {
                statrs::distribution::Normal::new(mean, sd).expect("checked in parse").inverse_cdf(u)
            }
            Dist::Uniform { lo, hi } => lo + (hi - lo) * u,
        }
    }
}

/// What `--sample`, `--dist`, `--lhs` and `--seed` ask for.
pub struct Sampling<'a> {
    pub count: usize,
    pub dists: &'a [String],
    pub lhs: bool,
    pub seed: u64,
}

/// N cases with one column per `--dist`, in the order given. The same
/// options give the same cases, value for value.
pub fn cases(s: &Sampling) -> Result<Cases> {
    if s.count == 0 {
        bail!("--sample 0: draw at least one case");
    }
    if s.dists.is_empty() {
        bail!("--sample needs at least one --dist NAME=normal(MEAN,SD) or NAME=uniform(LO,HI)");
    }
    let mut columns = Vec::new();
    let mut dists = Vec::new();
    for spec in s.dists {
        let (name, text) = split_assignment(spec).with_context(|| format!("--dist {spec}"))?;
        if columns.contains(&name) {
            bail!("--dist {spec}: {name} has a distribution already");
        }
        dists.push(Dist::parse(&text).with_context(|| format!("--dist {spec}"))?);
        columns.push(name);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let n = s.count;
    let mut rows = vec![Vec::with_capacity(dists.len()); n];
    for dist in &dists {
        let values: Vec<f64> = if s.lhs {
            let mut strata: Vec<usize> = (0..n).collect();
            strata.shuffle(&mut rng);
            strata
                .iter()
                .map(|&k| {
                    // (k + U) / N in the open interval: U in [0, 1), nudged off 0
                    let u = (k as f64 + rng.random::<f64>()) / n as f64;
                    dist.quantile(u.max(f64::MIN_POSITIVE))
                })
                .collect()
        } else {
            (0..n).map(|_| dist.draw(&mut rng)).collect()
        };
        for (row, v) in rows.iter_mut().zip(values) {
            row.push(v.to_string());
        }
    }
    Ok(Cases { columns, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(count: usize, lhs: bool, seed: u64) -> Cases {
        let dists = ["zeta=uniform(0.001,0.003)".to_string(), "gamma=normal(-0.03,0.002)".into()];
        cases(&Sampling { count, dists: &dists, lhs, seed }).unwrap()
    }

    fn column(c: &Cases, j: usize) -> Vec<f64> {
        c.rows.iter().map(|r| r[j].parse().unwrap()).collect()
    }

    #[test]
    fn the_same_seed_gives_the_same_cases() {
        assert_eq!(sample(50, false, 7), sample(50, false, 7));
        assert_eq!(sample(50, true, 7), sample(50, true, 7));
        assert_ne!(sample(50, false, 7), sample(50, false, 8));
        assert_ne!(sample(50, false, 7), sample(50, true, 7));
        assert_eq!(sample(3, false, 7).columns, ["zeta", "gamma"]);
    }

    #[test]
    fn draws_follow_their_distributions() {
        let c = sample(4000, false, 1);
        let zeta = column(&c, 0);
        assert!(zeta.iter().all(|&z| (0.001..0.003).contains(&z)));
        let gamma = column(&c, 1);
        let mean = gamma.iter().sum::<f64>() / 4000.0;
        let sd = (gamma.iter().map(|g| (g - mean).powi(2)).sum::<f64>() / 3999.0).sqrt();
        assert!((mean + 0.03).abs() < 4.0 * 0.002 / 4000f64.sqrt(), "{mean}");
        assert!((sd / 0.002 - 1.0).abs() < 0.05, "{sd}");
    }

    #[test]
    fn a_latin_hypercube_has_one_draw_in_each_stratum() {
        let n = 20;
        let c = sample(n, true, 3);
        let mut strata: Vec<usize> = column(&c, 0).iter().map(|z| ((z - 0.001) / 0.002 * n as f64) as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>());
        let normal = statrs::distribution::Normal::new(-0.03, 0.002).unwrap();
        let mut strata: Vec<usize> = column(&c, 1).iter().map(|&g| (normal.cdf(g) * n as f64) as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>());
    }

    #[test]
    fn malformed_distributions_are_refused() {
        for bad in [
            "normal(1)",
            "normal(0,-1)",
            "normal(0,0)",
            "uniform(2,1)",
            "gauss(0,1)",
            "normal(0,1",
            "normal(a,1)",
            "normal 0 1",
        ] {
            assert!(Dist::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(Dist::parse(" uniform( -1 , 2 ) ").unwrap(), Dist::Uniform { lo: -1.0, hi: 2.0 });
        let dup = ["zeta=uniform(0,1)".to_string(), "zeta=normal(0,1)".into()];
        assert!(cases(&Sampling { count: 3, dists: &dup, lhs: false, seed: 0 }).is_err());
        assert!(cases(&Sampling { count: 0, dists: &dup[..1], lhs: false, seed: 0 }).is_err());
        assert!(cases(&Sampling { count: 3, dists: &[], lhs: false, seed: 0 }).is_err());
        assert!(cases(&Sampling { count: 3, dists: &["zeta".into()], lhs: false, seed: 0 }).is_err());
    }
}
