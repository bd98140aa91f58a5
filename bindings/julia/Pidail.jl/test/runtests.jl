# Tests of Pidail.jl against the real library (set PIDAIL_LIBRARY or PIDAIL_LIB_DIR):
#
#     PIDAIL_LIBRARY=build/release/src/libpidail.so julia --project=bindings/julia/Pidail.jl -e 'using Pkg; Pkg.test()'
#
# They mirror what the C API tests (tests/capi/) check, through the Julia surface: errors carry
# the status and the library's message, handles close idempotently and finalize safely in any
# order, labels are 1-based, column-major, strided and transposed inputs cluster alike, the
# CartPole expert scores 500, pruning finds deviated steps better than chance, callbacks'
# exceptions come back to the caller.

using Test
using Pidail

"""The exception `f()` throws, or `nothing`."""
function caught(f)
    try
        f()
    catch err
        return err
    end
    return nothing
end

"""Check that `f()` throws a PidailError with `status` whose message has every fragment."""
function expect_pidail_error(f, status::Pidail.Status, fragments::AbstractString...)
    err = caught(f)
    @test err isa PidailError
    if err isa PidailError
        @test err.status == status
        @test err.code == Int32(status)
        for fragment in fragments
            @test occursin(fragment, err.message)
        end
    end
    return err
end

"""Three well-separated groups of 30 points in two dimensions, deterministic."""
function blobs()
    x = Matrix{Float32}(undef, 90, 2)
    for i in 1:90
        g = (i - 1) ÷ 30
        x[i, 1] = 10g + 0.3f0 * sin(Float32(i))
        x[i, 2] = -5g + 0.3f0 * cos(Float32(3i))
    end
    return x
end

"""One episode of 12 steps: s_t = t (t < 6) or 100 + t; actions 0 except steps 7 and 9 (which
deviated), as tests/capi/test_prune.c builds it."""
function two_halves(; with_deviated::Bool = true)
    ds = Dataset(1, ACTION_DISCRETE, 2)
    obs = reshape(Float32[t < 6 ? t : 100 + t for t in 0:12], 13, 1)
    acts = [t == 7 || t == 9 ? 1 : 0 for t in 0:11]
    add_episode!(ds, obs, acts, ones(12); terminated = true, deviated = with_deviated ? acts .== 1 : nothing)
    return ds
end

const HALVES = vcat(fill(1, 6), fill(2, 6))   # 1-based group labels of two_halves()

@testset "Pidail.jl" begin

@testset "library and versions" begin
    # The generated constants are the headers'; the library must be the one they describe.
    @test Pidail.abi_version() == Pidail.ABI_VERSION
    v = library_version()
    @test v == VersionNumber(Pidail.VERSION_STRING)
    @test (v.major, v.minor, v.patch) == (Pidail.VERSION_MAJOR, Pidail.VERSION_MINOR, Pidail.VERSION_PATCH)
    @test library_version_number() == v.major * 10000 + v.minor * 100 + v.patch == Pidail.VERSION_NUMBER
    @test Pidail.SONAME == string("libpidail.so.", Pidail.SONAME_VERSION)
    @test !isempty(library_path())
    @test status_string(Pidail.EINVAL) == "invalid argument"
    @test status_string(-14) == "unknown status"
    @test Int32(Pidail.OK) == 0 && Int32(Pidail.EINVAL) == -2   # errors.h pins these forever
end

@testset "the generated raw layer" begin
    # Mirrors are isbits values laid out as C's (check_julia.py compares every offset); defs get
    # the library's defaults through the generated def_init table.
    @test isbitstype(Pidail.pidail_kmeans_def) && isbitstype(Pidail.pidail_env_callbacks)
    @test fieldtype(Pidail.pidail_network_def, :hidden) == NTuple{8,Int32}
    @test Pidail.defaults(Pidail.pidail_kmeans_def).k == 8
    @test Pidail.defaults(Pidail.pidail_prune_def).method == PRUNE_GROUP_DISPERSION
    @test Pidail.def_init_function(Pidail.pidail_bc_def) === Pidail.pidail_bc_def_init
    @test Pidail.free_function(Pidail.pidail_dataset) === Pidail.pidail_dataset_free
    @test length(Pidail.C_FUNCTIONS) == length(unique(Pidail.C_FUNCTIONS))
    # A handle passes to C only where C takes its own kind: a clustering is no dataset.
    c = kmeans(blobs(); k = 3)
    @test caught(() -> Pidail.pidail_dataset_save(c, joinpath(tempdir(), "pidail-wrong-handle.npz"))) isa MethodError
    @test Pidail.pidail_clustering_count(c) == 3
    # Mirrors built by field name start from zero: NULL pointers, zero numbers.
    s = Pidail.mirror(Pidail.pidail_space; kind = SPACE_BOX, dim = 2)
    @test s.kind == SPACE_BOX && s.dim == 2 && s.n == 0 && s.low == C_NULL
    # Fields are found by name in nested structs too (so a field C moves into one keeps its
    # name): the network's n_hidden is reached from the BC def; a name nested twice is refused.
    bc = Pidail.defaults(Pidail.pidail_bc_def)
    @test Pidail.get_field(bc, :n_hidden) == 2 && Pidail.get_field(bc, :seed) == bc.seed
    @test Pidail.with_fields(bc, (n_hidden = 3,)).network.n_hidden == 3
    @test caught(() -> Pidail.get_field(Pidail.mirror(Pidail.pidail_env_callbacks), :kind)) isa ArgumentError
end

@testset "errors carry the status and the library's message" begin
    err = expect_pidail_error(() -> Dataset(-7, ACTION_DISCRETE, 2), Pidail.EINVAL,
                              "pidail_dataset_create", "obs_dim is -7")
    @test err.func == :pidail_dataset_create
    text = sprint(showerror, err)
    @test occursin("EINVAL", text) && occursin("invalid argument", text) && occursin("obs_dim is -7", text)
    @test occursin("obs_dim", last_error_message())
    clear_error()
    @test last_error_message() == ""
    expect_pidail_error(() -> Env("CartPole-v9"), Pidail.ENOTFOUND, "CartPole-v9", "CartPole-v1")
    expect_pidail_error(() -> Env("CartPole-v1"; bogus = 1), Pidail.ENOTFOUND, "no option 'bogus'")
    expect_pidail_error(() -> load_dataset("/nonexistent/pidail.npz"), Pidail.ENOTFOUND, "/nonexistent/pidail.npz")
    expect_pidail_error(() -> expert("Hopper-v9"), Pidail.ENOTFOUND, "Hopper-v9")
    expect_pidail_error(() -> load_policy("/nonexistent/policy.npz"), Pidail.ENOTFOUND, "no file")
    # Options pidail has no field for are the bindings' own argument errors.
    @test caught(() -> kmeans(blobs(); bogus = 1)) isa ArgumentError
    @test caught(() -> kmeans(blobs(); k = "three")) isa ArgumentError
