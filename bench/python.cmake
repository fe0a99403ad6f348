# db.query (the Python module) against the C++ call it wraps, in one process:
# the benchmark embeds Debian's python3 and imports the built module.
if(TARGET fsg_python)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  fsg_bench(bench_python_query python/bench_python_query.cpp query/synthetic_kitchens.cpp)
  target_link_libraries(bench_python_query PRIVATE fsg_query_core fsg_storage pybind11::embed)
  target_compile_definitions(bench_python_query PRIVATE FSG_PYTHON_DIR="${FSG_PYTHON_DIR}")
  add_dependencies(bench_python_query fsg_python)
endif()
