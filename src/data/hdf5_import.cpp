// Temporary during bring-up; replaced by the HDF5 importers.
#include "data/hdf5_import.hpp"
#include "core/error.hpp"
namespace pidail {
bool is_hdf5_file(const std::string&) { return false; }
bool hdf5_has_minari_layout(const std::string&) { return false; }
Dataset load_minari(const std::string& p, const LoadOptions&) { fail(ErrorKind::internal, p); }
Dataset load_d4rl(const std::string& p, const LoadOptions&) { fail(ErrorKind::internal, p); }
}
