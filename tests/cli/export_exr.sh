# watercast export --to exr (docs/export.md "EXR"): per frame the layered maps.####.exr and
# the plain displacement/velocity EXRs and foam PNG, their channels and types as oiiotool
# --info -v reports them, at export.exr_resolution; --frames; several targets at once.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
need_tool oiiotool "openimageio-tools"
make_real_scene "$T/s" 3

"$WATERCAST" export --help >/dev/null 2>&1 && ok "export --help" || bad "export --help"
"$WATERCAST" --quiet export "$T/s/scene.json" --to exr -o "$T/out" --frames 2-3 >"$T/log" 2>"$T/err" &&
  ok "export --to exr: $(cat "$T/log")" || { bad "export: $(cat "$T/err")"; finish; }
[ ! -s "$T/err" ] && ok "--quiet prints nothing on stderr" || bad "stderr: $(cat "$T/err")"
for f in maps.0002.exr maps.0003.exr displacement.0003.exr velocity.0003.exr maps_foam.0003.png export.json; do
  [ -f "$T/out/$f" ] && ok "$f" || bad "$f missing"
done
[ ! -e "$T/out/maps.0001.exr" ] && ok "frame 1 not exported" || bad "frame 1 exported"

info() { oiiotool --info -v "$1" 2>&1; }
chans() { info "$1" | awk -F': *' '/channel list/ {print $2; exit}'; }
got=$(chans "$T/out/maps.0002.exr")
[ "$got" = "foam (half), height (float), vel.u (float), vel.v (float), vel.w (float)" ] &&
  ok "maps: channels $got" || bad "maps channels: '$got'"
info "$T/out/maps.0002.exr" | grep -q "64 x   40, 5 channel, half/float/float/float/float openexr" &&
  ok "maps: 64 x 40 (export.exr_resolution), foam half, the rest float" || bad "maps: $(info "$T/out/maps.0002.exr" | sed -n 2p)"
got=$(chans "$T/out/displacement.0003.exr")
[ "$got" = "Y" ] && info "$T/out/displacement.0003.exr" | grep -q "64 x   40, 1 channel, float openexr" &&
  ok "displacement: one float channel Y" || bad "displacement: '$got' $(info "$T/out/displacement.0003.exr" | sed -n 2p)"
got=$(chans "$T/out/velocity.0003.exr")
[ "$got" = "R, G, B" ] && info "$T/out/velocity.0003.exr" | grep -q "3 channel, float openexr" &&
  ok "velocity: float R, G, B" || bad "velocity: '$got' $(info "$T/out/velocity.0003.exr" | sed -n 2p)"
info "$T/out/maps_foam.0003.png" | grep -q "64 x   40, 1 channel, uint8 png" &&
  ok "maps_foam: 8-bit grey PNG" || bad "maps_foam: $(info "$T/out/maps_foam.0003.png" | sed -n 2p)"
# The plain files hold the layered file's values.
oiiotool "$T/out/maps.0003.exr" --ch height -o "$T/h.exr" >/dev/null 2>&1
idiff -q "$T/h.exr" "$T/out/displacement.0003.exr" >/dev/null 2>&1 && ok "displacement = maps.height" ||
  bad "displacement differs from maps.height"
oiiotool "$T/out/maps.0003.exr" --ch vel.u,vel.v,vel.w --chnames R,G,B -o "$T/v.exr" >/dev/null 2>&1
idiff -q "$T/v.exr" "$T/out/velocity.0003.exr" >/dev/null 2>&1 && ok "velocity = maps.vel.*" ||
  bad "velocity differs from maps.vel"
# Velocity: the global flow (0.5 px/frame along x at 10 fps... ) makes vel.u's mean positive.
mean_u=$(oiiotool "$T/out/velocity.0003.exr" --printstats 2>&1 | awk '/Stats Avg/ {print $3; exit}')
awk -v m="$mean_u" 'BEGIN {exit !(m > 0)}' && ok "mean vel.u $mean_u > 0 (the global flow along +x)" ||
  bad "mean vel.u $mean_u"

# Several targets at once: the same layout as one, every target's files in the folder itself
# (docs/export.md "Layout"), each file as that target alone writes it, one README.md with a
# section a target.
"$WATERCAST" --quiet export "$T/s/scene.json" --to exr,vdb --to pov -o "$T/multi" --frames 1 >/dev/null 2>"$T/err" &&
  [ -f "$T/multi/maps.0001.exr" ] && [ -f "$T/multi/water.0001.vdb" ] && [ -f "$T/multi/scene.pov" ] &&
  [ -z "$(find "$T/multi" -mindepth 1 -type d)" ] &&
  ok "--to exr,vdb --to pov: every target's files in the folder itself, no subfolder" ||
  bad "several targets: $(cat "$T/err"); $(ls -R "$T/multi" | head)"
for t in exr vdb pov; do
  "$WATERCAST" --quiet export "$T/s/scene.json" --to $t -o "$T/one.$t" --frames 1 >/dev/null 2>"$T/err" || bad "--to $t: $(cat "$T/err")"
  n=0
  for f in "$T/one.$t"/*; do
    b=$(basename "$f")
    case $b in README.md | export.json | *.vdb) continue ;; esac  # vdb: OpenVDB writes a random UUID
    cmp -s "$f" "$T/multi/$b" && n=$((n + 1)) || bad "$t: $b differs in the several-target folder"
  done
  [ $t != vdb ] || [ -f "$T/multi/water.0001.vdb" ] || bad "vdb: water.0001.vdb is missing"
  ok "--to $t alone: its $n files the same bytes in the several-target folder"
done
for h in "## EXR maps" "## OpenVDB" "## POV-Ray" "oiiotool --info -v maps.0001.exr" "vdb_print -l water.0001.vdb" "povray scene.ini -D"; do
  grep -qF "$h" "$T/multi/README.md" && ok "README.md: $h" || bad "README.md lacks '$h'"
done
for t in exr vdb; do
  grep -qF "## " "$T/one.$t/README.md" && ! grep -q "## POV-Ray" "$T/one.$t/README.md" &&
    ok "--to $t: README.md with its own section only" || bad "--to $t README.md: $(cat "$T/one.$t/README.md")"
done
no_leftovers "$T"
finish
