# watercast recon on every real clip (crops that keep only water, 12 frames): it finishes,
# `watercast info --check` reads every frame back as finite, the velocities move, and the
# error of eq. 3.46 orders as the thesis's Figure 3.11 (multilayer < advection <= basic).
. "$(dirname "$0")/lib.bash"

v="$SHARED_DATA/video"
need_data "$v"
adv_slack=$(tolerance kAdvectionVsBasicSlack) || exit 1
# name | video | extra flags (ROI from looking at the frames; eq. 3.9 off for the waterfall)
clips=(
  "pot|$v/boiling_pot_352x288.avi|--roi 56,72,232,140"
  "river|$v/river_boats_320x240.mp4|--roi 0,128,320,112"
  "lake|$v/lake_ripples_100x100.mp4|"
  "flowing|$v/flowing_water_100x100.mp4|"
  "waterfall|$v/waterfall_128x128.mp4|--temporal-mean off"
)

for c in "${clips[@]}"; do
  IFS='|' read -r name video flags <<<"$c"
  p="$T/$name"
  # shellcheck disable=SC2086
  if ! "$WATERCAST" --quiet recon "$video" -o "$p" --frames 1-12 --compare $flags \
    2>"$T/err"; then
    bad "$name: recon failed: $(cat "$T/err")"
    continue
  fi
  [ -s "$T/err" ] && bad "$name: recon wrote to stderr with --quiet: $(head -c 300 "$T/err")"
  if "$WATERCAST" info "$p" --check >"$T/info" 2>&1; then
    ok "$name: $(head -1 "$T/info")"
  else
    bad "$name: info --check: $(cat "$T/info")"
  fi
  n=$(ls "$p" | grep -c '^frame\.[0-9]*\.exr$')
  m=$(ls "$p" | grep -c '^input\.[0-9]*\.png$')
  [ "$n" -eq 12 ] && [ "$m" -eq 12 ] && ok "$name: 12 frames and 12 inputs" ||
    bad "$name: $n frames, $m inputs"
  no_leftovers "$T"
  # The ED ordering and the speed, from patch.json.
  if python3 - "$p/patch.json" "$name" "$adv_slack" <<'EOF'; then ok "$name: ED orders as fig. 3.11"; else bad "$name: ED order or speed"; fi
import json, sys
j = json.load(open(sys.argv[1]))
m = j["metrics"]
by = m["ed_per_frame_by_method"]
mean = lambda v: sum(v[1:]) / (len(v) - 1)
b, a, ml = mean(by["basic"]), mean(by["advection"]), mean(by["multilayer"])
print(f"  {sys.argv[2]}: mean ED basic {b:.4f} advection {a:.4f} multilayer {ml:.4f}, "
      f"mean speed {m['mean_speed']:.3f} px/frame")
assert j["method"] == "multilayer" and len(m["ed_per_frame"]) == j["frames"] == 12
slack = float(sys.argv[3])  # kAdvectionVsBasicSlack (tests/support/tolerances.h)
assert ml < a, f"multilayer {ml} not below advection {a}"
assert a <= b * (1 + slack), f"advection {a} worse than basic {b} (slack {slack})"
assert m["mean_speed"] > 1e-3
EOF
done

# The defaults of ../shared/docs/interfaces.md, a rectified run, and a run replacing an existing patch.
p="$T/rect"
"$WATERCAST" --quiet recon "$v/river_boats_320x240.mp4" -o "$p" --frames 1-4 --method basic \
  --rectify 60,130,260,130,319,239,0,239 --rectify-size 160,96 2>"$T/err" &&
  grep -q '"width": 160' "$p/patch.json" && grep -q '"height": 96' "$p/patch.json" &&
  ok "rectified patch is 160x96" || bad "rectify: $(cat "$T/err")"
"$WATERCAST" --quiet recon "$v/lake_ripples_100x100.mp4" -o "$p" --frames 2-4 --method basic \
  2>"$T/err" && grep -q '"frames": 3' "$p/patch.json" && [ ! -e "$p/frame.0004.exr" ] &&
  ok "an existing patch is replaced whole" || bad "replace: $(cat "$T/err")"
"$WATERCAST" recon --help | grep -q -- "--rectify-size" && ok "recon --help" || bad "recon --help"
no_leftovers "$T"
finish
