#!/usr/bin/env bash
# Run the whole test suite (doctests and docs included), setting up first if needed.
# It runs on every core (pytest-xdist, -n auto; an idle worker takes tests queued for a busy one,
# --dist worksteal); extra arguments go to pytest
# (e.g. `-m "not slow"` for the quick part only, `-n 0` for one process).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
cd "$root"
exec .venv/bin/python -m pytest -n auto --dist worksteal "$@"
