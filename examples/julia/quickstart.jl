# quickstart: the whole method from Julia, in one page — examples/c/quickstart.c step for step.
#
#     PIDAIL_LIBRARY=build/release/src/libpidail.so \
#         julia --project=bindings/julia/Pidail.jl examples/julia/quickstart.jl [SEED]
#
# Collects CartPole demonstrations from an indecisive demonstrator (the built-in expert, acting at
# random 80% of the time in half of its state space's regions), prunes them (k-means groups, group
# dispersion), trains behavior cloning on all of them and on what pruning kept, from the same seed,
# and prints both policies' scores over 50 episodes. Same numbers, same table as the C program.

using Pidail
using Printf

const SEED = isempty(ARGS) ? 0 : parse(Int, ARGS[1])

"""Behavior cloning with pidail's defaults from `seed`, scored over 50 episodes from seed 1000."""
function train_and_score(demos::Dataset, env::Env, seed::Integer)
    policy = train_bc(demos; seed = seed)
    result = evaluate(policy, env; episodes = 50, seed = 1000)
    close(policy)
    return result
end

function main(seed::Integer)
    # 1. Demonstrations from an indecisive demonstrator.
    env = Env("CartPole-v1")
    demonstrator = expert("CartPole-v1")
    demos = collect_demonstrations(env, demonstrator; episodes = 20, seed = seed * 1000,
                                   noise = (kind = NOISE_INDECISIVE, epsilon = 0.8, seed = seed))

    # 2. Group similar states and prune the most dispersed groups.
    kept, report = prune_with_kmeans(demos; kmeans = (k = 50, seed = seed, standardize = true),
                                     prune = (method = PRUNE_GROUP_DISPERSION, remove_above_percentile = 80.0))
    q = quality(report, demos)

    # 3. Behavior cloning on both, from the same seed; 4. score both.
    all_data = train_and_score(demos, env, seed)
    pruned = train_and_score(kept, env, seed)

    transitions = length(demos)
    @printf("CartPole-v1, indecisive demonstrator, seed %d\n", seed)
    @printf("  %-10s %12s %22s\n", "data", "transitions", "BC return (50 episodes)")
    @printf("  %-10s %12d %14.1f +- %5.1f\n", "all", transitions, all_data.mean_return, all_data.stderr_return)
    @printf("  %-10s %12d %14.1f +- %5.1f\n", "pruned", nkept(report), pruned.mean_return, pruned.stderr_return)
    @printf("pruning removed %d transitions: precision %.2f, recall %.2f against the deviated steps\n",
            transitions - nkept(report), q.precision, q.recall)

    # Handles are also freed by the garbage collector; closing says when, as the C program frees.
    foreach(close, (report, kept, demos, demonstrator, env))
    return nothing
end

main(SEED)
