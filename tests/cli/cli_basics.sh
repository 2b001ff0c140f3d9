# The command line's conventions (../shared/docs/interfaces.md): --help, exit codes, one-line errors.
. "$(dirname "$0")/lib.bash"

"$WATERCAST" --help >"$T/help" 2>&1 || bad "--help exit $?"
grep -q "info" "$T/help" && ok "--help lists verbs" || bad "--help lists no verbs"
"$WATERCAST" info --help >/dev/null 2>&1 && ok "info --help" || bad "info --help"
expect_error 2 "" -- "$WATERCAST"
expect_error 2 "nosuchverb" -- "$WATERCAST" nosuchverb
expect_error 1 "no-such-patch" -- "$WATERCAST" info "$T/no-such-patch"
mkdir "$T/empty"
expect_error 1 "patch.json" -- "$WATERCAST" info "$T/empty"
mkdir "$T/badjson" && echo '{"format": "watercast-patch", "version": 1, "width": "wide"}' >"$T/badjson/patch.json"
expect_error 1 "width: expected an integer" -- "$WATERCAST" info "$T/badjson"
finish
