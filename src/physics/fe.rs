//! Numerical modes of any boom, in bending or in torsion: a p-version
//! finite-element model on x̄ = x/L with hierarchical elements.
//!
//! Why this method: between its concentrated masses the boom is smooth (its
//! taper is polynomial), so a few high-order elements whose ends sit at the
//! masses converge exponentially, where cubic elements converge as h⁴ and
//! need thousands of elements (and round-off) to reach 1e-9. Each element
//! carries the cubic Hermite functions (w and w′ at its ends, C¹ across
//! elements) and bubbles B_k (k = 2…p) whose second derivative is the
//! Legendre polynomial P_k: the stiffness of a uniform element is then
//! diagonal in the bubbles, and the matrices stay well conditioned at any p.
//!
//! Torsion (a second-order operator) uses rod elements: linear end
//! functions (φ continuous) and bubbles with B_k′ = P_{k−1}.
//!
//! ρ and κ are polynomials of degree ≤ 4 in x̄ (the section formulas along
//! the taper), so Gauss–Legendre with p + 4 points integrates every element
//! matrix exactly. The generalised eigenproblem
//! K x = λ M x is solved in inverse form, as the eigenvalues μ = 1/λ of
//! L⁻¹ M L⁻ᵀ with K = L Lᵀ after a symmetric diagonal scaling: the low modes,
//! the ones we keep, are then the largest eigenvalues, which a dense
//! symmetric solver gets to full relative precision.

use crate::physics::structure::{Density, FamilyLayout, Layout, Operator, Plane};
use gauss_quad::GaussLegendre;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Resolution of the element model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mesh {
    /// Highest bubble order p: the element polynomials have degree p + 2.
    pub order: usize,
    /// Longest element, as a fraction of L.
    pub max_element: f64,
}

impl Default for Mesh {
    /// Converged to round-off for the first ten modes (see tests/numerical_modes.rs).
    fn default() -> Self {
        Mesh { order: 12, max_element: 0.25 }
    }
}

/// The element partition and the boom's mass law, shared by all modes.
#[derive(Debug, PartialEq)]
pub struct Elements {
    pub operator: Operator,
    /// Element ends on [0, 1], increasing.
    pub nodes: Vec<f64>,
    pub order: usize,
    pub density: Density,
    /// Gauss–Legendre rules: exact for polynomials of φ's degree times ρ, and
    /// with extra points for a smooth (trigonometric) weight.
    rules: [GaussLegendre; 2],
    /// The local functions' values at the quadrature points of each piece
    /// integrated so far: every mode of the plane integrates on the same pieces.
    values: Values,
}

/// A piece of an element: the element, the piece's ends (as bits) and whether the smooth rule.
type Piece = (usize, u64, u64, bool);

/// The cache of [`Elements::values`]: by element, piece and rule.
#[derive(Default)]
struct Values(Mutex<HashMap<Piece, Arc<Vec<Row>>>>);

impl std::fmt::Debug for Values {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Values")
    }
}

impl PartialEq for Values {
    /// A cache: never what tells two element partitions apart.
    fn eq(&self, _: &Values) -> bool {
        true
    }
}

/// Gauss points beyond exactness for polynomials, where the weight is a sine.
const SMOOTH_EXTRA: usize = 12;

impl Elements {
    /// Local functions per element: the end functions and (p − 1) bubbles.
    fn locals(&self) -> usize {
        2 * self.operator.node_dofs() + self.order - 1
    }

    /// ρ(x̄).
    pub fn density(&self, x: f64) -> f64 {
        self.density.value(x)
    }

