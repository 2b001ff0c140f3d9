# Start-up (docs/startup.md): the program loads neither OpenImageIO, OpenCV nor OpenVDB when it
# starts; they live in watercast_media.so and watercast_vdb.so beside it, found through the
# executable's own folder and opened on first use; a missing module is one error line.
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "the JPEG input is made with it"
need_tool ldd "the program's shared libraries are listed with it"
D="$SHARED_DATA/flow/Venus"
V="$SHARED_DATA/video/lake_ripples_100x100.mp4"
need_data "$D/frame10.png"
need_data "$V"
bin=$(dirname "$WATERCAST")

# What the program itself loads at start: none of the heavy libraries.
libs=$(ldd "$WATERCAST")
heavy=$(echo "$libs" | grep -E -o 'lib(OpenImageIO|opencv_[a-z]+|openvdb|gdal|gst[a-z]+|hdf5)[^ ]*' |
  sort -u | tr '\n' ' ')
[ -z "$heavy" ] && ok "watercast links $(echo "$libs" | wc -l) shared libraries, none heavy" ||
  bad "watercast still links: $heavy"
for m in watercast_media.so watercast_vdb.so; do
  [ -f "$bin/$m" ] && ok "$m beside the program" || bad "no $bin/$m"
done
ldd "$bin/watercast_media.so" | grep -q libOpenImageIO && ok "the media module links OpenImageIO" ||
  bad "watercast_media.so does not link OpenImageIO"
# The video module (recon's decoding): FFmpeg's libraries, none of the heavy ones.
vlibs=$(ldd "$bin/watercast_video.so")
echo "$vlibs" | grep -q libavcodec && ! echo "$vlibs" | grep -E -q 'lib(OpenImageIO|opencv_|gdal|gst)' &&
  ok "the video module links libavcodec and none of OpenImageIO, OpenCV, GDAL, GStreamer" ||
  bad "watercast_video.so: $(echo "$vlibs" | grep -E -o 'lib(avcodec|OpenImageIO|opencv_[a-z]+|gdal|gst[a-z]+)[^ ]*' | sort -u | tr '\n' ' ')"

# A copy of the program alone in a folder: --help and PNG flow need no module...
mkdir "$T/alone"
cp "$WATERCAST" "$T/alone/watercast"
"$T/alone/watercast" --help >"$T/help" 2>&1 && grep -q flow "$T/help" && ok "--help without modules" ||
  bad "--help without modules: $(head -3 "$T/help")"
"$T/alone/watercast" --quiet flow "$D/frame10.png" "$D/frame11.png" -o "$T/alone/v.flo" --scales 1 \
  --warps 1 --iterations 20 2>"$T/err" && [ -s "$T/alone/v.flo" ] && ok "flow on PNG frames without modules" ||
  bad "flow without modules: $(cat "$T/err")"
rm -f "$T/alone/v.flo"
# ...a video, a JPEG or a VDB needs one: a single error line naming the module, no output.
oiiotool "$D/frame10.png" -o "$T/frame.jpg"
expect_error 1 "$T/alone/watercast_media.so: cannot load the module" -- \
  "$T/alone/watercast" --quiet recon "$V" -o "$T/patch"
expect_error 1 "needed to read videos" -- "$T/alone/watercast" --quiet recon "$V" -o "$T/patch"
expect_error 1 "watercast_media.so: cannot load the module" -- \
  "$T/alone/watercast" --quiet sfs "$T/frame.jpg" -o "$T/z.exr"
expect_error 1 "/nonexistent/media.so: cannot load the module" -- \
  env WATERCAST_MEDIA_MODULE=/nonexistent/media.so "$WATERCAST" --quiet sfs "$T/frame.jpg" -o "$T/z.exr"
# A file that is not this build's module (no entry symbol) is refused, not called.
cp "$bin/watercast_vdb.so" "$T/alone/watercast_media.so"
expect_error 1 "not this build's module" -- "$T/alone/watercast" --quiet sfs "$T/frame.jpg" -o "$T/z.exr"
rm "$T/alone/watercast_media.so"

# With the module copied beside the copy, the copy finds it through its own folder.
cp "$bin/watercast_media.so" "$T/alone/"
"$T/alone/watercast" --quiet sfs "$T/frame.jpg" -o "$T/alone/z.exr" --iterations 2 2>"$T/err" &&
  [ -s "$T/alone/z.exr" ] && ok "a JPEG read through the module beside a copied program" ||
  bad "sfs of a JPEG with the module beside the copy: $(cat "$T/err")"
finish
