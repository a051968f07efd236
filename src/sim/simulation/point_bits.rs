//! A yes or no for every lattice point, one bit a point in the lattice's own
//! order. The hot loops ask "is there water here?" far more often than "how
//! much?" (eq. 2's water ahead for every running droplet each sub-step, the
//! squares that coalescence and landing rain search), and a bit map of a
//! 1024² lattice (128 KiB) stays in a core's cache where the masses (8 MiB)
//! do not; the points a large lattice's running droplets touch then spread
//! over fewer pages of memory.

#[derive(Clone, Debug)]
pub(crate) struct PointBits {
    words: Vec<u64>,
}

impl PointBits {
    pub(crate) fn new(points: usize) -> PointBits {
        PointBits {
            words: vec![0; points.div_ceil(64)],
        }
    }

    #[inline]
    pub(crate) fn set(&mut self, k: usize) {
        self.words[k >> 6] |= 1 << (k & 63);
    }

    #[inline]
    pub(crate) fn clear(&mut self, k: usize) {
        self.words[k >> 6] &= !(1 << (k & 63));
    }

    #[inline]
    pub(crate) fn get(&self, k: usize) -> bool {
        self.words[k >> 6] >> (k & 63) & 1 != 0
    }

    /// Asks for the word that holds point `k` (see `running::prefetch`).
    #[inline(always)]
    pub(crate) fn prefetch(&self, k: usize) {
        super::running::prefetch(&self.words, k >> 6);
    }

    /// Whether any point in `k0..=k1` is set, for a span of at most 65
    /// points (two words at most): eq. 2's three points ahead.
    #[inline]
    pub(crate) fn any_near(&self, k0: usize, k1: usize) -> bool {
        debug_assert!(k0 <= k1 && k1 - k0 <= 64);
        let (w0, w1) = (k0 >> 6, k1 >> 6);
        let lo = !0u64 << (k0 & 63);
        let hi = !0u64 >> (63 - (k1 & 63));
        if w0 == w1 {
            self.words[w0] & lo & hi != 0
        } else {
            self.words[w0] & lo != 0 || self.words[w1] & hi != 0
        }
    }

    /// Calls `f` with each point set in `k0..=k1`, in order.
    #[inline]
    pub(crate) fn for_each_one(&self, k0: usize, k1: usize, mut f: impl FnMut(usize)) {
        let (w0, w1) = (k0 >> 6, k1 >> 6);
        for (w, &word) in self.words[w0..=w1].iter().enumerate() {
            let w = w0 + w;
            let mut bits = word;
            if w == w0 {
                bits &= !0u64 << (k0 & 63);
            }
            if w == w1 {
                bits &= !0u64 >> (63 - (k1 & 63));
            }
            while bits != 0 {
                f((w << 6) + bits.trailing_zeros() as usize);
                bits &= bits - 1;
            }
        }
    }

    /// The points set in `k0..=k1`, in order.
    #[cfg(test)]
    fn ones(&self, k0: usize, k1: usize) -> Vec<usize> {
        let mut out = Vec::new();
        self.for_each_one(k0, k1, |k| out.push(k));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_find_exactly_the_set_points_in_order() {
        let n = 300;
        let wet: Vec<usize> = (0..n).filter(|k| (k * 7919) % 13 < 3).collect();
        let mut map = PointBits::new(n);
        for &k in &wet {
            map.set(k);
        }
        map.set(5);
        map.clear(5);
        for k0 in 0..n {
            for k1 in k0..n.min(k0 + 140) {
                let want: Vec<usize> = wet.iter().copied().filter(|&k| k0 <= k && k <= k1 && k != 5).collect();
                assert_eq!(map.ones(k0, k1), want, "{k0}..={k1}");
                if k1 - k0 <= 64 {
                    assert_eq!(map.any_near(k0, k1), !want.is_empty(), "{k0}..={k1}");
                }
            }
            assert_eq!(map.get(k0), wet.contains(&k0) && k0 != 5);
        }
    }
}
