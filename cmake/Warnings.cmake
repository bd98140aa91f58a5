# Warnings for pidail's own targets (not for dependencies' headers).
add_library(pidail_warnings INTERFACE)
target_compile_options(pidail_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2)
# -Wold-style-cast and friends are C++ only.
target_compile_options(pidail_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:C>:-Wno-old-style-cast -Wno-non-virtual-dtor -Wno-overloaded-virtual>)
