//! Pruning: reports, quality against the ground truth, the one-call forms,
//! and reports that outlive their dataset.

mod common;

use pidail::{
    Agglomerative, Dispersion, GroupDecision, KMeans, Linkage, Noise, Prune, PruneMethod, Status, Threshold,
    ValueSource,
};

fn quickstart_kmeans() -> KMeans<'static> {
    KMeans { k: 50, standardize: true, ..Default::default() }
}

#[test]
fn group_dispersion_removes_deviated_steps_better_than_chance() {
    let demos = common::cartpole_demos(20, &common::indecisive(0));
    let pd = Prune { method: PruneMethod::GroupDispersion, remove_above_percentile: 80.0, ..Default::default() };
    let (kept, report) = pidail::prune_with_kmeans(&demos, Some(&quickstart_kmeans()), Some(&pd)).unwrap();
    let size = demos.len();
    assert_eq!(report.len(), size);
    assert_eq!(kept.len(), report.kept());
    assert!(report.kept() < size && report.kept() > size / 2, "kept {} of {}", report.kept(), size);
    let q = report.quality(&demos).unwrap();
    assert_eq!((q.true_pos + q.false_pos + q.true_neg + q.false_neg) as usize, size);
    assert_eq!((q.true_pos + q.false_pos) as usize, size - report.kept());
    // Removing at random would catch the removed share of the deviated steps.
    let removed_share = (size - report.kept()) as f64 / size as f64;
    assert!(q.recall > removed_share, "recall {} vs chance {}", q.recall, removed_share);
    let deviated = demos.view().unwrap().deviated.unwrap().iter().filter(|&&d| d == 1).count();
    let deviated_share = deviated as f64 / size as f64;
    assert!(q.precision > deviated_share, "precision {} vs chance {}", q.precision, deviated_share);
    assert!(report.threshold().is_some());
}

#[test]
fn the_defaults_are_the_library_s() {
    let d = Prune::default();
    assert_eq!(
        (d.method, d.measure, d.threshold),
        (PruneMethod::GroupDispersion, Dispersion::Variance, Threshold::Percentile)
    );
    assert_eq!((d.remove_above_percentile, d.keep_percent, d.gate_percentile), (80.0, 80.0, 0.0));
    assert_eq!((d.horizon, d.min_group_size, d.value_source, d.gamma), (10, 10, ValueSource::Returns, 0.99));
    assert_eq!((d.seed, d.fitted_q_steps, d.threads), (0, 5000, 0));
    assert!(!d.progress.is_set());
}

