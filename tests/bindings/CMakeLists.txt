# The language bindings (bindings/rust, bindings/python, bindings/julia):
# their own test suites, run against this build's libpidail.so, and the
# structural checks that prove their declarations match the headers.
#
# Not in sanitizer builds: an instrumented libpidail.so cannot be loaded into
# python3, cargo's test programs or julia without preloading the sanitizer
# runtime, and the release build runs the same tests.
if(PIDAIL_SANITIZE)
  return()
endif()

# Prints every public struct's size and field offsets, as C lays them out.
add_executable(struct_layout struct_layout.c)
target_include_directories(struct_layout PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(struct_layout PRIVATE -Wall -Wextra -pedantic -Werror)

set(_bindings ${PROJECT_SOURCE_DIR}/bindings)

# A reported skip, so that a machine without a toolchain shows it rather than hiding it.
function(pidail_skipped_test name why)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "${why}: skipped")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endfunction()

if(PIDAIL_PYTHON)
  # The raw layers (cffi declarations, pidail-sys, the Julia mirrors and
  # ccalls, struct_layout.c) are generated from the headers; a header change
  # without rerunning bindings/generate/generate.py fails here, naming the files.
  add_test(NAME bindings.generated_fresh
    COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
            ${PIDAIL_PYTHON} ${_bindings}/generate/generate.py --check)
  add_test(NAME bindings.struct_layout_covers_headers
    COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_struct_layout.py --layout $<TARGET_FILE:struct_layout>)

  # Python: the package's unittest suite on Debian's python3 and numpy. With
  # the C quickstart built, one test checks the Python one prints the same.
  set(_c_quickstart "")
  if(TARGET quickstart)
    set(_c_quickstart PIDAIL_C_QUICKSTART=$<TARGET_FILE:quickstart>)
  endif()
  add_test(NAME bindings.python
    COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIBRARY=$<TARGET_FILE:pidail> ${_c_quickstart}
            PIDAIL_STRUCT_LAYOUT=$<TARGET_FILE:struct_layout> PYTHONPATH=${_bindings}/python PYTHONDONTWRITEBYTECODE=1
            ${PIDAIL_PYTHON} -m unittest discover -s ${_bindings}/python/tests -t ${_bindings}/python)
  set_tests_properties(bindings.python PROPERTIES TIMEOUT 300)

  # Julia: always the structural check (symbols, prototypes, struct mirrors).
  add_test(NAME bindings.julia_structure
    COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_julia.py
            --library $<TARGET_FILE:pidail> --layout $<TARGET_FILE:struct_layout>)
  add_test(NAME bindings.julia_structure_self_test
    COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_julia.py
            --library $<TARGET_FILE:pidail> --layout $<TARGET_FILE:struct_layout> --self-test)
else()
  pidail_skipped_test(bindings.python "python3 not found")
endif()

# Julia: the package's own tests where a julia is installed.
if(PIDAIL_JULIA)
  add_test(NAME bindings.julia
    COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIBRARY=$<TARGET_FILE:pidail>
            ${PIDAIL_JULIA} --project=${_bindings}/julia/Pidail.jl -e "using Pkg; Pkg.test()")
  set_tests_properties(bindings.julia PROPERTIES TIMEOUT 900)
else()
  pidail_skipped_test(bindings.julia "julia not found (the structural check runs instead)")
endif()

# Rust: both crates' tests, the layout test among them, offline (no crates.io).
if(PIDAIL_CARGO)
  add_test(NAME bindings.rust
    COMMAND ${CMAKE_COMMAND} -E env PIDAIL_LIB_DIR=$<TARGET_FILE_DIR:pidail>
            PIDAIL_STRUCT_LAYOUT=$<TARGET_FILE:struct_layout> CARGO_TARGET_DIR=${CMAKE_CURRENT_BINARY_DIR}/rust-target
            ${PIDAIL_CARGO} test --offline --manifest-path ${_bindings}/rust/Cargo.toml)
  set_tests_properties(bindings.rust PROPERTIES TIMEOUT 900 FIXTURES_SETUP rust_built)
  # The other way build.rs finds the library: pidail.pc of an installed prefix.
  add_test(NAME bindings.rust_pkg_config
    COMMAND ${CMAKE_COMMAND} -E env --unset=PIDAIL_LIB_DIR
            PKG_CONFIG_PATH=${PROJECT_BINARY_DIR}/tests/install/scratch/prefix/lib/pkgconfig
            PIDAIL_STRUCT_LAYOUT=$<TARGET_FILE:struct_layout> CARGO_TARGET_DIR=${CMAKE_CURRENT_BINARY_DIR}/rust-target-pkg-config
            ${PIDAIL_CARGO} test --offline --manifest-path ${_bindings}/rust/Cargo.toml -p pidail-sys)
  set_tests_properties(bindings.rust_pkg_config PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED pidail_installed)
else()
  pidail_skipped_test(bindings.rust "cargo not found")
endif()
