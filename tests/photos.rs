//! The user's own photos as faces: limits, EXIF orientation, conversions,
//! and a clear error per face that leaves the cuboid as it was.
#![cfg(not(target_arch = "wasm32"))]

use image::{ImageEncoder, Luma, Rgb, RgbImage};
use rainpane::optics::photos::{decode_photo, load_faces, PhotoError};
use rainpane::optics::{Cuboid, Face};

fn png_bytes(img: &image::DynamicImage) -> Vec<u8> {
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .unwrap();
    out
}

/// A JPEG with an APP1 EXIF segment whose only tag is Orientation.
fn jpeg_with_orientation(img: &RgbImage, orientation: u16) -> Vec<u8> {
    let mut jpg = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpg, 95)
        .write_image(img.as_raw(), img.width(), img.height(), image::ExtendedColorType::Rgb8)
        .unwrap();
    let mut tiff = Vec::new();
    tiff.extend(b"II*\0");
    tiff.extend(8u32.to_le_bytes());
    tiff.extend(1u16.to_le_bytes()); // one entry
    tiff.extend(0x0112u16.to_le_bytes()); // Orientation
    tiff.extend(3u16.to_le_bytes()); // SHORT
    tiff.extend(1u32.to_le_bytes());
    tiff.extend((orientation as u32).to_le_bytes());
    tiff.extend(0u32.to_le_bytes()); // no next IFD
    let mut app1 = b"Exif\0\0".to_vec();
    app1.extend(tiff);
    let mut out = jpg[..2].to_vec(); // SOI
    out.extend([0xFF, 0xE1]);
    out.extend(((app1.len() + 2) as u16).to_be_bytes());
    out.extend(app1);
    out.extend(&jpg[2..]);
    out
}

#[test]
fn exif_orientation_is_honoured() {
    // 32 × 16: left half red, right half blue.
    let img = RgbImage::from_fn(
        32,
        16,
        |x, _| if x < 16 { Rgb([230, 20, 20]) } else { Rgb([20, 20, 230]) },
    );
    let plain = decode_photo(&jpeg_with_orientation(&img, 1)).unwrap();
    assert_eq!(plain.dimensions(), (32, 16));
    // 6: rotate 90° clockwise to view, so the left (red) half ends on top.
    let turned = decode_photo(&jpeg_with_orientation(&img, 6)).unwrap();
    assert_eq!(turned.dimensions(), (16, 32));
    let top = turned.get_pixel(8, 4);
    let bottom = turned.get_pixel(8, 28);
    assert!(top[0] > 150 && top[2] < 100, "top {top:?}");
    assert!(bottom[2] > 150 && bottom[0] < 100, "bottom {bottom:?}");
}

#[test]
fn greyscale_and_16_bit_are_converted() {
    let grey16 = image::ImageBuffer::<Luma<u16>, _>::from_fn(8, 4, |x, _| Luma([x as u16 * 8000]));
    let rgba = decode_photo(&png_bytes(&image::DynamicImage::ImageLuma16(grey16))).unwrap();
    assert_eq!(rgba.dimensions(), (8, 4));
    let p = rgba.get_pixel(7, 0);
    assert_eq!(p[0], p[1]);
    assert_eq!(p[1], p[2]);
    assert_eq!(p[3], 255);
    assert!((p[0] as i32 - (56000 * 255 / 65535) as i32).abs() <= 1);
}

#[test]
fn bad_photos_get_a_clear_error() {
    assert_eq!(decode_photo(&[]), Err(PhotoError::Empty));
    assert_eq!(
        decode_photo(b"this is not an image, just text"),
        Err(PhotoError::UnknownFormat)
    );
    let good = png_bytes(&image::DynamicImage::ImageRgb8(RgbImage::new(64, 64)));
    let truncated = &good[..good.len() / 2];
    assert!(
        matches!(decode_photo(truncated), Err(PhotoError::Corrupt(_))),
        "{:?}",
        decode_photo(truncated)
    );
    let wide = png_bytes(&image::DynamicImage::ImageLuma8(image::GrayImage::new(9000, 1)));
    let e = decode_photo(&wide).unwrap_err();
    assert!(matches!(e, PhotoError::TooLarge(_)), "{e:?}");
    assert!(e.to_string().contains("8192"));
}

#[test]
fn webp_photos_are_read() {
    // Lossless WebP (the encoder the `image` crate has), every pixel exact.
    let img = image::RgbaImage::from_fn(33, 17, |x, y| image::Rgba([(x * 7) as u8, (y * 13) as u8, 200, 255]));
    let mut webp = Vec::new();
    image::codecs::webp::WebPEncoder::new_lossless(&mut webp)
        .write_image(img.as_raw(), 33, 17, image::ExtendedColorType::Rgba8)
        .unwrap();
    assert_eq!(&webp[..4], b"RIFF");
    assert_eq!(decode_photo(&webp).unwrap(), img);
    let e = decode_photo(&webp[..webp.len() / 2]).unwrap_err();
    assert!(matches!(e, PhotoError::Corrupt(_)), "{e:?}");
}

#[test]
fn formats_we_do_not_read_are_named_not_called_damaged() {
    let gif = b"GIF89a\x01\x00\x01\x00\x80\x00\x00\xff\xff\xff\x00\x00\x00!\xf9\x04\x00\x00\x00\x00\x00,\x00\x00\x00\x00\x01\x00\x01\x00\x00\x02\x02D\x01\x00;";
    let e = decode_photo(gif).unwrap_err();
    assert_eq!(e, PhotoError::Unsupported("GIF"));
    assert!(e.to_string().starts_with("not supported: GIF"), "{e}");
    assert!(e.to_string().contains("WebP"), "names what is read: {e}");
    let tiff = b"II*\x00\x08\x00\x00\x00\x00\x00";
    assert_eq!(
        decode_photo(tiff)
            .unwrap_err()
            .to_string()
            .split(' ')
            .take(3)
            .collect::<Vec<_>>(),
        ["not", "supported:", "TIFF"]
    );
    let text = decode_photo(b"this is not an image, just text")
        .unwrap_err()
        .to_string();
    assert!(text.contains("PNG, JPEG, WebP"), "{text}");
}

#[test]
fn a_failed_face_keeps_the_previous_one() {
    let mut cuboid = Cuboid::test_pattern(32);
    let before_front = cuboid.face(Face::Front).clone();
    let sky = png_bytes(&image::DynamicImage::ImageRgb8(RgbImage::from_pixel(
        40,
        30,
        Rgb([90, 140, 220]),
    )));
    let report = load_faces(&mut cuboid, &[(Face::Top, &sky), (Face::Front, b"garbage")]);
    assert_eq!(report.loaded, vec![Face::Top]);
    assert_eq!(report.failed.len(), 1);
    assert_eq!(report.failed[0].0, Face::Front);
    assert_eq!(cuboid.face(Face::Front), &before_front);
    assert_eq!(cuboid.face(Face::Top).dimensions(), (40, 30));
}
