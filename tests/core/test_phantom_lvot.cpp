// The phantom's `lvot=open` option: an extra blood channel from the LV to the aortic root while
// the LV ejects (5-35 % of R-R), clear of the other cavities, leaving the chamber volumes as
// they were.
#include <gtest/gtest.h>

#include "core/phantom/HeartPhantom.h"

namespace {

using namespace cardio;

TEST(PhantomLvot, ParsesOpenAndClosedAndRefusesOtherValues) {
  EXPECT_FALSE(PhantomOptions::parse("size=32").aorticValveOpen);
  EXPECT_TRUE(PhantomOptions::parse("size=32,lvot=open").aorticValveOpen);
  EXPECT_FALSE(PhantomOptions::parse("lvot=closed").aorticValveOpen);
  try {
    PhantomOptions::parse("lvot=ajar");
    FAIL() << "lvot=ajar accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lvot"), std::string::npos) << e.what();
  }
}

TEST(PhantomLvot, ChannelOnlyDuringEjectionAndClearOfTheOtherCavities) {
  for (double t : {0.0, 0.04, 0.36, 0.5, 0.9})
    EXPECT_EQ(PhantomAnatomy(t, 0.6, true).solids().size(),
              PhantomAnatomy(t, 0.6, false).solids().size())
        << t;
  for (double ef : {0.3, 0.7})
    for (double t : {0.1, 0.2, 0.3}) {
      const PhantomAnatomy open(t, ef, true), closed(t, ef, false);
      ASSERT_EQ(open.solids().size(), closed.solids().size() + 1);
      for (const auto& c : closed.chambers())
        EXPECT_DOUBLE_EQ(open.chamber(c.name).volumeMl, c.volumeMl);
      // The channel is the first cavity solid, just below the four chambers.
      const PhantomSolid& channel = open.solids()[open.solids().size() - 5];
      int inside = 0, inLv = 0;
      for (double x = channel.lower()[0]; x <= channel.upper()[0]; x += 0.5)
        for (double y = channel.lower()[1]; y <= channel.upper()[1]; y += 0.5)
          for (double z = channel.lower()[2]; z <= channel.upper()[2]; z += 0.5) {
            const Vec3 p{x, y, z};
            if (!channel.contains(p)) continue;
            ++inside;
            inLv += open.chamber("LV").cavity.contains(p);
            for (const char* other : {"RV", "LA", "RA"})
              ASSERT_GT(open.chamber(other).cavity.bound(p), 2.0) << other << " at t " << t;
          }
      EXPECT_GT(inLv, 0);           // it opens out of the LV
      EXPECT_GT(inside - inLv, 0);  // and runs beyond it
    }
}

}  // namespace
