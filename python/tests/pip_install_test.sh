#!/usr/bin/env bash
# `pip install ./python` into a fresh venv (Debian's packages only, no index), then gaitsweep imported from
# outside the source tree: its run equals the build tree's, evaluate and Env work. Usage:
#   pip_install_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
source_dir=$1 build_dir=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/v"
GAITSWEEP_BUILD_DIR="$build_dir" "$work/v/bin/pip" install -q --no-build-isolation --no-index "$source_dir/python"
cd "$work"
installed=$("$work/v/bin/python" -c "
import gaitsweep
assert gaitsweep.__file__.startswith('$work/v/'), gaitsweep.__file__
obs, info = gaitsweep.Env(seed=1).reset(seed=2)
assert obs.shape == (37,) and info == {}
assert gaitsweep.evaluate([{'g_c': 0.05}], duration=0.3)[0]['runs'] == 1
print(repr(gaitsweep.run('trot', duration=0.5, seed=3)['v_base']))")
built=$(PYTHONPATH="$build_dir/python" "$python" -c "
import gaitsweep
print(repr(gaitsweep.run('trot', duration=0.5, seed=3)['v_base']))")
if [ "$installed" != "$built" ]; then
  echo "the installed module's run gives v_base $installed, the build tree's $built" >&2
  exit 1
fi
echo "pip install ./python: installed and importable outside the source tree (v_base $installed)"
