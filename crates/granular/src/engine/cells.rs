//! Cell grid with cell-crossing events: uniform columns, and rows that are uniform or graded (low rows thin,
//! rows above growing geometrically up to the column width; [`CellGrid::graded`]).
//!
//! Cells are at least one largest diameter wide, so touching discs always sit in the same or adjacent cells.
//! Along a non-periodic axis the first and last cells extend to ±∞: a disc that flies arbitrarily high (an open
//! top) stays in the top row, so nothing is lost and memory never depends on how high discs go.
//!
//! Membership is an intrusive singly linked list: the grid holds one head per cell and each disc record holds the
//! index of the next disc in its cell ([`Member`]), so walking a cell reads only the records the neighbour test
//! needs anyway, and the grid costs 4 bytes per cell plus 8 per disc.

use crate::types::math::{DIM, UP, Vector};

/// End of a cell's member list.
pub const NIL: u32 = u32::MAX;

/// A record that carries the link to the next member of its cell.
pub trait Member {
    /// Index of the next member of the same cell, or [`NIL`].
    fn link(&self) -> u32;
    /// Set the index of the next member of the same cell.
    fn set_link(&mut self, next: u32);
}

/// A bare link, for member lists kept apart from the records they index (random placement keeps one per disc).
impl Member for u32 {
    fn link(&self) -> u32 {
        *self
    }
    fn set_link(&mut self, next: u32) {
        *self = next;
    }
}

/// Cell coordinates (column, row; column, row, layer for spheres, the layer along the vertical z).
pub type Cell = [u32; DIM];

/// Cell grid over a rectangular domain, with intrusive per-cell member lists.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct CellGrid {
    origin: Vector,
    length: Vector,
    count: [usize; DIM],
    width: Vector,
    periodic: [bool; DIM],
    /// Faces along each axis: `count + 1` positions, `origin + k × width` on a uniform axis.
    edges: [Vec<f64>; DIM],
    /// Whether the rows are graded (their faces found by search in `edges`, not by division).
    graded: bool,
    head: Vec<u32>,
    cell_of: Vec<Cell>,
}

/// Cells around one cell: flat index = (layer offset +) row offset + column, each with the image shift of its
/// members.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stencil {
    /// Column index and x shift.
    pub columns: [(usize, f64); 3],
    /// Row offset (row × columns per row) and y shift.
    pub rows: [(usize, f64); 3],
    /// Spheres: layer offset (layer × cells per layer) and z shift.
    #[cfg(feature = "dim3")]
    pub layers: [(usize, f64); 3],
    /// Columns in use (1 when a narrow periodic axis has a single cell, else up to 3).
    pub ncol: u8,
    /// Rows in use (as `ncol`).
    pub nrow: u8,
    /// Spheres: layers in use (as `ncol`).
    #[cfg(feature = "dim3")]
    pub nlay: u8,
}

impl Stencil {
    #[cfg(not(feature = "dim3"))]
    const EMPTY: Stencil = Stencil { columns: [(0, 0.0); 3], rows: [(0, 0.0); 3], ncol: 0, nrow: 0 };
    #[cfg(feature = "dim3")]
    const EMPTY: Stencil =
        Stencil { columns: [(0, 0.0); 3], rows: [(0, 0.0); 3], layers: [(0, 0.0); 3], ncol: 0, nrow: 0, nlay: 0 };

    /// The lines along `axis` and how many are in use.
    #[cfg(feature = "dim3")]
    fn axis_mut(&mut self, axis: usize) -> (&mut [(usize, f64); 3], &mut u8) {
        match axis {
            0 => (&mut self.columns, &mut self.ncol),
            2 => (&mut self.layers, &mut self.nlay),
            _ => (&mut self.rows, &mut self.nrow),
        }
    }

    /// Visit each stencil cell with its image shift.
    #[inline(always)]
    pub fn for_each(&self, mut visit: impl FnMut(u32, Vector)) {
        #[cfg(not(feature = "dim3"))]
        for &(row, sy) in &self.rows[..self.nrow as usize] {
            for &(col, sx) in &self.columns[..self.ncol as usize] {
                visit((row + col) as u32, [sx, sy]);
            }
        }
        #[cfg(feature = "dim3")]
        for &(layer, sz) in &self.layers[..self.nlay as usize] {
            for &(row, sy) in &self.rows[..self.nrow as usize] {
                for &(col, sx) in &self.columns[..self.ncol as usize] {
                    visit((layer + row + col) as u32, [sx, sy, sz]);
                }
            }
        }
    }
}

