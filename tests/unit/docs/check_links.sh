#!/usr/bin/env bash
# Every relative Markdown link in the tree's .md files, and every repository path a README names
# in backticks (components/…, config/…, tools/…, tests/…, idl/…, deploy/…, cmake/…), must exist.
# History and result files (tools/bench/*/results/) may name paths that no longer exist in the
# text they quote, so only their links are checked there.
#
#   tests/unit/docs/check_links.sh SOURCE_DIR
set -euo pipefail
root=${1:?usage: check_links.sh SOURCE_DIR}
cd "$root"
fail=0

# The Markdown files: git's list in a checkout, else every .md outside build and report folders.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  markdown() { git ls-files "$@"; }
  ignored() { git check-ignore -q "$1" || git check-ignore -q "$1/x"; }
else
  markdown() { find . -name '*.md' -not -path './build*' -not -path './report*' -not -path '*/node_modules/*' |
               sed 's|^\./||'; }
  ignored() { [[ $1 == *node_modules* ]]; }
fi
readmes() { markdown 'README.md' '*/README.md' 'components/*.md' 'components/*/*.md' | sort -u |
            grep -E '(^|/)README\.md$|^components/[^/]+/[^/]+\.md$|^components/[^/]+\.md$'; }

# Markdown outside fenced code blocks, one "file:line:text" per line.
prose() {
  awk -v f="$1" '/^```/ { code = !code; next } !code { print f ":" FNR ":" $0 }' "$1"
}

while IFS= read -r md; do
  dir=$(dirname "$md")
  # [text](target): relative targets only (no scheme, not a bare #anchor).
  while IFS= read -r hit; do
    where=${hit%%:::*}
    target=${hit#*:::}
    target=${target%%#*}
    [[ -z $target || $target =~ ^[a-z]+: ]] && continue
    if [[ ! -e "$dir/$target" ]]; then
      echo "$where: link to a missing path: $target"
      fail=1
    fi
  done < <(prose "$md" | grep -o '^[^:]*:[0-9]*:\|\](\([^)[:space:]]*\))' |
           awk '/^[^\]]/ { loc = substr($0, 1, length($0) - 1); next }
                { t = substr($0, 3, length($0) - 3); print loc ":::" t }')
done < <(markdown '*.md' | grep '\.md$')

while IFS= read -r md; do
  while IFS= read -r hit; do
    where=${hit%%:::*}
    path=${hit#*:::}
    [[ $path =~ [\<\>\*\{\}\$…=] ]] && continue   # placeholders and globs
    path=${path%%#*}
    path=${path%/}
    if [[ ! -e $path ]] && ! ignored "$path"; then   # ignored: made by setup (tests/js/node_modules)
      echo "$where: names a missing path: $path"
      fail=1
    fi
  done < <(prose "$md" | sed 's/\[[^]]*\]([^)]*)//g' | grep -o '^[^:]*:[0-9]*:\|`\(components\|config\|tools\|tests\|idl\|deploy\|cmake\)/[^` ]*`' |
           awk '/^[^`]/ { loc = substr($0, 1, length($0) - 1); next }
                { p = substr($0, 2, length($0) - 2); sub(/[.,;:)]+$/, "", p); print loc ":::" p }')
done < <(readmes)

if [[ $fail -ne 0 ]]; then
  echo "check_links: broken links or paths above (fix the text or the path)" >&2
  exit 1
fi
echo "check_links: every link and named path exists"
