//! How far one picture is from another, as the anti-aliasing is measured:
//! per pixel the mean of the three channels' absolute differences in 8-bit
//! sRGB, and over the picture their mean, their 99th percentile and the
//! share of pixels off by more than 16/255. `rainpane-still --compare`
//! prints it against a ground truth made with `--supersample`.

use image::RgbaImage;

/// A picture's distance from another (`ImageError::between`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageError {
    /// The mean over pixels, /255.
    pub mean: f64,
    /// The 99th percentile over pixels, /255 (to a third of a level).
    pub p99: f64,
    /// The share of pixels off by more than 16/255, 0..1.
    pub over16: f64,
}

impl ImageError {
    /// `a` against `b`; they must be the same size.
    pub fn between(a: &RgbaImage, b: &RgbaImage) -> Result<ImageError, String> {
        if a.dimensions() != b.dimensions() {
            return Err(format!(
                "the pictures differ in size: {}×{} and {}×{}",
                a.width(),
                a.height(),
                b.width(),
                b.height()
            ));
        }
        // Each pixel's sum of three differences, 0..=765: a histogram.
        let mut hist = vec![0u64; 766];
        for (pa, pb) in a.pixels().zip(b.pixels()) {
            let d: u32 = (0..3).map(|c| (pa[c] as i32 - pb[c] as i32).unsigned_abs()).sum();
            hist[d as usize] += 1;
        }
        let n = u64::from(a.width()) * u64::from(a.height());
        if n == 0 {
            return Err("the pictures are empty".into());
        }
        let total: u64 = hist.iter().enumerate().map(|(d, &h)| d as u64 * h).sum();
        let mut acc = 0;
        let mut p99 = 765;
        for (d, &h) in hist.iter().enumerate() {
            acc += h;
            if acc as f64 >= 0.99 * n as f64 {
                p99 = d;
                break;
            }
        }
        // A mean of three differences above 16 is a sum above 48.
        let over: u64 = hist[49..].iter().sum();
        Ok(ImageError {
            mean: total as f64 / 3.0 / n as f64,
            p99: p99 as f64 / 3.0,
            over16: over as f64 / n as f64,
        })
    }
}

impl std::fmt::Display for ImageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "mean {:.2}/255, 99th percentile {:.1}/255, {:.2} % of pixels off by more than 16/255",
            self.mean,
            self.p99,
            self.over16 * 100.0
        )
    }
}
