#!/usr/bin/env bash
# Issue 10's rule: no task or algorithm name is compared outside its own registration files. An
# algorithm says what it uses through engine/algorithms/algorithm_registry.hpp, a task through
# engine/tasks/task_registry.hpp; code that needs to know asks them.
#
# Allowed: the registration files themselves; tests and benchmarks (they measure named
# algorithms and tasks on purpose); view names of `export --view` and `bench --only` sections,
# which are names of views and benchmark sections, not of tasks. Task-name comparisons still in
# the UI until its scene registry lands are listed in ALLOWED_TASK below, each one to go: a new
# one fails this check.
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

tasks='reacher|table-tennis'
ALLOWED_TASK=(
  'ui/studio/scene_panel.cpp:.*const bool reacher = s.config.task == "reacher"'
  'ui/studio/file_actions.cpp:.*config.task == "reacher"'
  'ui/export/figures.cpp:.*r.task == "reacher"'
  'ui/export/figures.cpp:.*r.task == "table-tennis"'
  'ui/export/view_export.cpp:.*name == "reacher"'
  'ui/export/view_export.cpp:.*name == "table-tennis"'
  'app/commands/bench_command.cpp:.*\*only == "reacher"'
  'app/commands/bench_command.cpp:.*\*only == "table-tennis"'
)
hits=$(grep -rnE "[=!]= *\"($tasks)\"|\"($tasks)\" *[=!]=" --include=*.cpp --include=*.hpp engine ui app |
  grep -vE '^engine/tasks/')
for allowed in "${ALLOWED_TASK[@]}"; do hits=$(echo "$hits" | grep -vE "$allowed"); done
if [[ -n "$hits" ]]; then
  echo "task names compared outside their registration (ask the task registry or the task instead):"
  echo "$hits"
  status=1
fi
[[ $status -eq 0 ]] && echo "no algorithm or task name compared outside its registration (${#ALLOWED_TASK[@]} listed task checks left)"
exit $status
