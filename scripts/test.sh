#!/usr/bin/env bash
# Install whichone and everything its tests need into .venv, then run every check:
# ruff, mypy and the whole pytest suite (real llama.cpp server tests included).
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q -e '.[dev,plot]'
bash scripts/install-local-model.sh .venv/bin/python
# Graphviz renders trees as images; optional (its test skips without it), so best effort.
if ! command -v dot >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    (apt-get update -qq && apt-get install -y -qq graphviz) >/dev/null 2>&1 \
        || echo "note: could not install graphviz; the SVG rendering test will be skipped"
fi
.venv/bin/ruff check src tests benchmarks
.venv/bin/mypy
.venv/bin/pytest "$@"
