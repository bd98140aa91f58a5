// pidail silences HDF5's automatic error printing only while it uses a file:
// a host that uses HDF5 itself on the same thread keeps its own handler. This
// test installs handlers through HDF5's C API, which is why it alone links
// HDF5 directly (tests/data/CMakeLists.txt).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <thread>

#include "core/error.hpp"
#include "data/load.hpp"
#include "hdf5_fixtures.hpp"

namespace pidail {
namespace {

using hdf5_test::fixture;

int host_handler_calls = 0;

herr_t host_handler(hid_t, void*) {
    ++host_handler_calls;
    return 0;
}

void load_ignoring_errors(const std::string& name) {
    try {
        load_dataset(fixture(name), LoadOptions{});
    } catch (const Error&) {
        // malformed fixtures fail; only the handler matters here
    }
}

// HDF5's settings are per thread: each case runs on a fresh thread.
template <class Body>
void on_fresh_thread(Body body) {
    std::thread t(body);
    t.join();
}

TEST(hdf5ErrorHandler, TheHostsHandlerIsRestoredAndNeverCalled) {
    on_fresh_thread([] {
        int host_data = 0;
        ASSERT_GE(H5Eset_auto2(H5E_DEFAULT, host_handler, &host_data), 0);
        host_handler_calls = 0;
        for (const char* name : {"truncated_half.hdf5", "d4rl_mismatched_n.hdf5", "minari_dict_obs.hdf5",
                                 "d4rl_huge_chunk.hdf5", "d4rl_kitchen.hdf5", "minari_cartpole"}) {
            load_ignoring_errors(name);
            H5E_auto2_t handler = nullptr;
            void* data = nullptr;
            ASSERT_GE(H5Eget_auto2(H5E_DEFAULT, &handler, &data), 0);
            EXPECT_EQ(handler, &host_handler) << name;
            EXPECT_EQ(data, &host_data) << name;
        }
        EXPECT_EQ(host_handler_calls, 0) << "pidail let HDF5 report its errors to the host's handler";
    });
}

TEST(hdf5ErrorHandler, Hdf5sDefaultPrintingIsRestored) {
    on_fresh_thread([] {
        H5E_auto2_t before = nullptr;
        void* before_data = nullptr;
        ASSERT_GE(H5Eget_auto2(H5E_DEFAULT, &before, &before_data), 0);
        ASSERT_NE(before, nullptr) << "a fresh thread starts with HDF5's printing on";
        load_ignoring_errors("truncated_half.hdf5");
        EXPECT_EQ(detect_format(fixture("d4rl_kitchen.hdf5")), FileFormat::d4rl);
        H5E_auto2_t after = nullptr;
        void* after_data = nullptr;
        ASSERT_GE(H5Eget_auto2(H5E_DEFAULT, &after, &after_data), 0);
        EXPECT_EQ(after, before);
        EXPECT_EQ(after_data, before_data);
    });
}

TEST(hdf5ErrorHandler, NoHandlerStaysNoHandler) {
    on_fresh_thread([] {
        ASSERT_GE(H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), 0);
        load_ignoring_errors("d4rl_discrete.hdf5");
        H5E_auto2_t after = &host_handler;
        void* after_data = &after;
        ASSERT_GE(H5Eget_auto2(H5E_DEFAULT, &after, &after_data), 0);
        EXPECT_EQ(after, nullptr);
        EXPECT_EQ(after_data, nullptr);
    });
}

}  // namespace
}  // namespace pidail
