#!/bin/bash
# Install OpenFVP into a temporary prefix, build the example plugin against it with
# find_package(OpenFVP), and check that the installed fvpInfo lists the plugin's model.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d /tmp/openfvp-install-XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/OpenFVP/OpenFVPConfig.cmake"
test -f "$work/prefix/include/openfvp/libcore/config/Parameters.hpp"
test -x "$work/prefix/bin/fvpInfo"

cmake -S "$source_dir/tests/install/plugin" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/plugin" > "$work/build.log"
plugin="$work/plugin/libparticleCount.so"
test -f "$plugin"

out=$("$work/prefix/bin/fvpInfo" --lib "$plugin" functionObject particleCount)
echo "$out"
echo "$out" | grep -q "number of particles of each type (plugin example)"
echo "$out" | grep -q "maxType"
echo "$out" | grep -q "plugin $plugin"
echo "install test: OK"
