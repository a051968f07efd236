//! Reading the state: sizes, parameters, clocks, the mass ledger, the water
//! per point and the droplets the renderer draws.

use super::*;

impl Simulation {
    pub fn width(&self) -> usize {
        self.width
    }
    pub fn height(&self) -> usize {
        self.height
    }
    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// Simulated seconds since `new`.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Calls to `step` so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The pane's size in cm (width, height).
    pub fn size_cm(&self) -> (f32, f32) {
        (
            self.width as f32 * self.params.pitch_cm,
            self.height as f32 * self.params.pitch_cm,
        )
    }

    /// The glass's inclination at `(i, j)` from the horizontal, degrees: the
    /// pane's `angle_deg` on flat glass, the local one on curved glass.
    pub fn slope_deg_at(&self, i: usize, j: usize) -> f64 {
        let (i, j) = (i.min(self.width - 1), j.min(self.height - 1));
        match self.force.patch() {
            Some(patch) => {
                let (g, _) = patch.gravity_at(i, j, crate::sim::curve::world_down(&self.params));
                g[0].hypot(g[1]).min(1.0).asin().to_degrees()
            }
            None => self.params.angle_deg as f64,
        }
    }

    /// The force on the water at `(i, j)` as eq. 1, 2, 5 and 7 weigh it
    /// (`sim::force`): gravity's share there and the wind.
    pub fn force_at(&self, i: usize, j: usize) -> crate::sim::force::Heading {
        let (i, j) = (i.min(self.width - 1), j.min(self.height - 1));
        self.force.heading_at(i, j, self.mass[j * self.width + i])
    }

    /// `m_ij`, g; 0 outside the lattice.
    pub fn mass(&self, i: usize, j: usize) -> f32 {
        self.index(i, j).map_or(0.0, |k| self.mass[k] as f32)
    }

    /// `f_ij`; 0 outside the lattice.
    pub fn affinity(&self, i: usize, j: usize) -> f32 {
        self.index(i, j).map_or(0.0, |k| self.affinity[k])
    }

    /// The whole affinity field, row-major (`j * width + i`).
    pub fn affinity_field(&self) -> &[f32] {
        &self.affinity
    }

    /// Whether a running droplet is at `(i, j)`.
    pub fn is_running(&self, i: usize, j: usize) -> bool {
        self.index(i, j).is_some_and(|k| self.runner_at[k] != NONE)
    }

    /// Speed of the droplet at `(i, j)`, cm/s (0 if resting or dry).
    pub fn velocity(&self, i: usize, j: usize) -> f32 {
        match self.index(i, j) {
            Some(k) if self.runner_at[k] != NONE => self.runners[self.runner_at[k] as usize].v,
            _ => 0.0,
        }
    }

    /// Water on the pane, g, including what the wiper blades carry.
    pub fn total_mass(&self) -> f64 {
        self.wet.iter().map(|&k| self.mass[k as usize]).sum::<f64>() + self.wipers.bead_mass()
    }
    /// Water fed so far (rain, sources, `add_water`, `scatter`), g.
    pub fn fed_mass(&self) -> f64 {
        self.fed
    }
    /// Water that ran off the bottom edge, g.
    pub fn drained_mass(&self) -> f64 {
        self.drained
    }
    /// Water that evaporated, g.
    pub fn evaporated_mass(&self) -> f64 {
        self.evaporated
    }
    /// The mass ledger's gap, g: fed less (on the pane + drained +
    /// evaporated). Zero but for rounding: water is never made or lost.
    pub fn ledger_imbalance(&self) -> f64 {
        self.fed - (self.total_mass() + self.drained + self.evaporated)
    }
    /// Raindrops that have landed so far (from `rain_rate` and `drop_rain_at`).
    pub fn raindrops(&self) -> u64 {
        self.raindrops
    }
    /// Droplets running now.
    pub fn running_count(&self) -> usize {
        self.runners.len()
    }
    /// Wet lattice points now.
    pub fn wet_count(&self) -> usize {
        self.wet.len()
    }
    pub fn sources(&self) -> &[Source] {
        &self.sources
    }

