//! Uniform cell grid with cell-crossing events.
//!
//! Cells are at least one largest diameter wide, so touching discs always sit in the same or adjacent cells.
//! Along a non-periodic axis the first and last cells extend to ±∞: a disc that flies arbitrarily high (an open
//! top) stays in the top row, so nothing is lost and memory never depends on how high discs go.

/// Cell grid over a rectangular domain, with per-cell member lists.
#[derive(Clone, Debug)]
pub struct CellGrid {
    origin: [f64; 2],
    length: [f64; 2],
    count: [usize; 2],
    width: [f64; 2],
    periodic: [bool; 2],
    members: Vec<Vec<u32>>,
    cell_of: Vec<u32>,
    slot_of: Vec<u32>,
}

/// The cells around one cell: flat index = row offset + column, each with the image shift of its members.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stencil {
    /// Column index and x shift.
    pub columns: [(usize, f64); 3],
    /// Row offset (row × columns per row) and y shift.
    pub rows: [(usize, f64); 3],
    pub ncol: u8,
    pub nrow: u8,
}

impl Stencil {
    /// Visit each stencil cell with its image shift.
    #[inline(always)]
    pub fn for_each(&self, mut visit: impl FnMut(u32, [f64; 2])) {
        for &(row, sy) in &self.rows[..self.nrow as usize] {
            for &(col, sx) in &self.columns[..self.ncol as usize] {
                visit((row + col) as u32, [sx, sy]);
            }
        }
    }
}

impl CellGrid {
    /// Grid over [origin, origin + length) with cells no narrower than `min_width`, for `discs` discs.
    ///
    /// A periodic axis needs at least three cells so that the 3 × 3 stencil holds no cell twice.
    pub fn new(origin: [f64; 2], length: [f64; 2], periodic: [bool; 2], min_width: f64, discs: usize) -> Self {
        let mut count = [1usize; 2];
        let mut width = [0.0; 2];
        for a in 0..2 {
            count[a] = ((length[a] / min_width).floor() as usize).max(1);
            width[a] = length[a] / count[a] as f64;
        }
        CellGrid {
            origin,
            length,
            count,
            width,
            periodic,
            members: vec![Vec::new(); count[0] * count[1]],
            cell_of: vec![u32::MAX; discs],
            slot_of: vec![0; discs],
        }
    }

    /// Cells along each axis.
    pub fn count(&self) -> [usize; 2] {
        self.count
    }

    /// Cell coordinate holding `p` along `axis` (clamped to the grid).
    fn coordinate(&self, axis: usize, p: f64) -> usize {
        let k = ((p - self.origin[axis]) / self.width[axis]).floor();
        if k < 0.0 { 0 } else { (k as usize).min(self.count[axis] - 1) }
    }

    /// Flat index of the cell that holds position `pos`.
    pub fn locate(&self, pos: [f64; 2]) -> u32 {
        (self.coordinate(1, pos[1]) * self.count[0] + self.coordinate(0, pos[0])) as u32
    }

    /// Cell of disc `i`.
    #[inline(always)]
    pub fn cell_of(&self, i: usize) -> u32 {
        self.cell_of[i]
    }

    /// Members of `cell`.
    #[inline(always)]
    pub fn members(&self, cell: u32) -> &[u32] {
        &self.members[cell as usize]
    }

    /// Put disc `i` into `cell`.
    pub fn insert(&mut self, i: usize, cell: u32) {
        let list = &mut self.members[cell as usize];
        self.slot_of[i] = list.len() as u32;
        list.push(i as u32);
        self.cell_of[i] = cell;
    }

    fn remove(&mut self, i: usize) {
        let cell = self.cell_of[i] as usize;
        let slot = self.slot_of[i] as usize;
        let list = &mut self.members[cell];
        list.swap_remove(slot);
        if let Some(&moved) = list.get(slot) {
            self.slot_of[moved as usize] = slot as u32;
        }
    }

