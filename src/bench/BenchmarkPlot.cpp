#include "bench/BenchmarkPlot.h"

#include "render/SharedXDisplay.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace cardio {

namespace {
const unsigned char kPalette[][3] = {{31, 119, 180}, {214, 39, 40},   {44, 160, 44},
                                     {255, 127, 14}, {148, 103, 189}, {140, 86, 75}};

vtkSmartPointer<vtkTable> tableOf(const PlotSeries& s, bool logX, bool logY) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> x, y;
  x->SetName("x");
  y->SetName(s.name.c_str());
  table->AddColumn(x);
  table->AddColumn(y);
  // Log axes cannot show non-positive values: such points are left out, not clamped.
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if ((!logX || s.x[i] > 0) && (!logY || s.y[i] > 0) && std::isfinite(s.x[i]) &&
        std::isfinite(s.y[i]))
      points.emplace_back(s.x[i], s.y[i]);
  std::sort(points.begin(), points.end());
  table->SetNumberOfRows(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    table->SetValue(static_cast<vtkIdType>(i), 0, points[i].first);
    table->SetValue(static_cast<vtkIdType>(i), 1, points[i].second);
  }
  return table;
}
const unsigned char* paletteColour(std::size_t i) {
  return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

// A chart with title, legend and axis titles in an offscreen view of spec's size.
struct ChartView {
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;

  ChartView(const PlotSpec& spec, const std::string& pngPath) {
    if (!std::ofstream(pngPath)) throw std::runtime_error(pngPath + ": cannot write the plot");
    view->GetRenderer()->SetBackground(1, 1, 1);
    attachSharedXDisplay(view->GetRenderWindow());
    view->GetRenderWindow()->SetOffScreenRendering(1);
    view->GetRenderWindow()->SetSize(spec.width, spec.height);
    view->GetScene()->AddItem(chart);
    chart->SetTitle(spec.title);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(spec.xLabel);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(spec.yLabel);
    chart->GetAxis(vtkAxis::LEFT)->SetLogScale(spec.logY);
  }

  void write(const std::string& pngPath) {
    view->GetRenderWindow()->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(view->GetRenderWindow());
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(pngPath.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
  }
};
}  // namespace

void writeBenchmarkPlot(const std::vector<PlotSeries>& series, const PlotSpec& spec,
                        const std::string& pngPath) {
  ChartView out(spec, pngPath);
  vtkChartXY* chart = out.chart;
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(spec.logX);
  for (std::size_t i = 0; i < series.size(); ++i) {
    auto table = tableOf(series[i], spec.logX, spec.logY);
    if (table->GetNumberOfRows() == 0) continue;
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const unsigned char* c = paletteColour(i);
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0);
    vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
    points->SetInputData(table, 0, 1);
    points->SetColor(c[0], c[1], c[2], 255);
    points->SetLegendVisibility(false);
  }
  out.write(pngPath);
}

void writeBenchmarkBars(const std::vector<std::string>& categories,
                        const std::vector<PlotSeries>& series, const PlotSpec& spec,
                        const std::string& pngPath) {
  ChartView out(spec, pngPath);
  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> x;
  x->SetName("category");
  table->AddColumn(x);
  for (const auto& s : series) {
    vtkNew<vtkFloatArray> y;
    y->SetName(s.name.c_str());
    table->AddColumn(y);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(categories.size()));
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> labels;
  for (std::size_t c = 0; c < categories.size(); ++c) {
    table->SetValue(static_cast<vtkIdType>(c), 0, static_cast<double>(c + 1));
    ticks->InsertNextValue(static_cast<double>(c + 1));
    labels->InsertNextValue(categories[c]);
    for (std::size_t s = 0; s < series.size(); ++s) {
      const double v = c < series[s].y.size() && std::isfinite(series[s].y[c]) ? series[s].y[c] : 0;
      table->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(s + 1), v);
    }
  }
  vtkAxis* bottom = out.chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetCustomTickPositions(ticks, labels);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(0.5, categories.size() + 0.5);
  for (std::size_t s = 0; s < series.size(); ++s) {
    vtkPlot* bars = out.chart->AddPlot(vtkChart::BAR);
    bars->SetInputData(table, 0, static_cast<vtkIdType>(s + 1));
    const unsigned char* c = paletteColour(s);
    bars->SetColor(c[0], c[1], c[2], 255);
  }
  out.write(pngPath);
}

}  // namespace cardio
