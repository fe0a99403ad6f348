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

using fsg::test::box_node;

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
  fsg::Store store = fsg::Store::open(fsg::test::store_address(b->tmp, "p.fsg"), o);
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

// The reference view of these tests' scene looks west (along -x): facing the
// viewer means front = +x, right = up x front = +y.
void look_west(SceneData& d) {
  fsg::ReferenceView v;
  v.direction = {-1, 0, 0};
  d.scene.reference_view = v;
}

TEST(QueryPositions, UndeterminedSidesFaceTheViewerOfTheReferenceView) {
  auto b = dresser(false);
  SceneData& d = b->data;
  look_west(d);
  const Index p = d.index_of(1);
  // No or one part child; one column of stacked knobs (no spread along the
  // axis); the two knobs of the top row seen as if centred on the dresser.
  SceneData centred = d;
  for (fsg::NodeId id : {2, 5}) {
    fsg::Node& n = centred.nodes[centred.index_of(id)];
    n.box.min.y() += 0.27, n.box.max.y() += 0.27;  // y 1.48 -> 1.75, the dresser's centroid
    n.centroid = n.box.center();
  }
  const std::vector<std::pair<const SceneData*, std::vector<Index>>> cases = {
      {&d, {}},
      {&d, {d.index_of(2)}},
      {&d, {d.index_of(2), d.index_of(3), d.index_of(4)}},
      {&centred, {centred.index_of(2), centred.index_of(5)}}};
  for (const auto& [scene, children] : cases) {
    const auto f = fsg::ql::parent_frame(*scene, p, {}, children);
    EXPECT_EQ(f.source, "reference view") << children.size() << " children";
    EXPECT_NEAR((f.front - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12) << children.size() << " children";
    EXPECT_NEAR((f.right - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  }
}

// The children's side is determined from 5 cm off P's centroid along the normal
// and a 10 cm spread along the axis: just below either, the viewer decides.
TEST(QueryPositions, FiveCentimetresOffsetAndTenCentimetresSpreadDecideTheSide) {
  for (double offset : {0.049, 0.051})
    for (double spread : {0.099, 0.101}) {
      auto b = dresser(false);
      SceneData& d = b->data;
      look_west(d);
      // Knobs 2 and 5 (top row) moved to x = 0.5 -/+ spread/2, y = 1.75 - offset.
      for (fsg::NodeId id : {2, 5}) {
        fsg::Node& n = d.nodes[d.index_of(id)];
        const double x = 0.5 + (id == 2 ? -0.5 : 0.5) * spread, y = 1.75 - offset;
        n.box = fsg::Box3::from_min_max({x - 0.02, y - 0.02, 0.78}, {x + 0.02, y + 0.02, 0.82});
        n.centroid = n.box.center();
      }
      const auto f = fsg::ql::parent_frame(d, d.index_of(1), {}, {d.index_of(2), d.index_of(5)});
      const bool determined = offset > 0.05 && spread > 0.1;
      EXPECT_EQ(f.source, determined ? "part children" : "reference view") << offset << " " << spread;
      const Eigen::Vector3d want = determined ? Eigen::Vector3d(0, -1, 0) : Eigen::Vector3d(1, 0, 0);
      EXPECT_NEAR((f.front - want).norm(), 0.0, 1e-9) << offset << " " << spread;
    }
}

// Candidates along +x (the right axis of a default frame): boxes `width` wide
// at the given centroids; returns the columns as lists of ids (1, 2, ...).
std::vector<std::vector<fsg::NodeId>> columns_of(const std::vector<double>& x, double width) {
  fsg::Scene scene;
  std::vector<fsg::Node> nodes;
  for (std::size_t i = 0; i < x.size(); ++i)
    nodes.push_back(box_node(static_cast<fsg::NodeId>(i + 1), "knob", fsg::Role::Unit, {x[i] - width / 2, 0, 0},
                             {x[i] + width / 2, 0.02, 0.02}));
  const SceneData d = SceneData::build(scene, nodes, {}, {});
  fsg::ql::OrdinalFrame f;  // right = +x
  std::vector<std::vector<fsg::NodeId>> out;
  std::vector<Index> all;
  for (Index i = 0; i < d.nodes.size(); ++i) all.push_back(i);
  for (int k = 1;; ++k) {
    auto col = sel(K::Group, k);
    col.columns = true;
    const auto g = ids(d, fsg::ql::apply_selector(d, f, all, col));
    if (g.empty()) break;
    out.push_back(g);
  }
  return out;
}

using Groups = std::vector<std::vector<fsg::NodeId>>;

TEST(QueryPositions, NaturalBreaksTheTwoCentimetreFloorBinds) {
  // 2 cm wide: half the median extent (1 cm) is below the 2 cm floor.
  EXPECT_EQ(columns_of({0.0, 0.019}, 0.02), (Groups{{1, 2}}));
  EXPECT_EQ(columns_of({0.0, 0.021}, 0.02), (Groups{{1}, {2}}));
  // A row with 1 cm jitter stays one row.
  EXPECT_EQ(columns_of({0.0, 0.01, 0.02, 0.03, 0.04}, 0.005), (Groups{{1, 2, 3, 4, 5}}));
}

TEST(QueryPositions, NaturalBreaksHalfTheMedianExtentBinds) {
  // 6 cm wide: the floor is 0.5 x 6 = 3 cm.
  EXPECT_EQ(columns_of({0.0, 0.029}, 0.06), (Groups{{1, 2}}));
  EXPECT_EQ(columns_of({0.0, 0.031}, 0.06), (Groups{{1}, {2}}));
  // The median of an even count is the mean of the two central extents: 2, 4, 8, 10 cm
  // wide -> median 6 cm, floor 3 cm. (Boxes of different widths, centroids 0, 2.9, 100, 102.9 cm.)
  fsg::Scene scene;
  std::vector<fsg::Node> nodes;
  const double xs[] = {0.0, 0.029, 1.0, 1.029}, ws[] = {0.02, 0.04, 0.08, 0.10};
  for (int i = 0; i < 4; ++i)
    nodes.push_back(box_node(i + 1, "knob", fsg::Role::Unit, {xs[i] - ws[i] / 2, 0, 0}, {xs[i] + ws[i] / 2, 0.02, 0.02}));
  const SceneData d = SceneData::build(scene, nodes, {}, {});
  auto col = sel(K::Group, 1);
  col.columns = true;
  EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, fsg::ql::OrdinalFrame{}, {0, 1, 2, 3}, col)),
            (std::vector<fsg::NodeId>{1, 2}));
}

