#!/usr/bin/env bash
# Extracts the real sample data from Debian's packages into .cache/samples (never committed):
#   cranium/cranium.mhd + cranium.raw  real head CT, 256x256x108 int16 HU (invesalius-examples)
#   mitdb208/208.hea + 208.dat         MIT-BIH record 208, lead MLII, 360 Hz, WFDB format 16
#   mitdb208/208.csv                   the same in mV, one "time_s,mV" row per sample
#   nibabel/resampled_anat_moved.nii   float NIfTI with NaN outside the anatomy (python3-nibabel)
# data/samples.json lists each package file with its SHA-256; a mismatch stops the script.
# Nothing is installed: apt-get download + dpkg-deb -x. Idempotent and quiet when done already.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${CARDIO4D_SAMPLE_DIR:-$root/.cache/samples}
work=$root/.cache/debs
manifest=$root/data/samples.json
mkdir -p "$out" "$work"

fetch_deb() {  # PACKAGE -> extracted tree in $work/PACKAGE
  local pkg=$1
  [ -d "$work/$pkg" ] && return 0
  (cd "$work" && apt-get download "$pkg" >/dev/null 2>&1) ||
    { apt-get update -qq >/dev/null && (cd "$work" && apt-get download "$pkg" >/dev/null); }
  dpkg-deb -x "$work/${pkg}"_*.deb "$work/$pkg.tmp" && mv "$work/$pkg.tmp" "$work/$pkg"
  rm -f "$work/${pkg}"_*.deb
}

check_sample() {  # PACKAGE FILE: FILE (inside the package) against its SHA-256 in $manifest
  local pkg=$1 file=$2 want got
  command -v jq >/dev/null ||
    { echo "fetch-sample-data: needs jq to read $manifest (apt-get install jq)" >&2; exit 1; }
  want=$(jq -r --arg p "$pkg" --arg f "$file" \
    '.samples[] | select(.package == $p and .file == $f) | .sha256' "$manifest")
  [ -n "$want" ] || { echo "fetch-sample-data: $manifest lists no $file of $pkg" >&2; exit 1; }
  got=$(sha256sum "$work/$pkg/$file" | cut -d' ' -f1)
  if [ "$got" != "$want" ]; then
    rm -rf "${work:?}/$pkg"
    echo "fetch-sample-data: $pkg: $file has SHA-256 $got, $manifest expects $want" \
      "(another package version? check the data, then update the manifest)" >&2
    exit 1
  fi
}

# Bump when the conversion changes: an older sample is converted again.
cranium_version=2

if [ "$(cat "$out/cranium/conversion" 2>/dev/null)" != "$cranium_version" ]; then
  inv3=usr/share/doc/invesalius-examples/examples/Cranium.inv3
  fetch_deb invesalius-examples
  check_sample invesalius-examples "$inv3"
  tmp=$(mktemp -d)
  tar -xzf "$work/invesalius-examples/$inv3" -C "$tmp"
  plist=$(find "$tmp" -name main.plist | head -n1)
  dir=$(dirname "$plist")
  # main.plist: <key>spacing</key><array><real>x</real><real>y</real><real>z</real>, and the
  # matrix shape as (z, y, x) integers.
  spacing=$(tr -d '\r\n\t ' <"$plist" | sed -n 's/.*<key>spacing<\/key><array><real>\([^<]*\)<\/real><real>\([^<]*\)<\/real><real>\([^<]*\)<\/real>.*/\1 \2 \3/p')
  shape=$(tr -d '\r\n\t ' <"$plist" | sed -n 's/.*<key>shape<\/key><array><integer>\([0-9]*\)<\/integer><integer>\([0-9]*\)<\/integer><integer>\([0-9]*\)<\/integer>.*/\3 \2 \1/p')
  [ -n "$spacing" ] && [ -n "$shape" ] || { echo "fetch-sample-data: cannot read $plist" >&2; exit 1; }
  mkdir -p "$out/cranium"
  rm -f "$out/cranium/conversion"
  # InVesalius stores each slice bottom-up (VTK's row order): row 0 holds the head holder, the
  # last row the face. Reversing the rows of every slice gives DICOM's order, in which this
  # supine head-first axial scan has i -> patient left, j -> posterior, k -> superior: the
  # identity direction in LPS (docs/ORIENTATION.md says how this was verified).
  read -r nx ny nz <<<"$shape"
  perl -e 'my ($row, $rows) = @ARGV; binmode STDIN; binmode STDOUT; local $/ = \($row * $rows);
           while (my $slice = <STDIN>) { print reverse unpack("(a$row)*", $slice) }' \
    $((2 * nx)) "$ny" <"$dir/matrix.dat" >"$out/cranium/cranium.raw"
  cat >"$out/cranium/cranium.mhd" <<MHD
ObjectType = Image
NDims = 3
BinaryData = True
BinaryDataByteOrderMSB = False
TransformMatrix = 1 0 0 0 1 0 0 0 1
Offset = 0 0 0
ElementSpacing = $spacing
DimSize = $shape
ElementType = MET_SHORT
ElementDataFile = cranium.raw
MHD
  echo "$cranium_version" >"$out/cranium/conversion"
  rm -rf "$tmp" "$work/invesalius-examples"
fi

if [ ! -s "$out/mitdb208/208.csv" ]; then
  ecg=usr/lib/python3/dist-packages/scipy/misc/ecg.dat
  fetch_deb python3-scipy
  check_sample python3-scipy "$ecg"
  tmp=$(mktemp -d)
  unzip -q -o "$work/python3-scipy/$ecg" -d "$tmp"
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

if [ ! -s "$out/nibabel/resampled_anat_moved.nii" ]; then
  nan=usr/lib/python3/dist-packages/nibabel/tests/data/resampled_anat_moved.nii
  fetch_deb python3-nibabel
  check_sample python3-nibabel "$nan"
  mkdir -p "$out/nibabel"
  cp "$work/python3-nibabel/$nan" "$out/nibabel/resampled_anat_moved.nii.tmp"
  mv "$out/nibabel/resampled_anat_moved.nii.tmp" "$out/nibabel/resampled_anat_moved.nii"
  rm -rf "$work/python3-nibabel"
fi

# pydicom/: the DICOM test files of python3-pydicom (CT_small.dcm, MR_small*.dcm in several
# transfer syntaxes, truncated and bad-VR files, ...), read by tests/io/test_dicom_real_files.cpp.
if [ ! -s "$out/pydicom/CT_small.dcm" ]; then
  ct=usr/lib/python3/dist-packages/pydicom/data/test_files/CT_small.dcm
  dcm=$(dirname "$ct")
  fetch_deb python3-pydicom
  check_sample python3-pydicom "$ct"
  mkdir -p "$out/pydicom"
  cp "$work/python3-pydicom/$dcm/"*.dcm "$out/pydicom/"
  rm -rf "$work/python3-pydicom"
fi
