//! A boom's modal model as a file (`tailboom-modes`, version 1): its axis
//! stations, the mass force summation needs, the section for the strains,
//! and its modes, each with a frequency, a generalised mass and a shape in
//! w, w′, v, v′ and φ at the stations. Parsing checks every field, so that
//! a model that parses is one the boom can be built from.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use thiserror::Error;

/// The format's name and the one version this reader takes.
pub const FORMAT: &str = "tailboom-modes";
pub const VERSION: u32 = 1;
/// The one normalisation of version 1: shapes scaled in any way, with their φᵀMφ.
pub const NORMALISATION: &str = "generalised mass";

/// The file as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalModel {
    pub format: String,
    pub version: u32,
    pub name: String,
    pub source: String,
    /// L [m].
    pub length: f64,
    /// x₀ = 0 … x_N = L [m], strictly increasing.
    pub stations: Vec<f64>,
    pub mass: MassTable,
    /// None: the source had no section; the model then has no strains.
    pub section: Option<SectionTable>,
    pub normalisation: String,
    /// By frequency, lowest first.
    pub modes: Vec<FileMode>,
}

/// The mass the file holds: distributed (linear between stations) and lumped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassTable {
    /// ∫ distributed dx + Σ lumped [kg].
    pub total: f64,
    /// Mass per length at each station [kg/m].
    pub distributed: Option<Vec<f64>>,
    /// Polar mass moment of inertia per length at each station [kg·m].
    pub polar: Option<Vec<f64>>,
    pub lumped: Vec<FileMass>,
}

/// A concentrated mass at a station, its centre of gravity offset by (y, z).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileMass {
    pub x: f64,
    pub mass: f64,
    pub y: f64,
    pub z: f64,
    /// Its own inertia about the bending axes through its centre of gravity [kg·m²].
    #[serde(rename = "J")]
    pub rotary: f64,
    /// Its own inertia about x through its centre of gravity [kg·m²].
    #[serde(rename = "Jx")]
    pub polar: f64,
}

/// The section at each station, for the strains and the shear stress.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionTable {
    /// Bending stiffness in the x–z plane (w) and in the x–y plane (v) [N·m²].
    pub EI_z: Vec<f64>,
    pub EI_y: Vec<f64>,
    /// Outer-fibre distances for the two bending strains [m].
    pub c_z: Vec<f64>,
    pub c_y: Vec<f64>,
    /// Outer-fibre shear stress per unit torque [1/m³].
    pub shear_per_torque: Vec<f64>,
}

/// One mode: its frequency, damping, generalised mass and shape.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileMode {
    pub frequency_hz: f64,
    /// ζ in [0, 1); None: the FMU's damping parameters decide.
    pub damping: Option<f64>,
    /// φᵀMφ of the shapes as written [kg].
    pub generalised_mass: f64,
    pub w: Vec<f64>,
    pub w_slope: Vec<f64>,
    pub v: Vec<f64>,
    pub v_slope: Vec<f64>,
    pub phi: Vec<f64>,
    /// dφ/dx [rad/m]: makes the twist cubic between stations; without it, linear.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phi_slope: Option<Vec<f64>>,
}

/// What is wrong with a file: the field, its value, and why.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("{field} = {value}: {reason}")]
pub struct FileError {
    pub field: String,
    pub value: String,
    pub reason: String,
}

impl FileError {
    fn new(field: impl Into<String>, value: impl ToString, reason: impl Into<String>) -> FileError {
        FileError { field: field.into(), value: value.to_string(), reason: reason.into() }
    }
}

type Checked = Result<(), FileError>;

fn require(ok: bool, field: impl Into<String>, value: impl ToString, reason: &str) -> Checked {
    if ok {
        Ok(())
    } else {
        Err(FileError::new(field, value, reason))
    }
}

/// A model checked field by field, and the digest of its text, by which an
/// FMU state knows the model it belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub file: ModalModel,
    /// SHA-256 of the file's text.
    pub digest: [u8; 32],
}

impl Model {
    /// Parses and checks `text`.
    pub fn parse(text: &str) -> Result<Model, FileError> {
        let file: ModalModel = serde_json::from_str(text).map_err(|e| {
            let at = format!("line {} column {}", e.line(), e.column());
            FileError::new("(the JSON)", at, format!("not a {FORMAT} file: {e}"))
        })?;
        file.check()?;
        Ok(Model { file, digest: Sha256::digest(text.as_bytes()).into() })
    }

    /// The digest's first 8 bytes as hex, for log lines.
    pub fn short_digest(&self) -> String {
        short_hex(&self.digest)
    }
}

/// A digest's first 8 bytes as hex.
pub fn short_hex(digest: &[u8; 32]) -> String {
    digest[..8].iter().map(|b| format!("{b:02x}")).collect()
}

