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
    members: Vec<Vec<u32>>,
    /// Image shift of each code: the partner is seen at its position plus this.
    shifts: Vec<Vector>,
}

impl NeighbourLists {
    /// Empty lists for shells of half-width `shell` around `centres`, in a domain of size `length`.
    pub fn new(shell: f64, round: bool, centres: Vec<Vector>, length: Vector) -> Self {
        let n = centres.len();
        let shifts = (0..CODES)
            .map(|code| std::array::from_fn(|a| (((code / 3usize.pow(a as u32)) % 3) as f64 - 1.0) * length[a]))
            .collect();
        NeighbourLists { shell, round, centre: centres, members: vec![Vec::new(); n], shifts }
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
        self.members[i]
            .iter()
            .map(|&e| ((e >> CODE_BITS) as usize, &self.shifts[(e & ((1 << CODE_BITS) - 1)) as usize]))
    }

    /// Rebuild disc `i`'s list for a shell centred at `centre` (inside the primary box): leave the old neighbours'
    /// lists, move to the centre's cell, and enter the lists of the discs of the stencil whose shells can touch
    /// the new one.
    pub fn rebuild<M: Member>(&mut self, grid: &mut CellGrid, discs: &mut [M], radius: impl Fn(&M) -> f64, i: usize) {
        let mut list = std::mem::take(&mut self.members[i]);
        for &e in &list {
            let theirs = &mut self.members[(e >> CODE_BITS) as usize];
            if let Some(k) = theirs.iter().position(|&x| (x >> CODE_BITS) as usize == i) {
                theirs.swap_remove(k);
            }
        }
        list.clear();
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
                    list.push(entry(j, code));
                    members[j].push(entry(i, CODES - 1 - code));
                }
            });
        });
        self.members[i] = list;
    }

    /// Set disc `i`'s shell centre (before [`NeighbourLists::rebuild`]).
    #[inline(always)]
    pub fn recentre(&mut self, i: usize, centre: Vector) {
        self.centre[i] = centre;
    }

    /// Build every list from scratch (discs already in the grid by their shell centres).
    pub fn build_all<M: Member>(&mut self, grid: &CellGrid, discs: &[M], radius: impl Fn(&M) -> f64) {
        for m in &mut self.members {
            m.clear();
        }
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
                        members[i].push(entry(j, code));
                        members[j].push(entry(i, CODES - 1 - code));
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
            + self.members.capacity() * std::mem::size_of::<Vec<u32>>()
            + self.members.iter().map(|m| m.capacity() * 4).sum::<usize>()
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
