// Parameter tables and validation: every parameter of every component is rejected, by name,
// when its value is outside its range; defaults are valid; the table round-trips values.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/sim/metrics.hpp"

using namespace pioneer_tracking;

TEST(Range, ContainsAndPrints) {
  EXPECT_TRUE(Range::open(0, 1).contains(0.5));
  EXPECT_FALSE(Range::open(0, 1).contains(0.0));
  EXPECT_FALSE(Range::open(0, 1).contains(1.0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_TRUE(Range::closedOpen(0, 1).contains(0.0));
  EXPECT_FALSE(Range::closedOpen(0, 1).contains(1.0));
  EXPECT_TRUE(Range::openClosed(0, 1).contains(1.0));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e300));
  EXPECT_FALSE(Range::finite().contains(NAN));
  EXPECT_FALSE(Range::finite().contains(INFINITY));
  EXPECT_EQ(Range::open(0, 1).str(), "(0, 1)");
  EXPECT_EQ(Range::closedOpen(0, 1).str(), "[0, 1)");
  EXPECT_EQ(Range::positive().str(), "(0, +inf)");
  EXPECT_EQ(Range::finite().str(), "any finite value");
  EXPECT_EQ(formatValue(0.9), "0.9");
  EXPECT_EQ(formatValue(NAN), "nan");
  EXPECT_EQ(formatValue(10.0), "10");
  EXPECT_EQ(Range::openClosed(0, 10).str(), "(0, 10]");
}

TEST(ParamError, MessageNamesParameterValueAndRange) {
  ControllerParams p;
  p.k_x = 1.5;
  const ParamErrors e = p.validate();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].message(), "parameter 'k_x' = 1.5 is out of range: allowed (0, 1)");
  try {
    LinearAlgebraController c(p);
    FAIL();
  } catch (const InvalidParameter& ex) {
    EXPECT_EQ(std::string(ex.what()), e[0].message());
    EXPECT_EQ(ex.errors().size(), 1u);
  }
}

TEST(ParamTable, DefaultsAndPresetsValidate) {
  EXPECT_TRUE(ControllerParams{}.validate().empty());
  EXPECT_TRUE(ControllerParams::paperPreset().validate().empty());
  EXPECT_TRUE(ControllerParams::defaults().validate().empty());
  EXPECT_TRUE(ModelParams{}.validate().empty());
  EXPECT_TRUE(MetricsParams{}.validate().empty());
}

TEST(ParamTable, PaperPresetIsAsPinned) {
  const ControllerParams p = ControllerParams::paperPreset();
  EXPECT_EQ(p.k_x, 0.9);
  EXPECT_EQ(p.k_y, 0.9);
  EXPECT_EQ(p.k_psi, 0.0);
  EXPECT_EQ(p.k_u, 1.0);
  EXPECT_EQ(p.k_omega, 1.0);
  EXPECT_EQ(p.period, 0.1);
  EXPECT_EQ(p.model.a, 0.2);
  EXPECT_EQ(p.u_max, 0.6);
  EXPECT_NEAR(p.omega_max, 60.0 * M_PI / 180.0, 1e-15);
  // The law as printed: none of the options beyond the paper.
  EXPECT_FALSE(p.mid_heading || p.predict_step || p.exact_inverse || p.estimate_latency ||
               p.estimate_response || p.estimate_disturbance || p.adaptive);
  EXPECT_EQ(p.latency, 0.0);
  // The default runs the improved law, and does not reverse.
  const ControllerParams d = ControllerParams::defaults();
  EXPECT_TRUE(d.mid_heading && d.predict_step && d.exact_inverse && d.estimate_latency &&
              d.estimate_response);
  EXPECT_FALSE(d.allow_reverse);
}

TEST(ParamTable, NamesAreUniqueAndDocumented) {
  std::set<std::string> names;
  for (const auto& s : ControllerParams::params()) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
  }
  // The nested model parameters are there under their prefix.
  EXPECT_NE(findParam(ControllerParams::params(), "model/a"), nullptr);
  EXPECT_NE(findParam(ControllerParams::params(), "model/theta6"), nullptr);
  EXPECT_EQ(findParam(ControllerParams::params(), "theta6"), nullptr);
}

