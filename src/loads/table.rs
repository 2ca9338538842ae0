//! A periodic load file (`docs/loads-file.md`): one period of the boom's
//! sectional loads, in long form, one row per (azimuth, station), as a CFD
//! post-processor exports them. Parsed and checked here as [`Samples`];
//! once its period is known (its header's, or `loads.period`'s:
//! `period.rs`) a [`Table`]. Every refusal names the line and the value.

use std::f64::consts::TAU;

pub use super::period::Period;

/// The axis a column loads, in the boom's axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Axis {
    /// Vertical force per length q_z [N/m].
    Vertical,
    /// Lateral force per length q_y [N/m].
    Lateral,
    /// Torque per length about the boom's axis t_x [N·m/m].
    Torsion,
}

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::Vertical, Axis::Lateral, Axis::Torsion];

    /// Its column's name in N/m (N·m/m), and as a coefficient.
    pub fn names(self) -> (&'static str, &'static str) {
        match self {
            Axis::Vertical => ("q_z", "c_z"),
            Axis::Lateral => ("q_y", "c_y"),
            Axis::Torsion => ("t_x", "c_t"),
        }
    }
}

/// One load column: its values at every (azimuth, station), azimuth by
/// azimuth, in N/m or N·m/m, or as the paper's coefficient.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub axis: Axis,
    /// Given as a coefficient: q = q∞ S_F c / L (a force), t = q∞ S_F c (a torque).
    pub coefficient: bool,
    /// `values[k * stations + j]` at azimuth k and station j.
    pub values: Vec<f64>,
}

/// A checked load table.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub period: Period,
    /// The first azimuth ψ₀ [rad]; the others are ψ₀ + k·period/M.
    pub first_azimuth: f64,
    /// M, the azimuths of one period (a closing row, at ψ₀ + period, dropped).
    pub azimuths: usize,
    /// The period in ψ [rad]: 2π, or 2π/N for a blade passage of N blades.
    pub span: f64,
    /// Stations x [m], increasing, one repeated once where the load jumps,
    /// and the line of each's first row.
    pub stations: Vec<f64>,
    pub station_lines: Vec<usize>,
    pub columns: Vec<Column>,
}

/// A load file's rows, parsed and checked but for the period they cover:
/// the azimuths evenly spaced, every azimuth with the same stations.
/// [`Samples::with_period`] checks that they close on one period and makes the [`Table`].
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    /// The period the file's `# period = …` line names, and that line (None: the file names none).
    pub header_period: Option<(Period, usize)>,
    /// Each azimuth: the line of its first row and ψ [rad]; a closing one at ψ₀ + period included.
    pub(super) blocks: Vec<(usize, f64)>,
    /// The azimuths' step [rad].
    pub(super) step: f64,
    pub(super) stations: Vec<f64>,
    pub(super) station_lines: Vec<usize>,
    /// The lines of the last azimuth's rows, which may close the period.
    pub(super) last_lines: Vec<usize>,
    /// The load columns at every azimuth, a closing one included.
    pub(super) columns: Vec<Column>,
}

/// A refusal: the line (1-based, 0 for the file as a whole) and what is wrong there.
#[derive(Clone, Debug, PartialEq)]
pub struct TableError {
    pub line: usize,
    pub message: String,
}

impl std::fmt::Display for TableError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            0 => write!(f, "{}", self.message),
            n => write!(f, "line {n}: {}", self.message),
        }
    }
}

pub(super) fn refuse<T>(line: usize, message: impl Into<String>) -> Result<T, TableError> {
    Err(TableError { line, message: message.into() })
}

/// A column of the header: what it holds and the factor to SI.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Field {
    Azimuth(f64),
    Station(f64),
    Load(Axis, bool, f64),
}

/// More than any sectional load table needs (a million rows of five
/// numbers is 60 MB): no name makes a reader read without end.
pub const MAX_BYTES: u64 = 64 << 20;

/// The table in the regular file at `path`, checked, its period `period`
/// (None: as its header says); the error names the path and, for a bad
/// file, the line and the value. A directory, a device or a FIFO, or a
/// file over [`MAX_BYTES`], is refused unread.
pub fn read(path: &std::path::Path, period: Option<Period>) -> Result<Table, String> {
    let at = path.display();
    let meta = std::fs::metadata(path).map_err(|e| format!("{at}: {e}"))?;
    if !meta.is_file() {
        return Err(format!("{at}: not a regular file"));
    }
    if meta.len() > MAX_BYTES {
        return Err(format!("{at}: {} bytes, more than a load file holds ({MAX_BYTES})", meta.len()));
    }
    let text = std::fs::read_to_string(path).map_err(|e| format!("{at}: {e}"))?;
    Samples::parse(&text).and_then(|s| s.with_period(period)).map_err(|e| format!("{at}: {e}"))
}