/// The 3 × 3 cells around one cell, in the order of [`Stencil::for_each`]: an interior cell's are its flat index
/// ± 1 and ± one row with no image shift, known without building a [`Stencil`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Around {
    /// A cell with a neighbour on every side inside the grid: its flat index and the cells per row.
    Interior {
        /// Flat index of the centre cell.
        flat: u32,
        /// Cells per row.
        row: u32,
        /// Spheres: cells per layer.
        #[cfg(feature = "dim3")]
        layer: u32,
    },
    /// Cells listed with their image shifts: a cell on an edge of the grid (wrapped or cut there), or the cells
    /// that entered a stencil.
    Listed(Stencil),
}

impl Around {
    /// Visit each cell with its image shift, in the order of [`Stencil::for_each`].
    #[inline(always)]
    pub fn for_each(&self, mut visit: impl FnMut(u32, Vector)) {
        match *self {
            #[cfg(not(feature = "dim3"))]
            Around::Interior { flat, row } => {
                for centre in [flat - row, flat, flat + row] {
                    for c in [centre - 1, centre, centre + 1] {
                        visit(c, [0.0, 0.0]);
                    }
                }
            }
            #[cfg(feature = "dim3")]
            Around::Interior { flat, row, layer } => {
                for plane in [flat - layer, flat, flat + layer] {
                    for centre in [plane - row, plane, plane + row] {
                        for c in [centre - 1, centre, centre + 1] {
                            visit(c, [0.0; DIM]);
                        }
                    }
                }
            }
            Around::Listed(ref stencil) => stencil.for_each(visit),
        }
    }
}

impl CellGrid {
    /// Grid over [origin, origin + length) with cells no narrower than `min_width`, for `discs` discs.
    ///
    /// A periodic axis needs at least three cells so that the 3 × 3 stencil holds no cell twice.
    pub fn new(origin: Vector, length: Vector, periodic: [bool; DIM], min_width: f64, discs: usize) -> Self {
        let mut count = [1usize; DIM];
        let mut width = [0.0; DIM];
        for a in 0..DIM {
            count[a] = ((length[a] / min_width).floor() as usize).max(1);
            width[a] = length[a] / count[a] as f64;
        }
        let edges = std::array::from_fn(|a| (0..=count[a]).map(|k| origin[a] + k as f64 * width[a]).collect());
        CellGrid {
            origin,
            length,
            count,
            width,
            periodic,
            edges,
            graded: false,
            head: vec![NIL; count.iter().product()],
            cell_of: vec![[u32::MAX; DIM]; discs],
        }
    }

    /// The same grid with graded rows along a non-periodic y: the lowest row `base` high (at least `min_height`,
    /// the largest diameter), each next one `growth` times the one below, capped at `cap` (`None`: the column
    /// width) and uniform from there up. Thin rows let a dense layer at the floor test fewer neighbours; a cap
    /// above the width lets rows aloft grow taller than wide, so that discs in a dilute gas cross fewer of them.
    /// A grid whose rows would all be the column width, or a periodic y, is returned unchanged. Call it before
    /// inserting discs.
    pub fn graded(mut self, base: f64, growth: f64, cap: Option<f64>, min_height: f64) -> Self {
        debug_assert!(self.head.iter().all(|&h| h == NIL), "rows are graded before any disc is inserted");
        let cap = cap.unwrap_or(self.width[0]).max(min_height);
        let base = base.max(min_height).min(cap);
        if self.periodic[UP] || (base >= self.width[0] && cap <= self.width[0]) {
            return self;
        }
        let (lo, top) = (self.origin[UP], self.origin[UP] + self.length[UP]);
        let mut edges = vec![lo];
        let (mut y, mut h) = (lo, base);
        while y + h < top {
            y += h;
            edges.push(y);
            h = (h * growth).min(cap);
        }
        // The top row runs to +∞ (an open axis): its nominal upper face is the domain's top.
        edges.push(top);
        self.count[UP] = edges.len() - 1;
        self.edges[UP] = edges;
        self.graded = true;
        self.head = vec![NIL; self.count.iter().product()];
        self
    }

    /// Cells along each axis.
    pub fn count(&self) -> [usize; DIM] {
        self.count
    }

