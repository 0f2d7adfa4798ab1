#!/usr/bin/python3
"""Small ECG-gated 4D cardiac CT studies written the way three vendors' scanners write them, by
pydicom (python3-pydicom), not by cardio4d's own writer, with the ground truth beside each.

    scripts/make-vendor-dicom.py OUT [--columns N] [--rows N] [--slices N] [--phases N]
                                     [--only siemens,ge,ge-vct,philips]

OUT/<style>/ holds the DICOM files, OUT/<style>/truth.json the phases (percent of R-R, in
order), the R-R interval and the grid (dimensions; spacing, origin and direction in LPS, k
along the slice normal, as DICOM patient coordinates are), OUT/<style>/truth.raw the HU of
every voxel (int16 little endian, x fastest, then y, then k, phase after phase; padding as
-32768). The HU field is analytic (a body ellipse, a beating left ventricle, a z ramp), so the
truth is computed from the formula, not read back.

Styles, after what real scanners write and what other readers key on:
  siemens  one series per phase; the phase only in ScanOptions (0018,0022), multi-valued
           "TP30PC0965\\PULSTART_P0020PC\\PULSEND_P0080PC" (3D Slicer's MultiVolumeImporter keys
           Siemens Somatom cardiac CT on it); unsigned 12-bit stored, intercept -1024; kernel
           B26f; HeartRate; instance numbers from head to feet; positions to 7 decimals. A
           "BestDiast" series, a second reconstruction of one phase with the same tag, sits
           beside the phases.
  ge       GE Revolution: one series, NominalPercentageOfCardiacPhase (0020,9241) on classic CT
           images (MultiVolumeImporter's GE Revolution key); signed pixels, padding outside the
           circular field of view written as PixelPaddingValue US 63536 (-2000 on signed
           pixels); TriggerTime and CardiacNumberOfImages; NominalInterval, HeartRate;
           positions as float32 printed with 6 decimals ("98.099998"); random file names
           without extension, shuffled instance numbers.
  ge-vct   GE LightSpeed VCT: one series per phase, the phase only in the private
           PctRpeakDelay (0045,xx33, creator GEMS_HELIOS_01, CS), ScanOptions "CARD MODE" (no
           TP); TriggerTime without CardiacNumberOfImages.
  philips  Enhanced CT Image Storage: one multi-frame file for the whole study, each frame's
           position in its Plane Position Sequence and its phase in its Cardiac
           Synchronization Sequence (NominalPercentageOfCardiacPhase,
           NominalCardiacTriggerDelayTime, RRIntervalTimeNominal); feet first (row direction
           -x, so the normal points to the feet); frames in acquisition order (phase-major).
"""
import argparse
import json
import math
import os
import random
import struct
import sys
from array import array

import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.sequence import Sequence
from pydicom.uid import ExplicitVRLittleEndian

CT_IMAGE = "1.2.840.10008.5.1.4.1.1.2"
ENHANCED_CT_IMAGE = "1.2.840.10008.5.1.4.1.1.2.1"
PADDING_HU = -32768
ROOT = "1.2.826.0.1.3680043.10.8"  # UIDs of these test files: ROOT.<style>.<n>...


def hu_at(x, y, z, phase_percent, fov):
    """The analytic HU at LPS point (x, y, z) mm in phase phase_percent; None outside the field
    of view (padding). fov: (centre x, centre y, radius, body radius x, body radius y)."""
    cx, cy, radius, bx, by = fov
    if (x - cx) ** 2 + (y - cy) ** 2 > radius ** 2:
        return None
    if ((x - cx) / bx) ** 2 + ((y - cy) / by) ** 2 > 1.0:
        return -1000
    lv = 0.25 * bx * (1.0 - 0.3 * math.sin(math.pi * phase_percent / 100.0) ** 2)
    if (x - cx - 0.2 * bx) ** 2 + (y - cy) ** 2 + (0.3 * (z % 20.0 - 10.0)) ** 2 < lv ** 2:
        return 350
    return 40 + int(round(10 * math.sin(z / 5.0)))


