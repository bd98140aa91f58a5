#!/bin/sh
# Trains the built-in experts (src/demo/experts/) again, with the exact
# settings and step counts that made them (docs/experts.md): SAC for the
# Hopper and the HalfCheetah, PPO for the Walker2d and the Ant, seed 0, one
# BLAS thread, two runs at a time (one core each). The same seed trains the
# same weights bit for bit on any machine; each run takes at most half an
# hour on one core of this project's 2-vCPU VM.
#
#   scripts/train_experts.sh BUILD_DIR OUT_DIR [hopper walker2d halfcheetah ant lander]
#
# OUT_DIR/NAME/log.tsv has one line per evaluation (steps, mean return of 10
# episodes, wall seconds, checkpoint file) and the final score over 100
# episodes. The expert of each run is named in docs/experts.md (for the PPO
# runs, the checkpoint with the best evaluation).
set -eu
build=$1
out=$2
shift 2
[ $# -gt 0 ] || set -- hopper walker2d halfcheetah ant lander
export OPENBLAS_NUM_THREADS=1
train=$build/examples/train_expert
run() {
    mkdir -p "$out/$1"
    case $1 in
        hopper) set -- "$1" HopperODE-v0 --steps=200000 ;;
        halfcheetah) set -- "$1" HalfCheetahODE-v0 --steps=220000 --eval_every=10000 ;;
        walker2d) set -- "$1" Walker2dODE-v0 --algo=ppo --steps=3000000 --linear_lr=1 --normalize=1 --batch=32 \
            --n_steps=512 --learning_rate=5.05041e-5 --ent_coef=5.85045e-4 --clip_range=0.1 --n_epochs=20 \
            --gae_lambda=0.95 --max_grad_norm=1 --vf_coef=0.871923 --eval_every=250000 ;;
        ant) set -- "$1" AntODE-v0 --algo=ppo --steps=2000896 --normalize=1 --eval_every=250000 ;;
        # SAC on LunarLanderContinuous with rl-zoo's settings where pidail has them (tau 0.01, the
        # learning rate 7.3e-4 held constant rather than decayed); docs/results.md.
        lander) set -- "$1" LunarLander-v3 --options=continuous=1 --steps=190000 --tau=0.01 \
            --learning_rate=7.3e-4 --eval_every=10000 ;;
        *) echo "unknown expert $1 (hopper walker2d halfcheetah ant lander)" >&2; exit 2 ;;
    esac
    name=$1
    id=$2
    shift 2
    "$train" "$id" "$out/$name/$name" --seed=0 "$@" >"$out/$name/log.tsv" 2>"$out/$name/err.txt"
}
while [ $# -gt 0 ]; do
    run "$1" &
    if [ $# -gt 1 ]; then run "$2" & shift; fi
    shift
    wait
done
