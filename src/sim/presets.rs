//! Set-ups that reproduce the paper's figures (§4), plus a rainy window.
//!
//! Each preset is a lattice size, parameters and the initial water or
//! feeding; `build` makes the `Simulation`. Lattices default to the paper's
//! image aspect (512 × 395) at half its resolution: 256 × 198 points, which at
//! the default pitch of 0.2 cm is a pane of 51 × 40 cm.

use super::{Params, SimError, Simulation};

/// The paper's figures, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    /// Fig. 8: droplets of increasing mass from right to left, shown after
    /// four seconds; the lighter, the shorter the stream.
    Fig8,
    /// Fig. 9: random amounts fed every second at ten fixed positions;
    /// droplets follow the streams.
    Fig9,
    /// Fig. 10: random amounts at random positions, in advance; the heavy
    /// ones run and merge with what lies in their path.
    Fig10,
    /// Fig. 11: a windowpane at 90°, Table 1, fed as in Fig. 9.
    Fig11,
    /// Fig. 12: a windshield at 35°, water scattered in advance as in Fig. 10
    /// and raindrops fed every frame.
    Fig12,
    /// A vertical window in the rain: Table 1 plus rain, joining, coalescence
    /// and evaporation. The demo's default.
    Rain,
    /// Beyond the paper: a car's windshield curved both ways, raked at 30°,
    /// at 50 km/h in the rain with the wipers on (Kaneda, Ikeda and
    /// Yamashita 1999 took the model to windshields; `sim::curve`).
    Car,
    /// Beyond the paper: a bus's side window curved across the glass (a
    /// cylinder of 90 cm about an upright axis), the bus under way in the
    /// rain.
    Bus,
}

impl Preset {
    pub const ALL: [Preset; 8] = [
        Preset::Fig8,
        Preset::Fig9,
        Preset::Fig10,
        Preset::Fig11,
        Preset::Fig12,
        Preset::Rain,
        Preset::Car,
        Preset::Bus,
    ];

    /// Short name for URLs and the page: `fig8` … `fig12`, `rain`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Fig8 => "fig8",
            Preset::Fig9 => "fig9",
            Preset::Fig10 => "fig10",
            Preset::Fig11 => "fig11",
            Preset::Fig12 => "fig12",
            Preset::Rain => "rain",
            Preset::Car => "car",
            Preset::Bus => "bus",
        }
    }

    pub fn from_name(name: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name().eq_ignore_ascii_case(name))
    }

    /// One line for a menu.
    pub fn title(self) -> &'static str {
        match self {
            Preset::Fig8 => "Fig. 8 — droplets of increasing mass, right to left",
            Preset::Fig9 => "Fig. 9 — ten sources fed every second",
            Preset::Fig10 => "Fig. 10 — random water in advance",
            Preset::Fig11 => "Fig. 11 — windowpane, 90°, Table 1",
            Preset::Fig12 => "Fig. 12 — windshield, 35°, rain",
            Preset::Rain => "Rainy window — Table 1 with rain",
            Preset::Car => "Car — a curved windshield at 50 km/h, wipers on",
            Preset::Bus => "Bus — a side window curved across, under way",
        }
    }

    /// Seconds of simulation the figure shows (Fig. 8: four seconds).
    pub fn showcase_seconds(self) -> f32 {
        match self {
            Preset::Fig8 => 4.0,
            Preset::Fig9 => 12.0,
            Preset::Fig10 => 6.0,
            Preset::Fig11 => 20.0,
            Preset::Fig12 => 8.0,
            Preset::Rain => 30.0,
            Preset::Car => 8.0,
            Preset::Bus => 20.0,
        }
    }

    pub fn params(self) -> Params {
        match self {
            Preset::Fig8 | Preset::Fig9 | Preset::Fig10 | Preset::Fig11 => Params::paper_table1(),
            Preset::Fig12 => Params::windshield(),
            Preset::Rain => Params::windowpane_rain(),
            Preset::Car => Params {
                angle_deg: 30.0,
                rain_rate: 1200.0,
                wiper: super::WiperMode::Low,
                wiper_length_cm: 44.0,
                wiper_blade_cm: 34.0,
                wind_kmh: 50.0,
                wind_dir_deg: 180.0,
                curve: super::Curve::Windshield,
                curve_radius_cm: 200.0,
                crown_radius_cm: 800.0,
                ..Params::windshield()
            },
            Preset::Bus => Params {
                rain_rate: 800.0,
                // The air runs back along the bus's side, to the left.
                wind_kmh: 30.0,
                wind_dir_deg: -90.0,
                curve: super::Curve::Cylinder,
                curve_axis: super::CurveAxis::Down,
                curve_radius_cm: 90.0,
                ..Params::windowpane_rain()
            },
        }
    }

    /// Default lattice (width, height).
    pub fn lattice(self) -> (usize, usize) {
        match self {
            // Wide enough that the eight streams, 25 columns apart, meander
            // without meeting (at 18 apart a heavy one sometimes ran into
            // its neighbour's stream and ended with it).
            Preset::Fig8 => (224, 128),
            // 92 × 50 cm of windshield.
            Preset::Car => (460, 250),
            _ => (256, 198),
        }
    }

    /// The preset on its default lattice.
    pub fn build(self, seed: u64) -> Simulation {
        let (w, h) = self.lattice();
        self.build_sized(w, h, seed)
            .expect("presets are valid on their own lattice")
    }

    /// The preset on a lattice of another size (positions scale with it).
    pub fn build_sized(self, width: usize, height: usize, seed: u64) -> Result<Simulation, SimError> {
        let mut sim = Simulation::new(width, height, self.params(), seed)?;
        let at = |fx: f32, n: usize| ((fx * n as f32) as usize).min(n - 1);
        match self {
            Preset::Fig8 => {
                // Eight droplets, heavier towards the left: 0.16 g … 0.96 g,
                // evenly spaced in ln(m / m_c^d), since a stream's length
                // grows as that logarithm (eq. 3 takes a share w2·f of the
                // mass each row until it falls below m_c^d).
                let n = 8;
                let (lo, hi) = ((0.16f32 / 0.08).ln(), (0.96f32 / 0.08).ln());
                for d in 0..n {
                    let i = at(0.9 - 0.8 * d as f32 / (n - 1) as f32, width);
                    let mass = 0.08 * (lo + (hi - lo) * d as f32 / (n - 1) as f32).exp();
                    sim.add_water(i, at(0.06, height), mass)?;
                }
            }
            Preset::Fig9 | Preset::Fig11 => {
                // Ten sources spread across the upper part of the pane, at
                // rows that differ a little (a seeded jitter), fed every
                // second with 0.02–0.12 g (so each starts a droplet every
                // couple of seconds).
                let mut rng = super::Rng::new(seed ^ 0xF19);
                for s in 0..10 {
                    let fx = (s as f32 + 0.5) / 10.0 + (rng.next_f64() as f32 - 0.5) * 0.04;
                    let fy = 0.04 + rng.next_f64() as f32 * 0.12;
                    sim.add_source(at(fx, width), at(fy, height), 0.02, 0.12, 1.0)?;
                }
            }
            Preset::Fig10 => {
                // About 250 on the default lattice, a fifth of them above m_c^s.
                let count = width * height / 200;
                sim.scatter(count, 0.01, 0.2)?;
            }
            Preset::Fig12 | Preset::Car => {
                let count = width * height / 60;
                sim.scatter(count, 0.002, 0.12)?;
            }
            Preset::Rain | Preset::Bus => {
                let count = width * height / 80;
                sim.scatter(count, 0.002, 0.06)?;
            }
        }
        Ok(sim)
    }
}

