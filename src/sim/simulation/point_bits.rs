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

    /// Whether any point in `k0..=k1` is wet.
    #[inline]
    pub(crate) fn any(&self, k0: usize, k1: usize) -> bool {
        let (w0, w1) = (k0 >> 6, k1 >> 6);
        let lo = !0u64 << (k0 & 63);
        let hi = !0u64 >> (63 - (k1 & 63));
        if w0 == w1 {
            return self.words[w0] & lo & hi != 0;
        }
        self.words[w0] & lo != 0 || self.words[w0 + 1..w1].iter().any(|&w| w != 0) || self.words[w1] & hi != 0
    }

    /// The wet points in `k0..=k1`, in order.
    pub(crate) fn ones(&self, k0: usize, k1: usize) -> impl Iterator<Item = usize> + '_ {
        let (w0, w1) = (k0 >> 6, k1 >> 6);
        (w0..=w1).flat_map(move |w| {
            let mut bits = self.words[w];
            if w == w0 {
                bits &= !0u64 << (k0 & 63);
            }
            if w == w1 {
                bits &= !0u64 >> (63 - (k1 & 63));
            }
            std::iter::from_fn(move || {
                (bits != 0).then(|| {
                    let b = bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    (w << 6) + b
                })
            })
        })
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
                assert_eq!(map.ones(k0, k1).collect::<Vec<_>>(), want, "{k0}..={k1}");
                assert_eq!(map.any(k0, k1), !want.is_empty(), "{k0}..={k1}");
            }
            assert_eq!(map.get(k0), wet.contains(&k0) && k0 != 5);
        }
    }
}
