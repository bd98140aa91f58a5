#!/bin/sh
# The imitation targets of docs/results.md: each learner from 25 episodes of
# a robot's built-in expert (examples/c/imitate_expert.c), seeds 0 1 2, one
# BLAS thread. Prints one line per run: the learner's return over 100
# episodes and its share of the expert's on the same episodes.
#
#   scripts/imitation_targets.sh BUILD_DIR [gail_hopper|gail_walker|sqil_cheetah|bc_ant ...]
set -eu
build=$1
shift
[ $# -gt 0 ] || set -- gail_hopper gail_walker sqil_cheetah bc_ant
export OPENBLAS_NUM_THREADS=1
run=$build/examples/imitate_expert
for target in "$@"; do
    for seed in 0 1 2; do
        case $target in
            gail_hopper) "$run" HopperODE-v0 gail --preset=hopper --copies=8 --steps=2000000 --seed="$seed" ;;
            gail_walker) "$run" Walker2dODE-v0 gail --preset=walker2d --copies=8 --steps=2000000 --seed="$seed" ;;
            sqil_cheetah) "$run" HalfCheetahODE-v0 sqil_sac --steps=100000 --seed="$seed" ;;
            bc_ant) "$run" AntODE-v0 bc --steps=50 --seed="$seed" ;;
            *) echo "unknown target $target" >&2; exit 2 ;;
        esac | tail -n 1
    done
done
