//! Tools > Gain map and Tools > Auto-tune without a window: their jobs (progress,
//! cancel, results) and their controls (egui_kittest).
#![cfg(feature = "gui")]
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use gaitlab::app::AppError;
use gaitlab::app::tools::gain_map::{self, GainMapState, JobState, MapAction, MapJob, MapSpec};
use gaitlab::app::tools::tune::{TuneAction, TuneJob, TuneSpec, TuneState, tune_ui};
use gaitlab::sim::Config;
use gaitlab::sweep::{self, Status};
use gaitlab::tune::Tuning;

fn smc() -> Config {
    Config::preset("case2-smc").unwrap()
}

/// A 2 × 2 map of one-step runs.
fn tiny() -> MapSpec {
    let mut spec = MapSpec::default();
    spec.x.from = 10.0;
    spec.x.to = 30.0;
    spec.x.n = 2;
    spec.y.from = 0.5;
    spec.y.to = 2.0;
    spec.y.n = 2;
    spec
}

/// The metrics and status of one run of `config`, as `gaitlab run --summary`.
fn single(config: &Config) -> (Status, [f64; sweep::METRICS.len()]) {
    let valid = config.validated().unwrap();
    let (m, status) = sweep::run_until_stopped(&valid, &AtomicBool::new(false)).unwrap();
    (status, sweep::cell_metrics(&m))
}

#[test]
fn a_tiny_map_finishes_with_the_metrics_of_single_runs() {
    let s = tiny().sweep(&smc()).unwrap();
    assert_eq!(s.shape(), (2, 2));
    let job = MapJob::start(s, || {}).unwrap();
    job.wait();
    assert_eq!(job.state(), JobState::Done);
    assert_eq!(job.progress(), (4, 4));
    let results = job.results();
    for (cell, r) in results.iter().enumerate() {
        let r = r.expect("every cell ran");
        let config = job.sweep().config(cell).unwrap();
        assert_eq!(config.simulation.steps, 1);
        let (status, metrics) = single(&config);
        assert_eq!(r.status, status, "cell {cell}");
        assert_eq!(r.metrics, Some(metrics), "cell {cell}: digit for digit");
    }
    // the map draws the chosen metric of each cell
    let views = job.views("rms_e");
    let (_, m) = single(&job.sweep().config(3).unwrap());
    assert_eq!(views[3], gain_map::CellView::Value(m[5]));
}

#[test]
fn cancel_stops_a_map_early() {
    let mut spec = MapSpec::default();
    spec.x.n = 40;
    spec.y.n = 40;
    spec.steps = 20;
    let job = MapJob::start(spec.sweep(&smc()).unwrap(), || {}).unwrap();
    let start = Instant::now();
    job.cancel();
    job.wait();
    assert!(start.elapsed() < Duration::from_secs(20));
    assert_eq!(job.state(), JobState::Cancelled);
    let (done, total) = job.progress();
    assert!(done < total, "{done} of {total}");
    assert_eq!(job.results().iter().flatten().count(), done);
}

#[test]
fn absurd_or_wrong_maps_are_refused_with_a_message() {
    let base = smc();
    let mut spec = MapSpec::default();
    spec.x.n = 200;
    spec.y.n = 200;
    let (field, message) = refused(spec.sweep(&base));
    assert_eq!(field, "map");
    assert!(message.starts_with("40000 cells are too many"), "{message}");
    let mut spec = MapSpec::default();
    spec.x.n = 1001;
    spec.use_y = false;
    let (field, message) = refused(spec.sweep(&base));
    assert_eq!(field, "x axis");
    assert!(message.starts_with("N must be"), "{message}");
    let mut spec = MapSpec::default();
    spec.y.key = "controller.lamda".into();
    let (field, message) = refused(spec.sweep(&base));
    assert_eq!(field, "y axis");
    assert!(message.contains("controller.lambda"), "{message}");
    let mut spec = MapSpec::default();
    spec.y.key = spec.x.key.clone();
    assert!(refused(spec.sweep(&base)).1.contains("swept by --x"));
    let spec = MapSpec {
        steps: 0,
        ..MapSpec::default()
    };
    assert!(spec.sweep(&base).is_err());
}