    /// The local functions' values at the nodes of `smooth`'s rule on [lo, hi]
    /// within element `e`, in the rule's order: computed once for all modes.
    fn values_on(&self, e: usize, lo: f64, hi: f64, smooth: bool) -> Arc<Vec<Row>> {
        let key = (e, lo.to_bits(), hi.to_bits(), smooth);
        let mut cache = self.values.0.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        cache
            .entry(key)
            .or_insert_with(|| {
                let (a, b) = (self.nodes[e], self.nodes[e + 1]);
                let jacobian = 0.5 * (b - a);
                let mut rows = Vec::new();
                // The rule's own node transformation, so that the values are at its points.
                self.rules[usize::from(smooth)].integrate(lo, hi, |x| {
                    let xi = (2.0 * x - a - b) / (b - a);
                    rows.push(Basis::row(self.operator, xi, self.order, jacobian, 0));
                    0.0
                });
                Arc::new(rows)
            })
            .clone()
    }

    /// The element holding x̄, and its local coordinate ξ ∈ [−1, 1].
    fn locate(&self, x: f64) -> (usize, f64) {
        let last = self.nodes.len() - 2;
        let e = self.nodes[1..].partition_point(|&b| b < x).min(last);
        let (a, b) = (self.nodes[e], self.nodes[e + 1]);
        (e, (2.0 * x - a - b) / (b - a))
    }
}

/// One numerical mode: its coefficients on every element.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementMode {
    pub elements: Arc<Elements>,
    /// `locals()` coefficients per element, element after element.
    coefficients: Vec<f64>,
}

impl ElementMode {
    /// d^k φ/dx̄^k at x̄, k = 0, 1, 2.
    pub fn derivative(&self, k: usize, x: f64) -> f64 {
        let el = &self.elements;
        let (e, xi) = el.locate(x);
        let jacobian = 0.5 * (el.nodes[e + 1] - el.nodes[e]);
        let values = Basis::row(el.operator, xi, el.order, jacobian, k.min(2));
        let c = &self.coefficients[e * el.locals()..(e + 1) * el.locals()];
        c.iter().zip(values.iter()).map(|(c, v)| c * v).sum::<f64>() / jacobian.powi(k as i32)
    }

    /// ∫_a^b g(x̄) φ(x̄) dx̄ by Gauss–Legendre on each element piece: exact
    /// for a polynomial g of degree ≤ 4, to round-off for a `smooth` one.
    pub fn integrate(&self, a: f64, b: f64, smooth: bool, g: impl Fn(f64) -> f64) -> f64 {
        let el = &self.elements;
        let rule = &el.rules[usize::from(smooth)];
        let mut sum = 0.0;
        for (e, w) in el.nodes.windows(2).enumerate() {
            let (lo, hi) = (w[0].max(a), w[1].min(b));
            if hi <= lo {
                continue;
            }
            let c = &self.coefficients[e * el.locals()..(e + 1) * el.locals()];
            let values = el.values_on(e, lo, hi, smooth);
            let mut node = values.iter();
            sum += rule.integrate(lo, hi, |x| {
                let value = node.next().expect("a value per node");
                g(x) * c.iter().zip(value.iter()).map(|(c, v)| c * v).sum::<f64>()
            });
        }
        sum
    }
}

/// Highest bubble order the fixed-size rows below hold.
pub const MAX_ORDER: usize = 28;

/// A short row of numbers on the stack: the basis is evaluated at every
/// quadrature point of every projection, and must not allocate.
#[derive(Clone, Copy)]
struct Row {
    v: [f64; MAX_ORDER + 4],
    n: usize,
}

impl Row {
    fn of(values: &[f64]) -> Row {
        let mut row = Row { v: [0.0; MAX_ORDER + 4], n: 0 };
        values.iter().for_each(|x| row.push(*x));
        row
    }

    fn push(&mut self, x: f64) {
        self.v[self.n] = x;
        self.n += 1;
    }
}

impl std::ops::Deref for Row {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.v[..self.n]
    }
}

/// The local functions at one ξ: values, and derivatives in ξ.
struct Basis {
    value: Row,
    slope: Row,
    curvature: Row,
}

impl Basis {
    fn at(operator: Operator, xi: f64, order: usize, jacobian: f64) -> Basis {
        match operator {
            Operator::Bending => Basis::beam(xi, order, jacobian),
            Operator::Torsion => Basis::rod(xi, order),
        }
    }

