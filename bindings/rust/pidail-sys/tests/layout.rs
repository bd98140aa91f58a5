//! Every public struct of pidail-sys has the C compiler's layout: size,
//! alignment, and each field's offset and size, as the struct_layout helper
//! (tests/bindings/struct_layout.c) prints them. A struct or field the helper
//! reports that this file does not check fails the test, and so does one
//! checked here that the helper does not know, so neither side can grow alone.
//!
//! The helper is the program named by PIDAIL_STRUCT_LAYOUT, or, without it,
//! compiled here from the repository's source with `cc` (or $CC).

use pidail_sys::*;
use std::collections::BTreeMap;
use std::mem::{align_of, size_of, MaybeUninit};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Size and alignment of a struct, and (offset, size) of each field by name.
#[derive(Debug, PartialEq)]
struct Layout {
    size: usize,
    align: usize,
    fields: BTreeMap<String, (usize, usize)>,
}

fn size_of_pointee<T>(_: *const T) -> usize {
    size_of::<T>()
}

/// The Rust layout of `$t`, listing its fields. The destructuring pattern
/// does not compile unless it names every field of the struct, so a field
/// added on the Rust side cannot be left out of the check.
macro_rules! rust_layout {
    ($t:ident { $($f:ident),* $(,)? }) => {{
        #[allow(dead_code)]
        fn every_field_listed(v: $t) {
            let $t { $($f: _),* } = v;
        }
        let value = MaybeUninit::<$t>::uninit();
        let base = value.as_ptr();
        let mut fields = BTreeMap::new();
        $(
            // SAFETY: addr_of! computes the field's address without reading
            // or referencing the uninitialised value.
            let field = unsafe { std::ptr::addr_of!((*base).$f) };
            fields.insert(
                stringify!($f).to_string(),
                (field as usize - base as usize, size_of_pointee(field)),
            );
        )*
        (stringify!($t).to_string(), Layout { size: size_of::<$t>(), align: align_of::<$t>(), fields })
    }};
}

fn rust_layouts() -> BTreeMap<String, Layout> {
    vec![
        rust_layout!(pidail_progress { struct_size, stage, done, total, n_metrics, metric_names, metric_values }),
        rust_layout!(pidail_dataset_view {
            struct_size,
            size,
            obs_dim,
            action_dim,
            action_count,
            kind,
            obs,
            next_obs,
            discrete_actions,
            continuous_actions,
            rewards,
            terminated,
            truncated,
            episode,
            step,
            demonstrator,
            deviated,
            episode_count,
        }),
        rust_layout!(pidail_dataset_load_def { struct_size, format, memory_limit, max_episode_steps }),
        rust_layout!(pidail_matrix_view { data, rows, cols, row_stride, col_stride }),
        rust_layout!(pidail_kmeans_def {
            struct_size,
            k,
            n_init,
            max_iter,
            tol,
            seed,
            standardize,
            threads,
            progress,
            user_data,
            algorithm,
            init,
        }),
        rust_layout!(pidail_agglomerative_def {
            struct_size,
            metric,
            linkage,
            distance_threshold,
            n_clusters,
            standardize,
            threads,
            progress,
            user_data,
            memory_limit,
        }),
        rust_layout!(pidail_prune_def {
            struct_size,
            method,
            measure,
            percentile,
            horizon,
            min_group_size,
            value_source,
            gamma,
            threads,
            progress,
            user_data,
            gate_percentile,
            seed,
            fitted_q_steps,
        }),
        rust_layout!(pidail_prune_group { struct_size, size, kept, score, pruned, decision, cut }),
        rust_layout!(pidail_prune_quality {
            struct_size,
            true_pos,
            false_pos,
            true_neg,
            false_neg,
            precision,
            recall,
            f1,
        }),
        rust_layout!(pidail_space { struct_size, kind, n, dim, low, high }),
        rust_layout!(pidail_step_result { struct_size, reward, terminated, truncated }),
        rust_layout!(pidail_env_callbacks {
            struct_size,
            observation_space,
            action_space,
            max_episode_steps,
            reset,
            step,
            destroy,
            user_data,
        }),
        rust_layout!(pidail_policy_callbacks { struct_size, obs_dim, action_space, act, destroy, user_data }),
        rust_layout!(pidail_noise_def {
            struct_size,
            kind,
            epsilon,
            sigma,
            region_fraction,
            regions,
            seed,
            deviation_norm,
            region_episodes,
        }),
        rust_layout!(pidail_network_def { n_hidden, hidden, activation }),
        rust_layout!(pidail_eval_def { env, episodes, every, seed }),
        rust_layout!(pidail_bc_def {
            struct_size,
            network,
            epochs,
            batch_size,
            learning_rate,
            ent_weight,
            l2_weight,
            normalize_observations,
            seed,
            eval,
            progress,
            user_data,
            max_grad_norm,
        }),
        rust_layout!(pidail_tabular_def {
            struct_size,
            grid_bins,
            learning_rate,
            gamma,
            epsilon,
            q_steps,
            seed,
            progress,
            user_data,
        }),
        rust_layout!(pidail_dqfd_def {
            struct_size,
            network,
            dueling,
            total_steps,
            pretrain_steps,
            batch_size,
            learning_rate,
            gamma,
            n_step,
            margin,
            lambda_n,
            lambda_e,
            lambda_l2,
            target_update,
            target_tau,
            buffer_size,
            per_alpha,
            per_beta0,
            per_eps,
            demo_bonus,
            epsilon_start,
            epsilon_end,
            epsilon_decay_steps,
            train_every,
            seed,
            eval,
            progress,
            user_data,
            max_grad_norm,
        }),
        rust_layout!(pidail_sqil_def {
            struct_size,
            network,
            total_steps,
            batch_size,
            learning_rate,
            gamma,
            temperature,
            target_update,
            target_tau,
            buffer_size,
            train_every,
            seed,
            eval,
            progress,
            user_data,
            max_grad_norm,
        }),
        rust_layout!(pidail_eval_result { struct_size, episodes, mean_return, std_return, stderr_return, mean_length }),
    ]
    .into_iter()
    .collect()
}

