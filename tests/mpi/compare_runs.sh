#!/usr/bin/env bash
# compare_runs.sh VTU_JOIN A B [NAME...]: whether run directory B holds the files of run directory
# A, byte for byte, but for the files NAME... (e.g. run.log). A snapshot may be one .vtu or a
# distributed run's .pvtu with its pieces in either: the two are compared joined (vtu_join: every
# point's position and fields in point_id order), and fields.pvd with each .pvtu named as the
# .vtu it stands for; a piece that no .pvtu names is a difference. Prints each difference and "N files identical" or "D of N files differ";
# exit 1 on a difference.
set -u
join=$1; a=$2; b=$3; shift 3
skip=("$@")
listed() {  # the run's files, a snapshot as STEM.vtu whatever its form, less the skipped names
  (cd "$1" && find . -type f ! -name '*.tmp*' | sed -e 's|^\./||' | grep -v '\.p[0-9]*\.vtu$' | sed -e 's|\.pvtu$|.vtu|' | sort) |
    while read -r f; do
      keep=1
      for s in "${skip[@]}"; do [ "$(basename "$f")" = "$s" ] && keep=0; done
      [ $keep = 1 ] && echo "$f"
    done
}
snapshot() {  # the file that holds snapshot STEM.vtu in directory $1
  if [ -f "$1/$2" ]; then echo "$1/$2"; else echo "$1/${2%.vtu}.pvtu"; fi
}
orphans() {  # the pieces in directory $1 that no .pvtu there names (a snapshot's files left behind)
  for piece in $(cd "$1" && find fields -name 'step_*.p[0-9]*.vtu' 2>/dev/null | sort); do
    parallel="${piece%%.*}.pvtu"
    grep -qF "Source=\"$(basename "$piece")\"" "$1/$parallel" 2>/dev/null || echo "$piece"
  done
}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; n=0; differ=0
files=$(listed "$a")
if [ "$files" != "$(listed "$b")" ]; then
  echo "FAIL: the file sets differ:"; diff <(echo "$files") <(listed "$b"); fail=1
fi
for d in "$a" "$b"; do
  left=$(orphans "$d")
  [ -z "$left" ] || { echo "FAIL: pieces no .pvtu names in $d: $left"; fail=1; }
done
for f in $files; do
  [ -e "$(snapshot "$b" "$f")" ] || continue
  n=$((n + 1))
  case "$f" in
    fields/step_*.vtu)
      "$join" "$(snapshot "$a" "$f")" "$work/a.vtu" && "$join" "$(snapshot "$b" "$f")" "$work/b.vtu" &&
        cmp -s "$work/a.vtu" "$work/b.vtu" || { echo "FAIL: $f differs"; differ=$((differ + 1)); } ;;
    fields.pvd)
      cmp -s <(sed -e 's|\.pvtu"|.vtu"|' "$a/$f") <(sed -e 's|\.pvtu"|.vtu"|' "$b/$f") || { echo "FAIL: $f differs"; differ=$((differ + 1)); } ;;
    *)
      cmp -s "$a/$f" "$b/$f" || { echo "FAIL: $f differs"; differ=$((differ + 1)); } ;;
  esac
done
if [ $differ != 0 ]; then echo "$differ of $n files differ"; fail=1
elif [ $fail != 0 ]; then echo "$n files identical, the file sets not (above)"
else echo "$n files identical"; fi
exit $fail
