#!/usr/bin/env bash
# The plugin SDK as a new user meets it: install this build to a temporary prefix, scaffold a
# plugin outside the tree with the installed tamarin, build it against the installed package
# with its own CMake project and with plain cc + pkg-config, replay a workspace that uses it,
# then rebuild it (and save one of its shaders) while `tamarin watch` runs and see new images.
# Usage: sdk_end_to_end.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/tamarin_sdk_XXXXXX")
watch_pid=
cleanup() {
    [[ -n $watch_pid ]] && kill "$watch_pid" 2>/dev/null && wait "$watch_pid" 2>/dev/null
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# Nothing from the caller's environment may help the installed tamarin find things.
unset TAMARIN_PLUGIN_PATH TAMARIN_SHADER_PATH
export CCACHE_DISABLE=1

prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "install"; }
for f in bin/tamarin include/tamarin/plugin.h include/tamarin/plugin_helpers.h \
         lib/tamarin/plugins/basic_texture.so share/tamarin/shaders/basic_texture/basic_texture.vert \
         lib/cmake/Tamarin/TamarinConfig.cmake share/pkgconfig/tamarin-plugin.pc; do
    [[ -e $prefix/$f ]] || fail "the install lacks $f"
done
tamarin=$prefix/bin/tamarin

# The installed tamarin uses its installed plugins, wherever the prefix is.
cd "$tmp"
"$tamarin" describe basic_texture >describe.txt
grep -q "path: $prefix/bin/../lib/tamarin/plugins/basic_texture.so\|path: $prefix/lib/tamarin/plugins/basic_texture.so" describe.txt ||
    { cat describe.txt; fail "installed tamarin does not use the installed plugins"; }

# Scaffold, then build with the package.
"$tamarin" new-plugin rim "$tmp/rim" >new.log || { cat new.log; fail "new-plugin"; }
cmake -S rim -B rim/build -DCMAKE_PREFIX_PATH="$prefix" >cmake.log 2>&1 || { cat cmake.log; fail "configure against the package"; }
cmake --build rim/build >>cmake.log 2>&1 || { cat cmake.log; fail "build against the package"; }
[[ -f rim/build/rim.so ]] || fail "no rim/build/rim.so"

# And with plain cc + pkg-config, into the plugin's own folder (its shaders/ is beside it).
export PKG_CONFIG_PATH=$prefix/share/pkgconfig
cflags=$(pkg-config --cflags tamarin-plugin)
cc -std=c99 -Wall -Wextra -Wpedantic -Werror -shared -fPIC -fvisibility=hidden $cflags rim/rim.c -lm -o rim/rim.so ||
    fail "cc + pkg-config build"

"$tamarin" replay rim/workspace --plugin-path rim/build --out out_cmake >replay.log 2>&1 || { cat replay.log; fail "replay (CMake build)"; }
"$tamarin" replay rim/workspace --plugin-path rim --out out_cc >>replay.log 2>&1 || { cat replay.log; fail "replay (cc build)"; }
cmp -s out_cmake/rim/frame_0000.png out_cc/rim/frame_0000.png || fail "the two builds of one source render differently"

# A plugin whose shaders are nowhere: the error lists every folder searched and the variable.
mkdir lonely && cp rim/rim.so lonely/
if "$tamarin" replay rim/workspace --plugin-path lonely --out out_lonely >lonely.log 2>&1; then fail "replay without shaders succeeded"; fi
grep -q "shader 'rim/rim.vert' not found; searched lonely, lonely/shaders, $prefix/share/tamarin/shaders (.*\$TAMARIN_SHADER_PATH" lonely.log ||
    { cat lonely.log; fail "the not-found message does not list the folders and \$TAMARIN_SHADER_PATH"; }

# Rebuild while watch runs: a new default colour in the C source, then a saved shader.
out=$tmp/out_watch
"$tamarin" watch rim/workspace --plugin-path rim/build --out "$out" >watch.log 2>&1 &
watch_pid=$!
frame=$out/rim/frame_0000.png
wait_for_change() {  # $1: the hash to move away from, $2: what changed
    for _ in $(seq 1 300); do
        if [[ -f $frame ]] && [[ $(md5sum <"$frame") != "$1" ]]; then return 0; fi
        kill -0 "$watch_pid" 2>/dev/null || { cat watch.log; fail "watch exited"; }
        sleep 0.1
    done
    cat watch.log; fail "watch did not redraw after $2"
}
wait_for_change "none" "starting"
first=$(md5sum <"$frame")
cmp -s "$frame" out_cmake/rim/frame_0000.png || fail "watch's first image differs from replay's"
sed -i 's/.default_value = {0.8f, 0.3f, 0.1f}/.default_value = {0.1f, 0.8f, 0.2f}/' rim/rim.c
grep -q "0.1f, 0.8f, 0.2f" rim/rim.c || fail "the test's edit of rim.c did not apply"
cmake --build rim/build >>cmake.log 2>&1 || { cat cmake.log; fail "rebuild"; }
wait_for_change "$first" "the plugin was rebuilt"
grep -q "reloaded plugin 'rim'" watch.log || { cat watch.log; fail "watch did not say it reloaded the plugin"; }
second=$(md5sum <"$frame")
# The plugin's own shader, saved in the source folder, is seen through build/shaders.
sed -i 's/float rim = pow/float rim = 0.5 * pow/' rim/shaders/rim/rim.frag
wait_for_change "$second" "the plugin's shader was saved"
echo "PASS: installed, scaffolded, built twice, replayed, reloaded on rebuild and on a shader save"
