//! A run's log run again reaches the same state (`pane::run_log`,
//! `pane::replay`): the same lattice, bit for bit (the snapshot), the same
//! ledger and time; and a log that is damaged is refused by name.

use rainpane::optics::RayRule;
use rainpane::pane::param_values::{apply, PaneSettings, PaneState, Value};
use rainpane::pane::preset_view as pane;
use rainpane::pane::replay::Replay;
use rainpane::pane::run_log::{live_dt, Action, RunLog, MAX_ACTIONS};
use rainpane::pane::ViewMode;
use rainpane::sim::{Preset, Simulation};

/// A pane as the page drives it: each change made and logged, as the
/// wasm app does.
struct Live {
    sim: Simulation,
    log: RunLog,
}

fn settings(preset: Preset) -> PaneState<'static> {
    PaneState {
        preset,
        rule: RayRule::FresnelBlend,
        mode: ViewMode::Rendered,
        scene: "day",
        transparent: false,
        antialias: true,
        aperture: 0.0,
        focus: 100.0,
    }
}

impl Live {
    fn new(preset: Preset, seed: u64) -> Live {
        let sim = pane::reset(preset, seed, preset.build(seed).params().clone()).unwrap();
        let log = RunLog::new(preset, seed, sim.params(), &settings(preset));
        Live { sim, log }
    }
    /// A frame of `ms` as the animation frame gives it.
    fn frame(&mut self, ms: f64) {
        let dt = live_dt(ms / 1000.0);
        self.sim.step(dt as f32).unwrap();
        self.log.step(dt);
    }
    fn set(&mut self, pairs: &[(&str, Value)]) {
        let mut p = self.sim.params().clone();
        let mut s = PaneSettings::default();
        for (k, v) in pairs {
            apply(k, v, &mut p, &mut s).unwrap();
        }
        self.sim.set_params(p).unwrap();
        self.log
            .params(pairs.iter().map(|(k, v)| (k.to_string(), v.clone())).collect());
    }
    fn droplet(&mut self, i: usize, j: usize, mass: f64) {
        self.sim.add_water(i, j, mass as f32).unwrap();
        self.log.droplet(i, j, mass);
    }
    fn wipe(&mut self, from: (f32, f32), to: (f32, f32), r: f32) {
        self.sim.wipe_fog(from.0, from.1, to.0, to.1, r).unwrap();
        self.log.wipe(from, to, r);
    }
}

fn same_run(a: &Simulation, b: &Simulation) {
    assert_eq!(a.time(), b.time());
    assert_eq!(a.steps(), b.steps());
    assert_eq!(a.fed_mass(), b.fed_mass());
    assert_eq!(a.drained_mass(), b.drained_mass());
    assert_eq!(a.evaporated_mass(), b.evaporated_mass());
    assert_eq!(a.raindrops(), b.raindrops());
    assert!(a.snapshot() == b.snapshot(), "the lattices differ");
}

/// Frames of uneven length, as a browser's animation frames come.
fn frames(live: &mut Live, n: usize, k: usize) {
    for f in 0..n {
        live.frame(16.6 + ((f * 7 + k) % 5) as f64 * 0.37);
    }
}

/// A run with a bit of everything: uneven frames, a tilt, fog and a wipe,
/// a droplet by hand, a pause, scattered water.
fn busy_run() -> Live {
    let mut live = Live::new(Preset::Fig11, 7);
    frames(&mut live, 40, 0);
    live.set(&[("angle", Value::Number(55.0)), ("humidity", Value::Number(0.95))]);
    frames(&mut live, 30, 1);
    live.droplet(40, 60, 0.08);
    live.wipe((3.0, 4.0), (9.0, 6.0), 1.2);
    live.log.pause(true);
    live.sim.step(1.0 / 60.0).unwrap();
    live.log.steps(1.0 / 60.0, 1);
    live.log.pause(false);
    live.sim.scatter(200, 0.003, 0.05).unwrap();
    live.log.scatter(200, 0.003, 0.05);
    live.set(&[("roll", Value::Number(-20.0)), ("windSpeed", Value::Number(60.0))]);
    frames(&mut live, 50, 2);
    live
}

