//! A simulation's caps kept from frame to frame: each in a slot of its own,
//! made again only where the simulation's journal says the water changed
//! (and for the running droplets, whose contact angle follows the water
//! ahead). Most droplets stand still, so a frame's work follows the few
//! that move, arrive or dry, not the thousands that stay; what changed is
//! handed on (`changes`), so the caps texture and the footprints are
//! redone only there.
//!
//! After `update`, the slots hold exactly `caps_from_sim`'s caps (in
//! another order): tests/caps_kept.rs holds them to it through rain,
//! running, merging, wipers, fog and new parameters.

use super::caps::{cap_of, Cap};
use crate::sim::{JournalMark, Simulation};
use std::collections::HashMap;

/// One slot's change: its cap before (None: the slot was free) and now
/// (None: the water there dried, left or merged).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CapChange {
    pub slot: u32,
    pub old: Option<Cap>,
    pub new: Option<Cap>,
}

#[derive(Default)]
pub struct CapSet {
    slots: Vec<Option<Cap>>,
    /// Lattice index → slot.
    slot_of: HashMap<u32, u32>,
    free: Vec<u32>,
    /// What the caps were made from: the journal's mark, and the seed and
    /// pitch (the caps' places).
    made: Option<(JournalMark, u64, u32)>,
    /// The running droplets' points, as the last update read them.
    running: Vec<u32>,
    /// The last update's changes; `full` when every slot was made anew.
    changes: Vec<CapChange>,
    full: bool,
    scratch: Vec<u32>,
}

impl CapSet {
    pub fn new() -> CapSet {
        CapSet::default()
    }

    /// The caps of `sim` now; what changed is in `changes` (or `full`).
    pub fn update(&mut self, sim: &Simulation) {
        let (seed, pitch) = (sim.seed(), sim.params().pitch_cm);
        self.changes.clear();
        let touched = match self.made {
            Some((mark, s, p)) if s == seed && p == pitch.to_bits() => sim.touched_since(mark),
            _ => None,
        };
        self.made = Some((sim.journal_mark(), seed, pitch.to_bits()));
        let Some(touched) = touched else {
            return self.make_all(sim, seed, pitch);
        };
        self.full = false;
        let mut points = std::mem::take(&mut self.scratch);
        points.clear();
        points.extend_from_slice(touched);
        points.append(&mut self.running);
        self.running.extend(sim.running_points().map(|k| k as u32));
        points.extend_from_slice(&self.running);
        points.sort_unstable();
        points.dedup();
        // Slots freed now are taken again only from the next update, so a
        // slot changes at most once in one.
        let mut freed = Vec::new();
        for &k in &points {
            let new = sim.droplet_at(k as usize).and_then(|d| cap_of(&d, seed, pitch));
            match (self.slot_of.get(&k).copied(), new) {
                (None, None) => {}
                (Some(slot), new) => {
                    let old = self.slots[slot as usize];
                    if old.map(|c| c.bits()) == new.map(|c| c.bits()) {
                        continue;
                    }
                    self.slots[slot as usize] = new;
                    if new.is_none() {
                        self.slot_of.remove(&k);
                        freed.push(slot);
                    }
                    self.changes.push(CapChange { slot, old, new });
                }
                (None, Some(cap)) => {
                    let slot = self.take_slot(k, cap);
                    self.changes.push(CapChange {
                        slot,
                        old: None,
                        new: Some(cap),
                    });
                }
            }
        }
        self.scratch = points;
        self.free.append(&mut freed);
    }

    fn make_all(&mut self, sim: &Simulation, seed: u64, pitch: f32) {
        self.full = true;
        self.slots.clear();
        self.slot_of.clear();
        self.free.clear();
        let width = sim.width();
        for d in sim.droplets() {
            if let Some(cap) = cap_of(&d, seed, pitch) {
                self.take_slot((d.j * width + d.i) as u32, cap);
            }
        }
        self.running.clear();
        self.running.extend(sim.running_points().map(|k| k as u32));
    }

    fn take_slot(&mut self, k: u32, cap: Cap) -> u32 {
        let slot = match self.free.pop() {
            Some(s) => {
                self.slots[s as usize] = Some(cap);
                s
            }
            None => {
                self.slots.push(Some(cap));
                (self.slots.len() - 1) as u32
            }
        };
        self.slot_of.insert(k, slot);
        slot
    }

    /// Every slot: a cap, or None where free.
    pub fn slots(&self) -> &[Option<Cap>] {
        &self.slots
    }

    /// The caps, in slot order.
    pub fn caps(&self) -> impl Iterator<Item = &Cap> + '_ {
        self.slots.iter().flatten()
    }

    pub fn len(&self) -> usize {
        self.slot_of.len()
    }

    pub fn is_empty(&self) -> bool {
        self.slot_of.is_empty()
    }

    /// Whether the last update made every slot anew (then `changes` is
    /// empty and readers redo everything).
    pub fn full(&self) -> bool {
        self.full
    }

    /// The last update's changes, at most one per slot.
    pub fn changes(&self) -> &[CapChange] {
        &self.changes
    }

    /// No simulation (the inner surface before fog beads up there): no
    /// caps; a full change when there were some.
    pub fn update_none(&mut self) {
        self.changes.clear();
        self.full = self.made.is_some() || !self.slots.is_empty();
        if self.full {
            *self = CapSet {
                full: true,
                ..CapSet::default()
            };
        }
    }
}