/// The field and message of a tool window's refused form.
fn refused<T>(result: Result<T, AppError>) -> (String, String) {
    match result {
        Err(AppError::Field { field, message }) => (field, message),
        Err(other) => panic!("not a field's error: {other}"),
        Ok(_) => panic!("accepted"),
    }
}

fn tune_spec(budget: usize) -> TuneSpec {
    let mut spec = TuneSpec::new(&smc());
    spec.budget = budget;
    spec.seed = 3;
    spec
}

#[test]
fn a_four_evaluation_tune_finishes_and_its_best_applies_with_the_same_objective() {
    let base = smc();
    let spec = tune_spec(4);
    // the default ranges are the CLI's: 0.1x to 10x the base values
    assert_eq!((spec.params[0].lo, spec.params[0].hi), (2.0, 200.0));
    let job = TuneJob::start(spec.tuning(&base).unwrap(), || {}).unwrap();
    job.wait();
    assert_eq!(job.state(), JobState::Done);
    assert_eq!(job.progress(), (4, 4));
    let outcome = job.outcome().unwrap();
    assert_eq!(outcome.evaluations.len(), 4);
    let best = outcome.best().unwrap().clone();
    assert_eq!(job.best().as_ref(), Some(&best));
    let (config, e) = job.best_config().unwrap();
    assert_eq!(e, best);
    let (status, metrics) = single(&config);
    assert_eq!(status, Status::Ok);
    assert_eq!(
        job.tuning().objective().value(&metrics),
        best.objective,
        "the applied configuration scores the reported best"
    );
    // deterministic for a seed, and the same search as the CLI's
    let again = TuneJob::start(spec.tuning(&base).unwrap(), || {}).unwrap();
    again.wait();
    assert_eq!(again.outcome().unwrap().evaluations, outcome.evaluations);
    let cli: Tuning = spec.tuning(&base).unwrap();
    let direct = cli.run(&AtomicBool::new(false), &|_| {});
    assert_eq!(direct.evaluations, outcome.evaluations);
}

#[test]
fn cancel_stops_a_tune_early() {
    let mut spec = tune_spec(400);
    spec.steps = 5;
    let job = TuneJob::start(spec.tuning(&smc()).unwrap(), || {}).unwrap();
    job.cancel();
    job.wait();
    assert_eq!(job.state(), JobState::Cancelled);
    let (done, total) = job.progress();
    assert!(done < total, "{done} of {total}");
}

#[test]
fn tune_forms_are_checked() {
    let base = smc();
    let mut spec = tune_spec(4);
    spec.params.iter_mut().for_each(|p| p.on = false);
    let (field, message) = refused(spec.tuning(&base));
    assert_eq!(field, "parameters");
    assert!(message.contains("at least one"), "{message}");
    let mut spec = tune_spec(4);
    spec.weights = [0.0; sweep::METRICS.len()];
    let (field, message) = refused(spec.tuning(&base));
    assert_eq!(field, "objective");
    assert!(message.contains("weight"), "{message}");
    let mut spec = tune_spec(4);
    spec.params[0].lo = 300.0;
    let (field, message) = refused(spec.tuning(&base));
    assert_eq!(field, spec.params[0].key);
    assert!(message.contains("LO < HI"), "{message}");
    let mut spec = tune_spec(0);
    spec.budget = 0;
    assert_eq!(refused(spec.tuning(&base)).0, "budget");
    let mut spec = tune_spec(4);
    spec.add_key(&base, "gait.step_length_m");
    assert_eq!(spec.params.len(), 6);
    spec.add_key(&base, "gait.step_length_m");
    assert_eq!(spec.params.len(), 6, "a key is listed once");
}

type MapUi = (GainMapState, Config, Option<MapAction>);

