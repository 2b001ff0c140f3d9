# Issue #3's evidence on real footage: `watercast recon --compare` on every clip in
# $SHARED_DATA/video, cropped to water only. For each clip: recon finishes; every value of
# patch.json and of every frame (`watercast info --check`) is finite; the velocities are not
# trivially zero (mean speed, and the spread of vel.u / vel.v in a middle frame by
# `oiiotool --stats`); and the mean error of eq. 3.46 over the frames orders as the thesis's
# Figure 3.11: multilayer < advection <= basic. The crops and frame ranges are documented in
# docs/recon.md (real-clip table). "advection <= basic" allows the relative slack
# kAdvectionVsBasicSlack of tests/support/tolerances.h (the same figure as the unit tests).
. "$(dirname "$0")/lib.bash"

v="$SHARED_DATA/video"
need_data "$v"
# name | video | frames | flags. ROIs chosen on frame 1 (ffmpeg -i CLIP -vframes 1 x.png):
# - pot: the water inside the rim only (the far inner wall's waterline ends near y = 100, the
#   front rim starts near y = 210 at x = 90..280);
# - river: the bank (grass, moored boats) reaches y = 115; the water below y = 128;
# - lake, flowing: water everywhere; waterfall: the whole fall, eq. 3.9 off (its mean shape is
#   real, method.md).
clips=(
  "pot|$v/boiling_pot_352x288.avi|1-24|--roi 88,104,192,104"
  "river|$v/river_boats_320x240.mp4|1-24|--roi 0,128,320,112"
  "lake|$v/lake_ripples_100x100.mp4|1-40|"
  "flowing|$v/flowing_water_100x100.mp4|1-40|"
  "waterfall|$v/waterfall_128x128.mp4|1-40|--temporal-mean off"
)

adv_slack=$(tolerance kAdvectionVsBasicSlack) || exit 1
need_tool oiiotool "the middle frame's velocity spread is read with oiiotool --stats"

for c in "${clips[@]}"; do
  IFS='|' read -r name video frames flags <<<"$c"
  p="$T/$name"
  start=$(date +%s%N)
  # shellcheck disable=SC2086
  if ! "$WATERCAST" --quiet recon "$video" -o "$p" --frames "$frames" --compare $flags \
    2>"$T/err"; then
    bad "$name: recon failed: $(cat "$T/err")"
    continue
  fi
  ms=$((($(date +%s%N) - start) / 1000000))
  ok "$name: recon --frames $frames $flags --compare in $ms ms"
  no_leftovers "$T"
  if "$WATERCAST" info "$p" --check >"$T/info" 2>&1; then
    ok "$name: $(tail -1 "$T/info")"
  else
    bad "$name: info --check: $(cat "$T/info")"
  fi
  a=${frames%-*} b=${frames#*-}
  n=$((b - a + 1))
  mid=$(printf 'frame.%04d.exr' $((n / 2)))
  # Spread of the middle frame's velocity components (a constant field would be trivial).
  stats=$(oiiotool --stats "$p/$mid" 2>&1 | sed -n 's/^ *Stats \(Avg\|StdDev\|NanCount\|InfCount\): //p' |
    sed 's/ *(float)//' | tr '\n' ' ')
  chans=$(oiiotool --info -v "$p/$mid" 2>&1 | sed -n 's/^ *channel list: //p' | sed 's/ ([a-z]*)//g')
  if python3 - "$p/patch.json" "$name" "$n" "$stats" "$chans" "$adv_slack" <<'EOF'; then
import json, math, sys
path, name, n, stats, chans = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
kAdvTol = float(sys.argv[6])  # kAdvectionVsBasicSlack (tests/support/tolerances.h)
j = json.load(open(path))

def finite(x, where):
    if isinstance(x, dict):
        for k, y in x.items():
            finite(y, f"{where}.{k}")
    elif isinstance(x, list):
        for i, y in enumerate(x):
            finite(y, f"{where}[{i}]")
    elif isinstance(x, float):
        assert math.isfinite(x), f"{where} = {x}"

finite(j, "patch")
m = j["metrics"]
by = m["ed_per_frame_by_method"]
assert j["frames"] == n and all(len(by[k]) == n for k in ("basic", "advection", "multilayer"))
mean = lambda v: sum(v[1:]) / (len(v) - 1)  # frame 1 is the SFS frame itself (ED 0)
b, a, ml = mean(by["basic"]), mean(by["advection"]), mean(by["multilayer"])
sp = m["mean_speed"]
print(f"  {name}: {n} frames, mean ED basic {b:.4f} advection {a:.4f} multilayer {ml:.4f}, "
      f"mean speed {sp:.3f} px/frame")
assert sp > 0.01, f"mean speed {sp} px/frame"
assert stats and chans, "oiiotool gave no statistics of the middle frame"
names = [c.strip() for c in chans.split(",")]
vals = stats.split()
k = len(names)  # four lines of per-channel numbers: Avg, StdDev, NanCount, InfCount
assert len(vals) == 4 * k, (names, vals)
avg, std, nan, inf = vals[:k], vals[k:2 * k], vals[2 * k:3 * k], vals[3 * k:]
assert all(x == "0" for x in nan + inf), "NaN/Inf in the middle frame"
iu, iv = names.index("vel.u"), names.index("vel.v")
print(f"  {name}: middle frame vel.u mean {float(avg[iu]):+.3f} std {float(std[iu]):.3f}, "
      f"vel.v mean {float(avg[iv]):+.3f} std {float(std[iv]):.3f} px/frame")
assert float(std[iu]) > 0.01 and float(std[iv]) > 0.01, "velocity nearly constant"
assert ml < a, f"multilayer {ml} not below advection {a}"
assert a <= b * (1 + kAdvTol), f"advection {a} worse than basic {b}"
EOF
    ok "$name: finite, moving, ED orders as fig. 3.11"
  else
    bad "$name: checks on patch.json / the middle frame"
  fi
done
finish
