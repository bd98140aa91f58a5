# Every dependency comes from a Debian package (scripts/install-deps.sh).
# Each is found once here and exposed as an imported target; a stage links
# only what it uses.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

find_package(Eigen3 3.4 REQUIRED CONFIG)                       # libeigen3-dev
pkg_check_modules(PIDAIL_LAPACKE REQUIRED IMPORTED_TARGET lapacke)  # liblapacke-dev
find_package(BLAS REQUIRED)                                     # libopenblas-dev
find_package(box2d REQUIRED CONFIG)                             # libbox2d-dev
pkg_check_modules(PIDAIL_ODE REQUIRED IMPORTED_TARGET ode)      # libode-dev
pkg_check_modules(PIDAIL_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)  # libhdf5-dev
# libzip-dev: its CMake config also demands the zipcmp tools, so use pkg-config.
pkg_check_modules(PIDAIL_ZIP REQUIRED IMPORTED_TARGET libzip)
find_package(ZLIB REQUIRED)                                     # zlib1g-dev (CRC-32 of .npz members)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)                # nlohmann-json3-dev
pkg_check_modules(PIDAIL_CAIRO REQUIRED IMPORTED_TARGET cairo)  # libcairo2-dev (rendering)

if(PIDAIL_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)                           # libgtest-dev, libgmock-dev
endif()
if(PIDAIL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)                       # libbenchmark-dev
endif()

# Debian's python3 with numpy and h5py runs the interoperability tests.
find_program(PIDAIL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PIDAIL_PYTHON)
  find_program(PIDAIL_PYTHON NAMES python3)
endif()

# The language bindings' tests: cargo (rustup's, else Debian's `cargo`, which
# scripts/install-deps.sh installs when none is on PATH) and, where one is
# installed, julia. Without them those tests report themselves skipped.
find_program(PIDAIL_CARGO NAMES cargo HINTS $ENV{HOME}/.cargo/bin)
find_program(PIDAIL_JULIA NAMES julia)
