//! Event queue: a calendar of time buckets with a small binary heap for the current bucket and an overflow list
//! for the far future (Paul 2007, as DynamO's bounded priority queue).
//!
//! Each disc has exactly one entry, its earliest event time. Inserting into a future bucket or the overflow is O(1)
//! (doubly linked lists in flat arrays); only the bucket being processed is ordered, in a heap that holds a few
//! entries. The bucket width follows the measured event rate, so the cost per event does not depend on N or on how
//! broad the spread of event times is (a gravity-driven bed has discs at rest on the base and discs in long flights).

/// No list neighbour.
const NIL: u32 = u32::MAX;
/// Where an entry sits, besides a bucket index.
const IDLE: u32 = u32::MAX;
const IN_HEAP: u32 = u32::MAX - 1;
const IN_OVERFLOW: u32 = u32::MAX - 2;

/// Events per bucket the width aims at.
pub(crate) const EVENTS_PER_BUCKET: f64 = 2.0;

/// One entry's links, together so that an update touches one record (and one bounds check) for them.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Link {
    /// List neighbours; for an entry in the heap, `prev` holds its heap position.
    next: u32,
    prev: u32,
    /// Bucket index (relative to `base`), or `IDLE`, `IN_HEAP`, `IN_OVERFLOW`.
    place: u32,
}

/// Calendar queue over `len` entries; an entry at +∞ is idle (in no list).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct EventQueue {
    time: Vec<f64>,
    #[serde(with = "three_arrays")]
    links: Vec<Link>,
    heads: Vec<u32>,
    overflow: u32,
    heap: Vec<u32>,
    /// Time of absolute bucket 0 and the bucket width.
    origin: f64,
    width: f64,
    inv_width: f64,
    /// Absolute bucket number of `heads[0]`, and of the bucket whose entries are in the heap.
    base: u64,
    current: u64,
}

impl EventQueue {
    /// A queue with `len` entries, all at +∞.
    ///
    /// ```
    /// use granular::engine::EventQueue;
    ///
    /// let mut q = EventQueue::new(3);
    /// for (i, t) in [(0, 2.5), (1, 0.5), (2, 1.5)] {
    ///     q.update(i, t);
    /// }
    /// assert_eq!(q.min(), 1);
    /// q.update(1, f64::INFINITY); // disc 1 has nothing ahead
    /// assert_eq!((q.min(), q.time(2)), (2, 1.5));
    /// ```
    pub fn new(len: usize) -> Self {
        let n = len.max(1);
        EventQueue {
            time: vec![f64::INFINITY; n],
            links: vec![Link { next: NIL, prev: NIL, place: IDLE }; n],
            heads: vec![NIL; n.max(16)],
            overflow: NIL,
            heap: Vec::with_capacity(16),
            origin: 0.0,
            width: 1.0,
            inv_width: 1.0,
            base: 0,
            current: 0,
        }
    }

    /// Time of entry `i`.
    #[inline(always)]
    pub fn time(&self, i: usize) -> f64 {
        self.time[i]
    }

    /// Absolute bucket number of time `t`: monotonic in `t`, so earlier times never sit in later buckets.
    #[inline(always)]
    fn bucket(&self, t: f64) -> u64 {
        // Through i64, whose saturating cast x86-64 does in one instruction and two fix-ups, where u64's takes
        // about fourteen: 0 below (and for NaN), i64::MAX from 2⁶³ buckets on. Still monotonic, so the order holds;
        // a bucket that far out is in the overflow either way.
        (((t - self.origin) * self.inv_width) as i64).max(0) as u64
    }

    /// Whether entry a comes before b: earlier, or as early with the lower index (a fixed order for ties).
    #[inline(always)]
    fn before(&self, a: u32, b: u32) -> bool {
        let (ta, tb) = (self.time[a as usize], self.time[b as usize]);
        ta < tb || (ta == tb && a < b)
    }

