# scenes/river.json from a fresh clone: author, render and export with no step before them
# (tests/cli/scene_lib.bash).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/scene_lib.bash"
scene_end_to_end river
finish
