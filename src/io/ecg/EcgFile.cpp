#include "io/ecg/EcgFile.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace cardio {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& problem) {
  throw std::invalid_argument(file + ": " + problem);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Without surrounding blanks and the quotes spreadsheets put around cells.
std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '"'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// The whole token as a number (locale-independent), or false.
template <typename Number>
bool parseWhole(std::string_view token, Number& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size() && !token.empty();
}

bool parseNumber(std::string_view token, double& value) { return parseWhole(token, value); }
bool parseInteger(std::string_view token, long long& value) { return parseWhole(token, value); }

// The whole file; one larger than `maxBytes` is refused.
std::string readBytes(const std::string& path, const std::string& who, const std::string& kind,
                      std::uintmax_t maxBytes = std::numeric_limits<std::uintmax_t>::max()) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) fail(who, "cannot open " + kind + " '" + path + "'");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(who, "cannot read " + kind + " '" + path + "'");
  if (size > maxBytes)
    fail(who, kind + " '" + path + "' is larger than " + std::to_string(maxBytes) + " bytes");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    fail(who, "cannot read " + kind + " '" + path + "'");
  return bytes;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// ---- WFDB ---------------------------------------------------------------------------------

// One signal line of a WFDB header (PhysioNet's header(5) format).
struct WfdbSignal {
  std::string file;
  int format = 0;
  long long byteOffset = 0;
  double gain = 200;  // ADC units per physical unit; WFDB's default when absent
  double baseline = 0;
  double unitsPerMv = 1;  // physical units per mV
  std::string description;
};

struct WfdbHeader {
  double frequencyHz = 250;  // WFDB's default when absent
  long long samples = 0;     // 0: as many as the .dat holds
  std::vector<WfdbSignal> signals;
};

double unitsPerMv(const std::string& units, const std::string& who) {
  if (units == "mV") return 1;
  if (units == "uV" || units == "\xC2\xB5V" || units == "\xCE\xBCV") return 1e3;
  if (units == "V") return 1e-3;
  fail(who, "units '" + units + "' are not a voltage (mV, uV or V)");
}

// "16", "212x1:0+512": format, samples per frame, skew, byte offset.
void parseFormat(const std::string& token, WfdbSignal& s, const std::string& who) {
  const std::size_t end = token.find_first_of("x:+");
  long long format = 0;
  if (!parseInteger(std::string_view(token).substr(0, end), format))
    fail(who, "signal format '" + token + "' is not a number");
  if (format != 16 && format != 212)
    fail(who, "signal format " + std::to_string(format) + " is not supported (16, 212 are)");
  s.format = static_cast<int>(format);
  for (std::size_t at = end; at != std::string::npos;) {
    const char kind = token[at];
    const std::size_t next = token.find_first_of("x:+", at + 1);
    long long value = 0;
    if (!parseInteger(std::string_view(token).substr(at + 1, next - at - 1), value) || value < 0)
      fail(who, "bad signal format field '" + token + "'");
    if (kind == 'x' && value > 1) fail(who, "multi-frequency signals are not supported");
    if (kind == ':' && value != 0) fail(who, "skewed signals are not supported");
    if (kind == '+') s.byteOffset = value;
    at = next;
  }
}

// "200(1024)/mV": gain, optional baseline, optional units.
void parseGain(const std::string& token, WfdbSignal& s, const std::string& who) {
  const std::size_t slash = token.find('/');
  const std::string units = slash == std::string::npos ? "mV" : token.substr(slash + 1);
  const std::string gainAndBase = token.substr(0, slash);
  const std::size_t paren = gainAndBase.find('(');
  if (!parseNumber(gainAndBase.substr(0, paren), s.gain) || !std::isfinite(s.gain))
    fail(who, "ADC gain '" + token + "' is not a number");
  if (s.gain == 0) fail(who, "ADC gain is 0 (division by zero)");
  if (paren != std::string::npos) {
    long long base = 0;
    if (gainAndBase.back() != ')' ||
        !parseInteger(gainAndBase.substr(paren + 1, gainAndBase.size() - paren - 2), base))
      fail(who, "ADC baseline in '" + token + "' is not an integer");
    s.baseline = static_cast<double>(base);
  }
  s.unitsPerMv = unitsPerMv(units, who);
}

