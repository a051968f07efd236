//! Seeded randomness for the simulation. No clocks, no OS entropy: the same
//! seed gives the same pane on every platform (native and wasm alike).

/// xoshiro256** seeded through SplitMix64 (the generator's authors'
/// recommendation). Small, fast, and its output is fixed by its definition,
/// so results do not change when a dependency updates.
#[derive(Clone, Debug)]
pub struct Rng {
    s: [u64; 4],
}

/// SplitMix64's increment (the golden ratio in 64 bits).
const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function: a 64-bit state mixed into its output.
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// One SplitMix64 step; also used as a stateless hash for the noise field.
pub(crate) fn splitmix64(x: u64) -> u64 {
    mix64(x.wrapping_add(GOLDEN))
}

/// A stateless hash of up to three integer coordinates to [0, 1) (24
/// bits): each coordinate times its own odd constant, xored into the seed,
/// mixed by `mix64`. For the jitter of the caps and the street's texture.
pub fn hash01(seed: u64, coords: &[u64]) -> f32 {
    const SPREAD: [u64; 3] = [GOLDEN, 0xC2B2_AE3D_27D4_EB4F, 0x1656_67B1_9E37_79F9];
    let z = coords.iter().zip(SPREAD).fold(seed, |z, (&c, k)| z ^ c.wrapping_mul(k));
    (mix64(z) >> 40) as f32 / (1u64 << 24) as f32
}

impl Rng {
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut s = [0u64; 4];
        for v in &mut s {
            x = x.wrapping_add(GOLDEN);
            *v = splitmix64(x);
        }
        Rng { s }
    }

    /// The generator's state, for snapshots.
    pub(crate) fn state(&self) -> [u64; 4] {
        self.s
    }

    /// A generator from a saved state; None for the all-zero state, which
    /// xoshiro never leaves.
    pub(crate) fn from_state(s: [u64; 4]) -> Option<Self> {
        (s != [0; 4]).then_some(Rng { s })
    }

    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) with 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    pub fn range_f64(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniform integer in [0, n).
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next_u64() >> 32) * n as u64 >> 32) as usize
    }

    /// Log-uniform in [lo, hi] (lo > 0): small drops are common, big ones rare,
    /// as in real rain.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        if hi <= lo {
            return lo;
        }
        (lo.ln() + (hi.ln() - lo.ln()) * self.next_f64()).exp()
    }

    /// A Poisson-distributed count with mean `lambda` (Knuth's method for small
    /// means, a rounded normal approximation for large ones).
    pub fn poisson(&mut self, lambda: f64) -> u64 {
        if lambda <= 0.0 {
            return 0;
        }
        if lambda < 30.0 {
            let l = (-lambda).exp();
            let mut k = 0u64;
            let mut p = 1.0;
            loop {
                p *= self.next_f64();
                if p <= l {
                    return k;
                }
                k += 1;
            }
        }
        // Box–Muller normal approximation.
        let u1 = self.next_f64().max(1e-300);
        let u2 = self.next_f64();
        let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        (lambda + z * lambda.sqrt()).round().max(0.0) as u64
    }
}
