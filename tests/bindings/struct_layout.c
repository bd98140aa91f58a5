/*
 * struct_layout: prints the size of every public struct and the offset and
 * size of each of its fields, as this C compiler lays them out.
 *
 * Generated from the public headers by bindings/generate/generate.py: do not
 * edit. The language bindings' layout tests run this program and compare, so
 * a field added, moved or mistyped in a binding fails a test instead of
 * corrupting memory. Output, one line each:
 *
 *   struct NAME SIZE ALIGN
 *   field NAME FIELD OFFSET SIZE
 */
#define PIDAIL_EXPERIMENTAL
#include <pidail/pidail.h>
#include <stddef.h>
#include <stdio.h>

/* The alignment of T, in C99: the offset of a T after one char. */
#define ALIGN_OF(T) \
    offsetof(       \
        struct {    \
            char c; \
            T t;    \
        },          \
        t)
#define STRUCT(T) printf("struct %s %zu %zu\n", #T, sizeof(T), ALIGN_OF(T))
#define FIELD(T, f) printf("field %s %s %zu %zu\n", #T, #f, offsetof(T, f), sizeof(((T*)0)->f))

int main(void) {
    STRUCT(pidail_progress);
    FIELD(pidail_progress, struct_size);
    FIELD(pidail_progress, stage);
    FIELD(pidail_progress, done);
    FIELD(pidail_progress, total);
    FIELD(pidail_progress, n_metrics);
    FIELD(pidail_progress, metric_names);
    FIELD(pidail_progress, metric_values);
    FIELD(pidail_progress, policy);

    STRUCT(pidail_matrix_view);
    FIELD(pidail_matrix_view, data);
    FIELD(pidail_matrix_view, rows);
    FIELD(pidail_matrix_view, cols);
    FIELD(pidail_matrix_view, row_stride);
    FIELD(pidail_matrix_view, col_stride);

    STRUCT(pidail_kmeans_def);
    FIELD(pidail_kmeans_def, struct_size);
    FIELD(pidail_kmeans_def, k);
    FIELD(pidail_kmeans_def, n_init);
    FIELD(pidail_kmeans_def, max_iter);
    FIELD(pidail_kmeans_def, tol);
    FIELD(pidail_kmeans_def, seed);
    FIELD(pidail_kmeans_def, standardize);
    FIELD(pidail_kmeans_def, threads);
    FIELD(pidail_kmeans_def, progress);
    FIELD(pidail_kmeans_def, user_data);
    FIELD(pidail_kmeans_def, algorithm);
    FIELD(pidail_kmeans_def, init);

    STRUCT(pidail_agglomerative_def);
    FIELD(pidail_agglomerative_def, struct_size);
    FIELD(pidail_agglomerative_def, metric);
    FIELD(pidail_agglomerative_def, linkage);
    FIELD(pidail_agglomerative_def, distance_threshold);
    FIELD(pidail_agglomerative_def, n_clusters);
    FIELD(pidail_agglomerative_def, standardize);
    FIELD(pidail_agglomerative_def, threads);
    FIELD(pidail_agglomerative_def, progress);
    FIELD(pidail_agglomerative_def, user_data);
    FIELD(pidail_agglomerative_def, memory_limit);

    STRUCT(pidail_dataset_view);
    FIELD(pidail_dataset_view, struct_size);
    FIELD(pidail_dataset_view, size);
    FIELD(pidail_dataset_view, obs_dim);
    FIELD(pidail_dataset_view, action_dim);
    FIELD(pidail_dataset_view, action_count);
    FIELD(pidail_dataset_view, kind);
    FIELD(pidail_dataset_view, obs);
    FIELD(pidail_dataset_view, next_obs);
    FIELD(pidail_dataset_view, discrete_actions);
    FIELD(pidail_dataset_view, continuous_actions);
    FIELD(pidail_dataset_view, rewards);
    FIELD(pidail_dataset_view, terminated);
    FIELD(pidail_dataset_view, truncated);
    FIELD(pidail_dataset_view, episode);
    FIELD(pidail_dataset_view, step);
    FIELD(pidail_dataset_view, demonstrator);
    FIELD(pidail_dataset_view, deviated);
    FIELD(pidail_dataset_view, episode_count);

    STRUCT(pidail_dataset_load_def);
    FIELD(pidail_dataset_load_def, struct_size);
    FIELD(pidail_dataset_load_def, format);
    FIELD(pidail_dataset_load_def, memory_limit);
    FIELD(pidail_dataset_load_def, max_episode_steps);

    STRUCT(pidail_space);
    FIELD(pidail_space, struct_size);
    FIELD(pidail_space, kind);
    FIELD(pidail_space, n);
    FIELD(pidail_space, dim);
    FIELD(pidail_space, low);
    FIELD(pidail_space, high);

    STRUCT(pidail_step_result);
    FIELD(pidail_step_result, struct_size);
    FIELD(pidail_step_result, reward);
    FIELD(pidail_step_result, terminated);
    FIELD(pidail_step_result, truncated);

    STRUCT(pidail_env_callbacks);
    FIELD(pidail_env_callbacks, struct_size);
    FIELD(pidail_env_callbacks, observation_space);
    FIELD(pidail_env_callbacks, action_space);
    FIELD(pidail_env_callbacks, max_episode_steps);
    FIELD(pidail_env_callbacks, reset);
    FIELD(pidail_env_callbacks, step);
    FIELD(pidail_env_callbacks, destroy);
    FIELD(pidail_env_callbacks, user_data);

    STRUCT(pidail_policy_callbacks);
    FIELD(pidail_policy_callbacks, struct_size);
    FIELD(pidail_policy_callbacks, obs_dim);
    FIELD(pidail_policy_callbacks, action_space);
    FIELD(pidail_policy_callbacks, act);
    FIELD(pidail_policy_callbacks, destroy);
    FIELD(pidail_policy_callbacks, user_data);

    STRUCT(pidail_eval_result);
    FIELD(pidail_eval_result, struct_size);
    FIELD(pidail_eval_result, episodes);
    FIELD(pidail_eval_result, mean_return);
    FIELD(pidail_eval_result, std_return);
    FIELD(pidail_eval_result, stderr_return);
    FIELD(pidail_eval_result, mean_length);

    STRUCT(pidail_noise_def);
    FIELD(pidail_noise_def, struct_size);
    FIELD(pidail_noise_def, kind);
    FIELD(pidail_noise_def, epsilon);
    FIELD(pidail_noise_def, sigma);
    FIELD(pidail_noise_def, region_fraction);
    FIELD(pidail_noise_def, regions);
    FIELD(pidail_noise_def, seed);
    FIELD(pidail_noise_def, deviation_norm);
    FIELD(pidail_noise_def, region_episodes);

    STRUCT(pidail_network_def);
    FIELD(pidail_network_def, n_hidden);
    FIELD(pidail_network_def, hidden);
    FIELD(pidail_network_def, activation);

    STRUCT(pidail_eval_def);
    FIELD(pidail_eval_def, env);
    FIELD(pidail_eval_def, episodes);
    FIELD(pidail_eval_def, every);
    FIELD(pidail_eval_def, seed);

    STRUCT(pidail_optimizer_def);
    FIELD(pidail_optimizer_def, learning_rate);
    FIELD(pidail_optimizer_def, max_grad_norm);

    STRUCT(pidail_bc_def);
    FIELD(pidail_bc_def, struct_size);
    FIELD(pidail_bc_def, network);
    FIELD(pidail_bc_def, epochs);
    FIELD(pidail_bc_def, batch_size);
    FIELD(pidail_bc_def, optimizer);
    FIELD(pidail_bc_def, ent_weight);
    FIELD(pidail_bc_def, l2_weight);
    FIELD(pidail_bc_def, normalize_observations);
    FIELD(pidail_bc_def, seed);
    FIELD(pidail_bc_def, eval);
    FIELD(pidail_bc_def, progress);
    FIELD(pidail_bc_def, user_data);

    STRUCT(pidail_tabular_def);
    FIELD(pidail_tabular_def, struct_size);
    FIELD(pidail_tabular_def, grid_bins);
    FIELD(pidail_tabular_def, learning_rate);
    FIELD(pidail_tabular_def, gamma);
    FIELD(pidail_tabular_def, epsilon);
    FIELD(pidail_tabular_def, q_steps);
    FIELD(pidail_tabular_def, seed);
    FIELD(pidail_tabular_def, progress);
    FIELD(pidail_tabular_def, user_data);

    STRUCT(pidail_replay_def);
    FIELD(pidail_replay_def, buffer_size);
    FIELD(pidail_replay_def, batch_size);

    STRUCT(pidail_target_def);
    FIELD(pidail_target_def, update_every);
    FIELD(pidail_target_def, tau);

    STRUCT(pidail_schedule_def);
    FIELD(pidail_schedule_def, total_steps);
    FIELD(pidail_schedule_def, train_every);

    STRUCT(pidail_off_policy_def);
    FIELD(pidail_off_policy_def, network);
    FIELD(pidail_off_policy_def, optimizer);
    FIELD(pidail_off_policy_def, replay);
    FIELD(pidail_off_policy_def, target);
    FIELD(pidail_off_policy_def, schedule);
    FIELD(pidail_off_policy_def, gamma);
    FIELD(pidail_off_policy_def, seed);
    FIELD(pidail_off_policy_def, eval);
    FIELD(pidail_off_policy_def, progress);
    FIELD(pidail_off_policy_def, user_data);

    STRUCT(pidail_dqfd_def);
    FIELD(pidail_dqfd_def, struct_size);
    FIELD(pidail_dqfd_def, off_policy);
    FIELD(pidail_dqfd_def, dueling);
    FIELD(pidail_dqfd_def, pretrain_steps);
    FIELD(pidail_dqfd_def, n_step);
    FIELD(pidail_dqfd_def, margin);
    FIELD(pidail_dqfd_def, lambda_n);
    FIELD(pidail_dqfd_def, lambda_e);
    FIELD(pidail_dqfd_def, lambda_l2);
    FIELD(pidail_dqfd_def, per_alpha);
    FIELD(pidail_dqfd_def, per_beta0);
    FIELD(pidail_dqfd_def, per_eps);
    FIELD(pidail_dqfd_def, demo_bonus);
    FIELD(pidail_dqfd_def, epsilon_start);
    FIELD(pidail_dqfd_def, epsilon_end);
    FIELD(pidail_dqfd_def, epsilon_decay_steps);

    STRUCT(pidail_sqil_def);
    FIELD(pidail_sqil_def, struct_size);
    FIELD(pidail_sqil_def, off_policy);
    FIELD(pidail_sqil_def, temperature);

    STRUCT(pidail_ppo_def);
    FIELD(pidail_ppo_def, struct_size);
    FIELD(pidail_ppo_def, policy_network);
    FIELD(pidail_ppo_def, value_network);
    FIELD(pidail_ppo_def, optimizer);
    FIELD(pidail_ppo_def, learning_rate_schedule);
    FIELD(pidail_ppo_def, total_steps);
    FIELD(pidail_ppo_def, n_steps);
    FIELD(pidail_ppo_def, batch_size);
    FIELD(pidail_ppo_def, n_epochs);
    FIELD(pidail_ppo_def, gamma);
    FIELD(pidail_ppo_def, gae_lambda);
    FIELD(pidail_ppo_def, clip_range);
    FIELD(pidail_ppo_def, clip_range_schedule);
    FIELD(pidail_ppo_def, clip_range_vf);
    FIELD(pidail_ppo_def, normalize_advantage);
    FIELD(pidail_ppo_def, ent_coef);
    FIELD(pidail_ppo_def, vf_coef);
    FIELD(pidail_ppo_def, target_kl);
    FIELD(pidail_ppo_def, log_std_init);
    FIELD(pidail_ppo_def, normalize_observations);
    FIELD(pidail_ppo_def, normalize_rewards);
    FIELD(pidail_ppo_def, clip_observations);
    FIELD(pidail_ppo_def, clip_rewards);
    FIELD(pidail_ppo_def, seed);
    FIELD(pidail_ppo_def, eval);
    FIELD(pidail_ppo_def, progress);
    FIELD(pidail_ppo_def, user_data);

    STRUCT(pidail_reward_net_def);
    FIELD(pidail_reward_net_def, network);
    FIELD(pidail_reward_net_def, use_next_obs);
    FIELD(pidail_reward_net_def, use_done);
    FIELD(pidail_reward_net_def, normalize_input);

    STRUCT(pidail_gail_def);
    FIELD(pidail_gail_def, struct_size);
    FIELD(pidail_gail_def, ppo);
    FIELD(pidail_gail_def, reward_net);
    FIELD(pidail_gail_def, disc_learning_rate);
    FIELD(pidail_gail_def, disc_max_grad_norm);
    FIELD(pidail_gail_def, demo_batch_size);
    FIELD(pidail_gail_def, n_disc_updates_per_round);
    FIELD(pidail_gail_def, gen_replay_buffer_capacity);

    STRUCT(pidail_sac_def);
    FIELD(pidail_sac_def, struct_size);
    FIELD(pidail_sac_def, off_policy);
    FIELD(pidail_sac_def, learning_starts);
    FIELD(pidail_sac_def, gradient_steps);
    FIELD(pidail_sac_def, learn_ent_coef);
    FIELD(pidail_sac_def, ent_coef);
    FIELD(pidail_sac_def, auto_target_entropy);
    FIELD(pidail_sac_def, target_entropy);

    STRUCT(pidail_sqil_sac_def);
    FIELD(pidail_sqil_sac_def, struct_size);
    FIELD(pidail_sqil_sac_def, sac);
    FIELD(pidail_sqil_sac_def, demo_fraction);

    STRUCT(pidail_prune_def);
    FIELD(pidail_prune_def, struct_size);
    FIELD(pidail_prune_def, method);
    FIELD(pidail_prune_def, measure);
    FIELD(pidail_prune_def, threshold);
    FIELD(pidail_prune_def, remove_above_percentile);
    FIELD(pidail_prune_def, keep_percent);
    FIELD(pidail_prune_def, gate_percentile);
    FIELD(pidail_prune_def, horizon);
    FIELD(pidail_prune_def, min_group_size);
    FIELD(pidail_prune_def, value_source);
    FIELD(pidail_prune_def, gamma);
    FIELD(pidail_prune_def, seed);
    FIELD(pidail_prune_def, fitted_q_steps);
    FIELD(pidail_prune_def, threads);
    FIELD(pidail_prune_def, progress);
    FIELD(pidail_prune_def, user_data);

    STRUCT(pidail_prune_group);
    FIELD(pidail_prune_group, struct_size);
    FIELD(pidail_prune_group, size);
    FIELD(pidail_prune_group, kept);
    FIELD(pidail_prune_group, score);
    FIELD(pidail_prune_group, pruned);
    FIELD(pidail_prune_group, decision);
    FIELD(pidail_prune_group, cut);

    STRUCT(pidail_prune_quality);
    FIELD(pidail_prune_quality, struct_size);
    FIELD(pidail_prune_quality, true_pos);
    FIELD(pidail_prune_quality, false_pos);
    FIELD(pidail_prune_quality, true_neg);
    FIELD(pidail_prune_quality, false_neg);
    FIELD(pidail_prune_quality, precision);
    FIELD(pidail_prune_quality, recall);
    FIELD(pidail_prune_quality, f1);
    return 0;
}
