#!/usr/bin/env bash
# Build the documentation site; every Sphinx warning is an error, and the
# build reads no inventory from the network and the built site loads
# nothing from it (docs/check_offline.py).
#
#   docs/build.sh            incremental build into docs/_build/html
#   docs/build.sh --clean    remove generated pages and the gallery first
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
if [[ "${1:-}" == "--clean" ]]; then
    rm -rf _build auto_examples gen_modules sg_execution_times.rst
fi
export MPLBACKEND=Agg
python -m sphinx -W --keep-going -b html -j 1 . _build/html
python check_offline.py _build/html --conf conf.py
