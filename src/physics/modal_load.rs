//! The held loads on a family's modes: the strip loads' projection as one
//! matrix–vector product, and a load set's modal force kept in parts (strips,
//! the root's motion, the point loads) so that a new point load costs two
//! multiply-adds per mode and strips cost their product only when they change.

use crate::physics::basis::{Component, MAX_MODES};
use crate::physics::load::{Loads, STRIPS};

/// Modes side by side in a block of the [`StripMatrix`]: as many as the
/// product keeps in registers.
const BLOCK: usize = 2;

/// The strip loads' projection on a family's modes, Σᵢ pₙᵢ qᵢ for every mode
/// n, as one matrix–vector product: per side, blocks of [`BLOCK`] modes,
/// each block strip by strip, so that a strip's load multiplies a block's
/// modes at once. Each mode's sum still runs over the strips in order, as
/// its dot product did: the same bits.
#[derive(Debug)]
pub(crate) struct StripMatrix {
    /// Per side: `[block · STRIPS + i][lane]` = p of the block's mode `lane` on strip i (0 past the last mode).
    sides: Vec<Vec<[f64; BLOCK]>>,
}

impl StripMatrix {
    pub(crate) fn new(sides: &[Vec<Component>]) -> StripMatrix {
        let side = |components: &Vec<Component>| {
            let mut m = vec![[0.0; BLOCK]; components.len().div_ceil(BLOCK) * STRIPS];
            for (n, c) in components.iter().enumerate() {
                for (i, p) in c.per_strip.iter().enumerate() {
                    m[n / BLOCK * STRIPS + i][n % BLOCK] = *p;
                }
            }
            m
        };
        StripMatrix { sides: sides.iter().map(side).collect() }
    }

    /// The modal forces of strip loads `q` on side `side`, one per mode, into `out`.
    #[inline]
    pub(crate) fn project(&self, side: usize, q: &[f64; STRIPS], out: &mut [f64]) {
        // A float sum's own start (−0 or +0, as the standard library has it),
        // so that each mode's bits are those of its dot product.
        let start: f64 = std::iter::empty::<f64>().sum();
        for (block, out) in self.sides[side].chunks_exact(STRIPS).zip(out.chunks_mut(BLOCK)) {
            let mut sum = [start; BLOCK];
            for (p, q) in block.iter().zip(q) {
                for (s, p) in sum.iter_mut().zip(p) {
                    *s += p * q;
                }
            }
            out.copy_from_slice(&sum[..out.len()]);
        }
    }
}

/// A load set projected on the modes. The strip part is kept apart so that
/// a new total or tip force costs two multiply-adds per mode and side, and
/// strips cost 20 per mode and side only when they change.
#[derive(Clone, Debug)]
pub(crate) struct ModalLoad {
    /// Modal force of the strip loads alone.
    strips: Vec<f64>,
    /// Modal force of the root's motion (empty while the root is still).
    base: Vec<f64>,
    /// Modal force of all the loads.
    pub(crate) modal: Vec<f64>,
}

impl ModalLoad {
    pub(crate) fn new(modes: usize) -> Self {
        ModalLoad { strips: vec![0.0; modes], base: Vec::new(), modal: vec![0.0; modes] }
    }

    /// Projects `new` (one load set per side); the strips only if `strips` (they changed).
    pub(crate) fn update(&mut self, (sides, matrix): (&[Vec<Component>], &StripMatrix), strips: bool, new: &[Loads]) {
        if strips {
            if let Some(first) = new.first() {
                matrix.project(0, &first.strips, &mut self.strips);
            }
            for (side, loads) in new.iter().enumerate().skip(1) {
                let mut other = [0.0; 3 * MAX_MODES];
                let other = &mut other[..self.strips.len()];
                matrix.project(side, &loads.strips, other);
                self.strips.iter_mut().zip(other.iter()).for_each(|(s, f)| *s += f);
            }
        }
        self.update_base(sides, new);
    }

    /// Projects the root's motion, then the point loads.
    pub(crate) fn update_base(&mut self, sides: &[Vec<Component>], loads: &[Loads]) {
        self.base.clear();
        if loads.iter().any(Loads::moves_root) {
            self.base.resize(self.modal.len(), 0.0);
            for (side, (components, l)) in sides.iter().zip(loads).enumerate() {
                let [a, alpha] = l.root_motion;
                for (b, c) in self.base.iter_mut().zip(components) {
                    let f = c.per_base[0] * a + c.per_base[1] * alpha;
                    *b = if side == 0 { f } else { *b + f };
                }
            }
        }
        self.update_points(sides, loads);
    }

    /// Projects new point loads onto the modes, with the strip part kept.
    #[inline(always)]
    pub(crate) fn update_points(&mut self, sides: &[Vec<Component>], loads: &[Loads]) {
        // (a family of no plane: an unused slot of the boom's)
        let Some((first, l)) = sides.first().zip(loads.first()) else { return };
        let (total, tip) = (l.total, l.tip);
        for ((f, c), s) in self.modal.iter_mut().zip(first).zip(&self.strips) {
            *f = c.per_total * total + c.per_tip * tip + s;
        }
        for side in 1..sides.len() {
            let (total, tip) = (loads[side].total, loads[side].tip);
            for (f, c) in self.modal.iter_mut().zip(&sides[side]) {
                *f += c.per_total * total + c.per_tip * tip;
            }
        }
        for (f, b) in self.modal.iter_mut().zip(&self.base) {
            *f += b;
        }
    }
}
