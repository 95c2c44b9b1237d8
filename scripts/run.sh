#!/usr/bin/env bash
# Set-up, build, then the workbench on the bundled dual-arm scene.
# With a display ($DISPLAY or $WAYLAND_DISPLAY): the window opens (build/app/sinergia).
# Without one: the window is rendered on a virtual display (xvfb-run) into out/workbench.png,
# then the headless main job runs: plan the Assembly motion from rest (validated, exported),
# and reproduce seed 001's study in a short configuration into out/report/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
SCENE=scenes/dual_arm/scene.yaml
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec build/app/sinergia "$SCENE"
fi
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"
xvfb-run -a -s "-screen 0 1600x1000x24" build/app/sinergia "$SCENE" --screenshot out/workbench.png
CLI=build/app/sinergia-cli
$CLI info "$SCENE"
$CLI plan "$SCENE" --start home --goal assembly_goal --seed 1 --simplify --out out/default_plan.json
$CLI validate "$SCENE" out/default_plan.json
$CLI export out/default_plan.json --format csv --out out/default_plan.csv
$CLI reproduce "$SCENE" --out out/report --runs 3 --time-limit 5
echo "run: no display, so the window went to out/workbench.png; path in out/default_plan.{json,csv}; report in out/report/README.md"