    /// Set entry `i` to time `t`.
    #[inline]
    pub fn update(&mut self, i: usize, t: f64) {
        let place = self.links[i].place;
        if place == IN_HEAP && t < f64::INFINITY && self.bucket(t) <= self.current {
            // Stays in the heap: re-key in place.
            let old = self.time[i];
            self.time[i] = t;
            let pos = self.links[i].prev as usize;
            if t < old {
                self.sift_up(pos)
            } else {
                self.sift_down(pos)
            }
            return;
        }
        self.remove(i);
        self.time[i] = t;
        self.insert(i);
    }

    fn insert(&mut self, i: usize) {
        let t = self.time[i];
        if t == f64::INFINITY {
            self.links[i].place = IDLE;
            return;
        }
        let b = self.bucket(t);
        if b <= self.current {
            self.links[i].place = IN_HEAP;
            self.links[i].prev = self.heap.len() as u32;
            self.heap.push(i as u32);
            self.sift_up(self.heap.len() - 1);
        } else if b - self.base < self.heads.len() as u64 {
            let k = (b - self.base) as usize;
            self.links[i].place = k as u32;
            self.push_front(i, k);
        } else {
            self.links[i].place = IN_OVERFLOW;
            let head = self.overflow;
            self.link_before(i, head);
            self.overflow = i as u32;
        }
    }

    #[inline(always)]
    fn push_front(&mut self, i: usize, k: usize) {
        let head = self.heads[k];
        self.link_before(i, head);
        self.heads[k] = i as u32;
    }

    #[inline(always)]
    fn link_before(&mut self, i: usize, head: u32) {
        self.links[i].next = head;
        self.links[i].prev = NIL;
        if head != NIL {
            self.links[head as usize].prev = i as u32;
        }
    }

    fn remove(&mut self, i: usize) {
        match self.links[i].place {
            IDLE => {}
            IN_HEAP => {
                let pos = self.links[i].prev as usize;
                let last = self.heap.pop().expect("entry is in the heap");
                if pos < self.heap.len() {
                    self.heap[pos] = last;
                    self.links[last as usize].prev = pos as u32;
                    self.sift_up(pos);
                    let pos = self.links[last as usize].prev as usize;
                    self.sift_down(pos);
                }
            }
            place => {
                let (p, n) = (self.links[i].prev, self.links[i].next);
                if n != NIL {
                    self.links[n as usize].prev = p;
                }
                if p != NIL {
                    self.links[p as usize].next = n;
                } else if place == IN_OVERFLOW {
                    self.overflow = n;
                } else {
                    self.heads[place as usize] = n;
                }
            }
        }
        self.links[i].place = IDLE;
    }

    fn sift_up(&mut self, mut pos: usize) {
        let item = self.heap[pos];
        while pos > 0 {
            let parent = (pos - 1) / 2;
            let p = self.heap[parent];
            if !self.before(item, p) {
                break;
            }
            self.heap[pos] = p;
            self.links[p as usize].prev = pos as u32;
            pos = parent;
        }
        self.heap[pos] = item;
        self.links[item as usize].prev = pos as u32;
    }

    fn sift_down(&mut self, mut pos: usize) {
        let item = self.heap[pos];
        let len = self.heap.len();
        loop {
            let left = 2 * pos + 1;
            if left >= len {
                break;
            }
            let right = left + 1;
            let child = if right < len && self.before(self.heap[right], self.heap[left]) { right } else { left };
            let c = self.heap[child];
            if !self.before(c, item) {
                break;
            }
            self.heap[pos] = c;
            self.links[c as usize].prev = pos as u32;
            pos = child;
        }
        self.heap[pos] = item;
        self.links[item as usize].prev = pos as u32;
    }

    /// Entry with the earliest time (lowest index among ties); any entry, at +∞, if all are idle.
    #[inline]
    pub fn min(&mut self) -> usize {
        loop {
            if let Some(&top) = self.heap.first() {
                return top as usize;
            }
            if !self.advance() {
                return 0;
            }
        }
    }

