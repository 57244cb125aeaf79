//! Neighbour lists with shell events (Smallenburg, Eur. Phys. J. E 45, 22 (2022)), the alternative to cell-crossing
//! events for dense gases (`domain.neighbour_shell`).
//!
//! Each disc carries a shell centred where its list was last built: a ball of radius δ (a disc's circle) in
//! gravity-free flight, where leaving it is a quadratic's root, or under gravity a cube of half-width δ (a disc's
//! square), left at the first of its faces. Its
//! list holds every disc whose shell, grown by the two radii, overlaps its own: no other disc can touch it while
//! both stay inside their shells. Lists are symmetric, so a disc that rebuilds its list also enters or leaves its
//! neighbours'. A disc leaving its shell is an event (counted with the cell crossings): it is brought into the
//! primary box along periodic axes, and rebuilds its list from the cell grid, which holds discs by shell centre, so
//! the grid changes only then and cell crossings disappear. Each entry carries the periodic image its partner is
//! seen through (a code into a table of 3ᵈ shifts), fixed until one of the two rebuilds, so a prediction needs no
//! minimum-image arithmetic.

use super::cells::{CellGrid, Member};
use crate::types::LIST_MARGIN;
use crate::types::math::{DIM, Vector};
use serde::{Deserialize, Serialize};

/// Bits of an entry holding its image code (3ᵈ ≤ 27 codes); the partner's index is the rest.
const CODE_BITS: u32 = 5;

/// Number of image codes, 3ᵈ.
const CODES: usize = 3usize.pow(DIM as u32);

/// The neighbour lists of every disc and the shells they were built for.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NeighbourLists {
    shell: f64,
    /// Round shells (a disc's circle, a sphere's ball of radius δ; gravity-free flight, where the exit is a
    /// quadratic's root) or square ones (half-width δ, an exit per axis under gravity).
    round: bool,
    centre: Vec<Vector>,
    /// Per disc: entries `partner << CODE_BITS | image code`.
    members: Flat,
    /// Image shift of each code: the partner is seen at its position plus this.
    shifts: Vec<Vector>,
}

/// Every disc's list in one array, `stride` slots per disc (doubled when a list outgrows it), so that a prediction
/// walks one contiguous stretch and a rebuild touches no allocator. Stored in checkpoints as one sequence per disc,
/// the layout of the lists' earlier form (a vector each), so old checkpoints resume.
#[derive(Clone, Debug, Default)]
struct Flat {
    stride: usize,
    len: Vec<u32>,
    slots: Vec<u32>,
}

impl Flat {
    fn new(n: usize) -> Self {
        const FIRST_STRIDE: usize = 16;
        Flat { stride: FIRST_STRIDE, len: vec![0; n], slots: vec![0; n * FIRST_STRIDE] }
    }

    #[inline(always)]
    fn of(&self, i: usize) -> &[u32] {
        let at = i * self.stride;
        &self.slots[at..at + self.len[i] as usize]
    }

    #[inline(always)]
    fn push(&mut self, i: usize, e: u32) {
        let k = self.len[i] as usize;
        if k == self.stride {
            self.grow();
        }
        self.slots[i * self.stride + k] = e;
        self.len[i] += 1;
    }

    /// Remove list `i`'s first entry that `hit` picks, moving its last entry into the gap.
    #[inline(always)]
    fn swap_remove_first(&mut self, i: usize, hit: impl Fn(u32) -> bool) {
        if let Some(k) = self.of(i).iter().position(|&x| hit(x)) {
            let (at, last) = (i * self.stride, self.len[i] as usize - 1);
            self.slots[at + k] = self.slots[at + last];
            self.len[i] -= 1;
        }
    }

    fn clear(&mut self, i: usize) {
        self.len[i] = 0;
    }

    /// Twice the stride, every list copied to its new place.
    #[cold]
    fn grow(&mut self) {
        let stride = 2 * self.stride;
        let mut slots = vec![0; self.len.len() * stride];
        for (i, &n) in self.len.iter().enumerate() {
            slots[i * stride..i * stride + n as usize].copy_from_slice(self.of(i));
        }
        (self.stride, self.slots) = (stride, slots);
    }