TEST(ParamTable, GetSetRoundTrip) {
  ControllerParams p;
  for (const auto& s : ControllerParams::params()) {
    const double v =
        s.type == ParamType::kBool || s.type == ParamType::kEnum || s.type == ParamType::kInt ? 1.0
                                                                                              : 0.5;
    s.set(p, v);
    EXPECT_EQ(s.get(p), v) << s.name;
  }
  EXPECT_EQ(p.model.theta.theta3, 0.5);
  EXPECT_TRUE(p.kinematic_only);
}

// Every numeric parameter of every table: NaN, ±Inf and a value just outside each bound are
// rejected with the parameter's name in the message; a bool must be 0 or 1.
template <class T>
void expectEveryBadValueRejected(const ParamTable<T>& table) {
  for (const auto& s : table) {
    std::vector<double> bad = {NAN, INFINITY, -INFINITY};
    if (s.type == ParamType::kBool) {
      bad.push_back(0.5);
      bad.push_back(2.0);
    } else {
      const Range& r = s.range;
      // An int member holds whole numbers: the nearest outside is one away.
      const double eps = s.type == ParamType::kInt ? 1.0 : 1e-9;
      if (r.lo_kind == Bound::kInclusive) bad.push_back(r.lo - eps);
      if (r.lo_kind == Bound::kExclusive) bad.push_back(r.lo);
      if (r.hi_kind == Bound::kInclusive) bad.push_back(r.hi + eps);
      if (r.hi_kind == Bound::kExclusive) bad.push_back(r.hi);
    }
    for (double v : bad) {
      T obj{};
      s.set(obj, v);
      if (s.type == ParamType::kBool) {
        // A bool member cannot hold 0.5 or NaN: check the value check itself.
        EXPECT_FALSE(valueFits(s.type, s.range, v)) << s.name;
        continue;
      }
      const ParamErrors e = validateTable(obj, table);
      ASSERT_EQ(e.size(), 1u) << s.name << " = " << v;
      EXPECT_EQ(e[0].name, s.name);
      EXPECT_NE(e[0].message().find("'" + s.name + "'"), std::string::npos) << e[0].message();
      EXPECT_NE(e[0].message().find(e[0].allowed), std::string::npos) << e[0].message();
    }
  }
}

TEST(ParamTable, EveryInvalidControllerParameterRejected) {
  expectEveryBadValueRejected(ControllerParams::params());
}
TEST(ParamTable, EveryInvalidModelParameterRejected) {
  expectEveryBadValueRejected(ModelParams::params());
}
TEST(ParamTable, EveryInvalidMetricsParameterRejected) {
  expectEveryBadValueRejected(MetricsParams::params());
}

// The rules of the issue, spelled out: a > 0, To > 0, θ finite with θ1, θ2 > 0, limits > 0.
TEST(ParamTable, SpecificRules) {
  auto rejects = [](auto mutate, const std::string& name) {
    ControllerParams p;
    mutate(p);
    const ParamErrors e = p.validate();
    return e.size() == 1 && e[0].name == name;
  };
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.model.a = 0.0; }, "model/a"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.period = 0.0; }, "period"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.period = -0.1; }, "period"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.model.theta.theta1 = 0.0; }, "model/theta1"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.model.theta.theta2 = -1.0; }, "model/theta2"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.model.theta.theta4 = NAN; }, "model/theta4"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.u_max = 0.0; }, "u_max"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.omega_max = -1.0; }, "omega_max"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.k_u = 0.0; }, "k_u"));
  EXPECT_TRUE(rejects([](ControllerParams& p) { p.k_psi = 1.0; }, "k_psi"));
  // Negative θ3, θ5 are legal (the nominal set has them).
  ControllerParams ok;
  ok.model.theta.theta3 = -5.0;
  ok.model.theta.theta5 = 5.0;
  EXPECT_TRUE(ok.validate().empty());
  // Several bad values: all reported.
  ControllerParams bad;
  bad.k_x = 2.0;
  bad.u_max = NAN;
  EXPECT_EQ(bad.validate().size(), 2u);
}
