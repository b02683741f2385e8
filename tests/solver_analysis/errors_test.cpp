// Ill-posed models stop with a message naming what is wrong, never a crash or NaN output.
#include <gtest/gtest.h>

#include <iostream>

#include "models.hpp"
#include "seatpan/fe/analysis/modal_analysis.hpp"
#include "seatpan/fe/analysis/static_analysis.hpp"
#include "seatpan/fe/analysis/stress_recovery.hpp"
#include "seatpan/fe/linear_solver.hpp"

using namespace seatpan::fe;
using namespace seatpan::fe::test;

namespace {
template <typename Error, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return {};
}
}  // namespace

TEST(Errors, UnconstrainedStaticModel) {
  Model model = spring_chain(5, 10.0, 0.001);
  model.fixed.erase(model.fixed.begin());  // free the base: the chain floats in z
  model.gravity = Vec3(0, 0, -9806.65);
  const auto msg = message_of<SingularModelError>([&] { static_analysis(model); });
  EXPECT_NE(msg.find("singular/unstable"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rigid-body"), std::string::npos) << msg;
  EXPECT_NE(msg.find("node "), std::string::npos) << msg;
  std::cout << "message: " << msg << "\n";
}

TEST(Errors, UnconstrainedLateralDofIsNamed) {
  Model model = spring_chain(3, 10.0, 0.001);
  model.fixed.pop_back();  // ux, uy of the masses now free with no stiffness
  const auto msg = message_of<SingularModelError>([&] { static_analysis(model); });
  EXPECT_NE(msg.find("singular/unstable"), std::string::npos) << msg;
  EXPECT_TRUE(msg.find(" ux") != std::string::npos || msg.find(" uy") != std::string::npos) << msg;
}

TEST(Errors, UnknownNodeSetInDofMask) {
  Model model = spring_chain(2, 10.0, 0.001);
  model.fixed.push_back({"pelvis/base", {true, true, true, false, false, false}});
  const auto msg = message_of<std::invalid_argument>([&] { System s(model); });
  EXPECT_NE(msg.find("pelvis/base"), std::string::npos) << msg;
}

TEST(Errors, UnknownNodeSetInRigidCoupling) {
  Model model = spring_chain(2, 10.0, 0.001);
  model.rigid.push_back({"head", 2, "skull"});
  const auto msg = message_of<std::invalid_argument>([&] { System s(model); });
  EXPECT_NE(msg.find("skull"), std::string::npos) << msg;
  EXPECT_NE(msg.find("head"), std::string::npos) << msg;
}

TEST(Errors, UnknownElementSet) {
  const Model model = spring_chain(2, 10.0, 0.001);
  const StressRecovery s(model, Eigen::VectorXd::Zero(9));
  const auto msg = message_of<std::invalid_argument>([&] { s.set_average("L4-L5/nucleus"); });
  EXPECT_NE(msg.find("L4-L5/nucleus"), std::string::npos) << msg;
}

TEST(Errors, FixedSlaveAndDoubleSlave) {
  Model model = spring_chain(3, 10.0, 0.001);
  model.mesh.node_sets["body"] = {0, 1};  // node 0 is fixed (base)
  model.rigid.push_back({"body", 2, "body"});
  auto msg = message_of<std::invalid_argument>([&] { System s(model); });
  EXPECT_NE(msg.find("node 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fixed"), std::string::npos) << msg;

  model.fixed.pop_back();  // no longer fix ux, uy of every node: slaves must be free
  model.mesh.node_sets["body"] = {1};
  model.mesh.node_sets["other"] = {1};
  model.rigid.push_back({"other", 3, "other"});
  msg = message_of<std::invalid_argument>([&] { System s(model); });
  EXPECT_NE(msg.find("node 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("two rigid couplings"), std::string::npos) << msg;
}

TEST(Errors, KernelErrorNamesBlockAndElement) {
  Model model = spring_chain(3, 10.0, 0.001);
  model.mesh.blocks[0].section.stiffness = -1.0;
  const auto msg = message_of<ElementError>([&] { System s(model); });
  EXPECT_NE(msg.find("springs"), std::string::npos) << msg;
  EXPECT_NE(msg.find("element 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nodes 0 1"), std::string::npos) << msg;
}

TEST(Errors, NaNCoordinateStopsAssembly) {
  Model model = spring_chain(3, 10.0, 0.001);
  model.mesh.nodes[2].z() = std::nan("");
  EXPECT_THROW(System s(model), ElementError);
}

TEST(Errors, NumericallySingularMatrixNamesItsRcondAndTheFreeDof) {
  // Positive pivots, but the stiffest/softest ratio is 1e-14: below the 1e-12 threshold. The message
  // prints the estimate as a number (it used to read "rcond 0.000000") and names the dof that moves.
  Eigen::SparseMatrix<double> A(3, 3);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = 1e-14;
  A.insert(2, 2) = 1.0;
  A.makeCompressed();
  CholeskySolver solver;
  const auto msg = message_of<SingularModelError>([&] { solver.factorize(A, "test"); });
  EXPECT_NE(msg.find("numerically singular (rcond 1e-14"), std::string::npos) << msg;
  EXPECT_NE(msg.find("free motion at dof 1"), std::string::npos) << msg;
}