class Grid:
    """A stack of planes: row and column directions, pixel spacing, the normal, slice step."""

    def __init__(self, columns, rows, slices, spacing, step, origin, row, column):
        self.columns, self.rows, self.slices = columns, rows, slices
        self.spacing, self.step, self.origin = spacing, step, origin
        self.row, self.column = row, column
        self.normal = (row[1] * column[2] - row[2] * column[1],
                       row[2] * column[0] - row[0] * column[2],
                       row[0] * column[1] - row[1] * column[0])

    def point(self, i, j, k):
        return tuple(self.origin[a] + i * self.spacing * self.row[a] +
                     j * self.spacing * self.column[a] + k * self.step * self.normal[a]
                     for a in range(3))

    def position(self, k):
        return self.point(0, 0, k)

    def fov(self):
        centre = self.point((self.columns - 1) / 2.0, (self.rows - 1) / 2.0, 0)
        half = min(self.columns, self.rows) * self.spacing / 2.0
        return (centre[0], centre[1], half, 0.8 * half, 0.65 * half)

    def hu(self, i, j, k, percent, padded):
        x, y, z = self.point(i, j, k)
        v = hu_at(x, y, z, percent, self.fov())
        return v if v is not None or padded else -1000

    def truth(self):
        return {"dimensions": [self.columns, self.rows, self.slices],
                "spacing_mm": [self.spacing, self.spacing, self.step],
                "origin_mm": list(self.origin),
                "direction": [[self.row[r], self.column[r], self.normal[r]] for r in range(3)]}


def ds_text(values, fmt):
    return [fmt % v for v in values]


def base_dataset(sop_class, sop_instance, study, frame_of_reference, manufacturer):
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = sop_class
    meta.MediaStorageSOPInstanceUID = sop_instance
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    meta.ImplementationClassUID = ROOT + ".0"
    ds = Dataset()
    ds.file_meta = meta
    ds.is_little_endian, ds.is_implicit_VR = True, False
    ds.SOPClassUID, ds.SOPInstanceUID = sop_class, sop_instance
    ds.Modality, ds.Manufacturer = "CT", manufacturer
    ds.PatientName, ds.PatientID = "Vendor^Style", "VS-1"
    ds.StudyInstanceUID, ds.FrameOfReferenceUID = study, frame_of_reference
    ds.StudyDate, ds.StudyTime, ds.StudyID = "20240101", "120000", "1"
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    return ds


def pixel_bytes(values, signed):
    return array("h" if signed else "H", values).tobytes()


def stored_plane(grid, k, percent, padded, pad_stored, intercept):
    out = []
    for j in range(grid.rows):
        for i in range(grid.columns):
            v = grid.hu(i, j, k, percent, padded)
            out.append(pad_stored if v is None else v - intercept)
    return out


def truth_plane(grid, k, percent, padded):
    return [PADDING_HU if v is None else v
            for v in (grid.hu(i, j, k, percent, padded)
                      for j in range(grid.rows) for i in range(grid.columns))]


def write_truth(folder, grid, percents, rr_ms, padded):
    values = array("h")
    for p in percents:
        for k in range(grid.slices):
            values.extend(truth_plane(grid, k, p, padded))
    if sys.byteorder == "big":
        values.byteswap()
    with open(os.path.join(folder, "truth.raw"), "wb") as f:
        f.write(values.tobytes())
    truth = {"phase_percent": percents, "rr_interval_ms": rr_ms}
    truth.update(grid.truth())
    with open(os.path.join(folder, "truth.json"), "w") as f:
        json.dump(truth, f, indent=1)


def classic_slice(style, grid, k, percent, series, study, for_uid, manufacturer, signed,
                  bits_stored, intercept, position_fmt, padded=False, pad_stored=0):
    sop = "%s.%s.%d.%d" % (ROOT, style, series["number"], k + 1)
    ds = base_dataset(CT_IMAGE, sop, study, for_uid, manufacturer)
    ds.SeriesInstanceUID, ds.SeriesNumber = series["uid"], series["number"]
    ds.SeriesDescription = series["description"]
    ds.ImageType = ["ORIGINAL", "PRIMARY", "AXIAL"]
    ds.InstanceNumber = k + 1
    ds.ImagePositionPatient = ds_text(grid.position(k), position_fmt)
    ds.ImageOrientationPatient = ds_text(grid.row + grid.column, "%g")
    ds.PixelSpacing = ds_text([grid.spacing, grid.spacing], "%g")
    ds.SliceThickness = "%g" % grid.step
    ds.Rows, ds.Columns = grid.rows, grid.columns
    ds.BitsAllocated, ds.BitsStored, ds.HighBit = 16, bits_stored, bits_stored - 1
    ds.PixelRepresentation = 1 if signed else 0
    ds.RescaleIntercept, ds.RescaleSlope, ds.RescaleType = "%d" % intercept, "1", "HU"
    values = stored_plane(grid, k, percent, padded, pad_stored, intercept)
    ds.PixelData = pixel_bytes(values, signed)
    return ds


