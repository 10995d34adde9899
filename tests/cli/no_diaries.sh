#!/usr/bin/env bash
# The tracked files say what the code does and why, in the present: no development diary
# (numbered sessions, issue numbers, briefs), no pointers to a references.md the repository
# does not contain, no absolute paths of a build machine. Measurement history belongs in
# reports/ (excluded here) and in git. Lists every hit as file:line: text and fails if there is
# one. Args: dem2d (unused), source dir.
set -u
src="$2"
self="tests/cli/no_diaries.sh"
if ! git -C "$src" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "not a git checkout: no tracked files to check"
  exit 0
fi
# case-insensitive extended regular expressions, one per kind of hit
patterns=(
  '\bsessions? #?[0-9]'
  '\bissues? #?[0-9]'
  '\bbrief\b'
  'references\.md'
  '/(work|home|root)/'
)
args=()
for p in "${patterns[@]}"; do args+=(-e "$p"); done

hits=$(cd "$src" && git ls-files -z -- . ":(exclude)reports/" ":(exclude)$self" |
       xargs -0 -r grep -I -n -i -E -H "${args[@]}" -- 2> /dev/null)
if [ -n "$hits" ]; then
  n=$(printf '%s\n' "$hits" | wc -l)
  echo "FAIL: $n line(s) with diary text, issue or session numbers, briefs, references.md or build-machine paths:"
  printf '%s\n' "$hits"
  exit 1
fi
echo "ok   no diary text, issue or session numbers, briefs, references.md or build-machine paths in the tracked files"
exit 0
