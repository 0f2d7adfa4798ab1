#pragma once
// The candidate 4D studies among a folder's image planes, and which one import takes.
//
// Planes group into stacks by DicomSameStack (study, frame of reference, matrix, kernel,
// thickness, in-plane grid), across series, since phases often come one series each. Within a
// stack, series that would put two planes at one position in one phase (a "BestDiast"
// reconstruction beside the ten phases, a copy of a series under a new SeriesInstanceUID) cannot
// be loaded together: the stack splits by series into conflict-free candidates, phase-tagged
// series first. Two planes conflict when they are at one position along the normal and share a
// phase, or one of them carries no phase tag. The candidate taken is the one with phase tags (the
// most phases, then the most images); the reason is given.
#include <cstddef>
#include <string>
#include <vector>

#include "io/dicom/DicomSlice.h"

namespace cardio {

struct DicomCandidate {
  std::vector<const DicomSlice*> slices;
  std::vector<const DicomSlice*> series;  // one plane of each series, by SeriesNumber
  std::size_t phases = 0;                 // distinct phases its phase key finds
  std::string key;                        // that key ("none": no phase tag, one phase)
};

struct DicomCandidateChoice {
  std::vector<DicomCandidate> candidates;  // in order of preference: [0] is taken
  std::size_t stacks = 0;
  std::string reason;  // why [0] was taken; empty when there was no other candidate
};

class DicomCandidates {
 public:
  static DicomCandidateChoice find(const std::vector<const DicomSlice*>& slices);
};

}  // namespace cardio
