// Objective: weight validation, the fixed references, the NaN-metric rule, disc selection, extra terms.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seatpan/optimizer/objective.hpp"

namespace seatpan::optimizer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Metrics metrics(double s, double p) {
  Metrics m;
  m.stht_peak = s;
  if (!std::isnan(p)) m.discs = {{"L4-L5", "lumbar", p}};
  return m;
}

// A spine-like disc set: the thoracic disc is the most loaded, the lumbar ones less.
Metrics spine_like() {
  Metrics m;
  m.stht_peak = 1.5;
  m.discs = {{"C2-C3", "cervical", 0.30},
             {"T4-T5", "thoracic", 1.12},
             {"L1-L2", "lumbar", 0.41},
             {"L4-L5", "lumbar", 0.44},
             {"L5-S1", "lumbar", 0.43}};
  return m;
}

TEST(Objective, RejectsNegativeNonFiniteOrAllZeroWeightsAndBadReferences) {
  EXPECT_THROW(Objective({-1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Objective({1.0, -0.1}), std::invalid_argument);
  EXPECT_THROW(Objective({kNaN, 1.0}), std::invalid_argument);
  EXPECT_THROW(Objective({1.0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  EXPECT_THROW(Objective({0.0, 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(Objective({0.0, 1.0}));
  EXPECT_NO_THROW(Objective({1.0, 0.0}));
  EXPECT_THROW(Objective({1.0, 1.0}, DiscSelection{}, References{0.0, 0.46}), std::invalid_argument);
  EXPECT_THROW(Objective({1.0, 1.0}, DiscSelection{}, References{1.0, -1.0}), std::invalid_argument);
}

TEST(Objective, DividesEachTermByItsFixedReference) {
  Objective j({2.0, 3.0});
  EXPECT_THROW(j.evaluate(metrics(1, 1)), std::logic_error);  // not bound to a model yet
  j.bind(DesignPoint{{7.0}}, metrics(4.0, 0.8));
  // J = 2·S/1.0 + 3·P/0.46 (references.hpp), at any point.
  const ObjectiveValue v = j.evaluate(metrics(2.0, 0.4));
  EXPECT_DOUBLE_EQ(v.term("stht").contribution, 2.0 * 2.0 / kSthtReference);
  EXPECT_DOUBLE_EQ(v.term("pressure").contribution, 3.0 * 0.4 / kDiscPressureReferenceMpa);
  EXPECT_DOUBLE_EQ(v.value, 4.0 + 1.2 / 0.46);
  EXPECT_DOUBLE_EQ(*v.term("stht").value, 2.0);
  EXPECT_DOUBLE_EQ(v.term("pressure").reference, 0.46);
  EXPECT_DOUBLE_EQ(v.term("stht").reference, 1.0);
  EXPECT_THROW(v.term("nonexistent"), std::out_of_range);
  // The stated values: 1.0 = rigid transmission, 0.46 MPa = Wilke 1999 L4-L5 relaxed unsupported sitting.
  EXPECT_EQ(kSthtReference, 1.0);
  EXPECT_EQ(kDiscPressureReferenceMpa, 0.46);
}

TEST(Objective, JAtADesignDoesNotDependOnWhereTheObjectiveWasBound) {
  // The old normalisation divided by the value at the first point; with fixed references the point the
  // objective first saw changes nothing.
  Objective a({1.0, 1.0}), b({1.0, 1.0});
  a.bind(DesignPoint{{0.0}}, metrics(1.3, 0.7));
  b.bind(DesignPoint{{13.0}}, metrics(1.1, 0.5));
  const Metrics at = metrics(1.2, 0.6);
  EXPECT_EQ(a.evaluate(at).value, b.evaluate(at).value);
  EXPECT_DOUBLE_EQ(a.evaluate(at).value, 1.2 + 0.6 / 0.46);
}

TEST(Objective, ZeroWeightTermIsReportedButDoesNotContribute) {
  Objective j({1.0, 0.0});
  j.bind(DesignPoint{{0.0}}, metrics(2.0, kNaN));  // no discs, but the pressure weight is 0: no warning
  EXPECT_TRUE(j.warnings().empty());
  const ObjectiveValue v = j.evaluate(metrics(3.0, kNaN));
  EXPECT_DOUBLE_EQ(v.value, 3.0);
  EXPECT_FALSE(v.term("pressure").used);
  EXPECT_FALSE(v.term("pressure").value.has_value());
}

TEST(Objective, MissingMetricWithWeightIsDroppedWithAWarning) {
  Objective j({1.0, 1.0});
  j.bind(DesignPoint{{5.0}}, metrics(2.0, kNaN));  // a lumped model: no discs
  ASSERT_EQ(j.warnings().size(), 1u);
  EXPECT_NE(j.warnings()[0].find("pressure"), std::string::npos);
  EXPECT_NE(j.warnings()[0].find("dropped"), std::string::npos);
  EXPECT_DOUBLE_EQ(j.evaluate(metrics(1.0, kNaN)).value, 1.0);
}

TEST(Objective, NoUsableTermIsAnError) {
  Objective j({0.0, 1.0});
  EXPECT_THROW(j.bind(DesignPoint{{0.0}}, metrics(2.0, kNaN)), std::invalid_argument);
}

TEST(Objective, UsedMetricTurningNaNIsAnError) {
  Objective j({1.0, 1.0});
  j.bind(DesignPoint{{0.0}}, metrics(2.0, 1.0));
  EXPECT_THROW(j.evaluate(metrics(kNaN, 1.0)), std::runtime_error);
}

TEST(Objective, ExtraMetricJoinsAsATermWithItsOwnReference) {
  Objective j({1.0, 0.0});
  j.add_term(Objective::extra_term("iso2631_aw", 2.0, 0.5));
  EXPECT_THROW(j.add_term(Objective::extra_term("iso2631_aw", 1.0, 1.0)),
               std::invalid_argument);                                                        // duplicate
  EXPECT_THROW(j.add_term(Objective::extra_term("other", 1.0, 0.0)), std::invalid_argument);  // reference 0
  Metrics m = metrics(1.0, 1.0);
  m.extra["iso2631_aw"] = 0.25;
  j.bind(DesignPoint{{0.0}}, m);
  const ObjectiveValue v = j.evaluate(m);
  EXPECT_DOUBLE_EQ(v.term("extra:iso2631_aw").contribution, 2.0 * 0.25 / 0.5);
  EXPECT_DOUBLE_EQ(v.value, 2.0);
  EXPECT_THROW(j.add_term(Objective::extra_term("other", 1.0, 1.0)), std::invalid_argument);  // after bind
}

TEST(DiscSelection, LumbarIsTheDefaultAndPicksTheWorstLumbarDisc) {
  Objective j({0.0, 1.0});
  EXPECT_EQ(j.discs().name(), "lumbar");
  j.bind(DesignPoint{{0.0}}, spine_like());
  // Not T4-T5 (1.12 MPa, the worst of all): the lumbar maximum, L4-L5.
  EXPECT_DOUBLE_EQ(*j.evaluate(spine_like()).term("pressure").value, 0.44);
  EXPECT_EQ(DiscSelection{"lumbar"}.worst(spine_like())->level, "L4-L5");
}

TEST(DiscSelection, AllALevelOrARegionSelectTheirDiscs) {
  const Metrics m = spine_like();
  EXPECT_EQ(DiscSelection{"all"}.worst(m)->level, "T4-T5");
  EXPECT_DOUBLE_EQ(DiscSelection{"all"}.worst(m)->max_mpa, 1.12);
  EXPECT_EQ(DiscSelection{"L5-S1"}.worst(m)->level, "L5-S1");
  EXPECT_DOUBLE_EQ(DiscSelection{"L5-S1"}.worst(m)->max_mpa, 0.43);
  EXPECT_EQ(DiscSelection{"cervical"}.worst(m)->level, "C2-C3");
  Objective j({0.0, 1.0}, DiscSelection{"L1-L2"});
  j.bind(DesignPoint{{0.0}}, m);
  EXPECT_DOUBLE_EQ(j.evaluate(m).value, 0.41 / 0.46);
  // A model without discs: nothing to select (the term is dropped, not an error).
  EXPECT_FALSE(DiscSelection{"L4-L5"}.worst(Metrics{}).has_value());
}

TEST(DiscSelection, UnknownLevelIsRefusedWithAMessageNamingIt) {
  try {
    DiscSelection{"L9-L10"}.worst(spine_like());
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'L9-L10'"), std::string::npos) << what;
    EXPECT_NE(what.find("L5-S1"), std::string::npos) << what;   // lists the model's levels
    EXPECT_NE(what.find("lumbar"), std::string::npos) << what;  // and its regions
  }
  // Through the objective, at bind (the first metrics), even with the pressure weight 0.
  Objective j({1.0, 0.0}, DiscSelection{"L9-L10"});
  EXPECT_THROW(j.bind(DesignPoint{{0.0}}, spine_like()), std::invalid_argument);
  EXPECT_THROW(DiscSelection{""}, std::invalid_argument);
  EXPECT_THROW(DiscSelection{"L4 L5"}, std::invalid_argument);
}

}  // namespace
}  // namespace seatpan::optimizer
