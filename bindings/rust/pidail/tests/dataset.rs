//! Datasets: built from slices, read through borrowed views, selected,
//! appended, saved and loaded.

mod common;

use pidail::{ActionKind, Actions, Dataset, DatasetLoad, Episode, FileFormat, Status};

/// A 2-step episode with 3-value observations and discrete actions.
fn small_episode<'a>(
    obs: &'a [f32],
    actions: &'a [i32],
    rewards: &'a [f32],
    deviated: Option<&'a [u8]>,
) -> Episode<'a> {
    Episode { obs, actions: Actions::Discrete(actions), rewards, terminated: true, demonstrator_id: 7, deviated }
}

#[test]
fn an_episode_reads_back_through_the_view() {
    let mut ds = Dataset::new(3, ActionKind::Discrete, 4).unwrap();
    assert!(ds.is_empty());
    let obs = [0.0, 0.1, 0.2, 1.0, 1.1, 1.2, 2.0, 2.1, 2.2];
    ds.add_episode(&small_episode(&obs, &[3, 1], &[0.5, -1.0], Some(&[0, 1]))).unwrap();
    let v = ds.view().unwrap();
    assert_eq!((v.size, v.obs_dim, v.action_dim, v.action_count, v.kind), (2, 3, 1, 4, ActionKind::Discrete));
    assert_eq!(v.obs, &obs[..6]);
    assert_eq!(v.next_obs, &obs[3..]);
    assert_eq!(v.observation(1), &[1.0, 1.1, 1.2]);
    assert_eq!(v.discrete_actions(), Some(&[3, 1][..]));
    assert_eq!(v.continuous_actions(), None);
    assert_eq!(v.rewards, &[0.5, -1.0]);
    assert_eq!(v.terminated, &[0, 1]);
    assert_eq!(v.truncated, &[0, 0]);
    assert_eq!(v.episode, &[0, 0]);
    assert_eq!(v.step, &[0, 1]);
    assert_eq!(v.demonstrator, &[7, 7]);
    assert_eq!(v.deviated, Some(&[0u8, 1][..]));
    assert_eq!(v.episode_count, 1);
}

#[test]
fn continuous_episodes_and_truncation() {
    let mut ds = Dataset::new(1, ActionKind::Continuous, 2).unwrap();
    let ep = Episode {
        obs: &[0.0, 1.0, 2.0],
        actions: Actions::Continuous(&[0.1, 0.2, 0.3, 0.4]),
        rewards: &[1.0, 1.0],
        terminated: false,
        demonstrator_id: 0,
        deviated: None,
    };
    ds.add_episode(&ep).unwrap();
    ds.add_episode(&ep).unwrap();
    let v = ds.view().unwrap();
    assert_eq!(v.continuous_actions(), Some(&[0.1, 0.2, 0.3, 0.4, 0.1, 0.2, 0.3, 0.4][..]));
    assert_eq!(v.truncated, &[0, 1, 0, 1]);
    assert_eq!(v.episode, &[0, 0, 1, 1]);
    assert_eq!(v.deviated, None);
    assert_eq!(v.episode_count, 2);
}

#[test]
fn slice_lengths_are_checked_before_the_library_reads_them() {
    let mut ds = Dataset::new(3, ActionKind::Discrete, 4).unwrap();
    let e = ds.add_episode(&small_episode(&[0.0; 8], &[0, 1], &[0.0, 0.0], None)).unwrap_err();
    assert_eq!(e.status, Status::Shape);
    assert!(e.message.contains("episode.obs has 8 values"), "{}", e.message);
    let e = ds.add_episode(&small_episode(&[0.0; 9], &[0], &[0.0, 0.0], None)).unwrap_err();
    assert!(e.message.contains("episode.actions has 1 values"), "{}", e.message);
    let e = ds.add_episode(&small_episode(&[0.0; 9], &[0, 1], &[0.0, 0.0], Some(&[1]))).unwrap_err();
    assert!(e.message.contains("episode.deviated"), "{}", e.message);
    let wrong_kind =
        Episode { actions: Actions::Continuous(&[0.0, 0.0]), ..small_episode(&[0.0; 9], &[], &[0.0, 0.0], None) };
    assert_eq!(ds.add_episode(&wrong_kind).unwrap_err().status, Status::InvalidArgument);
    assert!(ds.is_empty(), "nothing was stored");
}

#[test]
fn the_library_checks_values_and_names_row_and_column() {
    let mut ds = Dataset::new(3, ActionKind::Discrete, 4).unwrap();
    let mut obs = [0.0f32; 9];
    obs[4] = f32::NAN;
    let e = ds.add_episode(&small_episode(&obs, &[0, 1], &[0.0, 0.0], None)).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(e.message.contains("obs[1][1] is NaN"), "{}", e.message);
    let e = ds.add_episode(&small_episode(&[0.0; 9], &[0, 4], &[0.0, 0.0], None)).unwrap_err();
    assert_eq!(e.status, Status::InvalidArgument);
    assert!(ds.is_empty());
    assert_eq!(Dataset::new(0, ActionKind::Discrete, 2).unwrap_err().status, Status::InvalidArgument);
}