impl ModalModel {
    /// Every rule of the format; the first broken one is the error.
    pub fn check(&self) -> Checked {
        require(self.format == FORMAT, "format", format!("{:?}", self.format), "must be \"tailboom-modes\"")?;
        require(self.version == VERSION, "version", self.version, "this reader takes version 1 only")?;
        let why = "must be \"generalised mass\" (version 1's one normalisation)";
        require(self.normalisation == NORMALISATION, "normalisation", format!("{:?}", self.normalisation), why)?;
        let l = self.length;
        require(l.is_finite() && l > 0.0, "length", l, "must be finite and > 0 [m]")?;
        self.check_stations()?;
        let n = self.stations.len();
        self.mass.check(n, &self.stations)?;
        if let Some(s) = &self.section {
            s.check(n)?;
        }
        require(!self.modes.is_empty(), "modes", "[]", "a model needs at least one mode")?;
        for (k, mode) in self.modes.iter().enumerate() {
            mode.check(&format!("modes[{k}]"), n)?;
        }
        for (k, pair) in self.modes.windows(2).enumerate() {
            let (f, g) = (pair[0].frequency_hz, pair[1].frequency_hz);
            let field = format!("modes[{}].frequency_hz", k + 1);
            require(g >= f, field, g, &format!("modes must be ordered by frequency (the one before is {f} Hz)"))?;
        }
        Ok(())
    }

    fn check_stations(&self) -> Checked {
        let (x, l) = (&self.stations, self.length);
        require(x.len() >= 2, "stations", format!("{} values", x.len()), "needs the root and the tip at least")?;
        finite("stations", x)?;
        require(x[0] == 0.0, "stations[0]", x[0], "the first station is the root, x = 0")?;
        for k in 1..x.len() {
            let why = format!("stations must increase strictly (stations[{}] = {})", k - 1, x[k - 1]);
            require(x[k] > x[k - 1], format!("stations[{k}]"), x[k], &why)?;
        }
        let last = x[x.len() - 1];
        let why = format!("the last station is the tip, x = length = {l} m");
        require((last - l).abs() <= 1e-9 * l, format!("stations[{}]", x.len() - 1), last, &why)
    }
}

impl MassTable {
    fn check(&self, n: usize, stations: &[f64]) -> Checked {
        for (name, values) in [("mass.distributed", &self.distributed), ("mass.polar", &self.polar)] {
            if let Some(v) = values {
                length(name, v, n)?;
                non_negative(name, v)?;
            }
        }
        let l = stations[n - 1];
        for (k, m) in self.lumped.iter().enumerate() {
            let f = |name: &str| format!("mass.lumped[{k}].{name}");
            require(m.x.is_finite() && m.x > 0.0 && m.x <= l, f("x"), m.x, "must be on the boom, 0 < x <= L")?;
            for (name, v) in [("mass", m.mass), ("J", m.rotary), ("Jx", m.polar)] {
                require(v.is_finite() && v >= 0.0, f(name), v, "must be finite and >= 0")?;
            }
            for (name, v) in [("y", m.y), ("z", m.z)] {
                require(v.is_finite() && v.abs() <= l, f(name), v, "must be finite, |offset| <= L")?;
            }
        }
        let total = self.total;
        require(total.is_finite() && total > 0.0, "mass.total", total, "must be finite and > 0 [kg]")?;
        let held = self.held(stations);
        let why = format!("the distributed and lumped masses add up to {held} kg");
        require((held - total).abs() <= 1e-6 * total, "mass.total", total, &why)
    }

    /// ∫ distributed dx (linear between stations) + Σ lumped masses [kg].
    pub fn held(&self, stations: &[f64]) -> f64 {
        let distributed = self.distributed.as_ref().map_or(0.0, |m| {
            stations.windows(2).zip(m.windows(2)).map(|(x, m)| 0.5 * (x[1] - x[0]) * (m[0] + m[1])).sum()
        });
        distributed + self.lumped.iter().map(|m| m.mass).sum::<f64>()
    }
}

impl SectionTable {
    fn check(&self, n: usize) -> Checked {
        for (name, v) in [("section.EI_z", &self.EI_z), ("section.EI_y", &self.EI_y)] {
            length(name, v, n)?;
            finite(name, v)?;
            if let Some(k) = v.iter().position(|&e| !(e > 0.0)) {
                return Err(FileError::new(format!("{name}[{k}]"), v[k], "must be > 0 [N.m2]"));
            }
        }
        for (name, v) in [
            ("section.c_z", &self.c_z),
            ("section.c_y", &self.c_y),
            ("section.shear_per_torque", &self.shear_per_torque),
        ] {
            length(name, v, n)?;
            non_negative(name, v)?;
        }
        Ok(())
    }
}