/// The Gain map window's contents on `base`, what they ask for kept.
fn map_harness(state: GainMapState, base: Config, size: egui::Vec2) -> Harness<'static, MapUi> {
    Harness::builder().with_size(size).build_ui_state(
        |ui, (state, base, action): &mut MapUi| {
            if let Some(a) = gain_map::gain_map_ui(ui, state, base) {
                *action = Some(a);
            }
        },
        (state, base, None),
    )
}

#[test]
fn the_gain_map_window_runs_draws_and_loads_a_cell() {
    let state = GainMapState {
        open: true,
        spec: tiny(),
        ..Default::default()
    };
    let mut harness = map_harness(state, smc(), egui::vec2(900.0, 1100.0));
    harness.run();
    assert!(
        harness.query_by_label("Gain map").is_none(),
        "no map before Run"
    );
    harness.get_by_label("Run").click();
    harness.run();
    harness.state().0.job.as_ref().expect("a job").wait();
    harness.run();
    assert!(harness.query_by_label_contains("4 ok, 0 failed").is_some());
    // the widget's centre lies right of the plot's centre (the colour bar takes the
    // right margin) and below it (the x labels take the bottom one): cell (1, 0)
    harness.get_by_label("Gain map").click();
    harness.run();
    let Some(MapAction::Load { config, what }) = harness.state().2.clone() else {
        panic!("a click loads a cell");
    };
    assert_eq!(harness.state().0.selected, Some(1));
    let job = harness.state().0.job.as_ref().unwrap();
    assert_eq!(*config, job.sweep().config(1).unwrap());
    assert_eq!(config.controller.k, [30.0; 5]);
    assert_eq!(config.controller.phi, [0.5; 5]);
    // the summed error in degrees, named for what it is (issue 21.6)
    assert!(
        what.contains("controller.k = 30, controller.phi = 0.5: Σ RMS e = ")
            && what.ends_with(" °"),
        "{what}"
    );
    // a grid too big for the app is refused in the window
    harness.state_mut().0.spec.x.n = 200;
    harness.state_mut().0.spec.y.n = 200;
    harness.run();
    harness.get_by_label("Run").click();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Not run: map: 40000 cells are too many")
            .is_some()
    );
}

type TuneUi = (TuneState, Config, Option<TuneAction>);

/// The Auto-tune window's contents on `base`, what they ask for kept.
fn tune_harness(state: TuneState, base: Config, size: egui::Vec2) -> Harness<'static, TuneUi> {
    Harness::builder().with_size(size).build_ui_state(
        |ui, (state, base, action): &mut TuneUi| {
            if let Some(a) = tune_ui(ui, state, base) {
                *action = Some(a);
            }
        },
        (state, base, None),
    )
}

#[test]
fn the_tune_window_runs_and_applies_the_best() {
    let base = smc();
    let mut state = TuneState::new(&base);
    state.open = true;
    state.spec.budget = 4;
    let mut harness = tune_harness(state, base, egui::vec2(900.0, 900.0));
    harness.run();
    // tick phi too, then run
    harness.get_by_label("controller.phi").click();
    harness.run();
    assert!(harness.state().0.spec.params[2].on);
    harness.get_by_label("Run").click();
    harness.run();
    harness.state().0.job.as_ref().expect("a job").wait();
    harness.run();
    assert!(
        harness
            .query_by_label_contains("best objective so far")
            .is_some()
    );
    harness.get_by_label("Apply best").click();
    harness.run();
    let Some(TuneAction::Apply { config, what }) = harness.state().2.clone() else {
        panic!("Apply best loads the best");
    };
    let job = harness.state().0.job.as_ref().unwrap();
    let best = job.best().unwrap();
    assert_eq!(config.controller.k, [best.values[0]; 5]);
    assert_eq!(config.controller.phi, [best.values[2]; 5]);
    assert!(
        what.starts_with("the tuned gains controller.k = "),
        "{what}"
    );
}

