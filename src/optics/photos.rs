//! The user's own six photos as the cuboid's faces, decoded by
//! `rainpane_decode` ([`decode_photo`]), with a clear error per face; a
//! failed face leaves the cuboid as it was.

use super::cuboid::{Cuboid, Face};
pub use rainpane_decode::{decode_photo, readable, PhotoError, MAX_DECODE_BYTES};

/// Result of loading a set of photos: which faces were replaced and the
/// error for each that was not.
#[derive(Debug, Default)]
pub struct LoadReport {
    pub loaded: Vec<Face>,
    pub failed: Vec<(Face, PhotoError)>,
}

/// Decodes each given photo and replaces its face; faces whose photo fails
/// keep their previous image.
pub fn load_faces(cuboid: &mut Cuboid, photos: &[(Face, &[u8])]) -> LoadReport {
    let mut report = LoadReport::default();
    for &(face, bytes) in photos {
        match decode_photo(bytes) {
            Ok(img) => {
                cuboid.set_face(face, img).expect("decoded photos are within MAX_FACE");
                report.loaded.push(face);
            }
            Err(e) => report.failed.push((face, e)),
        }
    }
    report
}
