#!/usr/bin/env bash
# Rebuild everything in agents/: PPO training (sequential; n_envs copies from ppo.yml), the five
# baselines and the PPO evaluation on 30 held-out episodes (seed 0: episode seeds 1e9 … 1e9+29),
# the results table agents/RESULTS.md.  Usage: agents/reproduce.sh [train|baselines|evaluate|table]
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
if [[ $step == all || $step == table ]]; then
  $BIN/python -m floatenv.control.results agents > agents/RESULTS.md
fi