    /// Move on to the next non-empty bucket and heap its entries; false if every entry is idle.
    fn advance(&mut self) -> bool {
        let m = self.heads.len() as u64;
        loop {
            if self.current == u64::MAX {
                // Every remaining entry would be in the heap.
                return false;
            }
            self.current += 1;
            if self.current - self.base >= m {
                // A new year: every bucket is empty, so the calendar restarts at the overflow's earliest bucket.
                if self.overflow == NIL {
                    return false;
                }
                let mut earliest = u64::MAX;
                let mut j = self.overflow;
                while j != NIL {
                    earliest = earliest.min(self.bucket(self.time[j as usize]));
                    j = self.links[j as usize].next;
                }
                self.base = earliest.max(self.current);
                self.current = self.base;
                let mut j = self.overflow;
                self.overflow = NIL;
                while j != NIL {
                    let after = self.links[j as usize].next;
                    self.links[j as usize].place = IDLE;
                    self.insert(j as usize);
                    j = after;
                }
                if !self.heap.is_empty() {
                    return true;
                }
                continue;
            }
            let k = (self.current - self.base) as usize;
            let mut j = self.heads[k];
            if j == NIL {
                continue;
            }
            self.heads[k] = NIL;
            while j != NIL {
                let after = self.links[j as usize].next;
                self.links[j as usize].place = IN_HEAP;
                self.links[j as usize].prev = self.heap.len() as u32;
                self.heap.push(j);
                self.sift_up(self.heap.len() - 1);
                j = after;
            }
            return true;
        }
    }

    /// Subtract `dt` from every time (clock re-basing) and re-tune the bucket width to `width` (mean time between
    /// events × a few; ignored unless finite and positive). The order is unchanged.
    pub fn shift(&mut self, dt: f64, width: f64) {
        for t in &mut self.time {
            *t -= dt;
        }
        self.rebuild(width);
    }

    /// Re-bucket every entry from the earliest time, with bucket width `width` (kept if not finite and positive).
    pub fn rebuild(&mut self, width: f64) {
        if width.is_finite() && width > 0.0 {
            self.width = width;
            self.inv_width = 1.0 / width;
        }
        self.origin = self.time.iter().copied().fold(f64::INFINITY, f64::min);
        if !self.origin.is_finite() {
            self.origin = 0.0;
        }
        self.heads.fill(NIL);
        self.heap.clear();
        self.overflow = NIL;
        self.base = 0;
        self.current = 0;
        for i in 0..self.time.len() {
            self.links[i].place = IDLE;
            self.insert(i);
        }
    }

    /// A bucket width for entries that are all fresh predictions: their mean spread over `EVENTS_PER_BUCKET`
    /// entries per bucket.
    pub fn width_from_spread(&self) -> f64 {
        let (mut lo, mut sum, mut n) = (f64::INFINITY, 0.0, 0usize);
        for &t in &self.time {
            if t.is_finite() {
                lo = lo.min(t);
                sum += t;
                n += 1;
            }
        }
        if n == 0 {
            return f64::NAN;
        }
        EVENTS_PER_BUCKET * (sum / n as f64 - lo) / n as f64
    }

    /// A bucket width for `events` events seen over a time `span`.
    pub fn width_from_rate(span: f64, events: u64) -> f64 {
        EVENTS_PER_BUCKET * span / events.max(1) as f64
    }

    /// Bytes held (for memory accounting).
    pub fn bytes(&self) -> usize {
        self.time.capacity() * 8
            + self.links.capacity() * std::mem::size_of::<Link>()
            + self.heads.capacity() * 4
            + self.heap.capacity() * 4
    }
}

