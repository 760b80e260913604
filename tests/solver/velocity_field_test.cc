// Tests of the induced-velocity entry point (velocity_field.h): method selection, the
// single-precision kernel's error against double (seed eq. 2.3 in float), options validation.
#include "rotorwake/solver/velocity_field.h"

#include <gtest/gtest.h>
#include <omp.h>

#include "helical_wake.h"

namespace rotorwake::solver {
namespace {

using testing::MakeHelicalWake;
using testing::MaxRelativeError;
using testing::RandomSubset;
using testing::RmsRelativeError;

VelocityArrays Evaluate(const SegmentArrays& s, const PointArrays& t, const FieldOptions& o) {
  VelocityArrays v;
  v.resize(t.size());
  EvaluateInducedVelocity(s, t, CoreModel::kVatistas2, o, &v);
  return v;
}

VelocityArrays Direct(const SegmentArrays& s, const PointArrays& t) {
  VelocityArrays v;
  v.resize(t.size());
  AddInducedVelocity(s, t, CoreModel::kVatistas2, &v);
  return v;
}

TEST(VelocityField, AutoIsTheDirectSweepBitForBitOnWakeSizedProblems) {
  // kAuto below its threshold must be AddInducedVelocity itself (exact: same bits), and it adds
  // to what `out` holds.
  SegmentArrays s;
  PointArrays t;
  MakeHelicalWake(3000, &s, &t);
  const FieldOptions o;
  ASSERT_EQ(ResolveFieldMethod(o, s.size(), t.size()), FieldMethod::kDirect);
  VelocityArrays v;
  v.resize(t.size());
  v.x.assign(t.size(), 1.0);
  EvaluateInducedVelocity(s, t, CoreModel::kVatistas2, o, &v);
  VelocityArrays ref;
  ref.resize(t.size());
  ref.x.assign(t.size(), 1.0);
  AddInducedVelocity(s, t, CoreModel::kVatistas2, &ref);
  EXPECT_EQ(v.x, ref.x);
  EXPECT_EQ(v.y, ref.y);
  EXPECT_EQ(v.z, ref.z);
}

TEST(VelocityField, AutoSwitchesToTheTreeAboveItsThreshold) {
  FieldOptions o;
  o.auto_tree_min_interactions = 1000;
  EXPECT_EQ(ResolveFieldMethod(o, 10, 99), FieldMethod::kDirect);
  EXPECT_EQ(ResolveFieldMethod(o, 10, 100), FieldMethod::kTree);
  o.method = FieldMethod::kDirect;
  EXPECT_EQ(ResolveFieldMethod(o, 1000, 1000), FieldMethod::kDirect);
  // Through the entry point: tree (not bitwise direct) but within the default's 1e-4.
  o.method = FieldMethod::kAuto;
  SegmentArrays s;
  PointArrays m;
  MakeHelicalWake(6000, &s, &m);
  const PointArrays t = RandomSubset(m, 1000);
  const VelocityArrays tree = Evaluate(s, t, o), ref = Direct(s, t);
  EXPECT_NE(tree.x, ref.x);
  EXPECT_LT(RmsRelativeError(tree, ref), 1e-4);
}

TEST(VelocityField, SinglePrecisionErrorIsBoundedAlsoFarFromTheOrigin) {
  // Float kernel against double on a 2e4-segment helical wake, 2000 markers as targets. Bound:
  // the kernel's l·r1/|r1| − l·r2/|r2| cancels by ≈ |r|/l (≤ ~100 here), so per segment the
  // error is ~ ε_f·|r|/l ≈ 6e-8 · 100; chunks are summed in double. Stated bound: RMS ≤ 1e-5,
  // worst target ≤ 5e-5 (measured 1.6e-6 and 7e-6). The same wake moved 1000 R from the origin
  // must meet the same bound: coordinates are made relative to the wake's centre in double.
  SegmentArrays s;
  PointArrays m;
  MakeHelicalWake(20000, &s, &m);
  PointArrays t = RandomSubset(m, 2000);
  FieldOptions single;
  single.method = FieldMethod::kDirect;
  single.precision = FieldPrecision::kSingle;
  for (double shift : {0.0, 1000.0}) {
    for (auto* v : {&s.ax, &s.bx}) {
      for (double& x : *v) x += shift;
    }
    for (double& x : t.x) x += shift;
    const VelocityArrays ref = Direct(s, t), v = Evaluate(s, t, single);
    EXPECT_LT(RmsRelativeError(v, ref), 1e-5) << "shift " << shift;
    EXPECT_LT(MaxRelativeError(v, ref), 5e-5) << "shift " << shift;
  }
}

TEST(VelocityField, TreeWithSinglePrecisionNearFieldStaysWithinTheTreeTolerance) {
  // kTree + kSingle: float near field about each target block's centre, double far field. The
  // float error (≤ 1e-5, previous test) adds to the tree's ≤ 1e-4 (segment_tree_test.cc).
  SegmentArrays s;
  PointArrays m;
  MakeHelicalWake(20000, &s, &m);
  const PointArrays t = RandomSubset(m, 2000);
  FieldOptions o;
  o.method = FieldMethod::kTree;
  o.precision = FieldPrecision::kSingle;
  EXPECT_LT(RmsRelativeError(Evaluate(s, t, o), Direct(s, t)), 1.1e-4);
}

TEST(VelocityField, EveryMethodGivesTheSameBitsOnOneAndTwoThreads) {
  SegmentArrays s;
  PointArrays t;
  MakeHelicalWake(4000, &s, &t);
  for (FieldMethod method : {FieldMethod::kDirect, FieldMethod::kTree}) {
    for (FieldPrecision precision : {FieldPrecision::kDouble, FieldPrecision::kSingle}) {
      FieldOptions o;
      o.method = method;
      o.precision = precision;
      const int saved = omp_get_max_threads();
      omp_set_num_threads(1);
      const VelocityArrays one = Evaluate(s, t, o);
      omp_set_num_threads(2);
      const VelocityArrays two = Evaluate(s, t, o);
      omp_set_num_threads(saved);
      EXPECT_EQ(one.x, two.x);
      EXPECT_EQ(one.y, two.y);
      EXPECT_EQ(one.z, two.z);
    }
  }
}

TEST(VelocityField, EmptyInputsAddNothing) {
  SegmentArrays none, one;
  one.push_back({0, 0, 0}, {1, 0, 0}, 1.0, 0.1);
  PointArrays t;
  t.push_back({0.5, 1.0, 0.0});
  for (FieldMethod method : {FieldMethod::kAuto, FieldMethod::kDirect, FieldMethod::kTree}) {
    for (FieldPrecision precision : {FieldPrecision::kDouble, FieldPrecision::kSingle}) {
      FieldOptions o;
      o.method = method;
      o.precision = precision;
      VelocityArrays v;
      v.resize(1);
      EvaluateInducedVelocity(none, t, CoreModel::kScully, o, &v);
      EXPECT_EQ(v.at(0), Eigen::Vector3d::Zero());
      VelocityArrays empty;
      EvaluateInducedVelocity(one, PointArrays{}, CoreModel::kScully, o, &empty);
      EXPECT_EQ(empty.size(), 0u);
    }
  }
}

TEST(VelocityField, OptionsValidationNamesTheKeyAndTheAllowedValues) {
  FieldOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error));
  o.tree_opening_angle = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("numerics.biot_savart.tree_opening_angle"), std::string::npos);
  EXPECT_NE(error.find("(0, 1]"), std::string::npos);
  o.tree_opening_angle = 1.5;
  EXPECT_FALSE(o.IsValid(&error));
  o.tree_opening_angle = 0.5;
  o.multipole_order = 4;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("numerics.biot_savart.multipole_order"), std::string::npos);
  EXPECT_NE(error.find("0, 1, 2 or 3"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::solver
