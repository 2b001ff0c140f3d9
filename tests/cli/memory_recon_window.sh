# Recon's memory is set by the frame size, not the clip length (issue 25, docs/recon_pipeline.md
# "Memory"): the boiling pot at 30 and at 150 frames (--method basic and multilayer, the
# program end to end) peaks within 15 % of each other, and under 260 MB at 352x288 (the whole
# clip held as floats, as before issue 25, grew with the length). Release only, as
# cli.memory_recon (the sanitized build's RSS is not the program's).
. "$(dirname "$0")/lib.bash"
if sanitized_build; then
  echo "not run: the sanitized build's RSS is not the program's (ASan shadow memory); runs in the Release build"
  exit 77
fi
video="$SHARED_DATA/video/boiling_pot_352x288.avi"
need_data "$video"
for m in basic multilayer; do
  for n in 30 150; do
    if peak_rss_kb "$T/rss_${m}_$n" -- "$WATERCAST" --quiet recon "$video" -o "$T/p_${m}_$n" \
      --frames "1-$n" --method "$m" --no-inputs 2>"$T/err"; then
      ok "$m, $n frames: peak RSS $(cat "$T/rss_${m}_$n") KiB"
    else
      bad "$m $n frames: $(cat "$T/err")"
      finish
    fi
    rm -rf "$T/p_${m}_$n"
  done
  a=$(cat "$T/rss_${m}_30") b=$(cat "$T/rss_${m}_150")
  awk -v a="$a" -v b="$b" 'BEGIN { exit !(b <= 1.15 * a && a <= 1.15 * b) }' &&
    ok "$m: 150 frames peak within 15 % of 30 frames ($b vs $a KiB)" ||
    bad "$m: 150 frames peak $b KiB against $a KiB at 30 frames: more than 15 % apart"
  [ "$b" -le 266240 ] && ok "$m: 150 frames under 260 MB" || bad "$m: 150 frames peak $b KiB > 260 MB"
done
finish
