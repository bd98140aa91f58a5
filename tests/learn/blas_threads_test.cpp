// Trained weights do not depend on how many threads OpenBLAS is set to use:
// BC with 2 x 256 networks and DQfD, each trained with the host's OpenBLAS
// set to 1 and to 2 threads, give the same weights bit for bit (they
// differed by up to 0.11 before pidail held BLAS to one thread), and the
// host's setting is back afterwards.
#include "core/blas_threads.hpp"

#include <cblas.h>
#include <gtest/gtest.h>

#include <vector>

#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/bc.hpp"
#include "learn/value_learners.hpp"

namespace pidail {
namespace {

std::vector<float> bc_weights(const Dataset& demos) {
    BcOptions o;
    o.hidden = {256, 256};
    o.epochs = 2;
    o.batch_size = 256;
    o.seed = 4;
    return train_bc(demos, o)->network().parameters();
}

std::vector<float> dqfd_weights(Env& env, const Dataset& demos) {
    DqfdOptions o;
    o.hidden = {256, 256};
    o.total_steps = 1500;
    o.pretrain_steps = 200;
    o.seed = 4;
    return train_dqfd(env, &demos, o).policy->network().parameters();
}

TEST(BlasThreads, WeightsAreTheSameWhateverOpenBlasThreadsAreSetTo) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 5, 0, 0);
    const int host = openblas_get_num_threads();
    openblas_set_num_threads(1);
    const std::vector<float> bc_one = bc_weights(demos);
    const std::vector<float> dqfd_one = dqfd_weights(*env, demos);
    openblas_set_num_threads(2);
    EXPECT_EQ(bc_weights(demos), bc_one);
    EXPECT_EQ(dqfd_weights(*env, demos), dqfd_one);
    EXPECT_EQ(openblas_get_num_threads(), 2) << "the host's setting is restored";
    openblas_set_num_threads(host);
}

TEST(BlasThreads, TheFirstHolderSetsOneAndTheLastRestores) {
    const int host = openblas_get_num_threads();
    openblas_set_num_threads(2);
    {
        const SingleThreadedBlas outer;
        EXPECT_EQ(openblas_get_num_threads(), 1);
        {
            const SingleThreadedBlas inner;
            EXPECT_EQ(openblas_get_num_threads(), 1);
        }
        EXPECT_EQ(openblas_get_num_threads(), 1) << "still held by the outer guard";
    }
    EXPECT_EQ(openblas_get_num_threads(), 2);
    openblas_set_num_threads(host);
}

}  // namespace
}  // namespace pidail
