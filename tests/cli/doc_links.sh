#!/usr/bin/env bash
# Every relative link of the user documentation resolves: README.md, docs/*.md and, when it
# exists, reports/README.md. A link [text](path) or ![alt](path) must name an existing file or
# folder, relative to the page; a fragment (#heading) must name a heading of the page it points
# to (GitHub's anchors: lower case, punctuation dropped, spaces as dashes). Web links
# (http, https, mailto) are not followed. Links inside code spans and fenced code are ignored.
# Args: dem2d (unused), source dir.
set -u
src="$2"
cd "$src" || { echo "FAIL: no source dir $src"; exit 1; }
pages=(README.md docs/*.md)
[ -f reports/README.md ] && pages+=(reports/README.md)

# The anchors of a markdown page, one per line.
anchors() {
  awk '/^```/{f = !f; next} !f && /^#+ /' "$1" |
    sed -E 's/^#+ +//; s/ +#*$//' | tr '[:upper:]' '[:lower:]' |
    sed -E 's/[^a-z0-9 _-]//g; s/ /-/g'
}

fail=0; checked=0
for page in "${pages[@]}"; do
  [ -f "$page" ] || { echo "FAIL: $page is missing"; fail=$((fail + 1)); continue; }
  dir=$(dirname "$page")
  # line number and target of every link outside code
  links=$(awk '/^```/{f = !f; next} !f {print NR "\t" $0}' "$page" | sed -E 's/`[^`]*`//g' |
          grep -oE '^[0-9]+|\]\([^) ]+' | awk '/^[0-9]+$/{n = $0; next} {print n "\t" substr($0, 3)}')
  while IFS=$'\t' read -r line target; do
    [ -n "$target" ] || continue
    case "$target" in http://*|https://*|mailto:*) continue ;; esac
    target=${target#<}; target=${target%>}
    path=${target%%#*}
    frag=""; [ "$path" != "$target" ] && frag=${target#*#}
    if [ -z "$path" ]; then file="$page"; else file="$dir/$path"; fi
    checked=$((checked + 1))
    if [ ! -e "$file" ]; then
      echo "FAIL: $page:$line: link to '$target': $file does not exist"; fail=$((fail + 1)); continue
    fi
    if [ -n "$frag" ] && [ -f "$file" ] && ! anchors "$file" | grep -qxF -- "$frag"; then
      echo "FAIL: $page:$line: link to '$target': no heading '#$frag' in $file"; fail=$((fail + 1))
    fi
  done <<< "$links"
done
if [ "$fail" -ne 0 ]; then echo "$fail broken link(s) of $checked"; exit 1; fi
echo "ok   $checked relative links in ${#pages[@]} pages resolve"
exit 0
