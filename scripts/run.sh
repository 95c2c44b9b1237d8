#!/usr/bin/env bash
# Set-up, build, then the workbench's headless main job on the bundled dual-arm scene:
# plan the Assembly motion from rest (validated, exported as CSV), then reproduce seed 001's
# study in a short configuration (Tables I-IV, Figs. 5-7) into ./out/report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
CLI=build/app/sinergia-cli
SCENE=scenes/dual_arm/scene.yaml
$CLI info "$SCENE"
$CLI plan "$SCENE" --start home --goal assembly_goal --seed 1 --simplify --out out/default_plan.json
$CLI validate "$SCENE" out/default_plan.json
$CLI export out/default_plan.json --format csv --out out/default_plan.csv
$CLI reproduce "$SCENE" --out out/report --runs 3 --time-limit 5
echo "run: path in out/default_plan.{json,csv}; report in out/report/README.md"