    fn bytes(&self) -> usize {
        (self.len.capacity() + self.slots.capacity()) * 4
    }
}

impl Serialize for Flat {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq((0..self.len.len()).map(|i| self.of(i)))
    }
}

impl<'de> Deserialize<'de> for Flat {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let lists = Vec::<Vec<u32>>::deserialize(d)?;
        let mut flat = Flat::new(lists.len());
        for (i, list) in lists.iter().enumerate() {
            for &e in list {
                flat.push(i, e);
            }
        }
        Ok(flat)
    }
}

impl NeighbourLists {
    /// Empty lists for shells of half-width `shell` around `centres`, in a domain of size `length`.
    pub fn new(shell: f64, round: bool, centres: Vec<Vector>, length: Vector) -> Self {
        let n = centres.len();
        let shifts = (0..CODES)
            .map(|code| std::array::from_fn(|a| (((code / 3usize.pow(a as u32)) % 3) as f64 - 1.0) * length[a]))
            .collect();
        NeighbourLists { shell, round, centre: centres, members: Flat::new(n), shifts }
    }

    /// Largest partner index an entry can hold.
    pub const MAX_DISCS: usize = (u32::MAX >> CODE_BITS) as usize;

    /// Half-width of the shells.
    #[inline(always)]
    pub fn shell(&self) -> f64 {
        self.shell
    }

    /// Whether the shells are round (else square).
    #[inline(always)]
    pub fn round(&self) -> bool {
        self.round
    }

    /// Centre of disc `i`'s shell.
    #[inline(always)]
    pub fn centre(&self, i: usize) -> Vector {
        self.centre[i]
    }

    /// Disc `i`'s neighbours as (index, image shift): the partner is seen at its position plus the shift.
    #[inline(always)]
    pub fn of(&self, i: usize) -> impl Iterator<Item = (usize, &Vector)> {
        self.members
            .of(i)
            .iter()
            .map(|&e| ((e >> CODE_BITS) as usize, &self.shifts[(e & ((1 << CODE_BITS) - 1)) as usize]))
    }

    /// Rebuild disc `i`'s list for a shell centred at `centre` (inside the primary box): leave the old neighbours'
    /// lists, move to the centre's cell, and enter the lists of the discs of the stencil whose shells can touch
    /// the new one.
    pub fn rebuild<M: Member>(&mut self, grid: &mut CellGrid, discs: &mut [M], radius: impl Fn(&M) -> f64, i: usize) {
        for k in 0..self.members.of(i).len() {
            let partner = (self.members.of(i)[k] >> CODE_BITS) as usize;
            self.members.swap_remove_first(partner, |x| (x >> CODE_BITS) as usize == i);
        }
        self.members.clear(i);
        let centre = self.centre[i];
        let cell = grid.locate(centre);
        if cell != grid.cell_of(i) {
            grid.relocate(discs, i, cell);
        }
        let (ri, reach, round) = (radius(&discs[i]), self.reach(), self.round);
        let (centres, members) = (&self.centre, &mut self.members);
        grid.around(cell).for_each(|c, shift| {
            grid.for_each_member(c, discs, |j, dj| {
                let cj = centres[j];
                let r: Vector = std::array::from_fn(|a| centre[a] - cj[a] - shift[a]);
                if j != i && can_touch(r, reach, ri + radius(dj), round) {
                    let code = code_of(shift);
                    members.push(i, entry(j, code));
                    members.push(j, entry(i, CODES - 1 - code));
                }
            });
        });
    }

    /// Set disc `i`'s shell centre (before [`NeighbourLists::rebuild`]).
    #[inline(always)]
    pub fn recentre(&mut self, i: usize, centre: Vector) {
        self.centre[i] = centre;
    }