    /// Cell coordinate holding `p` along `axis` (clamped to the grid).
    fn coordinate(&self, axis: usize, p: f64) -> u32 {
        if axis == UP && self.graded {
            // The last face not above p: below the floor, row 0; above the top, the top row.
            let k = self.edges[UP].partition_point(|&e| e <= p);
            return k.saturating_sub(1).min(self.count[UP] - 1) as u32;
        }
        let k = ((p - self.origin[axis]) / self.width[axis]).floor();
        if k < 0.0 { 0 } else { (k as usize).min(self.count[axis] - 1) as u32 }
    }

    /// The cell that holds position `pos`.
    pub fn locate(&self, pos: Vector) -> Cell {
        std::array::from_fn(|a| self.coordinate(a, pos[a]))
    }

    #[inline(always)]
    fn flat(&self, cell: Cell) -> usize {
        #[cfg(not(feature = "dim3"))]
        {
            cell[1] as usize * self.count[0] + cell[0] as usize
        }
        #[cfg(feature = "dim3")]
        {
            (cell[2] as usize * self.count[1] + cell[1] as usize) * self.count[0] + cell[0] as usize
        }
    }

    /// Cell of disc `i`.
    #[inline(always)]
    pub fn cell_of(&self, i: usize) -> Cell {
        self.cell_of[i]
    }

    /// First member of the cell with flat index `flat` ([`NIL`] if empty); follow [`Member::link`] for the rest.
    #[inline(always)]
    pub fn head(&self, flat: u32) -> u32 {
        self.head[flat as usize]
    }

    /// Visit the members of the cell with flat index `flat`.
    #[inline(always)]
    pub fn for_each_member<M: Member>(&self, flat: u32, discs: &[M], mut visit: impl FnMut(usize, &M)) {
        let mut j = self.head[flat as usize];
        while j != NIL {
            let d = &discs[j as usize];
            visit(j as usize, d);
            j = d.link();
        }
    }

    /// Put disc `i` into `cell` (at the head of its list).
    pub fn insert<M: Member>(&mut self, discs: &mut [M], i: usize, cell: Cell) {
        let f = self.flat(cell);
        discs[i].set_link(self.head[f]);
        self.head[f] = i as u32;
        self.cell_of[i] = cell;
    }

    /// Move disc `i` into `cell`, wherever it was.
    pub fn relocate<M: Member>(&mut self, discs: &mut [M], i: usize, cell: Cell) {
        self.remove(discs, i);
        self.insert(discs, i, cell);
    }

    fn remove<M: Member>(&mut self, discs: &mut [M], i: usize) {
        let f = self.flat(self.cell_of[i]);
        let after = discs[i].link();
        if self.head[f] == i as u32 {
            self.head[f] = after;
            return;
        }
        let mut j = self.head[f];
        while j != NIL {
            let next = discs[j as usize].link();
            if next == i as u32 {
                discs[j as usize].set_link(after);
                return;
            }
            j = next;
        }
        unreachable!("disc {i} is a member of its cell");
    }

    /// Lower and upper face of `cell` along `axis`; ±∞ for the outer faces of a non-periodic axis.
    #[inline(always)]
    pub fn faces(&self, cell: Cell, axis: usize) -> (f64, f64) {
        let k = cell[axis] as usize;
        let (lo, hi) = (self.edges[axis][k], self.edges[axis][k + 1]);
        if self.periodic[axis] {
            (lo, hi)
        } else {
            (if k == 0 { f64::NEG_INFINITY } else { lo }, if k + 1 == self.count[axis] { f64::INFINITY } else { hi })
        }
    }

    /// Move disc `i` one cell along `axis` (upwards if `up`). Returns the shift to apply to its position when it
    /// wraps around a periodic axis (zero otherwise).
    pub fn cross<M: Member>(&mut self, discs: &mut [M], i: usize, axis: usize, up: bool) -> f64 {
        let mut cell = self.cell_of[i];
        let mut k = cell[axis] as usize;
        let n = self.count[axis];
        let mut shift = 0.0;
        if up {
            if k + 1 == n {
                k = 0;
                shift = -self.length[axis];
            } else {
                k += 1;
            }
        } else if k == 0 {
            k = n - 1;
            shift = self.length[axis];
        } else {
            k -= 1;
        }
        cell[axis] = k as u32;
        self.remove(discs, i);
        self.insert(discs, i, cell);
        shift
    }

