// Keeping BLAS on one thread while pidail calls it.
//
// OpenBLAS splits a large product over its threads, and with two threads
// some products add their terms in another order than with one, so trained
// weights came out different under OPENBLAS_NUM_THREADS=1 and =2 (0.11 in
// a DQfD weight). pidail promises the same result whatever the threads, and
// gets its parallelism from its own pools, so while any of its products
// runs, OpenBLAS's thread count is held at 1: the first holder sets it,
// the last one restores the host's setting. OpenBLAS keeps one process-wide
// count, so a host's own BLAS calls made at the same time also run on one
// thread; a host that changes the count itself while pidail is computing
// can still make results differ. Other BLAS libraries (found at run time:
// the functions are looked up, not linked) are left alone.
#pragma once

namespace pidail {

class SingleThreadedBlas {
public:
    SingleThreadedBlas();
    ~SingleThreadedBlas();
    SingleThreadedBlas(const SingleThreadedBlas&) = delete;
    SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;
};

}  // namespace pidail
