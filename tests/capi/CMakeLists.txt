# tests/capi