    /// Starts (or stops) recording every move in a log read by `take_moves`.
    pub fn record_moves(&mut self, on: bool) {
        self.moves = on.then(Vec::new);
    }

    /// The moves recorded since the last call (empty if not recording).
    pub fn take_moves(&mut self) -> Vec<MoveEvent> {
        self.moves.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// One `Droplet` per wet point, in no particular order.
    pub fn droplets(&self) -> impl Iterator<Item = Droplet> + '_ {
        let angles = self.angles_rad();
        self.wet.iter().map(move |&k| self.droplet_of(k as usize, angles))
    }

    /// The droplet at lattice index `k` (`j · width + i`), if it is wet.
    pub fn droplet_at(&self, k: usize) -> Option<Droplet> {
        (k < self.mass.len() && self.wet_pos[k] != NONE).then(|| self.droplet_of(k, self.angles_rad()))
    }

    /// The lattice indices of the running droplets. Their contact angle
    /// follows the water ahead of them (θ_A or θ_R), which changes without
    /// their own water changing, so a reader of the journal reads them anew.
    pub fn running_points(&self) -> impl Iterator<Item = usize> + '_ {
        self.runners.iter().map(|r| r.idx as usize)
    }

    /// Where the journal of changed points stands now (`touched_since`).
    pub fn journal_mark(&self) -> JournalMark {
        self.journal.mark()
    }

    /// The lattice indices whose water (mass, stream flag, running state)
    /// changed since `mark`, with repeats; None when the journal no longer
    /// reaches back that far, or `mark` is another simulation's: then every
    /// point may have changed.
    pub fn touched_since(&self, mark: JournalMark) -> Option<&[u32]> {
        self.journal.since(mark)
    }

    /// θ, θ_A, θ_R in radians.
    fn angles_rad(&self) -> [f32; 3] {
        let p = &self.params;
        [p.contact_angle_deg, p.advancing_angle_deg, p.receding_angle_deg].map(f32::to_radians)
    }

    fn droplet_of(&self, k: usize, [theta, theta_a, theta_r]: [f32; 3]) -> Droplet {
        let (i, j) = (k % self.width, k / self.width);
        let r = self.runner_at[k];
        let (velocity, angle) = if r != NONE {
            let ahead = self.water_ahead(i, j);
            (self.runners[r as usize].v, if ahead { theta_r } else { theta_a })
        } else if self.trail.get(k) {
            (0.0, theta_r)
        } else {
            (0.0, theta)
        };
        let mass = self.mass[k] as f32;
        Droplet {
            i,
            j,
            mass,
            velocity,
            radius: droplet_radius(mass, angle),
            contact_angle: angle,
        }
    }

    /// Checks the books against the masses: the wet list, its positions and
    /// the wet map name exactly the points with water, and each running
    /// droplet stands on water and is indexed where it stands. For tests
    /// (it visits every point); the inner surface's lattice too.
    #[doc(hidden)]
    pub fn check_books(&self) -> Result<(), String> {
        for (k, &m) in self.mass.iter().enumerate() {
            let listed = self.wet_pos[k] != NONE;
            if (m > 0.0) != listed || listed != self.wet_map.get(k) || !(m >= 0.0) {
                return Err(format!(
                    "point {k}: mass {m}, listed {listed}, mapped {}",
                    self.wet_map.get(k)
                ));
            }
            if listed && self.wet[self.wet_pos[k] as usize] as usize != k {
                return Err(format!("point {k}: its place in the wet list holds another"));
            }
        }
        for (r, run) in self.runners.iter().enumerate() {
            let k = run.idx as usize;
            if (run.i as usize, run.j as usize) != (k % self.width, k / self.width) {
                return Err(format!(
                    "running droplet {r} at {k} says it is at ({}, {})",
                    run.i, run.j
                ));
            }
            if self.mass[k] <= 0.0 || self.runner_at[k] != r as u32 {
                return Err(format!(
                    "running droplet {r} at {k}: mass {}, indexed {}",
                    self.mass[k], self.runner_at[k]
                ));
            }
        }
        match &self.inside {
            Some(inside) => inside.check_books(),
            None => Ok(()),
        }
    }
}
