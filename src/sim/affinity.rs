//! The affinity for water `f_ij ∈ [0, 1]` of each lattice point (Fig. 1),
//! from a seeded noise field standing for impurities on the glass.
//!
//! `f` enters the model twice: eq. 2 compares it between the three points
//! below a droplet (meandering), and eq. 3 scales the water left behind by it
//! (so the mean of `f` along a path sets how far a droplet runs). Fig. 8's
//! claim, that heavier droplets make longer streams, holds only where that
//! path mean is about the same in every column; the meandering of Figs. 9–11
//! needs neighbouring points to differ by more than `w1(0)/w1(±1)` (25 % with
//! Table 1). So the contrast lives at the finest scale, where a path averages
//! it out, and the coarse scale varies only how strong that contrast is:
//!
//! `f = clamp(mean + contrast · (½ + ½·c) · (2u − 1), 0, 1)`
//!
//! - `u ∈ [0, 1]`: an independent uniform value per lattice point, the
//!   microscopic impurities that decide each move of eq. 2;
//! - `c ∈ [0, 1]`: fractal value noise (octaves of smoothstep-interpolated
//!   values on grids from `affinity_scale_cm` down to two pitches, each half
//!   the amplitude of the one before), mapped to uniform through its own mean
//!   and standard deviation: patches of rougher glass, where streams meander
//!   more, beside cleaner glass where they run straighter.
//!
//! The mean of `f` is `affinity_mean` in every patch, so eq. 3 takes the same
//! share everywhere on average. `contrast = 0` is clean, uniform glass. With
//! the contrast in 4 cm patches of `f` itself the path mean would differ
//! threefold between columns and outweigh the mass: Fig. 8 would come out
//! nearly unordered.

use super::rng::splitmix64;
use super::Params;

fn lattice_value(seed: u64, octave: u32, x: i64, y: i64) -> f32 {
    let h = splitmix64(
        seed ^ (octave as u64).wrapping_mul(0xA24B_AED4_963E_E407)
            ^ (x as u64).wrapping_mul(0x9FB2_1C65_1E98_DF25)
            ^ (y as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93),
    );
    (h >> 40) as f32 / (1u64 << 24) as f32
}

fn smooth(t: f32) -> f32 {
    t * t * (3.0 - 2.0 * t)
}

fn value_noise(seed: u64, octave: u32, x: f32, y: f32) -> f32 {
    let x0 = x.floor();
    let y0 = y.floor();
    let (tx, ty) = (smooth(x - x0), smooth(y - y0));
    let (xi, yi) = (x0 as i64, y0 as i64);
    let a = lattice_value(seed, octave, xi, yi);
    let b = lattice_value(seed, octave, xi + 1, yi);
    let c = lattice_value(seed, octave, xi, yi + 1);
    let d = lattice_value(seed, octave, xi + 1, yi + 1);
    let top = a + (b - a) * tx;
    let bottom = c + (d - c) * tx;
    top + (bottom - top) * ty
}

/// Fractal value noise over the lattice at the given cell sizes (lattice
/// points, coarsest first), mapped to approximately uniform values in [0, 1].
fn fractal(seed: u64, width: usize, height: usize, cells: &[f32]) -> Vec<f32> {
    let mut field = vec![0.0f32; width * height];
    for j in 0..height {
        for i in 0..width {
            let (mut sum, mut amp, mut norm) = (0.0, 1.0, 0.0);
            for (o, &c) in cells.iter().enumerate() {
                // Offsets so that octaves do not share grid lines.
                let off = o as f32 * 17.31;
                sum += amp * value_noise(seed, o as u32 + 1, i as f32 / c + off, j as f32 / c + off);
                norm += amp;
                amp *= 0.5;
            }
            field[j * width + i] = sum / norm;
        }
    }
    to_uniform(&mut field);
    field
}

/// Maps a field to approximately uniform values in [0, 1] through its own
/// mean and standard deviation (a logistic fit of the normal CDF).
fn to_uniform(field: &mut [f32]) {
    let n = field.len().max(1) as f64;
    let mean = field.iter().map(|&v| v as f64).sum::<f64>() / n;
    let var = field.iter().map(|&v| (v as f64 - mean).powi(2)).sum::<f64>() / n;
    let sd = var.sqrt().max(1e-9);
    for v in field {
        let z = (*v as f64 - mean) / sd;
        *v = (1.0 / (1.0 + (-1.702 * z).exp())) as f32;
    }
}

/// Generates the affinity field for a `width × height` lattice, row-major
/// (`index = j * width + i`).
pub fn generate(width: usize, height: usize, params: &Params, seed: u64) -> Vec<f32> {
    let seed = splitmix64(seed ^ 0x5EED_AFF1_u64);
    // Patch sizes in lattice points, coarsest first, down to two points (the
    // single-point scale is the fine noise's).
    let mut cells = Vec::new();
    let mut cell = params.affinity_scale_cm / params.pitch_cm;
    while cell >= 2.0 && cells.len() < 10 {
        cells.push(cell);
        cell *= 0.5;
    }
    if cells.is_empty() {
        cells.push(2.0);
    }
    let patches = fractal(seed, width, height, &cells);
    let (fm, fc) = (params.affinity_mean, params.affinity_contrast);
    let mut field = patches;
    for (k, f) in field.iter_mut().enumerate() {
        let (i, j) = ((k % width) as i64, (k / width) as i64);
        let u = lattice_value(seed, 0, i, j);
        let strength = 0.5 + 0.5 * *f;
        *f = (fm + fc * strength * (2.0 * u - 1.0)).clamp(0.0, 1.0);
    }
    field
}
