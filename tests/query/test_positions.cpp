// The frame and position rules of docs/query-language.md, on hand-built scenes
// with hand-computed answers.
#include "tests/test_support.h"

#include "query/positions.h"
#include "query/scene_data.h"

namespace {

using fsg::ql::Index;
using fsg::ql::SceneData;

struct Built {
  fsg::test::TempDir tmp;
  SceneData data;
};

fsg::Node box_node(fsg::NodeId id, const std::string& label, fsg::Role role, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  fsg::Node n;
  n.id = id;
  n.label = label;
  n.role = role;
  n.box = fsg::Box3::from_min_max(lo, hi);
  n.centroid = n.box.center();
  return n;
}

// A dresser with 2 x 3 knobs; `east` rotates it to stand against the east wall facing west.
std::unique_ptr<Built> dresser(bool east, double second_top_z = 0.8) {
  auto b = std::make_unique<Built>();
  fsg::SceneGraph g;
  g.scene.name = "s";
  // East: the wall side (y = 2) goes to x = 2, the face (y = 1.5) to x = 1.5, and
  // the person's right (+x, east) to south: (x, y) -> (y, 1 - x).
  auto place = [&](double x, double y) { return east ? Eigen::Vector3d(y, 1.0 - x, 0) : Eigen::Vector3d(x, y, 0); };
  auto box = [&](fsg::NodeId id, const std::string& label, fsg::Role r, double x0, double y0, double z0, double x1,
                 double y1, double z1) {
    const Eigen::Vector3d a = place(x0, y0), c = place(x1, y1);
    g.nodes.push_back(box_node(id, label, r, Eigen::Vector3d(std::min(a.x(), c.x()), std::min(a.y(), c.y()), z0),
                               Eigen::Vector3d(std::max(a.x(), c.x()), std::max(a.y(), c.y()), z1)));
  };
  box(1, "dresser", fsg::Role::Object, 0.0, 1.5, 0.0, 1.0, 2.0, 1.0);
  fsg::NodeId id = 2;
  for (double x : {0.25, 0.75})
    for (double z : {0.8, 0.5, 0.2}) {
      const double zz = (x == 0.75 && z == 0.8) ? second_top_z : z;
      box(id, "knob", fsg::Role::Unit, x - 0.02, 1.46, zz - 0.02, x + 0.02, 1.5, zz + 0.02);
      fsg::Edge e;
      e.child_id = id++;
      e.parent_id = 1;
      g.edges.push_back(e);
    }
  box(id, "bed", fsg::Role::Object, 0.0, -2.0, 0.0, 1.0, 0.0, 0.5);  // pulls the scene centroid south (or west)
  fsg::OpenOptions o;
  o.mode = fsg::OpenOptions::Mode::Create;
  fsg::Store store = fsg::Store::open(b->tmp.path("p.fsg"), o);
  store.write_scene_graph(g);
  b->data = SceneData::load(store, *store.find_scene("s"));
  return b;
}

std::vector<Index> knobs(const SceneData& d) {
  std::vector<Index> out;
  for (Index i = 0; i < d.nodes.size(); ++i)
    if (d.nodes[i].label == "knob") out.push_back(i);
  return out;
}

std::vector<fsg::NodeId> ids(const SceneData& d, const std::vector<Index>& v) {
  std::vector<fsg::NodeId> out;
  for (Index i : v) out.push_back(d.nodes[i].id);
  return out;
}

fsg::ql::ast::Selector sel(fsg::ql::ast::Selector::Kind k, int index = 1, fsg::ql::ast::Side side = fsg::ql::ast::Side::Top) {
  fsg::ql::ast::Selector s;
  s.kind = k;
  s.index = index;
  s.side = side;
  return s;
}

using K = fsg::ql::ast::Selector::Kind;
using S = fsg::ql::ast::Side;

}  // namespace

TEST(QueryPositions, DresserAgainstNorthWallFacesSouthAndRightIsEast) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, knobs(d));
  EXPECT_EQ(f.source, "part children");
  EXPECT_NEAR(f.front.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.front.y(), -1.0, 1e-12);
  EXPECT_NEAR(f.right.x(), 1.0, 1e-12);
  EXPECT_NEAR(f.right.y(), 0.0, 1e-12);
  // Knob ids: 2,3,4 = left column (x 0.25) top to bottom; 5,6,7 = right column.
  const auto k = knobs(d);
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, 1))), (std::vector<fsg::NodeId>{2}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, 2))), (std::vector<fsg::NodeId>{5}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, 3))), (std::vector<fsg::NodeId>{3}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, -1))), (std::vector<fsg::NodeId>{7}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, 7))), (std::vector<fsg::NodeId>{}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Along, 1, S::Top))), (std::vector<fsg::NodeId>{2, 5}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Along, 1, S::Right))), (std::vector<fsg::NodeId>{5, 6, 7}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Along, 2, S::Bottom))), (std::vector<fsg::NodeId>{3, 6}));
  auto corner = sel(K::Corner, 1, S::Bottom);
  corner.horizontal = S::Right;
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, corner)), (std::vector<fsg::NodeId>{7}));
  auto col = sel(K::Group, -1);
  col.columns = true;
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, col)), (std::vector<fsg::NodeId>{5, 6, 7}));
  auto row = sel(K::Group, 2);
  row.columns = false;
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, row)), (std::vector<fsg::NodeId>{3, 6}));
  // [middle]: the knobs spread 0.6 m up and 0.5 m across, so the middle row.
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Middle))), (std::vector<fsg::NodeId>{3, 6}));
}

