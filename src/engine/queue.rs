//! Tournament tree over discs: each leaf holds one disc's next event time, each internal node the index of the
//! earliest leaf below it (Marín & Cordero 1995). Update and minimum are O(log N) and O(1), with no tuning.

/// Complete binary tree of winners over `len` leaves.
#[derive(Clone, Debug)]
pub struct EventTree {
    /// Leaf count rounded up to a power of two.
    leaves: usize,
    /// `nodes[k]` for 1 ≤ k < leaves is the winning leaf of the subtree at k.
    nodes: Vec<u32>,
    /// Event time of each leaf; padding leaves stay at +∞.
    times: Vec<f64>,
}

impl EventTree {
    /// A tree with `len` leaves, all at +∞.
    pub fn new(len: usize) -> Self {
        let leaves = len.max(1).next_power_of_two();
        let mut tree = EventTree {
            leaves,
            nodes: vec![0; leaves.max(2)],
            times: vec![f64::INFINITY; leaves],
        };
        for k in (1..leaves).rev() {
            tree.nodes[k] = tree.winner_below(k);
        }
        tree
    }

    #[inline(always)]
    fn child_winner(&self, c: usize) -> u32 {
        if c >= self.leaves {
            (c - self.leaves) as u32
        } else {
            self.nodes[c]
        }
    }

    #[inline(always)]
    fn winner_below(&self, k: usize) -> u32 {
        let a = self.child_winner(2 * k);
        let b = self.child_winner(2 * k + 1);
        // Ties go to the lower index, so the order of simultaneous events is fixed.
        if self.times[b as usize] < self.times[a as usize] {
            b
        } else {
            a
        }
    }

    /// Set leaf `i` to time `t` and replay its matches up to the root.
    #[inline]
    pub fn update(&mut self, i: usize, t: f64) {
        self.times[i] = t;
        let mut k = (i + self.leaves) >> 1;
        while k >= 1 {
            self.nodes[k] = self.winner_below(k);
            k >>= 1;
        }
    }

    /// Leaf with the earliest time (lowest index among ties).
    #[inline(always)]
    pub fn min(&self) -> usize {
        if self.leaves == 1 {
            0
        } else {
            self.nodes[1] as usize
        }
    }

    /// Time of leaf `i`.
    #[inline(always)]
    pub fn time(&self, i: usize) -> f64 {
        self.times[i]
    }

    /// Subtract `dt` from every finite time (clock re-basing); the order is unchanged.
    pub fn shift(&mut self, dt: f64) {
        for t in &mut self.times {
            *t -= dt;
        }
    }

    /// Bytes held per leaf slot (for memory accounting).
    pub fn bytes(&self) -> usize {
        self.nodes.len() * 4 + self.times.len() * 8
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
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let i = (s >> 33) as usize % n;
                // Coarse values make ties frequent.
                let t = if step % 17 == 0 {
                    f64::INFINITY
                } else {
                    ((s >> 40) % 50) as f64
                };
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
