#!/usr/bin/env bash
# A restart from a bad checkpoint (truncated, a flipped byte, another format version, a case changed
# in its material; none at all) stops with status 2 and a message naming the problem, and leaves
# every file of the run directory as it was.
set -u
muppm=$1; case_file=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
cp "$case_file" "$out/case.yaml"
run="$out/run"
"$muppm" run "$out/case.yaml" --out "$run" --threads 1 --quiet --interrupt-after 30 > /dev/null 2>&1
[ -s "$run/checkpoint.bin" ] || { echo "FAIL: no checkpoint to spoil"; exit 1; }
cp "$run/checkpoint.bin" "$out/good.bin"
size=$(stat -c %s "$out/good.bin")
fingerprint() { (cd "$run" && find . -type f | sort | xargs md5sum); }
expect_refusal() {  # what the message must say; the checkpoint and the case are spoilt already
  local want=$1 before after rc
  before=$(fingerprint)
  "$muppm" run "$out/case.yaml" --restart "$run" --threads 1 --quiet > /dev/null 2> "$out/err"
  rc=$?
  after=$(fingerprint)
  [ $rc -eq 2 ] || { echo "FAIL ($want): exit status $rc, not 2"; cat "$out/err"; exit 1; }
  grep -q -- "$want" "$out/err" || { echo "FAIL: the message does not say '$want':"; cat "$out/err"; exit 1; }
  [ "$before" = "$after" ] || { echo "FAIL ($want): the run directory changed"; exit 1; }
  echo "ok: $(head -c 200 "$out/err")"
  cp "$out/good.bin" "$run/checkpoint.bin"
  cp "$case_file" "$out/case.yaml"
}
head -c $((size / 2)) "$out/good.bin" > "$run/checkpoint.bin"
expect_refusal "is truncated"
/usr/bin/python3 - "$run/checkpoint.bin" "$size" <<'PY'
import sys
path, size = sys.argv[1], int(sys.argv[2])
data = bytearray(open(path, "rb").read())
data[size * 2 // 3] ^= 0x10
open(path, "wb").write(data)
PY
expect_refusal "is corrupt: its checksum does not match"
printf '\x63\x00\x00\x00' | dd of="$run/checkpoint.bin" bs=1 seek=8 conv=notrunc status=none
expect_refusal "has format version 99; this muppm reads version [0-9]"
sed -i 's/youngs_modulus: 5.0e9/youngs_modulus: 6.0e9/' "$out/case.yaml"
expect_refusal "the case changed in a key that sets the state (material.youngs_modulus: 5.0e9 in the checkpoint, 6.0e9 now)"
echo "not a checkpoint" > "$run/checkpoint.bin"
expect_refusal "is not a muppm checkpoint"
rm "$run/checkpoint.bin"
expect_refusal "no checkpoint"