    /// The 3 × 3 stencil around `cell` as its (up to) three columns and three rows, with periodic image shifts.
    #[inline(always)]
    pub fn stencil(&self, cell: Cell) -> Stencil {
        let mut st = Stencil::EMPTY;
        st.ncol = self.axis_stencil(0, cell[0] as usize, &mut st.columns) as u8;
        st.nrow = self.axis_stencil(1, cell[1] as usize, &mut st.rows) as u8;
        #[cfg(feature = "dim3")]
        {
            st.nlay = self.axis_stencil(2, cell[2] as usize, &mut st.layers) as u8;
        }
        self.stride(&mut st);
        st
    }

    /// Turn a stencil's row (and layer) indices into flat offsets.
    #[inline(always)]
    fn stride(&self, st: &mut Stencil) {
        for r in &mut st.rows[..st.nrow as usize] {
            r.0 *= self.count[0];
        }
        #[cfg(feature = "dim3")]
        for l in &mut st.layers[..st.nlay as usize] {
            l.0 *= self.count[0] * self.count[1];
        }
    }

    /// The 3 × 3 cells around `cell`: [`CellGrid::stencil`] without its construction for an interior cell.
    #[inline(always)]
    pub fn around(&self, cell: Cell) -> Around {
        #[cfg(not(feature = "dim3"))]
        let interior = {
            let [c, r] = [cell[0] as usize, cell[1] as usize];
            c > 0 && r > 0 && c + 1 < self.count[0] && r + 1 < self.count[1]
        };
        #[cfg(feature = "dim3")]
        let interior = (0..DIM).all(|a| cell[a] > 0 && (cell[a] as usize) + 1 < self.count[a]);
        if interior {
            Around::Interior {
                flat: self.flat(cell) as u32,
                row: self.count[0] as u32,
                #[cfg(feature = "dim3")]
                layer: (self.count[0] * self.count[1]) as u32,
            }
        } else {
            Around::Listed(self.stencil(cell))
        }
    }

    /// The cells that entered the stencil of a disc that has just crossed along `axis` (upwards if `up`) into
    /// `cell`: the row or column beyond it, empty at the end of a non-periodic axis.
    #[inline(always)]
    pub fn entering(&self, cell: Cell, axis: usize, up: bool) -> Stencil {
        let mut st = Stencil::EMPTY;
        let k = cell[axis] as usize;
        let n = self.count[axis];
        let beyond = if up {
            if k + 1 < n {
                Some((k + 1, 0.0))
            } else if self.periodic[axis] {
                Some((0, self.length[axis]))
            } else {
                None
            }
        } else if k > 0 {
            Some((k - 1, 0.0))
        } else if self.periodic[axis] {
            Some((n - 1, -self.length[axis]))
        } else {
            None
        };
        let Some(line) = beyond else { return st };
        #[cfg(not(feature = "dim3"))]
        {
            let other = 1 - axis;
            if axis == 0 {
                st.columns[0] = line;
                st.ncol = 1;
                st.nrow = self.axis_stencil(other, cell[other] as usize, &mut st.rows) as u8;
            } else {
                st.rows[0] = line;
                st.nrow = 1;
                st.ncol = self.axis_stencil(other, cell[other] as usize, &mut st.columns) as u8;
            }
        }
        #[cfg(feature = "dim3")]
        for (other, &k) in cell.iter().enumerate() {
            let (lines, used) = st.axis_mut(other);
            if other == axis {
                lines[0] = line;
                *used = 1;
            } else {
                *used = self.axis_stencil(other, k as usize, lines) as u8;
            }
        }
        self.stride(&mut st);
        st
    }

    fn axis_stencil(&self, axis: usize, k: usize, out: &mut [(usize, f64); 3]) -> usize {
        let n = self.count[axis];
        let mut len = 0;
        if k > 0 {
            out[len] = (k - 1, 0.0);
            len += 1;
        } else if self.periodic[axis] {
            out[len] = (n - 1, -self.length[axis]);
            len += 1;
        }
        out[len] = (k, 0.0);
        len += 1;
        if k + 1 < n {
            out[len] = (k + 1, 0.0);
            len += 1;
        } else if self.periodic[axis] {
            out[len] = (0, self.length[axis]);
            len += 1;
        }
        len
    }

