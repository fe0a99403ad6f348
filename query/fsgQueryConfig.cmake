# find_package(fsgQuery) -> target fsg::query (public header <fsg/query.h>).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
include("${CMAKE_CURRENT_LIST_DIR}/fsgQueryTargets.cmake")
