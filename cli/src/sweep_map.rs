//! The resonance map of a sweep: one metric of sweep.csv over two swept
//! parameters, one cell per case, on the grid of their distinct values.

use crate::cases::Cases;
use crate::heatmap::{self, Heatmap};
use anyhow::{bail, Context, Result};
use std::path::Path;

/// Draws `metric` over the parameters `axes` ("X,Y", or the first two
/// numeric columns that vary); Ok(false) when there are not two such axes.
pub fn draw(sweep_csv: &Path, cases: &Cases, axes: Option<&str>, metric: &str, png: &Path) -> Result<bool> {
    let mut reader = csv::Reader::from_path(sweep_csv)?;
    let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
    let rows: Vec<csv::StringRecord> = reader.records().collect::<Result<_, _>>()?;
    let col =
        |name: &str| header.iter().position(|h| h == name).with_context(|| format!("sweep.csv has no column {name:?}"));
    let (x, y) = match axes {
        Some(text) => match text.split_once(',') {
            Some((x, y)) => (col(x.trim())?, col(y.trim())?),
            None => bail!("--map {text:?}: give two parameters as X,Y"),
        },
        None => {
            let varying: Vec<usize> = (0..cases.columns.len()).filter(|&j| distinct(&rows, j).len() > 1).collect();
            match varying[..] {
                [x, y, ..] => (x, y),
                _ => return Ok(false),
            }
        }
    };
    let m = col(metric)?;
    let (xs, ys) = (distinct(&rows, x), distinct(&rows, y));
    let mut values = vec![vec![None; ys.len()]; xs.len()];
    for r in &rows {
        let (Some(i), Some(j)) = (index(&xs, r.get(x)), index(&ys, r.get(y))) else { continue };
        values[i][j] = r.get(m).and_then(|v| v.parse::<f64>().ok());
    }
    let map = Heatmap {
        title: format!("{metric} over {} and {}", header[x], header[y]),
        x_label: header[x].clone(),
        y_label: header[y].clone(),
        x_edges: edges(&xs),
        y_edges: edges(&ys),
        values,
        value_label: format!("{metric} (log scale)"),
        log: true,
    };
    heatmap::draw(&map, png)?;
    Ok(true)
}

/// The distinct numeric values of column `j`, sorted.
fn distinct(rows: &[csv::StringRecord], j: usize) -> Vec<f64> {
    let mut v: Vec<f64> = rows.iter().filter_map(|r| r.get(j)?.parse().ok()).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

fn index(values: &[f64], field: Option<&str>) -> Option<usize> {
    let v: f64 = field?.parse().ok()?;
    values.iter().position(|&u| u == v)
}

/// Cell edges halfway between neighbouring values, half a step out at the ends.
fn edges(v: &[f64]) -> Vec<f64> {
    if v.len() == 1 {
        let pad = v[0].abs().max(1e-9) * 0.05;
        return vec![v[0] - pad, v[0] + pad];
    }
    let mid: Vec<f64> = v.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let first = v[0] - (mid[0] - v[0]);
    let last = v[v.len() - 1] + (v[v.len() - 1] - mid[mid.len() - 1]);
    std::iter::once(first).chain(mid).chain(std::iter::once(last)).collect()
}
