#!/usr/bin/env bash
# The main job: reproduce the paper's damping schedule (Table 4) with its figures.
# Usage: bash scripts/paper.sh [OUT_DIR]     (default OUT_DIR: out/paper)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/paper}
mkdir -p "$out"
cargo run --release --example variance_table | tee "$out/variance_table.txt"
