#!/usr/bin/env bash
# Are the Debian packages the tests use installed: WordNet (wordnet-base, for request
# grounding) and Graphviz (the `dot` program, to render trees)? Both are optional at run
# time, so outside CI a missing one is a note and its tests skip. Under CI (CI=true, as CI
# services and .ci/run set it) a missing one is an error: CI must run what it claims.
set -euo pipefail
missing=""
[ -e /usr/share/wordnet/data.noun ] || missing="$missing wordnet-base"
command -v dot >/dev/null 2>&1 || missing="$missing graphviz"
[ -z "$missing" ] && exit 0
case "${CI:-}" in
    true | TRUE | True | 1 | yes)
        echo "error: CI is set, but these are not installed:$missing (apt-get install -y" \
             "--no-install-recommends$missing; scripts/test.sh does it when run as root)" >&2
        exit 1 ;;
esac
echo "note: not installed:$missing; the tests that need them will skip" >&2
