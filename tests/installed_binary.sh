#!/usr/bin/env bash
# An installed spreadsim works from any folder: `cmake --install` into a fresh prefix, then, from
# an empty folder elsewhere, the binary finds its default job, spring sets and reference tables
# under <prefix>/share/spreadsim, not in the source tree.
# Usage: installed_binary.sh BUILD_DIR
set -euo pipefail
prefix=$(mktemp -d) elsewhere=$(mktemp -d)
trap 'rm -rf "$prefix" "$elsewhere"' EXIT
cmake --install "$1" --prefix "$prefix" >/dev/null
cd "$elsewhere"
"$prefix/bin/spreadsim" run --help | grep -q "$prefix/share/spreadsim/scenarios/spreading_demo/spreading_demo.toml"
"$prefix/bin/spreadsim" run --check >/dev/null
"$prefix/bin/spreadsim" keys study | grep -q '^### `\[\[axis\]\]`'
printf 'id,x,y,z,diameter\n1,5e-5,5e-5,2e-5,4e-5\n' > one.csv
"$prefix/bin/spreadsim" xray simulate one.csv --window-mm 0,0.1,0,0.1 --energy-kev 30 --out images >/dev/null
test -f images/powder.tif
test -f "$prefix/share/spreadsim/data/reference/xray_mass_attenuation.csv"
test -f "$prefix/share/spreadsim/tools/plot_thermo.py"
test -f "$prefix/share/spreadsim/bench/workloads/cohesive-pack/make_particles.py"
# The Python module, where it was built, reads the same data beside it.
for module in "$prefix"/lib/python3*/site-packages/spreadsim*.so; do
  [ -e "$module" ] || continue
  PYTHONPATH=$(dirname "$module") /usr/bin/python3 -c \
    "import spreadsim; assert str(spreadsim.default_scenario()).startswith('$prefix/share/spreadsim'), spreadsim.default_scenario()"
done
echo "installed under $prefix: runs from $elsewhere"
