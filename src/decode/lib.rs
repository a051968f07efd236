//! The visitor's photos decoded with the `image` crate under `image::Limits`
//! (at most 8192 × 8192 and a bounded allocation), EXIF orientation
//! honoured, greyscale, alpha and 16-bit inputs converted to 8-bit RGBA, and
//! a clear error for anything else.
//!
//! A crate of its own so that the page's decoding worker loads the codecs
//! in a small wasm (`web`, the `wasm` feature) and the pane's wasm carries
//! none. Formats: whichever of the `image` crate's PNG, JPEG and WebP
//! readers the build has (rainpane's `photos` and `webp` features natively;
//! PNG and JPEG in the worker, which gives WebP to the browser's own
//! decoder). A format we recognise but do not read is refused as
//! "not supported: GIF".

use image::{DynamicImage, ImageDecoder, ImageReader, RgbaImage};
use std::fmt;
use std::io::Cursor;

#[cfg(feature = "wasm")]
mod web;

/// The largest photo side decoded, pixels: the cuboid's largest face.
pub const MAX_SIDE: u32 = 8192;

/// Most memory one decode may allocate: an 8192² RGBA16 image is 512 MiB;
/// we stop at 8-bit RGBA of that size plus the decoder's own buffers.
pub const MAX_DECODE_BYTES: u64 = 384 * 1024 * 1024;

/// Why a photo could not be used.
#[derive(Clone, Debug, PartialEq)]
pub enum PhotoError {
    Empty,
    /// Not an image format we recognise.
    UnknownFormat,
    /// An image format we recognise but do not read (GIF, TIFF, …; WebP in
    /// a build without the `webp` feature): its name.
    Unsupported(&'static str),
    /// Larger than 8192 × 8192 or than the allocation limit.
    TooLarge(String),
    /// A PNG, JPEG or WebP whose data is broken.
    Corrupt(String),
}

impl fmt::Display for PhotoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PhotoError::Empty => write!(f, "the file is empty"),
            PhotoError::UnknownFormat => {
                write!(f, "not an image in a format rainpane reads ({})", readable_list())
            }
            PhotoError::Unsupported(name) => write!(f, "not supported: {name} (use {})", readable_list()),
            PhotoError::TooLarge(why) => write!(f, "too large (at most {MAX_SIDE}×{MAX_SIDE} pixels): {why}"),
            PhotoError::Corrupt(why) => write!(f, "the image data is damaged: {why}"),
        }
    }
}

impl std::error::Error for PhotoError {}

fn readable_list() -> String {
    let r = readable();
    if r.is_empty() {
        // The pane's wasm builds: their page decodes in the worker.
        "the decoding worker's decodePhoto, then setFace: this build decodes no images".into()
    } else {
        r.join(", ")
    }
}

/// The formats this build decodes, by name.
pub fn readable() -> Vec<&'static str> {
    [
        image::ImageFormat::Png,
        image::ImageFormat::Jpeg,
        image::ImageFormat::WebP,
    ]
    .into_iter()
    .filter(|f| f.reading_enabled())
    .map(format_name)
    .collect()
}

fn format_name(f: image::ImageFormat) -> &'static str {
    use image::ImageFormat as F;
    match f {
        F::Png => "PNG",
        F::Jpeg => "JPEG",
        F::WebP => "WebP",
        F::Gif => "GIF",
        F::Tiff => "TIFF",
        F::Bmp => "BMP",
        F::Avif => "AVIF",
        F::Ico => "ICO",
        F::Tga => "TGA",
        F::Dds => "DDS",
        F::Hdr => "Radiance HDR",
        F::OpenExr => "OpenEXR",
        F::Pnm => "PNM",
        F::Qoi => "QOI",
        F::Farbfeld => "farbfeld",
        _ => "this format",
    }
}

fn limits() -> image::Limits {
    let mut l = image::Limits::default();
    l.max_image_width = Some(MAX_SIDE);
    l.max_image_height = Some(MAX_SIDE);
    l.max_alloc = Some(MAX_DECODE_BYTES);
    l
}

/// Decodes one photo to 8-bit sRGB RGBA, upright.
pub fn decode_photo(bytes: &[u8]) -> Result<RgbaImage, PhotoError> {
    if bytes.is_empty() {
        return Err(PhotoError::Empty);
    }
    let mut reader = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| PhotoError::Corrupt(e.to_string()))?;
    match reader.format() {
        None => return Err(PhotoError::UnknownFormat),
        Some(f) if !f.reading_enabled() => return Err(PhotoError::Unsupported(format_name(f))),
        Some(_) => {}
    }
    reader.limits(limits());
    let classify = |e: image::ImageError| match e {
        image::ImageError::Limits(l) => PhotoError::TooLarge(l.to_string()),
        image::ImageError::Unsupported(u) => PhotoError::Corrupt(u.to_string()),
        other => PhotoError::Corrupt(other.to_string()),
    };
    let mut decoder = reader.into_decoder().map_err(classify)?;
    let orientation = decoder.orientation().map_err(classify)?;
    let mut img = DynamicImage::from_decoder(decoder).map_err(classify)?;
    img.apply_orientation(orientation);
    // Greyscale, alpha, 16-bit and float inputs all become 8-bit RGBA.
    Ok(img.to_rgba8())
}
