// Section::tension_field_prestress: a membrane block flagged as a tension field takes only the tensile
// principal part of its initial stress into the geometric stiffness K_G (the annulus fibre laminate of the
// spine model, which otherwise wrinkles at the element scale on fine meshes). The references are the same
// assembler on the same mesh without the flag, so the tests are exact up to round-off (1e-12 relative).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "seatpan/fe/system.hpp"

using namespace seatpan::fe;

namespace {

// Two membrane quads in a tilted, slightly warped-free plane (so that the in-plane axes are not global
// axes and a split done in the wrong frame could not pass by symmetry).
struct Sheet {
  Model model;
  Eigen::Vector3d e1, e2;  // in-plane unit vectors
};

Sheet sheet(bool tension_field) {
  Sheet s;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  s.e1 = R.col(0), s.e2 = R.col(1);
  auto& m = s.model.mesh;
  const double xs[3] = {0.0, 10.0, 21.0}, ys[2] = {0.0, 8.0};
  for (double y : ys)
    for (double x : xs) m.add_node(R * Eigen::Vector3d(x + 0.7 * y / 8.0, y, 0.0));
  const int fibre = m.add_material(Material::fibre_membrane("fibre laminate", 500.0, 5.0, 2.0, 0.3, 1e-9));
  ElementBlock skin{"plies", ElementType::Membrane4, fibre, {}, {}};
  skin.section.thickness = 0.2;
  skin.section.fibre_angle_deg = 30.0;
  skin.section.tension_field_prestress = tension_field;
  skin.add({0, 1, 4, 3});
  skin.add({1, 2, 5, 4});
  m.add_block(skin);
  return s;
}

Voigt plane_stress(const Sheet& s, double s1, double s2, double angle) {
  const Eigen::Vector3d a = std::cos(angle) * s.e1 + std::sin(angle) * s.e2;
  const Eigen::Vector3d b = -std::sin(angle) * s.e1 + std::cos(angle) * s.e2;
  const Eigen::Matrix3d S = s1 * a * a.transpose() + s2 * b * b.transpose();
  Voigt v;
  v << S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(2, 0);
  return v;
}

SparseMatrix kg(const Sheet& s, const Voigt& stress) {
  BlockStresses st(1);
  for (std::size_t e = 0; e < s.model.mesh.blocks[0].size(); ++e) {
    ElementStress es;
    es.points = 4;
    for (int q = 0; q < es.points; ++q) {
      es.point[q] = stress;
      es.weight[q] = 1.0;
    }
    st[0].push_back(es);
  }
  const System system(s.model);
  return system.assembler().geometric_stiffness(st);
}

}  // namespace

TEST(TensionFieldPrestress, CompressionGivesNoGeometricStiffness) {
  const Sheet plain = sheet(false), field = sheet(true);
  const Voigt s = plane_stress(plain, -0.8, -0.3, 0.5);  // MPa, both principal stresses compressive
  const SparseMatrix full = kg(plain, s);
  ASSERT_GT(full.norm(), 0.0);  // the ordinary membrane softens under the same stress
  EXPECT_LT(kg(field, s).norm(), 1e-12 * full.norm());
}

TEST(TensionFieldPrestress, TensionGivesTheFullGeometricStiffness) {
  const Sheet plain = sheet(false), field = sheet(true);
  const Voigt s = plane_stress(plain, 1.1, 0.4, -0.7);
  const SparseMatrix full = kg(plain, s);
  ASSERT_GT(full.norm(), 0.0);
  EXPECT_LT((kg(field, s) - full).norm(), 1e-12 * full.norm());
}

TEST(TensionFieldPrestress, MixedStressKeepsExactlyItsTensilePrincipalPart) {
  const Sheet plain = sheet(false), field = sheet(true);
  const double angle = 0.9;
  const SparseMatrix tension_field = kg(field, plane_stress(plain, 0.6, -1.3, angle));
  const SparseMatrix reference = kg(plain, plane_stress(plain, 0.6, 0.0, angle));
  ASSERT_GT(reference.norm(), 0.0);
  EXPECT_LT((tension_field - reference).norm(), 1e-12 * reference.norm());
  // ...and differs from the full K_G of the mixed stress, which carries the compression.
  const SparseMatrix full = kg(plain, plane_stress(plain, 0.6, -1.3, angle));
  EXPECT_GT((tension_field - full).norm(), 1e-3 * full.norm());
}
