use rainpane::sim::*;
#[test]
fn probe() {
    for secs in [30.0f32, 60.0, 120.0, 180.0] {
        let mut sim = Preset::Rain.build(1);
        let t = std::time::Instant::now();
        for _ in 0..(secs * 60.0) as usize {
            sim.step(1.0 / 60.0).unwrap();
        }
        let trail = sim
            .droplets()
            .filter(|d| (d.contact_angle - sim.params().receding_angle_deg.to_radians()).abs() < 1e-4)
            .count();
        println!(
            "PROBE {secs}s: {:?} wet {} running {} trail {} mass {:.2} drained {:.2}",
            t.elapsed(),
            sim.wet_count(),
            sim.running_count(),
            trail,
            sim.total_mass(),
            sim.drained_mass()
        );
    }
}
