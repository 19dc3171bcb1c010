// The snapshot writer's pieces: a process's rows of every array, and the .pvtu that joins them.
#include <gtest/gtest.h>

#include "muppm/io/vtu_writer.hpp"

namespace muppm {
namespace {

PointData three_points() {
  PointData d;
  d.positions = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  d.reals.push_back({"displacement", 3, {10, 11, 12, 20, 21, 22, 30, 31, 32}});
  d.reals.push_back({"damage", 1, {0.1, 0.2, 0.3}});
  d.ints.push_back({"point_id", {0, 1, 2}});
  return d;
}

TEST(VtuWriter, RowsTakeEveryArraysRowsInTheGivenOrder) {
  const PointData piece = three_points().rows({2, 0});
  ASSERT_EQ(piece.size(), 2u);
  EXPECT_EQ(piece.positions, (std::vector<double>{2, 0, 0, 0, 0, 0}));
  EXPECT_EQ(piece.reals[0].name, "displacement");
  EXPECT_EQ(piece.reals[0].components, 3);
  EXPECT_EQ(piece.reals[0].values, (std::vector<double>{30, 31, 32, 10, 11, 12}));
  EXPECT_EQ(piece.reals[1].values, (std::vector<double>{0.3, 0.1}));
  EXPECT_EQ(piece.ints[0].values, (std::vector<int>{2, 0}));
}

TEST(VtuWriter, RowsOfAllPointsInOrderWriteTheSameDocument) {
  const PointData all = three_points();
  EXPECT_EQ(vtu_document(all.rows({0, 1, 2})), vtu_document(all));
  EXPECT_NE(vtu_document(all.rows({1, 0, 2})), vtu_document(all));
}

TEST(VtuWriter, PvtuNamesEveryArrayAndEveryPiece) {
  const std::string pvtu = pvtu_document(three_points(), {"s.p0.vtu", "s.p1.vtu"});
  EXPECT_NE(pvtu.find("type=\"PUnstructuredGrid\""), std::string::npos);
  EXPECT_NE(pvtu.find("<PDataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\"/>"), std::string::npos);
  EXPECT_NE(pvtu.find("<PDataArray type=\"Float64\" Name=\"damage\" NumberOfComponents=\"1\"/>"), std::string::npos);
  EXPECT_NE(pvtu.find("<PDataArray type=\"Int32\" Name=\"point_id\" NumberOfComponents=\"1\"/>"), std::string::npos);
  const auto first = pvtu.find("<Piece Source=\"s.p0.vtu\"/>"), second = pvtu.find("<Piece Source=\"s.p1.vtu\"/>");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
}

}  // namespace
}  // namespace muppm
