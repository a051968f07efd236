//! The fog inside and the mist outside (`sim::film`) in a snapshot, and the
//! inner surface's own lattice (format version 2 on).

use super::codec::{bad, finite_nonneg, Reader, Writer};
use crate::sim::{Film, SimError, Simulation};

/// The film's ledger, in the snapshot's order: read as values, or as the
/// place a read puts them.
macro_rules! ledger {
    ($f:expr) => {
        [
            $f.condensed,
            $f.fog_evaporated,
            $f.fingered,
            $f.beaded,
            $f.mist_landed,
            $f.mist_evaporated,
            $f.mist_taken,
        ]
    };
}

pub(super) fn write_film(w: &mut Writer, film: Option<&Film>) {
    w.u8(film.is_some() as u8);
    let Some(f) = film else { return };
    w.u64(f.cursor as u64);
    for v in ledger!(f) {
        w.f64(v);
    }
    let points: Vec<usize> = (0..f.fog.len())
        .filter(|&k| f.fog[k] > 0.0 || f.mist[k] > 0.0)
        .collect();
    w.u32(points.len() as u32);
    for k in points {
        w.u32(k as u32);
        w.f32(f.fog[k]);
        w.f32(f.mist[k]);
    }
}

pub(super) fn read_film(r: &mut Reader, width: usize, height: usize, seed: u64) -> Result<Option<Box<Film>>, SimError> {
    if !r.bool("fog or mist")? {
        return Ok(None);
    }
    let n = width * height;
    let mut f = Film::new(width, height, seed);
    f.cursor = (r.u64("film cursor")? % height as u64) as usize;
    let mut books = [0.0f64; 7];
    for b in &mut books {
        *b = finite_nonneg("film ledger", r.f64("film ledger")?)?;
    }
    ledger!(f) = books;
    let points = r.count("fogged or misted points", 12, n)?;
    for _ in 0..points {
        let k = r.u32("film point")? as usize;
        let (fog, mist) = (r.f32("fog")?, r.f32("mist")?);
        let fine = |v: f32| v.is_finite() && (0.0..1.0e3).contains(&v);
        if k >= n || !fine(fog) || !fine(mist) {
            return Err(bad(format!("film point {k}: fog {fog} g, mist {mist} g")));
        }
        f.fog[k] = fog;
        f.mist[k] = mist;
    }
    let (fog_books, mist_books) = (
        f.condensed - f.fog_evaporated - f.fingered - f.beaded,
        f.mist_landed - f.mist_evaporated - f.mist_taken,
    );
    let off = |a: f64, b: f64, scale: f64| (a - b).abs() > 1e-9 + 1e-6 * scale;
    if off(f.fog_mass(), fog_books, f.condensed) || off(f.mist_mass(), mist_books, f.mist_landed) {
        return Err(bad("its fog and mist ledger does not hold"));
    }
    Ok(Some(Box::new(f)))
}

/// The inner surface's own snapshot, if the fog has beaded into water there.
pub(super) fn read_inside(r: &mut Reader, sim: &mut Simulation) -> Result<(), SimError> {
    if !r.bool("inner surface")? {
        return Ok(());
    }
    let n = r.count("inner surface bytes", 1, usize::MAX)?;
    let inside = Simulation::restore(r.take(n, "the inner surface")?)?;
    if (inside.width, inside.height) != (sim.width, sim.height) || inside.inside.is_some() {
        return Err(bad("the inner surface's lattice does not fit the pane"));
    }
    let beaded = sim.film.as_ref().map_or(0.0, |f| f.beaded);
    if (inside.fed - beaded).abs() > 1e-9 + 1e-6 * beaded {
        return Err(bad("the inner surface holds water the fog did not give it"));
    }
    sim.inside = Some(Box::new(inside));
    Ok(())
}
