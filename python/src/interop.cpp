// fsg.to_open3d: a node's points as an open3d.geometry.PointCloud, when the
// optional open3d package (Debian python3-open3d) is importable.
#include "python/src/model.h"

#include <pybind11/numpy.h>

namespace fsg::py {
namespace {

namespace pyb = pybind11;

}  // namespace

void register_interop(pyb::module_& m) {
  m.def(
      "to_open3d",
      [](const NodePtr& node) {
        pyb::module_ o3d;
        try {
          o3d = pyb::module_::import("open3d");
        } catch (const pyb::error_already_set& e) {
          if (!e.matches(PyExc_ImportError)) throw;
          PyErr_SetString(PyExc_ImportError,
                          "fsg.to_open3d needs the open3d package (Debian: apt-get install python3-open3d)");
          throw pyb::error_already_set();
        }
        const PointCloud& pc = node->points();
        pyb::array_t<double> xyz({static_cast<pyb::ssize_t>(pc.xyz.size()), pyb::ssize_t{3}});
        auto x = xyz.mutable_unchecked<2>();
        for (std::size_t i = 0; i < pc.xyz.size(); ++i)
          for (int k = 0; k < 3; ++k) x(static_cast<pyb::ssize_t>(i), k) = pc.xyz[i][k];
        pyb::object cloud = o3d.attr("geometry").attr("PointCloud")();
        cloud.attr("points") = o3d.attr("utility").attr("Vector3dVector")(xyz);
        if (!pc.rgb.empty()) {
          pyb::array_t<double> rgb({static_cast<pyb::ssize_t>(pc.rgb.size()), pyb::ssize_t{3}});
          auto c = rgb.mutable_unchecked<2>();
          for (std::size_t i = 0; i < pc.rgb.size(); ++i)
            for (int k = 0; k < 3; ++k) c(static_cast<pyb::ssize_t>(i), k) = pc.rgb[i][k] / 255.0;
          cloud.attr("colors") = o3d.attr("utility").attr("Vector3dVector")(rgb);
        }
        return cloud;
      },
      pyb::arg("node"),
      "The node's points (and colours, scaled to [0, 1]) as an open3d.geometry.PointCloud, e.g. for "
      "open3d.visualization.draw_geometries([fsg.to_open3d(db.node(7))]). Raises ImportError when open3d "
      "is not installed (Debian: python3-open3d).");
}

}  // namespace fsg::py
