//! Snapshots of the whole simulation: `Simulation::snapshot() -> Vec<u8>`
//! and `Simulation::restore(&[u8])`. A restored simulation goes on exactly
//! as the original would have (the same generator state, the same order of
//! wet points and running droplets), so a page can carry the water across a
//! lost GPU, a change of wasm build or a reload.
//!
//! The format is little-endian and versioned:
//!
//! | bytes | what |
//! |---|---|
//! | 12 | magic `RAINPANE.SIM` |
//! | 4 | format version (`SNAPSHOT_VERSION`) |
//! | … | lattice size, seed, every parameter, generator, clocks, ledger |
//! | … | wet points (index, mass, flags), running droplets, points to settle, sources |
//! | 1 (+4·n) | whether the affinity field was edited (then the field) |
//! | 1 (+…) | version 2: whether there is fog or mist (then its clocks, ledger and wet points) |
//!
//! Version 3 adds the force in the plane (roll, wind speed and direction)
//! after the other parameters.
//! | 8 | FNV-1a 64 of everything before |
//!
//! `restore` refuses anything it cannot vouch for — another file, another
//! version, a damaged byte, a value out of range, a broken ledger — with an
//! error that says which, and builds nothing.

use super::{Runner, Simulation, Source, NONE, TRAIL};
use crate::sim::rng::Rng;
use crate::sim::{Params, SimError, WiperMode};

const MAGIC: &[u8; 12] = b"RAINPANE.SIM";
/// The snapshot format this build writes and reads.
pub const SNAPSHOT_VERSION: u32 = 3;
/// The oldest format this build still reads (version 1 had no fog or mist).
const OLDEST_READ: u32 = 1;

fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f32(&mut self, v: f32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

fn bad(why: impl Into<String>) -> SimError {
    SimError::BadSnapshot(why.into())
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], SimError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len());
        let end = end.ok_or_else(|| bad(format!("cut short while reading {what}")))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self, what: &str) -> Result<u8, SimError> {
        Ok(self.take(1, what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, SimError> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
    fn u64(&mut self, what: &str) -> Result<u64, SimError> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }
    fn f32(&mut self, what: &str) -> Result<f32, SimError> {
        Ok(f32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
    fn f64(&mut self, what: &str) -> Result<f64, SimError> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }
    /// A count of items of `size` bytes each that the rest can hold.
    fn count(&mut self, what: &str, size: usize, most: usize) -> Result<usize, SimError> {
        let n = self.u32(what)? as usize;
        if n > most || n.saturating_mul(size) > self.b.len() - self.at {
            return Err(bad(format!("{n} {what} cannot be right")));
        }
        Ok(n)
    }
    fn bool(&mut self, what: &str) -> Result<bool, SimError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(bad(format!("{what} = {v}, expected 0 or 1"))),
        }
    }
}

fn write_params(w: &mut Writer, p: &Params) {
    // Every field by name: a new field fails to compile here until the
    // format (and SNAPSHOT_VERSION) takes it.
    let Params {
        angle_deg,
        pitch_cm,
        static_critical_mass,
        dynamic_critical_mass,
        w1,
        m_min,
        m_max,
        w2,
        accel_dry,
        decel_dry,
        accel_wet,
        contact_angle_deg,
        advancing_angle_deg,
        receding_angle_deg,
        affinity_mean,
        affinity_contrast,
        affinity_scale_cm,
        rain_rate,
        rain_mass_min,
        rain_mass_max,
        join_on_landing,
        coalesce,
        evaporation_rate,
        wiper,
        wiper_blades,
        wiper_length_cm,
        wiper_blade_cm,
        wiper_sweep_deg,
        wiper_pivot_cm,
        wiper_film_g,
        humidity,
        mist,
        roll_deg,
        wind_kmh,
        wind_dir_deg,
    } = p;
    for v in [angle_deg, pitch_cm, static_critical_mass, dynamic_critical_mass] {
        w.f32(*v);
    }
    for v in w1 {
        w.f32(*v);
    }
    for v in [
        m_min,
        m_max,
        w2,
        accel_dry,
        decel_dry,
        accel_wet,
        contact_angle_deg,
        advancing_angle_deg,
        receding_angle_deg,
        affinity_mean,
        affinity_contrast,
        affinity_scale_cm,
        rain_rate,
        rain_mass_min,
        rain_mass_max,
        evaporation_rate,
    ] {
        w.f32(*v);
    }
    w.u8(*join_on_landing as u8);
    w.u8(*coalesce as u8);
    w.u8(wiper.code());
    w.u8(*wiper_blades);
    for v in [
        wiper_length_cm,
        wiper_blade_cm,
        wiper_sweep_deg,
        wiper_pivot_cm,
        wiper_film_g,
        humidity,
        mist,
        roll_deg,
        wind_kmh,
        wind_dir_deg,
    ] {
        w.f32(*v);
    }
}

