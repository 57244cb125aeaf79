//! Tournament tree over discs: each leaf holds one disc's next event time, each internal node the index of the
//! earliest leaf below it (Marín & Cordero 1995). Update and minimum are O(log N) and O(1), with no tuning.

/// Complete binary tree of winners over `len` leaves.
///
/// Node k (1 ≤ k < 2P, P leaves rounded up to a power of two) caches its winner's time and index, so a replay
/// compares siblings without following indices; leaves sit at P + i, padding leaves at +∞.
#[derive(Clone, Debug)]
pub struct EventTree {
    leaves: usize,
    nodes: Vec<Entry>,
}

#[derive(Clone, Copy, Debug)]
struct Entry {
    time: f64,
    index: u32,
}

impl EventTree {
    /// A tree with `len` leaves, all at +∞.
    pub fn new(len: usize) -> Self {
        let leaves = len.max(1).next_power_of_two();
        let mut nodes = vec![Entry { time: f64::INFINITY, index: 0 }; 2 * leaves];
        for (i, leaf) in nodes[leaves..].iter_mut().enumerate() {
            leaf.index = i as u32;
        }
        for k in (1..leaves).rev() {
            nodes[k] = nodes[2 * k];
        }
        EventTree { leaves, nodes }
    }

    /// Set leaf `i` to time `t` and replay its matches up to the root.
    #[inline]
    pub fn update(&mut self, i: usize, t: f64) {
        let nodes = &mut self.nodes[..];
        let mut k = self.leaves + i;
        nodes[k].time = t;
        let mut winner = nodes[k];
        while k > 1 {
            let sibling = nodes[k ^ 1];
            // Ties go to the left (lower-index) subtree, so the order of simultaneous events is fixed.
            let left_is_k = k & 1 == 0;
            let sibling_wins = if left_is_k { sibling.time < winner.time } else { sibling.time <= winner.time };
            if sibling_wins {
                winner = sibling;
            }
            k >>= 1;
            let old = nodes[k];
            if old.index == winner.index && old.time == winner.time {
                // Nothing above this node can change.
                return;
            }
            nodes[k] = winner;
        }
    }

    /// Leaf with the earliest time (lowest index among ties).
    #[inline(always)]
    pub fn min(&self) -> usize {
        self.nodes[1].index as usize
    }

    /// Time of leaf `i`.
    #[inline(always)]
    pub fn time(&self, i: usize) -> f64 {
        self.nodes[self.leaves + i].time
    }

    /// Subtract `dt` from every time (clock re-basing); the order is unchanged.
    pub fn shift(&mut self, dt: f64) {
        for e in &mut self.nodes {
            e.time -= dt;
        }
    }

    /// Bytes held (for memory accounting).
    pub fn bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Entry>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute_min(times: &[f64]) -> usize {
        let mut best = 0;
        for (i, &t) in times.iter().enumerate() {
            if t < times[best] {
                best = i;
            }
        }
        best
    }

    #[test]
    fn tree_tracks_the_minimum_under_random_updates() {
        for n in [1usize, 2, 3, 5, 8, 13, 64, 100] {
            let mut tree = EventTree::new(n);
            let mut times = vec![f64::INFINITY; n];
            let mut s = 12345u64 + n as u64;
            for step in 0..5000 {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let i = (s >> 33) as usize % n;
                // Coarse values make ties frequent.
                let t = if step % 17 == 0 { f64::INFINITY } else { ((s >> 40) % 50) as f64 };
                tree.update(i, t);
                times[i] = t;
                let m = tree.min();
                assert_eq!(tree.time(m), times[brute_min(&times)], "n={n} step={step}");
                assert_eq!(m, brute_min(&times), "tie order n={n} step={step}");
            }
        }
    }

    #[test]
    fn shift_keeps_the_order() {
        let mut tree = EventTree::new(4);
        for (i, t) in [5.0, 3.0, 9.0, 4.0].into_iter().enumerate() {
            tree.update(i, t);
        }
        tree.shift(2.5);
        assert_eq!(tree.min(), 1);
        assert_eq!(tree.time(1), 0.5);
    }
}