#[test]
fn select_keeps_episode_ids_and_steps_and_append_shifts_ids() {
    let mut ds = Dataset::new(1, ActionKind::Discrete, 2).unwrap();
    for _ in 0..2 {
        ds.add_episode(&Episode {
            obs: &[0.0, 1.0, 2.0, 3.0],
            actions: Actions::Discrete(&[0, 1, 0]),
            rewards: &[1.0, 2.0, 3.0],
            terminated: true,
            demonstrator_id: 0,
            deviated: None,
        })
        .unwrap();
    }
    let picked = ds.select(&[1, 0, 1, 0, 0, 1]).unwrap();
    let v = picked.view().unwrap();
    assert_eq!(v.rewards, &[1.0, 3.0, 3.0]);
    assert_eq!(v.episode, &[0, 0, 1]);
    assert_eq!(v.step, &[0, 2, 2]);
    assert_eq!(ds.select(&[1, 0]).unwrap_err().status, Status::Shape);

    let mut merged = ds.select(&[1; 6]).unwrap();
    merged.append(&picked).unwrap();
    let v = merged.view().unwrap();
    assert_eq!(v.size, 9);
    assert_eq!(&v.episode[6..], &[2, 2, 3]);
    assert_eq!(v.episode_count, 4);
}

#[test]
fn save_and_load_round_trip() {
    let dir = common::scratch_dir("dataset-roundtrip");
    let demos = common::cartpole_demos(2, &common::indecisive(1));
    let path = dir.join("demos.npz");
    demos.save(&path).unwrap();
    let loaded = Dataset::load(&path).unwrap();
    let again = Dataset::load_with(&path, &DatasetLoad { format: FileFormat::Npz, ..Default::default() }).unwrap();
    for ds in [&loaded, &again] {
        let (a, b) = (demos.view().unwrap(), ds.view().unwrap());
        assert_eq!(a.size, b.size);
        assert_eq!(a.obs, b.obs);
        assert_eq!(a.actions, b.actions);
        assert_eq!(a.deviated, b.deviated);
        assert_eq!(a.episode, b.episode);
    }
    let e = Dataset::load(dir.join("missing.npz")).unwrap_err();
    assert_eq!(e.status, Status::NotFound);
    assert!(e.message.contains("missing.npz"), "{}", e.message);
    let e = Dataset::load_with(&path, &DatasetLoad { format: FileFormat::D4rl, ..Default::default() }).unwrap_err();
    assert!(matches!(e.status, Status::Format | Status::Io), "{:?}", e);
}

#[test]
fn load_defaults_come_from_the_library() {
    let d = DatasetLoad::default();
    assert_eq!(d, DatasetLoad { format: FileFormat::Auto, memory_limit: 0, max_episode_steps: 0 });
}

#[test]
fn observations_are_a_borrowed_row_major_matrix() {
    let demos = common::cartpole_demos(1, &pidail::Noise::default());
    let x = demos.observations().unwrap();
    let v = demos.view().unwrap();
    assert_eq!((x.rows(), x.cols(), x.row_stride(), x.col_stride()), (v.size, 4, 4, 1));
    assert_eq!(x.data().as_ptr(), v.obs.as_ptr(), "no copy");
    assert_eq!(x.get(3, 2), Some(v.observation(3)[2]));
    let empty = Dataset::new(2, ActionKind::Discrete, 2).unwrap();
    assert_eq!(empty.observations().unwrap().rows(), 0);
}

/// The C library's HDF5 test fixtures (tests/fixtures/hdf5), with the facts
/// their `.expected.json` files record.
fn hdf5_fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../tests/fixtures/hdf5").join(name)
}

/// The lengths of the episodes, in order, from the episode ids.
fn episode_lengths(ds: &Dataset) -> Vec<usize> {
    let v = ds.view().unwrap();
    let mut lengths: Vec<usize> = Vec::new();
    for (i, e) in v.episode.iter().enumerate() {
        if i == 0 || v.episode[i - 1] != *e {
            lengths.push(0);
        }
        *lengths.last_mut().unwrap() += 1;
    }
    lengths
}

#[test]
fn minari_and_d4rl_files_load() {
    let minari = Dataset::load(hdf5_fixture("minari_cartpole")).unwrap();
    let v = minari.view().unwrap();
    assert_eq!((v.obs_dim, v.kind, v.action_count), (4, ActionKind::Discrete, 2));
    assert_eq!(episode_lengths(&minari), vec![6, 5, 3]);
    assert!((v.obs[0] - 0.744_294_5).abs() < 1e-6, "{}", v.obs[0]);

    let d4rl = Dataset::load_with(
        hdf5_fixture("d4rl_without_next_obs.hdf5"),
        &DatasetLoad { format: FileFormat::D4rl, ..Default::default() },
    )
    .unwrap();
    let v = d4rl.view().unwrap();
    assert_eq!((v.kind, v.action_dim), (ActionKind::Continuous, 2));
    assert_eq!(episode_lengths(&d4rl), vec![4, 4, 2, 7]);

    // Without timeouts, max_episode_steps also ends episodes.
    let kitchen = hdf5_fixture("d4rl_kitchen.hdf5");
    assert_eq!(episode_lengths(&Dataset::load(&kitchen).unwrap()), vec![6, 7]);
    let cut = Dataset::load_with(&kitchen, &DatasetLoad { max_episode_steps: 4, ..Default::default() }).unwrap();
    assert_eq!(episode_lengths(&cut), vec![3, 2, 3, 3]);

    let e = Dataset::load(hdf5_fixture("d4rl_nan_obs.hdf5")).unwrap_err();
    assert_eq!(e.status, Status::Format);
    assert!(e.message.contains("observations[6][2] is NaN"), "{}", e.message);
    let e = Dataset::load(hdf5_fixture("not_hdf5.hdf5")).unwrap_err();
    assert_eq!(e.status, Status::Format, "{}", e.message);
    let e = Dataset::load_with(&kitchen, &DatasetLoad { memory_limit: 16, ..Default::default() }).unwrap_err();
    assert_eq!(e.status, Status::OutOfMemory, "{}", e.message);
}
