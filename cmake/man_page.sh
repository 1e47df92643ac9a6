#!/bin/sh
# man_page.sh TOOL EXECUTABLE OUT: a section-1 man page from the tool's own
# usage text (TOOL --help), so the page and the tool cannot disagree.
set -eu
tool=$1 exe=$2 out=$3
usage=$("$exe" --help)
synopsis=$(printf '%s\n' "$usage" | sed -n 's/^USAGE: //p' | head -n 1)
{
  printf '.TH %s 1 "" "GraspHTK" "GraspHTK tools"\n' "$(printf '%s' "$tool" | tr '[:lower:]' '[:upper:]')"
  printf '.SH NAME\n%s \\- HTK 3.4.1-compatible tool of GraspHTK\n' "$tool"
  printf '.SH SYNOPSIS\n.B %s\n' "$(printf '%s' "$synopsis" | sed 's/\\/\\\\/g')"
  printf '.SH OPTIONS\nThe options, their arguments and defaults, as the tool prints them:\n.PP\n.nf\n'
  printf '%s\n' "$usage" | sed -e '/^USAGE: /d' -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\\&'/"
  printf '.fi\n.SH SEE ALSO\nThe HTK Book, the reference page of %s; README.md of GraspHTK.\n' "$tool"
} > "$out.tmp"
mv "$out.tmp" "$out"