TEST(QueryPositions, NaturalBreaksHalfTheLargestGapBinds) {
  // Gaps 9.9 and 20 cm: only the second exceeds half the largest (10 cm).
  EXPECT_EQ(columns_of({0.0, 0.099, 0.299}, 0.02), (Groups{{1, 2}, {3}}));
  EXPECT_EQ(columns_of({0.0, 0.101, 0.301}, 0.02), (Groups{{1}, {2}, {3}}));
  // The contract's example: a wide top drawer's two knobs 4 cm apart, among knob
  // columns 40 cm apart, share a column.
  EXPECT_EQ(columns_of({0.0, 0.40, 0.44, 0.84}, 0.03), (Groups{{1}, {2, 3}, {4}}));
}

TEST(QueryPositions, FourTouchingStackedDrawersAreFourRows) {
  fsg::Scene scene;
  std::vector<fsg::Node> nodes;
  for (int i = 0; i < 4; ++i)  // 26 cm tall, touching: z 0..0.26, 0.26..0.52, ...
    nodes.push_back(box_node(i + 1, "drawer", fsg::Role::Carrier, {0, 0, 0.26 * (3 - i)}, {0.6, 0.02, 0.26 * (4 - i)}));
  const SceneData d = SceneData::build(scene, nodes, {}, {});
  const fsg::ql::OrdinalFrame f;
  for (int k = 1; k <= 4; ++k) {
    auto row = sel(K::Group, k);
    row.columns = false;
    EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, {0, 1, 2, 3}, row)), (std::vector<fsg::NodeId>{k})) << "row " << k;
    EXPECT_EQ(ids(d, fsg::ql::apply_selector(d, f, {0, 1, 2, 3}, sel(K::Reading, k))), (std::vector<fsg::NodeId>{k}));
  }
}
