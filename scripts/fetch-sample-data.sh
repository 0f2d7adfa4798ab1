#!/usr/bin/env bash
# Extracts the real sample data from Debian's packages into .cache/samples (never committed):
#   cranium/cranium.mhd + cranium.raw  real head CT, 256x256x108 int16 HU (invesalius-examples)
#   mitdb208/208.hea + 208.dat         MIT-BIH record 208, lead MLII, 360 Hz, WFDB format 16
#   mitdb208/208.csv                   the same in mV, one "time_s,mV" row per sample
# Nothing is installed: apt-get download + dpkg-deb -x. Idempotent and quiet when done already.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${CARDIO4D_SAMPLE_DIR:-$root/.cache/samples}
work=$root/.cache/debs
mkdir -p "$out" "$work"

fetch_deb() {  # PACKAGE -> extracted tree in $work/PACKAGE
  local pkg=$1
  [ -d "$work/$pkg" ] && return 0
  (cd "$work" && apt-get download "$pkg" >/dev/null 2>&1) ||
    { apt-get update -qq >/dev/null && (cd "$work" && apt-get download "$pkg" >/dev/null); }
  dpkg-deb -x "$work/${pkg}"_*.deb "$work/$pkg.tmp" && mv "$work/$pkg.tmp" "$work/$pkg"
  rm -f "$work/${pkg}"_*.deb
}

if [ ! -s "$out/cranium/cranium.mhd" ]; then
  fetch_deb invesalius-examples
  tmp=$(mktemp -d)
  tar -xzf "$work/invesalius-examples/usr/share/doc/invesalius-examples/examples/Cranium.inv3" -C "$tmp"
  plist=$(find "$tmp" -name main.plist | head -n1)
  dir=$(dirname "$plist")
  # main.plist: <key>spacing</key><array><real>x</real><real>y</real><real>z</real>, and the
  # matrix shape as (z, y, x) integers.
  spacing=$(tr -d '\r\n\t ' <"$plist" | sed -n 's/.*<key>spacing<\/key><array><real>\([^<]*\)<\/real><real>\([^<]*\)<\/real><real>\([^<]*\)<\/real>.*/\1 \2 \3/p')
  shape=$(tr -d '\r\n\t ' <"$plist" | sed -n 's/.*<key>shape<\/key><array><integer>\([0-9]*\)<\/integer><integer>\([0-9]*\)<\/integer><integer>\([0-9]*\)<\/integer>.*/\3 \2 \1/p')
  [ -n "$spacing" ] && [ -n "$shape" ] || { echo "fetch-sample-data: cannot read $plist" >&2; exit 1; }
  mkdir -p "$out/cranium"
  mv "$dir/matrix.dat" "$out/cranium/cranium.raw"
  cat >"$out/cranium/cranium.mhd" <<MHD
ObjectType = Image
NDims = 3
BinaryData = True
BinaryDataByteOrderMSB = False
ElementSpacing = $spacing
DimSize = $shape
ElementType = MET_SHORT
ElementDataFile = cranium.raw
MHD
  rm -rf "$tmp" "$work/invesalius-examples"
fi

if [ ! -s "$out/mitdb208/208.csv" ]; then
  fetch_deb python3-scipy
  tmp=$(mktemp -d)
  unzip -q -o "$work/python3-scipy/usr/lib/python3/dist-packages/scipy/misc/ecg.dat" -d "$tmp"
  mkdir -p "$out/mitdb208"
  # ecg.npy: a 128-byte header, then uint16 LE raw ADC values; mV = (raw - 1024) / 200. WFDB
  # format 16 stores the same 16-bit values with gain 200 and baseline 1024.
  tail -c +129 "$tmp/ecg.npy" >"$out/mitdb208/208.dat"
  n=$(($(stat -c %s "$out/mitdb208/208.dat") / 2))
  printf '208 1 360 %d\n208.dat 16 200(1024)/mV 11 1024 0 0 0 MLII\n' "$n" >"$out/mitdb208/208.hea"
  { echo "time_s,mV"
    od -An -v -tu2 -w2 "$out/mitdb208/208.dat" |
      awk '{ printf "%.6f,%.3f\n", (NR - 1) / 360.0, ($1 - 1024) / 200.0 }'; } >"$out/mitdb208/208.csv"
  rm -rf "$tmp" "$work/python3-scipy"
fi

# pydicom/: the DICOM test files of python3-pydicom (CT_small.dcm, MR_small*.dcm in several
# transfer syntaxes, truncated and bad-VR files, ...), read by tests/io/test_dicom_real_files.cpp.
if [ ! -s "$out/pydicom/CT_small.dcm" ]; then
  fetch_deb python3-pydicom
  mkdir -p "$out/pydicom"
  cp "$work/python3-pydicom/usr/lib/python3/dist-packages/pydicom/data/test_files/"*.dcm "$out/pydicom/"
  rm -rf "$work/python3-pydicom"
fi
