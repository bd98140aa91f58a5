#!/bin/sh
# Trains the built-in experts (src/demo/experts/) with examples/c/train_expert.c:
# SAC with stable-baselines3's defaults and rl-baselines3-zoo's MuJoCo
# learning_starts of 10,000, seed 0, one BLAS thread, two robots at a time
# (one core each), each stopped at the first evaluation after 28 minutes
# so that it stays within 30.
#
#   scripts/train_experts.sh BUILD_DIR OUT_DIR [ENV_ID ...]
#
# A run's output is OUT_DIR/NAME/log.tsv (one line per evaluation, every
# 25,000 steps: steps, mean return of 10 episodes, wall seconds, file) and
# the policies NAME-STEPS.pidail and NAME.pidail (the final one, scored over
# 100 episodes). A stopped run's steps depend on the machine's speed, so
# docs/experts.md records each one's steps: `--steps=N` instead of
# `--minutes=28` trains the same policy bit for bit on any machine.
set -eu
build=$1
out=$2
shift 2
[ $# -gt 0 ] || set -- HopperODE-v0 Walker2dODE-v0 HalfCheetahODE-v0 AntODE-v0 LunarLander-v3
export OPENBLAS_NUM_THREADS=1
run() {
    id=$1
    name=$(echo "$id" | tr 'A-Z' 'a-z' | sed 's/-v[0-9]*$//')
    extra=""
    # LunarLanderContinuous: rl-zoo's SAC settings where pidail has them
    # (tau 0.01, learning rate 7.3e-4 held constant rather than decayed).
    [ "$id" = LunarLander-v3 ] && extra="--options=continuous=1 --tau=0.01 --learning_rate=7.3e-4"
    mkdir -p "$out/$name"
    # shellcheck disable=SC2086
    "$build/examples/train_expert" "$id" "$out/$name/$name" --seed=0 --minutes=28 $extra \
        >"$out/$name/log.tsv" 2>"$out/$name/err.txt"
}
while [ $# -gt 0 ]; do
    run "$1" &
    if [ $# -gt 1 ]; then run "$2" & shift; fi
    shift
    wait
done
