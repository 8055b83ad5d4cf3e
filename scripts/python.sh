#!/usr/bin/env bash
# Prints the Python interpreter kicklab's scripts install into and test with: $PYTHON if set; else
# .venv/bin/python, made here (with --system-site-packages) when python3 is externally managed
# (PEP 668, Debian's own Python); else python3.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "${PYTHON:-}" ]; then echo "$PYTHON"; exit 0; fi
if [ -x .venv/bin/python ]; then echo "$(pwd)/.venv/bin/python"; exit 0; fi
if python3 -c 'import sys, sysconfig, os; sys.exit(0 if sys.prefix == sys.base_prefix and os.path.exists(os.path.join(sysconfig.get_path("stdlib"), "EXTERNALLY-MANAGED")) else 1)'; then
  python3 -m venv --system-site-packages .venv >&2
  echo "$(pwd)/.venv/bin/python"
else
  command -v python3
fi
