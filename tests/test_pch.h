// The precompiled header of the test executables (tests/CMakeLists.txt,
// FSG_TEST_PCH): the third-party and standard headers nearly every test file
// parses (gtest, nlohmann/json, Eigen through engine/graph.h), about 5 s of
// CPU per translation unit at -O1. Only headers from outside the project, so
// an edit of a project header leaves the precompiled one valid (and cached).
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
