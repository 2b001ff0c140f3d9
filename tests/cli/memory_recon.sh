# Recon's peak memory (docs/recon.md §6, docs/reliability.md "Memory tests"): the default run
# (multilayer) on the whole 250-frame boiling pot, the program end to end, peaks at no more than
# 2x the patch it writes (its size on disk, `du -sb`: docs/recon.md's measure). Release only:
# under ASan the shadow memory (1/8 of every byte), the redzones and the quarantine of freed
# blocks inflate the RSS by a factor that is not the program's, so in the sanitized build this
# test reports CTest's skip code (77), the one documented skip of the suite.
. "$(dirname "$0")/lib.bash"
if sanitized_build; then
  echo "not run: the sanitized build's RSS is not the program's (ASan shadow memory); runs in the Release build"
  exit 77
fi
video="$SHARED_DATA/video/boiling_pot_352x288.avi"
need_data "$video"

if peak_rss_kb "$T/rss" -- "$WATERCAST" --quiet recon "$video" -o "$T/bp250" 2>"$T/err"; then
  ok "recon of the 250-frame pot"
else
  bad "recon failed: $(cat "$T/err")"
  finish
fi
frames=$(ls "$T/bp250" | grep -c '^frame\.[0-9]*\.exr$')
[ "$frames" = 250 ] && ok "250 frames written" || bad "$frames frames written, expected 250"
rss=$(cat "$T/rss")
bytes=$(du -sb "$T/bp250" | cut -f1)
ratio=$(awk -v r="$rss" -v b="$bytes" 'BEGIN { printf "%.2f", r * 1024 / b }')
if awk -v r="$rss" -v b="$bytes" 'BEGIN { exit !(r * 1024 <= 2 * b) }'; then
  ok "peak RSS $rss KiB, patch $bytes B on disk: ${ratio}x <= 2x"
else
  bad "peak RSS $rss KiB is ${ratio}x the patch ($bytes B), more than 2x"
fi
finish