impl FileMode {
    fn check(&self, at: &str, n: usize) -> Checked {
        let f = self.frequency_hz;
        require(f.is_finite() && f > 0.0, format!("{at}.frequency_hz"), f, "must be finite and > 0 [Hz]")?;
        let gm = self.generalised_mass;
        require(gm.is_finite() && gm > 0.0, format!("{at}.generalised_mass"), gm, "must be finite and > 0")?;
        if let Some(z) = self.damping {
            let why = "must be in [0, 1) (null: the FMU's damping parameters)";
            require(z.is_finite() && (0.0..1.0).contains(&z), format!("{at}.damping"), z, why)?;
        }
        for (name, v) in self.fields() {
            let name = format!("{at}.{name}");
            length(&name, v, n)?;
            finite(&name, v)?;
        }
        // The root is the support: it does not translate.
        for (name, v) in [("w", &self.w), ("v", &self.v)] {
            let scale = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let why = "the root (x = 0) is the support and does not translate: must be 0";
            require(v[0].abs() <= 1e-9 * scale, format!("{at}.{name}[0]"), v[0], why)?;
        }
        let moves = self.fields().any(|(_, v)| v.iter().any(|&x| x != 0.0));
        require(moves, format!("{at}.w"), "0 everywhere", "a mode's shape cannot be zero in every field")
    }

    /// Its per-station arrays, with their names.
    pub fn fields(&self) -> impl Iterator<Item = (&'static str, &Vec<f64>)> {
        [("w", &self.w), ("w_slope", &self.w_slope), ("v", &self.v), ("v_slope", &self.v_slope), ("phi", &self.phi)]
            .into_iter()
            .chain(self.phi_slope.as_ref().map(|s| ("phi_slope", s)))
    }
}

fn length(name: &str, v: &[f64], n: usize) -> Checked {
    let why = format!("must have one value per station ({n})");
    require(v.len() == n, name, format!("{} values", v.len()), &why)
}

fn finite(name: &str, v: &[f64]) -> Checked {
    match v.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(FileError::new(format!("{name}[{k}]"), v[k], "must be a finite number")),
        None => Ok(()),
    }
}

fn non_negative(name: &str, v: &[f64]) -> Checked {
    finite(name, v)?;
    match v.iter().position(|&x| x < 0.0) {
        Some(k) => Err(FileError::new(format!("{name}[{k}]"), v[k], "must be >= 0")),
        None => Ok(()),
    }
}

/// The value at x of the piecewise cubic through (xs, values) with the
/// given slopes (Hermite), or the piecewise linear one without slopes: the
/// shape a beam element (a rod element) has between its nodes.
pub fn interpolate(xs: &[f64], values: &[f64], slopes: Option<&[f64]>, x: f64) -> f64 {
    derivative(xs, values, slopes, x, 0)
}

/// The k-th derivative (k = 0, 1, 2) at x of [`interpolate`]'s function.
pub fn derivative(xs: &[f64], values: &[f64], slopes: Option<&[f64]>, x: f64, k: usize) -> f64 {
    let i = segment(xs, x);
    on_segment(xs, values, slopes, i, x, k)
}

/// [`derivative`] on segment `i`, known to hold x.
#[inline]
pub fn on_segment(xs: &[f64], values: &[f64], slopes: Option<&[f64]>, i: usize, x: f64, k: usize) -> f64 {
    let h = xs[i + 1] - xs[i];
    let t = (x - xs[i]) / h;
    match slopes {
        None => [values[i] + t * (values[i + 1] - values[i]), (values[i + 1] - values[i]) / h, 0.0][k.min(2)],
        Some(d) => {
            let [h00, h10, h01, h11] = hermite(t, k);
            (h00 * values[i] + h10 * h * d[i] + h01 * values[i + 1] + h11 * h * d[i + 1]) / h.powi(k as i32)
        }
    }
}

/// The cubic Hermite functions' k-th derivatives in t ∈ [0, 1]: of the
/// start value, start slope, end value and end slope (slopes per unit t).
pub fn hermite(t: f64, k: usize) -> [f64; 4] {
    let t2 = t * t;
    match k {
        0 => [2.0 * t2 * t - 3.0 * t2 + 1.0, t2 * t - 2.0 * t2 + t, -2.0 * t2 * t + 3.0 * t2, t2 * t - t2],
        1 => [6.0 * t2 - 6.0 * t, 3.0 * t2 - 4.0 * t + 1.0, -6.0 * t2 + 6.0 * t, 3.0 * t2 - 2.0 * t],
        _ => [12.0 * t - 6.0, 6.0 * t - 4.0, -12.0 * t + 6.0, 6.0 * t - 2.0],
    }
}

/// The segment [xs[k], xs[k+1]] holding x (the first or last for x outside).
pub fn segment(xs: &[f64], x: f64) -> usize {
    xs.partition_point(|&s| s <= x).clamp(1, xs.len() - 1) - 1
}
