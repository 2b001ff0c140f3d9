# The recon source's cache (author/source_recon.h, docs/scenes.md "recon"): a small scene (40x40
# of 12 lake frames) whose first use reconstructs and whose later uses (author, render, info)
# load the same entry: its patch.json keeps its inode and mtime and no run says
# "reconstructed"; --quiet silences the line; an edited option makes a new entry; the video's
# content changing makes the old entry stale (info says so) and the next use replaces it; two
# processes asking at once reconstruct it once; the "cache" key and WATERCAST_RECON_CACHE move
# the folder; a bad key is one error line naming it, with nothing written.
. "$(dirname "$0")/lib.bash"
mkdir -p "$T/s/footage"
cp "$SOURCE_DIR/scenes/footage/lake_ripples_100x100.mp4" "$T/s/footage/clip.mp4"
scene() {  # scene FILE [EXTRA recon keys]
  cat >"$1" <<JSON
{"sources": {"lake": {"op": "recon", "video": "footage/clip.mp4", "roi": [10, 10, 40, 40],
                      "frames": "1-12", "method": "multilayer"${2:-}},
             "looped": {"op": "loop", "input": "lake", "overlap": 3}},
 "surface": {"source": "looped", "base": {"type": "rectangle", "pixel_size": 0.05}}}
JSON
}
scene "$T/s/a.json"
export WATERCAST_RECON_CACHE="$T/cache"
unset WATERCAST_SHOT_CACHE
stamp() { stat -c '%i %Y.%y' "$(find "$T/cache" -maxdepth 2 -name patch.json | head -1)"; }
entries() { find "$T/cache" -maxdepth 1 -name '*.patch' -type d | wc -l; }

"$WATERCAST" info "$T/s/a.json" >"$T/info" 2>&1 && grep -q "sources.lake: not yet" "$T/info" &&
  ok "info before the first use: $(grep 'sources.lake' "$T/info")" || bad "info before: $(cat "$T/info")"
"$WATERCAST" author "$T/s/a.json" -o "$T/a1" 2>"$T/err" >/dev/null || bad "author: $(cat "$T/err")"
grep -q "reconstructed clip.mp4" "$T/err" && ok "first author: $(grep reconstructed "$T/err")" ||
  bad "first author did not say it reconstructed: $(cat "$T/err")"
[ "$(entries)" -eq 1 ] && ok "one entry: $(basename "$(find "$T/cache" -maxdepth 1 -name '*.patch')")" || bad "$(entries) entries"
no_leftovers "$T/cache"
first=$(stamp)
for cmd in "author $T/s/a.json -o $T/a2" "render $T/s/a.json -o $T/r.####.png --frames 1 --resolution 32x18 --spp 1"; do
  # shellcheck disable=SC2086
  "$WATERCAST" $cmd 2>"$T/err" >/dev/null || bad "${cmd%% *}: $(cat "$T/err")"
  if ! grep -q reconstructed "$T/err" && [ "$(stamp)" = "$first" ]; then
    ok "${cmd%% *} loaded the entry (patch.json inode and mtime unchanged: $first)"
  else
    bad "${cmd%% *} reconstructed: $(cat "$T/err"), $(stamp) vs $first"
  fi
done
cmp -s "$T/a1/surface.0003.ply" "$T/a2/surface.0003.ply" && ok "the loaded patch authors the same mesh" ||
  bad "authoring from the loaded entry gave another mesh"
"$WATERCAST" info "$T/s/a.json" >"$T/info" 2>&1 && grep -q "sources.lake: cached" "$T/info" &&
  grep -q "^frames 1-9 (9) at 10 fps" "$T/info" && ok "info once cached: $(grep -E 'sources.lake|^frames' "$T/info" | tr '\n' ' ')" ||
  bad "info once cached: $(cat "$T/info")"

# An edited option: a new key, reconstructed.
scene "$T/s/b.json" ', "sigma": 1.5'
"$WATERCAST" author "$T/s/b.json" -o "$T/b" 2>"$T/err" >/dev/null || bad "author b: $(cat "$T/err")"
grep -q reconstructed "$T/err" && [ "$(entries)" -eq 2 ] && ok "sigma 1.5 reconstructs into a second entry" ||
  bad "an edited option did not reconstruct ($(entries) entries): $(cat "$T/err")"
# --quiet: no line.
rm -rf "$T/cache"
"$WATERCAST" --quiet author "$T/s/a.json" -o "$T/a3" 2>"$T/err" >/dev/null || bad "quiet author: $(cat "$T/err")"
[ ! -s "$T/err" ] && [ "$(entries)" -eq 1 ] && ok "--quiet reconstructs silently" || bad "--quiet: $(cat "$T/err")"

