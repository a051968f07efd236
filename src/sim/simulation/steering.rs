//! Eq. 2 under any force in the pane's plane (`sim::force`): the three
//! neighbours nearest around the force, the water ahead there, and the edges
//! the force points out of. Used only when `Params::paper_force` is false;
//! the paper's own case stays in `running.rs`, in its own arithmetic.

use super::*;
use crate::sim::force::{self, Force, Heading, NEIGHBOURS};

/// One of the three moves around the force.
#[derive(Clone, Copy, Debug)]
pub(super) enum Move {
    /// Onto lattice point `idx`, with eq. 2's `d` and whether it holds water.
    Onto { idx: usize, d: f32, wet: bool },
    /// Off the lattice through an edge the force points out of: the water
    /// drains (weighed with the affinity of the point it leaves).
    Drain { d: f32 },
    /// Off the lattice through an edge along the force: not a candidate.
    Closed,
}

/// Where eq. 2 sends a droplet, and how far along `F̂` that takes it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Choice {
    /// The lattice point, or `None` where it drains.
    pub to: Option<usize>,
    /// Pitches advanced along `F̂` (1 for each of the paper's moves).
    pub advance: f32,
}

impl Simulation {
    pub(super) fn heading_at(&self, k: usize) -> Heading {
        self.force.heading_at(k % self.width, k / self.width, self.mass[k])
    }

    /// The moves left of `F`, nearest it and right of it, each with its
    /// neighbour's index in `NEIGHBOURS`.
    pub(super) fn moves_around(&self, i: usize, j: usize, h: &Heading) -> [(usize, Move); 3] {
        let here = j * self.width + i;
        [(h.nearest + 7) % 8, h.nearest, (h.nearest + 1) % 8].map(|n| {
            let (di, dj) = NEIGHBOURS[n];
            let w = force::weight(&self.params, h, force::delta_deg(h, n));
            let (ti, tj) = (i as i64 + di, j as i64 + dj);
            if let Some(idx) = (ti >= 0 && tj >= 0)
                .then(|| self.index(ti as usize, tj as usize))
                .flatten()
            {
                return (
                    n,
                    Move::Onto {
                        idx,
                        d: w * self.affinity[idx],
                        wet: self.wet_map.get(idx),
                    },
                );
            }
            // The edges it crosses, by their outward normals.
            let crossed = [
                (ti < 0, [-1.0, 0.0]),
                (ti >= self.width as i64, [1.0, 0.0]),
                (tj < 0, [0.0, -1.0]),
                (tj >= self.height as i64, [0.0, 1.0]),
            ];
            let open = crossed.iter().any(|&(c, n)| c && Force::open_edge(h, n));
            (
                n,
                if open {
                    Move::Drain {
                        d: w * self.affinity[here],
                    }
                } else {
                    Move::Closed
                },
            )
        })
    }

    /// Eq. 2 generalised: with water at any candidate it follows the water
    /// (the one nearest `F` first, else the wetter of the other two); with
    /// none it takes the largest `d` (ties: nearest `F`, then left of it).
    /// Where the move nearest `F` leaves the lattice, the water drains.
    #[inline(never)] // out of line, so the paper's own moves stay small
    pub(super) fn steer(&self, i: usize, j: usize) -> Choice {
        let h = self.heading_at(j * self.width + i);
        let [left, centre, right] = self.moves_around(i, j, &h);
        let choice = |n: usize, to: Option<usize>| Choice {
            to,
            advance: force::advance(&h, n),
        };
        let Move::Onto { idx, d, wet } = centre.1 else {
            // Within 22.5° of F, it can only leave through an open edge.
            return choice(centre.0, None);
        };
        if wet {
            return choice(centre.0, Some(idx));
        }
        let mass_of = |m: &Move| match *m {
            Move::Onto { idx, .. } => self.mass[idx],
            _ => 0.0,
        };
        let (ml, mr) = (mass_of(&left.1), mass_of(&right.1));
        if ml > 0.0 || mr > 0.0 {
            let (n, m) = if ml >= mr { left } else { right };
            let Move::Onto { idx, .. } = m else {
                unreachable!("wet water lies on the lattice")
            };
            return choice(n, Some(idx));
        }
        let mut best = (centre.0, Some(idx), d);
        for (n, m) in [left, right] {
            let (to, d) = match m {
                Move::Onto { idx, d, .. } => (Some(idx), d),
                Move::Drain { d } => (None, d),
                Move::Closed => continue,
            };
            if d > best.2 {
                best = (n, to, d);
            }
        }
        choice(best.0, best.1)
    }

    /// Whether any of the three candidates around `F` holds water.
    #[inline(never)]
    pub(super) fn water_ahead_steered(&self, i: usize, j: usize) -> bool {
        let h = self.heading_at(j * self.width + i);
        Self::wet_ahead(&self.moves_around(i, j, &h))
    }

    fn wet_ahead(moves: &[(usize, Move); 3]) -> bool {
        moves.iter().any(|(_, m)| matches!(m, Move::Onto { wet: true, .. }))
    }

    /// The candidates as the move log shows them: left of `F`, nearest it,
    /// right of it (`None` off the lattice).
    #[inline(never)]
    pub(super) fn candidates_steered(&self, i: usize, j: usize) -> [Option<Candidate>; 3] {
        let h = self.heading_at(j * self.width + i);
        self.moves_around(i, j, &h).map(|(_, m)| match m {
            Move::Onto { idx, d, wet } => Some(Candidate {
                i: idx % self.width,
                j: idx / self.width,
                d,
                wet,
            }),
            _ => None,
        })
    }

    /// Eq. 5 and 7 under the force, then the moves the speed pays for
    /// (each costing its advance along `F̂`).
    pub(super) fn move_runners_steered(&mut self, h: f32) {
        let (a_d, a_w, a_dec) = (self.params.accel_dry, self.params.accel_wet, self.params.decel_dry_at());
        let inv_pitch = 1.0 / self.params.pitch_cm;
        let mut r = 0;
        while r < self.runners.len() {
            let k = self.runners[r].idx as usize;
            let (i, j) = (k % self.width, k / self.width);
            let heading = self.heading_at(k);
            let ahead = Self::wet_ahead(&self.moves_around(i, j, &heading));
            if self.force.slows(self.mass[k], &heading) && !ahead {
                if !self.slow_down(r, a_dec, h) {
                    continue;
                }
            } else {
                // a(φ) = a(90°)·sin φ, with |F|/(m g) for sin φ.
                self.runners[r].v += if ahead { a_w } else { a_d } * heading.s as f32 * h;
            }
            let run = &mut self.runners[r];
            run.progress += run.v * h * inv_pitch;
            let mut alive = true;
            while alive {
                let k = self.runners[r].idx as usize;
                let choice = self.steer(k % self.width, k / self.width);
                if self.runners[r].progress < choice.advance {
                    break;
                }
                self.runners[r].progress -= choice.advance;
                alive = self.move_to(r, choice.to.map(|t| (t % self.width, t / self.width)));
            }
            if alive {
                r += 1;
            }
        }
    }
}