end

@testset "datasets" begin
    ds = Dataset(2, ACTION_DISCRETE, 3)
    @test length(ds) == 0 && isopen(ds)
    obs = Float32[0 0; 1 10; 2 20; 3 30]
    add_episode!(ds, obs, [0, 2, 1], [1.0, 0.5, 0.25]; terminated = true, demonstrator = 4,
                 deviated = [false, true, false])
    @test length(ds) == 3 && episode_count(ds) == 1
    @test observation_dim(ds) == 2 && action_kind(ds) == ACTION_DISCRETE
    @test action_count(ds) == 3 && action_dim(ds) == 1
    @test observations(ds) == obs[1:3, :]
    @test next_observations(ds) == obs[2:4, :]
    @test actions(ds) == Int32[0, 2, 1]
    @test rewards(ds) == Float32[1.0, 0.5, 0.25]
    @test terminated(ds) == [false, false, true]
    @test truncated(ds) == [false, false, false]
    @test episode_ids(ds) == [0, 0, 0]
    @test time_steps(ds) == [0, 1, 2]
    @test demonstrator_ids(ds) == Int32[4, 4, 4]
    @test deviated(ds) == [false, true, false]

    # Borrowed columns read pidail's memory, and refuse to once the dataset changed.
    borrowed_obs = borrow(ds, :obs)
    @test size(borrowed_obs) == (3, 2) && borrowed_obs == obs[1:3, :]
    borrowed_rewards = borrow(ds, :rewards)
    @test borrowed_rewards == rewards(ds)
    @test borrow(ds, :deviated) == UInt8[0, 1, 0]
    @test caught(() -> borrow(ds, :nonsense)) isa ArgumentError
    add_episode!(ds, obs, [1, 1, 1], zeros(3); terminated = false, deviated = falses(3))
    @test length(ds) == 6 && episode_count(ds) == 2
    @test truncated(ds) == [false, false, false, false, false, true]
    @test caught(() -> borrowed_rewards[1]) isa InvalidStateException

    # pidail checks every value before storing anything, and names what was wrong.
    bad = copy(obs)
    bad[2, 2] = NaN32
    expect_pidail_error(() -> add_episode!(ds, bad, [0, 0, 0], zeros(3); terminated = true, deviated = falses(3)),
                        Pidail.EINVAL, "pidail_dataset_add_episode", "obs[1][1] is NaN")
    expect_pidail_error(() -> add_episode!(ds, obs, [0, 3, 0], zeros(3); terminated = true, deviated = falses(3)),
                        Pidail.EINVAL, "actions[1] is 3")
    expect_pidail_error(() -> add_episode!(ds, obs, [0, 0, 0], zeros(3); terminated = true),
                        Pidail.EINVAL, "deviated is NULL")
    @test length(ds) == 6
    @test caught(() -> add_episode!(ds, obs[1:3, :], [0, 0, 0], zeros(3); terminated = true)) isa DimensionMismatch

    kept = ds[[true, false, true, false, true, false]]
    @test length(kept) == 3 && episode_count(kept) == 2
    @test time_steps(kept) == [0, 2, 1] && episode_ids(kept) == [0, 0, 1]
    expect_pidail_error(() -> select_transitions(ds, [true, false]), Pidail.ESHAPE, "n is 2")
    both = ds[trues(6)]
    append!(both, kept)
    @test length(both) == 9 && episode_count(both) == 4
    @test episode_ids(both) == [0, 0, 0, 1, 1, 1, 2, 2, 3]
    expect_pidail_error(() -> append!(both, both), Pidail.EINVAL, "the same dataset")

    continuous = Dataset(1, ACTION_CONTINUOUS, 2)
    add_episode!(continuous, reshape(Float32[0, 1, 2], 3, 1), Float32[0.5 -0.5; 1 -1], [0, 1]; terminated = true)
    @test actions(continuous) == Float32[0.5 -0.5; 1 -1]
    @test deviated(continuous) === nothing && borrow(continuous, :deviated) === nothing

    mktempdir() do dir
        path = joinpath(dir, "demos.npz")
        save_dataset(ds, path)
        loaded = load_dataset(path)
        @test observations(loaded) == observations(ds) && actions(loaded) == actions(ds)
        @test deviated(loaded) == deviated(ds) && episode_ids(loaded) == episode_ids(ds)
        @test length(load_dataset(path; format = FORMAT_NPZ)) == 6
        expect_pidail_error(() -> load_dataset(path; memory_limit = 16), Pidail.ENOMEM)
    end
end

@testset "handles close idempotently and finalize safely" begin
    ds = Dataset(1, ACTION_DISCRETE, 2)
    close(ds)
    close(ds)
    @test !isopen(ds)
    @test caught(() -> length(ds)) isa ClosedHandleError
    @test occursin("closed", sprint(showerror, caught(() -> length(ds))))
    @test sprint(show, ds) == "Dataset(closed)"
    finalize(ds)   # the finalizer after close does nothing
    @test !isopen(ds)
    env = Env("CartPole-v1")
    close(env)
    @test caught(() -> reset!(env)) isa ClosedHandleError
    @test caught(() -> action_space(env)) isa ClosedHandleError
    @test sprint(show, env) == "Env(closed)"
    open_one = Dataset(1, ACTION_DISCRETE, 2)
    finalize(open_one)   # the finalizer of an open handle frees it
    @test !isopen(open_one)
    # Dependent objects may be finalized in any order: pidail keeps what a handle needs alive.
    for i in 1:20
        env = Env("CartPole-v1"; max_episode_steps = 20)
        demos = collect_demonstrations(env, expert("CartPole-v1"); episodes = 2, seed = i)
        c = kmeans(demos; k = 4)
        report = prune(demos, c; min_group_size = 1)
        if isodd(i)
            close(demos)   # the report and the clustering outlive the dataset
            @test nkept(report) <= length(report)
            @test length(labels(c)) == length(report)
        end
    end
    GC.gc()   # the dropped handles' finalizers run here, in whatever order the collector picks
    GC.gc()