/// The relative tolerance of an even azimuth grid, of its step: a CFD
/// export prints six or more digits.
pub(super) const GRID_TOLERANCE: f64 = 1e-6;

impl Samples {
    /// The rows in `text`, checked; a file whose header names its period is
    /// checked whole (its grid closes on that period).
    pub fn parse(text: &str) -> Result<Samples, TableError> {
        let mut period = None;
        let mut header: Option<(usize, Vec<Field>)> = None;
        let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let (n, line) = (i + 1, raw.trim());
            if line.is_empty() {
                continue;
            }
            if let Some(comment) = line.strip_prefix('#') {
                if let Some(p) = key_value(n, comment)? {
                    if period.replace((p, n)).is_some() {
                        return refuse(n, "period given twice");
                    }
                }
                continue;
            }
            match &header {
                None => header = Some((n, parse_header(n, line)?)),
                Some((_, fields)) => rows.push((n, parse_row(n, line, fields)?)),
            }
        }
        let Some((header_line, fields)) = header else { return refuse(0, "no header line (azimuth, x, loads)") };
        let samples = Samples::from_rows(period, header_line, &fields, rows)?;
        if let Some((period, _)) = samples.header_period {
            samples.closing(period)?;
        }
        Ok(samples)
    }

    fn from_rows(
        header_period: Option<(Period, usize)>,
        header_line: usize,
        fields: &[Field],
        rows: Vec<(usize, Vec<f64>)>,
    ) -> Result<Samples, TableError> {
        let at = |f: fn(&Field) -> bool| fields.iter().position(f);
        let azimuth = at(|f| matches!(f, Field::Azimuth(_)));
        let station = at(|f| matches!(f, Field::Station(_)));
        let (Some(a), Some(s)) = (azimuth, station) else {
            let missing = if azimuth.is_none() { "azimuth [deg]" } else { "x [m]" };
            return refuse(header_line, format!("no column {missing}"));
        };
        let loads: Vec<(usize, Axis, bool)> = fields
            .iter()
            .enumerate()
            .filter_map(|(i, f)| match f {
                Field::Load(axis, c, _) => Some((i, *axis, *c)),
                _ => None,
            })
            .collect();
        if loads.is_empty() {
            return refuse(header_line, "no load column (q_z, q_y, t_x or c_z, c_y, c_t)");
        }
        if rows.is_empty() {
            return refuse(0, "no rows");
        }
        // Rows azimuth by azimuth, each block's stations increasing and the first block's.
        let mut blocks: Vec<(usize, f64)> = Vec::new();
        let mut stations: Vec<f64> = Vec::new();
        let mut station_lines = Vec::new();
        let mut index = 0;
        for (n, row) in &rows {
            let (psi, x) = (row[a], row[s]);
            if blocks.last().is_none_or(|&(_, last)| psi != last) {
                if let Some(&(_, last)) = blocks.last() {
                    if psi < last {
                        let (psi, last) = (psi.to_degrees(), last.to_degrees());
                        return refuse(
                            *n,
                            format!("azimuth = {psi} deg after {last} deg: rows go azimuth by azimuth, increasing"),
                        );
                    }
                    if index != stations.len() {
                        let last = last.to_degrees();
                        return refuse(*n, format!("azimuth {last} deg has {index} stations, not {}", stations.len()));
                    }
                }
                blocks.push((*n, psi));
                index = 0;
            }
            if blocks.len() == 1 {
                // A station may repeat once: the load jumps there.
                let twice = stations.len() >= 2 && stations[stations.len() - 2] == x;
                if stations.last().is_some_and(|&last| !(x >= last) || twice) {
                    let last = stations.last().expect("checked");
                    let why = if twice {
                        "a third time: a station repeats once, for a jump"
                    } else {
                        "stations must increase"
                    };
                    return refuse(*n, format!("x = {x} m after {last} m: {why}"));
                }
                stations.push(x);
                station_lines.push(*n);
            } else if stations.get(index) != Some(&x) {
                let want = stations.get(index).map_or("none".to_string(), |x| format!("{x} m"));
                return refuse(
                    *n,
                    format!("x = {x} m where the first azimuth has {want}: each azimuth needs the same stations"),
                );
            }
            index += 1;
        }
        if index != stations.len() {
            let (n, last) = blocks.last().expect("rows exist");
            let last = last.to_degrees();
            return refuse(*n, format!("azimuth {last} deg has {index} stations, not {}", stations.len()));
        }
        let step = even(&blocks)?;
        let last_lines = rows[rows.len() - stations.len()..].iter().map(|(n, _)| *n).collect();
        let columns = loads
            .iter()
            .map(|&(i, axis, coefficient)| Column {
                axis,
                coefficient,
                values: rows.iter().map(|(_, r)| r[i]).collect(),
            })
            .collect();
        Ok(Samples { header_period, blocks, step, stations, station_lines, last_lines, columns })
    }
}

