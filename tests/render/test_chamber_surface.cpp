// The chamber surface of the 3D view encloses the volume the segmentation measured (no display
// needed: poly data only), per phase, for the LV and the RV of a small phantom, and the actor
// switches its poly data with the phase.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkFeatureEdges.h>
#include <vtkMapper.h>
#include <vtkMassProperties.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <iostream>

#include "core/analysis/ChamberSeedFinder.h"
#include "core/phantom/HeartPhantom.h"
#include "core/analysis/VentricularFunction.h"
#include "render/ChamberSurface.h"

namespace cardio {
namespace {

double enclosedMl(vtkPolyData* surface) {
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputData(surface);
  auto mass = vtkSmartPointer<vtkMassProperties>::New();
  mass->SetInputConnection(triangles->GetOutputPort());
  mass->Update();
  return mass->GetVolume() / 1000;
}

vtkIdType openEdges(vtkPolyData* surface) {
  auto edges = vtkSmartPointer<vtkFeatureEdges>::New();
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}

// Stated tolerance: the smoothed iso-surface encloses the summed fractions within 1.5 % (seen:
// at most 1 %, mostly slightly inside).
constexpr double kTolerance = 0.015;

TEST(ChamberSurface, EnclosesTheSegmentedVolumeInEveryPhase) {
  for (const std::string spec :
       {"size=96,phases=4", "dims=110x110x70,spacing=1.7x1.7x2.6,phases=3"}) {
    const PhaseSeries series = HeartPhantom(PhantomOptions::parse(spec)).generate();
    const ChamberSeedFinder finder(series.phase(0).volume);
    for (const std::string chamber : {"lv", "rv"}) {
      BloodPoolOptions options;
      options.keepMask = true;
      const auto seed = finder.seed(chamber);
      ASSERT_TRUE(seed) << spec << " " << chamber;
      const ChamberFunction f = VentricularFunction::measure(series, *seed, options);
      for (std::size_t k = 0; k < series.size(); ++k) {
        const auto surface = ChamberSurface::build(f.masks[k], series.geometry());
        ASSERT_GT(surface->GetNumberOfPolys(), 100) << spec << " " << chamber << " " << k;
        EXPECT_EQ(openEdges(surface), 0) << spec << " " << chamber << " phase " << k;
        const double ml = enclosedMl(surface);
        std::cout << spec << " " << chamber << " phase " << k << ": surface " << ml
                  << " ml, segmentation " << f.volumesMl[k] << " ml ("
                  << 100 * (ml / f.volumesMl[k] - 1) << " %)\n";
        EXPECT_NEAR(ml, f.volumesMl[k], kTolerance * f.volumesMl[k])
            << spec << " " << chamber << " phase " << k;
      }
    }
  }
}

TEST(ChamberSurface, TheActorShowsThePhaseAsked) {
  const PhaseSeries series = HeartPhantom(PhantomOptions::parse("size=96,phases=3")).generate();
  BloodPoolOptions options;
  options.keepMask = true;
  const auto seed = ChamberSeedFinder(series.phase(0).volume).seed("lv");
  ASSERT_TRUE(seed);
  const ChamberFunction f = VentricularFunction::measure(series, *seed, options);
  ChamberSurface surface;
  surface.setVisible(true);
  EXPECT_FALSE(surface.actor()->GetVisibility());  // nothing to show yet
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
  for (const auto& mask : f.masks)
    surfaces.push_back(ChamberSurface::build(mask, series.geometry()));
  surface.setSurfaces(surfaces);
  surface.setVisible(true);
  EXPECT_TRUE(surface.actor()->GetVisibility());
  EXPECT_EQ(surface.actor()->GetMapper()->GetInput(), surfaces[0].Get());
  surface.showPhase(2);
  EXPECT_EQ(surface.shownPhase(), 2u);
  EXPECT_EQ(surface.actor()->GetMapper()->GetInput(), surfaces[2].Get());
  surface.showPhase(7);  // past the end: unchanged
  EXPECT_EQ(surface.actor()->GetMapper()->GetInput(), surfaces[2].Get());
  BloodPoolMask empty;
  EXPECT_THROW(ChamberSurface::build(empty, series.geometry()), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