/// A window that has been raining: the `rain` preset run for
/// `Preset::weathering_seconds` at its own rules and a fixed `dt`, a slice at
/// a time, so the page can show the fresh preset at once and swap this in
/// when it is done. The same seed gives the same weathered pane, natively
/// and in the browser.
#[derive(Clone, Debug)]
pub struct Weathering {
    sim: Simulation,
    steps_left: usize,
    steps: usize,
}

impl Preset {
    /// Seconds the preset has already been raining when it is first shown:
    /// minutes for `rain` (streams and trails, not beads on dry glass); 0 for
    /// the figure presets, which start as the paper says.
    pub fn weathering_seconds(self) -> f32 {
        match self {
            Preset::Rain => WEATHERING_S,
            _ => 0.0,
        }
    }

    /// The preset after its weathering, all at once (the still renderer's,
    /// and the page's once its `Weathering` is done).
    pub fn build_weathered(self, seed: u64) -> Simulation {
        match Weathering::new(self, seed) {
            Some(mut w) => {
                while !w.advance(usize::MAX) {}
                w.into_simulation()
            }
            None => self.build(seed),
        }
    }
}

/// The `rain` preset's weathering: 150 s, long enough for streams to cross
/// the pane and leave trails (its streams first reach the bottom after about
/// a minute).
const WEATHERING_S: f32 = 150.0;

impl Weathering {
    /// `None` where the preset has no weathering.
    pub fn new(preset: Preset, seed: u64) -> Option<Weathering> {
        let s = preset.weathering_seconds();
        (s > 0.0).then(|| {
            let steps = (s / super::MAX_SUBSTEP).round() as usize;
            Weathering {
                sim: preset.build(seed),
                steps_left: steps,
                steps,
            }
        })
    }

    /// Runs up to `steps` more steps of `MAX_SUBSTEP`; true once done.
    pub fn advance(&mut self, steps: usize) -> bool {
        let n = steps.min(self.steps_left);
        for _ in 0..n {
            self.sim
                .step(super::MAX_SUBSTEP)
                .expect("a fixed, finite dt is always accepted");
        }
        self.steps_left -= n;
        self.steps_left == 0
    }

    /// 0 at the start, 1 when done.
    pub fn progress(&self) -> f32 {
        1.0 - self.steps_left as f32 / self.steps.max(1) as f32
    }

    pub fn into_simulation(self) -> Simulation {
        self.sim
    }
}