end

@testset "clustering: 1-based labels, any layout" begin
    x = blobs()
    c = kmeans(x; k = 3, seed = 1)
    l = labels(c)
    @test length(c) == 90 && nclusters(c) == 3 && length(l) == 90 && nfeatures(c) == 2
    # A distance threshold alone cuts by distance; with a count as well it is refused.
    @test nclusters(agglomerative(x; distance_threshold = 1.0e6)) == 1
    expect_pidail_error(() -> agglomerative(x; n_clusters = 3, distance_threshold = 1.0), Pidail.EINVAL)
    @test all(label -> 1 <= label <= 3, l) && sort(unique(l)) == [1, 2, 3]
    @test all(==(l[1]), l[1:30]) && all(==(l[31]), l[31:60]) && all(==(l[61]), l[61:90])
    # The same points held other ways give the same labels: a transposed row-major copy, a
    # strided view into a wider matrix, an adjoint, and Float64 (converted once).
    @test labels(kmeans(transpose(permutedims(x)); k = 3, seed = 1)) == l
    @test labels(kmeans(permutedims(x)'; k = 3, seed = 1)) == l
    wide = hcat(zeros(Float32, 90, 1), x)
    @test labels(kmeans(view(wide, :, 2:3); k = 3, seed = 1)) == l
    @test labels(kmeans(Float64.(x); k = 3, seed = 1)) == l
    @test predict(c, x) == l
    @test predict(c, x[45, :]) == l[45]
    centres = centers(c)
    @test size(centres) == (3, 2)
    @test isapprox(centres[l[1], :], vec(sum(x[1:30, :]; dims = 1)) ./ 30; atol = 1e-3)
    @test inertia(c) > 0
    @test kmeans(x; k = 3, init = centres) isa Clustering
    @test caught(() -> kmeans(x; k = 3, init = centres[1:2, :])) isa DimensionMismatch

    expect_pidail_error(() -> kmeans(x; k = 0), Pidail.EINVAL, "def->k is 0")
    expect_pidail_error(() -> kmeans(x; k = 91), Pidail.EINVAL, "def->k is 91")
    expect_pidail_error(() -> dendrogram(c), Pidail.EUNSUPPORTED, "k-means")

    # Progress: called per iteration; `false` stops the work; an exception comes back as itself.
    stages = String[]
    kmeans(x; k = 3, progress = p -> (push!(stages, p.stage); nothing))
    @test !isempty(stages) && all(==("kmeans"), stages)
    expect_pidail_error(() -> kmeans(x; k = 3, progress = p -> false), Pidail.ECANCELLED, "cancelled")
    err = caught(() -> kmeans(x; k = 3, progress = p -> error("stop from the callback")))
    @test err isa ErrorException && err.msg == "stop from the callback"

    a = agglomerative(x; n_clusters = 3)
    @test nclusters(a) == 3
    @test labels(a) == vcat(fill(1, 30), fill(2, 30), fill(3, 30))   # numbered by first point
    z = dendrogram(a)
    @test size(z) == (89, 4) && z[end, 4] == 90
    @test nclusters(cut(a; n_clusters = 2)) == 2
    expect_pidail_error(() -> cut(a), Pidail.EINVAL, "set one of them")
    @test predict(a, x) == labels(a)
    @test length(agglomerative(two_halves(); n_clusters = 2)) == 12
end

@testset "pruning" begin
    ds = two_halves()
    r = prune(ds, HALVES; remove_above_percentile = 50, min_group_size = 1)
    @test length(r) == 12 && nkept(r) == 6 && ngroups(r) == 2
    @test threshold(r) ≈ 2 / 9
    @test keep_mask(r) == vcat(trues(6), falses(6))
    g = group(r, 2)
    @test g.group == 2 && g.size == 6 && g.kept == 0 && g.pruned && g.decision == GROUP_REMOVED
    @test g.score ≈ 4 / 9
    @test group(r, 1).decision == GROUP_KEPT && !group(r, 1).pruned
    @test length(groups(r)) == 2
    @test caught(() -> group(r, 3)) isa BoundsError
    q = quality(r)
    @test (q.true_pos, q.false_pos, q.true_neg, q.false_neg) == (2, 4, 6, 0)
    @test q.recall == 1.0 && q.precision ≈ 1 / 3
    @test ds[keep_mask(r)] isa Dataset

    # pidail 0.1's `percentile` is refused, naming the fields that replaced it.
    err = caught(() -> prune(ds, HALVES; percentile = 50))
    @test err isa ArgumentError
    @test occursin("remove_above_percentile", err.msg) && occursin("keep_percent", err.msg) &&
          occursin("THRESHOLD_OTSU", err.msg)
    err = caught(() -> prune_with_kmeans(ds; prune = (percentile = 70,)))
    @test err isa ArgumentError && occursin("remove_above_percentile", err.msg)
    # Otsu's cut needs no share; the share fields are checked whichever pruner runs.
    @test length(prune(ds, HALVES; threshold = THRESHOLD_OTSU, min_group_size = 1)) == 12
    expect_pidail_error(() -> prune(ds, HALVES; keep_percent = 101.0), Pidail.EINVAL, "keep_percent")

    # Labels are 1-based here: 0 is refused before pidail sees it.
    @test caught(() -> prune(ds, HALVES .- 1)) isa ArgumentError
    expect_pidail_error(() -> prune(ds, HALVES[1:11]), Pidail.ESHAPE, "n is 11 but the dataset holds 12")
    plain = two_halves(with_deviated = false)
    expect_pidail_error(() -> quality(prune(plain, HALVES)), Pidail.EUNSUPPORTED, "no deviated flags")

    # Freeing the dataset before the report that used it is safe.
    ds2 = two_halves()
    r2 = prune(ds2, HALVES; remove_above_percentile = 50, min_group_size = 1)
    close(ds2)
    @test nkept(r2) == 6 && keep_mask(r2) == vcat(trues(6), falses(6))
    @test caught(() -> quality(r2)) isa ClosedHandleError
    close(r2)
    close(r2)
end

@testset "expert, demonstrations and pruning them" begin
    env = Env("CartPole-v1")
    e = expert("CartPole-v1")
    @test observation_dim(e) == 4 && action_space(e) == Discrete(2)
    @test act(e, Float32[0, 0, 0.05, 0]) == 1     # the pole leans right: push right
    @test act(e, Float32[0 0 0.05 0; 0 0 -0.05 0]) == [1, 0]
    r = evaluate(e, env; episodes = 5, seed = 0)
    @test r.episodes == 5 && r.mean_return == 500.0 && r.mean_length == 500.0

    demos = collect_demonstrations(env, e; episodes = 10, seed = 100, demonstrator_id = 2,
                                   noise = (kind = NOISE_EPSILON, epsilon = 0.4, seed = 3))
    @test episode_count(demos) == 10 && all(==(2), demonstrator_ids(demos))
    flags = deviated(demos)
    rate = count(flags) / length(flags)
    @test 0.1 < rate < 1 / 3
    kept, report = prune_with_kmeans(demos; prune = (method = PRUNE_ACTION_FREQUENCY, keep_percent = 0.0))
    q = quality(report)
    removed = 1 - nkept(report) / length(report)
    @test length(kept) == nkept(report)
    @test q.true_pos > 0
    @test q.precision > rate    # better than removing at random ...
    @test q.recall > removed    # ... which would find only `removed` of the deviated steps
    kept2, none = prune_with_kmeans(demos; kmeans = (k = 20, seed = 1), report = false)
    @test none === nothing && length(kept2) < length(demos)
    kept3, report3 = prune_with_agglomerative(demos; agglomerative = (n_clusters = 20,))
    @test length(kept3) == nkept(report3)

    expect_pidail_error(() -> collect_demonstrations(env, e; episodes = -1), Pidail.EINVAL)
    expect_pidail_error(() -> collect_demonstrations(env, e; episodes = 1, noise = (kind = NOISE_GAUSSIAN,)),
                        Pidail.EINVAL, "needs continuous actions")
    clean = collect_demonstrations(Env("CartPole-v1"; max_episode_steps = 200), e; episodes = 2)
    @test length(clean) == 400   # the expert balances to the limit
end

@testset "environments" begin
    env = Env("CartPole-v1"; max_episode_steps = 20)
    @test observation_space(env) isa Box && length(observation_space(env).low) == 4
    @test action_space(env) == Discrete(2) && observation_dim(env) == 4
    expect_pidail_error(() -> step!(env, 0), Pidail.ESTATE, "never reset")
    obs, info = reset!(env; seed = 42)
    @test length(obs) == 4 && isempty(info)
    @test first(reset!(Env("CartPole-v1"); seed = 42)) == obs   # same seed, same state
    state = get_state(env)
    first_step = step!(env, 1)
    set_state!(env, state)
    @test step!(env, 1)[1:4] == first_step[1:4]
    expect_pidail_error(() -> step!(env, 2), Pidail.EINVAL, "action is 2")
    balance = expert("CartPole-v1")
    steps = 1
    done = false
    last_result = first_step
    while !done
        last_result = step!(env, act(balance, last_result[1]))
        steps += 1
        done = last_result[3] || last_result[4]
    end
    @test steps == 20 && last_result[4] && !last_result[3]   # truncated by the time limit
    expect_pidail_error(() -> step!(env, 0), Pidail.ESTATE, "ended after 20 steps")
    image = render(env; width = 60, height = 40)
    @test size(image) == (40, 60, 3) && length(unique(image)) > 2
    expect_pidail_error(() -> render(env; width = 0, height = 40), Pidail.EINVAL, "width x height is 0 x 40")

    lander = Env("LunarLander-v3"; continuous = true)
    @test action_space(lander) isa Box && length(action_space(lander).low) == 2
    reset!(lander; seed = 1)
    o, reward, term, trunc, _ = step!(lander, [0.0, 0.0])
    @test length(o) == 8 && isfinite(reward)
end

@testset "legged robots and their info" begin
    # id => (action size, observation size)
    robots = ["HopperODE-v0" => (3, 11), "Walker2dODE-v0" => (6, 17), "HalfCheetahODE-v0" => (6, 17),
              "AntODE-v0" => (8, 27)]
    for (id, (action_dim, obs_dim)) in robots
        env = Env(id)
        @test action_space(env) == Box(fill(-1.0, action_dim), fill(1.0, action_dim))
        @test observation_dim(env) == obs_dim
        reported_names = info_names(env)
        @test all(name -> name in reported_names, ["x_position", "x_velocity", "reward_forward", "reward_ctrl"])
        obs, _ = reset!(env; seed = 3)
        @test length(obs) == obs_dim
        first_info = info(env)
        @test first_info isa Dict{String,Float64} && Set(keys(first_info)) == Set(reported_names)
        @test first_info["reward_forward"] == 0.0   # a reset reports 0 for the reward terms
        for t in 1:5
            # Deterministic actions in [-1, 1], different in every joint and step.
            a = Float64[sin(1.7t + 0.9j) for j in 1:action_dim]
            o, reward, terminated, truncated, _ = step!(env, a)
            @test length(o) == obs_dim && all(isfinite, o)
            reported = info(env)
            terms = sum(v for (k, v) in reported if startswith(k, "reward_"))
            @test isapprox(reward, terms; atol = 1e-9 * max(1.0, abs(reward)))
            @test reported["x_velocity"] != 0.0
            (terminated || truncated) && break
        end
        close(env)
    end

    # A seed gives the same info.
    a, b = Env("HalfCheetahODE-v0"), Env("HalfCheetahODE-v0")
    reset!(a; seed = 11)
    reset!(b; seed = 11)
    gait = collect(range(-1.0, 1.0; length = 6))
    @test step!(a, gait)[1] == step!(b, gait)[1]
    @test info(a) == info(b)

    ant = Env("AntODE-v0"; include_cfrc_ext_in_observation = true)
    @test observation_dim(ant) == 105
    @test length(first(reset!(ant; seed = 0))) == 105
    step!(ant, zeros(8))
    @test haskey(info(ant), "reward_contact")

    hopper = Env("HopperODE-v0"; terminate_when_unhealthy = false, max_episode_steps = 0)
    reset!(hopper; seed = 0)
    for _ in 1:3
        step!(hopper, ones(3))
    end
    expect_pidail_error(() -> Env("Walker2dODE-v0"; bogus_weight = 1.0), Pidail.ENOTFOUND, "bogus_weight")
    # The cheetah is never unhealthy, so it has no healthy_reward.
    expect_pidail_error(() -> Env("HalfCheetahODE-v0"; healthy_reward = 1.0), Pidail.ENOTFOUND, "healthy_reward")

    # CartPole, LunarLander and host environments report nothing beside the reward.
    cartpole = Env("CartPole-v1")
    @test isempty(info_names(cartpole))
    reset!(cartpole; seed = 0)
    @test info(cartpole) == Dict{String,Float64}()
    step!(cartpole, 0)
    @test isempty(info(cartpole))
    @test isempty(info_names(Env("LunarLander-v3")))
    close(cartpole)
    @test caught(() -> info(cartpole)) isa ClosedHandleError
end

@testset "host environment and host policy" begin
    position = Ref(10)
    corridor = host_env(
        reset = seed -> (position[] = 10; [0.5]),
        step = function (a)
            position[] += a == 1 ? 1 : -1
            p = position[]
            return ([p / 20], p == 0 ? 1.0 : 0.0, p == 0 || p == 20, false)
        end,
        observation_space = Box([0.0], [1.0]), action_space = Discrete(2), max_episode_steps = 100)
    walk_left = host_policy(obs -> 0; observation_dim = 1, action_space = Discrete(2))
    @test act(walk_left, [0.3]) == 0
    r = evaluate(walk_left, corridor; episodes = 3)
    @test r.mean_return == 1.0 && r.mean_length == 10.0
    obs, _ = reset!(corridor; seed = 3)
    @test obs == Float32[0.5]
    o, reward, term, trunc, _ = step!(corridor, 0)
    @test o == Float32[0.45] && reward == 0.0 && !term && !trunc
    @test isempty(info_names(corridor)) && isempty(info(corridor))   # a host env reports no info

    demos = collect_demonstrations(corridor, walk_left; episodes = 50, noise = (kind = NOISE_EPSILON, epsilon = 0.45))
    @test any(deviated(demos)) && !all(deviated(demos))
    kept, report = prune_with_kmeans(demos; kmeans = (k = 19,), prune = (method = PRUNE_ACTION_FREQUENCY, keep_percent = 60.0))
    @test length(kept) < length(demos) && quality(report).true_pos > 0
    clone = train_bc(kept; epochs = 5)
    @test evaluate(clone, corridor; episodes = 5).episodes == 5

    # A callback's exception stops the pidail call and comes back to its caller as itself.
    failing = host_env(reset = seed -> error("reset failed on purpose"), step = a -> ([0.5], 0.0, false, false),
                       observation_space = Box(1), action_space = Discrete(2), max_episode_steps = 5)
    err = caught(() -> reset!(failing))
    @test err isa ErrorException && err.msg == "reset failed on purpose"
    wrong_size = host_env(reset = seed -> [0.5, 0.5], step = a -> ([0.5], 0.0, false, false),
                          observation_space = Box(1), action_space = Discrete(2), max_episode_steps = 5)
    @test caught(() -> reset!(wrong_size)) isa DimensionMismatch
    raising = host_policy(obs -> throw(DomainError(obs[1], "no action here")); observation_dim = 1,
                          action_space = Discrete(2))
    @test caught(() -> evaluate(raising, corridor; episodes = 1)) isa DomainError
    @test caught(() -> act(raising, [0.5])) isa DomainError
    out_of_range = host_policy(obs -> 2; observation_dim = 1, action_space = Discrete(2))
    expect_pidail_error(() -> evaluate(out_of_range, corridor; episodes = 1), Pidail.EINVAL, "wrote action 2")
    expect_pidail_error(() -> save_policy(walk_left, joinpath(tempdir(), "pidail-host.npz")),
                        Pidail.EUNSUPPORTED, "a host's policy lives in the host")
    expect_pidail_error(() -> get_state(corridor), Pidail.EUNSUPPORTED)
    # An environment's observations must match its policy's.
    expect_pidail_error(() -> evaluate(expert("CartPole-v1"), corridor; episodes = 1), Pidail.ESHAPE,
                        "observations of 4 values but the environment's have 1")

    # Closing frees the C object, whose destroy callback releases the Julia closures.
    state = corridor.host
    close(corridor)
    @test state.destroyed && state.reset === nothing
    close(corridor)
    policy_state = walk_left.host
    close(walk_left)
    @test policy_state.destroyed
end

@testset "vector environments" begin
    v = VecEnv("CartPole-v1"; n = 3)
    @test length(v) == 3 && observation_dim(v) == 4 && action_space(v) == Discrete(2)
    obs, _ = reset!(v; seed = 7)
    @test size(obs) == (3, 4)
    for i in 1:3
        single, _ = reset!(Env("CartPole-v1"); seed = 7 + i - 1)
        @test obs[i, :] == single
    end
    o, rw, term, trunc, _ = step!(v, [0, 1, 0])
    @test size(o) == (3, 4) && rw == [1.0, 1.0, 1.0] && !any(term) && !any(trunc)
    @test caught(() -> step!(v, [0, 1])) isa DimensionMismatch
    expect_pidail_error(() -> step!(v, [0, 7, 0]), Pidail.EINVAL, "actions[1 ..]")
    expect_pidail_error(() -> VecEnv("CartPole-v1"; n = 0), Pidail.EINVAL)
    # The copies' spaces come from the vector environment itself.
    lunar = VecEnv("LunarLander-v3"; n = 2, continuous = 1)
    @test action_space(lunar) == action_space(Env("LunarLander-v3"; continuous = 1))
    @test observation_dim(lunar) == 8
    close(lunar)
end

@testset "behavior cloning and evaluation" begin
    env = Env("CartPole-v1")
    demos = collect_demonstrations(env, expert("CartPole-v1"); episodes = 10)
    reports = Ref(0)
    evaluations = Float64[]
    losses = Float64[]
    policy = train_bc(demos; epochs = 6, seed = 5, eval_env = env, eval_episodes = 3, eval_every = 3,
                      progress = function (p)
                          reports[] += 1
                          metrics = Dict(p.metrics)
                          push!(losses, metrics["loss"])
                          haskey(metrics, "eval_return") && push!(evaluations, metrics["eval_return"])
                          return true
                      end)
    @test reports[] == 6 && length(evaluations) == 2
    @test last(losses) < 0.7 && last(evaluations) > 400
    r = evaluate(policy, env; episodes = 20, seed = 1000)
    @test r.episodes == 20 && r.mean_return >= 475
    @test isapprox(r.stderr_return, r.std_return / sqrt(20); atol = 1e-12)
    @test act(policy, Float32[0, 0, 0.05, 0]) == 1
    mktempdir() do dir
        path = joinpath(dir, "bc.npz")
        save_policy(policy, path)
        loaded = load_policy(path)
        states = observations(demos)[1:16, :]
        @test act(loaded, states) == act(policy, states)
    end
    expect_pidail_error(() -> save_policy(expert("CartPole-v1"), joinpath(tempdir(), "pidail-expert.npz")),
                        Pidail.EUNSUPPORTED, "pidail_expert_make")
    expect_pidail_error(() -> evaluate(policy, Env("LunarLander-v3"); episodes = 1), Pidail.ESHAPE,
                        "observations of 4 values")
    expect_pidail_error(() -> evaluate(policy, env; episodes = 0), Pidail.EINVAL)
    expect_pidail_error(() -> train_bc(demos; batch_size = 0), Pidail.EINVAL, "def.batch_size is 0")
    # learning_rate and max_grad_norm live in the def's optimizer part; their keywords reach it.
    expect_pidail_error(() -> train_bc(demos; learning_rate = 0.0), Pidail.EINVAL, "def.optimizer.learning_rate is 0")
    expect_pidail_error(() -> train_bc(demos; max_grad_norm = -1.0), Pidail.EINVAL, "def.optimizer.max_grad_norm is -1")
    expect_pidail_error(() -> train_bc(demos; hidden = (0, 32)), Pidail.EINVAL, "hidden[0] is 0")
    expect_pidail_error(() -> train_bc(demos; epochs = 3, progress = p -> false), Pidail.ECANCELLED)
    @test caught(() -> train_bc(demos; hidden = fill(8, 9))) isa ArgumentError
    @test caught(() -> train_bc(demos; eval_episodes = 3)) isa ArgumentError
    small = train_bc(demos; epochs = 1, hidden = (8,), activation = ACTIVATION_RELU)
    @test observation_dim(small) == 4
end

@testset "tabular learners" begin
    env = Env("CartPole-v1")
    demos = collect_demonstrations(env, expert("CartPole-v1"); episodes = 20)
    states = kmeans(demos; k = 200, n_init = 1, standardize = true)
    table = train_tabular(demos; states = states)
    close(states)   # the policy copied the clustering
    @test evaluate(table, env; episodes = 10, seed = 1000).mean_return > 100
    q_table = train_tabular(demos; env = env, grid_bins = 6, q_steps = 2000, seed = 2)
    @test evaluate(q_table, env; episodes = 2, seed = 1000).episodes == 2
    expect_pidail_error(() -> train_tabular(demos), Pidail.EINVAL, "a clustering of the observations is needed")
    expect_pidail_error(() -> train_tabular(demos; env = env, grid_bins = 4, epsilon = 2.0), Pidail.EINVAL,
                        "def.epsilon is 2")
end

@testset "PPO (tiny budgets)" begin
    env = Env("CartPole-v1")
    eval_env = Env("CartPole-v1")
    seen_eval = Ref(false)
    p = train_ppo(env; total_steps = 256, n_steps = 64, batch_size = 32, n_epochs = 2, policy_network_hidden = (16,),
                  value_network_hidden = (16, 16), value_network_activation = ACTIVATION_RELU, seed = 1, eval_env = eval_env,
                  eval_episodes = 1, eval_every = 128, normalize_observations = true,
                  learning_rate_schedule = SCHEDULE_LINEAR,
                  progress = pr -> (any(m -> first(m) == "eval_return", pr.metrics) && (seen_eval[] = true); nothing))
    @test seen_eval[]
    @test observation_dim(p) == 4 && action_space(p) == Discrete(2)
    v = VecEnv("Pendulum-v1"; n = 2)
    q = train_ppo(v; total_steps = 256, n_steps = 64, batch_size = 32, n_epochs = 1, log_std_init = -0.5)
    @test action_space(q) isa Box
    expect_pidail_error(() -> train_ppo(env; n_steps = 0), Pidail.EINVAL, "def.n_steps is 0")
    expect_pidail_error(() -> train_ppo(env; clip_range = -1.0), Pidail.EINVAL, "def.clip_range is -1")
    expect_pidail_error(() -> train_ppo(env; total_steps = 10, eval_env = env), Pidail.EINVAL,
                        "def.eval.env is the training env")
    expect_pidail_error(() -> train_ppo(env; policy_network_hidden = (16, 0)), Pidail.EINVAL,
                        "def->policy_network.hidden[1] is 0")
    @test caught(() -> train_ppo(env; hidden = (16,))) isa ArgumentError
    @test caught(() -> train_ppo(env; activation = ACTIVATION_RELU)) isa ArgumentError
end

@testset "GAIL (tiny budgets)" begin
    env = Env("CartPole-v1")
    eval_env = Env("CartPole-v1")
    demos = collect_demonstrations(env, expert("CartPole-v1"); episodes = 2, seed = 7)
    seen = Ref(0)
    p = train_gail(env, demos; total_steps = 256, n_steps = 64, batch_size = 32, n_epochs = 2, demo_batch_size = 64,
                   network_hidden = (8,), use_next_obs = true, normalize_input = true, policy_network_hidden = (16,),
                   seed = 1, eval_env = eval_env, eval_episodes = 1, eval_every = 128,
                   progress = pr -> (pr.stage == "gail" && (seen[] += 1); nothing))
    @test seen[] == 4
    @test observation_dim(p) == 4 && action_space(p) == Discrete(2)
    v = VecEnv("CartPole-v1"; n = 2)
    q = train_gail(v, demos; preset = "docs_cartpole", total_steps = 256, n_steps = 64, demo_batch_size = 64,
                   gen_replay_buffer_capacity = 100)
    @test action_space(q) == Discrete(2)
    @test "docs_cartpole" in GAIL_PRESETS
    expect_pidail_error(() -> train_gail(env, demos; demo_batch_size = 0), Pidail.EINVAL, "def.demo_batch_size is 0")
    expect_pidail_error(() -> train_gail(env, demos; preset = "humanoid"), Pidail.ENOTFOUND, "docs_cartpole")
    expect_pidail_error(() -> train_gail(env, demos; n_steps = 0, demo_batch_size = 64), Pidail.EINVAL,
                        "def.ppo.n_steps is 0")
    expect_pidail_error(() -> train_gail(Env("Pendulum-v1"), demos; demo_batch_size = 64), Pidail.ESHAPE,
                        "do not match the env's")
    @test caught(() -> train_gail(env, demos; hidden = (16,))) isa ArgumentError
end

@testset "DQfD and SQIL (tiny budgets)" begin
    env = Env("CartPole-v1")
    eval_env = Env("CartPole-v1")
    demos = collect_demonstrations(env, expert("CartPole-v1"); episodes = 2, seed = 100)
    seen_eval = Ref(false)
    q = train_dqfd(env, demos; total_steps = 500, pretrain_steps = 100, hidden = (32, 32), seed = 1,
                   eval_env = eval_env, eval_episodes = 1, eval_every = 250,
                   progress = p -> (any(m -> first(m) == "eval_return", p.metrics) && (seen_eval[] = true); nothing))
    @test seen_eval[]
    @test observation_dim(q) == 4 && action_space(q) == Discrete(2)
    @test evaluate(q, eval_env; episodes = 2).episodes == 2
    @test train_dqfd(env; total_steps = 300, pretrain_steps = 0, hidden = (16,)) isa Policy
    @test train_sqil(env, demos; total_steps = 300, hidden = (16,)) isa Policy
    v = VecEnv("CartPole-v1"; n = 2)
    @test train_dqfd(v, demos; total_steps = 300, pretrain_steps = 50, hidden = (16,)) isa Policy
    @test train_sqil(v, demos; total_steps = 300, hidden = (16,)) isa Policy
    expect_pidail_error(() -> train_dqfd(env, demos; n_step = 0), Pidail.EINVAL, "def.n_step is 0")
    expect_pidail_error(() -> train_dqfd(env, demos; total_steps = 10, eval_env = env), Pidail.EINVAL,
                        "def.off_policy.eval.env is the training env")
    expect_pidail_error(() -> train_sqil(env, demos; temperature = 0.0), Pidail.EINVAL, "def.temperature is 0")
    # The shared fields live in `off_policy`; their keywords (and 0.1's target_* names) reach them.
    expect_pidail_error(() -> train_dqfd(env, demos; batch_size = 1), Pidail.EINVAL,
                        "def.off_policy.replay.batch_size is 1")
    expect_pidail_error(() -> train_dqfd(env, demos; learning_rate = 0.0), Pidail.EINVAL,
                        "def.off_policy.optimizer.learning_rate is 0")
    expect_pidail_error(() -> train_dqfd(env, demos; target_update = 0), Pidail.EINVAL,
                        "def.off_policy.target.update_every is 0")
    expect_pidail_error(() -> train_sqil(env, demos; update_every = 0), Pidail.EINVAL,
                        "def.off_policy.target.update_every is 0")
    expect_pidail_error(() -> train_sqil(env, demos; total_steps = -1), Pidail.EINVAL,
                        "def.off_policy.schedule.total_steps is -1")
    @test caught(() -> train_dqfd(env, demos; target_update = 10, update_every = 10)) isa ArgumentError
    @test caught(() -> train_dqfd(env, demos; target_steps = 10)) isa ArgumentError
    @test train_sqil(env, demos; total_steps = 200, target_update = 50, target_tau = 0.5, hidden = (16,)) isa Policy
    expect_pidail_error(() -> train_dqfd(Env("LunarLander-v3"; continuous = true)), Pidail.ESHAPE,
                        "need discrete actions")
end

@testset "SAC (tiny budgets)" begin
    env = Env("Pendulum-v1")
    eval_env = Env("Pendulum-v1")
    stages = String[]
    names = Vector{String}[]
    policy = train_sac(env; total_steps = 400, learning_starts = 50, batch_size = 32, hidden = (16, 16), seed = 3,
                       eval_env = eval_env, eval_episodes = 1, eval_every = 200,
                       progress = p -> (push!(stages, p.stage); push!(names, first.(p.metrics)); nothing))
    @test all(==("sac"), stages)
    @test names[1][1:3] == ["loss", "actor_loss", "ent_coef"]
    @test any(n -> length(n) == 4 && n[4] == "eval_return", names)
    @test observation_dim(policy) == 3
    space = action_space(policy)
    @test space isa Box && space.low == Float32[-2] && space.high == Float32[2]
    a = act(policy, Float32[1, 0, 0])
    @test length(a) == 1 && -2 <= a[1] <= 2
    # The same seed trains the same policy.
    again = train_sac(env; total_steps = 400, learning_starts = 50, batch_size = 32, hidden = (16, 16), seed = 3)
    @test act(again, Float32[0.3, 0.9, -1]) == act(policy, Float32[0.3, 0.9, -1])
    v = VecEnv("LunarLander-v3"; n = 2, continuous = true)
    @test train_sac(v; total_steps = 200, batch_size = 32, hidden = (8,)) isa Policy
    expect_pidail_error(() -> train_sac(env; learning_starts = -1), Pidail.EINVAL, "def.learning_starts is -1")
    expect_pidail_error(() -> train_sac(env; gradient_steps = 0), Pidail.EINVAL, "def.gradient_steps is 0")
    expect_pidail_error(() -> train_sac(env; ent_coef = 0.0), Pidail.EINVAL, "def.ent_coef is 0")
    expect_pidail_error(() -> train_sac(env; batch_size = 1), Pidail.EINVAL, "def.off_policy.replay.batch_size is 1")
    expect_pidail_error(() -> train_sac(env; target_tau = 0.0), Pidail.EINVAL, "def.off_policy.target.tau is 0")
    expect_pidail_error(() -> train_sac(env; total_steps = 1000, progress = p -> false), Pidail.ECANCELLED)
    expect_pidail_error(() -> train_sac(Env("CartPole-v1")), Pidail.ESHAPE, "SAC needs box actions")
    @test caught(() -> train_sac(env; temperature = 1.0)) isa ArgumentError   # SQIL's option, not SAC's
end

@testset "continuous SQIL (tiny budgets) and the policy a progress report lends" begin
    env = Env("Pendulum-v1")
    eval_env = Env("Pendulum-v1")
    demonstrator = train_sac(env; total_steps = 1000, hidden = (32,), seed = 0)
    demos = collect_demonstrations(env, demonstrator; episodes = 2)
    small = (total_steps = 800, learning_starts = 200, batch_size = 64, hidden = (32, 32), seed = 3)
    stages = String[]
    policy = train_sqil_sac(env, demos; small..., progress = p -> (push!(stages, p.stage); nothing))
    @test !isempty(stages) && all(==("sqil_sac"), stages)
    @test observation_dim(policy) == 3
    space = action_space(policy)
    @test space isa Box && space.low == Float32[-2] && space.high == Float32[2]
    # The same seed trains the same policy; another demo_fraction another.
    again = train_sqil_sac(env, demos; small...)
    other = train_sqil_sac(env, demos; small..., demo_fraction = 0.25)
    states = Float32[0.3 0.9 -1; 1 0 0; -0.5 0.5 2]
    @test act(again, states) == act(policy, states)
    @test act(other, states) != act(policy, states)
    @test all(a -> -2 <= a <= 2, act(policy, states))
    v = VecEnv("Pendulum-v1"; n = 2)
    @test train_sqil_sac(v, demos; total_steps = 200, batch_size = 32, hidden = (8,)) isa Policy
    for fraction in (0.0, 1.0, NaN)
        expect_pidail_error(() -> train_sqil_sac(env, demos; demo_fraction = fraction), Pidail.EINVAL,
                            "def.demo_fraction is")
    end
    # The sac part's fields are keywords by their own names; the library names them by their path.
    expect_pidail_error(() -> train_sqil_sac(env, demos; learning_starts = -1), Pidail.EINVAL,
                        "def.sac.learning_starts is -1")
    expect_pidail_error(() -> train_sqil_sac(env, demos; batch_size = 1), Pidail.EINVAL,
                        "def.sac.off_policy.replay.batch_size is 1")
    expect_pidail_error(() -> train_sqil_sac(env, demos; target_tau = 0.0), Pidail.EINVAL,
                        "def.sac.off_policy.target.tau is 0")
    expect_pidail_error(() -> train_sqil_sac(Env("CartPole-v1"), demos), Pidail.ESHAPE)
    expect_pidail_error(() -> train_sqil_sac(env, demos; small..., progress = p -> false), Pidail.ECANCELLED)
    @test caught(() -> train_sqil_sac(env, demos; temperature = 1.0)) isa ArgumentError   # discrete SQIL's

    # A learner's report with "eval_return" lends the policy just evaluated; kept, it outlives the call.
    kept = Tuple{Int,Policy}[]
    lent_elsewhere = Ref(0)
    last_policy = train_sqil_sac(env, demos; small..., eval_env = eval_env, eval_episodes = 1, eval_every = 400,
                                 progress = function (p)
                                     if any(m -> first(m) == "eval_return", p.metrics)
                                         p.policy isa Policy && push!(kept, (Int(p.done), p.policy))
                                     elseif p.policy !== nothing
                                         lent_elsewhere[] += 1
                                     end
                                     return nothing
                                 end)
    GC.gc()
    @test first.(kept) == [400, 800]
    @test lent_elsewhere[] == 0
    for (_, p) in kept
        @test all(a -> -2 <= a <= 2, act(p, states))
    end
    @test act(kept[end][2], states) == act(last_policy, states)
    close(last_policy)   # the kept handle is a second one on the same policy
    @test size(act(kept[end][2], states)) == (3, 1)
    @test evaluate(kept[1][2], eval_env; episodes = 1).episodes == 1
    mktempdir() do dir
        path = joinpath(dir, "checkpoint.npz")
        save_policy(kept[1][2], path)
        @test act(load_policy(path), states) == act(kept[1][2], states)
    end
    @test Progress("sqil_sac", 1, 2, Pair{String,Float64}[]).policy === nothing
end

@testset "experiments" begin
    expect_pidail_error(() -> check_experiment("{\"pruners\": [{\"horizon\": 0}]}"; source = "bad.json"),
                        Pidail.EINVAL, "config.pruners[0].horizon is 0")
    expect_pidail_error(() -> check_experiment("{\"learner\": {\"kind\": \"ppo\"}}"), Pidail.EINVAL,
                        "config.learner.kind is \"ppo\"")
    config = """{"demonstrators": [{"episodes": 3, "noise": {"kind": "epsilon", "epsilon": 0.3}}],
                 "clusterers": [{"kind": "kmeans", "k": 10}],
                 "pruners": [{"method": "group_dispersion"}, {"method": "action_value", "keep_percent": 50}],
                 "learner": {"kind": "bc", "epochs": 1}, "seeds": 2,
                 "evaluation": {"episodes": 1, "final_episodes": 2}}"""
    @test check_experiment(config; source = "small.json") === nothing
    expect_pidail_error(() -> check_experiment("{\"pruners\": [{\"percentile\": 50}]}"), Pidail.EINVAL,
                        "config.pruners[0].percentile", "remove_above_percentile", "keep_percent")
    mktempdir() do dir
        runs = Int[]
        progress = function (p)
            p.stage == "experiment" && push!(runs, p.done)
            return true
        end
        @test run_experiment(config, dir; source = "small.json", progress = progress) == dir
        @test last(runs) == 6   # 2 seeds x (the baseline + 2 pruners)
        @test countlines(joinpath(dir, "runs.csv")) == 7
        for file in ("config.json", "runs.csv", "curves.csv", "results.json", "summary.md")
            @test isfile(joinpath(dir, file))
        end
        stop_after_two = p -> !(p.stage == "experiment" && p.done >= 2)
        expect_pidail_error(() -> run_experiment(config, dir; progress = stop_after_two), Pidail.ECANCELLED,
                            "after 2 of 6 runs")
        @test countlines(joinpath(dir, "runs.csv")) == 3
    end
end

end # Pidail.jl
