# The C API's enums and structs, mirrored exactly. Structs keep their C names and their fields in
# C order with Julia types of the same size (Julia lays out isbits structs with the C rules, so
# offsets and padding agree; tests/bindings/check_julia.py compares every offset with the
# struct_layout helper). They are immutable isbits values: the wrappers keep them in a `Ref`, which
# C reads or writes through a pointer, and make changed copies with `with_fields`.
#
# Enums are `Int32`-based like C's, with the C constants minus their `PIDAIL_` prefix.

"""Whether a dataset's actions are indices into a finite set or real vectors (`pidail_action_kind`)."""
@enum ActionKind::Int32 begin
    ACTION_DISCRETE = 0
    ACTION_CONTINUOUS = 1
end

"""File formats `load_dataset` reads (`pidail_file_format`)."""
@enum FileFormat::Int32 begin
    FORMAT_AUTO = 0
    FORMAT_NPZ = 1
    FORMAT_MINARI = 2
    FORMAT_D4RL = 3
end

"""Distance between two points in agglomerative clustering (`pidail_metric`)."""
@enum Metric::Int32 begin
    METRIC_L2 = 0
    METRIC_L1 = 1
    METRIC_COSINE = 2
end

"""How the distance between two clusters follows from their points' (`pidail_linkage`)."""
@enum Linkage::Int32 begin
    LINKAGE_SINGLE = 0
    LINKAGE_COMPLETE = 1
    LINKAGE_AVERAGE = 2
    LINKAGE_WARD = 3
end

"""Which k-means iteration runs; all give Lloyd's result (`pidail_kmeans_algorithm`)."""
@enum KMeansAlgorithm::Int32 begin
    KMEANS_AUTO = 0
    KMEANS_LLOYD = 1
    KMEANS_HAMERLY = 2
end

"""Which pruner runs (`pidail_prune_method`)."""
@enum PruneMethod::Int32 begin
    PRUNE_GROUP_DISPERSION = 0
    PRUNE_OUTCOME_DISPERSION = 1
    PRUNE_ACTION_VALUE = 2
    PRUNE_ACTION_FREQUENCY = 3
end

"""How a group's spread is measured (`pidail_dispersion`)."""
@enum Dispersion::Int32 begin
    DISPERSION_VARIANCE = 0
    DISPERSION_ENTROPY = 1
end

"""Where the action value pruner's Q comes from (`pidail_value_source`)."""
@enum ValueSource::Int32 begin
    VALUE_RETURNS = 0
    VALUE_FITTED_Q = 1
end

"""What happened to one group of a prune report (`pidail_group_decision`)."""
@enum GroupDecision::Int32 begin
    GROUP_KEPT = 0
    GROUP_REMOVED = 1
    GROUP_THINNED = 2
    GROUP_TOO_SMALL = 3
    GROUP_EMPTY = 4
end

"""The kind of an observation or action space (`pidail_space_kind`)."""
@enum SpaceKind::Int32 begin
    SPACE_DISCRETE = 0
    SPACE_BOX = 1
end

"""Which noise makes a demonstrator inconsistent (`pidail_noise_kind`)."""
@enum NoiseKind::Int32 begin
    NOISE_NONE = 0
    NOISE_EPSILON = 1
    NOISE_GAUSSIAN = 2
    NOISE_INDECISIVE = 3
end

"""Hidden-layer activation of a network (`pidail_activation`)."""
@enum Activation::Int32 begin
    ACTIVATION_TANH = 0
    ACTIVATION_RELU = 1
end

"""Mirror of `pidail_progress` (base.h): what a long call reports to its progress callback."""
struct pidail_progress
    struct_size::UInt32
    stage::Cstring
    done::Int64
    total::Int64
    n_metrics::Int32
    metric_names::Ptr{Cstring}
    metric_values::Ptr{Float64}
end

"""Mirror of `pidail_dataset_view` (dataset.h): borrowed, read-only columns of a dataset."""
struct pidail_dataset_view
    struct_size::UInt32
    size::Int64
    obs_dim::Int32
    action_dim::Int32
    action_count::Int32
    kind::ActionKind
    obs::Ptr{Float32}
    next_obs::Ptr{Float32}
    discrete_actions::Ptr{Int32}
    continuous_actions::Ptr{Float32}
    rewards::Ptr{Float32}
    terminated::Ptr{UInt8}
    truncated::Ptr{UInt8}
    episode::Ptr{Int64}
    step::Ptr{Int64}
    demonstrator::Ptr{Int32}
    deviated::Ptr{UInt8}
    episode_count::Int64
end

"""Mirror of `pidail_dataset_load_def` (dataset.h): options of `load_dataset`."""
struct pidail_dataset_load_def
    struct_size::UInt32
    format::FileFormat
    memory_limit::UInt64
    max_episode_steps::Int64
end

"""Mirror of `pidail_matrix_view` (cluster.h): a borrowed float matrix with element strides."""
struct pidail_matrix_view
    data::Ptr{Float32}
    rows::Int64
    cols::Int64
    row_stride::Int64
    col_stride::Int64
end

"""Mirror of `pidail_kmeans_def` (cluster.h): options of `kmeans`."""
struct pidail_kmeans_def
    struct_size::UInt32
    k::Int32
    n_init::Int32
    max_iter::Int32
    tol::Float64
    seed::UInt64
    standardize::Bool
    threads::Int32
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    algorithm::KMeansAlgorithm
    init::Ptr{Float32}
end