    /// Minimum-image separation along `axis`.
    #[inline(always)]
    pub fn minimum_image(&self, axis: usize, d: f64) -> f64 {
        crate::types::minimum_image(d, self.length[axis], self.periodic[axis])
    }

    /// Heap bytes held (for memory accounting; the links live in the disc records).
    pub fn bytes(&self) -> usize {
        self.head.capacity() * 4
            + self.cell_of.capacity() * std::mem::size_of::<Cell>()
            + self.edges.iter().map(|e| e.capacity()).sum::<usize>() * 8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn members(g: &CellGrid, recs: &[u32], cell: Cell) -> Vec<usize> {
        let mut out = vec![];
        g.for_each_member(g.flat(cell) as u32, recs, |j, _| out.push(j));
        out.sort();
        out
    }

    #[test]
    fn stencil_wraps_with_image_shifts() {
        let g = CellGrid::new([0.0, 0.0], [10.0, 10.0], [true, true], 1.0, 0);
        assert_eq!(g.count(), [10, 10]);
        let mut cells = vec![];
        g.stencil([0, 0]).for_each(|c, s| cells.push((c, s)));
        assert_eq!(cells.len(), 9);
        assert!(cells.contains(&(99, [-10.0, -10.0])));
        assert!(cells.contains(&(1, [0.0, 0.0])));
    }

    #[test]
    fn around_visits_the_stencil_in_its_order() {
        for (periodic, count) in [([true, true], [5.0, 4.0]), ([true, false], [3.0, 6.0]), ([false, false], [4.0, 3.0])]
        {
            let g = CellGrid::new([0.0, 0.0], count, periodic, 1.0, 0);
            for c in 0..g.count()[0] as u32 {
                for r in 0..g.count()[1] as u32 {
                    let (mut a, mut b) = (vec![], vec![]);
                    g.around([c, r]).for_each(|f, s| a.push((f, s)));
                    g.stencil([c, r]).for_each(|f, s| b.push((f, s)));
                    assert_eq!(a, b, "cell {c}, {r} of {count:?}, periodic {periodic:?}");
                }
            }
        }
    }

    #[test]
    fn open_axis_has_unbounded_end_cells_and_no_wrap() {
        let g = CellGrid::new([0.0, 0.0], [10.0, 4.0], [true, false], 1.0, 0);
        let top = g.locate([5.5, 1e300]);
        assert_eq!(top, [5, 3]);
        assert_eq!(g.faces(top, 1), (3.0, f64::INFINITY));
        assert_eq!(g.faces(g.locate([0.5, -7.0]), 1), (f64::NEG_INFINITY, 1.0));
        let mut len = 0;
        g.stencil(top).for_each(|_, _| len += 1);
        assert_eq!(len, 6);
        let mut len = 0;
        g.entering(top, 1, true).for_each(|_, _| len += 1);
        assert_eq!(len, 0, "nothing enters beyond the open top");
    }

    #[test]
    fn entering_cells_are_the_new_part_of_the_stencil_with_their_new_shifts() {
        let g = CellGrid::new([0.0, 0.0], [4.0, 3.0], [true, true], 1.0, 0);
        for cell in [[0u32, 0u32], [3, 2], [1, 1], [2, 0]] {
            for axis in 0..2 {
                for up in [false, true] {
                    let mut old = cell;
                    let n = g.count()[axis] as u32;
                    old[axis] = if up { (cell[axis] + n - 1) % n } else { (cell[axis] + 1) % n };
                    // A wrap moves the disc by ∓L, which moves every old image shift by the same amount.
                    let wrapped = if up { cell[axis] == 0 } else { cell[axis] == n - 1 };
                    let mut moved = [0.0; 2];
                    if wrapped {
                        moved[axis] = if up { -g.length[axis] } else { g.length[axis] };
                    }
                    let mut before = vec![];
                    g.stencil(old).for_each(|c, s| before.push((c, [s[0] + moved[0], s[1] + moved[1]])));
                    let mut after = vec![];
                    g.stencil(cell).for_each(|c, s| after.push((c, s)));
                    let mut entered = vec![];
                    g.entering(cell, axis, up).for_each(|c, s| entered.push((c, s)));
                    // The new stencil is exactly the old one's surviving cells plus the entering ones.
                    let mut expected: Vec<_> =
                        after.iter().copied().filter(|x| !before.iter().any(|b| b == x)).collect();
                    expected.sort_by(|a, b| a.partial_cmp(b).unwrap());
                    entered.sort_by(|a, b| a.partial_cmp(b).unwrap());
                    // On a 3-cell periodic axis the entering line was there before under another image.
                    assert_eq!(entered, expected, "cell {cell:?} axis {axis} up {up}");
                }
            }
        }
    }

    #[test]
    fn graded_rows_grow_to_the_column_width_and_locate_agrees_with_faces() {
        let g = CellGrid::new([0.0, -0.5], [12.0, 40.0], [true, false], 4.0, 0).graded(0.5, 1.5, None, 1.0);
        // Rows from y = -0.5: 1 (raised to the diameter), 1.5, 2.25, 3.375, then 4 up to the top (40 − 8.125 =
        // 31.875 = 7 × 4 + 3.875: seven more faces, the last row open above).
        let faces: Vec<f64> = (0..g.count()[1] as u32).map(|r| g.faces([0, r], 1).1).collect();
        assert_eq!(g.count(), [3, 12]);
        assert_eq!(&faces[..4], &[0.5, 2.0, 4.25, 7.625]);
        assert_eq!(faces[4], 11.625);
        assert_eq!(*faces.last().unwrap(), f64::INFINITY);
        for k in 0..2000 {
            let p = [0.006 * k as f64, -3.0 + 0.0231 * k as f64];
            let cell = g.locate(p);
            let (lo, hi) = g.faces(cell, 1);
            assert!(lo <= p[1] && p[1] < hi, "y = {} in row {} of faces ({lo}, {hi})", p[1], cell[1]);
        }
        // Unchanged: rows that would all be the column width, a periodic y.
        let uniform = CellGrid::new([0.0, 0.0], [12.0, 40.0], [false, false], 4.0, 0);
        assert_eq!(uniform.clone().graded(4.0, 1.5, None, 1.0).count(), uniform.count());
        assert_eq!(
            CellGrid::new([0.0; 2], [12.0; 2], [true, true], 4.0, 0).graded(1.0, 1.5, None, 1.0).count(),
            [3, 3]
        );
    }

    #[test]
    fn capped_rows_grow_taller_than_wide_aloft() {
        // Rows from the column width (4) growing by 2 up to a cap of 20: 4, 8, 16, then 20 up to the top (100).
        let g = CellGrid::new([0.0, 0.0], [12.0, 100.0], [true, false], 4.0, 0).graded(4.0, 2.0, Some(20.0), 1.0);
        let faces: Vec<f64> = (0..g.count()[1] as u32).map(|r| g.faces([0, r], 1).1).collect();
        assert_eq!(&faces[..], &[4.0, 12.0, 28.0, 48.0, 68.0, 88.0, f64::INFINITY]);
        for k in 0..2000 {
            let p = [0.006 * k as f64, -3.0 + 0.0531 * k as f64];
            let (lo, hi) = g.faces(g.locate(p), 1);
            assert!(lo <= p[1] && p[1] < hi, "y = {} in faces ({lo}, {hi})", p[1]);
        }
    }

    #[test]
    fn crossing_moves_membership_and_wraps() {
        let mut g = CellGrid::new([0.0, 0.0], [3.0, 3.0], [true, true], 1.0, 3);
        let mut recs = vec![NIL; 3];
        for i in 0..3 {
            let c = g.locate([2.5, 0.5]);
            g.insert(&mut recs, i, c);
        }
        let shift = g.cross(&mut recs, 1, 0, true);
        assert_eq!(shift, -3.0);
        assert_eq!(g.cell_of(1), g.locate([0.5, 0.5]));
        assert_eq!(members(&g, &recs, g.locate([2.5, 0.5])), vec![0, 2]);
        assert_eq!(members(&g, &recs, [0, 0]), vec![1]);
        assert_eq!(g.cross(&mut recs, 2, 1, false), 3.0);
        assert_eq!(g.cell_of(2), g.locate([2.5, 2.5]));
        assert_eq!(members(&g, &recs, [2, 0]), vec![0]);
        assert_eq!(g.cross(&mut recs, 0, 1, false), 3.0);
        assert_eq!(members(&g, &recs, [2, 0]), Vec::<usize>::new());
        assert_eq!(members(&g, &recs, [2, 2]), vec![0, 2]);
        assert_eq!(g.minimum_image(0, 2.9), 2.9 - 3.0);
    }
}
