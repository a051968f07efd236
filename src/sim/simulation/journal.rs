//! Which points' water changed, for readers that keep what they made from
//! it (the renderer's caps and footprints): each change to a point's mass,
//! stream flag or running state is noted, and a reader asks for the points
//! noted since it last looked. Most droplets stand still, so a frame redoes
//! the few that changed instead of all of them.
//!
//! The journal is bounded: past `LIMIT` notes it forgets them, and a reader
//! further behind is told to read everything again. A clone has a journal
//! of its own (a new id), so a reader never mistakes one simulation's notes
//! for another's.

use std::sync::atomic::{AtomicU64, Ordering};

/// Notes kept before the journal forgets them.
const LIMIT: usize = 1 << 16;

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

fn fresh_id() -> u64 {
    NEXT_ID.fetch_add(1, Ordering::Relaxed)
}

/// Where a reader stands in a simulation's journal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct JournalMark {
    id: u64,
    seq: u64,
}

#[derive(Debug)]
pub(crate) struct Journal {
    id: u64,
    /// The sequence number of `points[0]`.
    from: u64,
    points: Vec<u32>,
}

impl Clone for Journal {
    fn clone(&self) -> Journal {
        Journal {
            id: fresh_id(),
            from: self.from,
            points: self.points.clone(),
        }
    }
}

impl Journal {
    pub(crate) fn new() -> Journal {
        Journal {
            id: fresh_id(),
            from: 0,
            points: Vec::new(),
        }
    }

    pub(crate) fn touch(&mut self, k: usize) {
        if self.points.len() >= LIMIT {
            self.forget_all();
        }
        self.points.push(k as u32);
    }

    /// Every point may have changed (new parameters): readers read all.
    pub(crate) fn forget_all(&mut self) {
        // One past the end, so that a reader at the end is behind too.
        self.from += self.points.len() as u64 + 1;
        self.points.clear();
    }

    pub(crate) fn mark(&self) -> JournalMark {
        JournalMark {
            id: self.id,
            seq: self.from + self.points.len() as u64,
        }
    }

    pub(crate) fn since(&self, mark: JournalMark) -> Option<&[u32]> {
        if mark.id != self.id || mark.seq < self.from {
            return None;
        }
        self.points.get((mark.seq - self.from) as usize..)
    }
}
