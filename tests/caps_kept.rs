//! `optics::CapSet` keeps a simulation's caps from frame to frame, redoing
//! only the points its journal names: after every update its caps are
//! exactly `caps_from_sim`'s, through everything that changes water (rain,
//! running and merging droplets, evaporation, the wipers, fog beading up
//! inside, a finger's wipe, new parameters, a droplet put by hand), and its
//! changes say what changed.

mod common;

use common::H;
use rainpane::optics::{caps_from_sim, Cap, CapSet};
use rainpane::sim::{Params, Preset, Simulation, WiperMode};

fn sorted(caps: impl Iterator<Item = Cap>) -> Vec<[u32; 5]> {
    let mut v: Vec<_> = caps.map(|c| c.bits()).collect();
    v.sort_unstable();
    v
}

/// Updates `set` from `sim` and checks it against a full remake; returns
/// how many slots changed (or None for a full remake).
fn check(set: &mut CapSet, before: &[[u32; 5]], sim: &Simulation) -> Option<usize> {
    set.update(sim);
    let want = sorted(caps_from_sim(sim).into_iter());
    assert_eq!(sorted(set.caps().copied()), want, "the kept caps differ from a remake");
    assert_eq!(set.len(), want.len());
    if set.full() {
        return None;
    }
    // Applying the changes to the caps before gives the caps now.
    let mut after = before.to_vec();
    for c in set.changes() {
        if let Some(old) = c.old {
            let at = after
                .iter()
                .position(|b| *b == old.bits())
                .expect("a changed cap was there");
            after.swap_remove(at);
        }
        if let Some(new) = c.new {
            after.push(new.bits());
        }
        assert_eq!(set.slots()[c.slot as usize], c.new);
    }
    after.sort_unstable();
    assert_eq!(after, want, "the changes do not lead from the caps before to these");
    Some(set.changes().len())
}

fn follow(sim: &mut Simulation, frames: usize, mut each: impl FnMut(&mut Simulation, usize)) -> (usize, usize, usize) {
    let mut set = CapSet::new();
    let mut before = Vec::new();
    let (mut changed, mut full) = (0, 0);
    let (mut inner_set, mut inner_before) = (CapSet::new(), Vec::new());
    for f in 0..frames {
        each(sim, f);
        sim.step(H).unwrap();
        match check(&mut set, &before, sim) {
            Some(n) => changed += n,
            None => full += 1,
        }
        before = sorted(set.caps().copied());
        if let Some(inner) = sim.inside() {
            check(&mut inner_set, &inner_before, inner);
            inner_before = sorted(inner_set.caps().copied());
        }
    }
    assert!(inner_before.len() <= inner_set.len());
    (changed, full, inner_set.len())
}

#[test]
fn rain_running_and_merging() {
    let mut sim = Preset::Rain.build(3);
    let (changed, full, _) = follow(&mut sim, 240, |sim, f| {
        if f == 100 {
            sim.add_water(40, 10, 0.3).unwrap();
        }
    });
    assert_eq!(full, 1, "only the first update is a full one");
    assert!(changed > 200, "rain changed {changed} caps");
}

#[test]
fn wipers_fog_and_a_finger() {
    let mut sim = Preset::Fig12.build(5);
    let p = Params {
        wiper: WiperMode::High,
        humidity: 1.0,
        ..sim.params().clone()
    };
    sim.set_params(p).unwrap();
    let (changed, _, _) = follow(&mut sim, 300, |sim, f| {
        if f == 200 {
            sim.wipe_fog(5.0, 5.0, 30.0, 20.0, 2.0).unwrap();
        }
    });
    assert!(changed > 0);
}

/// A finger's strokes gather fog past the critical mass; it beads up on S1
/// and runs down inside (as tests/focus_fog.rs makes it): the inner
/// surface's caps are kept as well.
#[test]
fn fog_beading_up_inside() {
    let params = Params {
        humidity: 1.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(256, 198, params, 3).unwrap();
    common::run(&mut sim, 120.0);
    let (ex, ey) = (25.0f32, 15.0f32);
    let (_, _, inner) = follow(&mut sim, 90, |sim, f| {
        // Strokes fanning in to one point, three times round, one a frame.
        if f < 48 {
            let a = std::f32::consts::PI * (0.1 + 0.8 * ((f % 16) as f32 + (f / 16) as f32 / 3.0) / 16.0);
            let (sx, sy) = (ex + 22.0 * a.cos(), ey + 22.0 * a.sin());
            for s in 0..40 {
                let at = |t: f32| (sx + t * (ex - sx), sy + t * (ey - sy));
                let ((x0, y0), (x1, y1)) = (at(s as f32 / 40.0), at((s + 1) as f32 / 40.0));
                sim.wipe_fog(x0, y0, x1, y1, 0.75).unwrap();
            }
        }
    });
    assert!(inner > 0, "fog beaded up on the inner surface");
}

#[test]
fn new_parameters_remake_every_cap() {
    let mut sim = Preset::Fig11.build(1);
    sim.scatter(3000, 0.003, 0.07).unwrap();
    let mut set = CapSet::new();
    check(&mut set, &[], &sim);
    sim.step(H).unwrap();
    let before = sorted(set.caps().copied());
    let few = check(&mut set, &before, &sim).expect("a step is not a full remake");
    assert!(few < 200, "{few} of 3000 standing droplets changed in a frame");
    let p = Params {
        contact_angle_deg: sim.params().contact_angle_deg + 5.0,
        ..sim.params().clone()
    };
    sim.set_params(p).unwrap();
    assert_eq!(
        check(&mut set, &before, &sim),
        None,
        "a new contact angle remakes every cap"
    );
    // Another simulation, or a clone of this one, is never read as this one.
    let other = sim.clone();
    assert_eq!(check(&mut set, &[], &other), None);
}
