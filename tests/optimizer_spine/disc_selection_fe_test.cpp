// The disc term on the coarse FE spine (one evaluation): the evaluator reports every disc with its region
// from the anatomy data, and the objective's selection picks the lumbar maximum by default.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "seatpan/app/model_evaluator.hpp"
#include "seatpan/optimizer/objective.hpp"

using namespace seatpan;

TEST(DiscSelectionFe, LumbarIsTheMaxOfL1L2ToL5S1AndAllIsTheMaxOfEveryDisc) {
  app::JobSpec spec;  // fe, coarse, m50
  app::ModelEvaluator model(spec);
  const optimizer::Metrics m = model.evaluate(optimizer::DesignPoint{{10.0}});
  ASSERT_EQ(m.discs.size(), 23u);  // C2-C3 ... L5-S1

  std::set<std::string> lumbar;
  double lumbar_max = 0.0, all_max = 0.0;
  for (const auto& d : m.discs) {
    if (d.region == "lumbar") {
      lumbar.insert(d.level);
      lumbar_max = std::max(lumbar_max, d.max_mpa);
    }
    all_max = std::max(all_max, d.max_mpa);
  }
  EXPECT_EQ(lumbar, (std::set<std::string>{"L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"}));

  const auto worst_lumbar = optimizer::DiscSelection{"lumbar"}.worst(m);
  ASSERT_TRUE(worst_lumbar);
  EXPECT_TRUE(lumbar.contains(worst_lumbar->level));
  EXPECT_DOUBLE_EQ(worst_lumbar->max_mpa, lumbar_max);
  EXPECT_DOUBLE_EQ(optimizer::DiscSelection{"all"}.worst(m)->max_mpa, all_max);
  EXPECT_DOUBLE_EQ(optimizer::DiscSelection{"L4-L5"}.worst(m)->max_mpa,
                   std::find_if(m.discs.begin(), m.discs.end(), [](const auto& d) {
                     return d.level == "L4-L5";
                   })->max_mpa);
  std::printf("10 deg coarse: lumbar max %.4f MPa at %s, all max %.4f MPa at %s\n", lumbar_max,
              worst_lumbar->level.c_str(), all_max, optimizer::DiscSelection{"all"}.worst(m)->level.c_str());

  // The default objective's pressure term is that lumbar maximum over 0.46 MPa.
  optimizer::Objective j({0.0, 1.0});
  j.bind(optimizer::DesignPoint{{10.0}}, m);
  EXPECT_DOUBLE_EQ(j.evaluate(m).value, lumbar_max / optimizer::kDiscPressureReferenceMpa);
  // C1-C2 is a joint without a disc: refused by name.
  EXPECT_THROW(optimizer::DiscSelection{"C1-C2"}.worst(m), std::invalid_argument);
}
