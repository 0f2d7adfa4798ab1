#pragma once
// The phantom's anatomy at one instant of the R-R interval, as an ordered list of analytic
// solids (later solids take precedence) plus the four chamber cavities with their exact
// closed-form volumes. Chambers are ellipsoid caps and slabs (the RV a crescent between two
// coaxial ellipsoids) whose volumes integrate in closed form; every cavity is wrapped in at
// least 3 mm of myocardium that only cavities may override, so cavities never touch.
//
// Patient coordinates are LPS millimetres (x to the patient's left, y posterior, z superior),
// with the origin near the centre of the heart.
#include <string>
#include <vector>

#include "core/phantom/PhantomMotion.h"
#include "core/phantom/PhantomSolid.h"

namespace cardio {

struct PhantomChamber {
  std::string name;  // "LV", "RV", "LA", "RA"
  PhantomSolid cavity;
  double volumeMl = 0;
  double bloodHu = 0;
};

class PhantomAnatomy {
 public:
  // `rrFraction` in [0, 1): 0 is end-diastole (the R wave). With `aorticValveOpen`, a channel
  // of blood through the valve ring joins the LV outflow tract to the aortic root while the LV
  // ejects (the chamber volumes stay those of the cavities).
  PhantomAnatomy(double rrFraction, double ejectionFraction, bool aorticValveOpen = false);

  const std::vector<PhantomSolid>& solids() const { return solids_; }
  // The leading solids that never move (body, lungs, bone, pericardial fat).
  std::size_t staticCount() const { return staticCount_; }
  const std::vector<PhantomChamber>& chambers() const { return chambers_; }
  const PhantomChamber& chamber(const std::string& name) const;

  static constexpr double kAirHu = -1000, kLungHu = -850, kFatHu = -100, kBodyHu = 40;
  static constexpr double kMyocardiumHu = 100, kLeftBloodHu = 420, kRightBloodHu = 360;

 private:
  enum Layer { Body, Lung, Abdomen, Fat, Bone, Vessel, Coronary, Wall, Cavity, LayerCount };
  struct Heart;  // per-instant shape parameters in the heart's own frame
  static Heart heartAt(double rrFraction, double ejectionFraction);

  void add(Layer layer, PhantomSolid solid);
  void addThorax();
  void addChambers(const Heart& h);
  void addPericardialFat(const Heart& endDiastole);
  void addGreatVessels(const Heart& h);
  void addAorticValveOpening(const Heart& h);
  void addCoronaries(const Heart& h);
  void addTube(Layer layer, const std::vector<Vec3>& path, double radius, double hu);

  std::vector<std::vector<PhantomSolid>> layers_;
  std::vector<PhantomSolid> solids_;
  std::size_t staticCount_ = 0;
  std::vector<PhantomChamber> chambers_;
};

}  // namespace cardio
