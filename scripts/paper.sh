#!/usr/bin/env bash
# The main job: set up the Python package and reproduce the paper's damping schedule (Table 4)
# with its figures: prints our schedule beside the paper's Table 4 and writes table4.txt,
# schedule.json and the PNG figures (Figures 3, 5, 6, the Pareto fronts, schedule heat maps).
# Usage: bash scripts/paper.sh [OUT_DIR]     (default OUT_DIR: out/paper)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
bash scripts/python-env.sh
.venv/bin/semiactive paper --out "$out"
