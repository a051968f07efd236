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
//! after the other parameters; version 4 the retention (`sim::retention`)
//! after those; version 5 the glass's curve (`sim::curve`: its shape, radius,
//! axis and crown) after that. Older snapshots load as flat glass.
//! | 8 | FNV-1a 64 of everything before |
//!
//! `restore` refuses anything it cannot vouch for — another file, another
//! version, a damaged byte, a value out of range, a broken ledger — with an
//! error that says which, and builds nothing.

mod codec;
mod film_bytes;
mod param_fields;

use super::{Runner, Simulation, Source, NONE, TRAIL};
use crate::sim::rng::Rng;
use crate::sim::SimError;
use codec::{bad, finite_nonneg, fnv1a, Reader, Writer};
use param_fields::{read_params, write_params};

const MAGIC: &[u8; 12] = b"RAINPANE.SIM";
/// The snapshot format this build writes and reads.
pub const SNAPSHOT_VERSION: u32 = 5;
/// The oldest format this build still reads (version 1 had no fog or mist).
const OLDEST_READ: u32 = 1;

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
            trail,
            wet_pos: _,
            wet,
            wet_map: _,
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
            sounds: _,
            contact_k: _,
            force: _,
            wipers,
            film,
            inside,
            group: _,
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
            w.u8(if trail.get(k as usize) { TRAIL } else { 0 });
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
        write_sources(&mut w, sources);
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
        film_bytes::write_film(&mut w, film.as_deref());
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
        sim.read_clocks(&mut r)?;
        sim.read_water(&mut r)?;
        sim.read_sources(&mut r)?;
        sim.read_wipers(&mut r)?;
        sim.read_affinity(&mut r)?;
        if version >= 2 {
            sim.film = film_bytes::read_film(&mut r, width, height, seed)?;
            film_bytes::read_inside(&mut r, &mut sim)?;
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

    /// The generator, the clocks and the ledger.
    fn read_clocks(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let n = self.width * self.height;
        let state = [r.u64("rng")?, r.u64("rng")?, r.u64("rng")?, r.u64("rng")?];
        self.rng = Rng::from_state(state).ok_or_else(|| bad("the generator's state is zero"))?;
        self.time = finite_nonneg("time", r.f64("time")?)?;
        // About thirty years: far beyond any page, and where f64 still
        // resolves a sub-step.
        if self.time > 1.0e9 {
            return Err(bad(format!("time = {} s is beyond any pane's life", self.time)));
        }
        self.steps = r.u64("steps")?;
        self.fed = finite_nonneg("fed mass", r.f64("fed mass")?)?;
        self.drained = finite_nonneg("drained mass", r.f64("drained mass")?)?;
        self.evaporated = finite_nonneg("evaporated mass", r.f64("evaporated mass")?)?;
        self.evap_cursor = r.u64("evaporation cursor")?.min(n as u64) as usize;
        self.evap_credit = finite_nonneg("evaporation credit", r.f64("evaporation credit")?)?;
        self.raindrops = r.u64("raindrops")?;
        Ok(())
    }

    /// The wet points, the running droplets and the points to settle.
    fn read_water(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let n = self.width * self.height;
        let wet = r.count("wet points", 13, n)?;
        for _ in 0..wet {
            let k = r.u32("wet point")? as usize;
            let m = r.f64("mass")?;
            let fl = r.u8("flags")?;
            if k >= n || self.wet_pos[k] != NONE {
                return Err(bad(format!("wet point {k} is off the lattice or listed twice")));
            }
            if !(m.is_finite() && m > 0.0) || fl & !TRAIL != 0 {
                return Err(bad(format!("wet point {k}: mass {m}, flags {fl}")));
            }
            self.mass[k] = m;
            self.mark_wet(k);
            if fl & TRAIL != 0 {
                self.trail.set(k);
            }
        }
        let runners = r.count("running droplets", 12, n)?;
        for _ in 0..runners {
            let k = r.u32("running droplet")? as usize;
            let v = r.f32("speed")?;
            let progress = r.f32("progress")?;
            if k >= n || self.mass[k] <= 0.0 || self.runner_at[k] != NONE {
                return Err(bad(format!("running droplet at {k} is on no water or listed twice")));
            }
            if !(v.is_finite() && v >= 0.0 && progress.is_finite() && progress >= 0.0) {
                return Err(bad(format!("running droplet at {k}: speed {v}, progress {progress}")));
            }
            self.runner_at[k] = self.runners.len() as u32;
            self.runners.push(Runner::at(k, self.width, v, progress));
        }
        let dirty = r.count("points to settle", 4, n.max(1) * 4)?;
        for _ in 0..dirty {
            let k = r.u32("point to settle")?;
            if k as usize >= n {
                return Err(bad(format!("point to settle {k} is off the lattice")));
            }
            self.dirty.push(k);
        }
        Ok(())
    }

    fn read_sources(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let sources = r.count("sources", 28, 1 << 16)?;
        for _ in 0..sources {
            let (i, j) = (r.u32("source")? as usize, r.u32("source")? as usize);
            let (lo, hi, period) = (r.f32("source mass")?, r.f32("source mass")?, r.f32("source period")?);
            let next_at = r.f64("source time")?;
            self.add_source(i, j, lo, hi, period)
                .map_err(|e| bad(format!("source: {e}")))?;
            // Between steps a source's next feed lies within a period of now
            // (anything else would feed without end, or never).
            let p = period as f64;
            if !(next_at.is_finite() && next_at >= self.time - p && next_at <= self.time + p * (1.0 + 1e-6) + 1e-9) {
                return Err(bad(format!(
                    "a source's next feed at {next_at} s is not within its period of {} s",
                    self.time
                )));
            }
            let s: &mut Source = self.sources.last_mut().expect("just added");
            s.next_at = next_at;
        }
        Ok(())
    }

    fn read_wipers(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let phase = r.f64("wiper phase")?;
        let pause = r.f64("wiper pause")?;
        let most_pause = crate::sim::wiper::INTERMITTENT_PAUSE_S * (1.0 + 1e-6);
        if !((0.0..1.0).contains(&phase) && (0.0..=most_pause).contains(&pause)) {
            return Err(bad(format!("wiper phase {phase}, pause {pause} s")));
        }
        self.wipers.phase = phase;
        self.wipers.pause_left = pause;
        let blades = r.u32("wiper beads")? as usize;
        if blades != self.wipers.beads.len() {
            return Err(bad(format!(
                "{blades} wiper beads for {} blades",
                self.wipers.beads.len()
            )));
        }
        for b in 0..blades {
            let n = r.u32("wiper bead")? as usize;
            if n != self.wipers.beads[b].len() {
                return Err(bad(format!(
                    "a wiper bead of {n} bins for a blade of {}",
                    self.wipers.beads[b].len()
                )));
            }
            for k in 0..n {
                let m = finite_nonneg("wiper bead mass", r.f64("wiper bead mass")?)?;
                self.wipers.beads[b][k] = m;
            }
        }
        if phase == 0.0 && self.wipers.bead_mass() > 0.0 {
            return Err(bad("parked wiper blades carrying water"));
        }
        Ok(())
    }

    fn read_affinity(&mut self, r: &mut Reader) -> Result<(), SimError> {
        if r.bool("affinity edited")? {
            for k in 0..self.width * self.height {
                let f = r.f32("affinity")?;
                if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
                    return Err(bad(format!("affinity {f} at point {k}")));
                }
                self.affinity[k] = f;
            }
            self.affinity_edited = true;
        }
        Ok(())
    }
}

fn write_sources(w: &mut Writer, sources: &[Source]) {
    w.u32(sources.len() as u32);
    for s in sources {
        w.u32(s.i as u32);
        w.u32(s.j as u32);
        w.f32(s.mass_min);
        w.f32(s.mass_max);
        w.f32(s.period_s);
        w.f64(s.next_at);
    }
}