#[test]
fn each_share_reaches_its_pruners_and_otsu_needs_none() {
    let demos = common::cartpole_demos(10, &common::indecisive(0));
    let x = demos.observations().unwrap();
    let km = KMeans { k: 30, standardize: true, ..Default::default() };
    let labels = pidail::kmeans(&x, &km).unwrap().labels().to_vec();
    let kept = |pd: Prune<'_>| pidail::prune(&demos, &labels, &pd).unwrap().kept();

    // Group dispersion reads remove_above_percentile, not keep_percent.
    let group =
        |remove_above_percentile, keep_percent| Prune { remove_above_percentile, keep_percent, ..Default::default() };
    assert!(kept(group(50.0, 80.0)) < kept(group(90.0, 80.0)));
    assert_eq!(kept(group(80.0, 10.0)), kept(group(80.0, 90.0)));
    // Action frequency reads keep_percent, not remove_above_percentile.
    let frequency = |remove_above_percentile, keep_percent| Prune {
        method: PruneMethod::ActionFrequency,
        remove_above_percentile,
        keep_percent,
        ..Default::default()
    };
    assert!(kept(frequency(80.0, 20.0)) < kept(frequency(80.0, 95.0)));
    assert_eq!(kept(frequency(10.0, 60.0)), kept(frequency(90.0, 60.0)));

    // Otsu's split of the scores: no share, and the report has the cut.
    let otsu = Prune { threshold: Threshold::Otsu, ..Default::default() };
    let report = pidail::prune(&demos, &labels, &otsu).unwrap();
    assert!(report.threshold().is_some());
    assert!(report.kept() < demos.len());
    let otsu_with_other_share =
        Prune { threshold: Threshold::Otsu, remove_above_percentile: 10.0, ..Default::default() };
    assert_eq!(kept(otsu_with_other_share), report.kept());

    // Every field is checked, whichever pruner runs.
    let e = pidail::prune(&demos, &labels, &Prune { keep_percent: 120.0, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("keep_percent is 120"), "{}", e.message);
    let bad = Prune { method: PruneMethod::ActionFrequency, remove_above_percentile: -1.0, ..Default::default() };
    let e = pidail::prune(&demos, &labels, &bad).unwrap_err();
    assert!(e.message.contains("remove_above_percentile is -1"), "{}", e.message);
}

#[test]
fn the_report_lines_add_up_and_select_gives_the_kept_dataset() {
    let demos = common::cartpole_demos(5, &common::indecisive(2));
    let x = demos.observations().unwrap();
    let clusters = pidail::kmeans(&x, &KMeans { k: 20, ..Default::default() }).unwrap();
    let report = pidail::prune(&demos, clusters.labels(), &Prune::default()).unwrap();
    let groups = report.groups().unwrap();
    assert_eq!(groups.len(), report.group_count());
    assert_eq!(groups.len(), 20);
    assert_eq!(groups.iter().map(|g| g.size as usize).sum::<usize>(), demos.len());
    assert_eq!(groups.iter().map(|g| g.kept as usize).sum::<usize>(), report.kept());
    for g in &groups {
        assert_eq!(g.pruned, g.kept < g.size);
        match g.decision {
            GroupDecision::Removed => assert_eq!(g.kept, 0),
            GroupDecision::Kept | GroupDecision::TooSmall => assert_eq!(g.kept, g.size),
            _ => {}
        }
    }
    assert!(groups.iter().any(|g| g.decision == GroupDecision::Removed));
    let selected = demos.select(report.keep()).unwrap();
    assert_eq!(selected.len(), report.kept());
    assert_eq!(report.keep().iter().filter(|&&k| k == 1).count(), report.kept());
    assert_eq!(report.group(groups.len()).unwrap_err().status, Status::InvalidArgument);
}

#[test]
fn labels_of_the_wrong_length_or_range_are_refused() {
    let demos = common::cartpole_demos(1, &Noise::default());
    let labels = vec![0i32; demos.len() - 1];
    assert_eq!(pidail::prune(&demos, &labels, &Prune::default()).unwrap_err().status, Status::Shape);
    let mut labels = vec![0i32; demos.len()];
    labels[3] = -1;
    let e = pidail::prune(&demos, &labels, &Prune::default()).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("labels[3]"), "{}", e.message);
}

#[test]
fn every_pruner_runs_and_action_frequency_thins_groups() {
    let demos = common::cartpole_demos(5, &common::indecisive(3));
    let x = demos.observations().unwrap();
    let labels = pidail::kmeans(&x, &KMeans { k: 10, ..Default::default() }).unwrap().labels().to_vec();
    for (method, value_source, measure) in [
        (PruneMethod::OutcomeDispersion, ValueSource::Returns, Dispersion::Entropy),
        (PruneMethod::ActionValue, ValueSource::Returns, Dispersion::Variance),
        (PruneMethod::ActionValue, ValueSource::FittedQ, Dispersion::Variance),
        (PruneMethod::ActionFrequency, ValueSource::Returns, Dispersion::Variance),
    ] {
        let pd = Prune { method, value_source, measure, fitted_q_steps: 200, ..Default::default() };
        let report = pidail::prune(&demos, &labels, &pd).unwrap();
        assert!(report.kept() < demos.len(), "{:?} removed nothing", method);
        if method == PruneMethod::ActionFrequency {
            assert!(report.groups().unwrap().iter().any(|g| g.decision == GroupDecision::Thinned));
        }
    }
}