#[test]
fn a_replayed_log_reaches_the_same_state() {
    let live = busy_run();
    assert!(live.sim.snapshot() != Preset::Fig11.build(7).snapshot());
    let done = Replay::run(live.log.clone()).unwrap();
    same_run(&live.sim, &done.sim);
    assert!(!done.paused);
    assert_eq!(done.log, live.log);
    // The last value of each key the log set is the pane's.
    let mut p = live.sim.params().clone();
    assert_eq!(done.sim.params(), &p);
    p.angle_deg = 10.0;
    assert_ne!(done.sim.params(), &p);
}

#[test]
fn steady_frames_make_one_entry_and_a_slice_at_a_time_is_the_same() {
    let mut live = Live::new(Preset::Fig11, 3);
    for _ in 0..120 {
        live.frame(16.66);
    }
    assert_eq!(
        live.log.actions,
        vec![Action::Steps {
            dt: live_dt(0.01666),
            n: 120
        }]
    );
    let mut r = Replay::new(busy_run().log).unwrap();
    let mut slices = 0;
    while !r.advance(7).unwrap() {
        slices += 1;
        assert!(r.progress() <= 1.0);
    }
    assert!(slices > 10, "{slices} slices");
    same_run(&busy_run().sim, &r.finish().unwrap().sim);
}

#[test]
fn a_paced_replay_runs_at_the_log_s_own_time_and_ends_the_same() {
    let live = busy_run();
    let seconds = live.log.seconds();
    let mut r = Replay::new(live.log.clone()).unwrap();
    let mut frames = 0;
    let mut last = 0.0;
    // Frames of 1/60 s, as an animation frame gives them.
    while !r.advance_paced(1.0 / 60.0, 10_000).unwrap() {
        frames += 1;
        let t = r.simulation().time();
        assert!(
            t >= last && t - last < 0.1,
            "a frame moves it on by its own time: {last} → {t}"
        );
        last = t;
    }
    let expected = seconds * 60.0;
    assert!(
        (frames as f64 - expected).abs() < expected * 0.05 + 3.0,
        "{frames} frames for {seconds} s"
    );
    same_run(&live.sim, &r.finish().unwrap().sim);
}

#[test]
fn each_action_counts() {
    let live = busy_run();
    let full = Replay::run(live.log.clone()).unwrap();
    for k in 0..live.log.actions.len() {
        let mut less = live.log.clone();
        less.actions.remove(k);
        // Pause and play change only the pane's state, not the water:
        // without the play the replay ends paused.
        if live.log.actions[k] == Action::Pause {
            continue;
        }
        let Ok(r) = Replay::run(less) else { continue };
        assert!(
            r.sim.snapshot() != full.sim.snapshot() || r.sim.params() != full.sim.params() || r.paused != full.paused,
            "leaving out actions[{k}] ({}) changes nothing",
            live.log.actions[k].name()
        );
    }
}

#[test]
fn the_weathered_window_comes_in_where_the_log_says() {
    let mut live = Live::new(Preset::Rain, 5);
    frames(&mut live, 3, 0);
    live.set(&[("rainRate", Value::Number(2.0))]);
    // The page swaps the weathered pane in when it is made, keeping the
    // parameters set meanwhile.
    let mut w = Preset::Rain.build_weathered(5);
    w.set_params(live.sim.params().clone()).unwrap();
    live.sim = w;
    live.log.weathered();
    frames(&mut live, 20, 3);
    let done = Replay::run(live.log.clone()).unwrap();
    same_run(&live.sim, &done.sim);
    assert!(!done.weathering_pending);
    // Taken before it came, the log says it is still to come.
    live.log.actions.truncate(2);
    assert!(Replay::run(live.log.clone()).unwrap().weathering_pending);
    live.log.no_weathering();
    assert!(!Replay::run(live.log).unwrap().weathering_pending);
}

fn refused(log: RunLog, says: &str) {
    match Replay::new(log) {
        Ok(mut r) => match r.advance(usize::MAX / 2) {
            Err(e) => assert!(e.0.contains(says), "{e}"),
            Ok(_) => panic!("accepted; expected a refusal saying {says:?}"),
        },
        Err(e) => assert!(e.0.contains(says), "{e}"),
    }
}