    /// Lower and upper face of `cell` along `axis`; ±∞ for the outer faces of a non-periodic axis.
    #[inline(always)]
    pub fn faces(&self, cell: u32, axis: usize) -> (f64, f64) {
        let k = if axis == 0 { cell as usize % self.count[0] } else { cell as usize / self.count[0] };
        let lo = self.origin[axis] + k as f64 * self.width[axis];
        let hi = self.origin[axis] + (k + 1) as f64 * self.width[axis];
        if self.periodic[axis] {
            (lo, hi)
        } else {
            (if k == 0 { f64::NEG_INFINITY } else { lo }, if k + 1 == self.count[axis] { f64::INFINITY } else { hi })
        }
    }

    /// Move disc `i` one cell along `axis` (upwards if `up`). Returns the shift to apply to its position when it
    /// wraps around a periodic axis (zero otherwise).
    pub fn cross(&mut self, i: usize, axis: usize, up: bool) -> f64 {
        let cell = self.cell_of[i] as usize;
        let (mut k, other) = if axis == 0 {
            (cell % self.count[0], cell / self.count[0])
        } else {
            (cell / self.count[0], cell % self.count[0])
        };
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
        let target = if axis == 0 { other * self.count[0] + k } else { k * self.count[0] + other };
        self.remove(i);
        self.insert(i, target as u32);
        shift
    }

    /// The 3 × 3 stencil around `cell` as its (up to) three columns and three rows, with periodic image shifts.
    #[inline(always)]
    pub fn stencil(&self, cell: u32) -> Stencil {
        let cx = cell as usize % self.count[0];
        let cy = cell as usize / self.count[0];
        let mut st = Stencil { columns: [(0, 0.0); 3], rows: [(0, 0.0); 3], ncol: 0, nrow: 0 };
        st.ncol = self.axis_stencil(0, cx, &mut st.columns) as u8;
        st.nrow = self.axis_stencil(1, cy, &mut st.rows) as u8;
        for r in &mut st.rows[..st.nrow as usize] {
            r.0 *= self.count[0];
        }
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
        if self.periodic[axis] { d - self.length[axis] * (d / self.length[axis]).round() } else { d }
    }

    /// Heap bytes held (for memory accounting).
    pub fn bytes(&self) -> usize {
        self.members.iter().map(|m| m.capacity() * 4 + 24).sum::<usize>() + self.cell_of.len() * 8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_wraps_with_image_shifts() {
        let g = CellGrid::new([0.0, 0.0], [10.0, 10.0], [true, true], 1.0, 0);
        assert_eq!(g.count(), [10, 10]);
        let mut cells = vec![];
        g.stencil(0).for_each(|c, s| cells.push((c, s)));
        assert_eq!(cells.len(), 9);
        assert!(cells.contains(&(99, [-10.0, -10.0])));
        assert!(cells.contains(&(1, [0.0, 0.0])));
    }

    #[test]
    fn open_axis_has_unbounded_end_cells_and_no_wrap() {
        let g = CellGrid::new([0.0, 0.0], [10.0, 4.0], [true, false], 1.0, 0);
        let top = g.locate([5.5, 1e300]);
        assert_eq!(top as usize / 10, 3);
        assert_eq!(g.faces(top, 1), (3.0, f64::INFINITY));
        assert_eq!(g.faces(g.locate([0.5, -7.0]), 1), (f64::NEG_INFINITY, 1.0));
        let mut len = 0;
        g.stencil(top).for_each(|_, _| len += 1);
        assert_eq!(len, 6);
    }

    #[test]
    fn crossing_moves_membership_and_wraps() {
        let mut g = CellGrid::new([0.0, 0.0], [3.0, 3.0], [true, true], 1.0, 2);
        g.insert(0, g.locate([2.5, 0.5]));
        g.insert(1, g.locate([2.5, 0.5]));
        let shift = g.cross(0, 0, true);
        assert_eq!(shift, -3.0);
        assert_eq!(g.cell_of(0), g.locate([0.5, 0.5]));
        assert_eq!(g.members(g.locate([2.5, 0.5])), &[1]);
        assert_eq!(g.cross(1, 1, false), 3.0);
        assert_eq!(g.cell_of(1), g.locate([2.5, 2.5]));
        assert_eq!(g.minimum_image(0, 2.9), 2.9 - 3.0);
    }
}