    /// One row of [`Basis::at`] alone: the values (k = 0), slopes (1) or
    /// curvatures (2), by the same formulas, for the projections that need
    /// only one (a third of the work).
    fn row(operator: Operator, xi: f64, order: usize, jacobian: f64, k: usize) -> Row {
        match operator {
            Operator::Bending => Basis::beam_row(xi, order, jacobian, k),
            Operator::Torsion => Basis::rod_row(xi, order, k),
        }
    }

    /// One row of [`Basis::rod`].
    fn rod_row(xi: f64, order: usize, k: usize) -> Row {
        if k == 2 {
            return Basis::rod(xi, order).curvature;
        }
        let p = legendre(xi, order.max(1));
        let mut row = if k == 0 { Row::of(&[0.5 * (1.0 - xi), 0.5 * (1.0 + xi)]) } else { Row::of(&[-0.5, 0.5]) };
        for m in 2..=order {
            row.push(if k == 0 { (p[m] - p[m - 2]) / (2.0 * m as f64 - 1.0) } else { p[m - 1] });
        }
        row
    }

    /// One row of [`Basis::beam`].
    #[inline]
    fn beam_row(xi: f64, order: usize, j: f64, k: usize) -> Row {
        let p = legendre(xi, order + 2);
        let (x2, x3) = (xi * xi, xi * xi * xi);
        let mut row = match k {
            0 => Row::of(&[
                (2.0 - 3.0 * xi + x3) / 4.0,
                j * (1.0 - xi - x2 + x3) / 4.0,
                (2.0 + 3.0 * xi - x3) / 4.0,
                j * (-1.0 - xi + x2 + x3) / 4.0,
            ]),
            1 => Row::of(&[
                (-3.0 + 3.0 * x2) / 4.0,
                j * (-1.0 - 2.0 * xi + 3.0 * x2) / 4.0,
                (3.0 - 3.0 * x2) / 4.0,
                j * (-1.0 + 2.0 * xi + 3.0 * x2) / 4.0,
            ]),
            _ => Row::of(&[1.5 * xi, j * (-2.0 + 6.0 * xi) / 4.0, -1.5 * xi, j * (2.0 + 6.0 * xi) / 4.0]),
        };
        let p = &p.v;
        for m in 2..=order {
            let mf = m as f64;
            row.v[m + 2] = match k {
                0 => {
                    let upper = (p[m + 2] - p[m]) / (2.0 * mf + 3.0);
                    let lower = (p[m] - p[m - 2]) / (2.0 * mf - 1.0);
                    (upper - lower) / (2.0 * mf + 1.0)
                }
                1 => (p[m + 1] - p[m - 1]) / (2.0 * mf + 1.0),
                _ => p[m],
            };
        }
        row.n = order + 3;
        row
    }

    /// Linear end functions, then the bubbles B_k = ∫P_{k−1} = (P_k − P_{k−2})/(2k − 1),
    /// which vanish at both ends.
    fn rod(xi: f64, order: usize) -> Basis {
        let (p, dp) = legendre_with_slopes(xi, order);
        let mut value = Row::of(&[0.5 * (1.0 - xi), 0.5 * (1.0 + xi)]);
        let mut slope = Row::of(&[-0.5, 0.5]);
        let mut curvature = Row::of(&[0.0, 0.0]);
        for k in 2..=order {
            value.push((p[k] - p[k - 2]) / (2.0 * k as f64 - 1.0));
            slope.push(p[k - 1]);
            curvature.push(dp[k - 1]);
        }
        Basis { value, slope, curvature }
    }

