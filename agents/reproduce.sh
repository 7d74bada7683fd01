#!/usr/bin/env bash
# Rebuild everything in agents/: PPO training (sequential; n_envs copies from ppo.yml), the five
# baselines and the PPO evaluation on 30 held-out episodes (seed 0: episode seeds 1e9 … 1e9+29),
# the results table agents/RESULTS.md.  Usage: agents/reproduce.sh [train|baselines|evaluate|table|v1]
# v1: SemiBallast-v1 as in agents/SemiBallast-v1/TRAINING.md: the shipped PPO of protocol 5 (3 seeds, shaped residuals
# on the tuned feedback, rewards against a feedback twin on the same episode) and SAC of protocol 2, 4 copies each; the
# held-out and second-block records; not part of "all")
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=.venv/bin
ENVS=${ENVS:-"SparBallast SparTension SemiBallast SemiTension"}
EPISODES=${EPISODES:-30}
step=${1:-all}
if [[ $step == all || $step == baselines ]]; then
  for e in $ENVS; do
    mkdir -p agents/$e
    for kind in best-fixed passive feedback oracle-static oracle-tracking; do
      [[ -s agents/$e/baseline_$kind.json ]] && continue  # resume: keep finished records
      $BIN/floatenv baseline floatenv/$e-v0 --kind $kind --episodes $EPISODES --seed 0 --json \
        > agents/$e/baseline_$kind.json.part
      mv agents/$e/baseline_$kind.json.part agents/$e/baseline_$kind.json
    done
  done
fi
if [[ $step == all || $step == train ]]; then
  for e in $ENVS; do
    read -r steps envs < <($BIN/python -c "import yaml; c = yaml.safe_load(open('agents/ppo.yml'))['floatenv/$e-v0']; print(c['n_timesteps'], c['n_envs'])")
    seed=0
    [[ $e == SemiBallast ]] && seed=2  # the seed that met the rule declared before its run
    $BIN/floatenv train floatenv/$e-v0 --timesteps "$steps" --n-envs "$envs" --out agents/$e \
      --config agents/ppo.yml --seed $seed --no-progress --checkpoint-every 10000
  done
fi
if [[ $step == all || $step == evaluate ]]; then
  for e in $ENVS; do
    $BIN/floatenv evaluate floatenv/$e-v0 --policy agents/$e/policy.zip --episodes $EPISODES \
      --seed 0 --json > agents/$e/evaluation.json
  done
fi
if [[ $step == v1 ]]; then
  E=floatenv/SemiBallast-v1
  D=agents/SemiBallast-v1
  R=${RUNS:-runs/SemiBallast-v1}
  for seed in 0 1 2; do
    $BIN/floatenv train $E --config $D/ppo_v5.yml --timesteps 150000 --n-envs 4 --threads 1 \
      --seed $seed --out $R/ppo_s$seed --checkpoint-every 50000 --validation-episodes 10 --no-progress
  done
  $BIN/floatenv train $E --config $D/sac_v2.yml --timesteps 120000 --n-envs 4 --threads 1 \
    --seed 0 --out $R/sac_s0 --checkpoint-every 40000 --validation-episodes 10 --no-progress
  $BIN/python -m floatenv.control.runs $R $D   # picks the seed by the declared rule, copies it
  $BIN/floatenv evaluate $E --policy $D/policy.zip --episodes 100 --seed 0 --json > $D/evaluation.json
  $BIN/floatenv evaluate $E --policy $D/sac/policy.zip --episodes 100 --seed 0 --json \
    > $D/evaluation_sac.json
  mkdir -p $D/block2
  $BIN/floatenv evaluate $E --policy $D/policy.zip --episodes 50 --seed 300000000 --json \
    > $D/block2/evaluation.json
  for kind in passive best-fixed feedback oracle-tracking; do
    $BIN/floatenv baseline $E --kind $kind --episodes 100 --seed 0 --json > $D/baseline_$kind.json
  done  # oracle-static: 20 episodes (it optimises every episode: ≈ 5 episodes' cost each)
  $BIN/floatenv baseline $E --kind oracle-static --episodes 20 --seed 0 --json \
    > $D/baseline_oracle-static.json
  for kind in best-fixed feedback oracle-tracking; do
    $BIN/floatenv baseline $E --kind $kind --episodes 50 --seed 300000000 --json \
      > $D/block2/baseline_$kind.json
  done
fi
if [[ $step == all || $step == table ]]; then
  $BIN/python -m floatenv.control.results agents > agents/RESULTS.md
fi