impl Table {
    /// The table in `text`, checked, its period as its header says.
    pub fn parse(text: &str) -> Result<Table, TableError> {
        Samples::parse(text)?.with_period(None)
    }

    /// What the table covers, as the FMU's log and the CLI say it: "36
    /// azimuths over one revolution, 14 stations on [0, 4] m".
    pub fn extent(&self) -> String {
        let period = match self.blades() {
            None => "one revolution".to_string(),
            Some(n) => format!("one blade passage of {n} blades"),
        };
        let ends = |x: Option<&f64>| x.copied().unwrap_or(f64::NAN);
        let (first, last) = (ends(self.stations.first()), ends(self.stations.last()));
        format!("{} azimuths over {period}, {} stations on [{first}, {last}] m", self.azimuths, self.stations.len())
    }

    /// The blade count a blade-passage table was written for, from its span.
    pub fn blades(&self) -> Option<u32> {
        (self.period == Period::BladePassage).then(|| (TAU / self.span).round() as u32)
    }

    /// Checks a blade-passage table against the rotor's blade count N.
    pub fn check_blades(&self, blades: u32) -> Result<(), TableError> {
        match self.blades() {
            Some(n) if n != blades => refuse(
                0,
                format!(
                    "a blade passage of {} deg is one of {n} blades, and rotor.N = {blades}",
                    self.span.to_degrees()
                ),
            ),
            _ => Ok(()),
        }
    }

    /// Checks the stations against the boom's length L [m].
    pub fn check_length(&self, length: f64) -> Result<(), TableError> {
        // a station written to the digits of L may be a rounding past it
        let slack = 1e-9 * length;
        for (&x, &line) in self.stations.iter().zip(&self.station_lines) {
            if !(x >= 0.0 && x <= length + slack) {
                return refuse(line, format!("x = {x} m is outside the boom, [0, L = {length} m]"));
            }
        }
        Ok(())
    }
}

/// The step of evenly spaced azimuths, at least two.
fn even(blocks: &[(usize, f64)]) -> Result<f64, TableError> {
    let psi0 = blocks[0].1;
    if blocks.len() < 2 {
        return refuse(blocks[0].0, "one azimuth: a period needs at least two");
    }
    let step = blocks[1].1 - blocks[0].1;
    for (k, &(n, psi)) in blocks.iter().enumerate() {
        let want = psi0 + k as f64 * step;
        if (psi - want).abs() > GRID_TOLERANCE * step {
            return refuse(
                n,
                format!(
                    "azimuth = {} deg, {} deg expected: the azimuths are unevenly spaced",
                    psi.to_degrees(),
                    want.to_degrees()
                ),
            );
        }
    }
    Ok(step)
}

/// The characters of a file's text a refusal quotes at most: a hostile
/// file's one line may be megabytes long, and the refusal goes to a log.
const SHOWN: usize = 60;

/// `text` quoted for a refusal, its first [`SHOWN`] characters if longer.
fn shown(text: &str) -> String {
    let (head, rest) = cut(text);
    format!("{head:?}{rest}")
}

/// `text` as [`shown`], unquoted.
fn plain(text: &str) -> String {
    let (head, rest) = cut(text);
    format!("{head}{rest}")
}

/// `text`'s first [`SHOWN`] characters, and what says how long it was if longer.
fn cut(text: &str) -> (&str, String) {
    match text.char_indices().nth(SHOWN) {
        None => (text, String::new()),
        Some((end, _)) => (&text[..end], format!("… ({} bytes)", text.len())),
    }
}