    /// Hermite functions with slope DOFs in x̄ (hence the Jacobian), then the
    /// bubbles B_k = ∫∫P_k, which vanish with their slope at both ends.
    fn beam(xi: f64, order: usize, jacobian: f64) -> Basis {
        let p = legendre(xi, order + 2);
        let j = jacobian;
        let (x2, x3) = (xi * xi, xi * xi * xi);
        let mut value = Row::of(&[
            (2.0 - 3.0 * xi + x3) / 4.0,
            j * (1.0 - xi - x2 + x3) / 4.0,
            (2.0 + 3.0 * xi - x3) / 4.0,
            j * (-1.0 - xi + x2 + x3) / 4.0,
        ]);
        let mut slope = Row::of(&[
            (-3.0 + 3.0 * x2) / 4.0,
            j * (-1.0 - 2.0 * xi + 3.0 * x2) / 4.0,
            (3.0 - 3.0 * x2) / 4.0,
            j * (-1.0 + 2.0 * xi + 3.0 * x2) / 4.0,
        ]);
        let mut curvature = Row::of(&[1.5 * xi, j * (-2.0 + 6.0 * xi) / 4.0, -1.5 * xi, j * (2.0 + 6.0 * xi) / 4.0]);
        for k in 2..=order {
            let kf = k as f64;
            let upper = (p[k + 2] - p[k]) / (2.0 * kf + 3.0);
            let lower = (p[k] - p[k - 2]) / (2.0 * kf - 1.0);
            value.push((upper - lower) / (2.0 * kf + 1.0));
            slope.push((p[k + 1] - p[k - 1]) / (2.0 * kf + 1.0));
            curvature.push(p[k]);
        }
        Basis { value, slope, curvature }
    }
}

/// P_0(ξ)…P_n(ξ) by the three-term recurrence.
#[inline]
fn legendre(xi: f64, n: usize) -> Row {
    let mut p = Row { v: [0.0; MAX_ORDER + 4], n: n.max(1) + 1 };
    (p.v[0], p.v[1]) = (1.0, xi);
    for k in 1..n {
        let kf = k as f64;
        p.v[k + 1] = ((2.0 * kf + 1.0) * xi * p.v[k] - kf * p.v[k - 1]) / (kf + 1.0);
    }
    p
}

/// P_k(ξ) and P_k′(ξ), k = 0…n, with P′_{k+1} = P′_{k−1} + (2k + 1) P_k.
fn legendre_with_slopes(xi: f64, n: usize) -> (Row, Row) {
    let p = legendre(xi, n.max(1));
    let mut dp = Row::of(&[0.0, 1.0]);
    for k in 1..n {
        dp.push(dp[k - 1] + (2 * k + 1) as f64 * p[k]);
    }
    (p, dp)
}

/// One numerical mode of a family: its component in each of the family's
/// planes (the element coefficients of w, v or φ per unit of the modal
/// coordinate), its eigenvalue, and its share of kinetic energy in each plane.
#[derive(Clone, Debug, PartialEq)]
pub struct FamilyMode {
    /// λ̄ = ω̄² (ω = ω̄/t0 of the family's reference section).
    pub lambda: f64,
    pub components: Vec<ElementMode>,
    pub shares: Vec<f64>,
}

impl FamilyMode {
    /// The plane (index into the family's) holding most of its kinetic energy.
    pub fn dominant(&self) -> usize {
        (0..self.shares.len()).fold(0, |best, i| if self.shares[i] > self.shares[best] { i } else { best })
    }
}

/// The lowest `count` modes of a family of planes: dimensionless eigenvalues
/// and shapes normalised by the full mass operator (the offset masses'
/// coupling included), so that the generalised mass is m_ref L. A twist
/// component is rad per unit coordinate: its element coefficients carry 1/ℓ
/// (see [`FamilyLayout::unit`]). None when extreme parameters make the
/// matrices non-finite or singular.
pub fn modes(family: &FamilyLayout, mesh: Mesh, count: usize) -> Option<Vec<FamilyMode>> {
    modes_until(family, mesh, |found| found.len() >= count)
}

