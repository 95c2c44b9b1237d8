#!/usr/bin/env bash
# Set-up, build, then the workbench's default job on the bundled dual-arm scene: plan the
# Assembly task's motion from rest, validate the path and export it as CSV (into ./out).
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
echo "run: path written to out/default_plan.json and out/default_plan.csv"
