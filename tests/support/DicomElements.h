#pragma once
// DICOM files built byte by byte for the tests (explicit VR little endian), so that what a file
// holds is written here, not by the code under test: data elements, sequences, and a Part 10
// file around them; and one classic CT slice with every attribute the import reads.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace cardio {

// Explicit VR little endian data elements.
class Elements {
 public:
  Elements& text(uint16_t g, uint16_t e, const char* vr, std::string v) {
    if (v.size() % 2) v += std::string(vr) == "UI" ? '\0' : ' ';
    head(g, e, vr);
    u16(static_cast<uint16_t>(v.size()));
    bytes_ += v;
    return *this;
  }
  Elements& us(uint16_t g, uint16_t e, uint16_t v) {
    head(g, e, "US");
    u16(2);
    u16(v);
    return *this;
  }
  Elements& ss(uint16_t g, uint16_t e, int16_t v) {
    head(g, e, "SS");
    u16(2);
    raw(&v, 2);
    return *this;
  }
  Elements& fd(uint16_t g, uint16_t e, double v) {
    head(g, e, "FD");
    u16(8);
    raw(&v, 8);
    return *this;
  }
  Elements& fl(uint16_t g, uint16_t e, float v) {
    head(g, e, "FL");
    u16(4);
    raw(&v, 4);
    return *this;
  }
  // A sequence of items of undefined length.
  Elements& sequence(uint16_t g, uint16_t e, const std::vector<Elements>& items) {
    head(g, e, "SQ");
    u16(0);
    u32(0xffffffffu);
    for (const Elements& item : items) {
      tag(0xfffe, 0xe000);
      u32(0xffffffffu);
      bytes_ += item.bytes_;
      tag(0xfffe, 0xe00d);
      u32(0);
    }
    tag(0xfffe, 0xe0dd);
    u32(0);
    return *this;
  }
  Elements& pixels(const std::vector<int16_t>& v) {
    head(0x7fe0, 0x0010, "OW");
    u16(0);
    u32(static_cast<uint32_t>(v.size() * 2));
    raw(v.data(), v.size() * 2);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void tag(uint16_t g, uint16_t e) {
    u16(g);
    u16(e);
  }
  void head(uint16_t g, uint16_t e, const char* vr) {
    tag(g, e);
    bytes_ += std::string(vr, 2);
  }
  void u16(uint16_t v) { raw(&v, 2); }
  void u32(uint32_t v) { raw(&v, 4); }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

// Preamble, "DICM", the file meta group and `body`.
inline std::string part10(const std::string& sopClass, const std::string& sopInstance,
                          const Elements& body) {
  Elements meta;
  meta.text(0x0002, 0x0002, "UI", sopClass)
      .text(0x0002, 0x0003, "UI", sopInstance)
      .text(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");
  std::string out(128, '\0');
  out += "DICM";
  // (0002,0000) FileMetaInformationGroupLength, UL: the length of the rest of the group.
  const uint32_t length = static_cast<uint32_t>(meta.bytes().size());
  out += std::string("\x02\x00\x00\x00UL\x04\x00", 8);
  out.append(reinterpret_cast<const char*>(&length), 4);
  return out + meta.bytes() + body.bytes();
}

// One classic CT Image Storage slice; text attributes are written exactly as given (DS strings
// with the decimals a scanner writes).
struct CtSlice {
  std::string study = "1.2.826.0.1.3680043.10.7", series = "1.2.826.0.1.3680043.10.7.1";
  std::string sop = "1.2.826.0.1.3680043.10.7.1.1", frameOfReference = "1.2.826.0.1.3680043.10.7.9";
  std::string description, scanOptions, kernel = "B26f";
  int seriesNumber = 1, instanceNumber = 1;
  std::string position = "0\\0\\0", orientation = "1\\0\\0\\0\\1\\0";
  std::string pixelSpacing = "0.5\\0.5", thickness = "0.625";
  std::string slope = "1", intercept = "-1024";
  int rows = 4, columns = 5;
  bool signedPixels = true;
  std::optional<float> nominalPercent;
  // PixelPaddingValue / PixelPaddingRangeLimit as the raw 16 bits and the VR written.
  std::optional<uint16_t> padding, paddingLimit;
  const char* paddingVr = "SS";
  std::vector<uint16_t> stored;  // rows x columns stored values (their bits)

  std::string bytes() const {
    const char* ct = "1.2.840.10008.5.1.4.1.1.2";
    Elements b;
    b.text(0x0008, 0x0016, "UI", ct)
        .text(0x0008, 0x0018, "UI", sop)
        .text(0x0008, 0x0060, "CS", "CT");
    if (!description.empty()) b.text(0x0008, 0x103e, "LO", description);
    if (!scanOptions.empty()) b.text(0x0018, 0x0022, "CS", scanOptions);
    b.text(0x0018, 0x0050, "DS", thickness).text(0x0018, 0x1210, "SH", kernel);
    b.text(0x0020, 0x000d, "UI", study)
        .text(0x0020, 0x000e, "UI", series)
        .text(0x0020, 0x0011, "IS", std::to_string(seriesNumber))
        .text(0x0020, 0x0013, "IS", std::to_string(instanceNumber))
        .text(0x0020, 0x0032, "DS", position)
        .text(0x0020, 0x0037, "DS", orientation)
        .text(0x0020, 0x0052, "UI", frameOfReference);
    if (nominalPercent) b.fl(0x0020, 0x9241, *nominalPercent);
    b.us(0x0028, 0x0002, 1)
        .text(0x0028, 0x0004, "CS", "MONOCHROME2")
        .us(0x0028, 0x0010, static_cast<uint16_t>(rows))
        .us(0x0028, 0x0011, static_cast<uint16_t>(columns))
        .text(0x0028, 0x0030, "DS", pixelSpacing)
        .us(0x0028, 0x0100, 16)
        .us(0x0028, 0x0101, 16)
        .us(0x0028, 0x0102, 15)
        .us(0x0028, 0x0103, signedPixels ? 1 : 0);
    auto xs = [&](uint16_t e, uint16_t v) {
      if (std::string(paddingVr) == "US")
        b.us(0x0028, e, v);
      else
        b.ss(0x0028, e, static_cast<int16_t>(v));
    };
    if (padding) xs(0x0120, *padding);
    if (paddingLimit) xs(0x0121, *paddingLimit);
    b.text(0x0028, 0x1052, "DS", intercept).text(0x0028, 0x1053, "DS", slope);
    std::vector<int16_t> raw(stored.begin(), stored.end());
    if (raw.empty()) raw.assign(static_cast<std::size_t>(rows) * columns, 1024);
    b.pixels(raw);
    return part10(ct, sop, b);
  }
};

// Stored value of pixel n of slice k in a series whose values start at `base`.
inline uint16_t axialStoredValue(int base, int k, int n) {
  return static_cast<uint16_t>(base + 20 * k + n);
}

// `slices` axial slices of `s` 0.625 mm apart from z = 100 in folder/name/IM<k>, stored values
// axialStoredValue(base, k, n); SOP instance UIDs from the series UID, base and k.
inline void writeAxialSeries(const std::filesystem::path& folder, const std::string& name,
                             CtSlice s, int slices, int base) {
  std::filesystem::create_directories(folder / name);
  for (int k = 0; k < slices; ++k) {
    s.sop = s.series + "." + std::to_string(base) + "." + std::to_string(k + 1);
    s.instanceNumber = k + 1;
    s.position = "-10\\20\\" + std::to_string(100.0 + 0.625 * k).substr(0, 7);
    s.stored.clear();
    for (int n = 0; n < s.rows * s.columns; ++n) s.stored.push_back(axialStoredValue(base, k, n));
    std::ofstream(folder / name / ("IM" + std::to_string(k)), std::ios::binary) << s.bytes();
  }
}

}  // namespace cardio
