//! The test pattern (Fig. 7): each face of the cuboid its own colour, a grid
//! and its name, so a picture shows at a glance which face each ray reached.

use super::cuboid::{Cuboid, Face};
use image::{Rgba, RgbaImage};

/// 5×7 bitmap glyphs for the face names.
fn glyph(c: char) -> [u8; 7] {
    match c {
        'R' => [0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001],
        'I' => [0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110],
        'G' => [0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111],
        'H' => [0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001],
        'T' => [0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100],
        'L' => [0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111],
        'E' => [0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111],
        'F' => [0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000],
        'O' => [0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110],
        'P' => [0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000],
        'B' => [0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110],
        'M' => [0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001],
        'N' => [0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001, 0b10001],
        'A' => [0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001],
        'C' => [0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110],
        'K' => [0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001],
        _ => [0; 7],
    }
}

/// The colour of each face in the test pattern.
pub const TEST_COLOURS: [[u8; 3]; 6] = [
    [220, 60, 50],   // right: red
    [60, 170, 70],   // left: green
    [70, 120, 230],  // top: blue
    [200, 160, 50],  // bottom: ochre
    [225, 225, 225], // front: light grey
    [170, 70, 190],  // back: purple
];

impl Cuboid {
    /// Each face its own colour, a grid of 8 × 8 cells (lines darker, every
    /// second cell a little lighter) and its name in large letters, `size`
    /// pixels a side.
    pub fn test_pattern(size: u32) -> Cuboid {
        let size = size.clamp(16, 8192);
        let faces = Face::ALL.map(|f| {
            let [r, g, b] = TEST_COLOURS[f as usize];
            let name: Vec<char> = f.name().to_ascii_uppercase().chars().collect();
            let scale = (size / (6 * name.len() as u32 + 2)).max(1);
            let text_w = scale * 6 * name.len() as u32;
            let (tx, ty) = ((size - text_w.min(size)) / 2, size / 2 - (7 * scale) / 2);
            let mut img = RgbaImage::new(size, size);
            for (x, y, px) in img.enumerate_pixels_mut() {
                let cell = size / 8;
                let line = x % cell < (size / 128).max(1) || y % cell < (size / 128).max(1);
                let checker = ((x / cell) + (y / cell)) % 2 == 0;
                let k = if line {
                    0.45
                } else if checker {
                    1.0
                } else {
                    0.85
                };
                let mut c = [(r as f32 * k) as u8, (g as f32 * k) as u8, (b as f32 * k) as u8];
                if x >= tx && y >= ty && y < ty + 7 * scale {
                    let gi = ((x - tx) / scale / 6) as usize;
                    let gx = ((x - tx) / scale % 6) as usize;
                    let gy = ((y - ty) / scale) as usize;
                    if gi < name.len() && gx < 5 && glyph(name[gi])[gy] & (1 << (4 - gx)) != 0 {
                        c = [20, 20, 20];
                    }
                }
                *px = Rgba([c[0], c[1], c[2], 255]);
            }
            img
        });
        Cuboid::from_faces(faces).expect("test pattern sizes are valid")
    }
}
