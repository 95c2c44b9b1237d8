#!/usr/bin/env bash
# Writes scenes/dual_arm/free.partition.json, the scene's reference velocity partition for the
# human-likeness index: the virtual demonstrator's free movement (3 operators x 10 executions,
# seed 1), mapped with collision-aware IK branches (colliding samples left out; each execution
# in continuous runs, split where samples are left out or an arm would leave its branch),
# velocity synergies computed run by run, in a k-d partition of cells of at least 1400 samples.
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=build/app/sinergia-cli
SCENE=scenes/dual_arm/scene.yaml
TMP=$(mktemp -d)
$CLI demo record "$SCENE" --task free --operators 3 --executions 10 --seed 1 --out "$TMP/free.rec.csv"
$CLI demo map "$SCENE" "$TMP/free.rec.csv" --collision-aware --drop-colliding --out "$TMP/free.joints.csv"
$CLI synergies velocity "$TMP/free.joints.csv" --min-samples 1400 --out scenes/dual_arm/free.partition.json
rm -rf "$TMP"