/// The lowest modes of a family, by frequency, until `enough` of them are found (or all).
pub fn modes_until(
    family: &FamilyLayout,
    mesh: Mesh,
    enough: impl Fn(&[FamilyMode]) -> bool,
) -> Option<Vec<FamilyMode>> {
    let breakpoints = family.breakpoints();
    let mut parts: Vec<(Arc<Elements>, Dofs)> = Vec::new();
    let mut next = 0;
    for (_, layout) in &family.planes {
        let elements = Arc::new(partition(layout, &breakpoints, mesh));
        let dofs = Dofs::new(&elements, layout.root_spring.is_some(), next);
        next = dofs.end;
        parts.push((elements, dofs));
    }
    let (mut k, mut m) = (DMatrix::zeros(next, next), DMatrix::zeros(next, next));
    for (i, ((_, layout), (elements, dofs))) in family.planes.iter().zip(&parts).enumerate() {
        assemble(layout, elements, dofs, family.stiffness_factor(i), &mut k, &mut m);
    }
    couple(family, &parts, &mut m);
    let n = next;
    // Symmetric scaling to a unit stiffness diagonal, then the inverse form.
    let scale = DVector::from_fn(n, |i, _| 1.0 / k[(i, i)].sqrt());
    let ks = DMatrix::from_fn(n, n, |i, j| scale[i] * k[(i, j)] * scale[j]);
    let ms = DMatrix::from_fn(n, n, |i, j| scale[i] * m[(i, j)] * scale[j]);
    if !ks.iter().chain(ms.iter()).all(|x| x.is_finite()) {
        return None;
    }
    let l = ks.cholesky()?.l();
    let a = l.solve_lower_triangular(&ms)?;
    let c = l.solve_lower_triangular(&a.transpose())?;
    let c = (&c + c.transpose()) * 0.5;
    if !c.iter().all(|x| x.is_finite()) {
        return None;
    }
    let eigen = SymmetricEigen::new(c);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[j].total_cmp(&eigen.eigenvalues[i]));
    let lt = l.transpose();
    let mut modes = Vec::new();
    let mut ranks = vec![0; parts.len()];
    for i in order {
        if enough(&modes) {
            break;
        }
        let z = lt.solve_upper_triangular(&eigen.eigenvectors.column(i).into_owned())?;
        let x = z.component_mul(&scale);
        // The Rayleigh quotient: second-order accurate in the eigenvector.
        let mass = (x.transpose() * &m * &x)[0];
        let lambda = (x.transpose() * &k * &x)[0] / mass;
        if !(lambda.is_finite() && lambda > 0.0 && mass > 0.0) {
            return None;
        }
        let norm = 1.0 / mass.sqrt();
        let components = parts
            .iter()
            .enumerate()
            .map(|(p, (elements, dofs))| {
                let unit = family.unit(p);
                let coefficients = dofs.scatter(&x, if unit == 1.0 { norm } else { norm / unit });
                ElementMode { elements: elements.clone(), coefficients }
            })
            .collect();
        let mx = &m * &x;
        let energy: Vec<f64> = parts.iter().map(|(_, d)| d.block_energy(&x, &mx)).collect();
        let total: f64 = energy.iter().sum();
        let mut mode = FamilyMode { lambda, components, shares: energy.iter().map(|e| e / total).collect() };
        let dominant = mode.dominant();
        ranks[dominant] += 1;
        orient(&mut mode, dominant, ranks[dominant]);
        modes.push(mode);
    }
    Some(modes)
}

/// The lowest `count` modes of one plane on its own: (λ̄, shape) pairs.
pub fn plane_modes(layout: &Layout, mesh: Mesh, count: usize) -> Option<Vec<(f64, ElementMode)>> {
    let plane = if layout.operator == Operator::Bending { Plane::Vertical } else { Plane::Torsion };
    let family = FamilyLayout { planes: vec![(plane, layout.clone())], offsets: Vec::new() };
    let modes = modes(&family, mesh, count)?;
    Some(modes.into_iter().map(|mut m| (m.lambda, m.components.remove(0))).collect())
}