#[test]
fn prune_with_agglomerative_and_library_chosen_clusterers() {
    let demos = common::cartpole_demos(3, &common::indecisive(4));
    let ag = Agglomerative { linkage: Linkage::Average, n_clusters: 30, ..Default::default() };
    let (kept, report) = pidail::prune_with_agglomerative(&demos, Some(&ag), None).unwrap();
    assert_eq!(report.group_count(), 30);
    assert_eq!(kept.len(), report.kept());
    // None: the library's own choice for this call (100 clusters), not def_init's.
    let (_, report) = pidail::prune_with_kmeans(&demos, None, None).unwrap();
    assert_eq!(report.group_count(), 100);
    let (_, report) = pidail::prune_with_agglomerative(&demos, None, None).unwrap();
    assert_eq!(report.group_count(), 100);
    // k = 0 asks for the same choice while the options carry a seed of their own.
    let (_, report) =
        pidail::prune_with_kmeans(&demos, Some(&KMeans { k: 0, seed: 3, ..Default::default() }), None).unwrap();
    assert_eq!(report.group_count(), 100);
    let no_cut = Agglomerative { n_clusters: 0, distance_threshold: 0.0, ..Default::default() };
    let (_, report) = pidail::prune_with_agglomerative(&demos, Some(&no_cut), None).unwrap();
    assert_eq!(report.group_count(), 100);
}

#[test]
fn progress_of_both_stages_and_cancelling_the_pruner() {
    let demos = common::cartpole_demos(3, &common::indecisive(5));
    let mut stages = Vec::new();
    let km = KMeans { k: 10, ..Default::default() }.with_progress(|p| {
        stages.push(p.stage().to_string());
        true
    });
    let pd = Prune::default().with_progress(|_| false);
    let e = pidail::prune_with_kmeans(&demos, Some(&km), Some(&pd)).unwrap_err();
    drop(km);
    assert_eq!(e.status, Status::Cancelled);
    assert!(!stages.is_empty() && stages.iter().all(|s| s == "kmeans"), "{:?}", stages);
}

#[test]
fn a_report_and_the_kept_dataset_outlive_the_source_dataset() {
    let demos = common::cartpole_demos(10, &common::indecisive(0));
    let size = demos.len();
    let (kept, report) = pidail::prune_with_kmeans(&demos, Some(&quickstart_kmeans()), None).unwrap();
    assert!(kept.len() < size, "something was removed");
    let quality = report.quality(&demos).unwrap();
    drop(demos);
    assert_eq!(report.len(), size);
    assert_eq!(report.keep().len(), size);
    assert_eq!(kept.len(), report.kept());
    assert_eq!(kept.view().unwrap().deviated.unwrap().len(), kept.len());
    assert_eq!(report.quality(&kept).unwrap_err().status, Status::Shape);
    assert!(quality.f1 >= 0.0);
}

#[test]
fn quality_needs_deviated_flags() {
    let mut ds = pidail::Dataset::new(1, pidail::ActionKind::Discrete, 2).unwrap();
    let obs: Vec<f32> = (0..13).map(|i| i as f32).collect();
    let actions: Vec<i32> = (0..12).map(|i| i % 2).collect();
    let ep = pidail::Episode {
        obs: &obs,
        actions: pidail::Actions::Discrete(&actions),
        rewards: &[1.0; 12],
        terminated: true,
        demonstrator_id: 0,
        deviated: None,
    };
    ds.add_episode(&ep).unwrap();
    let report = pidail::prune(&ds, &[0; 12], &Prune::default()).unwrap();
    assert_eq!(report.quality(&ds).unwrap_err().status, Status::Unsupported);
}
