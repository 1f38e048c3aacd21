cmake_minimum_required(VERSION 3.25)
project(sphwall VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOCore)
find_package(GTest REQUIRED)
find_package(mstch REQUIRED)
find_package(Boost REQUIRED)  # headers only: mstch's interface uses boost::variant

# The version header carries the git SHA of the source; regenerated at every build.
add_custom_target(sphwall_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.hpp
  COMMENT "version header")

# Instruction set the code is compiled for. "native" (the default) uses everything the build
# machine's processor has (AVX2, FMA, AVX-512 where present): the pair loops and the kernel
# batches run about 20 % faster than with the x86-64 baseline. A binary built so runs only on
# processors with the same instructions; for one that runs anywhere, configure with
# -DSPHWALL_ARCH=x86-64 (or any value -march accepts; empty leaves the compiler's default).
set(SPHWALL_ARCH "native" CACHE STRING "Value of -march for every target (empty: compiler default)")
if(SPHWALL_ARCH)
  add_compile_options(-march=${SPHWALL_ARCH})
endif()

# g++ 12 reports -Wmaybe-uninitialized falsely for brace-initialised std::string members.
set(SPHWALL_WARNING_EXCEPTIONS -Wno-maybe-uninitialized)

add_subdirectory(src)
add_subdirectory(render)
option(SPHWALL_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
if(SPHWALL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