#[test]
fn damaged_logs_are_refused_by_name() {
    let good = busy_run().log;
    let with = |k: usize, a: Action| {
        let mut l = good.clone();
        l.actions[k] = a;
        l
    };
    refused(with(0, Action::Steps { dt: f64::NAN, n: 1 }), "actions[0] (steps)");
    refused(with(0, Action::Steps { dt: 5.0, n: 1 }), "0..=1 s");
    refused(
        with(
            2,
            Action::Droplet {
                i: 100_000,
                j: 0,
                mass: 0.1,
            },
        ),
        "actions[2] (droplet)",
    );
    refused(
        with(1, Action::Params(vec![("angel".into(), Value::Number(3.0))])),
        "did you mean \"angle\"",
    );
    refused(
        with(1, Action::Params(vec![("preset".into(), Value::Text("fig8".into()))])),
        "a new preset starts a new log",
    );
    refused(with(1, Action::Weathered), "has no weathering");
    refused(
        with(
            1,
            Action::Wipe {
                from: [0.0, 0.0],
                to: [1.0, 1.0],
                radius_cm: -1.0,
            },
        ),
        "actions[1] (wipe)",
    );
    let mut opening = good.clone();
    opening.params.push(("angle".into(), Value::Number(400.0)));
    refused(opening, "params: angle");
    let mut long = good.clone();
    long.actions = vec![Action::Pause; MAX_ACTIONS + 1];
    refused(long, "too long");
    let mut many = good;
    many.actions = vec![Action::Steps { dt: 0.01, n: u32::MAX }];
    refused(many, "too long");
}

#[test]
fn a_log_as_the_pages_document_comes_back_whole_and_a_damaged_one_is_refused_by_name() {
    use rainpane::pane::log_doc::{from_value, to_value};
    let mut p = rainpane::pane::RainPane::new(Preset::Fig11, 4, rainpane::pane::Background::Test).unwrap();
    p.set_size(320, 247);
    p.set_params(vec![
        ("angle".into(), Value::Number(60.0)),
        ("w1".into(), Value::List(vec![Value::Number(0.5); 3])),
    ])
    .unwrap();
    p.step(10).unwrap();
    assert!(p.add_droplet_at(160.0, 100.0, 0.2).unwrap());
    p.pause();
    let log = p.actions().unwrap().clone();
    let doc = to_value(&log);
    assert_eq!(from_value(&doc).unwrap(), log);
    let with = |key: &str, v: Value| match &doc {
        Value::Map(pairs) => Value::Map(
            pairs
                .iter()
                .map(|(k, old)| (k.clone(), if k == key { v.clone() } else { old.clone() }))
                .collect(),
        ),
        _ => unreachable!(),
    };
    let refused = |d: &Value| from_value(d).unwrap_err().0;
    assert!(refused(&Value::List(vec![])).contains("expected the object"));
    assert!(refused(&with("format", Value::Text("other".into()))).contains("not a rainpane log"));
    assert!(refused(&with("version", Value::Number(99.0))).contains("version 99"));
    assert!(refused(&with("model", Value::Null)).contains("model ?"));
    assert!(refused(&with("preset", Value::Text("fig99".into()))).contains("unknown preset \"fig99\""));
    assert!(refused(&with("seed", Value::Number(-1.0))).contains("seed = -1"));
    assert!(refused(&with("params", Value::List(vec![]))).contains("params: expected an object"));
    let row = |r: Vec<Value>| with("actions", Value::List(vec![Value::List(r)]));
    let t = |s: &str| Value::Text(s.into());
    assert!(refused(&row(vec![t("steps"), Value::Number(0.01)])).contains("actions[0]: expected [\"steps\", dt, n]"));
    assert!(refused(&row(vec![t("steps"), Value::Number(0.01), Value::Number(1.5)])).contains("whole number of steps"));
    assert!(refused(&row(vec![t("pause"), Value::Number(1.0)])).contains("[\"pause\"]"));
    assert!(refused(&row(vec![t("jump")])).contains("unknown action \"jump\""));
    assert!(refused(&with("actions", Value::Text("x".into()))).contains("actions: expected an array"));
}