/// The tools open on gains the run's law reads: on the paper's default case (CTC) the
/// map sweeps K_p × K_d and the tuner tunes them, on SMC k with λ or φ. A form that
/// sweeps what the law ignores says so, and its button puts the law's gains in.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
fn the_tools_start_from_the_gains_the_law_reads() {
    let ctc = Config::default();
    assert_eq!(ctc.controller.kind, gaitlab::sim::ControllerKind::Ctc);
    let map = MapSpec::new(&ctc);
    assert_eq!(
        (map.x.key.as_str(), map.y.key.as_str()),
        ("controller.kp", "controller.kd")
    );
    assert_eq!(
        (map.x.from, map.x.to),
        (25.0, 200.0),
        "a quarter to twice K_p = 100"
    );
    assert!(map.unused_keys(&ctc).is_empty());
    let flat = MapSpec::default().unused_keys(&ctc);
    assert_eq!(flat.len(), 2, "{flat:?}");
    assert!(
        flat[0].starts_with("CTC does not read controller.k:"),
        "{flat:?}"
    );
    assert!(MapSpec::default().unused_keys(&smc()).is_empty());
    let mut sign = smc();
    sign.controller.kind = gaitlab::sim::ControllerKind::SmcSign;
    let map = MapSpec::new(&sign);
    assert_eq!(
        (map.x.key.as_str(), map.y.key.as_str()),
        ("controller.k", "controller.lambda")
    );
    assert_eq!(
        MapSpec::default().unused_keys(&sign).len(),
        1,
        "sign() has no φ"
    );

    let tuned = |spec: &TuneSpec| -> Vec<String> {
        spec.params
            .iter()
            .filter(|p| p.on)
            .map(|p| p.key.clone())
            .collect()
    };
    assert_eq!(
        tuned(&TuneSpec::new(&ctc)),
        ["controller.kp", "controller.kd"]
    );
    assert_eq!(
        tuned(&TuneSpec::new(&smc())),
        ["controller.k", "controller.lambda"]
    );
    assert!(TuneSpec::new(&ctc).unused_keys(&ctc).is_empty());
    assert_eq!(TuneSpec::new(&smc()).unused_keys(&ctc).len(), 2);

    // an untouched map form follows the law; an edited one is kept
    let mut state = GainMapState::default();
    state.follow_law(&ctc);
    assert_eq!(state.spec, MapSpec::new(&ctc));
    state.follow_law(&smc());
    assert_eq!(state.spec, MapSpec::default());
    state.spec.x.n = 3;
    state.follow_law(&ctc);
    assert_eq!(state.spec.x.key, "controller.k");

    // the window: the note, and the button that puts the law's gains in
    let state = GainMapState {
        open: true,
        spec: tiny(),
        ..Default::default()
    };
    let mut harness = map_harness(state, ctc.clone(), egui::vec2(900.0, 700.0));
    harness.run();
    assert!(
        harness
            .query_by_label_contains("CTC does not read controller.phi")
            .is_some()
    );
    harness
        .get_by_label("Sweep controller.kp × controller.kd")
        .click();
    harness.run();
    let spec = &harness.state().0.spec;
    assert_eq!(
        (spec.x.key.as_str(), spec.y.key.as_str()),
        ("controller.kp", "controller.kd")
    );
    assert_eq!(
        spec.steps,
        tiny().steps,
        "the steps and the metric are kept"
    );
    assert!(harness.query_by_label_contains("does not read").is_none());

    let mut tune = TuneState::new(&smc());
    tune.open = true;
    let mut harness = tune_harness(tune, ctc, egui::vec2(900.0, 900.0));
    harness.run();
    assert!(
        harness
            .query_by_label_contains("CTC does not read controller.lambda")
            .is_some()
    );
    harness
        .get_by_label("Tune controller.kp and controller.kd")
        .click();
    harness.run();
    assert_eq!(
        tuned(&harness.state().0.spec),
        ["controller.kp", "controller.kd"]
    );
}