# The video's content changes (same name): the entry is stale, the next use replaces it.
cp "$SOURCE_DIR/scenes/footage/flowing_water_100x100.mp4" "$T/s/footage/clip.mp4"
"$WATERCAST" info "$T/s/a.json" >"$T/info" 2>&1 && grep -q "sources.lake: stale" "$T/info" &&
  ok "info after the video changed: $(grep 'sources.lake' "$T/info")" || bad "info stale: $(cat "$T/info")"
"$WATERCAST" author "$T/s/a.json" -o "$T/a4" 2>"$T/err" >/dev/null || bad "author after change: $(cat "$T/err")"
grep -q reconstructed "$T/err" && [ "$(entries)" -eq 1 ] && ok "a changed video reconstructs and replaces the stale entry" ||
  bad "changed video: $(entries) entries, $(cat "$T/err")"
cmp -s "$T/a1/surface.0003.ply" "$T/a4/surface.0003.ply" && bad "the new video authored the old mesh" ||
  ok "the new video gives another mesh"

# Two processes at once: one reconstructs, the other waits and loads.
rm -rf "$T/cache"
"$WATERCAST" author "$T/s/a.json" -o "$T/p1" 2>"$T/e1" >/dev/null &
p1=$!
"$WATERCAST" author "$T/s/a.json" -o "$T/p2" 2>"$T/e2" >/dev/null &
p2=$!
wait $p1 && wait $p2 && ok "two concurrent authors succeed" || bad "concurrent: $(cat "$T/e1" "$T/e2")"
n=$(cat "$T/e1" "$T/e2" | grep -c "reconstructed")
[ "$n" -eq 1 ] && [ "$(entries)" -eq 1 ] && ok "concurrent: reconstructed once, one entry ($(cat "$T/e1" "$T/e2" | grep -c waiting) waited)" ||
  bad "concurrent: $n reconstructions, $(entries) entries"
"$WATERCAST" info "$(find "$T/cache" -maxdepth 1 -name '*.patch')" --check >"$T/info" 2>&1 &&
  ok "the entry reads whole: $(tail -1 "$T/info")" || bad "entry --check: $(cat "$T/info")"
cmp -s "$T/p1/surface.0002.ply" "$T/p2/surface.0002.ply" && ok "both authored the same mesh" || bad "concurrent meshes differ"
no_leftovers "$T/cache"

# The "cache" key (relative to the scene file) and the variable move the folder.
scene "$T/s/c.json" ', "cache": "my_cache"'
"$WATERCAST" --quiet author "$T/s/c.json" -o "$T/c" 2>"$T/err" >/dev/null || bad "cache key: $(cat "$T/err")"
[ -n "$(find "$T/s/my_cache" -maxdepth 1 -name 'clip-*.patch' 2>/dev/null)" ] && ok "\"cache\": \"my_cache\" puts the entry beside the scene" ||
  bad "no entry in my_cache"
unset WATERCAST_RECON_CACHE
XDG_CACHE_HOME="$T/xdg" "$WATERCAST" --quiet author "$T/s/a.json" -o "$T/x" 2>"$T/err" >/dev/null || bad "xdg: $(cat "$T/err")"
[ -n "$(find "$T/xdg/watercast/recon" -maxdepth 1 -name 'clip-*.patch' 2>/dev/null)" ] &&
  ok "without the variable: \$XDG_CACHE_HOME/watercast/recon" || bad "no entry under XDG_CACHE_HOME"
export WATERCAST_RECON_CACHE="$T/cache"

# Bad keys: one line naming the field, nothing written (a fresh cache folder is removed again).
export WATERCAST_RECON_CACHE="$T/fresh_cache"
scene "$T/s/bad1.json" ', "sigma": 60'
expect_error 1 "sources.lake.sigma: 60 is not in 0..50" -- "$WATERCAST" author "$T/s/bad1.json" -o "$T/bad"
scene "$T/s/bad2.json" ', "roi": [90, 90, 40, 40]'
expect_error 1 "sources.lake.roi" -- "$WATERCAST" author "$T/s/bad2.json" -o "$T/bad"
scene "$T/s/bad3.json" ', "colour": 1'
expect_error 1 "sources.lake.colour: unknown key" -- "$WATERCAST" author "$T/s/bad3.json" -o "$T/bad"
finish