/// The links as checkpoints hold them: three arrays (next, previous, place), the layout of every earlier version
/// (postcard writes a tuple as its fields in order), so a checkpoint written before the links were one record
/// resumes.
mod three_arrays {
    use super::Link;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(links: &[Link], s: S) -> Result<S::Ok, S::Error> {
        let field = |f: fn(&Link) -> u32| links.iter().map(f).collect::<Vec<u32>>();
        (field(|l| l.next), field(|l| l.prev), field(|l| l.place)).serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Link>, D::Error> {
        let (next, prev, place) = <(Vec<u32>, Vec<u32>, Vec<u32>)>::deserialize(d)?;
        if next.len() != prev.len() || next.len() != place.len() {
            return Err(serde::de::Error::custom("the queue's link arrays differ in length"));
        }
        Ok(next.into_iter().zip(prev).zip(place).map(|((next, prev), place)| Link { next, prev, place }).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::SimRng;
    use rand::{RngExt, SeedableRng};

    fn brute_min(times: &[f64]) -> usize {
        let mut best = 0;
        for (i, &t) in times.iter().enumerate() {
            if t < times[best] {
                best = i;
            }
        }
        best
    }

    /// Times move forward as in a simulation: the minimum is popped and re-scheduled later, others are re-keyed
    /// anywhere at or after the current minimum, some to +∞ and back, with frequent ties and a broad spread.
    #[test]
    fn queue_tracks_the_minimum_under_random_updates() {
        for n in [1usize, 2, 3, 5, 8, 13, 64, 100, 1000] {
            for width in [1e-3, 0.37, 1.0, 50.0] {
                let mut q = EventQueue::new(n);
                let mut times = vec![f64::INFINITY; n];
                let mut s = SimRng::seed_from_u64(12345 + n as u64);
                let mut rand = move || s.random::<u64>() >> 11;
                for (i, t) in times.iter_mut().enumerate() {
                    *t = (rand() % 50) as f64;
                    q.update(i, *t);
                }
                q.rebuild(width);
                for step in 0..20_000 {
                    let m = q.min();
                    assert_eq!(q.time(m), times[brute_min(&times)], "n={n} width={width} step={step}");
                    if times[m].is_finite() {
                        assert_eq!(m, brute_min(&times), "tie order n={n} width={width} step={step}");
                    }
                    let now = if times[m].is_finite() { times[m] } else { 0.0 };
                    let r = rand();
                    let i = if r % 3 == 0 { m } else { (r >> 8) as usize % n };
                    let t = match (r >> 20) % 23 {
                        0 => f64::INFINITY,
                        1 => now,
                        2 => now + 1e6 * ((r >> 30) % 7) as f64,
                        _ => now + ((r >> 30) % 40) as f64 * 0.25,
                    };
                    q.update(i, t);
                    times[i] = t;
                    if step % 5000 == 4999 {
                        let dt = now * 0.5;
                        q.shift(dt, width * 2.0);
                        for x in &mut times {
                            *x -= dt;
                        }
                    }
                }
            }
        }
    }

    /// The layout of the queue before its links were one record, field by field (time, next, prev, place, heads,
    /// overflow, heap, origin, width, inv_width, base, current): a checkpoint holds it byte for byte.
    type ThreeArrays = (Vec<f64>, Vec<u32>, Vec<u32>, Vec<u32>, Vec<u32>, u32, Vec<u32>, f64, f64, f64, u64, u64);

    #[test]
    fn a_checkpoint_keeps_the_three_array_layout_of_earlier_versions() {
        let mut q = EventQueue::new(6);
        for (i, t) in [0.5, 3.0, f64::INFINITY, 0.7, 40.0, 0.6].into_iter().enumerate() {
            q.update(i, t);
        }
        q.rebuild(0.25);
        let _ = q.min();
        let bytes = postcard::to_stdvec(&q).unwrap();
        let old: ThreeArrays = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(old.1, q.links.iter().map(|l| l.next).collect::<Vec<_>>());
        assert_eq!(old.3, q.links.iter().map(|l| l.place).collect::<Vec<_>>());
        assert_eq!((old.6.clone(), old.11), (q.heap.clone(), q.current));
        assert_eq!(postcard::to_stdvec(&old).unwrap(), bytes, "the same bytes either way");
        let back: EventQueue = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(back.links, q.links);
        assert_eq!((back.heap.clone(), back.time.clone()), (q.heap.clone(), q.time.clone()));
    }

    #[test]
    fn shift_keeps_the_order() {
        let mut q = EventQueue::new(4);
        for (i, t) in [5.0, 3.0, 9.0, 4.0].into_iter().enumerate() {
            q.update(i, t);
        }
        q.shift(2.5, 1.0);
        assert_eq!(q.min(), 1);
        assert_eq!(q.time(1), 0.5);
    }

    #[test]
    fn all_idle_reports_infinity() {
        let mut q = EventQueue::new(3);
        q.update(1, 2.0);
        q.update(1, f64::INFINITY);
        let m = q.min();
        assert_eq!(q.time(m), f64::INFINITY);
    }
}