WfdbSignal parseSignalLine(const std::vector<std::string>& w, const std::string& who) {
  WfdbSignal s;
  if (w.size() < 2) fail(who, "signal line needs at least a file name and a format");
  s.file = w[0];
  if (s.file == "~") fail(who, "signals without a file ('~') are not supported");
  parseFormat(w[1], s, who);
  bool baselineGiven = false;
  if (w.size() > 2) {
    parseGain(w[2], s, who);
    baselineGiven = w[2].find('(') != std::string::npos;
  }
  if (w.size() > 4) {  // ADC zero, also the baseline when none is given
    long long zero = 0;
    if (!parseInteger(w[4], zero)) fail(who, "ADC zero '" + w[4] + "' is not an integer");
    if (!baselineGiven) s.baseline = static_cast<double>(zero);
  }
  for (std::size_t i = 8; i < w.size(); ++i) s.description += (i > 8 ? " " : "") + w[i];
  return s;
}

WfdbHeader parseHeader(const std::string& text, const std::string& who) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (!w.empty() && w[0][0] != '#') lines.push_back(w);
  }
  if (lines.empty()) fail(who, "no record line (empty header)");
  const std::vector<std::string>& record = lines[0];
  if (record[0].find('/') != std::string::npos)
    fail(who, "multi-segment records are not supported");
  long long count = 0;
  if (record.size() < 2 || !parseInteger(record[1], count))
    fail(who, "record line needs the number of signals");
  if (count < 1) fail(who, "record has no signals");
  WfdbHeader h;
  if (record.size() > 2) {
    const std::string f = record[2].substr(0, record[2].find('/'));
    if (!parseNumber(f, h.frequencyHz) || !std::isfinite(h.frequencyHz))
      fail(who, "sampling frequency '" + record[2] + "' is not a number");
    if (h.frequencyHz <= 0) fail(who, "sampling frequency must be positive, got " + f);
  }
  if (record.size() > 3 && (!parseInteger(record[3], h.samples) || h.samples < 0))
    fail(who, "number of samples '" + record[3] + "' is not a non-negative integer");
  if (static_cast<long long>(lines.size()) - 1 < count)
    fail(who, "record line lists " + std::to_string(count) + " signals, header has " +
                  std::to_string(lines.size() - 1) + " signal lines");
  for (long long i = 1; i <= count; ++i) h.signals.push_back(parseSignalLine(lines[i], who));
  return h;
}

std::size_t chooseSignal(const WfdbHeader& h, const std::string& lead, const std::string& who) {
  if (lead.empty()) return 0;
  std::string known;
  for (std::size_t i = 0; i < h.signals.size(); ++i) {
    if (lower(h.signals[i].description) == lower(lead)) return i;
    known += (i ? ", '" : "'") + h.signals[i].description + "'";
  }
  fail(who, "no lead '" + lead + "' (leads: " + known + ")");
}

// Signals stored in one file are interleaved, one sample of each per frame.
struct Frame {
  std::size_t signals = 0;   // in the file
  std::size_t position = 0;  // of the chosen one
  long long byteOffset = 0;  // of the file's first sample
};

Frame frameOf(const WfdbHeader& h, std::size_t chosen, const std::string& who) {
  const WfdbSignal& sig = h.signals[chosen];
  std::size_t first = chosen;
  while (first > 0 && h.signals[first - 1].file == sig.file) --first;
  Frame frame{0, chosen - first, h.signals[first].byteOffset};
  for (std::size_t i = first; i < h.signals.size() && h.signals[i].file == sig.file; ++i) {
    if (h.signals[i].format != sig.format)
      fail(who, "signals sharing '" + sig.file + "' have different formats");
    ++frame.signals;
  }
  return frame;
}

// Values available in `bytes` bytes of a format.
std::uintmax_t valuesIn(std::uintmax_t bytes, int format) {
  return format == 16 ? bytes / 2 : bytes / 3 * 2 + (bytes % 3 == 2 ? 1 : 0);
}

// The value at index v of a format-16 or format-212 stream; WFDB marks a missing sample with
// the format's most negative value.
int decode(std::string_view data, std::uintmax_t v, int format, bool& invalid) {
  const auto byte = [&](std::uintmax_t i) { return static_cast<unsigned char>(data[i]); };
  if (format == 16) {
    const auto value = static_cast<std::int16_t>(byte(2 * v) | (byte(2 * v + 1) << 8));
    invalid = value == -32768;
    return value;
  }
  const std::uintmax_t at = 3 * (v / 2);
  int value = v % 2 == 0 ? byte(at) | ((byte(at + 1) & 0x0F) << 8)
                         : byte(at + 2) | ((byte(at + 1) & 0xF0) << 4);
  if (value & 0x800) value -= 0x1000;  // 12-bit two's complement
  invalid = value == -2048;
  return value;
}

// ---- CSV ----------------------------------------------------------------------------------

struct CsvColumns {
  bool header = false;
  int time = -1;  // -1: none
  int value = 0;
  std::size_t count = 0;
};