fn read_params(r: &mut Reader, version: u32) -> Result<Params, SimError> {
    let mut f = |what: &str| r.f32(what);
    let (angle_deg, pitch_cm, static_critical_mass, dynamic_critical_mass) =
        (f("angle")?, f("pitch")?, f("m_c^s")?, f("m_c^d")?);
    let w1 = [f("w1")?, f("w1")?, f("w1")?];
    let mut p = Params {
        angle_deg,
        pitch_cm,
        static_critical_mass,
        dynamic_critical_mass,
        w1,
        m_min: f("m_min")?,
        m_max: f("m_max")?,
        w2: f("w2")?,
        accel_dry: f("a_d")?,
        decel_dry: f("a'_d")?,
        accel_wet: f("a_w")?,
        contact_angle_deg: f("θ")?,
        advancing_angle_deg: f("θ_A")?,
        receding_angle_deg: f("θ_R")?,
        affinity_mean: f("affinity mean")?,
        affinity_contrast: f("affinity contrast")?,
        affinity_scale_cm: f("affinity scale")?,
        rain_rate: f("rain rate")?,
        rain_mass_min: f("rain mass min")?,
        rain_mass_max: f("rain mass max")?,
        evaporation_rate: f("evaporation")?,
        join_on_landing: false,
        coalesce: false,
        ..Params::paper_table1()
    };
    p.join_on_landing = r.bool("join_on_landing")?;
    p.coalesce = r.bool("coalesce")?;
    let mode = r.u8("wiper mode")?;
    p.wiper = WiperMode::from_code(mode).ok_or_else(|| bad(format!("wiper mode {mode}")))?;
    p.wiper_blades = r.u8("wiper blades")?;
    p.wiper_length_cm = r.f32("wiper length")?;
    p.wiper_blade_cm = r.f32("wiper blade")?;
    p.wiper_sweep_deg = r.f32("wiper sweep")?;
    p.wiper_pivot_cm = r.f32("wiper pivot")?;
    p.wiper_film_g = r.f32("wiper film")?;
    if version >= 2 {
        p.humidity = r.f32("humidity")?;
        p.mist = r.f32("mist")?;
    }
    if version >= 3 {
        p.roll_deg = r.f32("roll")?;
        p.wind_kmh = r.f32("wind speed")?;
        p.wind_dir_deg = r.f32("wind direction")?;
    }
    Ok(p)
}

fn finite_nonneg(what: &str, v: f64) -> Result<f64, SimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(bad(format!("{what} = {v}, expected a finite value >= 0")))
    }
}