/// The sign convention of the closed-form modes, on the mode's dominant
/// plane, the n-th of its kind: in bending φ_n(1) has the sign of (−1)ⁿ, in
/// torsion that of (−1)ⁿ⁺¹ (or, where the tip does not move, φ_n′(1) has).
fn orient(mode: &mut FamilyMode, dominant: usize, n: usize) {
    let shape = &mode.components[dominant];
    let tip = shape.derivative(0, 1.0);
    let probe = if tip.abs() > 1e-6 { tip } else { shape.derivative(1, 1.0) };
    let even = n.is_multiple_of(2) == (shape.elements.operator == Operator::Bending);
    let want = if even { 1.0 } else { -1.0 };
    if probe * want < 0.0 {
        mode.components.iter_mut().flat_map(|c| c.coefficients.iter_mut()).for_each(|c| *c = -*c);
    }
}

/// Elements ending at every breakpoint, none longer than `max_element`.
fn partition(layout: &Layout, breakpoints: &[f64], mesh: Mesh) -> Elements {
    let mut nodes = vec![0.0];
    for w in breakpoints.windows(2) {
        let pieces = ((w[1] - w[0]) / mesh.max_element).ceil().max(1.0) as usize;
        nodes.extend((1..=pieces).map(|i| {
            if i == pieces {
                w[1]
            } else {
                w[0] + (w[1] - w[0]) * i as f64 / pieces as f64
            }
        }));
    }
    let order = mesh.order.clamp(2, MAX_ORDER);
    let rule = |n: usize| GaussLegendre::new(n).expect("at least 2 points");
    let rules = [rule(order + 4), rule(order + 4 + SMOOTH_EXTRA)];
    Elements {
        operator: layout.operator,
        nodes,
        order,
        density: layout.density.clone(),
        rules,
        values: Values::default(),
    }
}

/// One plane's global numbering, from `first`: in bending (w, w′) at each
/// node, w(0) = 0 always and w′(0) = 0 when clamped; in torsion φ at each
/// node, φ(0) = 0 when clamped; then each element's bubbles.
struct Dofs {
    /// For each element, the global index of each local function (None: fixed at 0).
    map: Vec<Vec<Option<usize>>>,
    /// This plane's global indices are first..end.
    first: usize,
    end: usize,
}

impl Dofs {
    fn new(el: &Elements, root_rotates: bool, first: usize) -> Dofs {
        let nodes = el.nodes.len();
        let per_node = el.operator.node_dofs();
        let mut next = first;
        let mut node_dof = vec![Vec::new(); nodes];
        for (i, slot) in node_dof.iter_mut().enumerate() {
            // The last node DOF is the one the root spring holds (w′ or φ).
            for d in 0..per_node {
                let free = i > 0 || (d == per_node - 1 && root_rotates);
                slot.push(free.then(|| {
                    next += 1;
                    next - 1
                }));
            }
        }
        let map = (0..nodes - 1)
            .map(|e| {
                let mut local = node_dof[e].clone();
                local.extend(node_dof[e + 1].iter().copied());
                local.extend((2..=el.order).map(|_| {
                    next += 1;
                    Some(next - 1)
                }));
                local
            })
            .collect();
        Dofs { map, first, end: next }
    }

    /// Element-by-element coefficients of the global vector `x`, times `scale`.
    fn scatter(&self, x: &DVector<f64>, scale: f64) -> Vec<f64> {
        self.map.iter().flatten().map(|g| g.map_or(0.0, |g| scale * x[g])).collect()
    }

    /// Σ x_i (M x)_i over this plane's DOFs: its part of the kinetic energy
    /// xᵀ M x (times 2/ω²), each coupling term split equally between its two planes.
    fn block_energy(&self, x: &DVector<f64>, mx: &DVector<f64>) -> f64 {
        (self.first..self.end).map(|i| x[i] * mx[i]).sum()
    }