/// `# period = …`: Some(period); None for a plain comment.
fn key_value(n: usize, comment: &str) -> Result<Option<Period>, TableError> {
    let Some((key, value)) = comment.split_once('=') else { return Ok(None) };
    let (key, value) = (key.trim(), value.trim());
    match key {
        "period" => match Period::ALL.into_iter().find(|p| p.name() == value) {
            Some(p) => Ok(Some(p)),
            None => refuse(n, format!("period = {}: must be \"revolution\" or \"blade passage\"", shown(value))),
        },
        _ => refuse(n, format!("{} = {}: no such key (only period)", plain(key), shown(value))),
    }
}

fn parse_header(n: usize, line: &str) -> Result<Vec<Field>, TableError> {
    let mut fields: Vec<Field> = Vec::new();
    for cell in line.split(',') {
        let cell = cell.trim().trim_matches('"');
        let Some((name, rest)) = cell.split_once('[') else {
            return refuse(n, format!("column {} has no unit: write it `name [unit]`", shown(cell)));
        };
        let (name, unit) = (name.trim(), rest.trim_end().strip_suffix(']').unwrap_or(rest).trim());
        let field = field(name, unit)
            .map_err(|why| TableError { line: n, message: format!("column {}: {why}", shown(cell)) })?;
        let same = |f: &Field| {
            std::mem::discriminant(f) == std::mem::discriminant(&field)
                && match (f, &field) {
                    (Field::Load(a, ..), Field::Load(b, ..)) => a == b,
                    _ => true,
                }
        };
        if fields.iter().any(same) {
            return refuse(n, format!("column {}: its quantity is given twice", shown(cell)));
        }
        fields.push(field);
    }
    Ok(fields)
}

/// The field `name [unit]` names, or why not.
fn field(name: &str, unit: &str) -> Result<Field, String> {
    let unknown = |units: &str| Err(format!("unit [{}] is not {units}", plain(unit)));
    match name {
        "azimuth" | "psi" => match unit {
            "deg" => Ok(Field::Azimuth(TAU / 360.0)),
            "rad" => Ok(Field::Azimuth(1.0)),
            _ => unknown("deg or rad"),
        },
        "x" => match unit {
            "m" => Ok(Field::Station(1.0)),
            "mm" => Ok(Field::Station(1e-3)),
            _ => unknown("m or mm"),
        },
        _ => {
            let axis = Axis::ALL.into_iter().find(|a| a.names().0 == name || a.names().1 == name);
            let Some(axis) = axis else {
                return Err("no such column (azimuth, x, q_z, q_y, t_x, c_z, c_y, c_t)".into());
            };
            let coefficient = axis.names().1 == name;
            match (coefficient, axis, unit) {
                (true, _, "1") => Ok(Field::Load(axis, true, 1.0)),
                (true, ..) => unknown("1"),
                (false, Axis::Torsion, "N.m/m" | "N·m/m" | "Nm/m") => Ok(Field::Load(axis, false, 1.0)),
                (false, Axis::Torsion, _) => unknown("N.m/m"),
                (false, _, "N/m") => Ok(Field::Load(axis, false, 1.0)),
                (false, _, "kN/m") => Ok(Field::Load(axis, false, 1e3)),
                (false, ..) => unknown("N/m or kN/m"),
            }
        }
    }
}

/// A row's values, each in SI (a coefficient as is).
fn parse_row(n: usize, line: &str, fields: &[Field]) -> Result<Vec<f64>, TableError> {
    let cells: Vec<&str> = line.split(',').map(str::trim).collect();
    if cells.len() != fields.len() {
        return refuse(n, format!("{} values, the header has {} columns", cells.len(), fields.len()));
    }
    cells
        .iter()
        .zip(fields)
        .map(|(cell, f)| {
            let value: f64 =
                cell.parse().map_err(|_| TableError { line: n, message: format!("{} is no number", shown(cell)) })?;
            if !value.is_finite() {
                return refuse(n, format!("{} = {}: must be finite", field_name(f), plain(cell)));
            }
            Ok(match f {
                Field::Azimuth(k) | Field::Station(k) | Field::Load(_, _, k) => value * k,
            })
        })
        .collect()
}

fn field_name(f: &Field) -> &'static str {
    match f {
        Field::Azimuth(_) => "azimuth",
        Field::Station(_) => "x",
        Field::Load(axis, c, _) => {
            if *c {
                axis.names().1
            } else {
                axis.names().0
            }
        }
    }
}
