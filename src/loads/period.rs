//! The period of a load file's table: what its header's `# period = …`
//! says or what `loads.period` says (the two must agree where both speak),
//! and the grid of azimuths that must close on it.

use super::table::{refuse, Column, Samples, Table, TableError, GRID_TOLERANCE};
use crate::error::ParamError;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// What one period of the table is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Period {
    /// One turn of the main rotor: ψ over 2π.
    Revolution,
    /// One blade passage: ψ over 2π/N, the period of eq. (2).
    BladePassage,
}

/// The parameter that gives a file its period.
pub const PARAMETER: &str = "loads.period";

impl Period {
    pub const ALL: [Period; 2] = [Period::Revolution, Period::BladePassage];

    /// As a command line writes it: `revolution`, `blade-passage`.
    pub fn slug(self) -> &'static str {
        match self {
            Period::Revolution => "revolution",
            Period::BladePassage => "blade-passage",
        }
    }

    /// The period a command line's `slug` names.
    pub fn from_slug(slug: &str) -> Option<Period> {
        Period::ALL.into_iter().find(|p| p.slug() == slug)
    }

    /// As a file's header writes it.
    pub fn name(self) -> &'static str {
        match self {
            Period::Revolution => "revolution",
            Period::BladePassage => "blade passage",
        }
    }

    /// Its `loads.period` code: 1 one revolution, 2 one blade passage.
    pub fn code(self) -> i32 {
        match self {
            Period::Revolution => 1,
            Period::BladePassage => 2,
        }
    }

    /// The period `loads.period` = `code` gives: None for 0, as the file's header says.
    pub fn from_code(code: i32) -> Result<Option<Period>, ParamError> {
        if code == 0 {
            return Ok(None);
        }
        let why = "must be 0 (as the load file's header says), 1 (one revolution) or 2 (one blade passage)";
        let period = Period::ALL.into_iter().find(|p| p.code() == code);
        period.map(Some).ok_or_else(|| ParamError::new(PARAMETER, code.into(), why))
    }
}

impl Samples {
    /// The table of these samples over the period `given` (`loads.period`;
    /// None: the header's). A header naming another period than `given`,
    /// or neither naming one, is refused; so is a grid that does not close
    /// on the period.
    pub fn with_period(&self, given: Option<Period>) -> Result<Table, TableError> {
        let period = match (given, self.header_period) {
            (Some(p), Some((q, line))) if p != q => {
                let why = format!(
                    "period = {}, and {PARAMETER} = {} (one {}): the file and the parameter disagree",
                    q.name(),
                    p.code(),
                    p.name()
                );
                return refuse(line, why);
            }
            (Some(p), _) | (None, Some((p, _))) => p,
            (None, None) => {
                return refuse(
                    0,
                    format!(
                        "no period: add a line `# period = revolution` or `# period = blade passage`, or set \
                         {PARAMETER} (1 one revolution, 2 one blade passage; it is 0, as the header says)"
                    ),
                )
            }
        };
        // A grid that fails the period the parameter gave says so: the file alone may be right.
        let (azimuths, span) = self.closing(period).map_err(|mut e| {
            if let Some(p) = given {
                e.message += &format!(" (the period {PARAMETER} = {} gives)", p.code());
            }
            e
        })?;
        let j = self.stations.len();
        let columns = self.columns.iter().map(|c| Column {
            axis: c.axis,
            coefficient: c.coefficient,
            values: c.values[..azimuths * j].to_vec(),
        });
        Ok(Table {
            period,
            first_azimuth: self.blocks[0].1,
            azimuths,
            span,
            stations: self.stations.clone(),
            station_lines: self.station_lines.clone(),
            columns: columns.collect(),
        })
    }

    /// The count M of azimuths that cover one `period` and the period's
    /// span in ψ; a closing azimuth at ψ₀ + period must repeat the first.
    pub(super) fn closing(&self, period: Period) -> Result<(usize, f64), TableError> {
        let (blocks, step) = (&self.blocks, self.step);
        let m = blocks.len();
        let span = |count: usize| count as f64 * step;
        let fits = |p: f64, count: usize| (span(count) - p).abs() <= GRID_TOLERANCE * step * count as f64;
        let (n, last) = blocks[m - 1];
        // The period in ψ is 2π or 2π/N: the file's grid tells N for a blade passage only through the span.
        let whole = match period {
            Period::Revolution => TAU,
            // Any whole fraction 2π/N, N = 1…16, that the grid covers.
            Period::BladePassage => match (1..=16).map(|n| TAU / n as f64).find(|&p| fits(p, m) || fits(p, m - 1)) {
                Some(p) => p,
                None => {
                    let why = format!(
                        "azimuth = {} deg: the grid closes on no blade passage 360/N deg, N = 1…16",
                        last.to_degrees()
                    );
                    return refuse(n, why);
                }
            },
        };
        if fits(whole, m) {
            return Ok((m, whole));
        }
        if !fits(whole, m - 1) {
            let psi0 = blocks[0].1;
            let why = format!(
                "azimuth = {} deg: the grid of {m} azimuths, {} deg apart, ends at {} deg, not at one period ({} deg) \
                 from {} deg: it is incomplete or does not close",
                last.to_degrees(),
                step.to_degrees(),
                (psi0 + span(m)).to_degrees(),
                whole.to_degrees(),
                psi0.to_degrees()
            );
            return refuse(n, why);
        }
        self.check_closing(m - 1)?;
        Ok((m - 1, whole))
    }

    /// The closing azimuth, the `m`-th and last, repeats the first one's values.
    fn check_closing(&self, m: usize) -> Result<(), TableError> {
        let j = self.stations.len();
        for column in &self.columns {
            let scale = column.values[..m * j].iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            for (i, (&first, &closing)) in column.values[..j].iter().zip(&column.values[m * j..]).enumerate() {
                if (closing - first).abs() > 1e-9 * scale {
                    let (load, coefficient) = column.axis.names();
                    let name = if column.coefficient { coefficient } else { load };
                    let why = format!(
                        "{name} = {closing} at the closing azimuth, {first} at the first: the period does not close"
                    );
                    return refuse(self.last_lines[i], why);
                }
            }
        }
        Ok(())
    }
}
