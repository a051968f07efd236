//! The affinity for water `f_ij ∈ [0, 1]` of each lattice point (Fig. 1),
//! from a seeded noise field standing for impurities on the glass.
//!
//! The field is fractal value noise: octaves of bilinearly interpolated
//! (smoothstep) random values on grids whose cell size starts at
//! `affinity_scale_cm` and halves down to the lattice pitch, each octave with
//! half the amplitude of the one before. The sum is mapped to an approximately
//! uniform `u ∈ [0, 1]` through its own mean and standard deviation (a
//! logistic approximation of the normal CDF), and then
//! `f = clamp(affinity_mean + affinity_contrast · (2u − 1), 0, 1)`.
//! So `contrast = 0` is clean, uniform glass and `contrast = 0.5` spreads
//! `f` evenly over `mean ± 0.5`. Fine octaves make neighbouring points differ
//! (meandering, eq. 2); coarse ones make patches where streams wander alike.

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

/// Generates the affinity field for a `width × height` lattice, row-major
/// (`index = j * width + i`).
pub fn generate(width: usize, height: usize, params: &Params, seed: u64) -> Vec<f32> {
    let n = width * height;
    let mut field = vec![0.0f32; n];
    // Cell sizes in lattice points, coarsest first, down to one point.
    let mut cells = Vec::new();
    let mut cell = (params.affinity_scale_cm / params.pitch_cm).max(1.0);
    while cell >= 1.0 && cells.len() < 10 {
        cells.push(cell);
        cell *= 0.5;
    }
    if cells.is_empty() {
        cells.push(1.0);
    }
    let seed = splitmix64(seed ^ 0x5EED_AFF1_u64);
    for j in 0..height {
        for i in 0..width {
            let mut sum = 0.0;
            let mut amp = 1.0;
            let mut norm = 0.0;
            for (o, &c) in cells.iter().enumerate() {
                // Offsets so that octaves do not share grid lines.
                let off = o as f32 * 17.31;
                sum += amp * value_noise(seed, o as u32, i as f32 / c + off, j as f32 / c + off);
                norm += amp;
                amp *= 0.5;
            }
            field[j * width + i] = sum / norm;
        }
    }
    // Map to an approximately uniform u via the field's own statistics.
    let mean = field.iter().map(|&v| v as f64).sum::<f64>() / n as f64;
    let var = field.iter().map(|&v| (v as f64 - mean).powi(2)).sum::<f64>() / n as f64;
    let sd = var.sqrt().max(1e-9);
    let (fm, fc) = (params.affinity_mean, params.affinity_contrast);
    for v in &mut field {
        let z = (*v as f64 - mean) / sd;
        let u = 1.0 / (1.0 + (-1.702 * z).exp());
        *v = (fm + fc * (2.0 * u as f32 - 1.0)).clamp(0.0, 1.0);
    }
    field
}
