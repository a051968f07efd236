use rainpane::sim::*;
fn main() {
    let p = Params {
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(1, 200, p, 7).unwrap();
    for j in 8..200 {
        sim.add_water(0, j, 0.005).unwrap();
    }
    sim.add_water(0, 0, 0.16).unwrap();
    for s in 0..480 {
        sim.step(1.0 / 60.0).unwrap();
        if s % 20 == 0 {
            let d: Vec<_> = sim.droplets().filter(|d| sim.is_running(d.i, d.j)).collect();
            println!("{s} {:?} drained {}", d, sim.drained_mass());
        }
    }
}
