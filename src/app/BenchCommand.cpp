// cardio4d bench [--suite raycast|quick] [--json] [--plot FILE.png] [overrides]: speed against
// error, side by side in one run, with the matched-error ratios of the raycast issue.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "SizeOption.h"
#include "MprBench.h"
#include "MultiresBench.h"
#include "NanOption.h"
#include "StereoBench.h"
#include "Command.h"
#include "bench/BenchmarkPlot.h"
#include "bench/CineBenchmark.h"
#include "bench/ErrorFloorBenchmark.h"
#include "bench/InterpolationBenchmark.h"
#include "bench/MatchedError.h"
#include "bench/RaycastBenchmark.h"

namespace cardio {
namespace {

const char* kUsage =
    "usage: cardio4d bench [--suite raycast|quick] [--json] [--plot FILE.png]\n"
    "                      [--size WxH] [--views N] [--repeats N] [--steps a,b,...]\n"
    "                      [--mappers a,b,...] [--presets a,b,...] [--datasets name=INPUT;...]\n"
    "                      [--head PATH] [--jitter on|off] [--ert OPACITY] [--from RUN.jsonl]\n"
    "                      [--nan replace|refuse]\n"
    "Sweeps every mapper over the sampling step on the same data and camera orbit, measures\n"
    "each image against the converged reference and prints ms, fps, RMSE, max and PSNR\n"
    "(0..255 scale) with the jitter and early termination each mapper ran with (the same for\n"
    "every mapper with the knob: jitter on, ERT 1-1/255 as VTK 9.1's GPU mapper has fixed),\n"
    "then bisects the step of each mapper around RMSE = 1/255 (rows marked 'search') and\n"
    "prints, per data set, each mapper's fps at that error (log fps against log RMSE between\n"
    "the bracketing steps) and the ratios hwrc/vtk-gpu and softrc/vtk-cpu at equal error; a\n"
    "mapper that never gets to 1/255 'does not reach' it and the pair is compared at the\n"
    "tightest error both reach. --suite quick is a smoke run (one view, 128x128, the mappers\n"
    "that reach the bound). --from re-reads the records of an earlier --json run (summary and\n"
    "plot without re-measuring). The median of --repeats N frames is a true median.\n"
    "--suite 4d [--size WxH] [--frames N] [--large] [--datasets name=INPUT;...] [--plot F]\n"
    "           [--rows hwrc,vtk-swap,vtk-visibility,...] (default: every row):\n"
    "static (one phase) against dynamic (a new phase per frame) fps over the same orbit, for\n"
    "hwrc resident, streaming (a ring filled ahead through pixel buffers), interpolated (two\n"
    "phases blended) and with a per-phase skip grid, and VTK's input swap and per-phase\n"
    "visibility (paper Fig. 13); --plot writes static and dynamic fps bars per data set.\n"
    "--suite interpolation [--phantom OPTIONS] [--phases N] [--size WxH] [--plot F]: at\n"
    "in-between times, phase k, the nearer phase and the temporal blend against the true heart\n"
    "(the phantom generated at that time), as HU RMSE and image RMSE; --plot writes the picture.\n"
    "--suite floors [--head PATH] [--mappers ...] [--steps ...] [--size WxH] [--datasets ...]:\n"
    "where VTK's error floors come from: registration probes drawn by --mappers (centroid\n"
    "against the projected true position, pixels), a uniform slab against its closed form, and\n"
    "on each data set hwrc at each VTK mapper's early termination, vtk-gpu, and vtk-cpu as\n"
    "displayed and as its own ray image (docs/BENCHMARKS.md, \"VTK's error floors\").\n"
    "--suite mpr [--head PATH] [--repeats N] [--frames N] [--phantom OPTIONS]: ms per 512x512\n"
    "reslice, thin and 10 mm slab, axial and oblique, CPU and GPU against vtkImageReslice\n"
    "(max |HU| difference), MIP and MinIP exact against the sampled fold (timed side by side,\n"
    "short of a brute-force extreme), then the 4D cine of three views in frames/s (docs/MPR.md).\n"
    "--suite multires [--phantom OPTIONS] [--size WxH] [--repeats N] [--mappers hwrc|softrc]\n"
    "[--plot F]: dynamic multiresolution (paper 3.4) with the VOI at 10, 30, 60 % of the volume\n"
    "and n = 2, 3, 4, each adjustment (none, lambda 1.9, exact) against the uniform small-step\n"
    "image rendered beside it: speed-up, RMSE in the VOI region and in the context; --plot\n"
    "writes the Fig. 12-style picture (VOI 30 %, n = 3).\n"
    "--suite stereo [--size WxH] [--repeats N] [--stereo-preset physical|paper]: hwrc on the\n"
    "phantom, mono against both eyes of the stereo rig (physical by default) for each output\n"
    "(pair, anaglyph, sbs, sbs-half, interlaced) in interleaved rounds: fps, stereo/mono fps\n"
    "ratio, each eye's RMSE against the reference through the same eye camera, uploads.\n";

std::vector<std::string> splitList(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

void applyOverrides(const ArgParser& args, RaycastSuiteConfig& c) {
  if (auto size = args.value("size")) {
    const Size s = parseSize(*size, 8, 8192);
    c.width = s.width;
    c.height = s.height;
  }
  c.views = args.integer("views", c.views);
  c.repeats = args.integer("repeats", c.repeats);
  if (c.views < 1 || c.repeats < 1) throw UsageError("--views and --repeats must be >= 1");
  if (auto s = args.value("steps")) {
    c.steps.clear();
    for (const auto& t : splitList(*s, ',')) {
      try {
        c.steps.push_back(std::stod(t));
      } catch (const std::exception&) {
        throw UsageError("--steps expects numbers, got '" + t + "'");
      }
      if (!(c.steps.back() > 0)) throw UsageError("--steps must be positive");
    }
  }
  if (auto j = args.value("jitter")) {
    if (*j != "on" && *j != "off") throw UsageError("--jitter expects on or off, got '" + *j + "'");
    c.jitter = *j == "on";
  }
  if (auto e = args.value("ert")) {
    try {
      c.earlyTermination = std::stod(*e);
    } catch (const std::exception&) {
      c.earlyTermination = -1;
    }
    if (!(c.earlyTermination > 0 && c.earlyTermination <= 1))
      throw UsageError("--ert expects an opacity in (0, 1], got '" + *e + "'");
  }
  if (auto m = args.value("mappers")) c.mappers = splitList(*m, ',');
  if (auto p = args.value("presets")) c.presets = splitList(*p, ',');
  if (auto d = args.value("datasets")) {
    c.datasets.clear();
    for (const auto& item : splitList(*d, ';')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw UsageError("--datasets expects name=INPUT;...");
      c.datasets.push_back({item.substr(0, eq), item.substr(eq + 1)});
    }
  }
  for (BenchmarkDataset& d : c.datasets) d.nan = nanOption(args);
}

void printRow(const BenchmarkRecord& r) {
  std::printf("%-20s %-8s %6.3g %9.2f %8.2f %7.3f %7.2f %6.1f %-6s %6.4f%s\n", r.dataset.c_str(),
              r.mapper.c_str(), r.step, r.ms, r.fps(), r.rmse, r.maxErr, r.psnr, r.jitter.c_str(),
              r.earlyTermination, r.search ? "  search" : "");
  std::fflush(stdout);
}

nlohmann::json pointJson(const MatchedPoint& p) {
  return {{"step", p.step},
          {"fps", p.fps},
          {"rmse", p.rmse},
          {"max_err", p.maxErr},
          {"bracketed", p.bracketed}};
}

nlohmann::json summaryOf(const std::vector<BenchmarkRecord>& records, const std::string& dataset,
                         const RaycastSuiteConfig& config, const std::string& suite) {
  nlohmann::json s = {{"suite", suite},
                      {"dataset", dataset},
                      {"summary", true},
                      {"rmse_limit", config.rmseBound},
                      {"interpolation", "log fps against log rmse between bracketing steps"}};
  std::map<std::string, bool> seen;
  for (const auto& r : records)
    if (r.dataset == dataset && !seen[r.mapper]) {
      seen[r.mapper] = true;
      const auto p = pointAtError(records, dataset, r.mapper, config.rmseBound);
      nlohmann::json m = p ? pointJson(*p) : nlohmann::json{{"reaches", false}};
      m["floor_rmse"] = *errorFloor(records, dataset, r.mapper);
      m["jitter"] = r.jitter;
      m["ert"] = r.earlyTermination;
      s["at_bound"][r.mapper] = m;
    }
  for (const auto& [a, b] : config.pairs) {
    const auto m = matchedRatio(records, dataset, a, b, config.rmseBound);
    if (!m) continue;
    const std::string key = a + "_vs_" + b;
    s["ratio_" + key] = m->ratio;
    s["matched_rmse_" + key] = m->rmse;
    s["not_reaching_" + key] = m->notReaching;
    s["points_" + key] = {{a, pointJson(m->pointA)}, {b, pointJson(m->pointB)}};
  }
  return s;
}

void printSummary(const nlohmann::json& s, const RaycastSuiteConfig& config) {
  const double bound = s["rmse_limit"].get<double>();
  std::printf(
      "\n%s: each mapper at RMSE = %.2f/255 (log fps against log RMSE between the\n"
      "bracketing steps, after bisection on the step)\n",
      s["dataset"].get<std::string>().c_str(), bound);
  for (const auto& [mapper, p] : s["at_bound"].items()) {
    if (!p.contains("fps"))
      std::printf("  %-8s does not reach %.2f/255 (floor %.3f)", mapper.c_str(), bound,
                  p["floor_rmse"].get<double>());
    else
      std::printf("  %-8s step %-6.3g %8.2f fps  rmse %.3f  max %.2f", mapper.c_str(),
                  p["step"].get<double>(), p["fps"].get<double>(), p["rmse"].get<double>(),
                  p["max_err"].get<double>());
    std::printf("  [jitter %s, ert %.4f]\n", p["jitter"].get<std::string>().c_str(),
                p["ert"].get<double>());
  }
  for (const auto& [a, b] : config.pairs) {
    const std::string key = a + "_vs_" + b;
    if (!s.contains("ratio_" + key)) {
      std::printf("  %s / %s: n/a\n", a.c_str(), b.c_str());
      continue;
    }
    const auto& pts = s["points_" + key];
    std::string note;
    for (const auto& m : s["not_reaching_" + key]) note += m.get<std::string>() + " ";
    std::printf("  %s / %s at RMSE %.2f/255: %.2fx  (max %s %.1f, %s %.1f)%s%s\n", a.c_str(),
                b.c_str(), s["matched_rmse_" + key].get<double>(), s["ratio_" + key].get<double>(),
                a.c_str(), pts[a]["max_err"].get<double>(), b.c_str(),
                pts[b]["max_err"].get<double>(),
                note.empty() ? "" : "; does not reach the bound: ", note.c_str());
  }
}

// The plot of data set d: `path` itself for the first, PATH-<name>.png for the others.
std::string plotFile(const std::string& path, std::size_t d, std::string name) {
  if (d == 0) return path;
  for (char& ch : name)
    if (ch == '/') ch = '-';
  const auto dot = path.rfind('.');
  return path.substr(0, dot) + "-" + name + (dot == std::string::npos ? "" : path.substr(dot));
}

void writePlots(std::vector<BenchmarkRecord> records, const std::vector<std::string>& sets,
                const std::string& path, const std::string& suite) {
  // Coarse to fine, so the search's steps sit on each mapper's line in order.
  std::stable_sort(
      records.begin(), records.end(),
      [](const BenchmarkRecord& a, const BenchmarkRecord& b) { return a.step > b.step; });
  for (std::size_t d = 0; d < sets.size(); ++d) {
    std::map<std::string, PlotSeries> byMapper;
    for (const auto& r : records)
      if (r.dataset == sets[d]) {
        auto& s = byMapper[r.mapper];
        s.name = r.mapper;
        s.x.push_back(std::max(r.rmse, 1e-3));
        s.y.push_back(r.fps());
      }
    std::vector<PlotSeries> series;
    for (auto& [name, s] : byMapper) series.push_back(s);
    const std::string file = plotFile(path, d, sets[d]);
    writeBenchmarkPlot(series,
                       {suite + ": " + sets[d] + " (fps against RMSE vs reference)",
                        "RMSE vs reference (0..255 scale)", "frames per second"},
                       file);
    std::cerr << "bench: wrote " << file << "\n";
  }
}

void applyCineOverrides(const ArgParser& args, CineSuiteConfig& c) {
  if (auto size = args.value("size")) {
    const Size s = parseSize(*size, 8, 8192);
    c.width = s.width;
    c.height = s.height;
  }
  c.frames = args.integer("frames", c.frames);
  if (c.frames < 1) throw UsageError("--frames must be >= 1");
  if (auto rows = args.value("rows")) c.rows = splitList(*rows, ',');
  if (auto d = args.value("datasets")) {
    c.datasets.clear();
    for (const auto& item : splitList(*d, ';')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw UsageError("--datasets expects name=INPUT;...");
      c.datasets.push_back({item.substr(0, eq), item.substr(eq + 1)});
    }
  }
  for (BenchmarkDataset& d : c.datasets) d.nan = nanOption(args);
}

nlohmann::json cineJson(const CineRecord& r) {
  return {{"suite", "4d"},
          {"dataset", r.dataset},
          {"mapper", r.mapper},
          {"mode", r.mode},
          {"phases", r.phases},
          {"width", r.width},
          {"height", r.height},
          {"frames", r.frames},
          {"fps", r.fps()},
          {"ms", r.ms},
          {"ms_upload", r.msUpload},
          {"uploads", r.uploads},
          {"uploads_total", r.uploadsTotal},
          {"gpu_bytes", r.gpuBytes},
          {"state_bytes_estimate", r.stateBytes},
          {"residency", r.residency},
          {"prefetched_uploads", r.prefetchedUploads},
          {"empty_blocks", r.emptyBlocks},
          {"rmse_vs_union_grid", r.rmseVsUnionGrid},
          {"rmse_vs_reference", r.rmseVsReference}};
}

nlohmann::json cineSummaryJson(const CineSummary& s) {
  return {{"suite", "4d"},
          {"dataset", s.dataset},
          {"summary", true},
          {"ratio_dynamic_vs_static_hwrc", s.dynamicVsStaticHwrc},
          {"ratio_hwrc_vs_vtk_swap_dynamic", s.hwrcVsVtkSwapDynamic},
          {"ratio_hwrc_vs_vtk_visibility_dynamic", s.hwrcVsVtkVisibilityDynamic},
          {"gpu_bytes",
           {{"hwrc", s.gpuBytesHwrc},
            {"vtk-swap", s.gpuBytesVtkSwap},
            {"vtk-visibility", s.gpuBytesVtkVisibility}}},
          {"state_bytes_estimate",
           {{"hwrc", s.stateBytesHwrc},
            {"vtk-swap", s.stateBytesVtkSwap},
            {"vtk-visibility", s.stateBytesVtkVisibility}}},
          {"ratio_dynamic_vs_static_streaming", s.dynamicVsStaticStreaming},
          {"ratio_prefetch_vs_sync_streaming_dynamic", s.prefetchVsSyncStreamingDynamic},
          {"ratio_interpolated_vs_nearest_dynamic", s.interpolatedVsNearestDynamic},
          {"ratio_phase_grid_vs_union_dynamic", s.phaseGridVsUnionDynamic}};
}

void printCineRow(const CineRecord& r) {
  std::printf("%-12s %-19s %-8s %6d %9.2f %8.2f %9.2f %7d %10.1f %8.1f %6.3f %6.2f",
              r.dataset.c_str(), r.mapper.c_str(), r.mode.c_str(), r.phases, r.ms, r.fps(),
              r.msUpload, r.uploads, r.gpuBytes / 1048576.0, r.stateBytes / 1048576.0,
              r.emptyBlocks, r.rmseVsReference);
  if (r.rmseVsUnionGrid >= 0) std::printf("  rmse vs union grid %.3f", r.rmseVsUnionGrid);
  std::printf("\n");
  std::fflush(stdout);
}

void printCineSummary(const CineSummary& s) {
  std::printf(
      "\n%s: dynamic/static hwrc %.2fx, hwrc/vtk-swap dynamic %.2fx, hwrc/vtk-visibility dynamic "
      "%.2fx, dynamic/static streaming %.2fx, streaming prefetched/synchronous dynamic %.2fx, "
      "interpolated/nearest dynamic %.2fx, phase grid/union grid dynamic %.2fx\n",
      s.dataset.c_str(), s.dynamicVsStaticHwrc, s.hwrcVsVtkSwapDynamic,
      s.hwrcVsVtkVisibilityDynamic, s.dynamicVsStaticStreaming, s.prefetchVsSyncStreamingDynamic,
      s.interpolatedVsNearestDynamic, s.phaseGridVsUnionDynamic);
  const double mib = 1048576.0;
  std::printf(
      "  GPU memory (phase textures MiB + estimated mapper state MiB): hwrc %.1f + %.1f, "
      "vtk-swap %.1f + %.1f, vtk-visibility %.1f + %.1f\n",
      s.gpuBytesHwrc / mib, s.stateBytesHwrc / mib, s.gpuBytesVtkSwap / mib,
      s.stateBytesVtkSwap / mib, s.gpuBytesVtkVisibility / mib, s.stateBytesVtkVisibility / mib);
}

// Per data set, static and dynamic fps of every mapper side by side.
void writeCinePlots(const std::vector<CineRecord>& records, const CineSuiteConfig& config,
                    const std::string& path) {
  for (std::size_t d = 0; d < config.datasets.size(); ++d) {
    const std::string& name = config.datasets[d].name;
    std::vector<std::string> mappers;
    PlotSeries still{"static", {}, {}}, moving{"dynamic", {}, {}};
    for (const auto& r : records) {
      if (r.dataset != name) continue;
      if (std::find(mappers.begin(), mappers.end(), r.mapper) == mappers.end()) {
        mappers.push_back(r.mapper);
        still.y.push_back(0);
        moving.y.push_back(0);
      }
      (r.mode == "static" ? still : moving).y.back() = r.fps();
    }
    const std::string file = plotFile(path, d, name);
    writeBenchmarkBars(mappers, {still, moving},
                       {"4d: " + name + " (" + std::to_string(config.width) + "x" +
                            std::to_string(config.height) + "), static against dynamic",
                        "", "frames per second", false, false, 1000, 600},
                       file);
    std::cerr << "bench: wrote " << file << "\n";
  }
}

int runCineBench(const ArgParser& args, bool json) {
  CineSuiteConfig config = CineSuiteConfig::standard(args.has("large"));
  applyCineOverrides(args, config);
  if (!json)
    std::printf("%-12s %-19s %-8s %6s %9s %8s %9s %7s %10s %8s %6s %6s\n", "dataset", "mapper",
                "mode", "phases", "ms", "fps", "ms_upload", "uploads", "gpu_MiB", "state_MiB",
                "empty", "rmse");
  const auto records = runCineSuite(
      config,
      [&](const CineRecord& r) {
        if (json)
          std::cout << cineJson(r).dump() << std::endl;
        else
          printCineRow(r);
      },
      [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  for (const auto& d : config.datasets) {
    const auto s = summarizeCine(records, d.name);
    if (json)
      std::cout << cineSummaryJson(s).dump() << std::endl;
    else
      printCineSummary(s);
  }
  if (auto plot = args.value("plot")) writeCinePlots(records, config, *plot);
  return 0;
}

nlohmann::json interpolationJson(const InterpolationRecord& r) {
  return {{"suite", "interpolation"},
          {"time", r.time},
          {"phase", r.first},
          {"weight", r.weight},
          {"hu_rmse_phase", r.huPhase},
          {"hu_rmse_nearer", r.huNearer},
          {"hu_rmse_blend", r.huBlend},
          {"image_rmse_phase", r.imagePhase},
          {"image_rmse_nearer", r.imageNearer},
          {"image_rmse_blend", r.imageBlend}};
}

int runInterpolationBench(const ArgParser& args, bool json) {
  InterpolationSuiteConfig config;
  config.phantom = args.value("phantom", config.phantom);
  config.phases = args.integer("phases", config.phases);
  if (auto size = args.value("size")) {
    const Size s = parseSize(*size, 8, 8192);
    config.width = s.width;
    config.height = s.height;
  }
  config.picture = args.value("plot", "");
  if (!json)
    std::printf(
        "%6s %5s %5s | %-26s | %-26s | %-35s\n%6s %5s %5s | %8s %8s %8s | %8s %8s %8s | "
        "%8s %8s %8s %8s\n",
        "", "", "", "HU RMSE vs true heart", "image RMSE vs true heart (/255)",
        "change from previous time (/255)", "t", "k", "w", "phase k", "nearer", "blend", "phase k",
        "nearer", "blend", "phase k", "nearer", "blend", "truth");
  InterpolationSummary s;
  runInterpolationSuite(
      config,
      [&](const InterpolationRecord& r) {
        if (json)
          std::cout << interpolationJson(r).dump() << std::endl;
        else
          std::printf(
              "%6.3f %5d %5.2f | %8.2f %8.2f %8.2f | %8.3f %8.3f %8.3f | %8.3f %8.3f %8.3f %8.3f\n",
              r.time, r.first, r.weight, r.huPhase, r.huNearer, r.huBlend, r.imagePhase,
              r.imageNearer, r.imageBlend, r.stepPhase, r.stepNearer, r.stepBlend, r.stepTruth);
      },
      [](const std::string& line) { std::cerr << "bench: " << line << "\n"; }, s);
  if (json)
    std::cout
        << nlohmann::json{{"suite", "interpolation"},           {"summary", true},
                          {"hu_rmse_phase", s.huPhase},         {"hu_rmse_nearer", s.huNearer},
                          {"hu_rmse_blend", s.huBlend},         {"image_rmse_phase", s.imagePhase},
                          {"image_rmse_nearer", s.imageNearer}, {"image_rmse_blend", s.imageBlend},
                          {"picture_time", s.pictureTime}}
               .dump()
        << std::endl;
  else
    std::printf(
        "\nmean over the in-between times: HU RMSE phase k %.2f, nearer %.2f, blend %.2f; "
        "image RMSE phase k %.3f, nearer %.3f, blend %.3f (/255)\n"
        "largest frame-to-frame change (/255): phase k %.3f, nearer %.3f, blend %.3f, "
        "true heart %.3f\n",
        s.huPhase, s.huNearer, s.huBlend, s.imagePhase, s.imageNearer, s.imageBlend, s.maxStepPhase,
        s.maxStepNearer, s.maxStepBlend, s.maxStepTruth);
  return 0;
}

int runFloorBench(const ArgParser& args, bool json) {
  FloorSuiteConfig config =
      FloorSuiteConfig::standard(args.value("head", ".cache/samples/cranium/cranium.mhd"));
  RaycastSuiteConfig o;  // the raycast suite's --size, --steps, --datasets, --mappers
  o.datasets = config.datasets;
  o.steps = config.steps;
  o.width = config.width;
  o.height = config.height;
  applyOverrides(args, o);
  config.datasets = o.datasets;
  config.steps = o.steps;
  config.width = o.width;
  config.height = o.height;
  config.mappers = o.mappers;
  const auto print = [&](const auto& r) {
    std::cout << (json ? r.toJson() : r.toText()) << std::endl;
  };
  runFloorSuite(config, print, print, print,
                [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  return 0;
}

int runBench(const std::vector<std::string>& argv) {
  const ArgParser args(argv,
                       {"suite", "plot", "size", "views", "repeats", "steps", "mappers", "presets",
                        "datasets", "head", "from", "frames", "phantom", "phases", "jitter", "ert",
                        "rows", "nan", "stereo-preset"},
                       {"json", "large"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const bool json = args.has("json");
  if (args.value("suite", "") == "4d") return runCineBench(args, json);
  if (args.value("suite", "") == "interpolation") return runInterpolationBench(args, json);
  if (args.value("suite", "") == "floors") return runFloorBench(args, json);
  if (args.value("suite", "") == "mpr") return runMprBench(args, json);
  if (args.value("suite", "") == "multires") return runMultiresBench(args, json);
  if (args.value("suite", "") == "stereo") return runStereoBench(args, json);
  const auto emit = [&](const BenchmarkRecord& r) {
    if (json)
      std::cout << r.toJson() << std::endl;
    else
      printRow(r);
  };
  if (!json)
    std::printf("%-20s %-8s %6s %9s %8s %7s %7s %6s %-6s %6s\n", "dataset", "mapper", "step", "ms",
                "fps", "rmse", "max", "psnr", "jitter", "ert");
  std::vector<BenchmarkRecord> records;
  std::string suite = args.value("suite", "raycast");
  RaycastSuiteConfig config;
  if (auto from = args.value("from")) {
    records = readBenchmarkRecords(*from);
    if (!records.empty()) suite = records.front().suite;
    if (suite == "quick") config = RaycastSuiteConfig::quick();
    for (const auto& r : records) emit(r);
  } else {
    if (suite == "quick")
      config = RaycastSuiteConfig::quick();
    else if (suite == "raycast") {
      const std::string head = args.value("head", ".cache/samples/cranium/cranium.mhd");
      // A data set asked for is never dropped silently: a named one must exist, the default is
      // reported missing.
      if (!std::filesystem::exists(head)) {
        if (args.has("head")) throw std::runtime_error("--head " + head + ": no such file");
        std::cerr << "bench: the head CT " << head
                  << " is missing: its rows are left out (run scripts/fetch-sample-data.sh or "
                     "give --head PATH)\n";
      }
      config = RaycastSuiteConfig::full(head);
    } else
      throw UsageError(
          "unknown suite '" + suite +
          "' (known: raycast, quick, 4d, interpolation, floors, mpr, multires, stereo)");
    applyOverrides(args, config);
    records = runRaycastSuite(
        config, emit, [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  }
  std::vector<std::string> sets;
  for (const auto& r : records)
    if (std::find(sets.begin(), sets.end(), r.dataset) == sets.end()) sets.push_back(r.dataset);
  for (const auto& d : sets) {
    const auto s = summaryOf(records, d, config, suite);
    if (json)
      std::cout << s.dump() << std::endl;
    else
      printSummary(s, config);
  }
  if (auto plot = args.value("plot")) writePlots(records, sets, *plot, suite);
  return 0;
}

}  // namespace
}  // namespace cardio

CARDIO4D_COMMAND("bench", "speed against error of every mapper (raycast, quick); 4D cine fps (4d)",
                 cardio::runBench);
