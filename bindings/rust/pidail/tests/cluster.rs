//! k-means and agglomerative clustering: labels, centres, dendrograms, cuts,
//! prediction, progress and cancellation.

mod common;

use pidail::{Agglomerative, Cut, KMeans, KMeansAlgorithm, Linkage, Matrix, Metric, ProgressFn, Status};

#[test]
fn kmeans_finds_three_separated_blobs() {
    let (points, blob) = common::three_blobs(30);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let c = pidail::kmeans(&x, &KMeans { k: 3, seed: 7, ..Default::default() }).unwrap();
    assert_eq!((c.len(), c.count(), c.cols()), (90, 3, 2));
    assert!(common::same_partition(c.labels(), &blob));
    assert!(c.inertia() < 90.0 * 0.5, "inertia {}", c.inertia());
    let centers = c.centers().unwrap();
    assert_eq!(centers.len(), 6);
    // Every blob centre has a cluster centre within 0.5.
    for (cx, cy) in [(0.0f32, 0.0f32), (10.0, 0.0), (0.0, 10.0)] {
        assert!(centers.chunks(2).any(|m| (m[0] - cx).abs() < 0.5 && (m[1] - cy).abs() < 0.5), "{:?}", centers);
    }
    let probe = [9.5f32, 0.5, 0.2, 9.0];
    let labels = c.predict(&Matrix::row_major(&probe, 2, 2).unwrap()).unwrap();
    assert_eq!(labels[0], c.labels()[30]);
    assert_eq!(labels[1], c.labels()[60]);
    assert_eq!(c.dendrogram().unwrap_err().status, Status::Unsupported);
    assert_eq!(c.cut(Cut::Clusters(2)).unwrap_err().status, Status::Unsupported);
}

#[test]
fn the_defaults_are_the_library_s_and_every_algorithm_agrees() {
    let d = KMeans::default();
    assert_eq!((d.k, d.n_init, d.max_iter, d.seed, d.standardize), (8, 10, 300, 0, false));
    assert_eq!(d.algorithm, KMeansAlgorithm::Auto);
    let (points, blob) = common::three_blobs(15);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let labels: Vec<Vec<i32>> = [KMeansAlgorithm::Lloyd, KMeansAlgorithm::Hamerly, KMeansAlgorithm::Auto]
        .iter()
        .map(|&algorithm| {
            pidail::kmeans(&x, &KMeans { k: 3, algorithm, ..Default::default() }).unwrap().labels().to_vec()
        })
        .collect();
    assert_eq!(labels[0], labels[1]);
    assert_eq!(labels[1], labels[2]);
}

#[test]
fn initial_centres_are_used_and_their_length_checked() {
    let (points, blob) = common::three_blobs(10);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let init = [0.0f32, 10.0, 10.0, 0.0, 0.0, 0.0];
    let c = pidail::kmeans(&x, &KMeans { k: 3, init: Some(&init), ..Default::default() }).unwrap();
    // The centres keep the order given: blob 2 (0, 10) is cluster 0.
    assert_eq!(c.labels()[25], 0);
    assert_eq!(c.labels()[15], 1);
    assert_eq!(c.labels()[5], 2);
    let e = pidail::kmeans(&x, &KMeans { k: 3, init: Some(&init[..4]), ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::Shape);
}

#[test]
fn agglomerative_dendrogram_and_cuts() {
    let (points, blob) = common::three_blobs(10);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let c = pidail::agglomerative(&x, &Agglomerative { n_clusters: 3, ..Default::default() }).unwrap();
    assert_eq!(c.count(), 3);
    assert!(common::same_partition(c.labels(), &blob));
    // Labels are numbered in order of each cluster's first point.
    assert_eq!((c.labels()[0], c.labels()[10], c.labels()[20]), (0, 1, 2));
    let z = c.dendrogram().unwrap();
    assert_eq!(z.len(), 29);
    assert!(z.windows(2).all(|w| w[0][2] <= w[1][2]), "sorted by distance");
    assert_eq!(z.last().unwrap()[3], 30.0, "the last merge holds every point");
    let two = c.cut(Cut::Clusters(2)).unwrap();
    assert_eq!(two.count(), 2);
    // Just above the third-largest merge distance leaves 3 clusters.
    let threshold = (z[26][2] + z[27][2]) / 2.0;
    assert_eq!(c.cut(Cut::Distance(threshold)).unwrap().count(), 3);
    assert_eq!(c.cut(Cut::Clusters(0)).unwrap_err().status, Status::InvalidArgument);
    let means = c.centers().unwrap();
    assert_eq!(means.len(), 6);
}

#[test]
fn ward_needs_l2_and_other_linkages_work() {
    let (points, blob) = common::three_blobs(8);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let e = pidail::agglomerative(&x, &Agglomerative { metric: Metric::L1, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    for linkage in [Linkage::Single, Linkage::Complete, Linkage::Average] {
        for metric in [Metric::L1, Metric::L2] {
            let c = pidail::agglomerative(&x, &Agglomerative { metric, linkage, n_clusters: 3, ..Default::default() })
                .unwrap();
            assert!(common::same_partition(c.labels(), &blob), "{:?} {:?}", linkage, metric);
        }
    }
}

#[test]
fn progress_reports_and_cancels() {
    let (points, blob) = common::three_blobs(20);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let mut reports = Vec::new();
    let km = KMeans { k: 3, n_init: 2, ..Default::default() }.with_progress(|p| {
        reports.push((p.stage().to_string(), p.done(), p.metric("iteration")));
        true
    });
    pidail::kmeans(&x, &km).unwrap();
    drop(km);
    assert!(!reports.is_empty());
    assert!(reports.iter().all(|r| r.0 == "kmeans" && r.2.is_some()));
    assert!(reports.windows(2).all(|w| w[1].1 == w[0].1 + 1), "done counts up: {:?}", reports);

    let mut calls = 0;
    let km = KMeans {
        k: 3,
        progress: ProgressFn::new(|_| {
            calls += 1;
            false
        }),
        ..Default::default()
    };
    let e = pidail::kmeans(&x, &km).unwrap_err();
    drop(km);
    assert_eq!(e.status, Status::Cancelled);
    assert_eq!(calls, 1, "the first report stopped the work");
}

#[test]
fn a_panic_in_a_progress_callback_resumes_after_the_call() {
    let (points, blob) = common::three_blobs(20);
    let x = Matrix::row_major(&points, blob.len(), 2).unwrap();
    let ag = Agglomerative { n_clusters: 3, ..Default::default() }.with_progress(|_| panic!("stop right there"));
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pidail::agglomerative(&x, &ag)));
    let payload = caught.expect_err("the panic propagates");
    assert_eq!(payload.downcast_ref::<&str>(), Some(&"stop right there"));
    // The library is fine afterwards.
    assert!(pidail::agglomerative(&x, &Agglomerative { n_clusters: 3, ..Default::default() }).is_ok());
}

#[test]
fn a_clustering_outlives_the_data_it_was_fitted_on() {
    let (points, blob) = common::three_blobs(10);
    let c = {
        let copy = points.clone();
        let x = Matrix::row_major(&copy, blob.len(), 2).unwrap();
        pidail::kmeans(&x, &KMeans { k: 3, ..Default::default() }).unwrap()
    };
    let again =
        pidail::kmeans(&Matrix::row_major(&points, blob.len(), 2).unwrap(), &KMeans { k: 3, ..Default::default() })
            .unwrap();
    assert_eq!(c.labels(), again.labels());
    assert_eq!(c.centers().unwrap(), again.centers().unwrap());
}
