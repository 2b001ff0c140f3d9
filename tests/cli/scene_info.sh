# watercast info SCENE.json (apps/verb_info.cpp, docs/scenes.md): on scenes/demo.json from a
# fresh clone, before anything is reconstructed (nothing is: the cache stays empty) and after
# author; and `info PATCH` on the cache entry still prints its one line as before.
. "$(dirname "$0")/lib.bash"
cp -r "$SOURCE_DIR/scenes" "$T/scenes"
export WATERCAST_RECON_CACHE="$T/cache"
s="$T/scenes/demo.json"
has() { grep -qE -- "$2" "$1" && ok "$3: $(grep -E -- "$2" "$1" | head -1 | sed 's/^ *//')" || bad "$3: no line matching '$2' in: $(cat "$1")"; }
"$WATERCAST" info "$s" >"$T/i1" 2>&1 || bad "info before: $(cat "$T/i1")"
[ ! -e "$T/cache" ] && ok "info reconstructs nothing" || bad "info wrote $T/cache"
has "$T/i1" "known once its 2 recon sources are reconstructed; loops" "frames unknown before"
has "$T/i1" "sources.lake: not yet" "lake not yet cached"
has "$T/i1" "sources.flowing: not yet" "flowing not yet cached"
has "$T/i1" "^set pieces \(1\): terrain;" "set pieces"
has "$T/i1" "^objects \(3\): floating duck1; floating duck2; floating duck3;" "objects"
has "$T/i1" "^sky: hdri hdri/forest.exr, strength 1, rotation 180 deg" "sky"
has "$T/i1" "^lights: sun direction \[0.765, -0.551, -0.335\]" "lights"
has "$T/i1" "^render: 1280x720, 16 spp, photoreal, filmic view, exposure -0.7, shutter 0.5" "render settings"
[ "$(wc -l <"$T/i1")" -le 24 ] && ok "one screen ($(wc -l <"$T/i1") lines)" || bad "$(wc -l <"$T/i1") lines"
"$WATERCAST" --quiet author "$s" -o "$T/a" --frames 1 >/dev/null 2>"$T/err" || bad "author: $(cat "$T/err")"
"$WATERCAST" info "$s" >"$T/i2" 2>&1 || bad "info after: $(cat "$T/i2")"
has "$T/i2" "^frames 1-32 \(32\) at 10 fps, 3.2 s; loops" "frames once cached"
has "$T/i2" "sources.lake: cached" "lake cached"
has "$T/i2" "^  surface: strip base, source looped, 160x100 px, 32 frames" "surface with its grid"
has "$T/i2" "^  pond: blend of lake, flowing \(axis x, overlap 40\) -> 160x100, 40 frames" "a source line"
entry=$(find "$T/cache" -maxdepth 1 -name 'lake_ripples*.patch')
"$WATERCAST" info "$entry" >"$T/i3" 2>&1 || bad "info PATCH: $(cat "$T/i3")"
grep -qE "^$entry: 100x100, 40 frames at 10 fps, method multilayer, mean ED [0-9.e-]+, [0-9.]+ s$" "$T/i3" &&
  ok "info PATCH as before: $(cat "$T/i3")" || bad "info PATCH: $(cat "$T/i3")"
expect_error 1 "no-such.json: no such file" -- "$WATERCAST" info "$T/no-such.json"
finish