def save(ds, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    pydicom.dcmwrite(path, ds, write_like_original=False)


def axial(args, step, origin_z, spacing):
    return Grid(args.columns, args.rows, args.slices, spacing, step,
                (-0.5 * args.columns * spacing, -0.5 * args.rows * spacing - 20.0, origin_z),
                (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))


def percents_of(args):
    return [round(100.0 * p / args.phases, 2) for p in range(args.phases)]


def siemens(args, out):
    grid = axial(args, 0.75, -212.25, 0.7)
    study, for_uid = ROOT + ".1.1", ROOT + ".1.2"
    percents = percents_of(args)
    tag = "TP%gPC0965\\PULSTART_P0020PC\\PULSEND_P0080PC"
    series_list = [(p, {"uid": "%s.1.3.%d" % (ROOT, n), "number": 10 + n,
                        "description": "Cor 0.75 B26f 3 %g%%" % p})
                   for n, p in enumerate(percents)]
    best = percents[len(percents) * 7 // 10]
    series_list.append((best, {"uid": ROOT + ".1.3.99", "number": 5,
                               "description": "Cor 0.75 B26f 3 BestDiast %g %%" % best,
                               "best": True}))
    for p, series in series_list:
        for k in range(grid.slices):
            ds = classic_slice("1", grid, k, p, series, study, for_uid, "SIEMENS", False, 12,
                               -1024, "%.7f")
            ds.ScanOptions = (tag % p).split("\\")
            ds.ConvolutionKernel = "B26f"
            ds.HeartRate = "72"
            ds.InstanceNumber = grid.slices - k  # from head to feet
            if series.get("best"):  # a different reconstruction: its own voxels
                ds.PixelData = pixel_bytes([v + 7 for v in array("H", ds.PixelData)], False)
            save(ds, os.path.join(out, "series_%d" % series["number"], "IM%05d.dcm" % (k + 1)))
    write_truth(out, grid, percents, 60000.0 / 72, False)


def ge(args, out):
    grid = axial(args, 0.625, -34.75, 0.68359375)
    study, for_uid = ROOT + ".2.1", ROOT + ".2.2"
    percents, rr = percents_of(args), 857
    series = {"uid": ROOT + ".2.3", "number": 4, "description": "Cardiac 0.625 Multi-phase"}
    rng = random.Random(11)
    numbers = list(range(1, len(percents) * grid.slices + 1))
    rng.shuffle(numbers)
    n = 0
    for p in percents:
        for k in range(grid.slices):
            ds = classic_slice("2", grid, k, p, series, study, for_uid, "GE MEDICAL SYSTEMS",
                               True, 16, -1024, "%.6f", True, -2000)
            ds.SOPInstanceUID = ds.file_meta.MediaStorageSOPInstanceUID = "%s.2.4.%d" % (ROOT, n)
            position = [float(struct.unpack("f", struct.pack("f", c))[0])
                        for c in grid.position(k)]
            ds.ImagePositionPatient = ["%.6f" % c for c in position]
            ds.add_new(0x00280120, "US", 63536)  # PixelPaddingValue: -2000 on signed pixels
            ds.NominalPercentageOfCardiacPhase = p
            ds.TriggerTime = "%g" % (p * rr / 100.0)
            ds.CardiacNumberOfImages = len(percents)
            ds.NominalInterval, ds.HeartRate = rr, "70"
            ds.ConvolutionKernel = "STANDARD"
            ds.InstanceNumber = numbers[n]
            save(ds, os.path.join(out, "%016x" % rng.getrandbits(64)))
            n += 1
    write_truth(out, grid, percents, float(rr), True)


def ge_vct(args, out):
    grid = axial(args, 0.625, 120.5, 0.48828125)
    study, for_uid = ROOT + ".3.1", ROOT + ".3.2"
    percents, rr = percents_of(args), 800
    for n, p in enumerate(percents):
        series = {"uid": "%s.3.3.%d" % (ROOT, n), "number": 200 + n,
                  "description": "Cardiac %g%%" % p}
        for k in range(grid.slices):
            ds = classic_slice("3", grid, k, p, series, study, for_uid, "GE MEDICAL SYSTEMS",
                               True, 16, -1024, "%.6f")
            ds.ScanOptions = "CARD MODE"
            ds.TriggerTime = "%g" % (p * rr / 100.0)
            ds.NominalInterval = rr
            block = ds.private_block(0x0045, "GEMS_HELIOS_01", create=True)
            block.add_new(0x33, "CS", "%g" % p)  # PctRpeakDelay
            save(ds, os.path.join(out, "S%d" % (200 + n), "I%d" % (k + 1)))
    write_truth(out, grid, percents, float(rr), False)


def philips(args, out):
    # Feet first: row direction -x, so the normal (row x column) points to -z, the feet.
    grid = Grid(args.columns, args.rows, args.slices, 0.6, 0.67, (40.0, -60.0, 100.0),
                (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    study, for_uid, rr = ROOT + ".4.1", ROOT + ".4.2", 790.0
    percents = percents_of(args)
    sop = ROOT + ".4.4"
    ds = base_dataset(ENHANCED_CT_IMAGE, sop, study, for_uid, "Philips")
    ds.SeriesInstanceUID, ds.SeriesNumber = ROOT + ".4.3", 6
    ds.SeriesDescription = "Cardiac Retro 4D"
    ds.PatientPosition = "FFS"
    ds.ImageType = ["ORIGINAL", "PRIMARY", "VOLUME", "NONE"]
    ds.InstanceNumber = 1
    ds.Rows, ds.Columns = grid.rows, grid.columns
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 12, 11, 0
    ds.NumberOfFrames = len(percents) * grid.slices
    shared = Dataset()
    orientation, measures, transform = Dataset(), Dataset(), Dataset()
    orientation.ImageOrientationPatient = ds_text(grid.row + grid.column, "%g")
    measures.PixelSpacing = ds_text([grid.spacing, grid.spacing], "%g")
    measures.SliceThickness = "%g" % grid.step
    transform.RescaleIntercept, transform.RescaleSlope, transform.RescaleType = "-1024", "1", "HU"
    shared.PlaneOrientationSequence = Sequence([orientation])
    shared.PixelMeasuresSequence = Sequence([measures])
    shared.PixelValueTransformationSequence = Sequence([transform])
    ds.SharedFunctionalGroupsSequence = Sequence([shared])
    frames, values = [], []
    for t, p in enumerate(percents):
        for k in range(grid.slices):
            frame, position, sync, content = Dataset(), Dataset(), Dataset(), Dataset()
            position.ImagePositionPatient = ds_text(grid.position(k), "%.3f")
            sync.NominalPercentageOfCardiacPhase = p
            sync.NominalCardiacTriggerDelayTime = p * rr / 100.0
            sync.RRIntervalTimeNominal = rr
            content.TemporalPositionIndex = t + 1
            content.InStackPositionNumber = k + 1
            frame.PlanePositionSequence = Sequence([position])
            frame.CardiacSynchronizationSequence = Sequence([sync])
            frame.FrameContentSequence = Sequence([content])
            frames.append(frame)
            values.extend(stored_plane(grid, k, p, False, 0, -1024))
    ds.PerFrameFunctionalGroupsSequence = Sequence(frames)
    ds.PixelData = pixel_bytes(values, False)
    save(ds, os.path.join(out, "DICOM", "IM_0001"))
    write_truth(out, grid, percents, rr, False)


STYLES = {"siemens": siemens, "ge": ge, "ge-vct": ge_vct, "philips": philips}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out")
    parser.add_argument("--columns", type=int, default=24)
    parser.add_argument("--rows", type=int, default=20)
    parser.add_argument("--slices", type=int, default=10)
    parser.add_argument("--phases", type=int, default=5)
    parser.add_argument("--only", default=",".join(STYLES))
    args = parser.parse_args()
    for style in args.only.split(","):
        if style not in STYLES:
            parser.error("unknown style '%s' (%s)" % (style, ", ".join(STYLES)))
        folder = os.path.join(args.out, style)
        os.makedirs(folder, exist_ok=True)
        STYLES[style](args, folder)


if __name__ == "__main__":
    main()