/// The repository root: this crate is bindings/rust/pidail-sys.
fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

/// The helper to run: $PIDAIL_STRUCT_LAYOUT, or one compiled now.
fn helper() -> PathBuf {
    if let Some(path) = std::env::var_os("PIDAIL_STRUCT_LAYOUT").filter(|p| !p.is_empty()) {
        return PathBuf::from(path);
    }
    let source = repository().join("tests/bindings/struct_layout.c");
    let include = repository().join("include");
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("struct_layout");
    let compiler = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let status = Command::new(&compiler)
        .arg("-std=c99")
        .arg("-I")
        .arg(&include)
        .arg(&source)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap_or_else(|e| panic!("cannot run {:?} to compile {}: {}", compiler, source.display(), e));
    assert!(status.success(), "compiling {} failed ({})", source.display(), status);
    out
}

/// Parses the helper's "struct NAME SIZE ALIGN" and "field NAME FIELD OFFSET SIZE" lines.
fn c_layouts() -> BTreeMap<String, Layout> {
    let tool = helper();
    let output = Command::new(&tool).output().unwrap_or_else(|e| panic!("cannot run {}: {}", tool.display(), e));
    assert!(output.status.success(), "{} failed: {}", tool.display(), output.status);
    let text = String::from_utf8(output.stdout).expect("the helper prints ASCII");
    let mut layouts = BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let parts: Vec<&str> = line.split_whitespace().collect();
        let number = |i: usize| -> usize {
            parts.get(i).and_then(|p| p.parse().ok()).unwrap_or_else(|| panic!("malformed helper line: {}", line))
        };
        match parts[0] {
            "struct" => {
                layouts.insert(
                    parts[1].to_string(),
                    Layout { size: number(2), align: number(3), fields: BTreeMap::new() },
                );
            }
            "field" => {
                let layout: &mut Layout = layouts
                    .get_mut(parts[1])
                    .unwrap_or_else(|| panic!("field before its struct in the helper's output: {}", line));
                layout.fields.insert(parts[2].to_string(), (number(3), number(4)));
            }
            _ => panic!("unexpected helper line: {}", line),
        }
    }
    layouts
}

#[test]
fn every_struct_matches_the_c_layout() {
    let c = c_layouts();
    let rust = rust_layouts();
    assert!(c.len() >= 21, "the helper reported only {} structs", c.len());
    let mut problems = Vec::new();
    for (name, c_layout) in &c {
        let r = match rust.get(name) {
            Some(r) => r,
            None => {
                problems.push(format!("{}: in the C headers but not checked here (or missing from pidail-sys)", name));
                continue;
            }
        };
        if (r.size, r.align) != (c_layout.size, c_layout.align) {
            problems.push(format!(
                "{}: Rust size {} align {}, C size {} align {}",
                name, r.size, r.align, c_layout.size, c_layout.align
            ));
        }
        for (field, c_field) in &c_layout.fields {
            match r.fields.get(field) {
                None => problems.push(format!("{}.{}: a C field the Rust struct does not have", name, field)),
                Some(r_field) if r_field != c_field => problems.push(format!(
                    "{}.{}: Rust offset {} size {}, C offset {} size {}",
                    name, field, r_field.0, r_field.1, c_field.0, c_field.1
                )),
                Some(_) => {}
            }
        }
        for field in r.fields.keys().filter(|f| !c_layout.fields.contains_key(*f)) {
            problems.push(format!("{}.{}: a Rust field the C struct does not have", name, field));
        }
    }
    for name in rust.keys().filter(|n| !c.contains_key(*n)) {
        problems.push(format!("{}: checked here but unknown to the helper", name));
    }
    assert!(problems.is_empty(), "layout mismatches:\n  {}", problems.join("\n  "));
}

#[test]
fn c_bool_and_enums_have_the_sizes_the_bindings_assume() {
    // The helper's field sizes already cover these; this states the
    // assumptions the type aliases rest on.
    assert_eq!(size_of::<bool>(), 1);
    assert_eq!(size_of::<pidail_action_kind>(), 4);
    assert_eq!(size_of::<pidail_progress_fn>(), size_of::<*const u8>());
}
