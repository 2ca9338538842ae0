//! The cases of a sweep: one row of FMU parameter values per case, from a
//! CSV file (parameter names as headers), a TOML file (`[[case]]` tables) or
//! a grid on the command line. Values stay text until the master types them.

use crate::params::{self, split_assignment, Params};
use anyhow::{bail, Context, Result};
use std::path::Path;

#[derive(Clone, Debug, PartialEq)]
pub struct Cases {
    pub columns: Vec<String>,
    /// rows[k][j]: case k's value of columns[j] ("" leaves it at its default).
    pub rows: Vec<Vec<String>>,
}

impl Cases {
    /// A `.toml` file of `[[case]]` tables, or else a CSV file.
    pub fn read(path: &Path) -> Result<Cases> {
        let cases = if path.extension().is_some_and(|e| e == "toml") { read_toml(path) } else { read_csv(path) };
        let cases = cases.with_context(|| format!("reading cases from {}", path.display()))?;
        if cases.columns.is_empty() || cases.rows.is_empty() {
            bail!("{}: no cases", path.display());
        }
        Ok(cases)
    }

    /// The cartesian product of `NAME=LO:HI:COUNT` (COUNT values from LO to
    /// HI) and `NAME=V1,V2,…` axes; the first axis varies slowest.
    pub fn grid(specs: &[String]) -> Result<Cases> {
        let mut cases = Cases { columns: Vec::new(), rows: vec![Vec::new()] };
        for spec in specs {
            let (name, values) = split_assignment(spec)?;
            let values = axis(&values).with_context(|| format!("--grid {spec}"))?;
            let rows = cases
                .rows
                .iter()
                .flat_map(|row| values.iter().map(move |v| row.iter().cloned().chain([v.clone()]).collect::<Vec<_>>()));
            cases.rows = rows.collect();
            cases.columns.push(name);
        }
        Ok(cases)
    }

    /// Case `k` as parameters, its empty cells left out.
    pub fn params(&self, k: usize) -> Params {
        let pairs = self.columns.iter().zip(&self.rows[k]).filter(|(_, v)| !v.is_empty());
        pairs.map(|(n, v)| (n.clone(), v.clone())).collect()
    }
}

fn axis(text: &str) -> Result<Vec<String>> {
    let parts: Vec<&str> = text.split(':').collect();
    match parts[..] {
        [lo, hi, count] => {
            let (lo, hi): (f64, f64) = (lo.trim().parse()?, hi.trim().parse()?);
            let n: usize = count.trim().parse()?;
            if n == 0 {
                bail!("a grid axis needs at least one value");
            }
            let at = |k: usize| if n == 1 { lo } else { lo + (hi - lo) * k as f64 / (n - 1) as f64 };
            Ok((0..n).map(|k| at(k).to_string()).collect())
        }
        [_] => Ok(text.split(',').map(|v| v.trim().to_string()).collect()),
        _ => bail!("{text:?} is neither LO:HI:COUNT nor a list V1,V2,…"),
    }
}

fn read_csv(path: &Path) -> Result<Cases> {
    from_csv(std::fs::File::open(path)?)
}

impl Cases {
    /// Cases from CSV text, as a `--cases` file is read.
    pub fn parse_csv(text: &[u8]) -> Result<Cases> {
        let cases = from_csv(text)?;
        if cases.columns.is_empty() || cases.rows.is_empty() {
            bail!("no cases");
        }
        Ok(cases)
    }
}

fn from_csv(input: impl std::io::Read) -> Result<Cases> {
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(input);
    let columns: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
    let mut rows = Vec::new();
    for record in reader.records() {
        rows.push(record?.iter().map(str::to_string).collect());
    }
    Ok(Cases { columns, rows })
}

fn read_toml(path: &Path) -> Result<Cases> {
    let table: toml::Table = std::fs::read_to_string(path)?.parse()?;
    let Some(toml::Value::Array(list)) = table.get("case") else {
        bail!("no [[case]] tables");
    };
    let mut cases = Cases { columns: Vec::new(), rows: Vec::new() };
    let mut all = Vec::new();
    for (k, entry) in list.iter().enumerate() {
        let toml::Value::Table(t) = entry else { bail!("case {} is not a table", k + 1) };
        let pairs = params::flatten(t, "").with_context(|| format!("case {}", k + 1))?;
        for (name, _) in &pairs {
            if !cases.columns.contains(name) {
                cases.columns.push(name.clone());
            }
        }
        all.push(pairs);
    }
    for pairs in all {
        let value = |c: &String| pairs.iter().find(|(n, _)| n == c).map_or(String::new(), |(_, v)| v.clone());
        cases.rows.push(cases.columns.iter().map(value).collect());
    }
    Ok(cases)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_is_the_product_of_its_axes() {
        let c = Cases::grid(&["gamma=-0.04:0:3".into(), "rotor.N=4,5".into()]).unwrap();
        assert_eq!(c.columns, ["gamma", "rotor.N"]);
        let rows: Vec<Vec<&str>> = c.rows.iter().map(|r| r.iter().map(String::as_str).collect()).collect();
        assert_eq!(rows, [["-0.04", "4"], ["-0.04", "5"], ["-0.02", "4"], ["-0.02", "5"], ["0", "4"], ["0", "5"]]);
        assert!(Cases::grid(&["gamma=1:2".into()]).is_err());
    }

    #[test]
    fn toml_cases_fill_missing_values_with_empty_cells() {
        let dir = std::env::temp_dir().join(format!("tailboom-cases-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("cases.toml");
        std::fs::write(&path, "[[case]]\ngamma = -0.03\n[[case]]\nzeta = 0.01\n[case.rotor]\nN = 5\n").unwrap();
        let c = Cases::read(&path).unwrap();
        assert_eq!(c.columns, ["gamma", "zeta", "rotor.N"]);
        assert_eq!(
            c.rows,
            [vec!["-0.03".to_string(), String::new(), String::new()], vec![String::new(), "0.01".into(), "5".into()]]
        );
        assert_eq!(c.params(1), [("zeta".to_string(), "0.01".to_string()), ("rotor.N".into(), "5".into())]);
        std::fs::remove_dir_all(dir).ok();
    }
}
