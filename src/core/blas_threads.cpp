#include "core/blas_threads.hpp"

#include <dlfcn.h>

#include <mutex>

namespace pidail {

namespace {

using GetThreads = int (*)();
using SetThreads = void (*)(int);

struct OpenBlas {
    GetThreads get = nullptr;
    SetThreads set = nullptr;
};

// OpenBLAS's thread-count functions, when the BLAS in the process is
// OpenBLAS; looked up once.
const OpenBlas& openblas() {
    static const OpenBlas found = [] {
        OpenBlas o;
        o.get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
        o.set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
        if (o.get == nullptr || o.set == nullptr) o = OpenBlas{};
        return o;
    }();
    return found;
}

std::mutex& holders_mutex() {
    static std::mutex m;
    return m;
}
int holders = 0;       // guarded by holders_mutex()
int host_threads = 1;  // the count to restore, read by the first holder

}  // namespace

SingleThreadedBlas::SingleThreadedBlas() {
    const OpenBlas& o = openblas();
    if (o.get == nullptr) return;
    const std::lock_guard<std::mutex> lock(holders_mutex());
    if (holders++ == 0) {
        host_threads = o.get();
        if (host_threads != 1) o.set(1);
    }
}

SingleThreadedBlas::~SingleThreadedBlas() {
    const OpenBlas& o = openblas();
    if (o.get == nullptr) return;
    const std::lock_guard<std::mutex> lock(holders_mutex());
    if (--holders == 0 && host_threads != 1) o.set(host_threads);
}

}  // namespace pidail