    /// Build every list from scratch (discs already in the grid by their shell centres).
    pub fn build_all<M: Member>(&mut self, grid: &CellGrid, discs: &[M], radius: impl Fn(&M) -> f64) {
        self.members = Flat::new(discs.len());
        let (reach, round) = (self.reach(), self.round);
        let (centres, members) = (&self.centre, &mut self.members);
        for i in 0..discs.len() {
            let (ci, ri) = (centres[i], radius(&discs[i]));
            grid.around(grid.cell_of(i)).for_each(|c, shift| {
                grid.for_each_member(c, discs, |j, dj| {
                    let cj = centres[j];
                    let r: Vector = std::array::from_fn(|a| ci[a] - cj[a] - shift[a]);
                    if j > i && can_touch(r, reach, ri + radius(dj), round) {
                        let code = code_of(shift);
                        members.push(i, entry(j, code));
                        members.push(j, entry(i, CODES - 1 - code));
                    }
                });
            });
        }
    }

    /// Twice the list shells' half-width: the largest centre separation, per axis, that needs no gap.
    fn reach(&self) -> f64 {
        2.0 * self.shell * (1.0 + LIST_MARGIN)
    }

    /// Heap bytes held.
    pub fn bytes(&self) -> usize {
        self.centre.capacity() * std::mem::size_of::<Vector>()
            + self.members.bytes()
            + self.shifts.capacity() * std::mem::size_of::<Vector>()
    }
}

#[inline(always)]
fn entry(j: usize, code: usize) -> u32 {
    ((j as u32) << CODE_BITS) | code as u32
}

/// The code of an image shift of the stencil (each component −L, 0 or +L): Σₐ (sign + 1) 3ᵃ.
#[inline(always)]
fn code_of(shift: Vector) -> usize {
    (0..DIM)
        .map(|a| {
            (if shift[a] < 0.0 {
                0
            } else if shift[a] > 0.0 {
                2
            } else {
                1
            }) * 3usize.pow(a as u32)
        })
        .sum()
}

/// Whether two shells with centre separation `r` can hold touching discs of contact distance `contact`: round
/// shells, |r| ≤ contact + reach; square ones, the gap between the two squares (cubes), each grown to `reach` per
/// axis, no longer than `contact`.
#[inline(always)]
fn can_touch(r: Vector, reach: f64, contact: f64, round: bool) -> bool {
    if round {
        let far = contact + reach;
        return r.iter().map(|x| x * x).sum::<f64>() <= far * far;
    }
    let gap: f64 = r.iter().map(|x| (x.abs() - reach).max(0.0).powi(2)).sum();
    gap <= contact * contact
}

#[cfg(test)]
mod tests {
    use super::Flat;

    /// The flat lists as a vector each would hold them, through growth and removals, and stored byte for byte as
    /// the vectors were (so checkpoints written before the flat layout resume).
    #[test]
    fn flat_lists_are_a_vector_each_in_behaviour_and_in_checkpoints() {
        let n = 7;
        let (mut flat, mut vecs) = (Flat::new(n), vec![Vec::<u32>::new(); n]);
        let mut state = 12345u64;
        for step in 0..5000u32 {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let i = (state >> 33) as usize % n;
            match (state >> 40) % 5 {
                0 if !vecs[i].is_empty() => {
                    let x = vecs[i][(state >> 45) as usize % vecs[i].len()];
                    flat.swap_remove_first(i, |e| e == x);
                    let k = vecs[i].iter().position(|&e| e == x).unwrap();
                    vecs[i].swap_remove(k);
                }
                1 if step % 97 == 0 => {
                    flat.clear(i);
                    vecs[i].clear();
                }
                _ => {
                    flat.push(i, step % 50);
                    vecs[i].push(step % 50);
                }
            }
            assert_eq!(flat.of(i), vecs[i].as_slice(), "step {step}");
        }
        assert!(flat.stride > 16, "the lists outgrew the first stride ({})", flat.stride);
        let bytes = postcard::to_allocvec(&flat).unwrap();
        assert_eq!(bytes, postcard::to_allocvec(&vecs).unwrap(), "the checkpoint layout of a vector per list");
        let back: Flat = postcard::from_bytes(&bytes).unwrap();
        assert!((0..n).all(|i| back.of(i) == vecs[i].as_slice()), "read back");
    }
}
