#!/usr/bin/env bash
# Issue 10's rule: no task or algorithm name is compared outside its own registration files. An
# algorithm says what it uses through engine/algorithms/algorithm_registry.hpp, a task through
# engine/tasks/task_registry.hpp; code that needs to know asks them.
#
# Allowed: the registration files themselves; tests and benchmarks (they measure named
# algorithms and tasks on purpose); view names of `export --view` and `bench --only` sections,
# which are names of views and benchmark sections, not of tasks. A task's pictures ask the scene
# registries (ui/scenes/scene_registry.hpp, ui/studio/scenes/live_scene.hpp).
set -uo pipefail
cd "$(dirname "$0")/../.."
status=0

algorithms='reps|empowered|more'
allowed_algorithm='^engine/algorithms/(reps_update|empowered_update|more_update|algorithm_registry)\.cpp:'
hits=$(grep -rnE "[=!]= *\"($algorithms)\"|\"($algorithms)\" *[=!]=" --include=*.cpp --include=*.hpp engine ui app |
  grep -vE "$allowed_algorithm" | grep -v '^app/bench/')
if [[ -n "$hits" ]]; then
  echo "algorithm names compared outside their registration (ask find_algorithm(name) instead):"
  echo "$hits"
  status=1
fi

tasks='reacher|table-tennis|puck'
hits=$(grep -rnE "[=!]= *\"($tasks)\"|\"($tasks)\" *[=!]=" --include=*.cpp --include=*.hpp engine ui app |
  grep -vE '^engine/tasks/')
if [[ -n "$hits" ]]; then
  echo "task names compared outside their registration (ask the task registry or the task instead):"
  echo "$hits"
  status=1
fi
# The UI does not even spell a task's name outside the files that register the task's pictures.
hits=$(grep -rnE "\"($tasks)\"" --include=*.cpp --include=*.hpp ui | grep -vE '^ui/(studio/)?scenes/')
if [[ -n "$hits" ]]; then
  echo "task names in the UI outside its scene registries (ui/scenes/, ui/studio/scenes/):"
  echo "$hits"
  status=1
fi
[[ $status -eq 0 ]] && echo "no algorithm or task name compared outside its registration"
exit $status