CsvColumns csvColumns(const std::vector<std::string_view>& first, const EcgReadOptions& options,
                      const std::string& who) {
  CsvColumns c;
  c.count = first.size();
  double unused = 0;
  for (std::string_view cell : first) c.header = c.header || !parseNumber(trim(cell), unused);
  if (c.header) {
    if (lower(std::string(trim(first[0]))).rfind("time", 0) == 0) c.time = 0;
  } else if (c.count > 1) {
    c.time = 0;
  }
  c.value = c.time + 1;
  if (!options.lead.empty()) {
    if (!c.header) fail(who, "no header line to find lead '" + options.lead + "' in");
    const auto it = std::find_if(first.begin(), first.end(), [&](std::string_view cell) {
      return lower(std::string(trim(cell))) == lower(options.lead);
    });
    if (it == first.end()) fail(who, "no column '" + options.lead + "' in the header");
    c.value = static_cast<int>(it - first.begin());
  }
  if (c.value >= static_cast<int>(c.count)) fail(who, "no value column after the time column");
  return c;
}

double csvNumber(std::string_view cell, std::size_t line, const std::string& who) {
  double v = 0;
  if (!parseNumber(trim(cell), v))
    fail(who,
         "line " + std::to_string(line) + ": '" + std::string(trim(cell)) + "' is not a number");
  if (!std::isfinite(v))
    fail(who, "line " + std::to_string(line) + ": " + std::string(trim(cell)) +
                  " is not a finite number");
  return v;
}

// The rate of an evenly spaced time column; timestamps are printed rounded, so a rate within
// 1e-6 of an integer is that integer.
double rateFromTimes(const std::vector<double>& t, const std::string& who) {
  if (t.size() < 2) fail(who, "one sample is too few to find the sample rate");
  double rate = (t.size() - 1) / (t.back() - t.front());
  if (!(rate > 0) || !std::isfinite(rate))
    fail(who, "the time column does not increase (sample rate must be positive)");
  if (std::abs(rate - std::round(rate)) < 1e-6 * rate) rate = std::round(rate);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::abs(t[i] - t.front() - i / rate) > 0.25 / rate)
      fail(who, "the time column is not evenly spaced at sample " + std::to_string(i));
  return rate;
}