TEST(QueryPositions, DresserAgainstEastWallFacesWestAndRightIsSouth) {
  auto b = dresser(true);
  const SceneData& d = b->data;
  const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, knobs(d));
  EXPECT_NEAR(f.front.x(), -1.0, 1e-12);
  EXPECT_NEAR(f.right.y(), -1.0, 1e-12);
  // The same dresser turned: the person's left is now north, where the first column went.
  const auto k = knobs(d);
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, 1))), (std::vector<fsg::NodeId>{2}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Reading, -1))), (std::vector<fsg::NodeId>{7}));
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, k, sel(K::Along, 1, S::Left))), (std::vector<fsg::NodeId>{2, 3, 4}));
}

TEST(QueryPositions, TiesWithinOneCentimetre) {
  auto tied = dresser(false, 0.809);  // 9 mm lower than its neighbour: tied at the top
  auto apart = dresser(false, 0.789);  // 11 mm lower: not tied
  for (auto* b : {tied.get(), apart.get()}) {
    const SceneData& d = b->data;
    const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, knobs(d));
    const auto top = ids(d, fsg::ql::apply_selector(d, f, knobs(d), sel(K::Along, 1, S::Top)));
    if (b == tied.get())
      EXPECT_EQ(top, (std::vector<fsg::NodeId>{2, 5}));
    else
      EXPECT_EQ(top, (std::vector<fsg::NodeId>{2}));
  }
}

TEST(QueryPositions, MiddleOfAnEvenCountReturnsBothCentralOnes) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, knobs(d));
  // The top row only: two knobs side by side -> both are "middle".
  const std::vector<Index> top = {d.index_of(2), d.index_of(5)};
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, top, sel(K::Middle))), (std::vector<fsg::NodeId>{2, 5}));
  // A column of three: the middle one.
  const std::vector<Index> col = {d.index_of(2), d.index_of(3), d.index_of(4)};
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, col, sel(K::Middle))), (std::vector<fsg::NodeId>{3}));
}

TEST(QueryPositions, CamerasDecideFrontWhenPresent) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  // Cameras north-east of the dresser: front = mean of the unit horizontal directions.
  const Eigen::Vector3d c = d.nodes[d.index_of(1)].centroid;
  const auto f = fsg::ql::parent_frame(d, d.index_of(1), {c + Eigen::Vector3d(3, 0, 1), c + Eigen::Vector3d(0, 4, 0)},
                                       knobs(d));
  EXPECT_EQ(f.source, "cameras");
  EXPECT_NEAR(f.front.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f.front.y(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f.right.x(), -std::sqrt(0.5), 1e-12);  // up x front
  EXPECT_NEAR(f.right.y(), std::sqrt(0.5), 1e-12);
}

TEST(QueryPositions, FewChildrenOrCentredChildrenFaceTheSceneCentroid) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  const Index p = d.index_of(1);
  const Eigen::Vector3d toward = (d.centroid_mean - d.nodes[p].centroid);
  const Eigen::Vector3d expect = Eigen::Vector3d(toward.x(), toward.y(), 0).normalized();
  for (const std::vector<Index>& children : {std::vector<Index>{}, std::vector<Index>{d.index_of(2)}}) {
    const auto f = fsg::ql::parent_frame(d, p, {}, children);
    EXPECT_EQ(f.source, "scene centroid");
    EXPECT_NEAR((f.front - expect).norm(), 0.0, 1e-12);
  }
}

TEST(QueryPositions, ColumnsJoinWhenTheGapIsAtMostMaxOfHalfTheMedianExtentAndTwoCentimetres) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  fsg::ql::OrdinalFrame f;  // right = +x
  // Knob boxes are 4 cm wide: the allowed gap is max(2 cm, 2 cm) = 2 cm.
  // Use the left-column knob 2 and a copy shifted right by 6.1 cm (gap 2.1 cm) or 5.9 cm (gap 1.9 cm).
  for (double shift : {0.059, 0.061}) {
    SceneData copy = d;
    fsg::Node& n = copy.nodes[copy.index_of(3)];
    n.box.min.x() = copy.nodes[copy.index_of(2)].box.min.x() + shift;
    n.box.max.x() = n.box.min.x() + 0.04;
    n.centroid = n.box.center();
    auto col = sel(K::Group, 1);
    col.columns = true;
    const auto first = ids(copy, fsg::ql::apply_selector(copy, f, {copy.index_of(2), copy.index_of(3)}, col));
    if (shift < 0.06)
      EXPECT_EQ(first, (std::vector<fsg::NodeId>{2, 3}));
    else
      EXPECT_EQ(first, (std::vector<fsg::NodeId>{2}));
  }
}

TEST(QueryPositions, StackedChildrenGiveFrontTowardTheirMean) {
  auto b = dresser(false);
  const SceneData& d = b->data;
  // One column of knobs (x = 0.25, y = 1.48): no horizontal spread, so front
  // points from the dresser's centroid (0.5, 1.75) toward their mean.
  const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, {d.index_of(2), d.index_of(3), d.index_of(4)});
  EXPECT_EQ(f.source, "part children (stacked)");
  const Eigen::Vector3d expect = Eigen::Vector3d(0.25 - 0.5, 1.48 - 1.75, 0).normalized();
  EXPECT_NEAR((f.front - expect).norm(), 0.0, 1e-12);
}
