# PIDAIL_SANITIZE builds everything with ASan + UBSan, stopping at the first
# report so a sanitizer finding fails the test that caused it.
if(PIDAIL_SANITIZE)
  set(_pidail_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_pidail_san})
  add_link_options(${_pidail_san})
endif()