    /// The global index of node DOF `d` at the node at x̄ = `station` (None: fixed).
    fn at_node(&self, el: &Elements, station: f64, d: usize) -> Option<usize> {
        let node = el.nodes.iter().position(|&x| (x - station).abs() <= 1e-9).expect("masses sit on nodes");
        let (e, local) = if node == 0 { (0, 0) } else { (node - 1, el.operator.node_dofs()) };
        self.map[e][local + d]
    }
}

/// One plane's stiffness (times `factor`, its scale in the family's units)
/// and mass into the global matrices, its lumped masses and root spring included.
fn assemble(layout: &Layout, el: &Elements, dofs: &Dofs, factor: f64, k: &mut DMatrix<f64>, m: &mut DMatrix<f64>) {
    let rule = &el.rules[0];
    for (e, w) in el.nodes.windows(2).enumerate() {
        let jacobian = 0.5 * (w[1] - w[0]);
        for &(xi, weight) in rule.as_node_weight_pairs() {
            let x = w[0] + (xi + 1.0) * jacobian;
            let basis = Basis::at(el.operator, xi, el.order, jacobian);
            // ∫κ (dᵈN/dx̄ᵈ)² dx̄ with dx̄ = J dξ and d/dx̄ = (1/J) d/dξ.
            let (strain, power) = match el.operator {
                Operator::Bending => (&basis.curvature, 3),
                Operator::Torsion => (&basis.slope, 1),
            };
            let stiffness = factor * (weight * layout.stiffness(x) / jacobian.powi(power));
            let mass = weight * el.density(x) * jacobian;
            for (a, ga) in dofs.map[e].iter().enumerate() {
                let Some(ga) = *ga else { continue };
                for (b, gb) in dofs.map[e].iter().enumerate() {
                    let Some(gb) = *gb else { continue };
                    k[(ga, gb)] += stiffness * strain[a] * strain[b];
                    m[(ga, gb)] += mass * basis.value[a] * basis.value[b];
                }
            }
        }
    }
    for lumped in &layout.masses {
        // In torsion the lumped "mass" is the polar inertia, on φ.
        if let Some(g) = dofs.at_node(el, lumped.station, 0) {
            m[(g, g)] += lumped.mass;
        }
        if el.operator == Operator::Bending {
            if let Some(g) = dofs.at_node(el, lumped.station, 1) {
                m[(g, g)] += lumped.rotary;
            }
        }
    }
    if let (Some(spring), Some(g)) = (layout.root_spring, dofs.map[0][el.operator.node_dofs() - 1]) {
        k[(g, g)] += factor * spring;
    }
}

/// The offset masses' coupling terms of the mass operator. The centre of
/// gravity of a mass at (y, z) moves by u_x = −z w′ − y v′, u_y = v − z φ,
/// u_z = w + y φ, so ½M|u̇|² couples w with φ (M y), v with φ (−M z) and w′
/// with v′ (M y z); its diagonal terms are in the planes' own layouts.
fn couple(family: &FamilyLayout, parts: &[(Arc<Elements>, Dofs)], m: &mut DMatrix<f64>) {
    let find = |plane: Plane| family.planes.iter().position(|(p, _)| *p == plane);
    let length = family.reference().reference.length;
    let (w, v, phi) = (find(Plane::Vertical), find(Plane::Lateral), find(Plane::Torsion));
    for o in &family.offsets {
        let dof = |plane: Option<usize>, d: usize| plane.and_then(|i| parts[i].1.at_node(&parts[i].0, o.station, d));
        let ell = phi.map_or(1.0, |i| family.unit(i));
        let mut add = |a: Option<usize>, b: Option<usize>, value: f64| {
            if let (Some(a), Some(b)) = (a, b) {
                m[(a, b)] += value;
                m[(b, a)] += value;
            }
        };
        add(dof(w, 0), dof(phi, 0), o.mass * o.y / ell);
        add(dof(v, 0), dof(phi, 0), -o.mass * o.z / ell);
        add(dof(w, 1), dof(v, 1), o.mass * o.y * o.z / (length * length));
    }
}
