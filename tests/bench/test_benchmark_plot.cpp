#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdio>
#include <filesystem>

#include "bench/BenchmarkPlot.h"

using namespace cardio;

static int countColour(vtkImageData* image, int r, int g, int b) {
  int dims[3];
  image->GetDimensions(dims);
  int n = 0;
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      if (std::abs(p[0] - r) < 8 && std::abs(p[1] - g) < 8 && std::abs(p[2] - b) < 8) ++n;
    }
  return n;
}

TEST(BenchmarkPlot, DrawsOneColouredLinePerSeriesOnLogAxes) {
  const auto path = std::filesystem::temp_directory_path() / "cardio4d_plot_test.png";
  std::filesystem::remove(path);
  writeBenchmarkPlot({{"hwrc", {0.1, 0.5, 2.0}, {300, 120, 40}}, {"softrc", {0.2, 1.0}, {5, 2}}},
                     {"speed vs error", "RMSE (1/255)", "fps", true, true, 400, 300},
                     path.string());
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 400);
  EXPECT_EQ(dims[1], 300);
  EXPECT_GT(countColour(reader->GetOutput(), 31, 119, 180), 30);  // first series' blue
  EXPECT_GT(countColour(reader->GetOutput(), 214, 39, 40), 30);   // second series' red
  std::filesystem::remove(path);
}

TEST(BenchmarkPlot, DrawsGroupedBarsInEachSeriesColour) {
  const auto path = std::filesystem::temp_directory_path() / "cardio4d_bars_test.png";
  std::filesystem::remove(path);
  writeBenchmarkBars({"hwrc", "vtk-swap"}, {{"static", {}, {10, 8}}, {"dynamic", {}, {9.5, 3}}},
                     {"4d", "", "fps", false, false, 400, 300}, path.string());
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  // Bars fill areas: far more pixels of each colour than a line would.
  const int blue = countColour(reader->GetOutput(), 31, 119, 180);
  const int red = countColour(reader->GetOutput(), 214, 39, 40);
  EXPECT_GT(blue, 2000);
  EXPECT_GT(red, 1000);
  // The dynamic bars (9.5 + 3) cover less than the static ones (10 + 8).
  EXPECT_LT(red, blue);
  std::filesystem::remove(path);
}

TEST(BenchmarkPlot, UnwritablePathIsAnError) {
  EXPECT_THROW(writeBenchmarkPlot({}, {}, "/nonexistent-dir/plot.png"), std::runtime_error);
  EXPECT_THROW(writeBenchmarkBars({"a"}, {}, {}, "/nonexistent-dir/bars.png"), std::runtime_error);
}