"""Mirror of `pidail_agglomerative_def` (cluster.h): options of `agglomerative`."""
struct pidail_agglomerative_def
    struct_size::UInt32
    metric::Metric
    linkage::Linkage
    distance_threshold::Float64
    n_clusters::Int32
    standardize::Bool
    threads::Int32
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    memory_limit::UInt64
end

"""Mirror of `pidail_prune_def` (prune.h): options of `prune`."""
struct pidail_prune_def
    struct_size::UInt32
    method::PruneMethod
    measure::Dispersion
    percentile::Float64
    horizon::Int32
    min_group_size::Int32
    value_source::ValueSource
    gamma::Float64
    threads::Int32
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    gate_percentile::Float64
    seed::UInt64
    fitted_q_steps::Int64
end

"""Mirror of `pidail_prune_group` (prune.h): one group's line of a prune report."""
struct pidail_prune_group
    struct_size::UInt32
    size::Int64
    kept::Int64
    score::Float64
    pruned::Bool
    decision::GroupDecision
    cut::Float64
end

"""Mirror of `pidail_prune_quality` (prune.h): removals scored against the deviated flags."""
struct pidail_prune_quality
    struct_size::UInt32
    true_pos::Int64
    false_pos::Int64
    true_neg::Int64
    false_neg::Int64
    precision::Float64
    recall::Float64
    f1::Float64
end

"""Mirror of `pidail_space` (env.h): an observation or action space."""
struct pidail_space
    struct_size::UInt32
    kind::SpaceKind
    n::Int32
    dim::Int32
    low::Ptr{Float32}
    high::Ptr{Float32}
end

"""Mirror of `pidail_step_result` (env.h): a step's reward and end flags."""
struct pidail_step_result
    struct_size::UInt32
    reward::Float64
    terminated::Bool
    truncated::Bool
end

"""Mirror of `pidail_env_callbacks` (env.h): a host-defined environment's spaces and callbacks."""
struct pidail_env_callbacks
    struct_size::UInt32
    observation_space::pidail_space
    action_space::pidail_space
    max_episode_steps::Int32
    reset::Ptr{Cvoid}
    step::Ptr{Cvoid}
    destroy::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
end

"""Mirror of `pidail_policy_callbacks` (learn.h): a host-defined policy."""
struct pidail_policy_callbacks
    struct_size::UInt32
    obs_dim::Int32
    action_space::pidail_space
    act::Ptr{Cvoid}
    destroy::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
end

"""Mirror of `pidail_noise_def` (demo.h): the noise of `collect_demonstrations`."""
struct pidail_noise_def
    struct_size::UInt32
    kind::NoiseKind
    epsilon::Float64
    sigma::Float64
    region_fraction::Float64
    regions::Int32
    seed::UInt64
    deviation_norm::Float64
    region_episodes::Int32
end

"""Mirror of `pidail_network_def` (learn.h): a network's hidden layers, embedded in learner defs."""
struct pidail_network_def
    n_hidden::Int32
    hidden::NTuple{8,Int32}
    activation::Activation
end

"""Mirror of `pidail_eval_def` (learn.h): optional evaluation during training."""
struct pidail_eval_def
    env::Ptr{Cvoid}
    episodes::Int32
    every::Int64
    seed::UInt64
end

"""Mirror of `pidail_bc_def` (learn.h): options of `train_bc`."""
struct pidail_bc_def
    struct_size::UInt32
    network::pidail_network_def
    epochs::Int32
    batch_size::Int32
    learning_rate::Float64
    ent_weight::Float64
    l2_weight::Float64
    normalize_observations::Bool
    seed::UInt64
    eval::pidail_eval_def
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    max_grad_norm::Float64
end

"""Mirror of `pidail_tabular_def` (learn.h): options of `train_tabular`."""
struct pidail_tabular_def
    struct_size::UInt32
    grid_bins::Int32
    learning_rate::Float64
    gamma::Float64
    epsilon::Float64
    q_steps::Int64
    seed::UInt64
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
end

"""Mirror of `pidail_dqfd_def` (learn.h): options of `train_dqfd`."""
struct pidail_dqfd_def
    struct_size::UInt32
    network::pidail_network_def
    dueling::Bool
    total_steps::Int64
    pretrain_steps::Int64
    batch_size::Int32
    learning_rate::Float64
    gamma::Float64
    n_step::Int32
    margin::Float64
    lambda_n::Float64
    lambda_e::Float64
    lambda_l2::Float64
    target_update::Int64
    target_tau::Float64
    buffer_size::Int64
    per_alpha::Float64
    per_beta0::Float64
    per_eps::Float64
    demo_bonus::Float64
    epsilon_start::Float64
    epsilon_end::Float64
    epsilon_decay_steps::Int64
    train_every::Int32
    seed::UInt64
    eval::pidail_eval_def
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    max_grad_norm::Float64
end

"""Mirror of `pidail_sqil_def` (learn.h): options of `train_sqil`."""
struct pidail_sqil_def
    struct_size::UInt32
    network::pidail_network_def
    total_steps::Int64
    batch_size::Int32
    learning_rate::Float64
    gamma::Float64
    temperature::Float64
    target_update::Int64
    target_tau::Float64
    buffer_size::Int64
    train_every::Int32
    seed::UInt64
    eval::pidail_eval_def
    progress::Ptr{Cvoid}
    user_data::Ptr{Cvoid}
    max_grad_norm::Float64
end

"""Mirror of `pidail_eval_result` (learn.h): what `evaluate` measured."""
struct pidail_eval_result
    struct_size::UInt32
    episodes::Int32
    mean_return::Float64
    std_return::Float64
    stderr_return::Float64
    mean_length::Float64
end