impl Simulation {
    /// The whole state as bytes (see the module docs for the format).
    /// Recording of moves is not part of it.
    pub fn snapshot(&self) -> Vec<u8> {
        // Every field by name, so that a new one cannot be forgotten here.
        let Simulation {
            width,
            height,
            params,
            seed,
            rng,
            mass,
            affinity,
            affinity_edited,
            flags,
            wet_pos: _,
            wet,
            runner_at: _,
            runners,
            dirty,
            sources,
            time,
            steps,
            fed,
            drained,
            evaporated,
            evap_cursor,
            evap_credit,
            raindrops,
            moves: _,
            contact_k: _,
            force: _,
            wipers,
            film,
            inside,
            journal: _,
        } = self;
        let mut w = Writer(Vec::with_capacity(256 + wet.len() * 13 + runners.len() * 12));
        w.0.extend_from_slice(MAGIC);
        w.u32(SNAPSHOT_VERSION);
        w.u32(*width as u32);
        w.u32(*height as u32);
        w.u64(*seed);
        write_params(&mut w, params);
        for s in rng.state() {
            w.u64(s);
        }
        w.f64(*time);
        w.u64(*steps);
        w.f64(*fed);
        w.f64(*drained);
        w.f64(*evaporated);
        w.u64(*evap_cursor as u64);
        w.f64(*evap_credit);
        w.u64(*raindrops);
        w.u32(wet.len() as u32);
        for &k in wet {
            w.u32(k);
            w.f64(mass[k as usize]);
            w.u8(flags[k as usize]);
        }
        w.u32(runners.len() as u32);
        for r in runners {
            w.u32(r.idx);
            w.f32(r.v);
            w.f32(r.progress);
        }
        w.u32(dirty.len() as u32);
        for &k in dirty {
            w.u32(k);
        }
        w.u32(sources.len() as u32);
        for s in sources {
            w.u32(s.i as u32);
            w.u32(s.j as u32);
            w.f32(s.mass_min);
            w.f32(s.mass_max);
            w.f32(s.period_s);
            w.f64(s.next_at);
        }
        w.f64(wipers.phase);
        w.f64(wipers.pause_left);
        w.u32(wipers.beads.len() as u32);
        for bead in &wipers.beads {
            w.u32(bead.len() as u32);
            for &m in bead {
                w.f64(m);
            }
        }
        w.u8(*affinity_edited as u8);
        if *affinity_edited {
            for &f in affinity {
                w.f32(f);
            }
        }
        w.u8(film.is_some() as u8);
        if let Some(f) = film {
            w.u64(f.cursor as u64);
            for v in [
                f.condensed,
                f.fog_evaporated,
                f.fingered,
                f.beaded,
                f.mist_landed,
                f.mist_evaporated,
                f.mist_taken,
            ] {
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
        w.u8(inside.is_some() as u8);
        if let Some(s) = inside {
            let bytes = s.snapshot();
            w.u32(bytes.len() as u32);
            w.0.extend_from_slice(&bytes);
        }
        let sum = fnv1a(&w.0);
        w.u64(sum);
        w.0
    }

    /// A simulation from `snapshot`'s bytes, or an error saying why they are
    /// refused (not a snapshot, another version, damaged, inconsistent).
    pub fn restore(bytes: &[u8]) -> Result<Simulation, SimError> {
        if bytes.len() < MAGIC.len() + 4 + 8 || &bytes[..MAGIC.len()] != MAGIC {
            return Err(bad("these bytes are not a rainpane simulation snapshot"));
        }
        let version = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes"));
        if !(OLDEST_READ..=SNAPSHOT_VERSION).contains(&version) {
            return Err(bad(format!(
                "format version {version}; this build reads versions {OLDEST_READ} to {SNAPSHOT_VERSION}"
            )));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(bad("damaged (its checksum does not match)"));
        }
        let mut r = Reader { b: body, at: 16 };
        let width = r.u32("width")? as usize;
        let height = r.u32("height")? as usize;
        let seed = r.u64("seed")?;
        let params = read_params(&mut r, version)?;
        // Validates the lattice size and every parameter, and draws the field.
        let mut sim = Simulation::new(width, height, params, seed).map_err(|e| bad(e.to_string()))?;
        let n = width * height;
        let state = [r.u64("rng")?, r.u64("rng")?, r.u64("rng")?, r.u64("rng")?];
        sim.rng = Rng::from_state(state).ok_or_else(|| bad("the generator's state is zero"))?;
        sim.time = finite_nonneg("time", r.f64("time")?)?;
        // About thirty years: far beyond any page, and where f64 still
        // resolves a sub-step.
        if sim.time > 1.0e9 {
            return Err(bad(format!("time = {} s is beyond any pane's life", sim.time)));
        }
        sim.steps = r.u64("steps")?;
        sim.fed = finite_nonneg("fed mass", r.f64("fed mass")?)?;
        sim.drained = finite_nonneg("drained mass", r.f64("drained mass")?)?;
        sim.evaporated = finite_nonneg("evaporated mass", r.f64("evaporated mass")?)?;
        sim.evap_cursor = r.u64("evaporation cursor")?.min(n as u64) as usize;
        sim.evap_credit = finite_nonneg("evaporation credit", r.f64("evaporation credit")?)?;
        sim.raindrops = r.u64("raindrops")?;

        let wet = r.count("wet points", 13, n)?;
        for _ in 0..wet {
            let k = r.u32("wet point")? as usize;
            let m = r.f64("mass")?;
            let fl = r.u8("flags")?;
            if k >= n || sim.wet_pos[k] != NONE {
                return Err(bad(format!("wet point {k} is off the lattice or listed twice")));
            }
            if !(m.is_finite() && m > 0.0) || fl & !TRAIL != 0 {
                return Err(bad(format!("wet point {k}: mass {m}, flags {fl}")));
            }
            sim.mass[k] = m;
            sim.flags[k] = fl;
            sim.mark_wet(k);
        }
        let runners = r.count("running droplets", 12, n)?;
        for _ in 0..runners {
            let k = r.u32("running droplet")? as usize;
            let v = r.f32("speed")?;
            let progress = r.f32("progress")?;
            if k >= n || sim.mass[k] <= 0.0 || sim.runner_at[k] != NONE {
                return Err(bad(format!("running droplet at {k} is on no water or listed twice")));
            }
            if !(v.is_finite() && v >= 0.0 && progress.is_finite() && progress >= 0.0) {
                return Err(bad(format!("running droplet at {k}: speed {v}, progress {progress}")));
            }
            sim.runner_at[k] = sim.runners.len() as u32;
            sim.runners.push(Runner {
                idx: k as u32,
                v,
                progress,
            });
        }
        let dirty = r.count("points to settle", 4, n.max(1) * 4)?;
        for _ in 0..dirty {
            let k = r.u32("point to settle")?;
            if k as usize >= n {
                return Err(bad(format!("point to settle {k} is off the lattice")));
            }
            sim.dirty.push(k);
        }
        let sources = r.count("sources", 28, 1 << 16)?;
        for _ in 0..sources {
            let (i, j) = (r.u32("source")? as usize, r.u32("source")? as usize);
            let (lo, hi, period) = (r.f32("source mass")?, r.f32("source mass")?, r.f32("source period")?);
            let next_at = r.f64("source time")?;
            sim.add_source(i, j, lo, hi, period)
                .map_err(|e| bad(format!("source: {e}")))?;
            // Between steps a source's next feed lies within a period of now
            // (anything else would feed without end, or never).
            let p = period as f64;
            if !(next_at.is_finite() && next_at >= sim.time - p && next_at <= sim.time + p * (1.0 + 1e-6) + 1e-9) {
                return Err(bad(format!(
                    "a source's next feed at {next_at} s is not within its period of {} s",
                    sim.time
                )));
            }
            let s: &mut Source = sim.sources.last_mut().expect("just added");
            s.next_at = next_at;
        }
        let phase = r.f64("wiper phase")?;
        let pause = r.f64("wiper pause")?;
        let most_pause = crate::sim::wiper::INTERMITTENT_PAUSE_S * (1.0 + 1e-6);
        if !((0.0..1.0).contains(&phase) && (0.0..=most_pause).contains(&pause)) {
            return Err(bad(format!("wiper phase {phase}, pause {pause} s")));
        }
        sim.wipers.phase = phase;
        sim.wipers.pause_left = pause;
        let blades = r.u32("wiper beads")? as usize;
        if blades != sim.wipers.beads.len() {
            return Err(bad(format!(
                "{blades} wiper beads for {} blades",
                sim.wipers.beads.len()
            )));
        }
        for b in 0..blades {
            let n = r.u32("wiper bead")? as usize;
            if n != sim.wipers.beads[b].len() {
                return Err(bad(format!(
                    "a wiper bead of {n} bins for a blade of {}",
                    sim.wipers.beads[b].len()
                )));
            }
            for k in 0..n {
                let m = finite_nonneg("wiper bead mass", r.f64("wiper bead mass")?)?;
                sim.wipers.beads[b][k] = m;
            }
        }
        if phase == 0.0 && sim.wipers.bead_mass() > 0.0 {
            return Err(bad("parked wiper blades carrying water"));
        }
        if r.bool("affinity edited")? {
            for k in 0..n {
                let f = r.f32("affinity")?;
                if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
                    return Err(bad(format!("affinity {f} at point {k}")));
                }
                sim.affinity[k] = f;
            }
            sim.affinity_edited = true;
        }
        if version >= 2 && r.bool("fog or mist")? {
            let mut f = crate::sim::Film::new(width, height, seed);
            f.cursor = (r.u64("film cursor")? % height as u64) as usize;
            let mut books = [0.0f64; 7];
            for b in &mut books {
                *b = finite_nonneg("film ledger", r.f64("film ledger")?)?;
            }
            [
                f.condensed,
                f.fog_evaporated,
                f.fingered,
                f.beaded,
                f.mist_landed,
                f.mist_evaporated,
                f.mist_taken,
            ] = books;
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
            sim.film = Some(Box::new(f));
        }
        if version >= 2 && r.bool("inner surface")? {
            let n = r.count("inner surface bytes", 1, usize::MAX)?;
            let inside = Simulation::restore(r.take(n, "the inner surface")?)?;
            if (inside.width, inside.height) != (width, height) || inside.inside.is_some() {
                return Err(bad("the inner surface's lattice does not fit the pane"));
            }
            let beaded = sim.film.as_ref().map_or(0.0, |f| f.beaded);
            if (inside.fed - beaded).abs() > 1e-9 + 1e-6 * beaded {
                return Err(bad("the inner surface holds water the fog did not give it"));
            }
            sim.inside = Some(Box::new(inside));
        }
        if r.at != body.len() {
            return Err(bad(format!("{} bytes left over", body.len() - r.at)));
        }
        // The ledger must hold: fed = on the pane + drained + evaporated.
        let books = sim.total_mass() + sim.drained + sim.evaporated;
        if (sim.fed - books).abs() > 1e-9 + 1e-6 * sim.fed {
            return Err(bad(format!(
                "its mass ledger does not hold (fed {} g, accounted {books} g)",
                sim.fed
            )));
        }
        Ok(sim)
    }
}
