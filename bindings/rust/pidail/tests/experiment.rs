//! JSON-configured experiments: checking, running, progress and cancelling.

mod common;

use pidail::Status;

const QUICK: &str = r#"{
  "name": "rust binding test",
  "demonstrators": [{"policy": "expert", "episodes": 3,
                     "noise": {"kind": "indecisive", "epsilon": 0.8}}],
  "clusterers": [{"kind": "kmeans", "k": 10}],
  "pruners": [{"method": "group_dispersion", "remove_above_percentile": 80}],
  "learner": {"kind": "bc", "epochs": 2},
  "seeds": 2,
  "evaluation": {"episodes": 2, "every": 1, "final_episodes": 3}
}"#;

#[test]
fn check_names_the_field_path() {
    pidail::experiment::check(QUICK, Some("quick.json")).unwrap();
    pidail::experiment::check("{}", None).unwrap();
    let e = pidail::experiment::check(r#"{"pruners": [{}, {"remove_above_percentile": 120}]}"#, Some("bad.json"))
        .unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("pruners[1].remove_above_percentile"), "{}", e.message);
    // 0.1's one share for every pruner is refused with what replaced it.
    let e = pidail::experiment::check(r#"{"pruners": [{"percentile": 80}]}"#, None).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("pruners[0].percentile"), "{}", e.message);
    assert!(e.message.contains("keep_percent"), "{}", e.message);
    pidail::experiment::check(r#"{"pruners": [{"method": "action_frequency", "threshold": "otsu"}]}"#, None).unwrap();
    let e = pidail::experiment::check(r#"{"sedes": 2}"#, None).unwrap_err();
    assert!(e.message.contains("sedes"), "unknown fields are refused: {}", e.message);
    assert_eq!(pidail::experiment::check("{", None).unwrap_err().status, Status::InvalidArgument);
}

#[test]
fn run_writes_the_results_folder() {
    let dir = common::scratch_dir("experiment-run");
    let mut reports = Vec::new();
    pidail::experiment::run_with_progress(QUICK, Some("quick.json"), &dir, |p| {
        assert_eq!(p.stage(), "experiment");
        reports.push((p.done(), p.total()));
        true
    })
    .unwrap();
    // 2 seeds x (1 baseline + 1 clusterer x 1 pruner) = 4 runs.
    assert!(reports.iter().all(|r| r.1 == 4), "{:?}", reports);
    assert_eq!(reports.last().unwrap().0, 4);
    for file in ["config.json", "runs.csv", "curves.csv", "results.json", "summary.md"] {
        assert!(dir.join(file).is_file(), "{} is missing", file);
    }
    let runs = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    assert_eq!(runs.lines().count(), 5, "a header and 4 runs:\n{}", runs);
    assert!(std::fs::read_to_string(dir.join("summary.md")).unwrap().contains("rust binding test"));
}

#[test]
fn returning_false_stops_after_writing_the_finished_runs() {
    let dir = common::scratch_dir("experiment-cancel");
    let e = pidail::experiment::run_with_progress(QUICK, None, &dir, |p| p.done() < 1).unwrap_err();
    assert_eq!(e.status, Status::Cancelled);
    assert!(dir.join("runs.csv").is_file(), "the finished runs are written");
    let dir = common::scratch_dir("experiment-plain");
    pidail::experiment::run(
        r#"{"seeds": 1, "demonstrators": [{"episodes": 1}], "learner": {"epochs": 1},
        "evaluation": {"episodes": 1, "final_episodes": 1}}"#,
        None,
        &dir,
    )
    .unwrap();
    assert!(dir.join("results.json").is_file());
}