std::ofstream openForWriting(const std::string& path, std::ios::openmode mode = {}) {
  std::ofstream out(path, mode);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace

EcgSignal readEcgFile(const std::string& path, const EcgReadOptions& options) {
  const std::string extension = lower(fs::path(path).extension().string());
  if (extension == ".hea") return readWfdb(path, options.lead);
  if (extension == ".dat") return readWfdb(fs::path(path).replace_extension(".hea"), options.lead);
  if (extension == ".csv") return readEcgCsv(path, options);
  fail(path, "unknown ECG file type (expected .hea, .dat or .csv)");
}

EcgSignal readWfdb(const std::string& heaPath, const std::string& lead) {
  const WfdbHeader h = parseHeader(readBytes(heaPath, heaPath, "header", 1 << 20), heaPath);
  const std::size_t chosen = chooseSignal(h, lead, heaPath);
  const WfdbSignal& sig = h.signals[chosen];
  const Frame frame = frameOf(h, chosen, heaPath);
  const std::string datPath = (fs::path(heaPath).parent_path() / sig.file).string();
  const std::string data = readBytes(datPath, heaPath, "signal file");
  const std::string_view body =
      std::string_view(data).substr(std::min<std::uintmax_t>(frame.byteOffset, data.size()));
  const std::uintmax_t available = valuesIn(body.size(), sig.format) / frame.signals;
  const std::uintmax_t samples = h.samples > 0 ? h.samples : available;
  if (samples > available)
    fail(datPath, "truncated: header " + heaPath + " says " + std::to_string(samples) +
                      " samples, the file holds " + std::to_string(available));
  if (samples == 0) fail(datPath, "holds no samples");

  EcgSignal signal;
  signal.sampleRateHz = h.frequencyHz;
  signal.lead = sig.description;
  signal.source = heaPath;
  signal.millivolts.resize(samples);
  for (std::uintmax_t n = 0; n < samples; ++n) {
    bool invalid = false;
    const int adc = decode(body, n * frame.signals + frame.position, sig.format, invalid);
    if (invalid) fail(datPath, "sample " + std::to_string(n) + " is marked missing");
    signal.millivolts[n] = (adc - sig.baseline) / sig.gain / sig.unitsPerMv;
  }
  signal.validate();
  return signal;
}

EcgSignal readEcgCsv(const std::string& path, const EcgReadOptions& options) {
  const std::string text = readBytes(path, path, "file");
  std::vector<std::pair<std::size_t, std::string_view>> rows;  // line number, text
  const std::vector<std::string_view> lines = split(text, '\n');
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (!trim(lines[i]).empty()) rows.emplace_back(i + 1, lines[i]);
  if (rows.empty()) fail(path, "file is empty");
  if (options.sampleRateHz < 0 || !std::isfinite(options.sampleRateHz))
    fail(path, "sample rate must be positive");

  const CsvColumns c = csvColumns(split(rows[0].second, ','), options, path);
  std::vector<double> times, values;
  for (std::size_t r = c.header ? 1 : 0; r < rows.size(); ++r) {
    const auto [line, row] = rows[r];
    const std::vector<std::string_view> cells = split(row, ',');
    if (cells.size() != c.count)
      fail(path, "line " + std::to_string(line) + " has " + std::to_string(cells.size()) +
                     " cells, expected " + std::to_string(c.count));
    if (c.time >= 0) times.push_back(csvNumber(cells[c.time], line, path));
    values.push_back(csvNumber(cells[c.value], line, path));
  }
  if (values.empty()) fail(path, "no samples after the header");

  EcgSignal signal;
  if (c.time >= 0) {
    signal.sampleRateHz = rateFromTimes(times, path);
    if (options.sampleRateHz > 0 &&
        std::abs(options.sampleRateHz - signal.sampleRateHz) > 1e-3 * signal.sampleRateHz)
      fail(path, "the time column gives " + std::to_string(signal.sampleRateHz) + " Hz, not the " +
                     std::to_string(options.sampleRateHz) + " Hz asked for");
  } else {
    if (options.sampleRateHz <= 0) fail(path, "no time column: the sample rate must be given");
    signal.sampleRateHz = options.sampleRateHz;
  }
  signal.millivolts = std::move(values);
  if (c.header) signal.lead = std::string(trim(split(rows[0].second, ',')[c.value]));
  signal.source = path;
  signal.validate();
  return signal;
}

void writeWfdb(const EcgSignal& signal, const std::string& heaPath, double gainAduPerMv) {
  const fs::path hea(heaPath);
  if (hea.extension() != ".hea") fail(heaPath, "a WFDB header must end in .hea");
  if (!(gainAduPerMv > 0) || !std::isfinite(gainAduPerMv))
    fail(heaPath, "ADC gain must be positive");
  signal.validate();
  if (signal.millivolts.empty()) fail(heaPath, "no samples to write");
  std::vector<std::int16_t> adc(signal.millivolts.size());
  long checksum = 0;
  for (std::size_t i = 0; i < adc.size(); ++i) {
    const double v = std::round(signal.millivolts[i] * gainAduPerMv);
    if (std::abs(v) > 32767)  // -32768 is WFDB's "missing sample"
      fail(heaPath, "sample " + std::to_string(i) + " (" + std::to_string(signal.millivolts[i]) +
                        " mV) does not fit format 16 at gain " + std::to_string(gainAduPerMv));
    adc[i] = static_cast<std::int16_t>(v);
    checksum += adc[i];
  }
  const std::string record = hea.stem().string();
  const fs::path dat = fs::path(hea).replace_extension(".dat");
  std::ofstream data = openForWriting(dat.string(), std::ios::binary);
  for (const std::int16_t a : adc) {
    const auto u = static_cast<std::uint16_t>(a);
    const char bytes[2] = {static_cast<char>(u & 0xFF), static_cast<char>(u >> 8)};
    data.write(bytes, 2);
  }
  finish(data, dat.string());

  std::ostringstream header;
  header.precision(12);
  header << record << " 1 " << signal.sampleRateHz << ' ' << adc.size() << '\n'
         << record << ".dat 16 " << gainAduPerMv << "(0)/mV 16 0 " << adc[0] << ' '
         << static_cast<std::int16_t>(checksum & 0xFFFF) << " 0 "
         << (signal.lead.empty() ? "ECG" : signal.lead) << '\n';
  std::ofstream out = openForWriting(heaPath);
  out << header.str();
  finish(out, heaPath);
}

void writeEcgCsv(const EcgSignal& signal, const std::string& path) {
  signal.validate();
  std::ofstream out = openForWriting(path);
  out << "time_s,mV\n";
  char row[64];
  for (std::size_t i = 0; i < signal.millivolts.size(); ++i) {
    std::snprintf(row, sizeof row, "%.6f,%.9g\n", signal.timeOf(i), signal.millivolts[i]);
    out << row;
  }
  finish(out, path);
}

}  // namespace cardio
