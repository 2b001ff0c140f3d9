# Bad-input matrix, flags: out-of-range, malformed, NaN and infinite values for every verb's
# flags (iterations, light vectors, frame ranges empty, reversed or past the end, a ROI
# outside the frame, flow weights...). Each is one error line naming the flag, exit 2, no
# output.
. "$(dirname "$0")/lib.bash"
need_tools
make_patch "$T/p/good" 24 16 4 10 1 || { bad "make_patch"; finish; }
scene_over good p/good
make_videos

# flag_cases VERB_ARGS... -- then lines "FLAG VALUE" on stdin: each run fails with exit 2
# naming FLAG.
flag_cases() {
  local args=("$@") flag value
  while read -r flag value; do
    [ -n "$flag" ] || continue
    [ "$value" = "''" ] && value=""
    bad_case 2 "$flag" -- wcast "${args[@]}" "$flag" "$value"
  done
  rm -rf "$T/out.exr" "$T/out.flo" "$T/out_patch" "$T/out.png" "$T/out_dir"
}

flag_cases sfs "$IMG1" -o "$T/out.exr" <<'CASES'
--iterations -1
--iterations 0
--iterations 1e999
--iterations nan
--iterations 2.5
--iterations ''
--iterations 100001
--iterations 99999999999999999999
--light 0,0,0
--light 0,0,-0
--light nan,0,1
--light inf,0,1
--light 1,1,1e999
--light 1,0,0
--light 1,2
--light 1,2,3,4
--light ''
CASES

flag_cases flow "$IMG1" "$IMG2" -o "$T/out.flo" <<'CASES'
--alpha -1
--alpha 0
--alpha nan
--alpha inf
--alpha 1e999
--scales 0
--scales -2
--scales 65
--warps 0
--iterations -1
--cold-iterations 0
--epsilon -1
--epsilon nan
--presmoothing -0.5
--presmoothing inf
--method sideways
--interpolation cubic
--gamma 3
--truth ''
CASES
bad_case 2 "--gamma" -- wcast flow "$IMG1" "$IMG2" -o "$T/out.flo" --method nakajima --gamma nan

flag_cases recon "$LAKE" -o "$T/out_patch" <<'CASES'
--frames 0-4
--frames 5-2
--frames ''
--frames -3
--frames 1-99999
--frames 7
--frames 1-nan
--roi 90,90,20,20
--roi 0,0,0,0
--roi -1,0,20,20
--roi 0,0,1e999,20
--roi 0,0,20
--roi 200,200,20,20
--sigma -1
--sigma nan
--sigma inf
--sfs-iterations -1
--sfs-iterations 0
--light 0,0,0
--light nan,0,1
--light 1,1,0
--alpha -1
--alpha nan
--beta -1
--epsilon 0
--max-iterations -1
--max-iterations 0
--base-depth 0
--min-depth -1
--foam-threshold 1.5
--foam-threshold nan
--method sideways
--solver slow
--temporal-mean maybe
--rectify-size 100000,100000
--rectify 1,2,3
CASES
bad_case 2 "--frames" -- wcast recon "$T/v/short.mp4" -o "$T/out_patch" --frames 5-12
bad_case 2 "--frames" -- wcast recon "$T/v/short.mp4" -o "$T/out_patch" --frames 11-12
bad_case 2 "--rectify-size" -- wcast recon "$LAKE" -o "$T/out_patch" \
  --rectify 10,10,90,10,90,90,10,90 --rectify-size 100000,100000
bad_case 2 "--rectify-size" -- wcast recon "$LAKE" -o "$T/out_patch" \
  --rectify 10,10,90,10,90,90,10,90 --rectify-size nan,32
bad_case 2 "--rectify" -- wcast recon "$LAKE" -o "$T/out_patch" \
  --rectify 10,10,90,10,90,90,10,nan --rectify-size 32,32
bad_case 2 "--rectify" -- wcast recon "$LAKE" -o "$T/out_patch" \
  --rectify 10,10,190,10,190,190,10,190 --rectify-size 32,32
bad_case 2 "--foam-mask" -- wcast recon "$LAKE" -o "$T/out_patch" --foam-mask "$IMG1" --frames 1-3

flag_cases view "$T/p/good" -o "$T/out.png" <<'CASES'
--frame 0
--frame -1
--frame 5
--frame 99999999999
--frame nan
--frame 1.5
--frame ''
CASES

flag_cases author "$T/good.json" -o "$T/out_dir" <<'CASES'
--frames 0-2
--frames 3-1
--frames ''
--frames 1-99
--frames 5
--frames abc
--frames 1-1e999
--frames 2-
CASES

# Global flags and unknown ones.
bad_case 2 "--threads" -- wcast --threads -1 info "$T/p/good"
bad_case 2 "--threads" -- wcast --threads nan info "$T/p/good"
bad_case 2 "--bogus" -- wcast info "$T/p/good" --bogus
bad_case 2 "--bogus" -- wcast sfs "$IMG1" -o "$T/out.exr" --bogus 3
bad_case 2 "unknown verb 'dance'" -- wcast dance
finish
